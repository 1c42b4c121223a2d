/*
 * knob_mat_stiffness.c — base knob: the stiffness of every mat spring by
 * one factor. The mat's parameters are themselves fitted (Table 6.3 from
 * the oblique drops, section 3.9), so a few per cent are uncertain; a
 * candidate must explain more than a slightly stiffer or softer mat does.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    int i;
    (void)variant;
    for (i = 0; i < s->mat.n_springs; ++i) {
        s->mat.stiffness_n_per_m[i] *= p[0];
    }
}

static void apply_drop(drop_spec *s, int variant, const double *p)
{
    int i;
    (void)variant;
    for (i = 0; i < s->n_springs; ++i) {
        s->stiffness_n_per_m[i] *= p[0];
    }
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    (void)variant;
    snprintf(buf, n, "mat stiffness x%.3f", p[0]);
}

const effect_def knob_mat_stiffness = {
    "mat_stiffness_scale",
    "mat stiffness (base knob)",
    "Every mat spring's stiffness scaled by one factor, within the uncertainty of the mat's fit.",
    "",
    "section 3.9 and Table 6.3 (the evaluation mat, itself fitted); section 6.2 (+-20 % bounds of the mat optimisation)",
    EFFECT_LANDING | EFFECT_DROP | EFFECT_KNOB,
    1,
    { { "scale", "mat stiffness / base", 0.9, 1.1, 1.0, 1.0, 1.0, 1.0, 0 } },
    0, { NULL },
    NULL, apply_gm, apply_drop, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
