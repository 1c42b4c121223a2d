/*
 * emd.c — electromechanical delay: muscle force follows the
 * muscle's electrical activity (what the EMG shows) with a delay.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    (void)variant;
    s->extra.activation_delay_s += p[0] * 1e-3;
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    (void)variant;
    snprintf(buf, n, "muscle force follows the EMG by %.0f ms", p[0]);
}

const effect_def effect_emd = {
    "emd",
    "electromechanical delay",
    "Force develops only after the electrical activation: excitation-contraction coupling and the "
    "slack of the series elastic tissue delay it by tens of milliseconds. The model's activation ramps "
    "are timed from the EMG, so they act too early.",
    "EMG timing agrees with the model but the muscles' effect on the force comes later",
    "section 2.3.3 (reflexes 30-70 ms; pre-activation), section 4.2.23 (activation timing from EMG), section 5.3 (extact3 = 0: ramps start at touchdown)",
    EFFECT_LANDING,
    1,
    { { "delay_ms", "delay of force after EMG", 0.0, 80.0, 15.0, 45.0, 0.0, 20.0, 0 } },
    0, { NULL },
    NULL, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
