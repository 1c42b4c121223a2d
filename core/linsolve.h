/*
 * linsolve.h — small symmetric positive-definite solves (the skeleton's
 * 8×8 mass matrix) by LDLᵀ without pivoting (stable for SPD matrices).
 */
#ifndef LM_LINSOLVE_H
#define LM_LINSOLVE_H

#include "gm_model.h"

#define linsolve_ldl LM_NS(linsolve_ldl)

/* Solve a x = b for the n×n SPD matrix a (n <= GM_NQ; a is overwritten
 * with its factors). Returns 1, or 0 if a pivot was not positive (the
 * matrix is singular or not SPD in this number type), in which case x is
 * left at 0 for the failed and later rows. */
int linsolve_ldl(num_status *st, int n, real_t a[GM_NQ][GM_NQ], const real_t b[GM_NQ], real_t x[GM_NQ]);

#endif
