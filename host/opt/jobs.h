/*
 * jobs.h — run n independent jobs on a few threads. Each job writes only
 * its own result, so the outcome does not depend on the thread count or on
 * which thread ran what; the optimisations of `reproduce` are independent
 * of one another and run this way, each single-threaded, which uses two
 * cores fully (the optimisers' own speculative parallelism gains less).
 */
#ifndef LM_OPT_JOBS_H
#define LM_OPT_JOBS_H

typedef void (*jobs_fn)(void *ctx, int job);

/* Calls fn(ctx, j) once for every j in [0, n) on up to `threads` threads
 * (<= 0: the online processors). Returns 0, or -1 when no thread could be
 * started (then every job has run on the calling thread). */
int jobs_run(int n, int threads, jobs_fn fn, void *ctx);

#endif
