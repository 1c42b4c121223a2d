/*
 * screen.c — the first look at every candidate of a round (run_int.h): a
 * grid over its own parameters with everything else fixed, then a short
 * Nelder-Mead polish from the best grid point (and from a second valley,
 * if the grid shows one: a landing's response to a parameter can have two).
 */
#include "run_int.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SCREEN_MAX_POINTS 64 /* per candidate: 7 for one parameter, 4 x 4 for two */
/* the candidates polished: the best of the grid (the rest keep their best
 * grid point; refinement only ever takes the best few). 13 since the ninth
 * session's clock_offset:per_trial, one candidate more: the 12 the others
 * had (without it, drop:plate_gain@one_load_cell case 0's cell_front,
 * whose 7-point grid misses its narrow valley, fell from the polished
 * and plate_offset was named) */
#define POLISH_TOP 13

typedef struct screen_point {
    int cand;
    double x[EFFECT_MAX_PARAMS];
    double obj;
} screen_point;

/* everything a round's screen needs, in one allocation */
typedef struct screen_work {
    fit_ctx ctx[DIAG_MAX_CAND];          /* per candidate: its own parameters free */
    screen_point pts[DIAG_MAX_CAND * SCREEN_MAX_POINTS];
    int n_pts;
    fit_ctx pol_ctx[2 * DIAG_MAX_CAND];  /* polish starts */
    int pol_cand[2 * DIAG_MAX_CAND];
    double pol_obj[2 * DIAG_MAX_CAND];
    double pol_gap[2 * DIAG_MAX_CAND];
    int n_polish;
    const diag_options *o;
} screen_work;

static void screen_one(void *vw, int i)
{
    screen_work *w = vw;
    screen_point *p = &w->pts[i];
    p->obj = fit_objective(p->x, &w->ctx[p->cand]);
}

static void polish_one(void *vw, int i)
{
    screen_work *w = vw;
    fit_ctx *c = &w->pol_ctx[i];
    diag_options single = *w->o;
    long calls = 0;
    single.threads = 1; /* the candidates run in parallel instead */
    w->pol_obj[i] = fit_refine(c, &single, 6L + 5L * c->n_free, &calls);
    w->pol_gap[i] = isfinite(w->pol_obj[i]) ? fit_gap(c) : INFINITY;
}

/* the (effect, variant) is in the model already, or another form of it */
static int in_model(const diag_round *rd, const diag_trial *trials, const effect_def *d, int v)
{
    int present = 0;
    int i;
    for (i = 0; i < rd->n_null_uses; ++i) {
        present |= rd->null_uses[i].def == d &&
                   (rd->null_uses[i].variant == v || effect_variants_exclude(d, rd->null_uses[i].variant, v));
    }
    for (i = 0; i < trials[0].base.n_uses; ++i) {
        present |= trials[0].base.use[i].def == d &&
                   (trials[0].base.use[i].variant == v || effect_variants_exclude(d, trials[0].base.use[i].variant, v));
    }
    return present;
}

/* the candidate's grid: its parameters at the cell centres, the rest fixed */
static void add_grid(screen_work *w, diag_round *rd, diag_trial *trials, int n_trials, const effect_def *d, int v)
{
    fit_ctx *c = &w->ctx[rd->n_cand];
    effect_use uses[TM_MAX_USES];
    int np = d->n_params;
    int per = np == 1 ? w->o->screen_points : 4;
    int total = 1;
    int i;
    int k;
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
    for (i = 0; i < total && i < SCREEN_MAX_POINTS && w->n_pts < DIAG_MAX_CAND * SCREEN_MAX_POINTS; ++i) {
        screen_point *p = &w->pts[w->n_pts++];
        int rem = i;
        p->cand = rd->n_cand;
        for (k = 0; k < np; ++k) {
            int gi = rem % per;
            rem /= per;
            p->x[k] = c->lo[k] + (c->hi[k] - c->lo[k]) * ((double)gi + 0.5) / (double)per;
        }
    }
}

/* every usable (effect, variant) not in the model yet */
static void list_candidates(screen_work *w, diag_round *rd, diag_trial *trials, int n_trials)
{
    effect_base eb = trial_model_base(&trials[0].base);
    int e;
    int v;
    for (e = 0; e < effect_count; ++e) {
        const effect_def *d = effect_table[e];
        int nv = d->n_variants > 0 ? d->n_variants : 1;
        for (v = 0; v < nv && rd->n_cand < DIAG_MAX_CAND; ++v) {
            diag_candidate *cd = &rd->cand[rd->n_cand];
            if (in_model(rd, trials, d, v)) {
                continue;
            }
            memset(cd, 0, sizeof *cd);
            cd->def = d;
            cd->variant = v;
            effect_id(cd->id, sizeof cd->id, d, v);
            if (!effect_usable(d, v, &eb, &cd->why_not)) {
                snprintf(cd->verdict, sizeof cd->verdict, "not applicable: %s", cd->why_not);
            } else if (n_trials < 2 && effect_is_per_trial(d, v)) {
                /* with one trial its own value is the session's: the other variant */
                cd->why_not = "one trial: a value per trial is the session's value";
                snprintf(cd->verdict, sizeof cd->verdict, "not applicable: %s", cd->why_not);
            } else {
                add_grid(w, rd, trials, n_trials, d, v);
            }
            rd->n_cand++;
        }
    }
}

/* at least two grid steps apart along some axis */
static int grid_far(const screen_point *a, const screen_point *b, const fit_ctx *c)
{
    int k;
    for (k = 0; k < c->n_free; ++k) {
        double step = 1.0 / (double)c->grid_per;
        if (fabs(a->x[k] - b->x[k]) / (c->hi[k] - c->lo[k]) > 1.5 * step) {
            return 1;
        }
    }
    return 0;
}

/* no neighbouring grid point of the same candidate is lower */
static int grid_local_min(const screen_work *w, int k, const fit_ctx *c)
{
    int j;
    for (j = 0; j < w->n_pts; ++j) {
        int m;
        int near = 1;
        if (j == k || w->pts[j].cand != w->pts[k].cand) {
            continue;
        }
        for (m = 0; m < c->n_free; ++m) {
            double step = 1.0 / (double)c->grid_per;
            near &= fabs(w->pts[j].x[m] - w->pts[k].x[m]) / (c->hi[m] - c->lo[m]) < 1.5 * step;
        }
        if (near && isfinite(w->pts[j].obj) && w->pts[j].obj < w->pts[k].obj) {
            return 0;
        }
    }
    return 1;
}

static void add_start(screen_work *w, int cand, const screen_point *p)
{
    w->pol_ctx[w->n_polish] = w->ctx[cand];
    fit_to_uses(&w->pol_ctx[w->n_polish], p->x, w->pol_ctx[w->n_polish].uses);
    w->pol_cand[w->n_polish++] = cand;
}

/* the rank of candidate i's best grid objective among all candidates' */
static int grid_rank(const diag_round *rd, int i)
{
    int rank = 0;
    int j;
    for (j = 0; j < rd->n_cand; ++j) {
        rank += j != i && rd->cand[j].why_not == NULL && rd->cand[j].fit_value < rd->cand[i].fit_value;
    }
    return rank;
}

/* a candidate left at its best grid point: its gap there */
static void keep_grid(screen_work *w, diag_candidate *cd, int i, const screen_point *p, int k_null, double bic_null,
                      diag_round *rd)
{
    fit_ctx c = w->ctx[i];
    fit_to_uses(&c, p->x, c.uses);
    cd->screen_gap = fit_gap(&c);
    cd->gap = cd->screen_gap;
    cd->n_uses = c.n_uses;
    memcpy(cd->uses, c.uses, sizeof(effect_use) * (size_t)c.n_uses);
    cd->k_params = k_null + effect_fit_params(cd->def, cd->variant, c.n_trials);
    cd->gain = rd->null_gap - cd->gap;
    cd->dbic = fit_bic(cd->gap * cd->gap, cd->k_params, rd->neff) - bic_null;
}

/* the best grid point of each candidate (fit_value = its objective) */
static void best_points(screen_work *w, diag_round *rd, int *best_pt)
{
    int i;
    int k;
    for (i = 0; i < rd->n_cand; ++i) {
        best_pt[i] = -1;
        rd->cand[i].fit_value = INFINITY;
        for (k = 0; k < w->n_pts && rd->cand[i].why_not == NULL; ++k) {
            if (w->pts[k].cand == i && isfinite(w->pts[k].obj) && w->pts[k].obj < rd->cand[i].fit_value) {
                rd->cand[i].fit_value = w->pts[k].obj;
                best_pt[i] = k;
            }
        }
    }
}

/* a second start: the best grid point that is a local minimum of the
 * grid two steps from the best one (-1: none) */
static int second_valley(const screen_work *w, int i, int bi)
{
    double second = INFINITY;
    int si = -1;
    int k;
    for (k = 0; k < w->n_pts; ++k) {
        if (w->pts[k].cand == i && k != bi && isfinite(w->pts[k].obj) && w->pts[k].obj < second &&
            grid_far(&w->pts[bi], &w->pts[k], &w->ctx[i]) && grid_local_min(w, k, &w->ctx[i])) {
            second = w->pts[k].obj;
            si = k;
        }
    }
    return si;
}

/* the polish starts of the POLISH_TOP best candidates; the rest keep
 * their best grid point */
static void pick_starts(screen_work *w, diag_round *rd, int k_null, double bic_null)
{
    int best_pt[DIAG_MAX_CAND];
    int i;
    best_points(w, rd, best_pt);
    for (i = 0; i < rd->n_cand; ++i) {
        diag_candidate *cd = &rd->cand[i];
        int si;
        if (cd->why_not != NULL) {
            continue;
        }
        if (best_pt[i] < 0) {
            cd->screen_gap = INFINITY;
            snprintf(cd->verdict, sizeof cd->verdict, "every screened run failed");
            continue;
        }
        if (grid_rank(rd, i) >= POLISH_TOP) {
            keep_grid(w, cd, i, &w->pts[best_pt[i]], k_null, bic_null, rd);
            continue;
        }
        cd->screen_gap = INFINITY; /* set by the polish (the grid ranks by the fit objective) */
        add_start(w, i, &w->pts[best_pt[i]]);
        si = second_valley(w, i, best_pt[i]);
        if (si >= 0) {
            add_start(w, i, &w->pts[si]);
        }
    }
}

/* keep the better of a candidate's polished starts */
static int take_polished(screen_work *w, diag_round *rd, int k_null, double bic_null, diag_candidate **order)
{
    int n_order = 0;
    int k;
    for (k = 0; k < w->n_polish; ++k) {
        diag_candidate *cd = &rd->cand[w->pol_cand[k]];
        int first = (k == 0 || w->pol_cand[k - 1] != w->pol_cand[k]);
        if (!first && !(isfinite(w->pol_obj[k]) && w->pol_obj[k] < cd->fit_value)) {
            continue; /* the first start did better */
        }
        cd->fit_value = isfinite(w->pol_obj[k]) ? w->pol_obj[k] : INFINITY;
        cd->screen_gap = w->pol_gap[k];
        cd->n_uses = w->pol_ctx[k].n_uses;
        memcpy(cd->uses, w->pol_ctx[k].uses, sizeof(effect_use) * (size_t)cd->n_uses);
        cd->gap = cd->screen_gap;
        cd->k_params = k_null + effect_fit_params(cd->def, cd->variant, w->pol_ctx[k].n_trials);
        cd->gain = rd->null_gap - cd->gap;
        cd->dbic = fit_bic(cd->gap * cd->gap, cd->k_params, rd->neff) - bic_null;
        if (first) {
            order[n_order++] = cd;
        }
    }
    return n_order;
}

int screen_round(diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o, int k_null, double bic_null,
                 diag_candidate **order, long *calls)
{
    screen_work *w = calloc(1, sizeof *w);
    int n_order;
    if (w == NULL) {
        return -1;
    }
    w->o = o;
    list_candidates(w, rd, trials, n_trials);
    diag_parallel(screen_one, w, w->n_pts, o->threads);
    *calls += w->n_pts;
    pick_starts(w, rd, k_null, bic_null);
    diag_parallel(polish_one, w, w->n_polish, o->threads);
    *calls += w->n_polish;
    n_order = take_polished(w, rd, k_null, bic_null, order);
    free(w);
    return n_order;
}
