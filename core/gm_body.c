/*
 * gm_body.c — skeleton kinematics, mass matrix and generalised forces.
 * See gm_body.h for the coordinates. Every loop runs over the fixed number
 * of bodies; the chain order 0..5 lists parents before children.
 */
#include "gm_body.h"

#include "vec2.h"

/* ---- kinematics and mass matrix: guarded bodies (issue 14, third pass) -- *
 *
 * Both are written once with a compile-time-constant chk (real.h, "Guarded
 * bodies") and run unchecked when the state lies in the box below and
 * gm_body_box_derive proved the bounds for the model's constants
 * (m->drv.body_fast); otherwise checked. Inside the box no checked
 * operation could fire, so both forms give the same bits.
 *
 * Box (gm_body.h): |x|, |y| <= GM_BODY_BOX_POS_M, |φk| <= GM_BODY_BOX_ANGLE,
 * |ẋ|, |ẏ| <= GM_BODY_BOX_VEL_MPS, |φ̇k| <= GM_BODY_BOX_RATE. With L, S, C
 * the largest |u| + |v| of the bodies' distal vectors, first moments and
 * CoMs (body frame), NB = 6 bodies, BW = the rate box:
 *   the rotations' unit products are at most their |u|, |v|; their sums
 *   (to_distal, first_moment, to_com) at most L, S, C;
 *   origin <= BP + NB L (a chain of at most NB - 1 distal vectors), each
 *   partial sum too; the perp products <= L BW, origin_vel <= BV + NB L BW;
 *   joint angle: φc - φp <= 2 BA, times 180/π <= 2 BA 57.3, plus the offset
 *   (|offset| <= the derive's bound) <= 2 BA 57.3 + |offset|; joint rate
 *   <= 2 BW 57.3;
 *   mass matrix: φ̇² <= BW², -s.y <= S, s w2 <= S BW², bias[0], bias[1]
 *   (sums of NB) <= NB S BW²; D x s, D . s: products <= L S, results <=
 *   2 L S, times φ̇² <= 2 L S BW², bias[2 + i] (at most NB - 1 terms) <=
 *   NB 2 L S BW². */

#if defined(__GNUC__)
#define BODY_INLINE static inline __attribute__((always_inline))
#else
#define BODY_INLINE static inline
#endif

/* the box of the state (both bodies read q and qd only) */
static int body_in_box(const gm_model *m, const gm_data *d, int with_q)
{
    int ok = m->drv.body_fast && r_within(d->qd[0], GM_BODY_BOX_VEL_MPS) && r_within(d->qd[1], GM_BODY_BOX_VEL_MPS);
    int32_t k;
    if (with_q) {
        ok = ok && r_within(d->q[0], GM_BODY_BOX_POS_M) && r_within(d->q[1], GM_BODY_BOX_POS_M);
    }
    LM_UNROLL
    for (k = 0; k < GM_NB; ++k) {
        ok = ok && r_within(d->qd[2 + k], GM_BODY_BOX_RATE);
        if (with_q) {
            ok = ok && r_within(d->q[2 + k], GM_BODY_BOX_ANGLE);
        }
    }
    return ok;
}

BODY_INLINE void kinematics_k(const gm_model *m, gm_data *d, int chk)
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
        w->to_distal[k] = v_rot_k(st, w->cs[k], w->sn[k], &m->body[k].distal, chk);
        w->first_moment[k] = v_rot_k(st, w->cs[k], w->sn[k], &m->drv.first_moment_body[k], chk);
        /* every stage: the outputs' stage CoM (gm_outputs_stage, issue 17) */
        w->to_com[k] = v_rot_k(st, w->cs[k], w->sn[k], &m->body[k].com, chk);
        if (p < 0) {
            w->origin[k] = v2(d->q[0], d->q[1]);
            w->origin_vel[k] = v2(d->qd[0], d->qd[1]);
        } else {
            w->origin[k] = v_add_k(st, w->origin[p], w->to_distal[p], chk);
            w->origin_vel[k] = v_madd_perp_k(st, w->origin_vel[p], w->to_distal[p], d->qd[2 + p], chk);
        }
    }
    LM_UNROLL
    for (k = 0; k <= GM_NJ; ++k) {
        const gm_joint_params *jp = (k < GM_NJ) ? &m->joint[k] : &m->mp_joint;
        w->joint_deg[k] = gm_joint_angle_deg_k(st, d, jp, chk);
        w->joint_dps[k] = gm_joint_rate_dps_k(st, d, jp, chk);
    }
}

void gm_kinematics(const gm_model *m, gm_data *d)
{
    if (body_in_box(m, d, 1)) {
        kinematics_k(m, d, 0);
    } else {
        kinematics_k(m, d, 1);
    }
}

void gm_kinematics_checked(const gm_model *m, gm_data *d)
{
    kinematics_k(m, d, 1);
}

BODY_INLINE void mass_matrix_k(const gm_model *m, gm_data *d, int chk)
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
        w2[j] = R_MUL_K(chk, st, d->qd[2 + j], d->qd[2 + j]);
        w->mass[0][2 + j] = R_NEG_K(chk, st, s.y);
        w->mass[2 + j][0] = w->mass[0][2 + j];
        w->mass[1][2 + j] = s.x;
        w->mass[2 + j][1] = s.x;
        w->mass[2 + j][2 + j] = m->drv.mass_diag[j];
        w->bias[0] = R_SUB_K(chk, st, w->bias[0], R_MUL_K(chk, st, s.x, w2[j]));
        w->bias[1] = R_SUB_K(chk, st, w->bias[1], R_MUL_K(chk, st, s.y, w2[j]));
        w->bias[2 + j] = R_ZERO;
    }
    LM_UNROLL
    for (i = 0; i < GM_NB; ++i) {
        LM_UNROLL
        for (j = i + 1; j < GM_NB; ++j) {
            /* (bodies are numbered parents first: an ancestor has the lower index) */
            real_t v = R_ZERO;
            if (m->ancestor[i][j]) {
                real_t x = v_cross_k(st, w->to_distal[i], w->first_moment[j], chk);
                v = v_dot_k(st, w->to_distal[i], w->first_moment[j], chk);
                w->bias[2 + i] = R_SUB_K(chk, st, w->bias[2 + i], R_MUL_K(chk, st, x, w2[j]));
                w->bias[2 + j] = R_ADD_K(chk, st, w->bias[2 + j], R_MUL_K(chk, st, x, w2[i]));
            }
            w->mass[2 + i][2 + j] = v;
            w->mass[2 + j][2 + i] = v;
        }
    }
}

void gm_mass_matrix(const gm_model *m, gm_data *d)
{
    /* (the first moments and distal vectors it reads are gm_kinematics's,
     * within S and L whichever form computed them: they are rotations) */
    if (body_in_box(m, d, 0)) {
        mass_matrix_k(m, d, 0);
    } else {
        mass_matrix_k(m, d, 1);
    }
}

void gm_mass_matrix_checked(const gm_model *m, gm_data *d)
{
    mass_matrix_k(m, d, 1);
}

/* |u| + |v| of a point */
static real_t uv_sum(num_status *st, const gm_point *p)
{
    return r_add(st, r_abs(st, p->u_m), r_abs(st, p->v_m));
}

/* the range proof of the two bodies above (their bounds, line for line):
 * 1 if every bound is at most 2^28 (r_proof_holds) */
int32_t gm_body_box_derive(const gm_model *m)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    real_t worst = R_ZERO;
    real_t l = R_ZERO;
    real_t s = R_ZERO;
    real_t c = R_ZERO;
    real_t off = R_ZERO;
    real_t nb = r_from_int(GM_NB);
    real_t bw2;
    int32_t k;
    for (k = 0; k < GM_NB; ++k) {
        l = r_max(l, uv_sum(st, &m->body[k].distal));
        s = r_max(s, uv_sum(st, &m->drv.first_moment_body[k]));
        c = r_max(c, uv_sum(st, &m->body[k].com));
        r_proof_keep(&worst, r_abs(st, m->drv.mass_diag[k]));
    }
    for (k = 0; k <= GM_NJ; ++k) {
        off = r_max(off, r_abs(st, (k < GM_NJ) ? m->joint[k].offset_deg : m->mp_joint.offset_deg));
    }
    r_proof_keep(&worst, l);
    r_proof_keep(&worst, s);
    r_proof_keep(&worst, c);
    r_proof_keep(&worst, off);
    r_proof_keep(&worst, r_abs(st, m->skeleton_mass_kg));
    r_proof_keep(&worst, r_add(st, GM_BODY_BOX_POS_M, r_mul(st, nb, l)));
    r_proof_keep(&worst, r_mul(st, l, GM_BODY_BOX_RATE));
    r_proof_keep(&worst, r_add(st, GM_BODY_BOX_VEL_MPS, r_mul(st, r_mul(st, nb, l), GM_BODY_BOX_RATE)));
    r_proof_keep(&worst, r_add(st, r_mul(st, r_mul_i(st, GM_BODY_BOX_ANGLE, 2), RC(57.3)), off));
    r_proof_keep(&worst, r_mul(st, r_mul_i(st, GM_BODY_BOX_RATE, 2), RC(57.3)));
    bw2 = r_proof_keep(&worst, r_mul(st, GM_BODY_BOX_RATE, GM_BODY_BOX_RATE));
    r_proof_keep(&worst, r_mul(st, r_mul(st, nb, s), bw2));
    r_proof_keep(&worst, r_mul(st, r_mul_i(st, r_mul(st, l, s), 2), bw2));
    r_proof_keep(&worst, r_mul(st, r_mul(st, nb, r_mul_i(st, r_mul(st, l, s), 2)), bw2));
    /* the CoM accelerations (above gm_com_accelerations) */
    r_proof_keep(&worst, r_mul(st, l, GM_BODY_BOX_ALPHA));
    r_proof_keep(&worst, r_mul(st, c, GM_BODY_BOX_ALPHA));
    r_proof_keep(&worst, r_add(st, GM_BODY_BOX_ACC_MPS2, r_mul(st, r_mul(st, nb, l), GM_BODY_BOX_ALPHA)));
    r_proof_keep(&worst, r_mul(st, l, bw2));
    r_proof_keep(&worst, r_mul(st, c, bw2));
    r_proof_keep(&worst, r_mul(st, r_mul(st, nb, l), bw2));
    r_proof_keep(&worst, r_add(st, r_mul(st, r_mul(st, nb, l), bw2), r_mul(st, c, bw2)));
    r_proof_keep(&worst, r_add(st, r_add(st, GM_BODY_BOX_ACC_MPS2, r_mul(st, r_add(st, r_mul(st, nb, l), c), GM_BODY_BOX_ALPHA)),
                        r_add(st, r_mul(st, r_mul(st, nb, l), bw2), r_mul(st, c, bw2))));
    return r_proof_holds(&scratch, worst);
}


#if defined(__arm__)
/* out of line on the Cortex-M (the host has it inline: gm_body.h) */
void gm_apply_point_force(num_status *st, const gm_model *m, gm_data *d, int32_t k, gm_vec arm, gm_vec f)
{
    gm_apply_point_force_in(st, m, d, k, arm, f);
}
#endif

/* CoM accelerations: a guarded body too (issue 14, third pass), unchecked
 * when body_fast and the rates and accelerations lie in the box
 * |φ̇k| <= GM_BODY_BOX_RATE (BW), |ẍ|, |ÿ| <= GM_BODY_BOX_ACC_MPS2 (BA0),
 * |φ̈k| <= GM_BODY_BOX_ALPHA (BAA); to_distal and to_com are rotations of
 * model constants, at most L and C whichever form computed them. Bounds:
 * φ̇² <= BW²; origin_acc (a chain of at most NB perp products <= L BAA) <=
 * BA0 + NB L BAA; origin_bias <= NB L BW² (its terms -φ̇² D <= L BW²);
 * com_bias <= NB L BW² + C BW²; com_acc <= BA0 + (NB L + C) BAA + NB L BW²
 * + C BW² (gm_body_box_derive checks them). */
BODY_INLINE void com_accelerations_k(const gm_model *m, gm_data *d, int chk)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    /* zeroed, though every entry is written before it is read (a parent
     * precedes its children: gm_model_derive's constant table): gcc -fanalyzer cannot
     * see that order (it flagged origin_acc[p] in the double build once
     * r_within became fabs, issue 14's seventh pass); measured +44 x86
     * fixed, +64 double, +364 Cortex-M4 instructions a step */
    gm_vec origin_acc[GM_NB] = { { R_ZERO, R_ZERO } };
    real_t rate2[GM_NB]; /* φ̇k², once per body (each is its own and its children's) */
    int32_t k;
    for (k = 0; k < GM_NB; ++k) {
        rate2[k] = R_MUL_K(chk, st, d->qd[2 + k], d->qd[2 + k]);
    }
    for (k = 0; k < GM_NB; ++k) {
        int32_t p = m->parent[k];
        if (p < 0) {
            origin_acc[k] = v2(d->qdd[0], d->qdd[1]);
            w->origin_bias[k] = v2(R_ZERO, R_ZERO);
        } else {
            origin_acc[k] = v_madd_perp_k(st, origin_acc[p], w->to_distal[p], d->qdd[2 + p], chk);
            /* centripetal term of the parent's rotation: -phidot_p^2 (origin->distal) */
            w->origin_bias[k] = v_add_k(st, w->origin_bias[p],
                                        v_scale_k(st, w->to_distal[p], R_NEG_K(chk, st, rate2[p]), chk), chk);
        }
        /* the CoM accelerations are the outputs' only (forces_from_below and
         * mid_bone_moment, gm_outputs.c): the shank and the bodies above it;
         * the toes' and the foot's are not needed (set to 0) */
        if ((k != GM_TOES) && (k != GM_FOOT)) {
            w->com_bias[k] = v_add_k(st, w->origin_bias[k],
                                     v_scale_k(st, w->to_com[k], R_NEG_K(chk, st, rate2[k]), chk), chk);
            /* linear part in qdd plus the velocity-product part (com_bias) */
            w->com_acc[k] =
                v_add_k(st, v_madd_perp_k(st, origin_acc[k], w->to_com[k], d->qdd[2 + k], chk), w->com_bias[k], chk);
        } else {
            w->com_bias[k] = v2(R_ZERO, R_ZERO);
            w->com_acc[k] = v2(R_ZERO, R_ZERO);
        }
    }
}

void gm_com_accelerations(const gm_model *m, gm_data *d)
{
    int ok = m->drv.body_fast && r_within(d->qdd[0], GM_BODY_BOX_ACC_MPS2) && r_within(d->qdd[1], GM_BODY_BOX_ACC_MPS2);
    int32_t k;
    LM_UNROLL
    for (k = 0; k < GM_NB; ++k) {
        ok = ok && r_within(d->qd[2 + k], GM_BODY_BOX_RATE) && r_within(d->qdd[2 + k], GM_BODY_BOX_ALPHA);
    }
    if (ok) {
        com_accelerations_k(m, d, 0);
    } else {
        com_accelerations_k(m, d, 1);
    }
}

void gm_com_accelerations_checked(const gm_model *m, gm_data *d)
{
    com_accelerations_k(m, d, 1);
}
