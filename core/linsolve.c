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
