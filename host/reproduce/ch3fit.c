/*
 * ch3fit.c — section 3.7.1 redone: the single spring-damper mat
 * model (model 1) fitted from scratch by simulated annealing (Corana et al.
 * 1987, the optimiser the thesis used for its mat parameters) to the
 * measured drop test 1541 — peak force and time to peak (Table 3.2) and
 * maximum deformation (Table 3.4) — and then run on all five vertical
 * trials beside the thesis's own fit (k = 84183.6 N/m, r = 5700, Table 3.14).
 *
 * Our choices, where the thesis is silent: the objective is the sum of the
 * squared relative errors (the thesis says only "the difference between ...
 * peak force, time to peak and vertical deformation" and gives no weights),
 * fitted twice: all three with equal weights, and peak force and time only
 * — the second asks whether the thesis's k and r are what a fit that
 * ignored the deformation finds; the bounds are 20 000..400 000 N/m and 0..20 000 N s/m^2
 * (both a factor of about 4 either side of the thesis's values); the start
 * is the middle of the bounds, not the thesis's answer; the fit runs in
 * double (the reference build), and the fitted values are then rerun in
 * fixed point so the table shows both.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "host/model/data_src.h"
#include "host/model/mat_data.h"
#include "host/opt/opt.h"
#include "repro.h"
#include "hal/clock.h"

static const double k_bounds[2] = { 20000.0, 400000.0 };
static const double r_bounds[2] = { 0.0, 20000.0 };
static const double fit_weights[RC3_NFITS][RC3_NQ] = { { 1.0, 1.0, 1.0 }, { 1.0, 1.0, 0.0 } };

typedef struct fit_ctx {
    drop_spec spec; /* model 1 at trial 1541's velocity */
    double measured[RC3_NQ];
    const double *weight;
} fit_ctx;

static void quantities(const drop_result *r, double q[RC3_NQ])
{
    q[0] = r->peak_vert_n;
    q[1] = r->time_to_peak_vert_s;
    q[2] = r->max_deformation_m;
}

double repro_ch3fit_objective(const double sim[RC3_NQ], const double measured[RC3_NQ], const double weight[RC3_NQ])
{
    double s = 0.0;
    int i;
    for (i = 0; i < RC3_NQ; ++i) {
        double e = (sim[i] - measured[i]) / measured[i];
        s += weight[i] * e * e;
    }
    return s;
}

static double objective(const double *x, void *vctx)
{
    const fit_ctx *c = vctx;
    drop_spec s = c->spec; /* a copy: the objective runs on several threads */
    drop_result r;
    double q[RC3_NQ];
    s.stiffness_n_per_m[0] = x[0];
    s.damping[0] = x[1];
    s.stop_after_peaks = 1; /* the objective reads the peaks only */
    drop_run_d(&s, &r, NULL, NULL);
    if (r.num_flags != 0u) {
        return NAN;
    }
    quantities(&r, q);
    return repro_ch3fit_objective(q, c->measured, c->weight);
}

static int read_measured(ini_doc *tables, const char *trial, double *v_mps, double m[RC3_NQ])
{
    char sec[48];
    snprintf(sec, sizeof sec, "trial.%s", trial);
    return ini_get_number(tables, sec, "velocity_mps", 1, 0.1, 20.0, v_mps) &&
           ini_get_number(tables, sec, "measured.peak_force_n", 1, 1.0, 1e6, &m[0]) &&
           ini_get_number(tables, sec, "measured.time_to_peak_s", 1, 1e-4, 1.0, &m[1]) &&
           ini_get_number(tables, sec, "measured.max_deformation_m", 1, 1e-4, 1.0, &m[2]);
}

static int sa_fit(const repro_state *st, fit_ctx *ctx, repro_ch3sa *a, double thesis_k, double thesis_r)
{
    double lower[2] = { k_bounds[0], r_bounds[0] };
    double upper[2] = { k_bounds[1], r_bounds[1] };
    double x0[2];
    double xt[2];
    opt_bounds b = { 2, lower, upper };
    opt_sa_options o;
    opt_result res;
    double t0 = clock_mono_s();
    opt_sa_defaults(&o);
    o.seed = 1;
    o.nt = 5; /* two parameters: 5 step adjustments per temperature (Corana's 100 only repeats itself) */
    o.max_evals = 40000;
    o.threads = st->o.threads;
    o.label = "ch3 model 1 SA";
    o.progress = OPT_PROGRESS_AUTO;
    x0[0] = 0.5 * (lower[0] + upper[0]);
    x0[1] = 0.5 * (lower[1] + upper[1]);
    if (opt_sa_minimize(objective, ctx, &b, x0, &o, &res) != 0) {
        return -1;
    }
    a->k_n_per_m = res.x[0];
    a->r = res.x[1];
    a->f_fit = res.f;
    a->evaluations = res.evaluations;
    a->calls = res.calls;
    a->temperatures = res.iterations;
    a->converged = res.stop == OPT_STOP_CONVERGED;
    xt[0] = thesis_k;
    xt[1] = thesis_r;
    a->f_thesis = objective(xt, ctx);
    a->wall_s = clock_mono_s() - t0;
    return 0;
}

int repro_ch3fit_run(repro_state *st)
{
    repro_ch3fit *f = &st->ch3fit;
    ini_doc models;
    ini_doc tables;
    mat_model_info info;
    fit_ctx ctx;
    const char *trials[RC3_MAX_TRIALS];
    int n, i, j, errors;
    int rc = -1;

    memset(f, 0, sizeof *f);
    memset(&ctx, 0, sizeof ctx);
    errors = data_load(&models, st->o.data_root, "data/mat/ch3-models.ini");
    errors += data_load(&tables, st->o.data_root, "data/thesis/ch3-tables.ini");
    if (errors != 0 || !mat_data_read_model(&models, "model.1", &ctx.spec, &info) ||
        !read_measured(&tables, "1541", &ctx.spec.v_down_mps, ctx.measured)) {
        goto out;
    }
    f->thesis_k = ctx.spec.stiffness_n_per_m[0];
    f->thesis_r = ctx.spec.damping[0];
    ctx.spec.v_horiz_mps = 0.0;
    for (j = 0; j < RC3_NFITS; ++j) {
        memcpy(f->fit[j].weight, fit_weights[j], sizeof f->fit[j].weight);
        ctx.weight = fit_weights[j];
        if (sa_fit(st, &ctx, &f->fit[j], f->thesis_k, f->thesis_r) != 0) {
            goto out;
        }
    }

    n = ini_sections_with_prefix(&tables, "trial.", trials, RC3_MAX_TRIALS);
    for (i = 0; i < n && f->n_trials < RC3_MAX_TRIALS; ++i) {
        const char *name = trials[i] + strlen("trial.");
        int t = f->n_trials;
        drop_spec s = ctx.spec;
        drop_result r;
        if (!read_measured(&tables, name, &s.v_down_mps, f->measured[t])) {
            continue;
        }
        snprintf(f->trial[t], sizeof f->trial[t], "%s", name);
        if (strcmp(name, "1541") == 0) {
            f->fit_trial = t;
        }
        s.stiffness_n_per_m[0] = f->thesis_k;
        s.damping[0] = f->thesis_r;
        drop_run_d(&s, &r, NULL, NULL);
        quantities(&r, f->thesis_fit[t]);
        for (j = 0; j < RC3_NFITS; ++j) {
            s.stiffness_n_per_m[0] = f->fit[j].k_n_per_m;
            s.damping[0] = f->fit[j].r;
            drop_run_d(&s, &r, NULL, NULL);
            quantities(&r, f->fit[j].refit[t]);
            f->flags |= r.num_flags;
            drop_run_q(&s, &r, NULL, NULL);
            quantities(&r, f->fit[j].refit_fixed[t]);
            f->flags |= r.num_flags;
        }
        f->n_trials++;
    }
    f->done = 1;
    rc = 0;
out:
    ini_free(&models);
    ini_free(&tables);
    return rc;
}

void repro_write_ch3fit(FILE *md, const repro_state *st)
{
    static const char *const qname[RC3_NQ] = { "peak force (N)", "time to peak (s)", "max deformation (m)" };
    static const char *const fname[RC3_NFITS] = { "force, time and deformation", "force and time only" };
    const repro_ch3fit *f = &st->ch3fit;
    int t, q, j;
    fprintf(md, "\n### Model 1 refitted by simulated annealing (section 3.7.1, beside Table 3.14)\n\n");
    if (!f->done) {
        fprintf(md, "Not run (data error).\n");
        return;
    }
    fprintf(md,
            "The thesis fitted its single spring-damper mat (model 1) to drop test 1541 with simulated\n"
            "annealing (Corana et al. 1987). We refit it from scratch with our implementation\n"
            "(host/opt/sa.c, seed 1, start in the middle of the bounds k 20000..400000 N/m,\n"
            "r 0..20000 N s/m^2, in double) on the sum of the squared relative errors against the\n"
            "measurement of peak force and time to peak (Table 3.2) and maximum deformation\n"
            "(Table 3.4). The thesis gives no weights, so we fit twice: all three equally weighted,\n"
            "and force and time only.\n\n");
    fprintf(md, "| fit | k (N/m) | r (N s/m^2) | k vs thesis | r vs thesis | objective, ours | objective at thesis's k, r | SA evaluations | temperatures | time (s) |\n");
    fprintf(md, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    fprintf(md, "| thesis (section 3.7.1) | %.1f | %.0f | | | | | | | |\n", f->thesis_k, f->thesis_r);
    for (j = 0; j < RC3_NFITS; ++j) {
        const repro_ch3sa *a = &f->fit[j];
        fprintf(md, "| ours: %s | %.1f | %.0f | %+.1f %% | %+.1f %% | %.4g | %.4g | %ld%s | %ld | %.1f |\n", fname[j],
                a->k_n_per_m, a->r, repro_pct_diff(a->k_n_per_m, f->thesis_k), repro_pct_diff(a->r, f->thesis_r),
                a->f_fit, a->f_thesis, a->evaluations, a->converged ? "" : " (limit)", a->temperatures, a->wall_s);
    }
    fprintf(md, "\n| trial | quantity | measured | thesis's k, r (our run) | SA: all three | SA: force, time | SA all three, fixed point |\n");
    fprintf(md, "|---|---|---:|---:|---:|---:|---:|\n");
    for (t = 0; t < f->n_trials; ++t) {
        for (q = 0; q < RC3_NQ; ++q) {
            fprintf(md, "| %s | %s | %.4g | %.4g (%+.1f %%) | %.4g (%+.1f %%) | %.4g (%+.1f %%) | %.4g |\n", f->trial[t],
                    qname[q], f->measured[t][q], f->thesis_fit[t][q],
                    repro_pct_diff(f->thesis_fit[t][q], f->measured[t][q]), f->fit[0].refit[t][q],
                    repro_pct_diff(f->fit[0].refit[t][q], f->measured[t][q]), f->fit[1].refit[t][q],
                    repro_pct_diff(f->fit[1].refit[t][q], f->measured[t][q]), f->fit[0].refit_fixed[t][q]);
        }
    }
    fprintf(md, "\n(%%): against the measurement. Fit on trial 1541 only; the other trials test it.%s\n\n",
            f->flags != 0u ? " NOTE: a run of a fitted model set an arithmetic flag." : "");
    repro_ch3fit_verdict(md, f);
    fprintf(md, "\n");
}

void repro_ch3fit_verdict(FILE *out, const repro_ch3fit *f)
{
    const repro_ch3sa *all = &f->fit[0];
    const repro_ch3sa *ft = &f->fit[1];
    double dk = repro_pct_diff(ft->k_n_per_m, f->thesis_k);
    double dr = repro_pct_diff(ft->r, f->thesis_r);
    if (!f->done) {
        fprintf(out, "model 1 SA refit: not run\n");
        return;
    }
    if (fabs(dk) <= 2.0 && fabs(dr) <= 2.0) {
        fprintf(out, "The force-and-time fit recovers the thesis's k and r (%+.1f %%, %+.1f %%): its model 1 fit is what "
                     "one gets when the deformation carries no weight. ", dk, dr);
    } else {
        fprintf(out, "The force-and-time fit does not recover the thesis's k and r (%+.1f %%, %+.1f %%). ", dk, dr);
    }
    fprintf(out, "With the deformation weighted equally, SA lowers the objective from %.4g (thesis's k, r) to %.4g at "
                 "k %+.1f %%, r %+.1f %%, trading peak force (%+.1f %% on 1541) for deformation (%+.1f %%).\n",
            all->f_thesis, all->f_fit, repro_pct_diff(all->k_n_per_m, f->thesis_k), repro_pct_diff(all->r, f->thesis_r),
            repro_pct_diff(all->refit[f->fit_trial][0], f->measured[f->fit_trial][0]),
            repro_pct_diff(all->refit[f->fit_trial][2], f->measured[f->fit_trial][2]));
}
