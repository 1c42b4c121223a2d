/*
 * mat_layer.c — mat layering: a thin stiff surface layer (cover and
 * top foam) with its own mass on top of the modelled layers, which gives
 * the characteristic double peak of the first 10–30 ms.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

#define SURFACE_DAMPING_NS_PER_M2 300.0 /* estimate: of the order of Table 6.3's layer dampings */

static const char *not_applicable(const effect_base *b, int variant)
{
    (void)variant;
    if (b->gm != NULL && b->gm->mat.n_springs >= 4) {
        return "the mat already has the most layers the core holds (4 springs)";
    }
    if (b->drop != NULL && b->drop->n_springs >= DROP_MAX_SPRINGS) {
        return "the mat already has the most layers the core holds (4 springs)";
    }
    return NULL;
}

/* chain: ... – old top spring – NEW surface mass – NEW stiff spring – contact */
static void apply_gm(gm_spec *s, int variant, const double *p)
{
    int n = s->mat.n_springs;
    (void)variant;
    s->mat.layer_mass_kg[n - 1] = p[0];
    s->mat.law[n] = 0; /* Hunt-Crossley, as every layer (docs/MODEL.md §1.1) */
    s->mat.stiffness_n_per_m[n] = p[1];
    s->mat.damping[n] = SURFACE_DAMPING_NS_PER_M2;
    s->mat.n_springs = n + 1;
}

static void apply_drop(drop_spec *s, int variant, const double *p)
{
    int n = s->n_springs;
    (void)variant;
    s->layer_mass_kg[n - 1] = p[0];
    s->law[n] = 0;
    s->stiffness_n_per_m[n] = p[1];
    s->damping[n] = SURFACE_DAMPING_NS_PER_M2;
    s->n_springs = n + 1;
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    (void)variant;
    snprintf(buf, n, "a surface layer of %.2f kg on a %.0f kN/m spring above the modelled layers", p[0], p[1] / 1000.0);
}

const effect_def effect_mat_layer = {
    "mat_layer",
    "mat layering (surface layer, double peak)",
    "The mat's cover and stiff top foam act as a separate light layer on a stiff spring above the "
    "soft foam; the contact first decelerates that layer, then the foam below.",
    "a short extra force peak in the first 10-30 ms before the main peak (double peak)",
    "section 3.5.2 (double peak in the first 10-30 ms), sections 3.2.3-3.2.4 (models 3 and 4: layer masses)",
    EFFECT_LANDING | EFFECT_DROP,
    2,
    { { "surface_mass_kg", "surface layer mass", 0.3, 3.0, 0.5, 2.0, 0.0, 1.0, 1 },
      { "surface_stiffness_n_per_m", "surface layer stiffness", 5e4, 6e5, 1e5, 4e5, 0.0, 2e5, 1 } },
    0, { NULL },
    not_applicable, apply_gm, apply_drop, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
