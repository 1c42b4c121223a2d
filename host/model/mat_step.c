/*
 * mat_step.c — a mat layer's stability at the model's step (mat_step.h).
 */
#include "mat_step.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>

#include "ini.h"

static const char *const integrator_names[2] = { "the drop model's semi-implicit Euler",
                                                  "the gymnast model's Runge-Kutta" };

/* semi-implicit Euler on m x'' + c x' + k x = 0 with w2 = k h^2 / m,
 * d = c h / m: the map (x, h v) -> (x', h v') is [[1 - w2, 1 - d], [-w2,
 * 1 - d]], trace 2 - w2 - d, determinant 1 - d */
static double euler_growth(double w2, double d)
{
    double complex half_trace = 0.5 * (2.0 - w2 - d);
    double complex root = csqrt(half_trace * half_trace - (1.0 - d));
    return fmax(cabs(half_trace + root), cabs(half_trace - root));
}

/* classical RK4's amplification of y' = lambda y at z = lambda h */
static double rk4_factor(double complex z)
{
    return cabs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
}

/* classical RK4 on the same: |R(z)| at z = lambda h for both roots of
 * lambda^2 + (c/m) lambda + k/m = 0, i.e. z^2 + d z + w2 = 0 */
static double rk4_growth(double w2, double d)
{
    double complex root = csqrt(0.25 * d * d - w2);
    return fmax(rk4_factor(-0.5 * d + root), rk4_factor(-0.5 * d - root));
}

mat_step_check mat_step_worst(int n_springs, const int *law, const double *k_n_per_m, const double *damping,
                              const double *mass_kg, double dt_s, int integrator)
{
    mat_step_check c = { -1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    int i;
    for (i = 0; i + 1 < n_springs; ++i) {
        double k = k_n_per_m[i] + k_n_per_m[i + 1];
        double cv = (law[i] == 1 ? damping[i] : 0.0) + (law[i + 1] == 1 ? damping[i + 1] : 0.0);
        double w2, d, g;
        if (!(mass_kg[i] > 0.0)) {
            continue; /* refused where the mat is read (a layer's mass is at least 0.01 kg) */
        }
        w2 = k * dt_s * dt_s / mass_kg[i];
        d = cv * dt_s / mass_kg[i];
        g = integrator == MAT_STEP_RK4 ? rk4_growth(w2, d) : euler_growth(w2, d);
        if (c.layer < 0 || g > c.growth) {
            c.layer = i;
            c.growth = g;
            c.omega_dt = sqrt(w2);
            c.damping_dt = d;
            c.mass_kg = mass_kg[i];
            c.k_n_per_m = k;
            c.c_ns_per_m = cv;
        }
    }
    return c;
}

/* a growth within rounding of 1 (an undamped layer well inside the limit
 * has exactly |mu| = 1) is no growth */
#define MAT_STEP_GROWS(g) ((g) > 1.0 + 1e-9)

void mat_step_describe(const mat_step_check *c, int integrator, char *buf, size_t n)
{
    if (n == 0) {
        return;
    }
    buf[0] = '\0';
    if (c->layer < 0 || !MAT_STEP_GROWS(c->growth)) {
        return;
    }
    snprintf(buf, n,
             "mat layer %d (%.3g kg on springs of %.3g N/m and %.3g N s/m of linear damping together) grows "
             "x%.3g a step under %s (omega dt %.3g, c dt / m %.3g): raise its mass or soften its springs",
             c->layer, c->mass_kg, c->k_n_per_m, c->c_ns_per_m, c->growth,
             integrator_names[integrator == MAT_STEP_RK4], c->omega_dt, c->damping_dt);
}

int mat_step_ini_check(struct ini_doc *d, const char *sec, int n_springs, const int *law, const double *k_n_per_m,
                       const double *damping, const double *mass_kg, double dt_s, int integrator)
{
    mat_step_check c = mat_step_worst(n_springs, law, k_n_per_m, damping, mass_kg, dt_s, integrator);
    char why[300];
    char key[INI_NAME_MAX];
    const ini_entry *e;
    mat_step_describe(&c, integrator, why, sizeof why);
    if (why[0] == '\0') {
        return 0;
    }
    snprintf(key, sizeof key, "layer.%d.mass_kg", c.layer);
    e = ini_find(d, sec, key);
    ini_error(d, e ? e->line : 0, "[%s] %s: at the model's step of %g s its numbers would not be the model's", sec,
              why, dt_s);
    return 1;
}
