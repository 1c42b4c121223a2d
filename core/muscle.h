/*
 * muscle.h — the torque generators of §4.1 and §4.2.7: the nine-parameter
 * torque / angle / angular-velocity function, its differential activation,
 * the quintic activation ramps, and the contractile-component (CC) solve of
 * the CC + series-elastic (SEC) models 2 and 3.
 *
 * Units are the thesis's: angles in degrees, angular velocities in °/s
 * (positive = concentric), torques in N·m. All functions are pure and run
 * a fixed number of operations whatever the data (fixed iteration counts,
 * both branches of piecewise laws evaluated and selected), so a step costs
 * the same instructions every time.
 */
#ifndef LM_MUSCLE_H
#define LM_MUSCLE_H

#include "gm_model.h"

/* Newton iterations of the differential-activation solve a(ω) (model 1
 * and the touchdown state; warm-started from the previous evaluation). */
#define MUSCLE_NEWTON_ITERS 3

#define muscle_ramp_level LM_NS(muscle_ramp_level)
#define muscle_ninep_derive LM_NS(muscle_ninep_derive)
#define muscle_velocity_torque LM_NS(muscle_velocity_torque)
#define muscle_angle_factor LM_NS(muscle_angle_factor)
#define muscle_diff_activation LM_NS(muscle_diff_activation)
#define muscle_omega_of_a LM_NS(muscle_omega_of_a)
#define muscle_torque_direct LM_NS(muscle_torque_direct)
#define muscle_cc_solve LM_NS(muscle_cc_solve)
#define muscle_a_bounds LM_NS(muscle_a_bounds)
#define muscle_cc_point LM_NS(muscle_cc_point)
#define muscle_cc_branch_of LM_NS(muscle_cc_branch_of)
#define muscle_cc_start LM_NS(muscle_cc_start)
#define muscle_cc_solve_checked LM_NS(muscle_cc_solve_checked)
#define muscle_cc_box_derive LM_NS(muscle_cc_box_derive)

/* The box of the CC solve's inputs inside which it runs unchecked, if
 * muscle_cc_box_derive proved that for the muscle (muscle.c): activation,
 * CC and SEC angle (°), the joint's SEC stretch rate (°/s). Far beyond any
 * landing's values (activation <= 2 from the loader's levels, angles within
 * a turn or two, rates below 10^4 °/s), so the solve's cost does not
 * depend on the state. */
#define MUSCLE_BOX_ACT RC(4.0)
#define MUSCLE_BOX_ANGLE_DEG RC(4096.0)
#define MUSCLE_BOX_RATE_DPS RC(65536.0)

/* Activation at time t: start + (end - start) q(t / duration),
 * q(x) = x^3 (6x^2 - 15x + 10), x clamped to [0, 1]. */
/* (inline: called per muscle and stage from gm_muscles.c, issue 14) */
static inline real_t muscle_ramp_level(num_status *st, const gm_ramp *r, real_t t_s)
{
    /* delay_s (0 unless an electromechanical delay is modelled) shifts the
     * ramp; before it the level is the start level */
    real_t x = r_clamp(r_mul(st, r_sub(st, t_s, r->delay_s), r->inv_duration_per_s), R_ZERO, R_ONE);
    /* q(x) = x^3 (x (6x - 15) + 10); 6x as x 6.0, exact. Range analysis
     * (Q32.32, issue 14): x is clamped to [0, 1], so every product with x
     * or a power of it is a unit multiply, and the sums are bounded: 6x in
     * [0, 6], 6x - 15 in [-15, -9], x (6x - 15) in [-15, 0], inner in
     * [-5, 10], x^2, x^3 in [0, 1], q in [-5, 10] (all far below 2^30): no
     * test is needed and none could fire (the same values as the checked
     * operations: tests/test_muscle.c). The last two steps take the
     * model's levels and stay checked. */
    real_t inner = r_add_b(st, r_mul_unit(st, r_sub_b(st, r_mul_unit(st, RC(6.0), x), RC(15.0)), x), RC(10.0));
    real_t x3 = r_mul_unit(st, r_mul_unit(st, x, x), x);
    real_t q = r_mul_unit(st, inner, x3);
    return r_add(st, r->start, r_mul(st, r_sub(st, r->end, r->start), q));
}

/* Fill the derived fields of fn (Tc, C, Tmax = 1.5 T0, ωe with k = 4.3,
 * amid). Done once when a model is built. */
void muscle_ninep_derive(num_status *st, gm_ninep *fn);

/* The four-parameter torque–velocity curve T(ω) (no activation, no angle):
 *   ω >= 0: C/(ωc + ω) - Tc             (concentric, Hill hyperbola)
 *   ω <  0: Tmax - (Tmax - T0) ωe/(ωe - ω) (eccentric, T0 at 0, -> Tmax)
 * The printed eccentric form E/(ωe + ω) + Tmax has a pole at ω = -ωe; this
 * is its mirror image that meets the concentric branch at T0 with k times
 * its slope (docs/MODEL.md §3). dT/dω is returned in *slope (N·m per °/s). */
real_t muscle_velocity_torque(num_status *st, const gm_ninep *fn, real_t w_dps, real_t *slope);

/* 1 - r (θ - θopt)^2, floored at `floor` (the fit goes negative outside the
 * measured range, §5.2.3); r is r_long_per_deg2 on the side where the
 * muscle is longer than at the optimum. */
real_t muscle_angle_factor(num_status *st, const gm_ninep *fn, real_t angle_deg, real_t floor);

/* ω(a) from the differential-activation relation
 *   ω - ω1 = m (a - amid) / ((1 - a)(a - amin)),  amin < a < 1,
 * and dω/da in *dw_da. */
real_t muscle_omega_of_a(num_status *st, const gm_ninep *fn, real_t a, real_t *dw_da);

/* a(ω): the root in (amin, 1) of the relation above, by safeguarded
 * Newton iterations warm-started at a_guess. */
real_t muscle_diff_activation(num_status *st, const gm_ninep *fn, real_t w_dps, real_t a_guess);

/* Bracket [a_lo, a_hi] in which ω(a) stays within ±speed_limit, and a(0). */
void muscle_a_bounds(num_status *st, const gm_ninep *fn, real_t speed_limit_dps, real_t *a_lo, real_t *a_hi,
                     real_t *a_zero);

/* Model 1 torque generator: A · a(ω) · T(ω) · f(θ). *a_state holds the
 * warm start of the differential activation and is updated. */
real_t muscle_torque_direct(num_status *st, const gm_ninep *fn, real_t activation, real_t angle_deg,
                            real_t w_dps, real_t floor, real_t *a_state);

/* Models 2/3: find the CC concentric velocity ω with
 *   A f(θcc) a(ω) T(ω) = K θsec + R (θsec_rate_from_joint + ω)
 * where θsec_rate_from_joint is the SEC stretch rate the joint alone
 * causes (°/s). Returns ω (°/s) and the SEC torque in *t_sec (>= 0).
 * *ms: the warm start (a_prev, with its point `at` on branch `branch`),
 * updated. *residual_nm: |LHS - RHS| at the answer.
 * Cost: the branch test at ω = 0; one safeguarded Newton step from the
 * warm start, whose a-only quantities (ω, a T, d(aT)/da, dω/da) were kept
 * by the previous solve (or, after a branch change, where the start clamps
 * to a_zero, are model constants: at_zero); one evaluation of the answer.
 * Two divisions: the Newton step's, and the answer's 1/(p D) (muscle.c).
 * The thesis model's landings move by less than the solve's own error when
 * more steps are taken (core/README.md, "Cost of a step"). */
typedef struct muscle_cc_in {
    real_t activation;
    real_t cc_angle_deg;
    real_t sec_angle_deg;        /* stretch of the SEC (negative = slack) */
    real_t sec_rate_joint_dps;   /* SEC stretch rate due to the joint motion */
    real_t sec_k_nm_per_deg;
    real_t sec_r_nms_per_deg;
    real_t floor;
    real_t a_lo;
    real_t a_hi;
    real_t a_zero;               /* a(ω = 0): where the concentric and eccentric branches meet */
    const gm_cc_point *at_zero;  /* the point at a_zero on the concentric [0] and eccentric [1]
                                    branch (gm_derived.at_zero of this muscle) */
    const gm_cc_branch *branch;  /* the two branches (gm_derived.cc_branch; muscle_cc_branch_of) */
    int32_t fast;                /* muscle_cc_box_derive's answer (gm_derived.cc_fast): 1 = the solve
                                    may run unchecked inside the box */
    const gm_cc_point *bound;    /* its bounds of a point (gm_derived.cc_bound), the warm start's
                                    box (read only if fast) */
} muscle_cc_in;

real_t muscle_cc_solve(num_status *st, const gm_ninep *fn, const muscle_cc_in *in, gm_muscle_state *ms,
                       real_t *t_sec, real_t *residual_nm);

/* The same solve with every operation checked (the reference of the
 * guarded form, tests/test_muscle.c). */
real_t muscle_cc_solve_checked(num_status *st, const gm_ninep *fn, const muscle_cc_in *in, gm_muscle_state *ms,
                               real_t *t_sec, real_t *residual_nm);

/* The range proof of the solve's unchecked form for one muscle (model
 * set-up): from the constants of *in (sec_k, sec_r, floor, a_lo, a_hi,
 * a_zero, branch; the per-step inputs are not read) and the box above,
 * bounds of every intermediate (muscle.c lists them); returns 1 if all are
 * at most 2^28, and the bounds of a point in *bound. */
int32_t muscle_cc_box_derive(const gm_ninep *fn, const muscle_cc_in *in, gm_cc_point *bound);

/* The a-only quantities of a CC solve at a on branch sigma (+1 concentric,
 * -1 eccentric): ω(a), a T(ω(a)), their derivatives. One division. */
void muscle_cc_point(num_status *st, const gm_ninep *fn, int32_t sigma, real_t a, gm_cc_point *out);

/* The branch's constants (model set-up: gm_derived.cc_branch). */
void muscle_cc_branch_of(num_status *st, const gm_ninep *fn, int32_t sigma, gm_cc_branch *br);

/* Before the first solve: clamp ms->a_prev into [a_lo, a_hi], set its
 * branch and point (the solve's warm-start invariant). */
void muscle_cc_start(num_status *st, const gm_ninep *fn, const muscle_cc_in *in, gm_muscle_state *ms);

#endif
