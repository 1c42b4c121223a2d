/*
 * sens.c — ±step sensitivity of the peak plate force. See sens.h.
 */
#include "sens.h"

#include <math.h>
#include <string.h>

double sens_pct(double peak_n, double base_n)
{
    return (base_n != 0.0) ? 100.0 * (peak_n - base_n) / base_n : 0.0;
}

/* Run s in both builds; store the % change against the base peaks. */
static void run_pair(const drop_spec *s, const double base[2], double out[2], uint32_t *flags)
{
    drop_result q;
    drop_result d;
    drop_run_q(s, &q, NULL, NULL);
    drop_run_d(s, &d, NULL, NULL);
    *flags |= q.num_flags;
    out[SENS_FIXED] = sens_pct(q.peak_vert_n, base[SENS_FIXED]);
    out[SENS_DOUBLE] = sens_pct(d.peak_vert_n, base[SENS_DOUBLE]);
}

/* which parameters a variant scales */
enum { VARY_STIFFNESS, VARY_DAMPING, VARY_ALL };

static drop_spec scaled(const drop_spec *base, int what, int spring, double factor)
{
    drop_spec s = *base;
    int i;
    for (i = 0; i < s.n_springs; ++i) {
        if ((what == VARY_STIFFNESS || what == VARY_ALL) && (what == VARY_ALL || i == spring)) {
            s.stiffness_n_per_m[i] *= factor;
        }
        if ((what == VARY_DAMPING || what == VARY_ALL) && (what == VARY_ALL || i == spring)) {
            s.damping[i] *= factor;
        }
    }
    return s;
}

static void vary(const drop_spec *base, int what, int spring, double step, const double base_peak[2],
                 sens_pair *out, uint32_t *flags)
{
    drop_spec s = scaled(base, what, spring, 1.0 + step);
    run_pair(&s, base_peak, out->plus_pct, flags);
    s = scaled(base, what, spring, 1.0 - step);
    run_pair(&s, base_peak, out->minus_pct, flags);
}

/* keep in `largest` whichever of it and `p` changes the peak most, per sign
 * and build */
static void keep_largest(sens_pair *largest, const sens_pair *p, int first)
{
    int b;
    for (b = 0; b < 2; ++b) {
        if (first || fabs(p->plus_pct[b]) > fabs(largest->plus_pct[b])) {
            largest->plus_pct[b] = p->plus_pct[b];
        }
        if (first || fabs(p->minus_pct[b]) > fabs(largest->minus_pct[b])) {
            largest->minus_pct[b] = p->minus_pct[b];
        }
    }
}

int ch3_sens_run(const drop_spec *base, double step, sens_result *out)
{
    drop_result q;
    drop_result d;
    int i;
    int runs = 1; /* model set-ups run, each in both builds */
    memset(out, 0, sizeof *out);
    out->n_springs = base->n_springs;
    out->step = step;
    drop_run_q(base, &q, NULL, NULL);
    drop_run_d(base, &d, NULL, NULL);
    out->fixed_flags |= q.num_flags;
    out->base_peak_n[SENS_FIXED] = q.peak_vert_n;
    out->base_peak_n[SENS_DOUBLE] = d.peak_vert_n;
    for (i = 0; i < base->n_springs && i < DROP_MAX_SPRINGS; ++i) {
        vary(base, VARY_STIFFNESS, i, step, out->base_peak_n, &out->stiffness[i], &out->fixed_flags);
        vary(base, VARY_DAMPING, i, step, out->base_peak_n, &out->damping[i], &out->fixed_flags);
        keep_largest(&out->largest, &out->stiffness[i], i == 0);
        keep_largest(&out->largest, &out->damping[i], 0);
        runs += 4;
    }
    vary(base, VARY_ALL, -1, step, out->base_peak_n, &out->all, &out->fixed_flags);
    return runs + 2;
}
