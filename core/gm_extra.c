/*
 * gm_extra.c — optional physics of the gymnast–mat model (gm_extra.h):
 * intrinsic joint damping and a series element at the foot contacts.
 * Off by default; off, nothing here runs.
 */
#include "gm_extra_forces.h"

#include "gm_body.h"

/* gm_extra.h sizes its arrays without seeing gm_model.h's constants */
typedef char gm_extra_sizes_match[((GM_NJ == 4) && (GM_NC == 3)) ? 1 : -1];

void gm_force_joint_damping(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    int32_t j;
    if (!m->extra.joint_damping_on) {
        return; /* a model constant: the cost does not depend on the data */
    }
    for (j = 0; j < GM_NJ; ++j) {
        /* c in N·m·s/°, ω in °/s: T in N·m, against the joint's motion */
        real_t rate = gm_joint_rate_dps(st, d, &m->joint[j]);
        real_t t = r_neg(st, r_mul(st, m->extra.joint_damping_nms_per_deg[j], rate));
        gm_apply_joint_torque(st, d, &m->joint[j], t);
        /* its power t ω (N·m × °/s × π/180 = W), gm_muscles.c */
        d->work.power_passive_w = r_add(st, d->work.power_passive_w, r_mul(st, r_mul_unit(st, t, RC(0.017453292519943295)), rate));
    }
}

real_t gm_series_pad_force(num_status *st, const gm_series_elem *e, real_t x_mm, real_t *slope)
{
    /* Horner in x² (x ≤ 30 mm, x² ≤ 900: every partial sum stays far
     * inside Q32.32, see gm_extra.h) */
    real_t x2 = r_mul(st, x_mm, x_mm);
    real_t p = r_add(st, r_mul(st, r_add(st, r_mul(st, r_add(st, r_mul(st, e->c7_n_per_mm7, x2), e->c5_n_per_mm5), x2),
                                       e->c3_n_per_mm3),
                              x2),
                     e->c1_n_per_mm);
    /* P' = c1 + 3 c3 x² + 5 c5 x⁴ + 7 c7 x⁶ */
    real_t dp = r_add(st, r_mul(st, r_add(st, r_mul(st, r_add(st, r_mul(st, r_mul_i(st, e->c7_n_per_mm7, 7), x2),
                                                           r_mul_i(st, e->c5_n_per_mm5, 5)),
                                                    x2),
                                           r_mul_i(st, e->c3_n_per_mm3, 3)),
                                  x2),
                      e->c1_n_per_mm);
    *slope = dp;
    return r_mul(st, p, x_mm);
}

real_t gm_series_contact_force(num_status *st, const gm_series_elem *e, const mat_spring *s, real_t z_m,
                               real_t zd_mps)
{
    real_t z_mm;
    real_t k_n_per_mm;
    real_t inv_k;
    real_t compl_sum;
    real_t x = R_ZERO;        /* pad compression, mm */
    real_t slope = R_ZERO;    /* dP/dx at x */
    real_t mat_share;         /* the mat spring's part of the non-pad compression */
    real_t rate_share;
    real_t zm;
    int32_t i;
    if (!e->on) {
        return mat_spring_force(st, s, z_m, zd_mps);
    }
    /* mm and N/mm: the pad's coefficients are in those units */
    z_mm = r_max(r_mul_i(st, z_m, 1000), R_ZERO);
    k_n_per_mm = r_mul_unit(st, s->stiffness_n_per_m, RC(0.001));
    inv_k = r_div(st, R_ONE, k_n_per_mm);
    compl_sum = r_add(st, inv_k, e->compliance_mm_per_n);
    if (e->has_pad) {
        /* h(x) = x + F(x)·(1/k + c) − Z is increasing; h(0) = −Z ≤ 0, with
         * F the pad's force. Bracket [0, min(Z, max)]: a pad pressed to its
         * limit stays there and the rest goes to the mat and the compliance.
         * Pass 0: elastic pad, F = P(x); its rate share gives the pad's
         * compression rate ẋ = share·Ż. Pass 1: F = P(x) + C x ẋ. */
        real_t xdot_mm_s = R_ZERO;
        int32_t pass;
        rate_share = R_ZERO;
        for (pass = 0; pass < 2; ++pass) {
            real_t lo = R_ZERO;
            real_t hi = r_min(z_mm, e->max_mm);
            real_t cx = r_mul(st, e->damping_n_s_per_mm2, xdot_mm_s); /* damper force per mm of x */
            for (i = 0; i < GM_SERIES_BISECT_STEPS; ++i) {
                real_t mid = r_mul_unit(st, r_add(st, lo, hi), RC(0.5));
                real_t dummy;
                real_t f = r_add(st, gm_series_pad_force(st, e, mid, &dummy), r_max(r_mul(st, cx, mid), R_ZERO));
                real_t h = r_sub(st, r_add(st, mid, r_mul(st, f, compl_sum)), z_mm);
                int32_t above = (h > R_ZERO);
                hi = above ? mid : hi;
                lo = above ? lo : mid;
            }
            x = r_mul_unit(st, r_add(st, lo, hi), RC(0.5));
            (void)gm_series_pad_force(st, e, x, &slope);
            /* the damper stiffens the pad dynamically by C ẋ */
            slope = r_add(st, slope, r_max(cx, R_ZERO));
            /* rate shares follow the compliances: 1/P' (pad), c, 1/k */
            rate_share = r_div(st, r_mul(st, inv_k, slope), r_add(st, R_ONE, r_mul(st, compl_sum, slope)));
            /* the pad's share of Ż = 1 − (c + 1/k)·(its share per 1/k) */
            xdot_mm_s = r_mul(st, r_mul_i(st, zd_mps, 1000),
                              r_sub(st, R_ONE, r_mul(st, rate_share, r_div(st, compl_sum, inv_k))));
        }
    } else {
        rate_share = r_div(st, inv_k, compl_sum);
    }
    /* what the pad does not take is shared by the compliance and the mat
     * spring in proportion to their compliances */
    mat_share = r_div(st, inv_k, compl_sum);
    zm = r_mul_unit(st, r_mul(st, r_sub(st, z_mm, x), mat_share), RC(0.001));
    /* out of contact (z <= 0) the spring sees the true, negative compression */
    zm = (z_m > R_ZERO) ? zm : z_m;
    return mat_spring_force(st, s, zm, r_mul(st, zd_mps, rate_share));
}
