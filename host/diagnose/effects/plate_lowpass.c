/*
 * plate_lowpass.c — force-plate low-pass: the plate signal the rig
 * delivers has been low-pass filtered, which rounds off the peaks. Two
 * variants: zero_phase (processing: forward-backward, no lag) and causal
 * (the plate's amplifier or anti-alias filter: the same 2nd-order
 * Butterworth run forward only, so it lags as well as smooths).
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static void post(sim_record *r, int variant, const double *p)
{
    if (variant == 1) {
        effect_lowpass_causal_record(r, p[0]);
    } else {
        effect_lowpass_record(r, p[0]);
    }
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    snprintf(buf, n, "plate signal low-passed at %.0f Hz (2nd-order Butterworth, %s)", p[0],
             variant == 1 ? "causal: it lags too" : "zero phase");
}

const effect_def effect_plate_lowpass = {
    "plate_lowpass",
    "force-plate low-pass filtering",
    "The recorded plate signal has been low-pass filtered (the thesis filtered its plate data at "
    "20 Hz to remove the mat's ripple), so sharp features are smoothed and peaks lowered.",
    "peaks lower and rounded, fast rises slower; no time shift (zero phase) or a lag that grows with the "
    "filtering (causal); the plate's own noise before touchdown filtered too",
    "section 3.5.1 (the force plate data filtered at 20 Hz), section 3.3.6 (Fritz & Peikenkamp: mat ripple above 20 Hz needs a low-pass)",
    EFFECT_LANDING | EFFECT_DROP,
    1,
    { { "cutoff_hz", "cut-off frequency", 8.0, 400.0, 10.0, 25.0, 1e9, 50.0, 1 } },
    2, { "zero_phase", "causal" },
    NULL, NULL, NULL, post, 20, describe, 0.0, NULL, 1, 1, 0u, NULL
};
