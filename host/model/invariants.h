/*
 * invariants.h — does a landing obey mechanics? Checked on the outputs a run
 * reports (the gm_sample stream, i.e. what `landing simulate --trace`
 * writes), not on the core's internals (issue 17):
 *
 *   linear    Δ(M v_com) = ∫ (Σ contact force − M g) dt        per axis, m/s
 *   angular   ΔH_com     = ∫ moment of the contact forces about the CoM dt
 *   energy    ΔE         = ∫ (muscle power + passive power) dt + anchor moves
 *             E = kinetic + potential + elastic (gymnast and mat)
 *
 * Each residual is cumulative from touchdown (what a reviewer integrating
 * the trace sees) and the worst |residual| over the run is kept. The
 * integrals use the step's forces as the core reports them: the
 * Runge–Kutta-weighted means of the four stages, so the sums are exactly
 * what the integrator applied and a residual measures its truncation
 * error on these (non-linear) functions of the state, plus rounding.
 *
 * Tolerances (the acceptance of issue 17; core/README.md says why the
 * 0.5 ms step meets them): linear 0.005 m/s, angular 1 % of the run's
 * peak |H|, energy 1 % of the run's peak kinetic energy.
 */
#ifndef LM_INVARIANTS_H
#define LM_INVARIANTS_H

#include <stdio.h>

#include "gm_spec.h"

#define GM_INV_TOL_LINEAR_MPS 0.005
#define GM_INV_TOL_ANGULAR_FRAC 0.01
#define GM_INV_TOL_ENERGY_FRAC 0.01

enum { GM_INV_VX = 0, GM_INV_VY, GM_INV_H, GM_INV_E, GM_INV_N };

typedef struct gm_inv_worst {
    double value;      /* largest |cumulative residual| (m/s, kg m^2/s, J) */
    double t_s;        /* the sample time where it occurred */
} gm_inv_worst;

typedef struct gm_invariants {
    double mass_kg;        /* skeleton + wobbling masses */
    double gravity_mps2;
    long n;                /* samples seen */
    gm_sample first;
    gm_sample prev;
    double impulse_ns[2];  /* ∫ net external force dt: travel direction, up */
    double ang_impulse;    /* ∫ moment about the CoM dt */
    double work_active_j;  /* ∫ muscle power dt */
    double work_passive_j; /* ∫ passive power dt (<= 0: dissipated) */
    double reanchor_j;     /* Σ of the anchor moves' energy */
    double peak_abs_h;     /* peak |H| (kg m^2/s) */
    double peak_ke_j;
    gm_inv_worst worst[GM_INV_N];
} gm_invariants;

/* Start a check of a landing built from spec (its mass and gravity). */
void gm_inv_init(gm_invariants *iv, const gm_spec *spec);
/* Feed every sample of the run, in order. */
void gm_inv_add(gm_invariants *iv, const gm_sample *s);
/* A gm_sample_fn that feeds ctx (a gm_invariants). */
void gm_inv_sample_cb(void *ctx, const gm_sample *s);

/* The tolerance of invariant k and the worst residual as a fraction of it
 * (<= 1: within). */
double gm_inv_tolerance(const gm_invariants *iv, int k);
double gm_inv_ratio(const gm_invariants *iv, int k);
/* 1 if every invariant is within its tolerance. */
int gm_inv_ok(const gm_invariants *iv);
/* Name and unit of invariant k. */
const char *gm_inv_name(int k);
const char *gm_inv_unit(int k);

/* The table `simulate --check-invariants` prints. */
void gm_inv_print(FILE *f, const gm_invariants *iv);

/* Total mass (skeleton + wobbling masses) of the gymnast spec describes. */
double gm_spec_total_mass_kg(const gm_spec *spec);

#endif
