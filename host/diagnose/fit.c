/*
 * fit.c — the fit problem of the missing-effect search (run_int.h): a
 * model (the base's uses) with some parameters free, scored on the
 * trials, minimised by Nelder-Mead (host/opt/opt.h).
 */
#include "run_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void fit_to_uses(const fit_ctx *c, const double *x, effect_use *uses)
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
 * run fails or saturates (diag_eval_uses): parameters that take the model
 * out of its number range are no fit, however small their gap. */
#define FIT_EPS_PCT 0.02

double fit_objective(const double *x, void *vctx)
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

double fit_gap(const fit_ctx *c)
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

void fit_free_from(fit_ctx *c, int from)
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

void fit_init(fit_ctx *c, diag_trial *trials, int n_trials, const effect_use *uses, int n_uses)
{
    memset(c, 0, sizeof *c);
    c->trials = trials;
    c->n_trials = n_trials;
    c->mask = (n_trials >= 32) ? 0xFFFFFFFFu : ((1u << n_trials) - 1u);
    c->n_uses = n_uses;
    memcpy(c->uses, uses, sizeof(effect_use) * (size_t)n_uses);
}

double fit_refine(fit_ctx *c, const diag_options *o, long max_evals, long *calls)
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

double fit_bic(double obj, int k, double neff)
{
    return neff * log(obj > 1e-12 ? obj : 1e-12) + (double)k * log(neff);
}

int fit_params_of(const effect_use *uses, int n, int n_trials)
{
    int k = 0;
    int i;
    for (i = 0; i < n; ++i) {
        k += effect_fit_params(uses[i].def, uses[i].variant, n_trials);
    }
    return k;
}
