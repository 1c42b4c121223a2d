/*
 * strength.c — strength error at one joint: the extensors of one
 * joint are weaker or stronger than the isokinetic measurement says.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static const char *const muscle_label[3] = { "ankle plantar-flexor", "knee extensor", "hip extensor" };

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    /* muscle index = 2 * joint (the extensor) */
    s->mus[2 * variant].fn.t0_nm *= p[0];
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    double t0 = b->gm->mus[2 * variant].fn.t0_nm;
    snprintf(buf, n, "%s strength x%.2f (T0 %.0f -> %.0f N m)", muscle_label[variant], p[0], t0, t0 * p[0]);
}

const effect_def effect_strength = {
    "strength",
    "strength error at one joint",
    "The extensors of one joint can produce more (or less) torque than the one-limb isokinetic "
    "measurement scaled to the model says: T0 of the nine-parameter function is off.",
    "joint flexing too far or too little, and the plate force after the impact peak too low or high",
    "section 5.2.2 (ankle plantar-flexor T0 138 -> 255 N m from force-plate data), section 5.3.5 (+50 % ankle strength), Tables 4.9/4.10",
    EFFECT_LANDING,
    1,
    { { "t0_factor", "T0 / the model's", 0.3, 3.0, 0.45, 0.7, 1.0, 1.0, 1 } },
    3, { "ankle", "knee", "hip" },
    NULL, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
