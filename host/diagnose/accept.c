/*
 * accept.c — what a candidate must pass to be added (run_int.h, diag.h):
 * its refit with everything free, the information criterion, the
 * materiality against the noise floor, the held-out check; and the pair
 * search when no single effect pays.
 */
#include "run_int.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* a later effect must close at least this share of the gap that is left */
#define LATER_SHARE 0.5

void refine_all_free(diag_candidate *cd, const diag_round *rd, diag_trial *trials, int n_trials,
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
    cd->dbic = fit_bic(cd->gap * cd->gap, cd->k_params, rd->neff) - bic_null;
}

/* an effect (not a knob) is in the round's model already */
static int after_an_effect(const diag_round *rd)
{
    int i;
    for (i = 0; i < rd->n_null_uses; ++i) {
        if (!(rd->null_uses[i].def->kinds & EFFECT_KNOB)) {
            return 1;
        }
    }
    return 0;
}

int passes_size(diag_candidate *cd, diag_round *rd, const diag_options *o, double floor_set, double best_single)
{
    double need = o->materiality * floor_set;
    if (!(cd->dbic < 0.0)) {
        snprintf(cd->verdict, sizeof cd->verdict,
                 "does not pay: BIC %+.1f (the added parameters cost more than they explain)", cd->dbic);
        return 0;
    }
    if (cd->gain < need) {
        snprintf(cd->verdict, sizeof cd->verdict,
                 "negligible: closes %.2f %% points, less than %.1f x the %.2f %% noise floor", cd->gain, o->materiality,
                 floor_set);
        return 0;
    }
    if (cd->is_pair && cd->gain - best_single < need) {
        snprintf(cd->verdict, sizeof cd->verdict,
                 "the pair closes only %.2f %% points more than its better member alone", cd->gain - best_single);
        return 0;
    }
    /* after an effect is in: what the effects added leave includes their
     * own form's misfit, spread over the landing; a real further effect
     * accounts for most of what is left, not a slice of it */
    if (after_an_effect(rd) && cd->gain < LATER_SHARE * rd->null_gap) {
        snprintf(cd->verdict, sizeof cd->verdict,
                 "closes %.2f of the %.2f %% left: less than half of it (it would soak up the misfit of what is in)",
                 cd->gain, rd->null_gap);
        return 0;
    }
    return 1;
}

/* refit without each trial in turn, score the left-out trial */
static void heldout_check(diag_candidate *cd, const diag_round *rd, diag_trial *trials, int n_trials,
                          const diag_options *o, long *calls)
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
        fit_free_from(&c, rd->n_null_uses);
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

int passes_heldout(diag_candidate *cd, diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o,
                   long *calls)
{
    if (!o->heldout || n_trials < 2) {
        return 1;
    }
    heldout_check(cd, rd, trials, n_trials, o, calls);
    if (!(cd->heldout_gain > 0.0) || cd->heldout_gain < 0.5 * cd->heldout_in_gain) {
        snprintf(cd->verdict, sizeof cd->verdict,
                 "does not generalise: on held-out trials it closes %.2f %% points (in-sample %.2f)", cd->heldout_gain,
                 cd->heldout_in_gain);
        return 0;
    }
    return 1;
}

void accept_candidate(diag_candidate *cd, diag_round *rd)
{
    cd->pays = 1;
    snprintf(cd->verdict, sizeof cd->verdict, "ADDED: closes %.2f %% points (BIC %+.1f%s)", cd->gain, cd->dbic,
             cd->heldout_folds ? ", held-out check passed" : "");
    rd->winner = (int)(cd - rd->cand);
    rd->accepted = 1;
    snprintf(rd->reason, sizeof rd->reason, "%s pays for itself", cd->id);
}

/* ------------------------------------------------------------ pairs --- */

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

/* the pairs of the best singles (two variants of one effect are not a pair) */
static int make_pairs(diag_round *rd, const diag_options *o, int k_null)
{
    diag_candidate *top[DIAG_MAX_CAND] = { NULL };
    int n_top = 0;
    int first = rd->n_cand;
    int a;
    int b;
    int i;
    for (i = 0; i < rd->n_cand; ++i) {
        if (rd->cand[i].why_not == NULL && isfinite(rd->cand[i].gap) && rd->cand[i].n_uses > 0) {
            top[n_top++] = &rd->cand[i];
        }
    }
    if (n_top > 1) {
        qsort(top, (size_t)n_top, sizeof top[0], cmp_by_screen);
    }
    n_top = n_top > o->pair_top ? o->pair_top : n_top;
    for (a = 0; a < n_top; ++a) {
        for (b = a + 1; b < n_top && rd->n_cand < DIAG_MAX_CAND; ++b) {
            diag_candidate *cd = &rd->cand[rd->n_cand];
            const diag_candidate *x = top[a];
            const diag_candidate *y = top[b];
            if (x->def == y->def) {
                continue;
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
            /* each single's own parameters (a per-trial one counts per trial) */
            cd->k_params = x->k_params + y->k_params - k_null;
            rd->n_cand++;
        }
    }
    return rd->n_cand - first;
}

void pair_search(diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o, double floor_set,
                 int k_null, double bic_null, long *calls)
{
    diag_candidate *order[DIAG_MAX_CAND];
    int first = rd->n_cand;
    int n_pairs = make_pairs(rd, o, k_null);
    pair_job job;
    int i;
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
        cd->dbic = fit_bic(cd->gap * cd->gap, cd->k_params, rd->neff) - bic_null;
        order[i] = cd;
    }
    qsort(order, (size_t)n_pairs, sizeof order[0], cmp_by_bic);
    /* the two best by their quick fits, each refined with every parameter
     * free (knobs too), then judged best BIC first: a quick fit that
     * converged further (a per-trial value, profiled, converges at once)
     * must not decide which of two pairs is named */
    n_pairs = n_pairs < 2 ? n_pairs : 2;
    for (i = 0; i < n_pairs; ++i) {
        diag_candidate *cd = order[i];
        refine_all_free(cd, rd, trials, n_trials, o, bic_null, calls);
        if (rd->winner < 0 || cd->dbic < rd->cand[rd->winner].dbic) {
            rd->winner = (int)(cd - rd->cand);
        }
        diag_progress(o, "  pair %-24s gap %.2f %% (null %.2f %%)\n", cd->id, cd->gap, rd->null_gap);
    }
    qsort(order, (size_t)n_pairs, sizeof order[0], cmp_by_bic);
    for (i = 0; i < n_pairs && !rd->accepted; ++i) {
        diag_candidate *cd = order[i];
        double best_single = fmax(rd->cand[cd->member[0]].gain, rd->cand[cd->member[1]].gain);
        if (passes_size(cd, rd, o, floor_set, best_single) && passes_heldout(cd, rd, trials, n_trials, o, calls)) {
            accept_candidate(cd, rd);
        } else if (rd->reason[0] == '\0') {
            snprintf(rd->reason, sizeof rd->reason, "no pair explains much more than its members alone");
        }
    }
}
