/*
 * input_angle.c — a misstated input: a joint angle of the touchdown state
 * is not what the kinematics stated, by more than their uncertainty.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static double *angle_of(gm_spec_touchdown *t, int variant)
{
    double *a[4] = { &t->shoulder_deg, &t->hip_deg, &t->knee_deg, &t->ankle_deg };
    return a[variant];
}

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    *angle_of(&s->td, variant) += p[0];
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    static const char *const joint[4] = { "shoulder", "hip", "knee", "ankle" };
    gm_spec_touchdown t = b->gm->td;
    double stated = *angle_of(&t, variant);
    snprintf(buf, n, "the %s angle at touchdown looks %.1f deg %s than stated (%.1f -> %.1f deg in the first trial)",
             joint[variant], p[0] >= 0.0 ? p[0] : -p[0], p[0] >= 0.0 ? "larger" : "smaller", stated, stated + p[0]);
}

const effect_def input_angle = {
    "td_angle",
    "touchdown joint angle misstated (input)",
    "A joint angle the kinematics give for touchdown is off by more than its stated uncertainty "
    "(marker placement, digitising, the frame taken for touchdown).",
    "the joint's loading starts from the wrong place: the plate force's rise and peak change in every trial",
    "section 4.2.22 (touchdown angles from video, Table 4.19)",
    EFFECT_LANDING | EFFECT_INPUT,
    1,
    { { "delta_deg", "stated angle error", -12.0, 12.0, 3.0, 8.0, 0.0, 0.0, 0 } },
    4, { "shoulder", "hip", "knee", "ankle" },
    NULL, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
