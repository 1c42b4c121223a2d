/*
 * input_com.c — a misstated input: the centre of mass's placement ahead
 * of the MP joint at touchdown is not what was stated.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static const char *not_applicable(const effect_base *b, int variant)
{
    (void)variant;
    if (b->gm != NULL && (b->gm->td.have_trunk_angle || b->gm->td.have_shank_angle || b->gm->td.have_foot_pitch)) {
        return "this touchdown is placed by segment angles, not by the CoM offset";
    }
    return NULL;
}

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    (void)variant;
    s->td.com_ahead_of_mp_m += p[0];
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    double stated = b->gm->td.com_ahead_of_mp_m;
    (void)variant;
    snprintf(buf, n, "the CoM looks %.0f mm %s of the MP than stated (%.3f -> %.3f m in the first trial)",
             1e3 * (p[0] >= 0.0 ? p[0] : -p[0]), p[0] >= 0.0 ? "further ahead" : "further back", stated, stated + p[0]);
}

const effect_def input_com = {
    "td_com",
    "touchdown CoM placement misstated (input)",
    "Where the centre of mass is over the foot at touchdown is off by more than its stated uncertainty "
    "(segment parameters, digitising).",
    "the body pitching the wrong way from the start: the moment about the MP and the horizontal force change",
    "section 4.2.22 (touchdown configuration), docs/MODEL.md section 4 (the CoM offset is an estimate)",
    EFFECT_LANDING | EFFECT_INPUT,
    1,
    { { "delta_m", "stated CoM offset error", -0.08, 0.08, 0.015, 0.04, 0.0, 0.0, 0 } },
    0, { NULL },
    not_applicable, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
