/*
 * pool.h — a fixed set of threads that evaluates an objective at a
 * batch of points. Internal to the optimisers (opt_*.c).
 *
 * opt_pool_eval() returns only when every point of the batch has been
 * evaluated, and writes value i to fx[i]: which thread evaluated which
 * point never shows in the result, which is what keeps the optimisers'
 * results independent of the thread count. The calling thread takes part
 * in the work, so a pool of 1 thread starts no threads at all.
 */
#ifndef LM_OPT_POOL_H
#define LM_OPT_POOL_H

#include "opt.h"

typedef struct opt_pool opt_pool;

/* threads <= 0: opt_default_threads(). NULL when memory or threads cannot
 * be had. */
opt_pool *opt_pool_create(int threads);
void opt_pool_destroy(opt_pool *p);
int opt_pool_threads(const opt_pool *p);

/* Evaluate f at the m points xs[j*n .. j*n+n-1] into fx[j] (NaN → +inf). */
void opt_pool_eval(opt_pool *p, opt_objective f, void *ctx, const double *xs, int n, int m, double *fx);

#endif
