/*
 * tools/mujoco/core_steps.c — the landing core's side of `make
 * bench-mujoco`: wall time per gm_step over the four vault landings of one
 * actuator model, each for its trial's default duration (0.1 s), the model
 * built and the state initialised outside the timed part. Compiled twice,
 * for the fixed-point product (core_us_per_step_q) and the double reference
 * (core_us_per_step_d, -DLM_REAL_DOUBLE), like the core itself.
 */

#include "core/gm.h"
#include "hal/clock.h"
#include "host/model/gm_load.h"
#include "host/model/gm_build.h"
#include "host/model/touchdown.h"

#define N_TRIALS 4

#define core_us_per_step LM_NS(core_us_per_step)
double core_us_per_step(int model, int repeats, long *steps_out, double *dt_us_out);

/* the one OS clock of the tree (hal/clock.c, tools/layers.sh) */
static double now_s(void)
{
    return clock_mono_s();
}

/* the best (smallest) of `repeats` runs of the four landings: mean wall
 * microseconds per step, or -1 if the data does not load; the model's step
 * in *dt_us_out (models 2 and 3: 0.25 ms since issue 12, model 1: 0.2 ms) */
double core_us_per_step(int model, int repeats, long *steps_out, double *dt_us_out)
{
    static const char *const trials[N_TRIALS] = GM_TRIAL_NAMES;
    static gm_model m[N_TRIALS];
    static gm_data d;
    long n[N_TRIALS];
    double best = -1.0;
    long total = 0;
    int t;
    int r;
    for (t = 0; t < N_TRIALS; ++t) {
        gm_spec spec;
        gm_trial_refs refs;
        if (gm_load(NULL, trials[t], model, &spec, &refs) != 0) {
            return -1.0;
        }
        gm_touchdown_d(&spec);
        gm_build(&spec, &m[t]);
        n[t] = (long)(spec.td.duration_s / spec.dt_s + 0.5);
        *dt_us_out = 1e6 * spec.dt_s;
        total += n[t];
    }
    for (r = 0; r < repeats; ++r) {
        double wall = 0.0;
        for (t = 0; t < N_TRIALS; ++t) {
            long k;
            double t0;
            gm_init(&m[t], &d);
            t0 = now_s();
            for (k = 0; k < n[t]; ++k) {
                gm_step(&m[t], &d);
            }
            wall += now_s() - t0;
        }
        if (best < 0.0 || wall < best) {
            best = wall;
        }
    }
    *steps_out = total;
    return 1e6 * best / (double)total;
}
