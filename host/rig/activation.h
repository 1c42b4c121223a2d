/*
 * activation.h — muscle activation from EMG envelopes, per 1 ms sample:
 *
 *   envelope (µV, hal/emg_envelope) / MVC  -> u_c in [0, 1] per channel
 *   delayed by the electromechanical delay  -> u_c(t - EMD)
 *   mixed onto the eight model muscles     -> e_m = clamp(sum_c w_mc u_c, 0, 1)
 *   first-order activation dynamics        -> a_m += (e_m - a_m)(1 - exp(-dt/tau)),
 *                                             tau = tau_act rising, tau_deact falling
 *   onto the model's 0-2 scale             -> level_m = clamp(scale a_m, floor, 2)
 *
 * The model's scale is 0-2 because its torque functions are one limb's and
 * the activations drive both limbs (docs/MODEL.md §3): the EMG of one side
 * stands for both (scale 2). Muscles mapped "ramp" are not touched here;
 * the engine gives them the trial's ramp.
 *
 * Runs in double on the host; the same sequence of inputs gives the same
 * bits (no libm on the per-sample path: the coefficients are computed once).
 */
#ifndef LM_RIG_ACTIVATION_H
#define LM_RIG_ACTIVATION_H

#include "profile.h"

typedef struct rig_act {
    const rig_act_config *cfg;
    double delay[RIG_MAX_EMD_SAMPLES + 1][RIG_N_EMG]; /* ring of u_c, newest at head */
    int head;
    double last_u[RIG_N_EMG];    /* held when a sample is missing */
    double a[GM_NM];             /* activation of each muscle, 0..1 */
    double k_rise;               /* 1 - exp(-dt / tau_act) */
    double k_fall;
} rig_act;

void rig_act_init(rig_act *a, const rig_act_config *cfg, double dt_s);
/* One sample. pct_mvc NULL (sample missing) or a NaN channel (no envelope):
 * that channel's last excitation is held. */
void rig_act_step(rig_act *a, const double pct_mvc[RIG_N_EMG]);
/* Muscle i's level on the model's 0-2 scale. */
double rig_act_level(const rig_act *a, int i);

#endif
