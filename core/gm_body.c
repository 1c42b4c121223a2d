/*
 * gm_body.c — skeleton kinematics, mass matrix and generalised forces.
 * See gm_body.h for the coordinates. Every loop runs over the fixed number
 * of bodies; the chain order 0..5 lists parents before children.
 */
#include "gm_body.h"

#include "vec2.h"

void gm_kinematics(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    int32_t k;
    LM_UNROLL
    for (k = 0; k < GM_NB; ++k) {
        int32_t p = m->parent[k];
        /* r_sincos at every stage: fx_sincos costs fewer instructions than the
         * angle addition from stage 0 it replaced (core/README.md, "Cost of a step") */
        r_sincos(st, d->q[2 + k], &w->sn[k], &w->cs[k]);
        w->to_distal[k] = v_rot(st, w->cs[k], w->sn[k], &m->body[k].distal);
        w->first_moment[k] = v_rot(st, w->cs[k], w->sn[k], &m->drv.first_moment_body[k]);
        /* every stage: the outputs' stage CoM (gm_outputs_stage, issue 17) */
        w->to_com[k] = v_rot(st, w->cs[k], w->sn[k], &m->body[k].com);
        if (p < 0) {
            w->origin[k] = v2(d->q[0], d->q[1]);
            w->origin_vel[k] = v2(d->qd[0], d->qd[1]);
        } else {
            w->origin[k] = v_add(st, w->origin[p], w->to_distal[p]);
            w->origin_vel[k] = v_madd_perp(st, w->origin_vel[p], w->to_distal[p], d->qd[2 + p]);
        }
    }
    LM_UNROLL
    for (k = 0; k <= GM_NJ; ++k) {
        const gm_joint_params *jp = (k < GM_NJ) ? &m->joint[k] : &m->mp_joint;
        w->joint_deg[k] = gm_joint_angle_deg(st, d, jp);
        w->joint_dps[k] = gm_joint_rate_dps(st, d, jp);
    }
}


void gm_mass_matrix(const gm_model *m, gm_data *d)
{
    /* With s_j = m_j C_j + m_sub_j D_j (work->first_moment) and D_i the
     * world vector origin_i -> distal_i:
     *   M_xx = M_yy = skeleton mass, M_xy = 0
     *   M_x,j = -s_j.y, M_y,j = s_j.x
     *   M_jj = I_j + m_j |C_j|^2 + m_sub_j |D_j|^2  (constant: drv.mass_diag)
     *   M_ij = D_i . s_j for i an ancestor of j, 0 for unrelated bodies.
     * Every entry depends on the angles only through differences (and the
     * diagonal not at all), so the velocity-product forces are
     *   C_i = sum_j dM_ij/dphi_j phidot_j^2:
     *   C_x = -sum_j s_j.x phidot_j^2, C_y = -sum_j s_j.y phidot_j^2,
     *   and for i an ancestor of j, with X_ij = D_i x s_j:
     *   C_i -= X_ij phidot_j^2, C_j += X_ij phidot_i^2. */
    num_status *st = &d->num;
    gm_work *w = &d->work;
    real_t w2[GM_NB]; /* phidot^2 */
    int32_t i;
    int32_t j;
    w->mass[0][0] = m->skeleton_mass_kg;
    w->mass[1][1] = m->skeleton_mass_kg;
    w->mass[0][1] = R_ZERO;
    w->mass[1][0] = R_ZERO;
    w->bias[0] = R_ZERO;
    w->bias[1] = R_ZERO;
    LM_UNROLL
    for (j = 0; j < GM_NB; ++j) {
        gm_vec s = w->first_moment[j];
        w2[j] = r_sq(st, d->qd[2 + j]);
        w->mass[0][2 + j] = r_neg(st, s.y);
        w->mass[2 + j][0] = w->mass[0][2 + j];
        w->mass[1][2 + j] = s.x;
        w->mass[2 + j][1] = s.x;
        w->mass[2 + j][2 + j] = m->drv.mass_diag[j];
        w->bias[0] = r_sub(st, w->bias[0], r_mul(st, s.x, w2[j]));
        w->bias[1] = r_sub(st, w->bias[1], r_mul(st, s.y, w2[j]));
        w->bias[2 + j] = R_ZERO;
    }
    LM_UNROLL
    for (i = 0; i < GM_NB; ++i) {
        LM_UNROLL
        for (j = i + 1; j < GM_NB; ++j) {
            /* (bodies are numbered parents first: an ancestor has the lower index) */
            real_t v = R_ZERO;
            if (m->ancestor[i][j]) {
                real_t x = v_cross(st, w->to_distal[i], w->first_moment[j]);
                v = v_dot(st, w->to_distal[i], w->first_moment[j]);
                w->bias[2 + i] = r_sub(st, w->bias[2 + i], r_mul(st, x, w2[j]));
                w->bias[2 + j] = r_add(st, w->bias[2 + j], r_mul(st, x, w2[i]));
            }
            w->mass[2 + i][2 + j] = v;
            w->mass[2 + j][2 + i] = v;
        }
    }
}

void gm_apply_point_force(num_status *st, const gm_model *m, gm_data *d, int32_t k, gm_vec arm, gm_vec f)
{
    gm_work *w = &d->work;
    int32_t p = m->parent[k];
    int32_t hops;
    w->force[0] = r_add(st, w->force[0], f.x);
    w->force[1] = r_add(st, w->force[1], f.y);
    w->force[2 + k] = r_add(st, w->force[2 + k], v_cross(st, arm, f));
    for (hops = 0; (hops < GM_NB) && (p >= 0); ++hops) {
        w->force[2 + p] = r_add(st, w->force[2 + p], v_cross(st, w->to_distal[p], f));
        p = m->parent[p];
    }
}


void gm_com_accelerations(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_vec origin_acc[GM_NB];
    real_t rate2[GM_NB]; /* φ̇k², once per body (each is its own and its children's) */
    int32_t k;
    for (k = 0; k < GM_NB; ++k) {
        rate2[k] = r_mul(st, d->qd[2 + k], d->qd[2 + k]);
    }
    for (k = 0; k < GM_NB; ++k) {
        int32_t p = m->parent[k];
        if (p < 0) {
            origin_acc[k] = v2(d->qdd[0], d->qdd[1]);
            w->origin_bias[k] = v2(R_ZERO, R_ZERO);
        } else {
            origin_acc[k] = v_madd_perp(st, origin_acc[p], w->to_distal[p], d->qdd[2 + p]);
            /* centripetal term of the parent's rotation: -phidot_p^2 (origin->distal) */
            w->origin_bias[k] = v_madd(st, w->origin_bias[p], w->to_distal[p], r_neg(st, rate2[p]));
        }
        /* the CoM accelerations are the outputs' only (forces_from_below and
         * mid_bone_moment, gm_outputs.c): the shank and the bodies above it;
         * the toes' and the foot's are not needed (set to 0) */
        if ((k != GM_TOES) && (k != GM_FOOT)) {
            w->com_bias[k] = v_madd(st, w->origin_bias[k], w->to_com[k], r_neg(st, rate2[k]));
            /* linear part in qdd plus the velocity-product part (com_bias) */
            w->com_acc[k] = v_add(st, v_madd_perp(st, origin_acc[k], w->to_com[k], d->qdd[2 + k]), w->com_bias[k]);
        } else {
            w->com_bias[k] = v2(R_ZERO, R_ZERO);
            w->com_acc[k] = v2(R_ZERO, R_ZERO);
        }
    }
}
