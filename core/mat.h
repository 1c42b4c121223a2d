/*
 * mat.h — the landing mat (Mills 2005, Chapter 3).
 *
 * Vertical: a chain ground – spring[0] – layer_mass[0] – spring[1] – … –
 * spring[n-1] – top body (an impactor, or the gymnast's foot contact points).
 * Every spring-damper is compression-only (never pulls) and has a selectable
 * law:
 *   MAT_LAW_HUNT_CROSSLEY  F = k·z + r·z·ż   (r in N·s/m², the law that
 *                          reproduces the thesis's tables, docs/MODEL.md §1.1)
 *   MAT_LAW_KELVIN_VOIGT   F = k·z + r·ż     (r in N·s/m)
 * with z ≥ 0 the compression; F is clamped at 0 (no tension).
 *
 * Horizontal: a massless element between the mat surface under a contact
 * point and the ground,
 *   MAT_HLAW_LINEAR  F = −k1·x − r·v·|x|                 (§5.2.1)
 *   MAT_HLAW_POLY    F = −k1·x|x| − k2·x³ − k3·x³|x| − r·v·|x|  (§3.8.1)
 *   MAT_HLAW_LINEAR_CUBIC  F = −k1·x − k2·x³ − r·v·|x|  (the §5.2.1 law with a
 *                    cubic stiffening term: the missing-effect workflow's
 *                    horizontal non-linearity, §3.8)
 * The printed laws are −k1x² − k2x³ − k3x⁴ − r·v·x, stated for x ≥ 0; the
 * |x| forms are their odd (direction-symmetric) extensions, and −r·v·|x|
 * keeps the damper dissipative when the mat springs back (−r·v·x would feed
 * energy in for x < 0).
 *
 * All functions are pure: const parameters in, results out; numeric events
 * go to the caller's num_status. Branch-free where it matters so a step's
 * cost does not depend on whether a spring is in contact.
 */
#ifndef LM_MAT_H
#define LM_MAT_H

#include <stdint.h>
#include "real.h"

#define MAT_MAX_SPRINGS 4
#define MAT_MAX_MASSES (MAT_MAX_SPRINGS - 1)

enum mat_law {
    MAT_LAW_HUNT_CROSSLEY = 0,
    MAT_LAW_KELVIN_VOIGT = 1
};

enum mat_hlaw {
    MAT_HLAW_NONE = 0,
    MAT_HLAW_LINEAR = 1,
    MAT_HLAW_POLY = 2,
    MAT_HLAW_LINEAR_CUBIC = 3
};

typedef struct mat_spring {
    int32_t law;               /* enum mat_law */
    real_t stiffness_n_per_m;  /* k */
    real_t damping;            /* r: N·s/m² (Hunt–Crossley) or N·s/m (Kelvin–Voigt) */
} mat_spring;

typedef struct mat_vert {
    int32_t n_springs;                       /* 1 … MAT_MAX_SPRINGS */
    mat_spring spring[MAT_MAX_SPRINGS];      /* [0] stands on the ground */
    real_t layer_mass_kg[MAT_MAX_MASSES];    /* mass above spring i, i < n_springs-1 */
} mat_vert;

typedef struct mat_vert_state {
    real_t disp_m[MAT_MAX_MASSES];   /* downward displacement of each layer mass */
    real_t vel_mps[MAT_MAX_MASSES];  /* downward velocity */
} mat_vert_state;

typedef struct mat_horiz {
    int32_t law;        /* enum mat_hlaw */
    real_t k1;          /* LINEAR: N/m; POLY: N/m² */
    real_t k2;          /* POLY, LINEAR_CUBIC: N/m³ */
    real_t k3;          /* POLY: N/m⁴ */
    real_t damping_ns_per_m2; /* r of −r·v·|x| */
} mat_horiz;

#define mat_spring_force LM_NS(mat_spring_force)
#define mat_vert_spring_forces LM_NS(mat_vert_spring_forces)
#define mat_vert_layer_accel LM_NS(mat_vert_layer_accel)
#define mat_vert_rest_state LM_NS(mat_vert_rest_state)
#define mat_horiz_force LM_NS(mat_horiz_force)
#define mat_vert_surface_disp LM_NS(mat_vert_surface_disp)
#define mat_horiz_energy LM_NS(mat_horiz_energy)

/* Force of one compression-only spring-damper at compression z (m, > 0
 * compressed) and compression rate zdot (m/s). Always >= 0. */
/* (inline: called per layer and stage from gm_contact.c, issue 14) */
/* (chk as a guarded body's, real.h: 1 checked; 0 only inside the contact's
 * box, gm_contact.c) */
static inline real_t mat_spring_force_k(num_status *st, const mat_spring *s, real_t z_m, real_t zdot_mps, int chk)
{
    /* Both laws are evaluated every call (cheap) and the one in use is
     * selected, so the cost does not depend on the data. */
    real_t elastic = R_MUL_K(chk, st, s->stiffness_n_per_m, z_m);
    real_t rate = (s->law == MAT_LAW_KELVIN_VOIGT) ? zdot_mps : R_MUL_K(chk, st, z_m, zdot_mps);
    real_t f = R_ADD_K(chk, st, elastic, R_MUL_K(chk, st, s->damping, rate));
    /* compression only: no force out of contact, never a pull */
    real_t in_contact = (z_m > R_ZERO) ? f : R_ZERO;
    return r_max(in_contact, R_ZERO);
}

static inline real_t mat_spring_force(num_status *st, const mat_spring *s, real_t z_m, real_t zdot_mps)
{
    return mat_spring_force_k(st, s, z_m, zdot_mps, 1);
}

/* mat_horiz_force (below) in the chk form */
static inline real_t mat_horiz_force_k(num_status *st, const mat_horiz *h, real_t x_m, real_t v_mps, int chk)
{
    real_t ax = (x_m < R_ZERO) ? R_NEG_K(chk, st, x_m) : x_m;
    real_t damping = R_MUL_K(chk, st, h->damping_ns_per_m2, R_MUL_K(chk, st, v_mps, ax));
    real_t elastic;
    if (h->law == MAT_HLAW_POLY) {
        /* k1 x|x| + k2 x^3 + k3 x^3|x| = x|x| (k1 + k2|x| + k3 x^2), in Horner
         * form with the large coefficients multiplied first: the terms stay
         * far above the Q32.32 resolution (x^4 itself would be ~1e-7). */
        real_t p = R_ADD_K(chk, st, R_MUL_K(chk, st, R_ADD_K(chk, st, R_MUL_K(chk, st, h->k3, ax), h->k2), ax), h->k1);
        elastic = R_MUL_K(chk, st, R_MUL_K(chk, st, p, x_m), ax);
    } else if (h->law == MAT_HLAW_LINEAR) {
        elastic = R_MUL_K(chk, st, h->k1, x_m);
    } else if (h->law == MAT_HLAW_LINEAR_CUBIC) {
        /* k1 x + k2 x^3, the large k2 multiplied first (k2 x ~ 1e6 at most) */
        elastic = R_DOT2_K(chk, st, h->k1, x_m, R_MUL_K(chk, st, R_MUL_K(chk, st, h->k2, x_m), x_m), x_m);
    } else {
        return R_ZERO;
    }
    return R_NEG_K(chk, st, R_ADD_K(chk, st, elastic, damping));
}

/* Forces (N, >= 0) in every spring of the chain, given the displacement and
 * velocity (downward) of the top body; force_n[i] for spring i. */
void mat_vert_spring_forces(num_status *st, const mat_vert *m, const mat_vert_state *s,
                            real_t top_disp_m, real_t top_vel_mps, real_t force_n[MAT_MAX_SPRINGS]);

/* Downward acceleration of each layer mass from the spring forces and
 * gravity (g in m/s², 0 for the thesis's gravity-free tables). */
void mat_vert_layer_accel(num_status *st, const mat_vert *m, const real_t force_n[MAT_MAX_SPRINGS],
                          real_t gravity_mps2, real_t accel_out[MAT_MAX_MASSES]);

/* Layer masses at rest under their own weight (static sag), zero velocity. */
void mat_vert_rest_state(num_status *st, const mat_vert *m, real_t gravity_mps2, mat_vert_state *out);

/* Downward displacement of the surface the top body presses on (the top
 * layer mass, or the ground for a single-spring mat). */
real_t mat_vert_surface_disp(const mat_vert *m, const mat_vert_state *s);

/* Horizontal force (N) on the body at horizontal deformation x (m) and
 * velocity v (m/s) of the contact point relative to its anchor. */
real_t mat_horiz_force(num_status *st, const mat_horiz *h, real_t x_m, real_t v_mps);

/* Elastic energy (J) of the horizontal element at deformation x (m): the
 * integral of its elastic force, so that -dE/dx = mat_horiz_force(x, 0). */
real_t mat_horiz_energy(num_status *st, const mat_horiz *h, real_t x_m);

#endif
