/*
 * linsolve.c — LDLᵀ factor and solve, fixed loop bounds (n <= GM_NQ).
 */
#include "linsolve.h"

int linsolve_ldl(num_status *st, int n, real_t a[GM_NQ][GM_NQ], const real_t b[GM_NQ], real_t x[GM_NQ])
{
    real_t inv_d[GM_NQ];
    real_t y[GM_NQ];
    int i;
    int j;
    int k;
    int ok = 1;
    /* cleared so that no path can read an unset element (the loops below
     * only read y[k], inv_d[k] for k already written; this states it) */
    for (i = 0; i < GM_NQ; ++i) {
        y[i] = R_ZERO;
        inv_d[i] = R_ZERO;
    }
    /* factor: a[j][j] <- D_j, a[i][j] (i > j) <- L_ij */
    for (j = 0; j < n; ++j) {
        real_t dj = a[j][j];
        for (k = 0; k < j; ++k) {
            dj = r_sub(st, dj, r_mul(st, r_mul(st, a[j][k], a[j][k]), a[k][k]));
        }
        if (!(dj > R_ZERO)) {
            ok = 0;
            dj = R_ONE; /* keep going with a harmless pivot; the caller flags it */
        }
        a[j][j] = dj;
        inv_d[j] = r_div(st, R_ONE, dj);
        for (i = j + 1; i < n; ++i) {
            real_t v = a[i][j];
            for (k = 0; k < j; ++k) {
                v = r_sub(st, v, r_mul(st, r_mul(st, a[i][k], a[j][k]), a[k][k]));
            }
            a[i][j] = r_mul(st, v, inv_d[j]);
        }
    }
    /* L y = b */
    for (i = 0; i < n; ++i) {
        real_t v = b[i];
        for (k = 0; k < i; ++k) {
            v = r_sub(st, v, r_mul(st, a[i][k], y[k]));
        }
        y[i] = v;
    }
    /* D z = y, then Lᵀ x = z */
    for (i = n - 1; i >= 0; --i) {
        real_t v = r_mul(st, y[i], inv_d[i]);
        for (k = i + 1; k < n; ++k) {
            v = r_sub(st, v, r_mul(st, a[k][i], x[k]));
        }
        x[i] = v;
    }
    return ok;
}

#define NA (GM_NQ - 2) /* the angles */

#if defined(__GNUC__)
#define LS_STEP static inline __attribute__((always_inline))
#else
#define LS_STEP static inline
#endif

/* The base eliminated: t_j = B_j / M (the base column of angle j, scaled),
 * r_j = b_j - B_jᵀ b_base / M, and the strict lower part of the Schur
 * complement S_ij = A_ij - B_iᵀ B_j / M into l (its diagonal is the model
 * constant schur_diag). */
LS_STEP void eliminate_base(num_status *st, real_t inv_mb, real_t a[GM_NQ][GM_NQ], const real_t b[GM_NQ],
                            real_t t[NA][2], real_t l[NA][NA], real_t r[NA])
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
        t[j][0] = r_mul(st, a[0][2 + j], inv_mb);
        t[j][1] = r_mul(st, a[1][2 + j], inv_mb);
        r[j] = r_sub(st, b[2 + j], r_dot2(st, t[j][0], b[0], t[j][1], b[1]));
    }
    LM_UNROLL
    for (i = 1; i < NA; ++i) {
        LM_UNROLL
        for (j = 0; j < i; ++j) {
            l[i][j] = r_sub(st, a[2 + i][2 + j], r_dot2(st, a[0][2 + i], t[j][0], a[1][2 + i], t[j][1]));
        }
    }
}

/* LDLᵀ of S, column by column, in place (l becomes unit lower L); ld_k =
 * L_jk D_k saves a product per term. Returns 0 on a pivot <= 0 (replaced by
 * 1 so that the step goes on; the caller flags it). */
LS_STEP int ldlt_schur(num_status *st, const real_t schur_diag[NA], real_t l[NA][NA], real_t dd[NA], real_t dinv[NA])
{
    int i;
    int j;
    int k;
    int ok = 1;
    LM_UNROLL
    for (j = 0; j < NA; ++j) {
        real_t ld[NA];
        real_t dj = schur_diag[j];
        LM_UNROLL
        for (k = 0; k < NA; ++k) {
            ld[k] = R_ZERO;
        }
        LM_UNROLL
        for (k = 0; k < j; ++k) {
            ld[k] = r_mul(st, l[j][k], dd[k]);
            dj = r_sub(st, dj, r_mul(st, l[j][k], ld[k]));
        }
        if (!(dj > R_ZERO)) {
            ok = 0;
            dj = R_ONE;
        }
        dd[j] = dj;
        dinv[j] = r_div(st, R_ONE, dj);
        LM_UNROLL
        for (i = j + 1; i < NA; ++i) {
            real_t v = l[i][j];
            LM_UNROLL
            for (k = 0; k < j; ++k) {
                v = r_sub(st, v, r_mul(st, l[i][k], ld[k]));
            }
            l[i][j] = r_mul(st, v, dinv[j]);
        }
    }
    return ok;
}

/* L y = r, D z = y, Lᵀ x = z (x holds the angles at 2..), then the base:
 * M q_b = b_base - B q_angles */
LS_STEP void back_substitute(num_status *st, real_t inv_mb, const real_t b[GM_NQ], real_t t[NA][2],
                             real_t l[NA][NA], const real_t dinv[NA], real_t r[NA], real_t x[GM_NQ])
{
    real_t ax = r_mul(st, b[0], inv_mb);
    real_t ay = r_mul(st, b[1], inv_mb);
    int i;
    int j;
    int k;
    LM_UNROLL
    for (i = 0; i < NA; ++i) {
        real_t v = r[i];
        LM_UNROLL
        for (k = 0; k < i; ++k) {
            v = r_sub(st, v, r_mul(st, l[i][k], r[k]));
        }
        r[i] = v;
    }
    LM_UNROLL
    for (i = NA - 1; i >= 0; --i) {
        real_t v = r_mul(st, r[i], dinv[i]);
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

int linsolve_floating_base(num_status *st, real_t inv_mb, const real_t schur_diag[NA], real_t a[GM_NQ][GM_NQ],
                           const real_t b[GM_NQ], real_t x[GM_NQ])
{
    real_t t[NA][2];  /* B_j / M */
    real_t l[NA][NA]; /* S below the diagonal, overwritten by L (unit lower) */
    real_t dd[NA];    /* D */
    real_t dinv[NA];  /* 1 / D */
    real_t r[NA];     /* the angles' right-hand side once the base is eliminated */
    int ok;
    eliminate_base(st, inv_mb, a, b, t, l, r);
    ok = ldlt_schur(st, schur_diag, l, dd, dinv);
    back_substitute(st, inv_mb, b, t, l, dinv, r, x);
    return ok;
}
