/*
 * fit.c — one optimisation of `reproduce` (see fit.h).
 */
#include "fit.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "host/model/touchdown.h"
#include "hal/clock.h"

typedef struct obj_ctx {
    const repro_fit *f;
} obj_ctx;

double repro_score_of(repro_score s, const landing_eval *le)
{
    if (le->info.num_flags != 0u) {
        return NAN; /* a saturated fixed-point run is not a landing */
    }
    switch (s) {
    case REPRO_SCORE_EVAL: return le->eval_score;
    case REPRO_SCORE_S1: return le->s1_n;
    case REPRO_SCORE_S2: return le->s2_nm;
    case REPRO_SCORE_S1_MAT: return le->s1_mat_n;
    default: return NAN;
    }
}

const char *repro_score_name(repro_score s)
{
    switch (s) {
    case REPRO_SCORE_EVAL: return "evaluation score (%)";
    case REPRO_SCORE_S1: return "score one S1 (N)";
    case REPRO_SCORE_S2: return "score two S2 (N m)";
    case REPRO_SCORE_S1_MAT: return "score one S1 with pen7-pen8 (N)";
    default: return "?";
    }
}

static double objective(const double *x, void *vctx)
{
    const obj_ctx *c = vctx;
    gm_spec spec;
    landing_eval le;
    fit_space_apply(&c->f->space, x, &c->f->base, &spec);
    landing_run(&spec, 0, &c->f->refs, &le, NULL);
    return repro_score_of(c->f->score, &le);
}

int repro_fit_load(repro_fit *f, const char *data_root, const char *trial, int model)
{
    int errors;
    memset(f, 0, sizeof *f);
    f->model = model;
    f->trial = trial;
    errors = gm_load(data_root, trial, model, &f->base, &f->refs);
    if (errors == 0) {
        gm_touchdown_d(&f->base);
    }
    fit_space_init(&f->space);
    return errors;
}

static int alloc_trace(landing_trace *t)
{
    t->s = calloc(REPRO_TRACE_CAP, sizeof *t->s);
    t->cap = t->s != NULL ? REPRO_TRACE_CAP : 0;
    t->n = 0;
    return t->s != NULL ? 0 : -1;
}

int repro_fit_run(repro_fit *f)
{
    double x0[FIT_MAX_PARAMS], lo[FIT_MAX_PARAMS], hi[FIT_MAX_PARAMS];
    opt_bounds b;
    opt_nm_options o;
    obj_ctx c;
    double t0_s;
    t0_s = clock_mono_s();
    alloc_trace(&f->start_trace);
    alloc_trace(&f->best_trace);
    landing_run(&f->base, 0, &f->refs, &f->start, &f->start_trace);
    landing_run(&f->base, 1, &f->refs, &f->start_double, NULL);
    fit_space_x0(&f->space, x0);
    fit_space_bounds(&f->space, lo, hi);
    b.n = f->space.n;
    b.lower = lo;
    b.upper = hi;
    opt_nm_defaults(&o);
    o.threads = 1;
    o.max_evals = f->max_evals;
    o.max_iters = 0;
    o.tol_x = 1e-4;
    o.tol_f = f->score == REPRO_SCORE_EVAL ? 1e-3 : 0.1; /* percent / newtons */
    o.progress = OPT_PROGRESS_OFF;
    c.f = f;
    if (f->space.n == 0) {
        f->status = 0;
        memset(&f->res, 0, sizeof f->res);
        f->res.f = repro_score_of(f->score, &f->start);
    } else {
        /* Restarts: a simplex in 26 dimensions collapses long before the
         * budget is spent; restarting from the best vertex with a fresh
         * simplex (the usual remedy, e.g. Lagarias et al. 1998 §7) finds
         * markedly lower scores for the same evaluations. */
        long left = f->max_evals;
        int round;
        long total = 0;
        opt_result r;
        memset(&f->res, 0, sizeof f->res);
        f->res.f = INFINITY;
        for (round = 0; round < REPRO_NM_ROUNDS && left > 0; ++round) {
            o.max_evals = round == REPRO_NM_ROUNDS - 1 ? left : f->max_evals / REPRO_NM_ROUNDS;
            f->status = opt_nm_minimize(objective, &c, &b, x0, &o, &r);
            if (f->status != 0) {
                break;
            }
            total += r.evaluations;
            left -= r.evaluations;
            if (r.f < f->res.f) {
                f->res = r;
            }
            memcpy(x0, f->res.x, sizeof x0);
        }
        f->res.evaluations = total;
        f->rounds = round;
    }
    if (f->status == 0) {
        memcpy(f->x, f->res.x, sizeof f->x);
    } else {
        memcpy(f->x, x0, sizeof f->x);
    }
    fit_space_apply(&f->space, f->x, &f->base, &f->best_spec);
    landing_run(&f->best_spec, 0, &f->refs, &f->best, &f->best_trace);
    landing_run(&f->best_spec, 1, &f->refs, &f->best_double, NULL);
    f->wall_s = clock_mono_s() - t0_s;
    return f->status;
}

void repro_fit_free(repro_fit *f)
{
    free(f->start_trace.s);
    free(f->best_trace.s);
    f->start_trace.s = NULL;
    f->best_trace.s = NULL;
}
