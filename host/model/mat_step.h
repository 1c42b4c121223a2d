/*
 * mat_step.h — can a mat chain's layer masses be integrated at a model's
 * fixed step? A light layer between stiff or strongly damped springs moves
 * faster than the step can follow, and the run then diverges or, where a
 * spring goes slack (they push only), rattles: its numbers are then not
 * the model's (tests/test_mat.c: a drop's peak 2.1-3 x the converged one,
 * or a divergence; issue 13's base-run refusal met one, a 10 g layer
 * between two 1e9 N/m springs at the drop model's 10 us step).
 *
 * The test, per layer i: the layer alone, between spring i (below) and
 * spring i+1 (above) with everything else held still, is the linear
 * oscillator m x'' + c x' + k x = 0 with k = k_i + k_{i+1} and c the two
 * springs' Kelvin–Voigt dampings (a Hunt–Crossley damping r z grows with
 * the compression and is left out: it is zero at first contact). The
 * integrator's one-step map of that oscillator is computed exactly, and
 * the layer is refused when the map grows (spectral radius > 1):
 *   - semi-implicit Euler (the drop model, core/drop.h): v' = v + h a(x, v),
 *     x' = x + h v'; undamped, stable for omega h <= 2;
 *   - classical Runge-Kutta (the gymnast, core/gm_step.c): R(z) = 1 + z +
 *     z^2/2 + z^3/6 + z^4/24 at z = lambda h for both roots lambda;
 *     undamped, stable for omega h <= 2 sqrt 2.
 * For the stiffness alone this is a lower bound on the chain's highest
 * frequency (the Rayleigh quotient at layer i's unit vector is k / m), so
 * an undamped layer refused here is unstable in the chain too; with
 * damping, and for heavy neighbours generally, the layer's own mode is the
 * chain's fastest one to within the coupling. A chain that passes can
 * still diverge (coupled modes, Hunt–Crossley damping under load): the
 * runs' number flags then show it (diagnose refuses such a base run).
 */
#ifndef LM_MODEL_MAT_STEP_H
#define LM_MODEL_MAT_STEP_H

#include <stddef.h>

enum mat_step_integrator { MAT_STEP_EULER = 0, MAT_STEP_RK4 = 1 };

typedef struct mat_step_check {
    int layer;         /* the layer with the largest growth a step; -1: the chain has none */
    double growth;     /* its one-step map's spectral radius (> 1: unstable) */
    double omega_dt;   /* sqrt(k / m) h there */
    double damping_dt; /* c h / m there */
    double mass_kg, k_n_per_m, c_ns_per_m;
} mat_step_check;

/* the worst layer of a chain of n_springs springs (laws as core/mat.h:
 * 0 Hunt–Crossley, 1 Kelvin–Voigt; stiffness k, damping) with n_springs - 1
 * layer masses between them, at step dt_s */
mat_step_check mat_step_worst(int n_springs, const int *law, const double *k_n_per_m, const double *damping,
                              const double *mass_kg, double dt_s, int integrator);

/* "" when the worst layer's map does not grow, else one sentence on it
 * (n bytes at most, always terminated) */
void mat_step_describe(const mat_step_check *c, int integrator, char *buf, size_t n);

/* the same for a mat read from the data (section sec of d): an error at
 * the line of the worst layer's mass; returns 1 if it was refused */
struct ini_doc;
int mat_step_ini_check(struct ini_doc *d, const char *sec, int n_springs, const int *law, const double *k_n_per_m,
                       const double *damping, const double *mass_kg, double dt_s, int integrator);

#endif
