/*
 * fuzz_profile.c — libFuzzer target: the live rig's profile
 * (host/rig/profile.c). Invariants: a profile that loads without errors
 * has every setting in its documented range (host/rig/README.md), an
 * integer number of model steps per sample, a select.N table naming loaded
 * trials only, and an onset table for every trial (host/rig/onset.h).
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "host/rig/profile.h"
#include "fuzz_quiet.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check(const rig_profile *p, const rig_models *ms)
{
    int t;
    if (p->model < 1 || p->model > 3 || p->n_trials < 1 || p->n_trials > RIG_MAX_TRIALS || ms->n_sub < 1 ||
        p->landing_samples < 2 || p->landing_samples > 2000 || p->assembly_window < 1 ||
        p->assembly_window > SAMPLE_ASM_MAX_WINDOW || p->contact_max_samples < 1 || p->contact_max_samples > 100 ||
        !(p->plate_fy_sign == 1.0 || p->plate_fy_sign == -1.0) || p->status_period_ms < 10 ||
        p->recorder_queue < 4 || (p->forecast_every > 0 && p->forecast_every >= p->landing_samples)) {
        abort();
    }
    for (t = 1; t <= RIG_MAX_TRIALS; ++t) {
        if (p->select_to_trial[t] >= p->n_trials) {
            abort();
        }
    }
    for (t = 0; t < p->n_trials; ++t) {
        if (ms->onset[t].n < 2 || !(ms->onset[t].dt_s > 0.0)) {
            abort();
        }
    }
    for (t = 0; t < RIG_N_EMG; ++t) {
        if (!(p->mvc_uv[t] >= 0.0 && p->mvc_uv[t] <= 30000.0)) {
            abort();
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static rig_profile p;
    static rig_models ms;
    char path[96];
    fuzz_quiet_begin();
    if (fuzz_write_file(data, size, ".ini", path, sizeof path) != NULL && rig_profile_load(path, NULL, &p, &ms) == 0) {
        check(&p, &ms);
    }
    fuzz_quiet_end();
    return 0;
}
