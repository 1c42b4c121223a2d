/*
 * alt_mat.c — the mat's effects in other forms than the library's
 * (alt.h): mat mass deeper in the mat or inside the foam, a surface layer
 * with another spring law or cut out of the existing top layer, a
 * dispersive / load-dependent / channel-dependent wave through the foam,
 * and the horizontal law of section 3.8.1 or a softer-then-stiffer one.
 */
#include "alt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "host/model/series.h"

/* a vertical chain, landing mat or drop mat: ground - spring[0] - mass[0]
 * - spring[1] - ... - spring[n-1] - the contact */
typedef struct chain {
    int *n;
    int *law;        /* 0 Hunt-Crossley (r in N s/m^2), 1 Kelvin-Voigt (N s/m) */
    double *k;
    double *r;
    double *m;
    int max;
} chain;

static chain gm_chain(gm_spec *s)
{
    chain c = { &s->mat.n_springs, s->mat.law, s->mat.stiffness_n_per_m, s->mat.damping, s->mat.layer_mass_kg, 4 };
    return c;
}

static chain drop_chain(drop_spec *s)
{
    chain c = { &s->n_springs, s->law, s->stiffness_n_per_m, s->damping, s->layer_mass_kg, DROP_MAX_SPRINGS };
    return c;
}

/* make room for one more spring above spring i (and a mass between) */
static int open_slot(chain c, int i)
{
    int n = *c.n;
    int j;
    if (n >= c.max) {
        return 0;
    }
    for (j = n; j > i + 1; --j) {
        c.law[j] = c.law[j - 1];
        c.k[j] = c.k[j - 1];
        c.r[j] = c.r[j - 1];
    }
    for (j = n - 1; j > i + 1; --j) {
        c.m[j] = c.m[j - 1];
    }
    if (i + 1 <= n - 1) {
        c.m[i + 1] = c.m[i];
    }
    *c.n = n + 1;
    return 1;
}

/* Spring i cut at a fraction `upper` of its thickness from the top, a mass
 * dm between the parts. In series the parts' compressions split in the
 * same proportion, so stiffness k/f and a Hunt-Crossley damping r/f^2
 * (Kelvin-Voigt r/f) for a part of fraction f keep the spring's own law. */
static int split_spring(chain c, int i, double upper, double dm)
{
    double k = c.k[i];
    double r = c.r[i];
    int law = c.law[i];
    double lower = 1.0 - upper;
    if (!open_slot(c, i)) {
        return 0;
    }
    c.law[i] = c.law[i + 1] = law;
    c.k[i] = k / lower;
    c.k[i + 1] = k / upper;
    c.r[i] = law == 0 ? r / (lower * lower) : r / lower;
    c.r[i + 1] = law == 0 ? r / (upper * upper) : r / upper;
    c.m[i] = dm;
    return 1;
}

/* ------------------------------------------------------- mat mass --- */

static void lower_layer_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    /* the layer below the one under the foot: the plate is loaded by it
     * through the bottom spring only */
    s->mat.layer_mass_kg[s->mat.n_springs >= 3 ? s->mat.n_springs - 3 : 0] += p[0];
}

static void foam_split_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    /* the foam's own mass: the middle spring cut in half, the mass between */
    split_spring(gm_chain(s), s->mat.n_springs - 2, 0.5, p[0]);
}

static void foam_split_drop(drop_spec *s, const double *p)
{
    split_spring(drop_chain(s), s->n_springs - 1, 0.5, p[0]);
}

static void foam_third_drop(drop_spec *s, const double *p)
{
    split_spring(drop_chain(s), s->n_springs - 1, 1.0 / 3.0, p[0]);
}

const alt_form alt_mat_mass_lower_layer = {
    "mat_mass", "lower_layer",
    "the extra mass in the mat's lower layer, loading the plate through the bottom spring only (the library adds it under the foot)",
    EFFECT_LANDING, 0, 1, { { "added_mass_kg", 7.0, 15.0, 0, 0 } },
    lower_layer_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_mat_mass_foam_split = {
    "mat_mass", "foam_split",
    "the foam's own mass: a spring cut in half with the mass between the halves (the library adds it to a layer, or to the impactor)",
    EFFECT_LANDING | EFFECT_DROP, 0, 1, { { "added_mass_kg", 4.0, 10.0, 0, 0 } },
    foam_split_gm, foam_split_drop, NULL, NULL, NULL
};

const alt_form alt_mat_mass_foam_third = {
    "mat_mass", "foam_third",
    "the foam's mass a third of its thickness below the surface (spring cut 1:2, the mass between)",
    EFFECT_DROP, 0, 1, { { "added_mass_kg", 2.0, 8.0, 0, 0 } },
    NULL, foam_third_drop, NULL, NULL, NULL
};

/* ------------------------------------------------------ mat layer --- */

#define SURFACE_ZETA 0.1 /* the Kelvin-Voigt layer's damping ratio on its own mass */

static void add_surface(chain c, double mass, double k, int law, double r)
{
    int n = *c.n;
    if (n >= c.max) {
        return;
    }
    c.m[n - 1] = mass;
    c.law[n] = law;
    c.k[n] = k;
    c.r[n] = r;
    *c.n = n + 1;
}

static void kelvin_voigt_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    add_surface(gm_chain(s), p[0], p[1], 1, 2.0 * SURFACE_ZETA * sqrt(p[0] * p[1]));
}

static void kelvin_voigt_drop(drop_spec *s, const double *p)
{
    add_surface(drop_chain(s), p[0], p[1], 1, 2.0 * SURFACE_ZETA * sqrt(p[0] * p[1]));
}

/* the cover cut out of the top layer: the mat's static stiffness is what
 * it was (the library's layer adds its compliance to the mat's) */
static void split_top(chain c, double mass, double k_surface)
{
    int top = *c.n - 1;
    double k_top = c.k[top];
    double r_top = c.r[top];
    int law = c.law[top];
    if (!(k_surface > k_top * 1.05)) {
        k_surface = k_top * 1.05;
    }
    c.k[top] = 1.0 / (1.0 / k_top - 1.0 / k_surface);
    add_surface(c, mass, k_surface, law, r_top);
}

static void split_top_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    split_top(gm_chain(s), p[0], p[1]);
}

static void split_top_drop(drop_spec *s, const double *p)
{
    split_top(drop_chain(s), p[0], p[1]);
}

const alt_form alt_mat_layer_kelvin_voigt = {
    "mat_layer", "kelvin_voigt",
    "a surface layer on a Kelvin-Voigt spring (viscous damping, force from the first instant) instead of Hunt-Crossley",
    EFFECT_LANDING | EFFECT_DROP, 0, 2,
    { { "surface_mass_kg", 0.6, 2.5, 1, 0 }, { "surface_stiffness_n_per_m", 1.2e5, 5e5, 1, 0 } },
    kelvin_voigt_gm, kelvin_voigt_drop, NULL, NULL, NULL
};

const alt_form alt_mat_layer_split_top = {
    "mat_layer", "split_top",
    "the cover cut out of the top layer: a mass on a stiff spring, the foam below stiffened so the mat's static stiffness is unchanged",
    EFFECT_LANDING | EFFECT_DROP, 0, 2,
    { { "surface_mass_kg", 1.0, 3.0, 1, 0 }, { "surface_stiffness_n_per_m", 2e5, 6e5, 1, 0 } },
    split_top_gm, split_top_drop, NULL, NULL, NULL
};

/* ---------------------------------------------------- shock delay --- */

static void each_channel(sim_record *r, void (*fn)(double *, long, double, double, int), double delay_s, int stages)
{
    fn(r->fz_n, r->n, r->dt_s, delay_s, stages);
    fn(r->fy_n, r->n, r->dt_s, delay_s, stages);
    fn(r->mfz_nm, r->n, r->dt_s, delay_s, stages);
}

static void dispersive_post(sim_record *r, const double *p)
{
    /* four lags: a wave whose high frequencies arrive later and weaker */
    each_channel(r, alt_dispersive_delay, p[0] * 1e-3, 4);
}

#define LOAD_DELAY_REF_N 3000.0 /* the foam's wave speed doubles at this load */

/* y(t - tau(t)), tau = tau0 / (1 + |Fz(t - tau0)| / F_ref): the compressed
 * foam carries the wave faster */
static void load_dependent_one(const double *src, double *dst, const double *fz, long n, double dt_s, double tau0_s)
{
    long k;
    for (k = 0; k < n; ++k) {
        double t = (double)k * dt_s;
        double t0 = t - tau0_s;
        double load = 0.0;
        double tau;
        if (t0 >= 0.0) {
            long j = (long)(t0 / dt_s);
            load = fabs(fz[j < n ? j : n - 1]);
        }
        tau = tau0_s / (1.0 + load / LOAD_DELAY_REF_N);
        dst[k] = series_at(src, (int)n, dt_s, t - tau);
    }
}

static void load_dependent_post(sim_record *r, const double *p)
{
    long n = r->n;
    double *fz = malloc(sizeof(double) * 3 * (size_t)n);
    double *fy;
    double *mz;
    if (fz == NULL) {
        return;
    }
    fy = fz + n;
    mz = fz + 2 * n;
    memcpy(fz, r->fz_n, sizeof(double) * (size_t)n);
    memcpy(fy, r->fy_n, sizeof(double) * (size_t)n);
    memcpy(mz, r->mfz_nm, sizeof(double) * (size_t)n);
    load_dependent_one(fz, r->fz_n, fz, n, r->dt_s, p[0] * 1e-3);
    load_dependent_one(fy, r->fy_n, fz, n, r->dt_s, p[0] * 1e-3);
    load_dependent_one(mz, r->mfz_nm, fz, n, r->dt_s, p[0] * 1e-3);
    free(fz);
}

#define SHEAR_OVER_COMPRESSION 1.8 /* shear waves slower than compression waves (Poisson's ratio ~0.3) */

static void shear_slower_post(sim_record *r, const double *p)
{
    alt_pure_delay(r->fz_n, r->n, r->dt_s, p[0] * 1e-3);
    alt_pure_delay(r->mfz_nm, r->n, r->dt_s, p[0] * 1e-3);
    alt_pure_delay(r->fy_n, r->n, r->dt_s, SHEAR_OVER_COMPRESSION * p[0] * 1e-3);
}

const alt_form alt_shock_dispersive = {
    "shock_delay", "dispersive",
    "a dispersive wave (four first-order lags of the same mean delay) instead of a pure delay",
    EFFECT_LANDING | EFFECT_DROP, 0, 1, { { "mean_delay_ms", 4.0, 12.0, 0, 0 } },
    NULL, NULL, dispersive_post, NULL, NULL
};

const alt_form alt_shock_load_dependent = {
    "shock_delay", "load_dependent",
    "a delay that shrinks as the foam is compressed (wave speed doubling at 3 kN) instead of a constant one",
    EFFECT_LANDING | EFFECT_DROP, 0, 1, { { "unloaded_delay_ms", 6.0, 16.0, 0, 0 } },
    NULL, NULL, load_dependent_post, NULL, NULL
};

const alt_form alt_shock_shear_slower = {
    "shock_delay", "shear_slower",
    "the compression wave delays the vertical force and its moment, the slower shear wave the horizontal force 1.8 x as much",
    EFFECT_LANDING, 0, 1, { { "compression_delay_ms", 3.0, 9.0, 0, 0 } },
    NULL, NULL, shear_slower_post, NULL, NULL
};

/* --------------------------------------------- horizontal law --- */

/* section 3.8.1's first fit (trial 60lb): k1 x|x| + k2 x^3 + k3 x^3|x| */
#define POLY_K1 5820.0
#define POLY_K2 12805000.0
#define POLY_K3 82000000.0

static void thesis_poly_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    s->mat.horiz_law = 2;
    s->mat.horiz_k1 = p[0] * POLY_K1;
    s->mat.horiz_k2 = p[0] * POLY_K2;
    s->mat.horiz_k3 = p[0] * POLY_K3;
}

#define SOFT_START 0.6 /* the small-shear stiffness, of the linear law's */

static void soft_then_stiff_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    double k1 = s->mat.horiz_k1;
    (void)neural;
    s->mat.horiz_law = 3;
    s->mat.horiz_k1 = SOFT_START * k1;
    /* p: how much stiffer than the linear law the mat is at 5 cm */
    s->mat.horiz_k2 = (p[0] + 1.0 - SOFT_START) * k1 / (0.05 * 0.05);
}

const alt_form alt_horiz_thesis_poly = {
    "horiz_nonlin", "thesis_poly",
    "the polynomial law of section 3.8.1 (quadratic to quartic, no linear term: soft at small shear) scaled, instead of linear plus cubic",
    EFFECT_LANDING, 0, 1, { { "poly_scale", 0.3, 1.5, 1, 0 } },
    thesis_poly_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_horiz_soft_then_stiff = {
    "horiz_nonlin", "soft_then_stiff",
    "the linear stiffness 40 % lower at small shear and a cubic term on top (the library keeps the linear stiffness)",
    EFFECT_LANDING, 0, 1, { { "stiffening_at_5cm", 1.0, 4.0, 0, 0 } },
    soft_then_stiff_gm, NULL, NULL, NULL, NULL
};
