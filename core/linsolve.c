/*
 * linsolve.c — the floating-base mass matrix's LDLᵀ solve, fixed loop bounds.
 */
#include "linsolve.h"

#define NA (GM_NQ - 2) /* the angles */

#if defined(__GNUC__)
#define LS_STEP static inline __attribute__((always_inline))
#else
#define LS_STEP static inline
#endif

/* ---- the floating-base solve as a guarded body (issue 14, sixth pass) --
 *
 * Written once with a compile-time-constant chk (real.h, "Guarded
 * bodies"). With chk = 1 every operation is checked: the form the solve
 * always had. With chk = 0 the base's elimination, the factorisation and
 * the forward sweep run unchecked, and the values that feed later
 * operations are tested as they are made, against the boxes below; the
 * reciprocal pivots 1/D_j, the diagonal sweep z = y / D, the backward sweep
 * and the base's accelerations stay checked in both forms. A test that
 * fails ends the unchecked attempt (linsolve_floating_base then runs the
 * whole solve checked from its inputs, which it has not changed; the
 * attempt's checked operations went into a scratch status that is then
 * dropped), so no event is counted twice.
 *
 * Why tests of computed values are enough here: each group of unchecked
 * operations takes only inputs that have passed a test (or are model
 * constants), and the bound of every intermediate follows from those tests
 * alone (below), so none of them can reach the Q32.32 range and each
 * unchecked result equals the checked one; the values tested are therefore
 * the checked form's own values. No pivot bound has to be proved: a small
 * pivot shows as a 1/D_j beyond its box and the solve runs checked.
 *
 * Boxes (E_* exponents; observed maxima over the four landings, models 1-3,
 * fixed and double, in brackets; core/README.md "Sixth pass"):
 *   inputs, tested on entry (group sums in double):
 *     the mass matrix's entries read, 27 of them (B_j and A below the
 *     diagonal), sum <= 2^LS_E_A                                   [9.3 each]
 *     the right-hand side, 8, sum <= 2^LS_E_B                      [1.5e4 each]
 *   made by the factorisation, tested as made:
 *     D_j <= 2^LS_E_D                                              [1.55]
 *     1/D_j <= 2^LS_E_DINV (a checked division)                    [3.5e3]
 *     column j's numerators v_ij = L_ij D_j, sum <= 2^LS_E_V       [0.63 each]
 *     column j's L_ij, sum <= 2^LS_E_L                             [8.2 each]
 *   made by the forward sweep: each y_i <= 2^LS_E_Y                [2.0e3]
 * Bounds (c = 1/M, SD the largest Schur diagonal; linsolve_box_derive
 * evaluates them for the model's constants, each at most 2^28, which keeps
 * every unchecked sum's operands below r_add_b's 2^30):
 *   t = B c: BT = 2^E_A c;  t b: BT 2^E_B;  the pair's sum: 2 BT 2^E_B;
 *   r = b - t.b: BR = 2^E_B + 2 BT 2^E_B;
 *   S_ij = A_ij - (B_i . t_j): BS = 2^E_A + 2 2^E_A BT;
 *   column j: ld_k = L_jk D_k: BLD = 2^(E_L + E_D); L_ik ld_k: BP = 2^E_L BLD;
 *     D_j = SD_j - sum: SD + 6 BP;  v_ij = S_ij - sum: BS + 6 BP;
 *     L_ij = v_ij / D_j (a product with the tested 1/D_j): 2^(E_V + E_DINV);
 *   forward: L_ik y_k: 2^(E_L + E_Y);  y_i: BR + 6 2^(E_L + E_Y).
 * In fixed point each unchecked product is rounded to the nearest raw step
 * (2^-32), far inside the margin between 2^28 and the range's 2^31. */
#define LS_E_A 10
#define LS_E_B 20
#define LS_E_D 6
#define LS_E_DINV 15
#define LS_E_V 8
#define LS_E_L 8
#define LS_E_Y 16
/* the single-value boxes as numbers: 2^LS_E_D, 2^LS_E_DINV, 2^LS_E_Y */
#define LS_BOX_D RC(64.0)
#define LS_BOX_DINV RC(32768.0)
#define LS_BOX_Y RC(65536.0)

/* 1 if the solve's inputs lie in their boxes */
static int fb_inputs_in_box(real_t a[GM_NQ][GM_NQ], const real_t b[GM_NQ])
{
    r_gbox ga = R_GBOX_EMPTY;
    r_gbox gb = R_GBOX_EMPTY;
    int i;
    int j;
    LM_UNROLL
    for (j = 0; j < NA; ++j) {
        ga = r_gbox_take(ga, a[0][2 + j], LS_E_A);
        ga = r_gbox_take(ga, a[1][2 + j], LS_E_A);
        LM_UNROLL
        for (i = j + 1; i < NA; ++i) {
            ga = r_gbox_take(ga, a[2 + i][2 + j], LS_E_A);
        }
    }
    LM_UNROLL
    for (i = 0; i < GM_NQ; ++i) {
        gb = r_gbox_take(gb, b[i], LS_E_B);
    }
    return r_gbox_within(ga, LS_E_A) && r_gbox_within(gb, LS_E_B);
}

/* The base eliminated: t_j = B_j / M (the base column of angle j, scaled),
 * r_j = b_j - B_jᵀ b_base / M, and the strict lower part of the Schur
 * complement S_ij = A_ij - B_iᵀ B_j / M into l (its diagonal is the model
 * constant schur_diag). */
LS_STEP void eliminate_base_k(int chk, num_status *st, real_t inv_mb, real_t a[GM_NQ][GM_NQ],
                              const real_t b[GM_NQ], real_t t[NA][2], real_t l[NA][NA], real_t r[NA])
{
    int i;
    int j;
    LM_UNROLL
    for (i = 0; i < NA; ++i) {
        LM_UNROLL
        for (j = 0; j < NA; ++j) {
            l[i][j] = R_ZERO; /* (only the strict lower part is read) */
        }
    }
    LM_UNROLL
    for (j = 0; j < NA; ++j) {
        t[j][0] = R_MUL_K(chk, st, a[0][2 + j], inv_mb);
        t[j][1] = R_MUL_K(chk, st, a[1][2 + j], inv_mb);
        r[j] = R_SUB_K(chk, st, b[2 + j], R_DOT2_K(chk, st, t[j][0], b[0], t[j][1], b[1]));
    }
    LM_UNROLL_EVERYWHERE
    for (i = 1; i < NA; ++i) {
        LM_UNROLL
        for (j = 0; j < i; ++j) {
            l[i][j] = R_SUB_K(chk, st, a[2 + i][2 + j], R_DOT2_K(chk, st, a[0][2 + i], t[j][0], a[1][2 + i], t[j][1]));
        }
    }
}

/* LDLᵀ of S, column by column, in place (l becomes unit lower L); ld_k =
 * L_jk D_k saves a product per term. *ok = 0 on a pivot <= 0 (replaced by
 * 1 so that the step goes on; the caller flags it). Returns 0 when a value
 * made left its box (chk = 0 only), else 1. */
LS_STEP int ldlt_schur_k(int chk, num_status *st, const real_t schur_diag[NA], real_t l[NA][NA], real_t dd[NA],
                         real_t dinv[NA], int *ok)
{
    int i;
    int j;
    int k;
    *ok = 1;
    LM_UNROLL
    for (j = 0; j < NA; ++j) {
        real_t ld[NA];
        real_t dj = schur_diag[j];
        r_gbox gv = R_GBOX_EMPTY;
        r_gbox gl = R_GBOX_EMPTY;
        LM_UNROLL
        for (k = 0; k < NA; ++k) {
            ld[k] = R_ZERO;
        }
        LM_UNROLL
        for (k = 0; k < j; ++k) {
            ld[k] = R_MUL_K(chk, st, l[j][k], dd[k]);
            dj = R_SUB_K(chk, st, dj, R_MUL_K(chk, st, l[j][k], ld[k]));
        }
        if (!(dj > R_ZERO)) {
            *ok = 0;
            dj = R_ONE;
        }
        dd[j] = dj;
        dinv[j] = r_div(st, R_ONE, dj);
        if (!chk && !(r_within(dj, LS_BOX_D) && r_within(dinv[j], LS_BOX_DINV))) {
            return 0;
        }
        LM_UNROLL_EVERYWHERE
        for (i = j + 1; i < NA; ++i) {
            real_t v = l[i][j];
            LM_UNROLL
            for (k = 0; k < j; ++k) {
                v = R_SUB_K(chk, st, v, R_MUL_K(chk, st, l[i][k], ld[k]));
            }
            l[i][j] = v;
            if (!chk) {
                gv = r_gbox_take(gv, v, LS_E_V);
            }
        }
        if (!chk && !r_gbox_within(gv, LS_E_V)) {
            return 0;
        }
        LM_UNROLL
        for (i = j + 1; i < NA; ++i) {
            l[i][j] = R_MUL_K(chk, st, l[i][j], dinv[j]);
            if (!chk) {
                gl = r_gbox_take(gl, l[i][j], LS_E_L);
            }
        }
        if (!chk && !r_gbox_within(gl, LS_E_L)) {
            return 0;
        }
    }
    return 1;
}

/* L y = r (in place in r); returns 0 when a y_i left its box (chk = 0
 * only), else 1 */
LS_STEP int forward_k(int chk, num_status *st, real_t l[NA][NA], real_t r[NA])
{
    int i;
    int k;
    LM_UNROLL
    for (i = 0; i < NA; ++i) {
        real_t v = r[i];
        LM_UNROLL
        for (k = 0; k < i; ++k) {
            v = R_SUB_K(chk, st, v, R_MUL_K(chk, st, l[i][k], r[k]));
        }
        r[i] = v;
        if (!chk && !r_within(v, LS_BOX_Y)) {
            return 0;
        }
    }
    return 1;
}

/* D z = y, Lᵀ x = z (x holds the angles at 2..), then the base:
 * M q_b = b_base - B q_angles; checked in both forms */
LS_STEP void backward(num_status *st, real_t inv_mb, const real_t b[GM_NQ], real_t t[NA][2], real_t l[NA][NA],
                      const real_t dinv[NA], const real_t y[NA], real_t x[GM_NQ])
{
    real_t ax = r_mul(st, b[0], inv_mb);
    real_t ay = r_mul(st, b[1], inv_mb);
    int i;
    int j;
    int k;
    LM_UNROLL
    for (i = NA - 1; i >= 0; --i) {
        real_t v = r_mul(st, y[i], dinv[i]);
        LM_UNROLL
        for (k = i + 1; k < NA; ++k) {
            v = r_sub(st, v, r_mul(st, l[k][i], x[2 + k]));
        }
        x[2 + i] = v;
    }
    LM_UNROLL
    for (j = 0; j < NA; ++j) {
        ax = r_sub(st, ax, r_mul(st, t[j][0], x[2 + j]));
        ay = r_sub(st, ay, r_mul(st, t[j][1], x[2 + j]));
    }
    x[0] = ax;
    x[1] = ay;
}

/* the whole solve; returns -1 when a value left its box (chk = 0 only),
 * else 1, or 0 on a pivot <= 0 */
LS_STEP int fb_solve_k(int chk, num_status *st, real_t inv_mb, const real_t schur_diag[NA], real_t a[GM_NQ][GM_NQ],
                       const real_t b[GM_NQ], real_t x[GM_NQ])
{
    real_t t[NA][2];  /* B_j / M */
    real_t l[NA][NA]; /* S below the diagonal, overwritten by L (unit lower) */
    real_t dd[NA];    /* D */
    real_t dinv[NA];  /* 1 / D */
    real_t r[NA];     /* the angles' right-hand side once the base is eliminated, then y */
    int ok;
    eliminate_base_k(chk, st, inv_mb, a, b, t, l, r);
    if (!ldlt_schur_k(chk, st, schur_diag, l, dd, dinv, &ok) || !forward_k(chk, st, l, r)) {
        return -1;
    }
    backward(st, inv_mb, b, t, l, dinv, r, x);
    return ok;
}

/* the unchecked form alone, a function of its own: inlined into one
 * function with the checked form it measured slower than the checked form
 * (x86 double, 1811 against 1558 instructions a solve; apart, 1288) */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
int linsolve_floating_base_attempt(num_status *st, real_t inv_mb, const real_t schur_diag[NA],
                                   real_t a[GM_NQ][GM_NQ], const real_t b[GM_NQ], real_t x[GM_NQ])
{
    if (!fb_inputs_in_box(a, b)) {
        return -1;
    }
    return fb_solve_k(0, st, inv_mb, schur_diag, a, b, x);
}

int linsolve_floating_base_checked(num_status *st, real_t inv_mb, const real_t schur_diag[NA],
                                   real_t a[GM_NQ][GM_NQ], const real_t b[GM_NQ], real_t x[GM_NQ])
{
    return fb_solve_k(1, st, inv_mb, schur_diag, a, b, x);
}

int linsolve_floating_base(num_status *st, int32_t fast, real_t inv_mb, const real_t schur_diag[NA],
                           real_t a[GM_NQ][GM_NQ], const real_t b[GM_NQ], real_t x[GM_NQ])
{
    if (fast) {
        num_status attempt = *st;
        int ok = linsolve_floating_base_attempt(&attempt, inv_mb, schur_diag, a, b, x);
        if (ok >= 0) {
            *st = attempt;
            return ok;
        }
    }
    return linsolve_floating_base_checked(st, inv_mb, schur_diag, a, b, x);
}

/* the range proof of the unchecked form (the bounds above, line for line):
 * 1 if every bound is at most 2^28 for this skeleton's 1/M and Schur
 * diagonal */
int32_t linsolve_box_derive(real_t inv_mb, const real_t schur_diag[NA])
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    real_t worst = R_ZERO;
    real_t sd = R_ZERO;
    real_t ea = r_from_int((int32_t)1 << LS_E_A);
    real_t eb = r_from_int((int32_t)1 << LS_E_B);
    real_t el = r_from_int((int32_t)1 << LS_E_L);
    real_t bld = r_from_int((int32_t)1 << (LS_E_L + LS_E_D));
    real_t bl_inv = r_from_int((int32_t)1 << (LS_E_V + LS_E_DINV));
    real_t bly = r_from_int((int32_t)1 << (LS_E_L + LS_E_Y));
    real_t bt;
    real_t bp;
    int j;
    for (j = 0; j < NA; ++j) {
        sd = r_max(sd, r_abs(st, schur_diag[j]));
    }
    bt = r_proof_keep(&worst, r_mul(st, ea, r_abs(st, inv_mb)));
    (void)r_proof_keep(&worst, r_mul(st, bt, eb));
    (void)r_proof_keep(&worst, r_mul_i(st, r_mul(st, bt, eb), 2));
    (void)r_proof_keep(&worst, r_add(st, eb, r_mul_i(st, r_mul(st, bt, eb), 2))); /* BR */
    (void)r_proof_keep(&worst, r_add(st, ea, r_mul_i(st, r_mul(st, ea, bt), 2))); /* BS */
    (void)r_proof_keep(&worst, bld);
    bp = r_proof_keep(&worst, r_mul(st, el, bld));
    (void)r_proof_keep(&worst, r_add(st, sd, r_mul_i(st, bp, 6)));
    (void)r_proof_keep(&worst, r_add(st, r_add(st, ea, r_mul_i(st, r_mul(st, ea, bt), 2)), r_mul_i(st, bp, 6)));
    (void)r_proof_keep(&worst, bl_inv);
    (void)r_proof_keep(&worst, bly);
    (void)r_proof_keep(&worst, r_add(st, r_add(st, eb, r_mul_i(st, r_mul(st, bt, eb), 2)), r_mul_i(st, bly, 6)));
    return r_proof_holds(st, worst);
}
