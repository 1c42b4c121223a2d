/*
 * knob_activation.c — base knob: the overall level of every muscle's
 * activation ramp. The thesis fitted the activations of every trial
 * (Appendix K), so their level is the base model's least certain part;
 * re-fitting it beside a candidate keeps a level error from being taken
 * for a missing effect.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    int i;
    (void)variant;
    for (i = 0; i < GM_SPEC_NM; ++i) {
        s->mus[i].act_start *= p[0];
        s->mus[i].act_end *= p[0];
    }
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    (void)variant;
    snprintf(buf, n, "activation levels x%.3f", p[0]);
}

const effect_def knob_activation = {
    "activation_scale",
    "overall activation level (base knob)",
    "Every muscle's activation ramp scaled by one factor.",
    "",
    "Appendix K (activations fitted per trial)",
    EFFECT_LANDING | EFFECT_KNOB,
    1,
    { { "scale", "activation / base", 0.85, 1.15, 1.0, 1.0, 1.0, 1.0, 0 } },
    0, { NULL },
    NULL, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
