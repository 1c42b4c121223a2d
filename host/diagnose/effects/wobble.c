/*
 * wobble.c — wobbling soft tissue: the soft tissue of shank, thigh
 * and trunk moves against the bone (Pain & Challis's wobbling masses).
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static const char *not_applicable(const effect_base *b, int variant)
{
    (void)variant;
    if (b->gm != NULL && b->gm->wobble_on) {
        return "the base already has wobbling masses";
    }
    return NULL;
}

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    (void)variant;
    s->wobble_on = 1;
    s->wob_shank.stiffness_n_per_m3 *= p[0];
    s->wob_thigh.stiffness_n_per_m3 *= p[0];
    s->wob_trunk.stiffness_n_per_m3 *= p[0];
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)variant;
    snprintf(buf, n, "soft tissue free to move on the bones, coupling stiffness x%.2f of Table 4.17 (shank %.2g N/m^3)",
             p[0], b->gm->wob_shank.stiffness_n_per_m3 * p[0]);
}

const effect_def effect_wobble = {
    "wobble",
    "wobbling soft tissue",
    "The soft tissue (muscle, fat) of the shank, thigh and trunk is not rigidly fixed to the bone: it "
    "lags the bone at impact and oscillates, taking part of the impact out of the skeleton.",
    "a lower, later impact peak and a damped oscillation of the vertical force after it",
    "section 2.6.2, sections 4.2.9-4.2.11 (Table 4.17; soft tissue displacement 2.8 / 4.4 cm)",
    EFFECT_LANDING,
    1,
    { { "stiffness_scale", "coupling stiffness / Table 4.17", 0.1, 10.0, 0.2, 0.6, 0.0, 1.0, 1 } },
    0, { NULL },
    not_applicable, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
