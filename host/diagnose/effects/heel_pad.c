/*
 * heel_pad.c — heel pad: the soft tissue under the calcaneus, in
 * series with the mat at the heel contact (eq. 4.3, Pain & Challis).
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

/* eq. 4.3 / section 4.2.19 in N and mm: K4 = 3e4 N/m, K3 = 3e9 N/m^3,
 * K2 = 6e13 N/m^5, K1 = 3e15 N/m^7 */
#define PAD_C1 30.0
#define PAD_C3 3.0
#define PAD_C5 0.06
#define PAD_C7 3e-6
#define PAD_C_NS_PER_MM2 0.075 /* C = 75000 N s/m^2 = 0.075 N s/mm^2 */
#define PAD_MAX_MM 20.0 /* estimate: a heel pad is about 2 cm thick */

static const char *not_applicable(const effect_base *b, int variant)
{
    (void)variant;
    if (b->gm != NULL && b->gm->extra.series[0].has_pad) {
        return "the base already has a heel pad";
    }
    return NULL;
}

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    gm_spec_series *e = &s->extra.series[0]; /* the heel contact */
    (void)variant;
    e->on = 1;
    e->has_pad = 1;
    e->c1_n_per_mm = PAD_C1 * p[0];
    e->c3_n_per_mm3 = PAD_C3 * p[0];
    e->c5_n_per_mm5 = PAD_C5 * p[0];
    e->c7_n_per_mm7 = PAD_C7 * p[0];
    e->damping_n_s_per_mm2 = PAD_C_NS_PER_MM2 * p[0];
    e->max_mm = PAD_MAX_MM;
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    /* its secant stiffness at 1 cm, the thesis's comparison (section 4.2.20) */
    double x = 10.0;
    double f = p[0] * x * (PAD_C1 + x * x * (PAD_C3 + x * x * (PAD_C5 + x * x * PAD_C7)));
    (void)b;
    (void)variant;
    snprintf(buf, n, "heel pad, eq. 4.3 x%.3g (%.0f N at 1 cm: %.0f kN/m secant)", p[0], f, f / 10.0);
}

const effect_def effect_heel_pad = {
    "heel_pad",
    "heel pad in series with the mat",
    "The fat pad under the heel is a non-linear spring between the heel bone and the mat; in series "
    "with the mat it softens the heel contact.",
    "a slightly softer, later rise of force while the heel is loaded",
    "section 4.2.19 (eq. 4.3, Pain & Challis 2001), section 4.2.20 (removed: 0.7-6.7 % stiffness change in series with the mat)",
    EFFECT_LANDING,
    1,
    { { "stiffness_scale", "eq. 4.3 / Pain & Challis", 0.004, 3.0, 0.006, 0.018, 0.0, 0.1, 1 } },
    0, { NULL },
    not_applicable, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
