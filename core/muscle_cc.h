/*
 * muscle_cc.h — the CC solve's guarded body and its parts (muscle.c,
 * muscle.h), inline: included by muscle.c (muscle_cc_solve and the other
 * exported forms) and by gm_muscles.c, which runs the solve in place
 * (muscle_cc_solve_inline) instead of calling it on the host: the call
 * and the muscle_cc_in it is given cost about 1.8k instructions a step
 * there (x86 model 3 fixed 86 234 -> 84 469; issue 14, fifth pass; core/README.md
 * "Cost of a step"). The same source, so the same operations and bits as
 * muscle_cc_solve's. Not a public header.
 */
#ifndef LM_MUSCLE_CC_H
#define LM_MUSCLE_CC_H

#include "muscle.h"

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
MUSCLE_INLINE real_t angle_factor_k(num_status *st, const gm_ninep *fn, real_t angle_deg, real_t floor, int chk)
{
    real_t d = R_SUB_K(chk, st, angle_deg, fn->opt_deg);
    int longer = fn->long_above ? (d > R_ZERO) : (d < R_ZERO);
    real_t r = longer ? fn->r_long_per_deg2 : fn->r_per_deg2;
    real_t f = R_SUB_K(chk, st, R_ONE, R_MUL_K(chk, st, r, R_MUL_K(chk, st, d, d)));
    return r_max(f, floor);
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
MUSCLE_INLINE real_t bracketed_step_k(num_status *st, real_t a, real_t g, real_t dg, real_t *lo, real_t *hi, int chk)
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
    mid = r_mul_unit(st, R_ADD_K(chk, st, *lo, *hi), RC(0.5));
    next = newton_or_mid(st, a, g, dg, mid); /* checked in both forms: g / dg is not bounded */
    return ((next >= *lo) && (next <= *hi)) ? next : mid;
}

/* The a-only point of a CC solve, written once: chk = 1 every operation
 * checked (muscle_cc_point, and the solve outside its box), chk = 0 the
 * unchecked forms, allowed only where muscle_cc_box_derive has proved, for
 * this muscle's constants, that a in the branch's bracket keeps every
 * intermediate below 2^28 in magnitude (its bounds are listed there, line
 * for line with this body): then no checked operation could fire and both
 * forms give the same bits. The division stays checked in both. */
MUSCLE_INLINE void cc_point_k(num_status *st, const gm_ninep *fn, const gm_cc_branch *br, int32_t sigma, real_t a,
                              gm_cc_point *out, int chk)
{
    real_t p = R_MUL_K(chk, st, R_SUB_K(chk, st, R_ONE, a), R_SUB_K(chk, st, a, fn->amin));
    real_t n = R_SUB_K(chk, st, a, fn->amid);
    real_t dd = R_DOT2_K(chk, st, br->k1_dps, p, br->msig_dps, n);
    real_t x = r_div(st, R_ONE, R_MUL_K(chk, st, p, dd));
    real_t inv_p = R_MUL_K(chk, st, dd, x);
    real_t inv_den = R_MUL_K(chk, st, p, R_MUL_K(chk, st, p, x));
    real_t t = R_MUL_K(chk, st, n, inv_p);
    real_t ratio = R_MUL_K(chk, st, br->num_nm_dps, inv_den);
    real_t tq = R_ADD_K(chk, st, br->base_nm, ratio);
    /* dω/da = m (1 - t p') / p, p' = 1 + amin - 2a; dT/dω = -σ num/(k0 + σ ω)^2 */
    real_t dp = R_SUB_K(chk, st, R_ADD_K(chk, st, R_ONE, fn->amin), R_ADD_K(chk, st, a, a));
    real_t dw = R_MUL_K(chk, st, R_MUL_K(chk, st, fn->m_dps, R_SUB_K(chk, st, R_ONE, R_MUL_K(chk, st, t, dp))), inv_p);
    real_t d = R_MUL_K(chk, st, ratio, inv_den);
    real_t slope = (sigma > 0) ? R_NEG_K(chk, st, d) : d;
    out->w_dps = R_ADD_K(chk, st, fn->w1_dps, R_MUL_K(chk, st, fn->m_dps, t));
    out->at_nm = R_MUL_K(chk, st, a, tq);
    out->dat_nm = R_ADD_K(chk, st, tq, R_MUL_K(chk, st, a, R_MUL_K(chk, st, slope, dw)));
    out->dw_dps = dw;
}

/* the SEC torque K θsec + R (ρ + ω) = sec0 + R ω, if taut (> 0), else 0 */
MUSCLE_INLINE real_t sec_torque_k(num_status *st, const muscle_cc_in *in, real_t sec0, real_t w, int *taut, int chk)
{
    real_t sec = R_ADD_K(chk, st, sec0, R_MUL_K(chk, st, in->sec_r_nms_per_deg, w));
    *taut = (sec > R_ZERO);
    return *taut ? sec : R_ZERO;
}

/* The solve, written once (chk as cc_point_k): with chk = 0 only inside
 * the box muscle_cc_solve tests, where muscle_cc_box_derive's bounds hold
 * (listed there line for line with this body). */
MUSCLE_INLINE real_t cc_solve_k(num_status *st, const gm_ninep *fn, const muscle_cc_in *in, gm_muscle_state *ms,
                                real_t *t_sec, real_t *residual_nm, int chk)
{
    real_t af = R_MUL_K(chk, st, in->activation, angle_factor_k(st, fn, in->cc_angle_deg, in->floor, chk));
    /* the SEC torque less its damping by the CC: K θsec + R ρ */
    real_t sec0 =
        R_DOT2_K(chk, st, in->sec_k_nm_per_deg, in->sec_angle_deg, in->sec_r_nms_per_deg, in->sec_rate_joint_dps);
    int32_t sigma;
    real_t lo;
    real_t hi;
    real_t a;
    real_t g;
    real_t dg;
    real_t ts;
    real_t res;
    int taut;
    gm_cc_point p0;
    gm_cc_point p1;
    {
        /* Which branch holds the root? At ω = 0 (a = a_zero) the curve has
         * its kink (the eccentric slope is 4.3 times the concentric one);
         * G there, A f a_zero T0 - max(0, sec0), decides, and Newton then
         * works on one smooth branch. */
        real_t g0 = R_SUB_K(chk, st, R_MUL_K(chk, st, af, in->at_zero[0].at_nm), r_max(sec0, R_ZERO));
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
    ts = sec_torque_k(st, in, sec0, p0.w_dps, &taut, chk);
    g = R_SUB_K(chk, st, R_MUL_K(chk, st, af, p0.at_nm), ts);
    dg = R_SUB_K(chk, st, R_MUL_K(chk, st, af, p0.dat_nm),
                 taut ? R_MUL_K(chk, st, in->sec_r_nms_per_deg, p0.dw_dps) : R_ZERO);
    a = bracketed_step_k(st, a, g, dg, &lo, &hi, chk); /* G decreases with a */
    /* the answer: its point (kept for the next solve), SEC torque, residual */
    cc_point_k(st, fn, &in->branch[(sigma > 0) ? 0 : 1], sigma, a, &p1, chk);
    ts = sec_torque_k(st, in, sec0, p1.w_dps, &taut, chk);
    ms->a_prev = a;
    ms->at = p1;
    ms->branch = sigma;
    *t_sec = ts;
    res = R_SUB_K(chk, st, R_MUL_K(chk, st, af, p1.at_nm), ts);
    *residual_nm = (res < R_ZERO) ? R_NEG_K(chk, st, res) : res;
    return p1.w_dps;
}

/* The box of the solve's inputs (muscle.h: MUSCLE_BOX_*, and the warm
 * start's point within the muscle's derived bounds) */
/* (static inline, not MUSCLE_INLINE: forced inline, it cost the M4 about
 * 8.9k instructions a step, measured) */
static inline int cc_in_box(const muscle_cc_in *in, const gm_muscle_state *ms)
{
    const gm_cc_point *b = in->bound;
    return r_within(in->activation, MUSCLE_BOX_ACT) && r_within(in->cc_angle_deg, MUSCLE_BOX_ANGLE_DEG) &&
           r_within(in->sec_angle_deg, MUSCLE_BOX_ANGLE_DEG) && r_within(in->sec_rate_joint_dps, MUSCLE_BOX_RATE_DPS) &&
           r_within(ms->at.w_dps, b->w_dps) && r_within(ms->at.at_nm, b->at_nm) &&
           r_within(ms->at.dat_nm, b->dat_nm) && r_within(ms->at.dw_dps, b->dw_dps);
}

/* muscle_cc_solve (muscle.c), inline: the box test and the guarded body */
MUSCLE_INLINE real_t muscle_cc_solve_inline(num_status *st, const gm_ninep *fn, const muscle_cc_in *in,
                                            gm_muscle_state *ms, real_t *t_sec, real_t *residual_nm)
{
    if (in->fast && cc_in_box(in, ms)) {
        return cc_solve_k(st, fn, in, ms, t_sec, residual_nm, 0);
    }
    return cc_solve_k(st, fn, in, ms, t_sec, residual_nm, 1);
}

#endif
