/*
 * internal.h — checks and bookkeeping shared by sa.c and nm.c.
 */
#ifndef LM_OPT_INTERNAL_H
#define LM_OPT_INTERNAL_H

#include "opt.h"

/* 1 if b describes 1..OPT_MAX_DIM finite intervals with lower <= upper
 * and, when x0 is not NULL, x0 lies inside them. */
int opt_check_problem(const opt_bounds *b, const double *x0);

/* Empty result: stop NONE, f = +inf, counters 0. */
void opt_result_clear(opt_result *r);

/* x clamped into [lo, hi] (guards the last ulp of a mapped coordinate). */
double opt_clamp(double x, double lo, double hi);

#endif
