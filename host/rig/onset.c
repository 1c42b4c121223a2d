/*
 * onset.c — see onset.h.
 */
#include "onset.h"

#include <string.h>

#include "core/gm.h"
#include "host/model/plate_reading.h"
#include "stepper.h"

#define FIT_STEP_S 2e-5 /* the scan's step, 0.02 ms: far below the model's 0.5 ms */

void rig_onset_compute(const gm_model *m, gm_data *scratch, int n_steps, rig_onset *out)
{
    int from_ramp[GM_NM];
    int k;
    memset(out, 0, sizeof *out);
    for (k = 0; k < GM_NM; ++k) {
        from_ramp[k] = 1; /* the first ms are the mat's and the impact's, not the muscles' */
    }
    if (n_steps > RIG_ONSET_MAX) {
        n_steps = RIG_ONSET_MAX;
    }
    gm_init(m, scratch);
    out->dt_s = r_to_double(m->dt_s);
    for (k = 0; k < n_steps; ++k) {
        rig_model_step(m, scratch, from_ramp); /* outputs of time k dt */
        out->fz_n[k] = plate_reading_fz_n(r_to_double(scratch->out.grf_vert_n));
    }
    out->n = n_steps;
}

/* the table at time tau_s from the contact: 0 before it, linear between steps */
static double table_at(const rig_onset *o, double tau_s)
{
    double x;
    int i;
    if (tau_s <= 0.0) {
        return 0.0;
    }
    x = tau_s / o->dt_s;
    i = (int)x;
    if (i >= o->n - 1) {
        return o->fz_n[o->n - 1];
    }
    return o->fz_n[i] + (x - (double)i) * (o->fz_n[i + 1] - o->fz_n[i]);
}

double rig_onset_fit_s(const rig_onset *o, const double *fz_n, const double *before_s, int n, double max_s)
{
    double best_lag = -1.0;
    double best_cost = 0.0;
    long n_lags;
    long i;
    int used = 0;
    int k;
    if (o == NULL || o->n < 2 || !(o->dt_s > 0.0)) {
        return -1.0;
    }
    if (max_s > (double)(o->n - 1) * o->dt_s) {
        max_s = (double)(o->n - 1) * o->dt_s;
    }
    for (k = 0; k < n; ++k) {
        used += before_s[k] <= max_s;
    }
    if (used == 0) {
        return -1.0;
    }
    n_lags = (long)(max_s / FIT_STEP_S + 0.5);
    for (i = 0; i <= n_lags; ++i) {
        double lag = (double)i * FIT_STEP_S;
        double cost = 0.0;
        for (k = 0; k < n; ++k) {
            if (before_s[k] <= max_s) {
                double r = fz_n[k] - table_at(o, lag - before_s[k]);
                cost += r * r;
            }
        }
        if (best_lag < 0.0 || cost < best_cost) {
            best_lag = lag;
            best_cost = cost;
        }
    }
    return best_lag;
}
