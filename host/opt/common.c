/*
 * common.c — defaults, argument checks and names shared by the
 * optimisers.
 */
#include <math.h>
#include <string.h>

#include "opt.h"
#include "internal.h"

void opt_sa_defaults(opt_sa_options *o)
{
    /* Corana et al. (1987) §3 recommendations, as in simann.f */
    memset(o, 0, sizeof *o);
    o->seed = 1;
    o->t0 = 0.0;
    o->rt = 0.85;
    o->ns = 20;
    o->nt = 0;
    o->neps = 4;
    o->eps = 1e-6;
    o->c = 2.0;
    o->vm0 = NULL;
    o->max_evals = 0;
    o->threads = 0;
    o->progress = OPT_PROGRESS_AUTO;
    o->label = NULL;
}

void opt_nm_defaults(opt_nm_options *o)
{
    /* optimset('fminsearch') */
    memset(o, 0, sizeof *o);
    o->tol_x = 1e-4;
    o->tol_f = 1e-4;
    o->max_evals = 0;
    o->max_iters = 0;
    o->step0 = NULL;
    o->threads = 0;
    o->progress = OPT_PROGRESS_AUTO;
    o->label = NULL;
}

int opt_check_problem(const opt_bounds *b, const double *x0)
{
    int i;
    if (b == NULL || b->n < 1 || b->n > OPT_MAX_DIM || b->lower == NULL || b->upper == NULL) {
        return 0;
    }
    for (i = 0; i < b->n; ++i) {
        double lo = b->lower[i];
        double hi = b->upper[i];
        if (!isfinite(lo) || !isfinite(hi) || lo > hi) {
            return 0;
        }
        if (x0 != NULL && !(x0[i] >= lo && x0[i] <= hi)) {
            return 0;
        }
    }
    return 1;
}

void opt_result_clear(opt_result *r)
{
    memset(r, 0, sizeof *r);
    r->f = HUGE_VAL;
    r->stop = OPT_STOP_NONE;
}

double opt_clamp(double x, double lo, double hi)
{
    if (x < lo) {
        return lo;
    }
    if (x > hi) {
        return hi;
    }
    return x;
}

const char *opt_stop_name(opt_stop s)
{
    switch (s) {
    case OPT_STOP_CONVERGED:
        return "converged";
    case OPT_STOP_MAX_EVALS:
        return "max_evals";
    case OPT_STOP_MAX_ITERS:
        return "max_iters";
    case OPT_STOP_NONE:
    default:
        return "none";
    }
}
