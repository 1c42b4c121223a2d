/*
 * run.c — the missing-effect search (diag.h): each round screens every
 * candidate effect (screen.c), refines the best with Nelder-Mead together
 * with the base knobs and the effects already added (accept.c), sets the
 * rivals side by side and adds the one that beats the others by the
 * margin (rivals.c); pairs when no single effect pays. After the rounds an
 * added effect that no longer pays with the others in the model goes out.
 */
#include "run_int.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/fx.h"
#include "hal/clock.h"

/* at most this many candidates are refined with everything free */
#define REFINE_MAX 6

void diag_options_defaults(diag_options *o)
{
    memset(o, 0, sizeof *o);
    o->materiality = 1.5;
    o->max_rounds = 3;
    o->threads = 0;
    o->screen_points = 7;
    o->refine_top = 4;
    o->refine_evals_per_dim = 40;
    o->heldout = 1;
    o->pair_top = 6;
    o->rival_margin = 2.0;
}

void diag_progress(const diag_options *o, const char *fmt, ...)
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

/* the model before a round: knobs (and added effects) refitted */
static void round_null(diag_round *rd, diag_trial *trials, int n_trials, const effect_use *uses, int n_uses,
                       const diag_options *o, long *calls)
{
    fit_ctx c;
    sim_record *rec = malloc(sizeof *rec);
    int i;
    fit_init(&c, trials, n_trials, uses, n_uses);
    fit_free_from(&c, 0);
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

/* refine the best few with every parameter free: the refine_top best of
 * the screen, and any other the screen puts within a noise floor (in
 * quadrature) of the best (a rival must be fitted as well as the winner to
 * be judged) */
static void refine_best(diag_round *rd, diag_candidate **order, int n_order, diag_trial *trials, int n_trials,
                        const diag_options *o, double floor_set, double bic_null, long *calls)
{
    double reach;
    int i;
    qsort(order, (size_t)n_order, sizeof order[0], cmp_by_screen);
    if (n_order == 0) {
        return;
    }
    reach = sqrt(order[0]->screen_gap * order[0]->screen_gap + floor_set * floor_set);
    for (i = 0; i < n_order && i < REFINE_MAX; ++i) {
        diag_candidate *cd = order[i];
        if (i >= o->refine_top && !(cd->screen_gap <= reach)) {
            break;
        }
        refine_all_free(cd, rd, trials, n_trials, o, bic_null, calls);
        diag_progress(o, "  refined %-22s gap %.2f %% (null %.2f %%)\n", cd->id, cd->gap, rd->null_gap);
    }
}

/* the best refined candidate by BIC, for the report when none is added */
static void best_by_bic(diag_round *rd)
{
    diag_candidate *order[DIAG_MAX_CAND];
    int n = 0;
    int i;
    for (i = 0; i < rd->n_cand; ++i) {
        if (rd->cand[i].refined && !rd->cand[i].is_pair) {
            order[n++] = &rd->cand[i];
        }
    }
    if (n == 0) {
        return;
    }
    qsort(order, (size_t)n, sizeof order[0], cmp_by_bic);
    rd->winner = (int)(order[0] - rd->cand);
    if (rd->reason[0] == '\0') {
        snprintf(rd->reason, sizeof rd->reason, "the best candidate, %s, %s", order[0]->id,
                 order[0]->verdict[0] ? order[0]->verdict : "does not pay for itself");
    }
}

static void fill_verdicts(diag_round *rd)
{
    int i;
    for (i = 0; i < rd->n_cand; ++i) {
        diag_candidate *cd = &rd->cand[i];
        if (cd->verdict[0] != '\0') {
            continue;
        }
        if (cd->refined) {
            snprintf(cd->verdict, sizeof cd->verdict, "explains less than the winner");
        } else {
            snprintf(cd->verdict, sizeof cd->verdict, "screened out (gap %.2f %% on the grid)", cd->screen_gap);
        }
    }
}

static void do_round(diag_round *rd, diag_trial *trials, int n_trials, const effect_use *model, int n_model,
                     const diag_options *o, double floor_set, const diag_evidence *ev, long *calls)
{
    diag_candidate *order[DIAG_MAX_CAND];
    int n_order;
    int k_null;
    double bic_null;
    memset(rd, 0, sizeof *rd);
    rd->winner = -1;
    round_null(rd, trials, n_trials, model, n_model, o, calls);
    k_null = fit_params_of(rd->null_uses, rd->n_null_uses, n_trials);
    bic_null = fit_bic(rd->null_gap * rd->null_gap, k_null, rd->neff);
    n_order = screen_round(rd, trials, n_trials, o, k_null, bic_null, order, calls);
    if (n_order < 0) {
        snprintf(rd->reason, sizeof rd->reason, "out of memory");
        return;
    }
    refine_best(rd, order, n_order, trials, n_trials, o, floor_set, bic_null, calls);
    decide_round(rd, trials, n_trials, o, floor_set, ev, calls);
    /* pairs only when nothing single paid and no rivals are undecided: a
     * pair would only soak up what the rivals leave */
    if (!rd->accepted && rd->n_rivals == 0 && o->pair_top >= 2 && rd->null_gap >= o->materiality * floor_set) {
        pair_search(rd, trials, n_trials, o, floor_set, k_null, bic_null, calls);
    }
    if (!rd->accepted && rd->n_rivals == 0) {
        best_by_bic(rd);
    }
    if (rd->reason[0] == '\0') {
        snprintf(rd->reason, sizeof rd->reason, "no candidate could be fitted");
    }
    fill_verdicts(rd);
}

/* the model's effects (not knobs) */
static int n_effects(const effect_use *m, int n)
{
    int k = 0;
    int i;
    for (i = 0; i < n; ++i) {
        k += !(m[i].def->kinds & EFFECT_KNOB);
    }
    return k;
}

/* the plate's noise shows a filter in its chain that only model[i] explains */
static int noise_needs(const diag_result *res, const effect_use *model, int n_model, int i)
{
    int others = 0;
    int j;
    if (!model[i].def->in_plate_chain || !(res->ev.noise_rho1 > 0.5 && res->ev.noise_rho1 > 3.0 * res->ev.noise_rho1_se)) {
        return 0;
    }
    for (j = 0; j < n_model; ++j) {
        others += j != i && model[j].def->in_plate_chain;
    }
    return others == 0;
}

/* Backward check: with two or more effects added, each in turn is taken
 * out and the rest refitted; one whose removal leaves the gap within the
 * materiality (it no longer pays once the others are in) goes — unless the
 * evidence outside the fit needs it (a plate filter the noise shows). */
static int prune(diag_result *res, effect_use *model, int *n_model, diag_trial *trials, int n_trials,
                 const diag_options *o, long *calls)
{
    double need = o->materiality * res->floor;
    double full;
    int i;
    fit_ctx c;
    if (n_effects(model, *n_model) < 2) {
        return 0;
    }
    fit_init(&c, trials, n_trials, model, *n_model);
    full = fit_gap(&c);
    for (i = *n_model - 1; i >= 0; --i) {
        effect_use without[TM_MAX_USES];
        int m = 0;
        int j;
        if ((model[i].def->kinds & EFFECT_KNOB) || noise_needs(res, model, *n_model, i)) {
            continue;
        }
        for (j = 0; j < *n_model; ++j) {
            if (j != i) {
                without[m++] = model[j];
            }
        }
        fit_init(&c, trials, n_trials, without, m);
        fit_free_from(&c, 0);
        fit_refine(&c, o, (long)o->refine_evals_per_dim * c.n_free, calls);
        if (fit_gap(&c) - full < need && res->n_pruned < 2) {
            effect_id(res->pruned[res->n_pruned++], sizeof res->pruned[0], model[i].def, model[i].variant);
            memcpy(model, c.uses, sizeof(effect_use) * (size_t)m);
            *n_model = m;
            res->n_added--;
            diag_progress(o, "diagnose: took out %s: it no longer pays with the others in the model\n",
                          res->pruned[res->n_pruned - 1]);
            return 1;
        }
    }
    return 0;
}

int diag_base_gap(diag_trial *trials, int n_trials, int threads, diag_gap *before, double *gap_pct,
                  double *floor_pct, diag_base_fault *fault)
{
    double floor_sq = 0.0;
    sim_record *rec = malloc(sizeof *rec);
    int i;
    if (fault != NULL) {
        fault->trial = -1;
        fault->nonfinite = 0;
        fault->num_flags = 0u;
    }
    if (rec == NULL) {
        return -1;
    }
    diag_floors(trials, n_trials, threads);
    for (i = 0; i < n_trials; ++i) {
        floor_sq += trials[i].floor * trials[i].floor;
    }
    *floor_pct = sqrt(floor_sq / n_trials);
    diag_set_weights(trials, n_trials, *floor_pct);
    for (i = 0; i < n_trials; ++i) {
        int rc = diag_eval_uses(&trials[i], NULL, 0, &before[i], rec);
        if (fault != NULL && fault->trial < 0 && (rc != 0 || rec->num_flags != 0u)) {
            fault->trial = i;
            fault->nonfinite = (rc != 0 && rc != DIAG_RUN_SATURATED);
            fault->num_flags = rec->num_flags;
        }
    }
    free(rec);
    *gap_pct = diag_set_gap(before, n_trials);
    return 0;
}

void diag_flag_words(uint32_t flags, char *buf, size_t n)
{
    static const struct {
        uint32_t bit;
        const char *what;
    } words[] = { { FX_F_ADD_OVF, "a sum out of range" },  { FX_F_MUL_OVF, "a product out of range" },
                  { FX_F_DIV_OVF, "a quotient out of range" }, { FX_F_DIV_ZERO, "a division by zero" },
                  { FX_F_DOMAIN, "a square root of a negative number" },
                  { FX_F_CONV, "an integer conversion out of range" } };
    size_t k;
    size_t used = 0;
    buf[0] = '\0';
    for (k = 0; k < sizeof words / sizeof words[0]; ++k) {
        if ((flags & words[k].bit) != 0u && used < n) {
            int w = snprintf(buf + used, n - used, "%s%s", used > 0 ? ", " : "", words[k].what);
            used += (w > 0) ? (size_t)w : 0u;
        }
    }
}

/* A base model whose own run fails has gaps and floors that measure
 * nothing (a diverging drop gave a gap of 1.6e117 % and then named
 * effects against it): say which trial and how, and compare nothing. */
static int base_fault_message(const diag_base_fault *f, const diag_trial *trials, char *buf, size_t n)
{
    char words[200];
    char hint[300];
    if (f->trial < 0) {
        return 0;
    }
    diag_flag_words(f->num_flags, words, sizeof words);
    trial_model_mat_step(&trials[f->trial].base, hint, sizeof hint); /* a layer the step cannot follow, or "" */
    snprintf(buf, n,
             "the base model's run for trial %.100s failed (%s%s%.150s, flags 0x%02x): the model saturates or "
             "diverges with these parameters (%.300s); nothing is compared",
             trials[f->trial].data->name, f->nonfinite ? "a non-finite force" : "",
             (f->nonfinite && words[0] != '\0') ? "; " : "", words, (unsigned)f->num_flags,
             hint[0] != '\0' ? hint : "for instance a light mat layer under heavy damping is unstable at the model's step: the check of a mat before its runs, host/model/mat_step.h, bounds the springs' stiffness only");
    return 1;
}

/* the base's gaps and the floor */
static int run_start(const diag_options *o, diag_trial *trials, int n_trials, diag_result *res, effect_use *model,
                     int *n_model)
{
    int i;
    diag_base_fault fault;
    if (diag_base_gap(trials, n_trials, o->threads, res->before, &res->gap_before, &res->floor, &fault) != 0) {
        snprintf(res->base_error, sizeof res->base_error, "out of memory");
        return -1;
    }
    if (base_fault_message(&fault, trials, res->base_error, sizeof res->base_error)) {
        return -1;
    }
    res->within_noise = res->gap_before < o->materiality * res->floor;
    diag_measure_evidence(trials, n_trials, &res->ev);
    *n_model = 0;
    for (i = 0; i < o->n_knobs && *n_model < TM_MAX_USES; ++i) {
        effect_use *u = &model[(*n_model)++];
        int k;
        memset(u, 0, sizeof *u);
        u->def = o->knobs[i];
        for (k = 0; k < u->def->n_params; ++k) {
            u->p[k] = u->def->param[k].start;
        }
    }
    diag_progress(o, "diagnose: base gap %.2f %%, noise floor %.2f %%\n", res->gap_before, res->floor);
    return 0;
}

/* a round left rivals undecided: what the result says */
static void note_undecided(diag_result *res, const diag_round *rd)
{
    int i;
    res->n_undecided = 0;
    if (rd->n_rivals == 0 || rd->winner < 0) {
        return;
    }
    /* rd lies inside res: copied, not printed into it */
    memcpy(res->undecided[res->n_undecided++], rd->cand[rd->winner].id, sizeof res->undecided[0]);
    for (i = 0; i < rd->n_rivals && res->n_undecided < 4; ++i) {
        memcpy(res->undecided[res->n_undecided++], rd->cand[rd->rival[i]].id, sizeof res->undecided[0]);
    }
    memcpy(res->tell_apart, rd->tell_apart, sizeof res->tell_apart);
    res->tell_apart_pct = rd->tell_apart_pct;
    res->probe = rd->probe;
}

static void run_rounds(const diag_options *o, diag_trial *trials, int n_trials, diag_result *res, effect_use *model,
                       int *n_model, long *calls)
{
    int r;
    for (r = 0; r < o->max_rounds && r < DIAG_MAX_ROUNDS && *n_model < TM_MAX_USES; ++r) {
        diag_round *rd = &res->round[r];
        const diag_candidate *w;
        res->n_rounds = r + 1;
        do_round(rd, trials, n_trials, model, *n_model, o, res->floor, &res->ev, calls);
        /* the model as refitted by this round's null fit */
        *n_model = rd->n_null_uses;
        memcpy(model, rd->null_uses, sizeof(effect_use) * (size_t)*n_model);
        if (!rd->accepted) {
            note_undecided(res, rd);
            break;
        }
        w = &rd->cand[rd->winner];
        *n_model = w->n_uses;
        memcpy(model, w->uses, sizeof(effect_use) * (size_t)*n_model);
        res->n_added += w->is_pair ? 2 : 1;
        diag_progress(o, "diagnose: added %s, gap %.2f %% (was %.2f %%)\n", w->id, w->gap, rd->null_gap);
        if (prune(res, model, n_model, trials, n_trials, o, calls)) {
            break; /* a misnamed effect was taken out: what is left stands, and the search stops */
        }
        if (w->gap < o->materiality * res->floor) {
            /* no candidate can close materiality x the floor of what is left */
            snprintf(res->stopped, sizeof res->stopped,
                     "the gap left (%.2f %%) is within %.1f x the noise floor (%.2f %%): nothing more can pay", w->gap,
                     o->materiality, res->floor);
            break;
        }
    }
}

/* the final model's per-trial value, if it holds one, put on the trials'
 * mean (later rounds refit it where only the trials' values count), and
 * the trials re-evaluated with it */
static void final_recentre(diag_trial *trials, int n_trials, diag_result *res, effect_use *model, int n_model,
                           sim_record *rec)
{
    double values[DIAG_MAX_TRIALS];
    int n = 0;
    int i;
    for (i = 0; i < n_trials && i < DIAG_MAX_TRIALS; ++i) {
        if (isfinite(res->after[i].trial_value)) {
            values[n++] = res->after[i].trial_value;
        }
    }
    if (n != n_trials) {
        return; /* none held per trial, or a run failed: left as fitted */
    }
    diag_recentre_per_trial(model, n_model, values, n);
    memcpy(res->final_uses, model, sizeof(effect_use) * (size_t)n_model);
    for (i = 0; i < n_trials; ++i) {
        diag_eval_uses(&trials[i], model, n_model, &res->after[i], rec);
    }
}

int diag_run(const diag_options *o, diag_trial *trials, int n_trials, diag_result *res)
{
    effect_use model[TM_MAX_USES];
    int n_model = 0;
    long calls = 0;
    double t0_s;
    sim_record *rec;
    diag_counter counter;
    int i;
    memset(res, 0, sizeof *res);
    if (n_trials < 1 || n_trials > DIAG_MAX_TRIALS) {
        return -1;
    }
    pthread_mutex_init(&counter.lock, NULL);
    counter.runs = 0;
    counter.saturated = 0;
    counter.saturated_flags = 0u;
    for (i = 0; i < n_trials; ++i) {
        trials[i].counter = &counter;
    }
    t0_s = clock_mono_s();
    rec = malloc(sizeof *rec);
    if (rec == NULL || run_start(o, trials, n_trials, res, model, &n_model) != 0) {
        free(rec);
        pthread_mutex_destroy(&counter.lock);
        return -1;
    }
    run_rounds(o, trials, n_trials, res, model, &n_model, &calls);
    res->n_final_uses = n_model;
    memcpy(res->final_uses, model, sizeof(effect_use) * (size_t)n_model);
    for (i = 0; i < n_trials; ++i) {
        diag_eval_uses(&trials[i], model, n_model, &res->after[i], rec);
    }
    final_recentre(trials, n_trials, res, model, n_model, rec);
    res->gap_after = diag_set_gap(res->after, n_trials);
    free(rec);
    /* the runs through diag_eval_uses (fits, checks); the floors' and the
     * effective-sample runs are counted process-wide only */
    res->sims = counter.runs + (long)n_trials * 13;
    res->saturated_runs = counter.saturated;
    res->saturated_flags = counter.saturated_flags;
    for (i = 0; i < n_trials; ++i) {
        trials[i].counter = NULL;
    }
    pthread_mutex_destroy(&counter.lock);
    res->seconds = clock_mono_s() - t0_s;
    return 0;
}
