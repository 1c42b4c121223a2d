/*
 * gm_body.c — skeleton kinematics, mass matrix and generalised forces.
 * See gm_body.h for the coordinates. Every loop runs over the fixed number
 * of bodies; the chain order 0..5 lists parents before children.
 */
#include "gm_body.h"

#include "vec2.h"

#define RAD_TO_DEG RC(57.29577951308232)

void gm_kinematics(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    int32_t k;
    for (k = 0; k < GM_NB; ++k) {
        real_t phi_rate = d->qd[2 + k];
        int32_t p = m->parent[k];
        r_sincos(st, d->q[2 + k], &w->sn[k], &w->cs[k]);
        w->to_distal[k] = v_rot(st, w->cs[k], w->sn[k], &m->body[k].distal);
        w->to_com[k] = v_rot(st, w->cs[k], w->sn[k], &m->body[k].com);
        if (p < 0) {
            w->origin[k] = v2(d->q[0], d->q[1]);
            w->origin_vel[k] = v2(d->qd[0], d->qd[1]);
            w->origin_bias[k] = v2(R_ZERO, R_ZERO);
        } else {
            real_t prate = d->qd[2 + p];
            w->origin[k] = v_add(st, w->origin[p], w->to_distal[p]);
            w->origin_vel[k] = v_madd(st, w->origin_vel[p], v_perp(st, w->to_distal[p]), prate);
            /* centripetal term of the parent's rotation: -φ̇p² (origin->distal) */
            w->origin_bias[k] = v_madd(st, w->origin_bias[p], w->to_distal[p], r_neg(st, r_mul(st, prate, prate)));
        }
        w->com_bias[k] = v_madd(st, w->origin_bias[k], w->to_com[k], r_neg(st, r_mul(st, phi_rate, phi_rate)));
    }
}

void gm_point_world(num_status *st, const gm_model *m, const gm_data *d, int32_t k, const gm_point *p,
                    gm_vec *pos, gm_vec *vel, gm_vec *arm)
{
    const gm_work *w = &d->work;
    (void)m;
    *arm = v_rot(st, w->cs[k], w->sn[k], p);
    *pos = v_add(st, w->origin[k], *arm);
    *vel = v_madd(st, w->origin_vel[k], v_perp(st, *arm), d->qd[2 + k]);
}

void gm_mass_matrix(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_vec first_moment[GM_NB]; /* m_j C_j + m_sub_j D_j */
    gm_vec sub_bias[GM_NB];     /* Σ over strict descendants of m_k b_k */
    int32_t i;
    int32_t j;
    for (i = 0; i < GM_NQ; ++i) {
        for (j = 0; j < GM_NQ; ++j) {
            w->mass[i][j] = R_ZERO;
        }
        w->bias[i] = R_ZERO;
    }
    w->mass[0][0] = m->skeleton_mass_kg;
    w->mass[1][1] = m->skeleton_mass_kg;
    for (j = 0; j < GM_NB; ++j) {
        real_t mj = m->body[j].mass_kg;
        gm_vec s = v_add(st, v_scale(st, w->to_com[j], mj), v_scale(st, w->to_distal[j], m->subtree_mass_kg[j]));
        first_moment[j] = s;
        w->mass[0][2 + j] = r_neg(st, s.y);
        w->mass[2 + j][0] = w->mass[0][2 + j];
        w->mass[1][2 + j] = s.x;
        w->mass[2 + j][1] = s.x;
        w->mass[2 + j][2 + j] =
            r_add(st, m->body[j].inertia_kgm2,
                  r_add(st, r_mul(st, mj, v_dot(st, w->to_com[j], w->to_com[j])),
                        r_mul(st, m->subtree_mass_kg[j], v_dot(st, w->to_distal[j], w->to_distal[j]))));
    }
    for (i = 0; i < GM_NB; ++i) {
        for (j = 0; j < GM_NB; ++j) {
            if (m->ancestor[i][j]) {
                real_t v = v_dot(st, w->to_distal[i], first_moment[j]);
                w->mass[2 + i][2 + j] = v;
                w->mass[2 + j][2 + i] = v;
            }
        }
    }
    /* velocity-product forces: C = Σ_k m_k J_kᵀ b_k */
    for (j = 0; j < GM_NB; ++j) {
        sub_bias[j] = v2(R_ZERO, R_ZERO);
    }
    for (j = GM_NB - 1; j >= 0; --j) { /* children before parents */
        int32_t p = m->parent[j];
        gm_vec mb = v_scale(st, w->com_bias[j], m->body[j].mass_kg);
        w->bias[0] = r_add(st, w->bias[0], mb.x);
        w->bias[1] = r_add(st, w->bias[1], mb.y);
        w->bias[2 + j] = r_add(st, v_cross(st, w->to_com[j], mb), v_cross(st, w->to_distal[j], sub_bias[j]));
        if (p >= 0) {
            sub_bias[p] = v_add(st, sub_bias[p], v_add(st, mb, sub_bias[j]));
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

void gm_apply_joint_torque(num_status *st, gm_data *d, const gm_joint_params *j, real_t torque_nm)
{
    gm_work *w = &d->work;
    real_t t_abs = (j->sign < 0) ? r_neg(st, torque_nm) : torque_nm;
    w->force[2 + j->child] = r_add(st, w->force[2 + j->child], t_abs);
    w->force[2 + j->parent] = r_sub(st, w->force[2 + j->parent], t_abs);
}

void gm_com_accelerations(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_vec origin_acc[GM_NB];
    int32_t k;
    for (k = 0; k < GM_NB; ++k) {
        int32_t p = m->parent[k];
        if (p < 0) {
            origin_acc[k] = v2(d->qdd[0], d->qdd[1]);
        } else {
            origin_acc[k] = v_madd(st, origin_acc[p], v_perp(st, w->to_distal[p]), d->qdd[2 + p]);
        }
        /* linear part in q̈ plus the velocity-product part (com_bias) */
        w->com_acc[k] = v_add(st, v_madd(st, origin_acc[k], v_perp(st, w->to_com[k]), d->qdd[2 + k]), w->com_bias[k]);
    }
}

real_t gm_joint_angle_deg(num_status *st, const gm_data *d, const gm_joint_params *j)
{
    real_t rel = r_mul(st, r_sub(st, d->q[2 + j->child], d->q[2 + j->parent]), RAD_TO_DEG);
    return (j->sign < 0) ? r_sub(st, j->offset_deg, rel) : r_add(st, j->offset_deg, rel);
}

real_t gm_joint_rate_dps(num_status *st, const gm_data *d, const gm_joint_params *j)
{
    real_t rel = r_mul(st, r_sub(st, d->qd[2 + j->child], d->qd[2 + j->parent]), RAD_TO_DEG);
    return (j->sign < 0) ? r_neg(st, rel) : rel;
}
