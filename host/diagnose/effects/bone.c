/*
 * bone.c — bone compliance: the leg's bones (bending, and the joint
 * cartilage) give under load, a compliance in series with the mat.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static const char *not_applicable(const effect_base *b, int variant)
{
    int c;
    (void)variant;
    for (c = 0; b->gm != NULL && c < 3; ++c) {
        if (b->gm->extra.series[c].compliance_mm_per_n > 0.0) {
            return "the base already has a series compliance at the contacts";
        }
    }
    return NULL;
}

/* The skeleton has no axial degree of freedom: the leg's compliance is
 * lumped in series at the three contacts, each column taking the share of
 * the leg's spring its vertical share gives it (three parallel columns in
 * series with one leg spring). */
static void apply_gm(gm_spec *s, int variant, const double *p)
{
    double k_leg = p[0] * 1000.0; /* kN/m -> N/m */
    double sum = s->contact_vert_share[0] + s->contact_vert_share[1] + s->contact_vert_share[2];
    int c;
    (void)variant;
    for (c = 0; c < 3; ++c) {
        double k = k_leg * s->contact_vert_share[c] / sum;
        if (k > 0.0) {
            s->extra.series[c].on = 1;
            s->extra.series[c].compliance_mm_per_n += 1000.0 / k;
        }
    }
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    (void)variant;
    snprintf(buf, n, "leg compliance of %.0f kN/m in series with the mat (%.1f mm at 5 kN)", p[0], 5000.0 / p[0]);
}

const effect_def effect_bone = {
    "bone",
    "bone compliance",
    "The shank and thigh bones bend (and the joints' cartilage compresses) under the landing's load, "
    "so the leg is a spring in series with the mat rather than rigid links.",
    "the force rising more slowly at high load, and a lower peak",
    "section 4.2.12 (bending bone, Martens et al.: 1.7 cm at 6410 N), section 5.5 and Table 5.8 (bone deformations 0.4-1.6 cm)",
    EFFECT_LANDING,
    1,
    { { "leg_stiffness_kn_per_m", "leg stiffness", 8.0, 2000.0, 25.0, 120.0, 0.0, 100.0, 1 } },
    0, { NULL },
    not_applicable, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
