/*
 * mat_mass.c — mat effective mass: more of the mat moves with the
 * feet (or the impactor) than the model's layer masses allow for.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static const char *not_applicable(const effect_base *b, int variant)
{
    (void)variant;
    if (b->gm != NULL && b->gm->mat.n_springs < 2) {
        return "the mat has no layer mass to add to";
    }
    return NULL;
}

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    (void)variant;
    /* the layer directly under the foot: the top one */
    s->mat.layer_mass_kg[s->mat.n_springs - 2] += p[0];
}

static void apply_drop(drop_spec *s, int variant, const double *p)
{
    (void)variant;
    /* the thesis's model 2: mat mass moving with the impactor (§3.7.3) */
    s->effective_mat_mass_kg += p[0];
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)variant;
    if (b->gm != NULL) {
        int top = b->gm->mat.n_springs - 2;
        snprintf(buf, n, "%.2f kg more mat mass moving under the feet (top layer %.2f -> %.2f kg)", p[0],
                 b->gm->mat.layer_mass_kg[top], b->gm->mat.layer_mass_kg[top] + p[0]);
    } else {
        snprintf(buf, n, "%.2f kg of mat moving with the impactor (%.2f -> %.2f kg effective)", p[0],
                 b->drop->effective_mat_mass_kg, b->drop->effective_mat_mass_kg + p[0]);
    }
}

const effect_def effect_mat_mass = {
    "mat_mass",
    "mat effective mass",
    "Part of the mat (foam and cover around the contact) is accelerated with the feet or impactor; "
    "the model's layer masses are too light, so the inertial force of the mat is missing.",
    "an early inertial force at impact and a later, lower plate force peak",
    "section 3.5.6 (effective mat mass 2.0-3.05 kg, inertial force 480-930 N), section 3.7.3 (model 2's inertia term)",
    EFFECT_LANDING | EFFECT_DROP,
    1,
    { { "added_mass_kg", "mat mass added under the contact", 0.0, 8.0, 2.0, 4.0, 0.0, 1.0, 0 } },
    0, { NULL },
    not_applicable, apply_gm, apply_drop, NULL, 0, describe, 0.0, NULL, 0, 0
};
