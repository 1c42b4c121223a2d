/*
 * tendon.c — tendon compliance: the series elastic component (SEC)
 * is more compliant than the model's.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static const char *not_applicable(const effect_base *b, int variant)
{
    (void)variant;
    if (b->gm != NULL && b->gm->actuator_model == 1) {
        return "model 1 has no series elastic component to soften (use model 2 or 3)";
    }
    return NULL;
}

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    int i;
    (void)variant;
    for (i = 0; i < GM_SPEC_NM; ++i) {
        s->mus[i].sec_rot_nm_per_deg *= p[0];
        s->mus[i].sec_lin_n_per_m *= p[0];
    }
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)variant;
    snprintf(buf, n, "series elastic stiffness x%.2f (ankle plantar-flexors %.3g -> %.3g N/m)", p[0],
             b->gm->mus[0].sec_lin_n_per_m, b->gm->mus[0].sec_lin_n_per_m * p[0]);
}

const effect_def effect_tendon = {
    "tendon",
    "tendon compliance (series elastic component)",
    "The tendons and aponeuroses in series with the contractile tissue stretch more than modelled, "
    "so joint torque builds up more slowly when the joint is forced to flex.",
    "muscle force rising later: a softer, later main peak with more joint flexion",
    "section 4.1.2 (model 1 -> 2 added the SEC), Table 4.14 and Appendix F vs Appendix J (SEC values differ several-fold)",
    EFFECT_LANDING,
    1,
    { { "stiffness_scale", "SEC stiffness / the model's", 0.1, 1.5, 0.2, 0.4, 1.0, 0.7, 1 } },
    0, { NULL },
    not_applicable, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
