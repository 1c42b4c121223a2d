/*
 * linsolve.h — small symmetric positive-definite solves (the skeleton's
 * 8×8 mass matrix) by LDLᵀ without pivoting (stable for SPD matrices).
 */
#ifndef LM_LINSOLVE_H
#define LM_LINSOLVE_H

#include "gm_model.h"

#define linsolve_floating_base LM_NS(linsolve_floating_base)
#define linsolve_floating_base_checked LM_NS(linsolve_floating_base_checked)
#define linsolve_floating_base_attempt LM_NS(linsolve_floating_base_attempt)
#define linsolve_box_derive LM_NS(linsolve_box_derive)

/* Solve a x = b for the floating-base mass matrix of gm_mass_matrix():
 * a = [[M I, B], [Bᵀ, A]] with the 2×2 base block M I (M = the skeleton
 * mass, inv_mb = 1/M) and the angle block A. The base is eliminated in
 * closed form, S = A - Bᵀ B / M (the Schur complement, SPD), whose
 * diagonal is a constant of the model (schur_diag, gm_derived: |B_j|² is
 * rotation invariant), and S is factored by LDLᵀ (6 pivots, one reciprocal
 * each). a is only read (not const: C99 has no implicit conversion to a
 * pointer to const arrays). Returns 1, or 0 if a pivot of S was not
 * positive (x is then finite but meaningless).
 *
 * fast (gm_derived.solve_fast, from linsolve_box_derive): 1 runs the
 * guarded form (linsolve.c: unchecked inside its boxes, the same bits,
 * flags and events as with every operation checked); 0 always checked. */
int linsolve_floating_base(num_status *st, int32_t fast, real_t inv_mb, const real_t schur_diag[GM_NQ - 2],
                           real_t a[GM_NQ][GM_NQ], const real_t b[GM_NQ], real_t x[GM_NQ]);
/* the same with every operation checked (the tests' reference) */
int linsolve_floating_base_checked(num_status *st, real_t inv_mb, const real_t schur_diag[GM_NQ - 2],
                                   real_t a[GM_NQ][GM_NQ], const real_t b[GM_NQ], real_t x[GM_NQ]);
/* the unchecked form alone (what linsolve_floating_base tries first when
 * fast): -1 when an input or a value made left its box (st and x are then
 * to be dropped: the caller passes a copy of its status), else as above;
 * only for an inv_mb and schur_diag for which linsolve_box_derive holds */
int linsolve_floating_base_attempt(num_status *st, real_t inv_mb, const real_t schur_diag[GM_NQ - 2],
                                   real_t a[GM_NQ][GM_NQ], const real_t b[GM_NQ], real_t x[GM_NQ]);
/* the guarded form's range proof for a skeleton's 1/M and Schur diagonal:
 * 1 if it holds */
int32_t linsolve_box_derive(real_t inv_mb, const real_t schur_diag[GM_NQ - 2]);

#endif
