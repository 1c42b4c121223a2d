/*
 * horiz_nonlin.c — horizontal mat non-linearity: the mat stiffens as
 * it is sheared further (a cubic term on the linear law of §5.2.1).
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

#define REF_SHEAR_M 0.05 /* the ratio is stated at 5 cm of horizontal deformation */

static const char *not_applicable(const effect_base *b, int variant)
{
    (void)variant;
    if (b->gm != NULL && b->gm->mat.horiz_law != 1) {
        return "the base's horizontal law is not the linear one";
    }
    if (b->drop != NULL && b->drop->horiz_law != 1) {
        return "the drop has no linear horizontal element (a vertical drop)";
    }
    return NULL;
}

/* F = -k1 x - k2 x^3 - r v|x|, k2 = ratio k1 / x_ref^2 */
static void apply_gm(gm_spec *s, int variant, const double *p)
{
    (void)variant;
    s->mat.horiz_law = 3; /* MAT_HLAW_LINEAR_CUBIC */
    s->mat.horiz_k2 = p[0] * s->mat.horiz_k1 / (REF_SHEAR_M * REF_SHEAR_M);
}

static void apply_drop(drop_spec *s, int variant, const double *p)
{
    (void)variant;
    s->horiz_law = 3;
    s->horiz_k2 = p[0] * s->horiz_k1 / (REF_SHEAR_M * REF_SHEAR_M);
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    (void)variant;
    snprintf(buf, n, "horizontal stiffness rising with shear: +%.0f %% at 5 cm, +%.0f %% at 10 cm", 100.0 * p[0],
             400.0 * p[0]);
}

const effect_def effect_horiz_nonlin = {
    "horiz_nonlin",
    "horizontal mat non-linearity",
    "The mat's resistance to shear is not proportional to the shear: the foam stiffens (and the "
    "cover folds) as the feet push it further horizontally.",
    "horizontal force too small at large deformation and the braking peak too late/low",
    "section 3.8 (horizontal force did not rise linearly with deformation), section 3.8.1 (polynomial law), section 5.2.1",
    EFFECT_LANDING | EFFECT_DROP,
    1,
    { { "stiffening_at_5cm", "cubic / linear stiffness at 5 cm", 0.0, 6.0, 1.0, 4.0, 0.0, 1.0, 0 } },
    0, { NULL },
    not_applicable, apply_gm, apply_drop, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
