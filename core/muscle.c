/*
 * muscle.c — torque generators and their contractile component. See muscle.h.
 */
#include "muscle.h"
#include "muscle_cc.h"

/* ratio of the slopes of the eccentric and concentric branches at ω = 0
 * (Huxley's value, §4.2.7) and Tmax / T0 (Table 4.6) */
#define MUSCLE_K_SLOPE RC(4.3)
#define MUSCLE_TMAX_RATIO RC(1.5)
/* Newton iterations used where no warm start exists (model set-up) */
#define MUSCLE_COLD_ITERS 60


void muscle_ninep_derive(num_status *st, gm_ninep *fn)
{
    real_t sum = r_add(st, fn->wmax_dps, fn->wc_dps);
    fn->tc_nm = r_div(st, r_mul(st, fn->t0_nm, fn->wc_dps), fn->wmax_dps);
    fn->c_nm_dps = r_mul(st, fn->tc_nm, sum);
    fn->tmax_nm = r_mul(st, MUSCLE_TMAX_RATIO, fn->t0_nm);
    /* ωe = (Tmax - T0)/(k T0) · ωmax ωc/(ωmax + ωc) = (0.5/k) · ωmax ωc/(ωmax + ωc) */
    fn->we_dps = r_mul(st, r_div(st, r_sub(st, MUSCLE_TMAX_RATIO, R_ONE), MUSCLE_K_SLOPE),
                       r_div(st, r_mul(st, fn->wmax_dps, fn->wc_dps), sum));
    fn->amid = r_mul_unit(st, r_add(st, fn->amin, R_ONE), RC(0.5));
    fn->ecc_num_nm_dps = r_neg(st, r_mul(st, r_sub(st, fn->tmax_nm, fn->t0_nm), fn->we_dps));
}

real_t muscle_velocity_torque(num_status *st, const gm_ninep *fn, real_t w_dps, real_t *slope)
{
    /* Both branches have the form base + num/den; choose the operands,
     * then divide once (the cost is the same for either branch). */
    int concentric = (w_dps >= R_ZERO);
    real_t base = concentric ? r_neg(st, fn->tc_nm) : fn->tmax_nm;
    real_t num = concentric ? fn->c_nm_dps
                            : r_neg(st, r_mul(st, r_sub(st, fn->tmax_nm, fn->t0_nm), fn->we_dps));
    real_t den = concentric ? r_add(st, fn->wc_dps, w_dps) : r_sub(st, fn->we_dps, w_dps);
    real_t inv_den = r_div(st, R_ONE, den);
    real_t ratio = r_mul(st, num, inv_den);
    /* d/dω of num/den: concentric -num/den^2, eccentric (den = ωe - ω) +num/den^2 */
    real_t d = r_mul(st, ratio, inv_den);
    *slope = concentric ? r_neg(st, d) : d;
    return r_add(st, base, ratio);
}

real_t muscle_omega_of_a(num_status *st, const gm_ninep *fn, real_t a, real_t *dw_da)
{
    real_t p = r_mul(st, r_sub(st, R_ONE, a), r_sub(st, a, fn->amin)); /* (1-a)(a-amin) > 0 */
    real_t n = r_sub(st, a, fn->amid);
    real_t dp = r_sub(st, r_add(st, R_ONE, fn->amin), r_mul_i(st, a, 2)); /* P'(a) */
    real_t inv_p = r_div(st, R_ONE, p);
    real_t t = r_mul(st, n, inv_p);
    /* ω = ω1 + m n/p ; dω/da = m (p - n p')/p^2 = m (1 - t p')/p */
    *dw_da = r_mul(st, r_mul(st, fn->m_dps, r_sub(st, R_ONE, r_mul(st, t, dp))), inv_p);
    return r_add(st, fn->w1_dps, r_mul(st, fn->m_dps, t));
}

real_t muscle_angle_factor(num_status *st, const gm_ninep *fn, real_t angle_deg, real_t floor)
{
    return angle_factor_k(st, fn, angle_deg, floor, 1);
}

MUSCLE_INLINE real_t bracketed_step(num_status *st, real_t a, real_t g, real_t dg, real_t *lo, real_t *hi)
{
    return bracketed_step_k(st, a, g, dg, lo, hi, 1);
}

/* a(ω) as the root of g(a) = u (1-a)(a-amin) - m (a - amid), u = ω - ω1:
 * a smooth quadratic with g(amin) > 0 > g(1), so exactly one root lies in
 * (amin, 1). Safeguarded Newton: keep the bracket, bisect when a Newton
 * step would leave it. */
static real_t diff_activation_iters(num_status *st, const gm_ninep *fn, real_t w_dps, real_t a_guess, int iters)
{
    real_t u = r_sub(st, w_dps, fn->w1_dps);
    real_t lo = fn->amin;
    real_t hi = R_ONE;
    real_t a = r_clamp(a_guess, fn->amin, R_ONE);
    int i;
    for (i = 0; i < iters; ++i) {
        real_t g = r_sub(st, r_mul(st, u, r_mul(st, r_sub(st, R_ONE, a), r_sub(st, a, fn->amin))),
                         r_mul(st, fn->m_dps, r_sub(st, a, fn->amid)));
        real_t dg = r_sub(st, r_mul(st, u, r_sub(st, r_add(st, R_ONE, fn->amin), r_mul_i(st, a, 2))), fn->m_dps);
        a = bracketed_step(st, a, g, dg, &lo, &hi);
    }
    return a;
}

real_t muscle_diff_activation(num_status *st, const gm_ninep *fn, real_t w_dps, real_t a_guess)
{
    return diff_activation_iters(st, fn, w_dps, a_guess, MUSCLE_NEWTON_ITERS);
}

void muscle_a_bounds(num_status *st, const gm_ninep *fn, real_t speed_limit_dps, real_t *a_lo, real_t *a_hi,
                     real_t *a_zero)
{
    *a_lo = diff_activation_iters(st, fn, r_neg(st, speed_limit_dps), fn->amid, MUSCLE_COLD_ITERS);
    *a_hi = diff_activation_iters(st, fn, speed_limit_dps, fn->amid, MUSCLE_COLD_ITERS);
    *a_zero = diff_activation_iters(st, fn, R_ZERO, fn->amid, MUSCLE_COLD_ITERS);
}

real_t muscle_torque_direct(num_status *st, const gm_ninep *fn, real_t activation, real_t angle_deg,
                            real_t w_dps, real_t floor, real_t *a_state)
{
    real_t slope;
    real_t a = muscle_diff_activation(st, fn, w_dps, *a_state);
    real_t t = muscle_velocity_torque(st, fn, w_dps, &slope);
    real_t f = muscle_angle_factor(st, fn, angle_deg, floor);
    *a_state = a;
    return r_mul(st, r_mul(st, activation, f), r_mul(st, a, t));
}

/* The CC solve works on one branch of T(ω) at a time (chosen once per
 * solve, below), written as T = base + num / (k0 + σ ω), σ = +1 concentric
 * (base -Tc, num C, k0 ωc), -1 eccentric (base Tmax, num -(Tmax - T0) ωe,
 * k0 ωe). With ω = ω1 + m n / p, n = a - amid, p = (1 - a)(a - amin) > 0:
 *     k0 + σ ω = D / p,   D = k1 p + σ m n,   k1 = k0 + σ ω1,
 * and D > 0 inside the branch's bracket (k0 + σ ω > 0 there). So one
 * division X = 1/(p D) gives both reciprocals a point needs:
 * 1/p = D X and 1/(k0 + σ ω) = p/D = p (p X). */
void muscle_cc_branch_of(num_status *st, const gm_ninep *fn, int32_t sigma, gm_cc_branch *br)
{
    int conc = (sigma > 0);
    br->base_nm = conc ? r_neg(st, fn->tc_nm) : fn->tmax_nm;
    br->num_nm_dps = conc ? fn->c_nm_dps : fn->ecc_num_nm_dps;
    br->k1_dps = conc ? r_add(st, fn->wc_dps, fn->w1_dps) : r_sub(st, fn->we_dps, fn->w1_dps);
    br->msig_dps = conc ? fn->m_dps : r_neg(st, fn->m_dps);
}

void muscle_cc_point(num_status *st, const gm_ninep *fn, int32_t sigma, real_t a, gm_cc_point *out)
{
    gm_cc_branch br;
    muscle_cc_branch_of(st, fn, sigma, &br);
    cc_point_k(st, fn, &br, sigma, a, out, 1);
}

real_t muscle_cc_solve(num_status *st, const gm_ninep *fn, const muscle_cc_in *in, gm_muscle_state *ms,
                       real_t *t_sec, real_t *residual_nm)
{
    return muscle_cc_solve_inline(st, fn, in, ms, t_sec, residual_nm);
}

real_t muscle_cc_solve_checked(num_status *st, const gm_ninep *fn, const muscle_cc_in *in, gm_muscle_state *ms,
                               real_t *t_sec, real_t *residual_nm)
{
    return cc_solve_k(st, fn, in, ms, t_sec, residual_nm, 1);
}

void muscle_cc_start(num_status *st, const gm_ninep *fn, const muscle_cc_in *in, gm_muscle_state *ms)
{
    ms->branch = (ms->a_prev >= in->a_zero) ? 1 : -1;
    ms->a_prev = r_clamp(ms->a_prev, in->a_lo, in->a_hi);
    cc_point_k(st, fn, &in->branch[(ms->branch > 0) ? 0 : 1], ms->branch, ms->a_prev, &ms->at, 1);
}

/* ---- the range proof of the solve's unchecked form --------------------- *
 *
 * Upper bounds of |.| for every intermediate of cc_point_k and cc_solve_k,
 * line for line, from the muscle's constants and the box of the solve's
 * inputs; the solve runs unchecked only if every bound, and every constant
 * the bodies add, is at most MUSCLE_BOUND_LIMIT = 2^28. That is 4 times
 * below what the unchecked forms need (r_mul_b: a product below 2^30 - 1;
 * r_add_b, r_sub_b: operands below 2^30), which covers the rounding of the
 * bounds themselves. The bodies' values differ from the exact ones by
 * their rounding (2^-33 per product, none per sum): every value the bounds
 * rest on from below is at least 2^-16 (p, D) and 2^-20 (p D), and D at
 * least 2^9 times dd's rounding (below); x = 1/(p dd) is at least 2^-26
 * (|p dd| <= 2^28); so each of p, dd, p dd, x, dd x, p x is within 2^-7 of
 * the exact value relatively, and a chain of four such within 2^-5: the
 * reciprocals' bounds carry a slack of 1/8 (`slack`), which covers it. The bounds are computed here
 * with checked arithmetic; any flag also refuses the proof.
 *
 * The point on branch σ for a in its bracket [lo, hi] (cc_solve_k's a is
 * clamped into it, bracketed_step_k keeps it there, its midpoint too):
 *   A = max(|lo|, |hi|) >= |a|; |1 - a| <= E1, |a - amin| <= E2 (linear in
 *   a: largest at an end); |p| <= P = E1 E2; |n| = |a - amid| <= N;
 *   p = (1 - a)(a - amin) is concave, D = k1 p + σ m n too when k1 >= 0, so
 *   on [lo, hi] p >= Pm = min(p(lo), p(hi)) and D >= Dm = min(D(lo), D(hi))
 *   (required: k1 >= 0, Pm >= 2^-16, Dm >= 2^-16, Pm Dm >= 2^-20, and
 *   Dm >= (|k1| + |σ m| + 2) 2^-24, so that dd's rounding, at most
 *   (|k1| + |σ m| + 2) 2^-33, is below 2^-9 of it);
 *   |dd| <= Dx = |k1| P + |σ m| N; |p dd| <= P Dx;
 *   |x| = 1/(p dd) <= X = (9/8) / (Pm Dm) (9/8: the rounding slack);
 *   |inv_p| = |dd x| (= 1/p but for rounding) <= IP = (9/8) / Pm;
 *   |p x| (= 1/dd) <= PX = (9/8) / Dm; |inv_den| <= ID = P PX;
 *   |t| <= T = N IP; |ratio| <= R = |num| ID; |tq| <= TQ = |base| + R;
 *   |dp| <= DP = max(|1 + amin - 2 lo|, |1 + amin - 2 hi|) (linear in a; its
 *   operands 1 + amin, 2a below 1 + |amin|, 2A); |t dp| <= T DP; |1 - t dp| <= S = 1 + T DP;
 *   |m S| <= |m| S; |dw| <= DW = |m| S IP; |d| = |slope| <= SL = R ID;
 *   |m t| <= |m| T; |ω| <= W = |ω1| + |m| T; |a tq| <= AT = A TQ;
 *   |slope dw| <= SL DW; |a slope dw| <= A SL DW; |d(aT)/da| <= DAT = TQ + A SL DW.
 * The solve, with the box |activation| <= MUSCLE_BOX_ACT, |θcc|, |θsec| <=
 * MUSCLE_BOX_ANGLE_DEG, |ρ| <= MUSCLE_BOX_RATE_DPS, and the warm start's
 * point within the bounds of either branch (W, AT, DAT, DW: maxima over
 * the branches; at_zero is such a point):
 *   |θcc - opt| <= DG = box + |opt|; |d d| <= DG^2; |r d d| <= RR DG^2
 *   (RR = max(|r|, |r_long|)); |f| <= 1 + RR DG^2; with r, r_long >= 0
 *   (required) max(f, floor) lies in [floor, max(1, floor)], so its
 *   magnitude is at most F = max(1, |floor|); |af| <= AF = box F;
 *   |K θsec| <= |K| box, |R ρ| <= |R| box, |sec0| <= S0 = their sum;
 *   |af at| <= AF AT, |g0| <= AF AT + S0; |R ω| <= |R| W, |ts| <= TS = S0 + |R| W;
 *   |g| <= AF AT + TS; |af dat| <= AF DAT, |R dω| <= |R| DW, |dg| <= their sum;
 *   |lo + hi| <= 2 max A; the residual as g. */
#define MUSCLE_BOUND_LIMIT R_PROOF_LIMIT
#define MUSCLE_BOUND_FLOOR RC(0.0000152587890625)
#define MUSCLE_BOUND_FLOOR2 RC(0.00000095367431640625)
#define MUSCLE_BOUND_FLOOR3 RC(0.000000059604644775390625) /* 2^-24 */
/* the bracket of each branch is bounded in this many pieces (a bound of a
 * product of two factors over the whole bracket pairs the largest slope
 * with the largest dω/da, which lie at opposite ends). 16, not the first
 * 128 (seventh session): the proof holds for every muscle of models 1-3
 * either way (`landing bench` counts the same instructions a step, so no
 * solve fell back to the checked form), and a model's derive, which the
 * diagnosis pays once per run (15.7 % of its self-test's time at 128), is
 * 8 x cheaper. Fewer pieces only loosen the bounds: a model whose proof
 * then fails runs the checked solve, with the same bits. */
#define MUSCLE_BOUND_PIECES 16

/* b (1 + 1/8): the rounding slack of a reciprocal's bound */
static real_t slack(num_status *st, real_t b)
{
    return r_add(st, b, r_mul_unit(st, b, RC(0.125)));
}

static real_t abs_at_ends(num_status *st, real_t lo, real_t hi, real_t c)
{
    return r_max(r_abs(st, r_sub(st, lo, c)), r_abs(st, r_sub(st, hi, c)));
}

/* bounds of branch br on [lo, hi] into *b (and *a_max); 0 if a precondition fails */
static int cc_point_bounds(num_status *st, const gm_ninep *fn, const gm_cc_branch *br, real_t lo, real_t hi,
                           gm_cc_point *b, real_t *a_max, real_t *worst)
{
    real_t A = r_proof_keep(worst, r_max(r_abs(st, lo), r_abs(st, hi)));
    real_t e1 = r_proof_keep(worst, abs_at_ends(st, lo, hi, R_ONE));
    real_t e2 = r_proof_keep(worst, abs_at_ends(st, lo, hi, fn->amin));
    real_t P = r_proof_keep(worst, r_mul(st, e1, e2));
    real_t N = r_proof_keep(worst, abs_at_ends(st, lo, hi, fn->amid));
    real_t p_lo = r_mul(st, r_sub(st, R_ONE, lo), r_sub(st, lo, fn->amin));
    real_t p_hi = r_mul(st, r_sub(st, R_ONE, hi), r_sub(st, hi, fn->amin));
    real_t pm = r_min(p_lo, p_hi);
    real_t d_lo = r_dot2(st, br->k1_dps, p_lo, br->msig_dps, r_sub(st, lo, fn->amid));
    real_t d_hi = r_dot2(st, br->k1_dps, p_hi, br->msig_dps, r_sub(st, hi, fn->amid));
    real_t dm = r_min(d_lo, d_hi);
    real_t m = r_abs(st, fn->m_dps);
    real_t dx;
    real_t IP;
    real_t ID;
    real_t T;
    real_t R;
    real_t TQ;
    real_t DP;
    real_t S;
    real_t DW;
    real_t SL;
    /* dd's own rounding, at most (|k1| + |σ m| + 2) 2^-33 (two products of
     * a rounded p and n, and their sum), is at most 2^-9 of Dm */
    real_t dd_err = r_mul_unit(st, r_add(st, r_add(st, r_abs(st, br->k1_dps), r_abs(st, br->msig_dps)), RC(2.0)),
                               MUSCLE_BOUND_FLOOR3);
    int ok = (br->k1_dps >= R_ZERO) && (pm >= MUSCLE_BOUND_FLOOR) && (dm >= MUSCLE_BOUND_FLOOR) && (lo <= hi) &&
             (r_mul(st, pm, dm) >= MUSCLE_BOUND_FLOOR2) && (dm >= dd_err);
    if (!ok) {
        pm = R_ONE; /* (harmless values: the proof is refused anyway) */
        dm = R_ONE;
    }
    r_proof_keep(worst, r_abs(st, fn->amin));
    r_proof_keep(worst, r_abs(st, fn->amid));
    r_proof_keep(worst, r_abs(st, fn->w1_dps));
    r_proof_keep(worst, m);
    r_proof_keep(worst, r_abs(st, br->k1_dps));
    r_proof_keep(worst, r_abs(st, br->msig_dps));
    r_proof_keep(worst, r_abs(st, br->num_nm_dps));
    r_proof_keep(worst, r_abs(st, br->base_nm));
    r_proof_keep(worst, r_mul(st, r_abs(st, br->k1_dps), P));
    r_proof_keep(worst, r_mul(st, r_abs(st, br->msig_dps), N));
    dx = r_proof_keep(worst, r_add(st, r_mul(st, r_abs(st, br->k1_dps), P), r_mul(st, r_abs(st, br->msig_dps), N)));
    r_proof_keep(worst, r_mul(st, P, dx));
    r_proof_keep(worst, slack(st, r_div(st, R_ONE, r_mul(st, pm, dm)))); /* x */
    /* dd x = 1/p and p x = 1/dd but for the rounding (relative 2^-5 at
     * most, see above) */
    IP = r_proof_keep(worst, slack(st, r_div(st, R_ONE, pm)));
    ID = r_proof_keep(worst, r_mul(st, P, r_proof_keep(worst, slack(st, r_div(st, R_ONE, dm)))));
    T = r_proof_keep(worst, r_mul(st, N, IP));
    R = r_proof_keep(worst, r_mul(st, r_abs(st, br->num_nm_dps), ID));
    TQ = r_proof_keep(worst, r_add(st, r_abs(st, br->base_nm), R));
    /* dp = (1 + amin) - 2a, linear in a: largest at an end */
    r_proof_keep(worst, r_add(st, R_ONE, r_abs(st, fn->amin)));
    r_proof_keep(worst, r_mul_i(st, A, 2));
    DP = r_proof_keep(worst, r_max(r_abs(st, r_sub(st, r_add(st, R_ONE, fn->amin), r_mul_i(st, lo, 2))),
                           r_abs(st, r_sub(st, r_add(st, R_ONE, fn->amin), r_mul_i(st, hi, 2)))));
    S = r_proof_keep(worst, r_add(st, R_ONE, r_proof_keep(worst, r_mul(st, T, DP))));
    DW = r_proof_keep(worst, r_mul(st, r_proof_keep(worst, r_mul(st, m, S)), IP));
    SL = r_proof_keep(worst, r_mul(st, R, ID));
    b->w_dps = r_proof_keep(worst, r_add(st, r_abs(st, fn->w1_dps), r_proof_keep(worst, r_mul(st, m, T))));
    b->at_nm = r_proof_keep(worst, r_mul(st, A, TQ));
    b->dat_nm = r_proof_keep(worst, r_add(st, TQ, r_proof_keep(worst, r_mul(st, A, r_proof_keep(worst, r_mul(st, SL, DW))))));
    b->dw_dps = DW;
    *a_max = A;
    return ok;
}

int32_t muscle_cc_box_derive(const gm_ninep *fn, const muscle_cc_in *in, gm_cc_point *bound)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    real_t worst = R_ZERO;
    gm_cc_point bc;
    real_t ac;
    real_t ae;
    real_t dg;
    real_t rr;
    real_t f;
    real_t af;
    real_t s0;
    real_t ts;
    int ok = 1;
    int32_t br;
    int32_t k;
    bound->w_dps = R_ZERO;
    bound->at_nm = R_ZERO;
    bound->dat_nm = R_ZERO;
    bound->dw_dps = R_ZERO;
    ac = R_ZERO;
    for (br = 0; br < 2; ++br) {
        /* the branch's bracket in MUSCLE_BOUND_PIECES pieces (each bounded
         * as above; their union is the bracket: piece k is [lo + k s,
         * lo + (k + 1) s], the last one ends at hi, s <= (hi - lo) / pieces) */
        real_t lo = (br == 0) ? in->a_zero : in->a_lo;
        real_t hi = (br == 0) ? in->a_hi : in->a_zero;
        real_t step = r_div(st, r_sub(st, hi, lo), r_from_int(MUSCLE_BOUND_PIECES));
        for (k = 0; k < MUSCLE_BOUND_PIECES; ++k) {
            real_t l = r_add(st, lo, r_mul_i(st, step, k));
            real_t h = (k == MUSCLE_BOUND_PIECES - 1) ? hi : r_add(st, lo, r_mul_i(st, step, k + 1));
            ok = cc_point_bounds(st, fn, &in->branch[br], l, h, &bc, &ae, &worst) && ok;
            bound->w_dps = r_max(bound->w_dps, bc.w_dps);
            bound->at_nm = r_max(bound->at_nm, bc.at_nm);
            bound->dat_nm = r_max(bound->dat_nm, bc.dat_nm);
            bound->dw_dps = r_max(bound->dw_dps, bc.dw_dps);
            ac = r_max(ac, ae);
        }
    }
    r_proof_keep(&worst, r_mul_i(st, ac, 2)); /* lo + hi */
    /* the angle factor and af */
    r_proof_keep(&worst, r_abs(st, fn->opt_deg));
    r_proof_keep(&worst, r_abs(st, in->floor));
    dg = r_proof_keep(&worst, r_add(st, MUSCLE_BOX_ANGLE_DEG, r_abs(st, fn->opt_deg)));
    rr = r_max(r_abs(st, fn->r_per_deg2), r_abs(st, fn->r_long_per_deg2));
    r_proof_keep(&worst, r_add(st, R_ONE, r_proof_keep(&worst, r_mul(st, rr, r_proof_keep(&worst, r_mul(st, dg, dg))))));
    /* with r, r_long >= 0, 1 - r d^2 <= 1, so max(1 - r d^2, floor) lies in [floor, max(1, floor)] */
    ok = ok && (fn->r_per_deg2 >= R_ZERO) && (fn->r_long_per_deg2 >= R_ZERO);
    f = r_max(R_ONE, r_abs(st, in->floor));
    af = r_proof_keep(&worst, r_mul(st, MUSCLE_BOX_ACT, f));
    /* sec0, g0, ts, g, dg, the residual */
    r_proof_keep(&worst, r_abs(st, in->sec_k_nm_per_deg));
    r_proof_keep(&worst, r_abs(st, in->sec_r_nms_per_deg));
    s0 = r_proof_keep(&worst, r_add(st, r_proof_keep(&worst, r_mul(st, r_abs(st, in->sec_k_nm_per_deg), MUSCLE_BOX_ANGLE_DEG)),
                            r_proof_keep(&worst, r_mul(st, r_abs(st, in->sec_r_nms_per_deg), MUSCLE_BOX_RATE_DPS))));
    r_proof_keep(&worst, r_add(st, r_proof_keep(&worst, r_mul(st, af, bound->at_nm)), s0));
    ts = r_proof_keep(&worst, r_add(st, s0, r_proof_keep(&worst, r_mul(st, r_abs(st, in->sec_r_nms_per_deg), bound->w_dps))));
    r_proof_keep(&worst, r_add(st, r_mul(st, af, bound->at_nm), ts));
    r_proof_keep(&worst, r_add(st, r_proof_keep(&worst, r_mul(st, af, bound->dat_nm)),
                       r_proof_keep(&worst, r_mul(st, r_abs(st, in->sec_r_nms_per_deg), bound->dw_dps))));
    return (ok && r_proof_holds(&scratch, worst)) ? 1 : 0;
}
