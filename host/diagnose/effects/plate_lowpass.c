/*
 * plate_lowpass.c — force-plate low-pass: the plate signal the rig
 * delivers has been low-pass filtered (amplifier, or processing), which
 * rounds off the peaks.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static void post(sim_record *r, int variant, const double *p)
{
    (void)variant;
    effect_lowpass_record(r, p[0]);
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    (void)variant;
    snprintf(buf, n, "plate signal low-passed at %.0f Hz (2nd-order Butterworth, zero phase)", p[0]);
}

const effect_def effect_plate_lowpass = {
    "plate_lowpass",
    "force-plate low-pass filtering",
    "The recorded plate signal has been low-pass filtered (the thesis filtered its plate data at "
    "20 Hz to remove the mat's ripple), so sharp features are smoothed and peaks lowered.",
    "peaks lower and rounded, fast rises slower, no overall time shift",
    "section 3.5.1 (the force plate data filtered at 20 Hz), section 3.3.6 (Fritz & Peikenkamp: mat ripple above 20 Hz needs a low-pass)",
    EFFECT_LANDING | EFFECT_DROP,
    1,
    { { "cutoff_hz", "cut-off frequency", 8.0, 400.0, 10.0, 25.0, 1e9, 50.0, 1 } },
    0, { NULL },
    NULL, NULL, NULL, post, 20, describe, 0.0, NULL, 1
};
