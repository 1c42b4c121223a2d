/*
 * run.c — the missing-effect search (diag.h): screen every candidate
 * effect on a grid, refine the best with Nelder–Mead (opt.h) together with
 * the base knobs and the effects already added, rank by BIC, and add the
 * best one that pays for itself; repeat.
 */
#include "diag.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "host/opt/opt.h"
#include "hal/clock.h"

void diag_options_defaults(diag_options *o)
{
    memset(o, 0, sizeof *o);
    o->materiality = 1.5;
    o->max_rounds = 3;
    o->threads = 0;
    o->screen_points = 7;
    o->refine_top = 3;
    o->refine_evals_per_dim = 40;
    o->heldout = 1;
    o->pair_top = 6;
}

/* ------------------------------------------------ the fit problem --- */

typedef struct fit_ctx {
    diag_trial *trials;
    int n_trials;
    unsigned mask;                  /* bit i: trial i is fitted */
    int n_uses;
    effect_use uses[TM_MAX_USES];   /* the model; free entries are overwritten from x */
    int n_free;
    int fu[OPT_MAX_DIM];            /* use index of free parameter i */
    int fp[OPT_MAX_DIM];            /* its parameter index */
    int logx[OPT_MAX_DIM];          /* x is the log of the parameter */
    double lo[OPT_MAX_DIM], hi[OPT_MAX_DIM];
    int grid_per;                   /* screening: grid points per free parameter */
} fit_ctx;

static void fit_to_uses(const fit_ctx *c, const double *x, effect_use *uses)
{
    int i;
    memcpy(uses, c->uses, sizeof(effect_use) * (size_t)c->n_uses);
    for (i = 0; i < c->n_free; ++i) {
        uses[c->fu[i]].p[c->fp[i]] = c->logx[i] ? exp(x[i]) : x[i];
    }
}

static void uses_to_x(const fit_ctx *c, const effect_use *uses, double *x)
{
    int i;
    for (i = 0; i < c->n_free; ++i) {
        double v = uses[c->fu[i]].p[c->fp[i]];
        x[i] = c->logx[i] ? log(v) : v;
        x[i] = x[i] < c->lo[i] ? c->lo[i] : (x[i] > c->hi[i] ? c->hi[i] : x[i]);
    }
}

/* What the fits minimise: the mean over the fitted trials of
 * log(gap^2 + eps^2) — the profile likelihood of trials that each have their
 * own error level. Against the plain mean of gap^2 it keeps one trial whose
 * landing reacts abruptly to a parameter (a collapse that comes a little
 * earlier or later) from hiding the valley the other trials show. NaN if a
 * run fails. */
#define FIT_EPS_PCT 0.02

static double fit_objective(const double *x, void *vctx)
{
    const fit_ctx *c = vctx;
    effect_use uses[TM_MAX_USES];
    sim_record *rec = malloc(sizeof *rec);
    double sum = 0.0;
    int n = 0;
    int i;
    if (rec == NULL) {
        return NAN;
    }
    fit_to_uses(c, x, uses);
    for (i = 0; i < c->n_trials; ++i) {
        diag_gap g;
        if (!((c->mask >> i) & 1u)) {
            continue;
        }
        if (diag_eval_uses(&c->trials[i], uses, c->n_uses, &g, rec) != 0 || !isfinite(g.combined)) {
            free(rec);
            return NAN;
        }
        sum += log(g.combined * g.combined + FIT_EPS_PCT * FIT_EPS_PCT);
        n++;
    }
    free(rec);
    return n > 0 ? sum / n : NAN;
}

/* the set-level gap (RMS over the fitted trials of the combined gaps) of
 * the context's current uses; INFINITY if a run fails */
static double fit_gap(const fit_ctx *c)
{
    sim_record *rec = malloc(sizeof *rec);
    double sum = 0.0;
    int n = 0;
    int i;
    if (rec == NULL) {
        return INFINITY;
    }
    for (i = 0; i < c->n_trials; ++i) {
        diag_gap g;
        if (!((c->mask >> i) & 1u)) {
            continue;
        }
        if (diag_eval_uses(&c->trials[i], c->uses, c->n_uses, &g, rec) != 0 || !isfinite(g.combined)) {
            free(rec);
            return INFINITY;
        }
        sum += g.combined * g.combined;
        n++;
    }
    free(rec);
    return n > 0 ? sqrt(sum / n) : INFINITY;
}

/* make every parameter of uses[from..] free */
static void fit_free_from(fit_ctx *c, int from)
{
    int u;
    int k;
    for (u = from; u < c->n_uses; ++u) {
        const effect_def *d = c->uses[u].def;
        for (k = 0; k < d->n_params && c->n_free < OPT_MAX_DIM; ++k) {
            const effect_param *p = &d->param[k];
            int i = c->n_free++;
            c->fu[i] = u;
            c->fp[i] = k;
            c->logx[i] = p->log_scale && p->lo > 0.0;
            c->lo[i] = c->logx[i] ? log(p->lo) : p->lo;
            c->hi[i] = c->logx[i] ? log(p->hi) : p->hi;
        }
    }
}

static void fit_init(fit_ctx *c, diag_trial *trials, int n_trials, const effect_use *uses, int n_uses)
{
    memset(c, 0, sizeof *c);
    c->trials = trials;
    c->n_trials = n_trials;
    c->mask = (n_trials >= 32) ? 0xFFFFFFFFu : ((1u << n_trials) - 1u);
    c->n_uses = n_uses;
    memcpy(c->uses, uses, sizeof(effect_use) * (size_t)n_uses);
}

/* Nelder-Mead from the current values of c->uses; writes the result back */
static double fit_refine(fit_ctx *c, const diag_options *o, long max_evals, long *calls)
{
    opt_bounds b;
    opt_nm_options no;
    opt_result r;
    double x0[OPT_MAX_DIM];
    if (c->n_free == 0) {
        double none[1] = { 0.0 }; /* nothing free: the objective reads no x */
        *calls += 1;
        return fit_objective(none, c);
    }
    uses_to_x(c, c->uses, x0);
    b.n = c->n_free;
    b.lower = c->lo;
    b.upper = c->hi;
    opt_nm_defaults(&no);
    no.max_evals = max_evals;
    no.tol_x = 1e-3;
    no.tol_f = 1e-6;
    no.threads = o->threads;
    no.progress = OPT_PROGRESS_OFF;
    if (opt_nm_minimize(fit_objective, c, &b, x0, &no, &r) != 0) {
        return NAN;
    }
    *calls += r.calls;
    fit_to_uses(c, r.x, c->uses);
    return r.f;
}

/* -------------------------------------------------------- screening --- */

typedef struct screen_point {
    int cand;
    double x[EFFECT_MAX_PARAMS];
    double obj;
} screen_point;

typedef struct screen_job {
    fit_ctx *ctx;          /* per candidate, candidate params free (only them) */
    screen_point *pts;
} screen_job;

static void screen_one(void *vjob, int i)
{
    screen_job *j = vjob;
    screen_point *p = &j->pts[i];
    p->obj = fit_objective(p->x, &j->ctx[p->cand]);
}

typedef struct polish_job {
    fit_ctx *ctx;          /* one per start */
    const diag_options *o;
    double *obj;           /* fitted objective */
    double *gap;           /* its set gap */
} polish_job;

/* at least two grid steps apart along some axis */
static int grid_far(const screen_point *a, const screen_point *b, const fit_ctx *c)
{
    int k;
    for (k = 0; k < c->n_free; ++k) {
        double step = 1.0 / (double)c->grid_per;
        double d = fabs(a->x[k] - b->x[k]) / (c->hi[k] - c->lo[k]);
        if (d > 1.5 * step) {
            return 1;
        }
    }
    return 0;
}

/* no neighbouring grid point of the same candidate is lower */
static int grid_local_min(const screen_point *pts, int n, int k, const fit_ctx *c)
{
    int j;
    for (j = 0; j < n; ++j) {
        int m;
        int near = 1;
        if (j == k || pts[j].cand != pts[k].cand) {
            continue;
        }
        for (m = 0; m < c->n_free; ++m) {
            double step = 1.0 / (double)c->grid_per;
            near &= fabs(pts[j].x[m] - pts[k].x[m]) / (c->hi[m] - c->lo[m]) < 1.5 * step;
        }
        if (near && isfinite(pts[j].obj) && pts[j].obj < pts[k].obj) {
            return 0;
        }
    }
    return 1;
}

static void polish_one(void *vjob, int i)
{
    polish_job *j = vjob;
    fit_ctx *c = &j->ctx[i];
    diag_options single = *j->o;
    long calls = 0;
    single.threads = 1; /* the candidates run in parallel instead */
    j->obj[i] = fit_refine(c, &single, 6L + 5L * c->n_free, &calls);
    j->gap[i] = isfinite(j->obj[i]) ? fit_gap(c) : INFINITY;
}

static double bic(double obj, int k, double neff)
{
    return neff * log(obj > 1e-12 ? obj : 1e-12) + (double)k * log(neff);
}

/* ------------------------------------------------------ the rounds --- */

static int same_effect(const effect_use *u, const effect_def *d, int variant)
{
    return u->def == d && u->variant == variant;
}

static void progress(const diag_options *o, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void progress(const diag_options *o, const char *fmt, ...)
{
    va_list ap;
    if (o->progress == NULL) {
        return;
    }
    va_start(ap, fmt);
    vfprintf(o->progress, fmt, ap);
    va_end(ap);
    fflush(o->progress);
}

/* held-out check of a fitted candidate: refit without each trial, score it */
static void heldout_check(diag_candidate *cd, const diag_round *rd, diag_trial *trials, int n_trials,
                          const diag_options *o, int n_fixed, long *calls)
{
    double sum_out = 0.0;
    double sum_in = 0.0;
    int j;
    sim_record *rec = malloc(sizeof *rec);
    if (rec == NULL) {
        return;
    }
    cd->heldout_folds = 0;
    for (j = 0; j < n_trials; ++j) {
        fit_ctx c;
        diag_gap g_out;
        diag_gap g_in;
        fit_init(&c, trials, n_trials, cd->uses, cd->n_uses);
        c.mask &= ~(1u << j);
        fit_free_from(&c, n_fixed);
        /* the knobs stay as the full fit left them: only the candidate's
         * and the added effects' parameters are refitted without trial j */
        fit_refine(&c, o, 15L * (c.n_free > 0 ? c.n_free : 1), calls);
        diag_eval_uses(&trials[j], c.uses, c.n_uses, &g_out, rec);
        diag_eval_uses(&trials[j], cd->uses, cd->n_uses, &g_in, rec);
        *calls += 2;
        sum_out += rd->null_trial[j].combined - g_out.combined;
        sum_in += rd->null_trial[j].combined - g_in.combined;
        cd->heldout_folds++;
    }
    free(rec);
    cd->heldout_gain = cd->heldout_folds ? sum_out / cd->heldout_folds : 0.0;
    cd->heldout_in_gain = cd->heldout_folds ? sum_in / cd->heldout_folds : 0.0;
}

/* Refit a candidate with every parameter free (knobs, effects added in
 * earlier rounds, its own), keep the result if it is no worse than the
 * candidate's current fit, and update its gap, gain and BIC. */
static void refine_all_free(diag_candidate *cd, const diag_round *rd, diag_trial *trials, int n_trials,
                            const diag_options *o, double bic_null, long *calls)
{
    fit_ctx c;
    double obj;
    fit_init(&c, trials, n_trials, cd->uses, cd->n_uses);
    fit_free_from(&c, 0);
    obj = fit_refine(&c, o, (long)o->refine_evals_per_dim * c.n_free, calls);
    if (isfinite(obj) && obj <= cd->fit_value) {
        cd->fit_value = obj;
        cd->gap = fit_gap(&c);
        memcpy(cd->uses, c.uses, sizeof(effect_use) * (size_t)c.n_uses);
    }
    cd->refined = 1;
    cd->gain = rd->null_gap - cd->gap;
    cd->dbic = bic(cd->gap * cd->gap, cd->k_params, rd->neff) - bic_null;
}

static int cmp_by_screen(const void *a, const void *b)
{
    const diag_candidate *x = *(const diag_candidate *const *)a;
    const diag_candidate *y = *(const diag_candidate *const *)b;
    return (x->screen_gap > y->screen_gap) - (x->screen_gap < y->screen_gap);
}

static int cmp_by_bic(const void *a, const void *b)
{
    const diag_candidate *x = *(const diag_candidate *const *)a;
    const diag_candidate *y = *(const diag_candidate *const *)b;
    return (x->dbic > y->dbic) - (x->dbic < y->dbic);
}

/* the model before a round: knobs (and added effects) refitted */
static void round_null(diag_round *rd, diag_trial *trials, int n_trials, const effect_use *uses, int n_uses,
                       int n_fixed_effects, const diag_options *o, long *calls)
{
    fit_ctx c;
    sim_record *rec = malloc(sizeof *rec);
    int i;
    fit_init(&c, trials, n_trials, uses, n_uses);
    fit_free_from(&c, 0);
    (void)n_fixed_effects;
    if (c.n_free > 0) {
        fit_refine(&c, o, (long)o->refine_evals_per_dim * c.n_free, calls);
    }
    rd->n_null_uses = c.n_uses;
    memcpy(rd->null_uses, c.uses, sizeof(effect_use) * (size_t)c.n_uses);
    for (i = 0; i < n_trials && rec != NULL; ++i) {
        diag_eval_uses(&trials[i], rd->null_uses, rd->n_null_uses, &rd->null_trial[i], rec);
        *calls += 1;
    }
    free(rec);
    rd->null_gap = diag_set_gap(rd->null_trial, n_trials);
    rd->neff = diag_neff(trials, n_trials, rd->null_uses, rd->n_null_uses);
}

static int free_params_of(const effect_use *uses, int n)
{
    int k = 0;
    int i;
    for (i = 0; i < n; ++i) {
        k += uses[i].def->n_params;
    }
    return k;
}

static int try_accept_inner(diag_candidate *cd, diag_round *rd, diag_trial *trials, int n_trials,
                            const diag_options *o, double floor_set, double best_single, long *calls, double need);

/* does cd pay for itself? best_single: for a pair, the better member's gain
 * (the pair must beat it by the same margin); marks the round accepted */
static int try_accept(diag_candidate *cd, diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o,
                      double floor_set, double best_single, long *calls)
{
    double need = o->materiality * floor_set;
    /* the round's reason names the best candidate: only the first failure writes it */
    char keep[sizeof rd->reason];
    int had_reason = rd->reason[0] != '\0';
    int ok;
    snprintf(keep, sizeof keep, "%s", rd->reason);
    ok = try_accept_inner(cd, rd, trials, n_trials, o, floor_set, best_single, calls, need);
    if (!ok && had_reason) {
        snprintf(rd->reason, sizeof rd->reason, "%s", keep);
    }
    return ok;
}

static int try_accept_inner(diag_candidate *cd, diag_round *rd, diag_trial *trials, int n_trials,
                            const diag_options *o, double floor_set, double best_single, long *calls, double need)
{
    if (!(cd->dbic < 0.0)) {
        snprintf(cd->verdict, sizeof cd->verdict,
                 "does not pay: BIC %+.1f (the added parameters cost more than they explain)", cd->dbic);
        snprintf(rd->reason, sizeof rd->reason, "the best candidate, %s, does not lower the BIC", cd->id);
        return 0;
    }
    if (cd->gain < need) {
        snprintf(cd->verdict, sizeof cd->verdict,
                 "negligible: closes %.2f %% points, less than %.1f x the %.2f %% noise floor", cd->gain, o->materiality,
                 floor_set);
        snprintf(rd->reason, sizeof rd->reason,
                 "the best candidate, %s, closes only %.2f %% points of the gap: within %.1f x the noise floor (%.2f %%)",
                 cd->id, cd->gain, o->materiality, floor_set);
        return 0;
    }
    if (cd->is_pair && cd->gain - best_single < need) {
        snprintf(cd->verdict, sizeof cd->verdict,
                 "the pair closes only %.2f %% points more than its better member alone", cd->gain - best_single);
        snprintf(rd->reason, sizeof rd->reason, "no pair explains much more than its members alone");
        return 0;
    }
    if (o->heldout && n_trials >= 2) {
        heldout_check(cd, rd, trials, n_trials, o, rd->n_null_uses, calls);
        if (!(cd->heldout_gain > 0.0) || cd->heldout_gain < 0.5 * cd->heldout_in_gain) {
            snprintf(cd->verdict, sizeof cd->verdict,
                     "does not generalise: on held-out trials it closes %.2f %% points (in-sample %.2f)",
                     cd->heldout_gain, cd->heldout_in_gain);
            snprintf(rd->reason, sizeof rd->reason, "%s fits the trials it is fitted to but not held-out ones", cd->id);
            return 0;
        }
    }
    cd->pays = 1;
    snprintf(cd->verdict, sizeof cd->verdict, "ADDED: closes %.2f %% points (BIC %+.1f%s)", cd->gain, cd->dbic,
             cd->heldout_folds ? ", held-out check passed" : "");
    rd->winner = (int)(cd - rd->cand);
    rd->accepted = 1;
    snprintf(rd->reason, sizeof rd->reason, "%s pays for itself", cd->id);
    return 1;
}

typedef struct pair_job {
    diag_round *rd;
    diag_trial *trials;
    int n_trials;
    const diag_options *o;
    int first;           /* index of the first pair candidate */
} pair_job;

static void pair_one(void *vjob, int i)
{
    pair_job *j = vjob;
    diag_candidate *cd = &j->rd->cand[j->first + i];
    fit_ctx c;
    diag_options single = *j->o;
    long calls = 0;
    double obj;
    single.threads = 1;
    fit_init(&c, j->trials, j->n_trials, cd->uses, cd->n_uses);
    fit_free_from(&c, j->rd->n_null_uses); /* the two effects' parameters */
    obj = fit_refine(&c, &single, 12L * c.n_free, &calls);
    memcpy(cd->uses, c.uses, sizeof(effect_use) * (size_t)c.n_uses);
    cd->fit_value = isfinite(obj) ? obj : INFINITY;
    cd->gap = isfinite(obj) ? fit_gap(&c) : INFINITY;
}

/* no single effect paid: fit pairs of the best singles together */
static void pair_search(diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o, double floor_set,
                        int k_null, double bic_null, long *calls)
{
    diag_candidate *top[DIAG_MAX_CAND];
    diag_candidate *order[DIAG_MAX_CAND];
    int n_top = 0;
    int first = rd->n_cand;
    int n_pairs;
    int a;
    int b;
    int i;
    pair_job job;
    for (i = 0; i < rd->n_cand; ++i) {
        if (rd->cand[i].why_not == NULL && isfinite(rd->cand[i].gap) && rd->cand[i].n_uses > 0) {
            top[n_top++] = &rd->cand[i];
        }
    }
    if (n_top < 2) {
        return;
    }
    qsort(top, (size_t)n_top, sizeof top[0], cmp_by_screen);
    if (n_top > o->pair_top) {
        n_top = o->pair_top;
    }
    for (a = 0; a < n_top; ++a) {
        for (b = a + 1; b < n_top && rd->n_cand < DIAG_MAX_CAND; ++b) {
            diag_candidate *cd = &rd->cand[rd->n_cand];
            const diag_candidate *x = top[a];
            const diag_candidate *y = top[b];
            if (x->def == y->def) {
                continue; /* two variants of one effect: not a pair of effects */
            }
            memset(cd, 0, sizeof *cd);
            cd->def = x->def;
            cd->variant = x->variant;
            cd->is_pair = 1;
            cd->member[0] = (int)(x - rd->cand);
            cd->member[1] = (int)(y - rd->cand);
            snprintf(cd->id, sizeof cd->id, "%.30s+%.30s", x->id, y->id);
            /* both at their single-fit values */
            cd->n_uses = rd->n_null_uses + 2;
            memcpy(cd->uses, rd->null_uses, sizeof(effect_use) * (size_t)rd->n_null_uses);
            cd->uses[rd->n_null_uses] = x->uses[x->n_uses - 1];
            cd->uses[rd->n_null_uses + 1] = y->uses[y->n_uses - 1];
            cd->k_params = k_null + x->def->n_params + y->def->n_params;
            rd->n_cand++;
        }
    }
    n_pairs = rd->n_cand - first;
    if (n_pairs <= 0) {
        return;
    }
    job.rd = rd;
    job.trials = trials;
    job.n_trials = n_trials;
    job.o = o;
    job.first = first;
    diag_parallel(pair_one, &job, n_pairs, o->threads);
    *calls += (long)n_pairs * 40;
    for (i = 0; i < n_pairs; ++i) {
        diag_candidate *cd = &rd->cand[first + i];
        cd->screen_gap = cd->gap;
        cd->gain = rd->null_gap - cd->gap;
        cd->dbic = bic(cd->gap * cd->gap, cd->k_params, rd->neff) - bic_null;
        order[i] = cd;
    }
    qsort(order, (size_t)n_pairs, sizeof order[0], cmp_by_bic);
    for (i = 0; i < n_pairs && i < 2 && !rd->accepted; ++i) {
        diag_candidate *cd = order[i];
        double best_single = fmax(rd->cand[cd->member[0]].gain, rd->cand[cd->member[1]].gain);
        /* every parameter free for the pair's final fit (knobs too) */
        refine_all_free(cd, rd, trials, n_trials, o, bic_null, calls);
        if (rd->winner < 0 || cd->dbic < rd->cand[rd->winner].dbic) {
            rd->winner = (int)(cd - rd->cand);
        }
        progress(o, "  pair %-24s gap %.2f %% (null %.2f %%)\n", cd->id, cd->gap, rd->null_gap);
        try_accept(cd, rd, trials, n_trials, o, floor_set, best_single, calls);
    }
}

static void do_round(diag_round *rd, diag_trial *trials, int n_trials, const effect_use *model, int n_model,
                     const diag_options *o, double floor_set, long *calls)
{
    fit_ctx *ctx = calloc(DIAG_MAX_CAND, sizeof *ctx);
    screen_point *pts = calloc((size_t)DIAG_MAX_CAND * 64, sizeof *pts);
    diag_candidate *order[DIAG_MAX_CAND];
    effect_base eb = trial_model_base(&trials[0].base);
    screen_job job;
    int n_pts = 0;
    int e;
    int v;
    int i;
    int k;
    int n_order = 0;
    fit_ctx *pol_ctx = calloc(2 * DIAG_MAX_CAND, sizeof *pol_ctx);
    int pol_cand[2 * DIAG_MAX_CAND];
    double polish_obj[2 * DIAG_MAX_CAND];
    double polish_gap[2 * DIAG_MAX_CAND];
    int n_polish = 0;
    int k_null;
    double bic_null;
    rd->winner = -1;
    rd->accepted = 0;
    rd->n_cand = 0;
    if (ctx == NULL || pts == NULL || pol_ctx == NULL) {
        free(ctx);
        free(pts);
        free(pol_ctx);
        snprintf(rd->reason, sizeof rd->reason, "out of memory");
        return;
    }
    round_null(rd, trials, n_trials, model, n_model, 0, o, calls);
    k_null = free_params_of(rd->null_uses, rd->n_null_uses);
    bic_null = bic(rd->null_gap * rd->null_gap, k_null, rd->neff);
    /* every usable candidate not in the model yet */
    for (e = 0; e < effect_count; ++e) {
        const effect_def *d = effect_table[e];
        int nv = d->n_variants > 0 ? d->n_variants : 1;
        for (v = 0; v < nv && rd->n_cand < DIAG_MAX_CAND; ++v) {
            diag_candidate *cd = &rd->cand[rd->n_cand];
            int present = 0;
            memset(cd, 0, sizeof *cd);
            cd->def = d;
            cd->variant = v;
            effect_id(cd->id, sizeof cd->id, d, v);
            for (i = 0; i < rd->n_null_uses; ++i) {
                present |= same_effect(&rd->null_uses[i], d, v);
            }
            for (i = 0; i < trials[0].base.n_uses; ++i) {
                present |= same_effect(&trials[0].base.use[i], d, v);
            }
            if (present) {
                continue; /* already in the model */
            }
            if (!effect_usable(d, v, &eb, &cd->why_not)) {
                snprintf(cd->verdict, sizeof cd->verdict, "not applicable: %s", cd->why_not);
                rd->n_cand++;
                continue;
            }
            /* screen: the candidate's parameters on a grid, the rest fixed */
            {
                fit_ctx *c = &ctx[rd->n_cand];
                effect_use uses[TM_MAX_USES];
                int np = d->n_params;
                int per = np == 1 ? o->screen_points : 4;
                int total = 1;
                memcpy(uses, rd->null_uses, sizeof(effect_use) * (size_t)rd->n_null_uses);
                memset(&uses[rd->n_null_uses], 0, sizeof uses[0]);
                uses[rd->n_null_uses].def = d;
                uses[rd->n_null_uses].variant = v;
                for (k = 0; k < np; ++k) {
                    uses[rd->n_null_uses].p[k] = d->param[k].start;
                    total *= per;
                }
                fit_init(c, trials, n_trials, uses, rd->n_null_uses + 1);
                fit_free_from(c, rd->n_null_uses);
                c->grid_per = per;
                for (i = 0; i < total && n_pts < DIAG_MAX_CAND * 64; ++i) {
                    screen_point *p = &pts[n_pts++];
                    int rem = i;
                    p->cand = rd->n_cand;
                    for (k = 0; k < np; ++k) {
                        int gi = rem % per;
                        rem /= per;
                        p->x[k] = c->lo[k] + (c->hi[k] - c->lo[k]) * ((double)gi + 0.5) / (double)per;
                    }
                }
            }
            rd->n_cand++;
        }
    }
    job.ctx = ctx;
    job.pts = pts;
    diag_parallel(screen_one, &job, n_pts, o->threads);
    *calls += n_pts;
    for (i = 0; i < rd->n_cand; ++i) {
        diag_candidate *cd = &rd->cand[i];
        double best = INFINITY;
        double second = INFINITY;
        int bi = -1;
        int si = -1;
        if (cd->why_not != NULL) {
            continue;
        }
        for (k = 0; k < n_pts; ++k) {
            if (pts[k].cand == i && isfinite(pts[k].obj) && pts[k].obj < best) {
                best = pts[k].obj;
                bi = k;
            }
        }
        if (bi < 0) {
            snprintf(cd->verdict, sizeof cd->verdict, "every screened run failed");
            cd->screen_gap = INFINITY;
            continue;
        }
        /* a second start: the best grid point that is a local minimum of
         * the grid and at least two grid steps from the best one (a
         * landing's response to a parameter can have two valleys) */
        for (k = 0; k < n_pts; ++k) {
            if (pts[k].cand == i && k != bi && isfinite(pts[k].obj) && pts[k].obj < second &&
                grid_far(&pts[bi], &pts[k], &ctx[i]) && grid_local_min(pts, n_pts, k, &ctx[i])) {
                second = pts[k].obj;
                si = k;
            }
        }
        cd->screen_gap = INFINITY; /* set by the polish (the grid ranks by the fit objective) */
        cd->fit_value = best;
        pol_ctx[n_polish] = ctx[i];
        fit_to_uses(&pol_ctx[n_polish], pts[bi].x, pol_ctx[n_polish].uses);
        pol_cand[n_polish++] = i;
        if (si >= 0) {
            pol_ctx[n_polish] = ctx[i];
            fit_to_uses(&pol_ctx[n_polish], pts[si].x, pol_ctx[n_polish].uses);
            pol_cand[n_polish++] = i;
        }
    }
    /* polish each start with a short Nelder-Mead on the candidate's own
     * parameters (a grid alone can straddle a narrow minimum); keep the
     * better of a candidate's starts */
    {
        polish_job pj;
        pj.ctx = pol_ctx;
        pj.o = o;
        pj.obj = polish_obj;
        pj.gap = polish_gap;
        diag_parallel(polish_one, &pj, n_polish, o->threads);
        *calls += n_polish;
        for (k = 0; k < n_polish; ++k) {
            diag_candidate *cd = &rd->cand[pol_cand[k]];
            int first = (k == 0 || pol_cand[k - 1] != pol_cand[k]);
            if (!first && !(isfinite(polish_obj[k]) && polish_obj[k] < cd->fit_value)) {
                continue; /* the first start did better */
            }
            cd->fit_value = isfinite(polish_obj[k]) ? polish_obj[k] : INFINITY;
            cd->screen_gap = polish_gap[k];
            cd->n_uses = pol_ctx[k].n_uses;
            memcpy(cd->uses, pol_ctx[k].uses, sizeof(effect_use) * (size_t)cd->n_uses);
            cd->gap = cd->screen_gap;
            cd->k_params = k_null + cd->def->n_params;
            cd->gain = rd->null_gap - cd->gap;
            cd->dbic = bic(cd->gap * cd->gap, cd->k_params, rd->neff) - bic_null;
            if (first) {
                order[n_order++] = cd;
            }
        }
    }
    /* refine the best few: every parameter free (knobs, added effects, this one) */
    qsort(order, (size_t)n_order, sizeof order[0], cmp_by_screen);
    for (i = 0; i < n_order && i < o->refine_top; ++i) {
        diag_candidate *cd = order[i];
        refine_all_free(cd, rd, trials, n_trials, o, bic_null, calls);
        progress(o, "  refined %-18s gap %.2f %% (null %.2f %%)\n", cd->id, cd->gap, rd->null_gap);
    }
    /* rank the refined ones by BIC; add the first that pays */
    n_order = 0;
    for (i = 0; i < rd->n_cand; ++i) {
        if (rd->cand[i].refined) {
            order[n_order++] = &rd->cand[i];
        }
    }
    qsort(order, (size_t)n_order, sizeof order[0], cmp_by_bic);
    rd->reason[0] = '\0';
    for (i = 0; i < n_order && i < 2 && !rd->accepted; ++i) {
        if (rd->winner < 0) {
            rd->winner = (int)(order[i] - rd->cand);
        }
        try_accept(order[i], rd, trials, n_trials, o, floor_set, 0.0, calls);
    }
    if (!rd->accepted && o->pair_top >= 2 && rd->null_gap >= o->materiality * floor_set) {
        pair_search(rd, trials, n_trials, o, floor_set, k_null, bic_null, calls);
    }
    if (rd->reason[0] == '\0') {
        snprintf(rd->reason, sizeof rd->reason, "no candidate could be fitted");
    }
    for (i = 0; i < rd->n_cand; ++i) {
        diag_candidate *cd = &rd->cand[i];
        if (cd->verdict[0] == '\0') {
            if (cd->refined) {
                snprintf(cd->verdict, sizeof cd->verdict, "explains less than the winner");
            } else {
                snprintf(cd->verdict, sizeof cd->verdict, "screened out (gap %.2f %% on the grid)", cd->screen_gap);
            }
        }
    }
    free(ctx);
    free(pts);
    free(pol_ctx);
}

int diag_run(const diag_options *o, diag_trial *trials, int n_trials, diag_result *res)
{
    effect_use model[TM_MAX_USES];
    int n_model = 0;
    long calls = 0;
    double floor_sq = 0.0;
    double t0_s;
    sim_record *rec;
    int i;
    int r;
    memset(res, 0, sizeof *res);
    if (n_trials < 1 || n_trials > DIAG_MAX_TRIALS) {
        return -1;
    }
    diag_counter counter;
    pthread_mutex_init(&counter.lock, NULL);
    counter.runs = 0;
    for (i = 0; i < n_trials; ++i) {
        trials[i].counter = &counter;
    }
    t0_s = clock_mono_s();
    rec = malloc(sizeof *rec);
    if (rec == NULL) {
        return -1;
    }
    diag_floors(trials, n_trials, o->threads);
    calls += (long)n_trials * 12;
    for (i = 0; i < n_trials; ++i) {
        floor_sq += trials[i].floor * trials[i].floor;
        diag_eval_uses(&trials[i], NULL, 0, &res->before[i], rec);
        calls += 1;
    }
    res->floor = sqrt(floor_sq / n_trials);
    res->gap_before = diag_set_gap(res->before, n_trials);
    res->within_noise = res->gap_before < o->materiality * res->floor;
    for (i = 0; i < o->n_knobs && n_model < TM_MAX_USES; ++i) {
        effect_use *u = &model[n_model++];
        int k;
        memset(u, 0, sizeof *u);
        u->def = o->knobs[i];
        for (k = 0; k < u->def->n_params; ++k) {
            u->p[k] = u->def->param[k].start;
        }
    }
    progress(o, "diagnose: base gap %.2f %%, noise floor %.2f %%\n", res->gap_before, res->floor);
    for (r = 0; r < o->max_rounds && r < DIAG_MAX_ROUNDS && n_model < TM_MAX_USES; ++r) {
        diag_round *rd = &res->round[r];
        res->n_rounds = r + 1;
        do_round(rd, trials, n_trials, model, n_model, o, res->floor, &calls);
        /* the model as refitted by this round's null fit */
        n_model = rd->n_null_uses;
        memcpy(model, rd->null_uses, sizeof(effect_use) * (size_t)n_model);
        if (!rd->accepted) {
            break;
        }
        {
            const diag_candidate *w = &rd->cand[rd->winner];
            n_model = w->n_uses;
            memcpy(model, w->uses, sizeof(effect_use) * (size_t)n_model);
            res->n_added += w->is_pair ? 2 : 1;
            progress(o, "diagnose: added %s, gap %.2f %% (was %.2f %%)\n", w->id, w->gap, rd->null_gap);
        }
    }
    res->n_final_uses = n_model;
    memcpy(res->final_uses, model, sizeof(effect_use) * (size_t)n_model);
    for (i = 0; i < n_trials; ++i) {
        diag_eval_uses(&trials[i], model, n_model, &res->after[i], rec);
        calls += 1;
    }
    res->gap_after = diag_set_gap(res->after, n_trials);
    free(rec);
    /* the runs through diag_eval_uses (fits, checks); the floors' and the
     * effective-sample runs are counted process-wide only */
    res->sims = counter.runs + (long)n_trials * 13;
    (void)calls;
    for (i = 0; i < n_trials; ++i) {
        trials[i].counter = NULL;
    }
    pthread_mutex_destroy(&counter.lock);
    res->seconds = clock_mono_s() - t0_s;
    return 0;
}
