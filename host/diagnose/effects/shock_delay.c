/*
 * shock_delay.c — shock-transmission delay: the compression wave
 * takes a few milliseconds to cross the mat, so the plate under it feels
 * the contact later than the contact happens.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static void post(sim_record *r, int variant, const double *p)
{
    (void)variant;
    effect_delay_record(r, p[0] * 1e-3);
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    (void)variant;
    snprintf(buf, n, "the plate feels the contact %.1f ms late (wave through the mat)", p[0]);
}

const effect_def effect_shock_delay = {
    "shock_delay",
    "shock-transmission delay through the mat",
    "A lumped spring-mass mat passes force to the plate at once; the real foam carries it as a "
    "compression wave that needs a few milliseconds to reach the plate.",
    "the whole plate force history shifted later against the touchdown seen by the kinematics",
    "section 3.5.3 (7-8 ms by accelerometer, 4-6 ms by video, Table 3.3); section 4.2.23 (plate data taken from 6 ms before detection)",
    EFFECT_LANDING | EFFECT_DROP,
    1,
    { { "delay_ms", "delay", 0.0, 15.0, 3.5, 9.0, 0.0, 4.0, 0 } },
    0, { NULL },
    NULL, NULL, NULL, post, 10, describe, 0.0, NULL, 0, 0, 0u, NULL
};
