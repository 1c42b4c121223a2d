/*
 * mat.c — landing-mat spring-dampers. See mat.h.
 */
#include "mat.h"


real_t mat_vert_surface_disp(const mat_vert *m, const mat_vert_state *s)
{
    int32_t top = m->n_springs - 2; /* index of the top layer mass */
    return (top >= 0) ? s->disp_m[top] : R_ZERO;
}

void mat_vert_spring_forces(num_status *st, const mat_vert *m, const mat_vert_state *s,
                            real_t top_disp_m, real_t top_vel_mps, real_t force_n[MAT_MAX_SPRINGS])
{
    int32_t i;
    real_t below_disp = R_ZERO; /* the ground */
    real_t below_vel = R_ZERO;
    for (i = 0; i < MAT_MAX_SPRINGS; ++i) {
        real_t above_disp;
        real_t above_vel;
        if (i >= m->n_springs) {
            force_n[i] = R_ZERO;
            continue;
        }
        if (i == m->n_springs - 1) {
            above_disp = top_disp_m;
            above_vel = top_vel_mps;
        } else {
            above_disp = s->disp_m[i];
            above_vel = s->vel_mps[i];
        }
        /* compression = how much the upper end has moved down relative to
         * the lower end */
        force_n[i] = mat_spring_force(st, &m->spring[i], r_sub(st, above_disp, below_disp),
                                      r_sub(st, above_vel, below_vel));
        below_disp = above_disp;
        below_vel = above_vel;
    }
}

void mat_vert_layer_accel(num_status *st, const mat_vert *m, const real_t force_n[MAT_MAX_SPRINGS],
                          real_t gravity_mps2, real_t accel_out[MAT_MAX_MASSES])
{
    int32_t i;
    for (i = 0; i < MAT_MAX_MASSES; ++i) {
        if (i < m->n_springs - 1) {
            /* pushed down by the spring above, up by the spring below */
            real_t net_down = r_sub(st, force_n[i + 1], force_n[i]);
            accel_out[i] = r_add(st, r_div(st, net_down, m->layer_mass_kg[i]), gravity_mps2);
        } else {
            accel_out[i] = R_ZERO;
        }
    }
}

void mat_vert_rest_state(num_status *st, const mat_vert *m, real_t gravity_mps2, mat_vert_state *out)
{
    int32_t i;
    real_t disp = R_ZERO;
    for (i = 0; i < MAT_MAX_MASSES; ++i) {
        out->disp_m[i] = R_ZERO;
        out->vel_mps[i] = R_ZERO;
    }
    /* At rest ż = 0 for both laws, so spring i carries the weight of the
     * layers above it: z_i = W_i / k_i. */
    for (i = 0; i < m->n_springs - 1; ++i) {
        real_t weight_above = R_ZERO;
        int32_t j;
        for (j = i; j < m->n_springs - 1; ++j) {
            weight_above = r_add(st, weight_above, r_mul(st, m->layer_mass_kg[j], gravity_mps2));
        }
        disp = r_add(st, disp, r_div(st, weight_above, m->spring[i].stiffness_n_per_m));
        out->disp_m[i] = disp;
    }
}

real_t mat_horiz_force(num_status *st, const mat_horiz *h, real_t x_m, real_t v_mps)
{
    return mat_horiz_force_k(st, h, x_m, v_mps, 1); /* (mat.h) */
}

real_t mat_horiz_energy(num_status *st, const mat_horiz *h, real_t x_m)
{
    /* |x| is at most a few cm: every power of it stays far inside Q32.32;
     * the large coefficients multiply first so the terms keep their
     * precision (as in mat_horiz_force) */
    real_t ax = r_abs(st, x_m);
    real_t x2 = r_mul(st, x_m, x_m);
    if (h->law == MAT_HLAW_POLY) {
        /* k1 |x|^3 / 3 + k2 x^4 / 4 + k3 |x|^5 / 5 */
        real_t p = r_dot2(st, r_dot2(st, r_mul_unit(st, h->k3, RC(0.2)), ax, h->k2, RC(0.25)), ax, h->k1, RC(1.0 / 3.0));
        return r_mul(st, r_mul(st, p, ax), x2);
    }
    if (h->law == MAT_HLAW_LINEAR) {
        return r_mul_unit(st, r_mul(st, h->k1, x2), RC(0.5));
    }
    if (h->law == MAT_HLAW_LINEAR_CUBIC) {
        /* k1 x^2 / 2 + k2 x^4 / 4 */
        return r_mul(st, r_dot2(st, r_mul_unit(st, h->k2, RC(0.25)), x2, h->k1, RC(0.5)), x2);
    }
    return R_ZERO;
}
