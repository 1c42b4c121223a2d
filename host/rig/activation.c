/*
 * activation.c — EMG envelopes to model activations; see activation.h.
 */
#include "activation.h"

#include <math.h>
#include <string.h>

static double clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

void rig_act_init(rig_act *a, const rig_act_config *cfg, double dt_s)
{
    memset(a, 0, sizeof *a);
    a->cfg = cfg;
    a->k_rise = cfg->tau_act_s > 0.0 ? 1.0 - exp(-dt_s / cfg->tau_act_s) : 1.0;
    a->k_fall = cfg->tau_deact_s > 0.0 ? 1.0 - exp(-dt_s / cfg->tau_deact_s) : 1.0;
}

void rig_act_step(rig_act *a, const double pct_mvc[RIG_N_EMG])
{
    const rig_act_config *cfg = a->cfg;
    int ring = cfg->emd_samples + 1;
    int tail;
    int c;
    int m;
    a->head = (a->head + 1) % ring;
    for (c = 0; c < RIG_N_EMG; ++c) {
        double pct = pct_mvc != NULL ? pct_mvc[c] : NAN;
        if (pct == pct) { /* not NaN */
            a->last_u[c] = clamp(pct / 100.0, 0.0, 1.0);
        }
        a->delay[a->head][c] = a->last_u[c];
    }
    /* the oldest entry: emd_samples samples ago */
    tail = (a->head + 1) % ring;
    for (m = 0; m < GM_NM; ++m) {
        double e = 0.0;
        double k;
        if (cfg->from_ramp[m]) {
            continue;
        }
        for (c = 0; c < RIG_N_EMG; ++c) {
            e += cfg->weight[m][c] * a->delay[tail][c];
        }
        e = clamp(e, 0.0, 1.0);
        k = e > a->a[m] ? a->k_rise : a->k_fall;
        a->a[m] += (e - a->a[m]) * k;
    }
}

double rig_act_level(const rig_act *a, int i)
{
    return clamp(a->cfg->scale * a->a[i], a->cfg->floor, 2.0);
}
