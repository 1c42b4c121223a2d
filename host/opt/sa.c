/*
 * sa.c — simulated annealing after Corana et al. (1987), as
 * implemented by Goffe et al. (1994); see opt.h for the algorithm, the
 * bound rule and how the parallel evaluation stays exactly sequential.
 *
 * Random-number streams of trial k: 0 the step, 1 the redraw of an
 * out-of-bounds coordinate, 2 the Metropolis test. Stream 3 (indexed by
 * sample and coordinate) draws the points that estimate T0.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "opt.h"
#include "internal.h"
#include "pool.h"
#include "progress.h"
#include "rng.h"

enum { STREAM_STEP = 0, STREAM_REDRAW = 1, STREAM_METROPOLIS = 2, STREAM_T0 = 3 };

typedef struct sa_state {
    const opt_bounds *b;
    int n;
    opt_objective f;
    void *ctx;
    opt_pool *pool;
    int batch_max;
    unsigned long long seed;
    long max_evals;
    double c;
    int ns;

    double x[OPT_MAX_DIM];    /* current point */
    double fx;
    double xopt[OPT_MAX_DIM]; /* best point */
    double fopt;
    double vm[OPT_MAX_DIM];   /* step lengths */
    int nacp[OPT_MAX_DIM];    /* acceptances per coordinate since the last step adjustment */
    double t;                 /* temperature */

    unsigned long long k;     /* trials made so far: the random-number counter */
    long evals;
    long calls;
    long accepted;
    long redrawn;

    double *trial_x;          /* batch_max × n */
    double *trial_f;          /* batch_max */
    int *trial_redrawn;       /* batch_max */
    opt_progress pg;
} sa_state;

static int evals_left(const sa_state *s)
{
    return s->max_evals <= 0 || s->evals < s->max_evals;
}

/* Trial k perturbs coordinate h of the current point. */
static void make_trial(sa_state *s, unsigned long long k, int h, double *xp, int *redrawn)
{
    double lo = s->b->lower[h];
    double hi = s->b->upper[h];
    double u = opt_rng_uniform(s->seed, k, STREAM_STEP);
    double v;
    memcpy(xp, s->x, (size_t)s->n * sizeof *xp);
    v = s->x[h] + (2.0 * u - 1.0) * s->vm[h];
    *redrawn = 0;
    if (v < lo || v > hi) {
        v = lo + (hi - lo) * opt_rng_uniform(s->seed, k, STREAM_REDRAW);
        *redrawn = 1;
    }
    xp[h] = opt_clamp(v, lo, hi);
}

/* The sequential algorithm's decision on trial k; 1 if it was accepted. */
static int consume_trial(sa_state *s, unsigned long long k, int h, const double *xp, double fp)
{
    int accept;
    if (fp <= s->fx) {
        accept = 1;
    } else {
        double p = exp(-(fp - s->fx) / s->t);
        accept = opt_rng_uniform(s->seed, k, STREAM_METROPOLIS) < p;
    }
    if (!accept) {
        return 0;
    }
    memcpy(s->x, xp, (size_t)s->n * sizeof *xp);
    s->fx = fp;
    s->accepted++;
    s->nacp[h]++;
    if (fp < s->fopt) {
        memcpy(s->xopt, xp, (size_t)s->n * sizeof *xp);
        s->fopt = fp;
    }
    return 1;
}

/* ns sweeps over the coordinates at fixed steps (Goffe's loops J and H).
 * Returns 0 when max_evals stopped it. */
static int run_sweeps(sa_state *s)
{
    int total = s->ns * s->n;
    int pos = 0;
    while (pos < total) {
        int batch = s->batch_max;
        int j;
        if (!evals_left(s)) {
            return 0;
        }
        if (batch > total - pos) {
            batch = total - pos;
        }
        if (s->max_evals > 0 && (long)batch > s->max_evals - s->evals) {
            batch = (int)(s->max_evals - s->evals);
        }
        /* speculate that trials pos.. pos+batch-1 all start from the current point */
        for (j = 0; j < batch; ++j) {
            make_trial(s, s->k + (unsigned long long)j, (pos + j) % s->n, s->trial_x + (size_t)j * (size_t)s->n,
                       &s->trial_redrawn[j]);
        }
        opt_pool_eval(s->pool, s->f, s->ctx, s->trial_x, s->n, batch, s->trial_f);
        s->calls += batch;
        for (j = 0; j < batch; ++j) {
            unsigned long long k = s->k++;
            int h = pos % s->n;
            int accepted;
            s->evals++;
            pos++;
            s->redrawn += s->trial_redrawn[j];
            accepted = consume_trial(s, k, h, s->trial_x + (size_t)j * (size_t)s->n, s->trial_f[j]);
            if (accepted) {
                break; /* later trials started from the old point: discard them */
            }
        }
        opt_progress_update(&s->pg, s->evals, s->fopt);
    }
    return 1;
}

/* Corana's step adjustment aiming at an acceptance ratio of 0.4–0.6. */
static void adjust_steps(sa_state *s)
{
    int i;
    for (i = 0; i < s->n; ++i) {
        double ratio = (double)s->nacp[i] / (double)s->ns;
        double width = s->b->upper[i] - s->b->lower[i];
        if (ratio > 0.6) {
            s->vm[i] *= 1.0 + s->c * (ratio - 0.6) / 0.4;
        } else if (ratio < 0.4) {
            s->vm[i] /= 1.0 + s->c * (0.4 - ratio) / 0.4;
        }
        if (s->vm[i] > width) {
            s->vm[i] = width;
        }
        s->nacp[i] = 0;
    }
}

/* T0 = standard deviation of f over random points in the bounds. */
static int estimate_t0(sa_state *s, double *t0)
{
    int m = (10 * s->n > 20) ? 10 * s->n : 20;
    double *xs = malloc((size_t)m * (size_t)s->n * sizeof *xs);
    double *fs = malloc((size_t)m * sizeof *fs);
    double sum = 0.0;
    double sum2 = 0.0;
    int finite = 0;
    int j;
    int i;
    if (xs == NULL || fs == NULL) {
        free(xs);
        free(fs);
        return -ENOMEM;
    }
    for (j = 0; j < m; ++j) {
        for (i = 0; i < s->n; ++i) {
            double lo = s->b->lower[i];
            double hi = s->b->upper[i];
            double u = opt_rng_uniform(s->seed, (unsigned long long)j * OPT_MAX_DIM + (unsigned long long)i, STREAM_T0);
            xs[(size_t)j * (size_t)s->n + (size_t)i] = opt_clamp(lo + (hi - lo) * u, lo, hi);
        }
    }
    opt_pool_eval(s->pool, s->f, s->ctx, xs, s->n, m, fs);
    s->calls += m;
    s->evals += m;
    for (j = 0; j < m; ++j) {
        if (isfinite(fs[j])) {
            double d = fs[j] - s->fx; /* about f(x0) for accuracy with large offsets */
            sum += d;
            sum2 += d * d;
            finite++;
        }
    }
    *t0 = 1.0;
    if (finite >= 2) {
        double mean = sum / finite;
        double var = (sum2 - finite * mean * mean) / (finite - 1);
        if (var > 0.0 && isfinite(var)) {
            *t0 = sqrt(var);
        }
    }
    free(xs);
    free(fs);
    return 0;
}

static int check_options(const opt_sa_options *o, const opt_bounds *b)
{
    int i;
    if (!(o->rt > 0.0 && o->rt < 1.0) || o->ns < 1 || o->nt < 0 || o->neps < 1 || o->neps > OPT_SA_MAX_NEPS || !(o->eps >= 0.0) ||
        !(o->c > 0.0) || o->max_evals < 0 || o->max_iters < 0 || o->threads < 0 || !(o->t0 == o->t0)) {
        return 0;
    }
    if (o->vm0 != NULL) {
        for (i = 0; i < b->n; ++i) {
            if (!(o->vm0[i] >= 0.0) || !isfinite(o->vm0[i])) {
                return 0;
            }
        }
    }
    return 1;
}

static void finish(sa_state *s, opt_result *r, opt_stop stop, long iterations)
{
    memcpy(r->x, s->xopt, (size_t)s->n * sizeof r->x[0]);
    r->f = s->fopt;
    r->evaluations = s->evals;
    r->calls = s->calls;
    r->iterations = iterations;
    r->stop = stop;
    r->threads = opt_pool_threads(s->pool);
    r->accepted = s->accepted;
    r->redrawn = s->redrawn;
    r->temperature = s->t;
    opt_progress_end(&s->pg, s->evals, s->fopt);
}

static int anneal(sa_state *s, const opt_sa_options *o, opt_result *r)
{
    double fstar[OPT_SA_MAX_NEPS];
    int neps = o->neps;
    int nt = (o->nt > 0) ? o->nt : ((5 * s->n > 100) ? 5 * s->n : 100);
    long iterations = 0;
    int i;
    int m;

    opt_pool_eval(s->pool, s->f, s->ctx, s->x, s->n, 1, &s->fx);
    s->evals = 1;
    s->calls = 1;
    s->fopt = s->fx;
    memcpy(s->xopt, s->x, (size_t)s->n * sizeof s->x[0]);
    if (o->t0 > 0.0) {
        s->t = o->t0;
    } else {
        int rc = estimate_t0(s, &s->t);
        if (rc != 0) {
            return rc;
        }
    }
    for (i = 0; i < neps; ++i) {
        fstar[i] = HUGE_VAL; /* simann.f's 1e20: no stage-end value yet */
    }

    for (;;) {
        int quit;
        for (m = 0; m < nt; ++m) {
            if (!run_sweeps(s)) {
                finish(s, r, OPT_STOP_MAX_EVALS, iterations);
                return 0;
            }
            adjust_steps(s);
        }
        iterations++;
        /* Goffe's test: the last neps stage-end values agree within eps,
         * and the current point is within eps of the best */
        fstar[0] = s->fx;
        quit = (s->fx - s->fopt) <= o->eps;
        for (i = 0; i < neps; ++i) {
            if (fabs(s->fx - fstar[i]) > o->eps) {
                quit = 0;
            }
        }
        if (quit) {
            finish(s, r, OPT_STOP_CONVERGED, iterations);
            return 0;
        }
        if (o->max_iters > 0 && iterations >= o->max_iters) {
            finish(s, r, OPT_STOP_MAX_ITERS, iterations);
            return 0;
        }
        s->t *= o->rt;
        for (i = neps - 1; i > 0; --i) {
            fstar[i] = fstar[i - 1];
        }
        /* Corana step 5: the next temperature starts from the best point */
        memcpy(s->x, s->xopt, (size_t)s->n * sizeof s->x[0]);
        s->fx = s->fopt;
    }
}

int opt_sa_minimize(opt_objective f, void *ctx, const opt_bounds *b, const double *x0,
                    const opt_sa_options *o, opt_result *r)
{
    sa_state *s;
    int rc;
    int i;
    if (r == NULL) {
        return -EINVAL;
    }
    opt_result_clear(r);
    if (f == NULL || o == NULL || x0 == NULL || !opt_check_problem(b, x0) || !check_options(o, b)) {
        return -EINVAL;
    }
    s = calloc(1, sizeof *s);
    if (s == NULL) {
        return -ENOMEM;
    }
    s->b = b;
    s->n = b->n;
    s->f = f;
    s->ctx = ctx;
    s->seed = o->seed;
    s->max_evals = o->max_evals;
    s->c = o->c;
    s->ns = o->ns;
    s->pool = opt_pool_create(o->threads);
    if (s->pool == NULL) {
        free(s);
        return -ENOMEM;
    }
    s->batch_max = opt_pool_threads(s->pool);
    s->trial_x = malloc((size_t)s->batch_max * (size_t)s->n * sizeof *s->trial_x);
    s->trial_f = malloc((size_t)s->batch_max * sizeof *s->trial_f);
    s->trial_redrawn = malloc((size_t)s->batch_max * sizeof *s->trial_redrawn);
    rc = -ENOMEM;
    if (s->trial_x != NULL && s->trial_f != NULL && s->trial_redrawn != NULL) {
        for (i = 0; i < s->n; ++i) {
            double width = b->upper[i] - b->lower[i];
            s->x[i] = x0[i];
            s->vm[i] = (o->vm0 != NULL) ? o->vm0[i] : 0.5 * width;
            if (s->vm[i] > width) {
                s->vm[i] = width;
            }
        }
        opt_progress_begin(&s->pg, o->progress, (o->label != NULL) ? o->label : "SA", o->max_evals);
        rc = anneal(s, o, r);
    }
    free(s->trial_x);
    free(s->trial_f);
    free(s->trial_redrawn);
    opt_pool_destroy(s->pool);
    free(s);
    return rc;
}
