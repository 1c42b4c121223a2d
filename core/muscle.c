/*
 * muscle.c — torque generators and their contractile component. See muscle.h.
 */
#include "muscle.h"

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

/* The next iterate of a safeguarded Newton solve: a - g/dg where the
 * function decreases (dg < 0), else the bisection midpoint. The division is
 * done either way — on a harmless denominator, -1, when its quotient is not
 * used — so an iteration costs the same instructions whichever way it goes:
 * on the Cortex-M a division is ~2200 instructions, the largest
 * data-dependent cost a step would otherwise have (tests/target/README.md,
 * "Deterministic time"). g / -1 can neither overflow nor divide by zero, so
 * no flag is set and the result is exactly that of the branching form. */
#if defined(__GNUC__)
#define MUSCLE_INLINE static inline __attribute__((always_inline))
#else
#define MUSCLE_INLINE static inline
#endif

/* the torque-angle factor, inline in the CC solve (a call per muscle and
 * stage cost more than its arithmetic, issue 14) */
MUSCLE_INLINE real_t angle_factor(num_status *st, const gm_ninep *fn, real_t angle_deg, real_t floor)
{
    real_t d = r_sub(st, angle_deg, fn->opt_deg);
    int longer = fn->long_above ? (d > R_ZERO) : (d < R_ZERO);
    real_t r = longer ? fn->r_long_per_deg2 : fn->r_per_deg2;
    real_t f = r_sub(st, R_ONE, r_mul(st, r, r_mul(st, d, d)));
    return r_max(f, floor);
}

real_t muscle_angle_factor(num_status *st, const gm_ninep *fn, real_t angle_deg, real_t floor)
{
    return angle_factor(st, fn, angle_deg, floor);
}

MUSCLE_INLINE real_t newton_or_mid(num_status *st, real_t a, real_t g, real_t dg, real_t mid)
{
    int newton = (dg < R_ZERO);
    real_t q = r_div(st, g, newton ? dg : RC(-1.0));
    return newton ? r_sub(st, a, q) : mid;
}

/* One step of the safeguarded Newton solve of a function that decreases
 * through its root, shared by a(omega) (diff_activation_iters) and the CC
 * solve: g = G(a) narrows the bracket [lo, hi] to the side that holds the
 * root (g = 0: a is the root, the bracket closes on it); the next iterate
 * is Newton's where it stays inside, else the bracket's midpoint. Q32.32
 * throughout; the one division is newton_or_mid's (never by zero, flags as
 * r_div). */
MUSCLE_INLINE real_t bracketed_step(num_status *st, real_t a, real_t g, real_t dg, real_t *lo, real_t *hi)
{
    real_t mid;
    real_t next;
    if (g > R_ZERO) {
        *lo = a; /* the root is above a */
    } else if (g < R_ZERO) {
        *hi = a;
    } else {
        *lo = a; /* exact root: stay */
        *hi = a;
    }
    mid = r_mul_unit(st, r_add(st, *lo, *hi), RC(0.5));
    next = newton_or_mid(st, a, g, dg, mid);
    return ((next >= *lo) && (next <= *hi)) ? next : mid;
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

MUSCLE_INLINE void cc_point(num_status *st, const gm_ninep *fn, const gm_cc_branch *br, int32_t sigma, real_t a,
                            gm_cc_point *out)
{
    real_t p = r_mul(st, r_sub(st, R_ONE, a), r_sub(st, a, fn->amin));
    real_t n = r_sub(st, a, fn->amid);
    real_t dd = r_dot2(st, br->k1_dps, p, br->msig_dps, n);
    real_t x = r_div(st, R_ONE, r_mul(st, p, dd));
    real_t inv_p = r_mul(st, dd, x);
    real_t inv_den = r_mul(st, p, r_mul(st, p, x));
    real_t t = r_mul(st, n, inv_p);
    real_t ratio = r_mul(st, br->num_nm_dps, inv_den);
    real_t tq = r_add(st, br->base_nm, ratio);
    /* dω/da = m (1 - t p') / p, p' = 1 + amin - 2a; dT/dω = -σ num/(k0 + σ ω)^2 */
    real_t dp = r_sub(st, r_add(st, R_ONE, fn->amin), r_add(st, a, a));
    real_t dw = r_mul(st, r_mul(st, fn->m_dps, r_sub(st, R_ONE, r_mul(st, t, dp))), inv_p);
    real_t d = r_mul(st, ratio, inv_den);
    real_t slope = (sigma > 0) ? r_neg(st, d) : d;
    out->w_dps = r_add(st, fn->w1_dps, r_mul(st, fn->m_dps, t));
    out->at_nm = r_mul(st, a, tq);
    out->dat_nm = r_add(st, tq, r_mul(st, a, r_mul(st, slope, dw)));
    out->dw_dps = dw;
}

void muscle_cc_point(num_status *st, const gm_ninep *fn, int32_t sigma, real_t a, gm_cc_point *out)
{
    gm_cc_branch br;
    muscle_cc_branch_of(st, fn, sigma, &br);
    cc_point(st, fn, &br, sigma, a, out);
}

/* the SEC torque K θsec + R (ρ + ω) = sec0 + R ω, if taut (> 0), else 0 */
static real_t sec_torque(num_status *st, const muscle_cc_in *in, real_t sec0, real_t w, int *taut)
{
    real_t sec = r_add(st, sec0, r_mul(st, in->sec_r_nms_per_deg, w));
    *taut = (sec > R_ZERO);
    return *taut ? sec : R_ZERO;
}

real_t muscle_cc_solve(num_status *st, const gm_ninep *fn, const muscle_cc_in *in, gm_muscle_state *ms,
                       real_t *t_sec, real_t *residual_nm)
{
    real_t af = r_mul(st, in->activation, angle_factor(st, fn, in->cc_angle_deg, in->floor));
    /* the SEC torque less its damping by the CC: K θsec + R ρ */
    real_t sec0 = r_dot2(st, in->sec_k_nm_per_deg, in->sec_angle_deg, in->sec_r_nms_per_deg, in->sec_rate_joint_dps);
    int32_t sigma;
    real_t lo;
    real_t hi;
    real_t a;
    real_t g;
    real_t dg;
    real_t ts;
    int taut;
    gm_cc_point p0;
    gm_cc_point p1;
    {
        /* Which branch holds the root? At ω = 0 (a = a_zero) the curve has
         * its kink (the eccentric slope is 4.3 times the concentric one);
         * G there, A f a_zero T0 - max(0, sec0), decides, and Newton then
         * works on one smooth branch. */
        real_t g0 = r_sub(st, r_mul(st, af, in->at_zero[0].at_nm), r_max(sec0, R_ZERO));
        int concentric = (g0 > R_ZERO);
        sigma = concentric ? 1 : -1;
        lo = concentric ? in->a_zero : in->a_lo;
        hi = concentric ? in->a_hi : in->a_zero;
    }
    /* The warm start is the previous evaluation's answer, a quarter or half
     * step ago; the a-only part of its point is kept (ms->at). It lies in
     * the bracket of ms->branch, so on the same branch it is the start
     * itself, and on the other branch the start clamps to a_zero, whose
     * point is a model constant: either way no evaluation is needed for
     * the Newton step. */
    a = r_clamp(ms->a_prev, lo, hi);
    p0 = (ms->branch == sigma) ? ms->at : in->at_zero[(sigma > 0) ? 0 : 1];
    ts = sec_torque(st, in, sec0, p0.w_dps, &taut);
    g = r_sub(st, r_mul(st, af, p0.at_nm), ts);
    dg = r_sub(st, r_mul(st, af, p0.dat_nm), taut ? r_mul(st, in->sec_r_nms_per_deg, p0.dw_dps) : R_ZERO);
    a = bracketed_step(st, a, g, dg, &lo, &hi); /* G decreases with a */
    /* the answer: its point (kept for the next solve), SEC torque, residual */
    cc_point(st, fn, &in->branch[(sigma > 0) ? 0 : 1], sigma, a, &p1);
    ts = sec_torque(st, in, sec0, p1.w_dps, &taut);
    ms->a_prev = a;
    ms->at = p1;
    ms->branch = sigma;
    *t_sec = ts;
    *residual_nm = r_abs(st, r_sub(st, r_mul(st, af, p1.at_nm), ts));
    return p1.w_dps;
}

void muscle_cc_start(num_status *st, const gm_ninep *fn, const muscle_cc_in *in, gm_muscle_state *ms)
{
    ms->branch = (ms->a_prev >= in->a_zero) ? 1 : -1;
    ms->a_prev = r_clamp(ms->a_prev, in->a_lo, in->a_hi);
    cc_point(st, fn, &in->branch[(ms->branch > 0) ? 0 : 1], ms->branch, ms->a_prev, &ms->at);
}
