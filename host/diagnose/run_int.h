/*
 * run_int.h — what the search's files share (diag.h is the interface):
 * the fit problem (fit.c), the screen and polish (screen.c), the checks a
 * candidate must pass (accept.c), the rivals side by side (rivals.c) and
 * the rounds (run.c).
 */
#ifndef LM_DIAGNOSE_RUN_INT_H
#define LM_DIAGNOSE_RUN_INT_H

#include <stdarg.h>

#include "diag.h"
#include "host/opt/opt.h"

/* ------------------------------------------------------ fit.c --- */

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

void fit_init(fit_ctx *c, diag_trial *trials, int n_trials, const effect_use *uses, int n_uses);
/* make every parameter of uses[from..] free */
void fit_free_from(fit_ctx *c, int from);
void fit_to_uses(const fit_ctx *c, const double *x, effect_use *uses);
/* the fits' objective: mean over the fitted trials of log(gap^2 + eps^2); NaN if a run fails */
double fit_objective(const double *x, void *vctx);
/* the set gap of the context's current uses; INFINITY if a run fails */
double fit_gap(const fit_ctx *c);
/* Nelder-Mead from the current values; writes the result back; the objective */
double fit_refine(fit_ctx *c, const diag_options *o, long max_evals, long *calls);
double fit_bic(double obj, int k, double neff);
int fit_params_of(const effect_use *uses, int n, int n_trials);

/* ---------------------------------------------------- screen.c --- */

/* Every usable candidate not in the model yet: a grid over its own
 * parameters, a short polish from the best grid point (and a second
 * valley); fills rd->cand (gap, uses, dbic) and order[] (the fitted ones).
 * Returns how many are in order[], or -1 out of memory. */
int screen_round(diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o, int k_null, double bic_null,
                 diag_candidate **order, long *calls);

/* ---------------------------------------------------- accept.c --- */

/* Refit with every parameter free (knobs, added effects, its own); keeps
 * the result if it is no worse; updates gap, gain and BIC. */
void refine_all_free(diag_candidate *cd, const diag_round *rd, diag_trial *trials, int n_trials,
                     const diag_options *o, double bic_null, long *calls);
/* the BIC and materiality tests (the verdict says which failed); 1: passed */
int passes_size(diag_candidate *cd, diag_round *rd, const diag_options *o, double floor_set, double best_single);
/* the held-out check (with >= 2 trials); 1: passed */
int passes_heldout(diag_candidate *cd, diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o,
                   long *calls);
/* mark cd added */
void accept_candidate(diag_candidate *cd, diag_round *rd);
/* no single effect paid: pairs of the best singles fitted together */
void pair_search(diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o, double floor_set,
                 int k_null, double bic_null, long *calls);

/* ---------------------------------------------------- rivals.c --- */

/* Of the refined candidates, name one only if it beats its rivals by the
 * margin and nothing contradicts it; else leave the round undecided.
 * Returns 1 when one was accepted. */
int decide_round(diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o, double floor_set,
                 const diag_evidence *ev, long *calls);

/* ------------------------------------------------------- run.c --- */

void diag_progress(const diag_options *o, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
