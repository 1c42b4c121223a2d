/*
 * mat_step.h — can a mat chain's layer masses be integrated at a model's
 * fixed step? A light layer between stiff springs oscillates faster than
 * the step can follow, and the run then diverges (issue 13's base-run
 * refusal met one: a 10 g layer between two 1e9 N/m springs at the drop
 * model's 10 us step).
 *
 * The bound: with every spring of the chain in compression, layer i sits
 * between spring i (below) and spring i+1 (above). The Rayleigh quotient
 * of the chain's stiffness and mass matrices at the unit vector of layer i
 * is (k_i + k_{i+1}) / m_i, so the chain's highest undamped frequency is
 * at least omega_i = sqrt((k_i + k_{i+1}) / m_i). For both laws of
 * core/mat.h (Hunt–Crossley, Kelvin–Voigt) k is the linear stiffness.
 * An explicit integrator is unstable for an undamped mode with omega dt
 * beyond its limit: 2 for the drop model's semi-implicit Euler (damping
 * only lowers it there), 2 sqrt(2) for the gymnast's classical
 * Runge-Kutta (on the imaginary axis; damping moves the eigenvalue off
 * it). Beyond the limit the run will diverge; below it, it may still
 * (this is a lower bound), which the runs' number flags then show.
 */
#ifndef LM_MODEL_MAT_STEP_H
#define LM_MODEL_MAT_STEP_H

#include <stddef.h>

#define MAT_STEP_LIMIT_EULER 2.0
#define MAT_STEP_LIMIT_RK4 2.8284271247461903

typedef struct mat_step_check {
    int layer;       /* the layer mass with the largest omega dt; -1: the chain has none */
    double omega_dt; /* sqrt((k_below + k_above) / m) dt there (0 for none) */
    double mass_kg;  /* its mass */
    double k_below_n_per_m, k_above_n_per_m;
} mat_step_check;

/* the worst layer of a chain of n_springs springs k[] with n_springs - 1
 * layer masses m[] (kg) between them, at step dt_s */
mat_step_check mat_step_worst(int n_springs, const double *k_n_per_m, const double *mass_kg, double dt_s);

/* "" when omega dt is within limit, else one sentence on the layer
 * (n bytes at most, always terminated) */
void mat_step_describe(const mat_step_check *c, double limit, const char *integrator, char *buf, size_t n);

#endif
