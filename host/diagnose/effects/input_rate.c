/*
 * input_rate.c — a misstated input: a joint's angular velocity at
 * touchdown is not what the kinematics stated.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static double *rate_of(gm_spec_touchdown *t, int variant)
{
    double *a[4] = { &t->shoulder_dps, &t->hip_dps, &t->knee_dps, &t->ankle_dps };
    return a[variant];
}

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    *rate_of(&s->td, variant) += p[0];
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    static const char *const joint[4] = { "shoulder", "hip", "knee", "ankle" };
    gm_spec_touchdown t = b->gm->td;
    double stated = *rate_of(&t, variant);
    snprintf(buf, n, "the %s's angular velocity at touchdown looks %.0f deg/s off (%.0f -> %.0f deg/s in the first trial)",
             joint[variant], p[0], stated, stated + p[0]);
}

const effect_def input_rate = {
    "td_rate",
    "touchdown joint angular velocity misstated (input)",
    "A joint's angular velocity at touchdown is off by more than its stated uncertainty (differentiated "
    "video coordinates are noisy).",
    "the joint flexing too fast or slow from the start: the early plate force changes in every trial",
    "section 4.2.22 (touchdown angular velocities, Table 4.20)",
    EFFECT_LANDING | EFFECT_INPUT,
    1,
    { { "delta_dps", "stated angular velocity error", -300.0, 300.0, 60.0, 160.0, 0.0, 0.0, 0 } },
    4, { "shoulder", "hip", "knee", "ankle" },
    NULL, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
