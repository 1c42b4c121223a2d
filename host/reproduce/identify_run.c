/*
 * identify_run.c — runs the identification and the readings table as
 * independent jobs (id_run, identify_report.h): the fit of the four trials
 * under the chosen readings, then, with the table, every combination of the
 * readings with issue 3's estimates, the data's values and a fit of its
 * own. Each job writes only its own result (jobs.h), so the report does not
 * depend on the thread count.
 */
#include <stdlib.h>
#include <string.h>

#include "identify_report.h"
#include "host/opt/jobs.h"

typedef struct fit_job {
    const id_trial *tr;
    id_readings rd;
    id_fit_opts o;
    int alone;
    int selected;
    id_outcome estimate;
    id_outcome data;
    id_fit_result fit;
    gm_spec spec;
} fit_job;

typedef struct run_ctx {
    fit_job *jobs;
    int *map; /* selected job -> job */
} run_ctx;

static void run_job(void *vctx, int j)
{
    run_ctx *c = vctx;
    fit_job *fj = &c->jobs[c->map[j]];
    gm_spec s;
    double x[ID_NX];
    id_apply_readings(fj->tr, &fj->rd, &fj->spec);
    s = fj->spec;
    id_x_estimate(fj->tr, x);
    id_set_touchdown(&s, x);
    id_evaluate(fj->tr, &s, 0, &fj->estimate);
    s = fj->spec;
    id_x_data(fj->tr, x);
    id_set_touchdown(&s, x);
    id_evaluate(fj->tr, &s, 0, &fj->data);
    if (fj->o.evals > 0) {
        id_fit(fj->tr, &fj->spec, &fj->o, fj->alone, &fj->fit);
    } else {
        /* no fit: the data's values stand in for the identified ones */
        memset(&fj->fit, 0, sizeof fj->fit);
        id_bounds(fj->tr, &fj->spec, fj->fit.lo, fj->fit.hi);
        fj->fit.best = fj->data;
        s = fj->spec;
        id_set_touchdown(&s, x);
        id_evaluate(fj->tr, &s, 1, &fj->fit.best_double);
    }
}

int id_run(id_report *rep, const id_trial trials[ID_N_TRIALS], const int use[ID_N_TRIALS], const id_readings *rd,
           int table, int alone, long evals, long table_evals, int threads)
{
    int n_comb = table ? ID_MAX_COMB : 0;
    int n_jobs = (n_comb + 1) * ID_N_TRIALS;
    fit_job *jobs;
    run_ctx c;
    int k, t, n_sel = 0;
    memset(rep, 0, sizeof *rep);
    jobs = calloc((size_t)n_jobs, sizeof *jobs);
    c.map = calloc((size_t)n_jobs, sizeof *c.map);
    if (jobs == NULL || c.map == NULL) {
        free(jobs);
        free(c.map);
        return -1;
    }
    /* jobs 0..3: the identification under rd; then the table */
    for (k = 0; k <= n_comb; ++k) {
        id_readings r = *rd;
        if (k > 0) {
            int q = k - 1;
            r.mp = q % ID_N_MP;
            q /= ID_N_MP;
            r.contact = q % ID_N_CONTACT;
            q /= ID_N_CONTACT;
            r.flex = q % ID_N_FLEX;
            q /= ID_N_FLEX;
            r.mat = q;
        }
        for (t = 0; t < ID_N_TRIALS; ++t) {
            fit_job *fj = &jobs[k * ID_N_TRIALS + t];
            fj->tr = &trials[t];
            fj->rd = r;
            fj->o.evals = k == 0 ? evals : table_evals;
            fj->o.threads = 1;
            fj->o.seed = 12;
            fj->o.use_double = 1;
            fj->alone = k == 0 && alone;
            if (use[t]) {
                c.map[n_sel++] = k * ID_N_TRIALS + t;
            }
        }
    }
    c.jobs = jobs;
    jobs_run(n_sel, threads, run_job, &c);
    free(c.map);
    rep->jobs = jobs;
    rep->readings = *rd;
    rep->trials = trials;
    for (t = 0; t < ID_N_TRIALS; ++t) {
        rep->use[t] = use[t];
        rep->fit[t] = &jobs[t].fit;
        rep->estimate[t] = &jobs[t].estimate;
        rep->data[t] = &jobs[t].data;
        rep->spec[t] = &jobs[t].spec;
    }
    rep->evals = evals;
    rep->table_evals = table_evals;
    rep->alone = alone;
    rep->n_comb = n_comb;
    for (k = 0; k < n_comb; ++k) {
        for (t = 0; t < ID_N_TRIALS; ++t) {
            fit_job *fj = &jobs[(k + 1) * ID_N_TRIALS + t];
            rep->comb[k].readings = fj->rd;
            rep->comb[k].estimate[t] = fj->estimate;
            rep->comb[k].fit[t] = fj->fit.best;
            rep->comb[k].data[t] = fj->data;
        }
    }
    return 0;
}

void id_report_free(id_report *rep)
{
    free(rep->jobs);
    rep->jobs = NULL;
}
