/*
 * mat_step.c — the mat chain's step bound (mat_step.h).
 */
#include "mat_step.h"

#include <math.h>
#include <stdio.h>

mat_step_check mat_step_worst(int n_springs, const double *k_n_per_m, const double *mass_kg, double dt_s)
{
    mat_step_check c = { -1, 0.0, 0.0, 0.0, 0.0 };
    int i;
    for (i = 0; i + 1 < n_springs; ++i) {
        double w;
        if (!(mass_kg[i] > 0.0)) {
            continue; /* refused where the mat is read (a layer's mass is at least 0.01 kg) */
        }
        w = sqrt((k_n_per_m[i] + k_n_per_m[i + 1]) / mass_kg[i]) * dt_s;
        if (w > c.omega_dt) {
            c.layer = i;
            c.omega_dt = w;
            c.mass_kg = mass_kg[i];
            c.k_below_n_per_m = k_n_per_m[i];
            c.k_above_n_per_m = k_n_per_m[i + 1];
        }
    }
    return c;
}

void mat_step_describe(const mat_step_check *c, double limit, const char *integrator, char *buf, size_t n)
{
    if (n == 0) {
        return;
    }
    buf[0] = '\0';
    if (c->layer < 0 || !(c->omega_dt > limit)) {
        return;
    }
    snprintf(buf, n,
             "mat layer %d (%.3g kg between springs of %.3g and %.3g N/m) oscillates at omega dt >= %.3g, beyond "
             "the %.3g at which %.40s is stable: raise its mass or soften its springs",
             c->layer, c->mass_kg, c->k_below_n_per_m, c->k_above_n_per_m, c->omega_dt, limit, integrator);
}
