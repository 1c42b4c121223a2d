/*
 * gm_joints.c — the passive joint torques: the range-of-motion stops at the
 * five joints (a guarded body) and the MP joint's spring-damper.
 *
 * Each adds its generalised forces to work->force (skeleton) and books the
 * power of what it does that is not elastic or gravitational (gm_forces.h).
 */
#include "gm_forces.h"

#include "gm_body.h"
#include "vec2.h"

#define DEG_TO_RAD RC(0.017453292519943295)

#if defined(__GNUC__)
#define LIMIT_INLINE static inline __attribute__((always_inline))
#else
#define LIMIT_INLINE static inline
#endif

/* ---- joint range stops: a guarded body (issue 14, third pass) ---------- *
 *
 * Each stop runs in the chk form of real.h ("Guarded bodies"): unchecked
 * when its joint's angle and rate lie in the box |angle| <=
 * GM_LIMIT_BOX_DEG, |rate| <= GM_LIMIT_BOX_DPS and gm_limits_box_derive
 * proved the bounds for the model's constants (m->drv.limits_fast),
 * otherwise checked; the accumulators shared with other forces
 * (work.power_passive_w, gm_apply_joint_torque) stay checked. With BA, BR
 * the box, LMIN, LMAX, K, C the largest |limit_min|, |limit_max|,
 * stiffness and damper (either side): angle - limit <= BA + LMIN (BA +
 * LMAX), pen <= PEN = 2 BA + LMIN + LMAX; |pen| / 2 and fade in [0, 1]
 * (clamped); c fade <= C (a unit multiply); damp <= C BR; k pen <= K PEN;
 * t <= K PEN + C BR; the power's damp π/180 <= C BR, times the rate <=
 * C BR^2. */
LIMIT_INLINE void limit_stop_k(const gm_model *m, gm_data *d, int32_t j, int chk)
{
    num_status *st = &d->num;
    const gm_joint_params *jp = (j < GM_NJ) ? &m->joint[j] : &m->mp_joint;
    real_t angle = d->work.joint_deg[j];
    real_t rate = d->work.joint_dps[j];
    /* signed penetration past the nearer limit (0 inside the range);
     * both sides are computed every time, so the cost is constant */
    real_t below = r_min(R_SUB_K(chk, st, angle, m->limit_min_deg[j]), R_ZERO);
    real_t above = r_max(R_SUB_K(chk, st, angle, m->limit_max_deg[j]), R_ZERO);
    real_t pen = R_ADD_K(chk, st, below, above);
    /* the damper fades in over the first 2° past the limit, so meeting
     * the stop at speed is not an impulse the fixed step cannot follow */
    real_t fade = r_min(r_mul_unit(st, (pen < R_ZERO) ? R_NEG_K(chk, st, pen) : pen, RC(0.5)), R_ONE);
    real_t c = (pen > R_ZERO) ? m->limit_c_max_nms_per_deg[j] : m->limit_c_nms_per_deg[j];
    /* fade is clamped to [0, 1]: a unit multiply (no test) */
    real_t damp = R_MUL_K(chk, st, r_mul_unit(st, c, fade), rate);
    real_t t = R_NEG_K(chk, st, R_ADD_K(chk, st, R_MUL_K(chk, st, m->limit_k_nm_per_deg[j], pen), damp));
    d->work.limit_torque[j] = t;
    /* the damper's power −c f ω² (N·m × °/s × π/180 = W) */
    d->work.power_passive_w =
        r_sub(st, d->work.power_passive_w, R_MUL_K(chk, st, r_mul_unit(st, damp, DEG_TO_RAD), rate));
    gm_apply_joint_torque(st, d, jp, t);
}

LIMIT_INLINE void force_limits_k(const gm_model *m, gm_data *d, int guarded)
{
    int32_t j;
    LM_UNROLL
    for (j = 0; j <= GM_NJ; ++j) {
        if (guarded && m->drv.limits_fast && r_within(d->work.joint_deg[j], GM_LIMIT_BOX_DEG) &&
            r_within(d->work.joint_dps[j], GM_LIMIT_BOX_DPS)) {
            limit_stop_k(m, d, j, 0);
        } else {
            limit_stop_k(m, d, j, 1);
        }
    }
}

void gm_force_limits(const gm_model *m, gm_data *d)
{
    force_limits_k(m, d, 1);
}

void gm_force_limits_checked(const gm_model *m, gm_data *d)
{
    force_limits_k(m, d, 0);
}

/* the range proof of the stops' unchecked form (the bounds above): 1 if
 * every bound is at most 2^28 */
int32_t gm_limits_box_derive(const gm_model *m)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    real_t worst = R_ZERO;
    real_t lmin = R_ZERO;
    real_t lmax = R_ZERO;
    real_t k = R_ZERO;
    real_t c = R_ZERO;
    real_t pen;
    int32_t j;
    for (j = 0; j <= GM_NJ; ++j) {
        lmin = r_max(lmin, r_abs(st, m->limit_min_deg[j]));
        lmax = r_max(lmax, r_abs(st, m->limit_max_deg[j]));
        k = r_max(k, r_abs(st, m->limit_k_nm_per_deg[j]));
        c = r_max(c, r_max(r_abs(st, m->limit_c_nms_per_deg[j]), r_abs(st, m->limit_c_max_nms_per_deg[j])));
    }
    worst = r_max(worst, r_max(r_max(lmin, lmax), r_max(k, c)));
    worst = r_max(worst, r_add(st, GM_LIMIT_BOX_DEG, r_max(lmin, lmax)));
    pen = r_add(st, r_add(st, r_mul_i(st, GM_LIMIT_BOX_DEG, 2), lmin), lmax);
    worst = r_max(worst, pen);
    worst = r_max(worst, r_mul(st, c, GM_LIMIT_BOX_DPS));
    worst = r_max(worst, r_mul(st, k, pen));
    worst = r_max(worst, r_add(st, r_mul(st, k, pen), r_mul(st, c, GM_LIMIT_BOX_DPS)));
    worst = r_max(worst, r_mul(st, r_mul(st, c, GM_LIMIT_BOX_DPS), GM_LIMIT_BOX_DPS));
    return r_proof_holds(&scratch, worst);
}

void gm_force_mp(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    real_t angle = d->work.joint_deg[GM_NJ];
    real_t rate = d->work.joint_dps[GM_NJ];
    real_t rate_rad = r_mul_unit(st, rate, DEG_TO_RAD);
    /* T = -k θ - r ω about the neutral angle, in N·m with θ, ω in rad */
    real_t damp = r_mul(st, m->mp_damping_nms_per_rad, rate_rad);
    real_t t = r_neg(st, r_add(st, r_mul(st, m->mp_stiffness_nm_per_rad, r_mul_unit(st, r_sub(st, angle, m->mp_rest_deg), DEG_TO_RAD)),
                               damp));
    d->work.power_passive_w = r_sub(st, d->work.power_passive_w, r_mul(st, damp, rate_rad));
    if (m->hold_nm_per_rad > R_ZERO) {
        /* test fixture: hold the MP too (gm_model.h) */
        /* the toes are light (0.3 g m^2): a softer hold keeps the step stable */
        real_t hold = r_add(st, r_mul(st, RC(1000.0), r_mul_unit(st, r_sub(st, angle, m->mp_rest_deg), DEG_TO_RAD)),
                            r_mul_unit(st, rate_rad, RC(0.05)));
        t = r_sub(st, t, hold);
        /* a fixture, not part of the body: its power counts as put in */
        d->work.power_active_w = r_sub(st, d->work.power_active_w, r_mul(st, hold, rate_rad));
    }
    d->work.mp_torque = t;
    gm_apply_joint_torque(st, d, &m->mp_joint, t);
}
