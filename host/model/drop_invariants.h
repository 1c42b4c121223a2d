/*
 * drop_invariants.h — the impulse and energy balances of a drop test
 * (core/drop.c), checked step by step on the core's state: the runner
 * (drop_invariants.c) is compiled twice, drop_invariants_q / _d (issue 17).
 *
 * The system is the impactor (with any effective mat mass riding on it)
 * and the mat's layer masses; the ground is outside:
 *
 *   vertical    Δ(m v + Σ m_l v_l) = Σ ((m + Σ m_l) g − F_ground) dt
 *   horizontal  Δ(m_h v_x)         = Σ F_h dt
 *   energy      ΔE = W_passive + W_switch,  E = kinetic + gravity + ½ k z² (every
 *               spring) + the horizontal element's energy while in contact;
 *               W_passive = Σ −(F − k z⁺)·Δz over the springs (their dampers and
 *               no-tension clamp) + (F_h − F_h,elastic)·Δx; W_switch: the
 *               horizontal element's energy appearing or vanishing when the
 *               impactor starts or stops touching (no force does it)
 *
 * drop.c integrates by semi-implicit Euler with the forces of the state at
 * the step's start, so the impulse balances hold to rounding; the energy
 * balance to the integrator's O(dt) energy error (a symplectic method: it
 * oscillates, it does not drift).
 */
#ifndef LM_DROP_INVARIANTS_H
#define LM_DROP_INVARIANTS_H

#include "drop_run.h"

typedef struct drop_inv_result {
    long steps;
    double total_mass_kg;     /* impactor (+ effective mat mass) + layers */
    double worst_vert_mps;    /* worst |cumulative momentum residual| / total mass */
    double worst_horiz_mps;   /* / horizontal mass */
    double worst_energy_j;    /* worst |cumulative energy residual| */
    double t_worst_energy_s;
    double peak_ke_j;
    double work_passive_j;    /* ≤ 0 */
    double work_switch_j;
    unsigned num_flags;
} drop_inv_result;

/* Run spec for spec->t_max_s (the whole window, rebounds included) and
 * check the balances after every step. */
void drop_invariants_q(const drop_spec *spec, drop_inv_result *out);
void drop_invariants_d(const drop_spec *spec, drop_inv_result *out);

#endif
