/*
 * forecast.h — the model run ahead of real time from a copy of the live
 * model's data, to forecast the landing's peak vertical GRF, its time and
 * the peak mid-shank bending torque.
 *
 * A forecast begins from the state after landing sample `base` (time
 * base + 1 ms after touchdown) and steps to the end of the landing window,
 * reading the outputs at each later sample's time (the first model step
 * of the sample, as the live PRED_GRF does). The result combines the live
 * model's own peak up to the base with the forecast's. Inputs that are
 * not known yet are held: the EMG-driven activations stay at their last
 * value; ramp activations follow their ramps (which are known).
 *
 * The work can be done at once (rig_fc_run with a large budget: offline),
 * in the loop's idle time and finished at the publishing sample if need be
 * (inline, the default: deterministic by construction), or on a worker
 * thread (fc_worker.h). All give the same numbers: the same steps on the
 * same copy.
 *
 * Comparisons are on the fixed-point values (integers): no rounding
 * differences between runs.
 */
#ifndef LM_RIG_FORECAST_H
#define LM_RIG_FORECAST_H

#include <stdint.h>

#include "core/gm_model.h"

typedef struct rig_fc_result {
    real_t peak_fz_n;       /* highest vertical GRF over the landing window */
    int32_t peak_sample;    /* its landing sample = ms after touchdown */
    real_t peak_torque_nm;  /* mid-shank bending torque of largest magnitude (signed) */
    int overflow;           /* the forecast's own arithmetic saturated */
    int valid;              /* a result (0: none, or it came too late) */
} rig_fc_result;

typedef struct rig_forecast {
    const gm_model *m;
    const int *from_ramp;   /* GM_NM flags (profile) */
    gm_data d;              /* the run-ahead copy */
    int n_sub;              /* model steps per sample */
    int32_t sample;         /* landing sample the next step belongs to */
    int32_t end_sample;     /* first sample past the window */
    int sub;                /* step within that sample */
    uint32_t events0;
    int running;
    rig_fc_result r;
} rig_forecast;

/* Start from snap (the live data after landing sample base); so_far is the
 * live model's peak over samples 0..base. */
void rig_fc_begin(rig_forecast *f, const gm_model *m, const gm_data *snap, const int *from_ramp, int n_sub,
                  int32_t base, int32_t end_sample, const rig_fc_result *so_far);
/* Do at most max_steps model steps. Returns 1 when the forecast is complete. */
int rig_fc_run(rig_forecast *f, long max_steps);
/* Model steps still to run. */
long rig_fc_remaining(const rig_forecast *f);
/* Model steps a forecast from base needs. */
long rig_fc_steps(int n_sub, int32_t base, int32_t end_sample);

/* Track a peak: one output sample (fz, torque) at landing sample j. */
void rig_fc_track(rig_fc_result *r, real_t fz_n, real_t torque_nm, int32_t j);

#endif
