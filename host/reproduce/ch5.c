/*
 * ch5.c — Chapter 5 of the reproduction: the evaluation fits of
 * models 1–3 to the four landings (§5.3) and the internal loads of the
 * fitted landings (§5.4–5.5, Tables 5.6–5.8).
 *
 * Every fit starts from the thesis's own fitted activations (Appendix K)
 * at the trial's identified touchdown state, and minimises the evaluation score
 * of landing_eval.h with the simplex (fit.c) inside the bounds of
 * Tables 5.1/5.2 (fit_space.h). The twelve fits are independent and run
 * two at a time (jobs.h).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "host/model/data_src.h"
#include "host/opt/jobs.h"
#include "repro.h"

const char *const repro_trial_names[REPRO_N_TRIALS] = GM_TRIAL_NAMES;
const char *const repro_trial_labels[REPRO_N_TRIALS] = { "Back somersault", "Front somersault", "Handspring",
                                                          "Tsukahara" };
const char *const repro_trial_keys[REPRO_N_TRIALS] = { "back_somersault", "front_somersault", "handspring",
                                                        "tsukahara" };
const int repro_ch6_trial[REPRO_CH6_SKILLS] = { 1, 0 }; /* front, back: Tables 6.1/6.3 then 6.2/6.4 */

double repro_pct_diff(double ours, double thesis)
{
    if (!isfinite(ours) || !isfinite(thesis) || thesis == 0.0) {
        return NAN;
    }
    return 100.0 * (ours - thesis) / fabs(thesis);
}

void repro_fmt(char *buf, size_t n, double v)
{
    if (!isfinite(v)) {
        snprintf(buf, n, "-");
    } else {
        snprintf(buf, n, "%.4g", v);
    }
}

void repro_progress(const repro_state *st, const char *what, const repro_fit *f)
{
    if (!st->o.progress) {
        return;
    }
    fprintf(stderr, "  %-12s %-34s %s %.4g -> %.4g  (%ld evaluations, %.1f s)\n", what, f->label,
            repro_score_name(f->score), repro_score_of(f->score, &f->start), repro_score_of(f->score, &f->best),
            f->res.evaluations, f->wall_s);
}

typedef struct ch5_jobs {
    repro_state *st;
} ch5_jobs;

static void ch5_job(void *vctx, int job)
{
    ch5_jobs *c = vctx;
    /* model 1's runs cost 2.5x (0.2 ms step): hand them out first so the
     * two threads finish together */
    repro_fit *f = &c->st->eval[job / REPRO_N_TRIALS][job % REPRO_N_TRIALS];
    repro_fit_run(f);
    repro_progress(c->st, "evaluation", f);
}

int repro_ch5_run(repro_state *st)
{
    fit_act_bounds b;
    ch5_jobs c;
    int mi, ti;
    int errors = fit_act_bounds_load(st->o.data_root, &b);
    for (mi = 0; mi < REPRO_N_MODELS && errors == 0; ++mi) {
        for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
            repro_fit *f = &st->eval[mi][ti];
            errors += repro_fit_load(f, st->o.data_root, repro_trial_names[ti], mi + 1);
            snprintf(f->label, sizeof f->label, "%s, model %d", repro_trial_labels[ti], mi + 1);
            f->score = REPRO_SCORE_EVAL;
            f->max_evals = st->o.evals_eval;
            /* activations only, as the thesis's evaluation: the touchdown
             * quantities Figure 4.28 lost are identified once, by `landing
             * identify` (issue 12), and stored in the trial data */
            fit_space_add_activation(&f->space, &f->base, &b);
        }
    }
    if (errors != 0) {
        st->data_errors += errors;
        return -1;
    }
    c.st = st;
    jobs_run(REPRO_N_MODELS * REPRO_N_TRIALS, st->o.threads, ch5_job, &c);
    return 0;
}

/* ------------------------------------------------------------ writing --- */

static double thesis_of(const repro_fit *f, int model, int q)
{
    return f->refs.thesis[model].has[q] ? f->refs.thesis[model].v[q] : NAN;
}

static double measured_of(const repro_fit *f, int q)
{
    return f->refs.measured.has[q] ? f->refs.measured.v[q] : NAN;
}

static void write_bounds(FILE *md, const repro_state *st)
{
    static const char *const ext_rows[3] = { "extact1 (start level)", "extact2 (end level)", "extact4 (ramp time, s)" };
    static const char *const flex_rows[3] = { "flexact2 (start level)", "flexact1 (end level)", "flexact4 (ramp time, s)" };
    int side, k, j;
    for (side = 0; side < 2; ++side) {
        fprintf(md, "### Table 5.%d — %s activation bounds\n\n", side + 1, side ? "Flexor" : "Extensor");
        fprintf(md, "Thesis: 0–1 scale as printed. Ours: the same bounds on Appendix K's 0–2 scale "
                    "(docs/MODEL.md §3; levels doubled, times unchanged). `extact3`/`flexact3` (ramp start) are 0 in both. "
                    "A bound marked * was widened to contain Appendix K's own fitted value for some skill, so the "
                    "fit can start from the thesis's solution.\n\n");
        fprintf(md, "| parameter | thesis lower | thesis upper | ours lower | ours upper |\n|---|---:|---:|---:|---:|\n");
        for (k = 0; k < 3; ++k) {
            double lo = INFINITY, hi = -INFINITY, lo1 = INFINITY;
            int widened = 0;
            int ti;
            for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
                for (j = 0; j < 4; ++j) {
                    int mi;
                    for (mi = 0; mi < REPRO_N_MODELS; ++mi) {
                        const fit_param *p = &st->eval[mi][ti].space.p[6 * j + 3 * side + k];
                        if (mi == 0 && k == 2 && side == 0) {
                            if (p->lower < lo1) lo1 = p->lower;
                            continue;
                        }
                        if (p->lower < lo) lo = p->lower;
                        if (p->upper > hi) hi = p->upper;
                        widened |= p->widened;
                    }
                }
            }
            if (k == 2 && side == 0) {
                fprintf(md, "| %s | 0.06 (model 1) / 0.01 (models 2, 3) | 0.50 | %.3g (model 1) / %.3g | %.3g |\n",
                        ext_rows[k], lo1, lo, hi);
            } else {
                fprintf(md, "| %s | %.3g | %.3g | %.3g%s | %.3g%s |\n", side ? flex_rows[k] : ext_rows[k],
                        k == 2 ? lo : lo / 2.0, k == 2 ? hi : hi / 2.0, lo, widened ? "*" : "", hi, widened ? "*" : "");
            }
        }
        fprintf(md, "\n");
    }
    fprintf(md, "Touchdown (not in the thesis's fits; its trunk angle and whole-body rotation are lost with Figure 4.28): "
                "CoM ahead of the MP joint within ±%.2f m and whole-body angular momentum within ±%.0f kg m²/s of the "
                "trial's estimate (fit_space.h says why).\n\n",
            FIT_TD_COM_RANGE_M, FIT_TD_H_RANGE_KGM2PS);
}

static void write_scores(FILE *md, const repro_state *st)
{
    int ti, mi;
    fprintf(md, "### Table 5.3 — Objective function scores, models One to Three, all four skills\n\n");
    fprintf(md, "The thesis's score is eq. 5.1: RMS differences of the whole GRF and joint-angle time histories. Those "
                "measured histories survive only in the lost figures, so ours is the peak-and-timing score "
                "(host/reproduce/score.h, host/reproduce/landing_eval.h): the errors of Table 4.21's peaks and times, Table 5.4's "
                "deformations and Appendix K's end velocities, each as a percentage, plus the §5.3.3 penalties and "
                "an angle term. Both read as percentages but they are **not the same measure**: compare each column "
                "with itself across skills and models, not ours with the thesis's number by number.\n\n");
    fprintf(md, "| skill | model | thesis eq. 5.1 (%%) | ours at Appendix K's activations | ours fitted | evaluations |\n"
                "|---|---:|---:|---:|---:|---:|\n");
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        for (mi = 0; mi < REPRO_N_MODELS; ++mi) {
            const repro_fit *f = &st->eval[mi][ti];
            char a[32], b[32], c[32];
            repro_fmt(a, sizeof a, f->refs.thesis_score_pct[mi + 1]);
            repro_fmt(b, sizeof b, f->start.eval_score);
            repro_fmt(c, sizeof c, f->best.eval_score);
            fprintf(md, "| %s | %d | %s | %s | %s | %ld |\n", repro_trial_labels[ti], mi + 1, a, b, c,
                    f->res.evaluations);
        }
    }
    fprintf(md, "\nA starting score of 1000 or more means a force went beyond 115 %% of the measured peak (the thesis "
                "stopped such simulations with \"a high score\", §5.3.3).\n\n");
}

static void write_deformations(FILE *md, const repro_state *st)
{
    int ti, mi;
    fprintf(md, "### Table 5.4 — Estimated maximum landing mat deformations\n\n");
    fprintf(md, "Thesis: estimated from the MP joint's displacement (no markers on the mat). Ours: the fitted "
                "landings' maximum deformation under the foot (models 1, 2, 3).\n\n");
    fprintf(md, "| skill | direction | thesis estimate (m) | model 1 (m) | model 2 (m) | model 3 (m) | model 3 vs thesis |\n"
                "|---|---|---:|---:|---:|---:|---:|\n");
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        int dir;
        for (dir = 0; dir < 2; ++dir) {
            int q = dir ? GQ_MAX_DEF_H : GQ_MAX_DEF_V;
            double th = measured_of(&st->eval[0][ti], q);
            char t[32];
            repro_fmt(t, sizeof t, th);
            fprintf(md, "| %s | %s | %s |", repro_trial_labels[ti], dir ? "horizontal" : "vertical", t);
            for (mi = 0; mi < REPRO_N_MODELS; ++mi) {
                fprintf(md, " %.3f |", st->eval[mi][ti].best.sum.v[q]);
            }
            fprintf(md, " %+.1f %% |\n", repro_pct_diff(st->eval[2][ti].best.sum.v[q], th));
        }
    }
    fprintf(md, "\n");
}

static void write_breakdown(FILE *md, const repro_state *st)
{
    static const char *const items[SCORE_PT_N_ITEMS] = { "peak VGRF", "time of peak VGRF", "peak HGRF",
                                                         "time of peak HGRF", "vertical mat deformation",
                                                         "horizontal mat deformation", "end CoM vertical velocity",
                                                         "end CoM horizontal velocity" };
    int ti, k;
    fprintf(md, "### Table 5.5 — Model Three overall score breakdown\n\n");
    fprintf(md, "Thesis (eq. 5.1 components, from the data file):\n\n");
    fprintf(md, "| skill | overall (%%) | all joints (°) | all joints (%%) | trunk (°) | VGRF (%%) | HGRF (%%) |\n"
                "|---|---:|---:|---:|---:|---:|---:|\n");
    {
        ini_doc doc;
        if (data_load(&doc, st->o.data_root, "data/thesis/ch5-ch6-tables.ini") == 0) {
            for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
                static const char *const keys[6] = { "overall_pct", "joints_deg", "joints_pct", "trunk_deg",
                                                     "vgrf_pct", "hgrf_pct" };
                fprintf(md, "| %s |", repro_trial_labels[ti]);
                for (k = 0; k < 6; ++k) {
                    char key[96];
                    double v = NAN;
                    snprintf(key, sizeof key, "%s.%s", repro_trial_keys[ti], keys[k]);
                    ini_get_number(&doc, "table.5.5", key, 1, 0.0, 1000.0, &v);
                    fprintf(md, " %.1f |", v);
                }
                fprintf(md, "\n");
            }
        }
        ini_free(&doc);
    }
    fprintf(md, "\nOurs (model 3, fitted; the peak-and-timing items, each an error in %%, weights in host/reproduce/score.h):\n\n");
    fprintf(md, "| skill | overall |");
    for (k = 0; k < SCORE_PT_N_ITEMS; ++k) {
        fprintf(md, " %s |", items[k]);
    }
    fprintf(md, " §5.3.3 penalties | angle term |\n|---|---:|");
    for (k = 0; k < SCORE_PT_N_ITEMS + 2; ++k) {
        fprintf(md, "---:|");
    }
    fprintf(md, "\n");
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        const landing_eval *le = &st->eval[2][ti].best;
        fprintf(md, "| %s | %.1f |", repro_trial_labels[ti], le->eval_score);
        for (k = 0; k < SCORE_PT_N_ITEMS; ++k) {
            fprintf(md, " %.1f |", le->pt.error_pct[k]);
        }
        fprintf(md, " %.1f | %.1f |\n", le->eval_pen, le->angle_pen);
    }
    fprintf(md, "\n");
}

static void write_appendix_k(FILE *md, const repro_state *st)
{
    static const int qs[] = { GQ_PEAK_VGRF, GQ_TIME_PEAK_VGRF, GQ_PEAK_HGRF, GQ_TIME_PEAK_HGRF, GQ_MAX_DEF_V,
                              GQ_MAX_DEF_H, GQ_END_VY, GQ_END_VX, GQ_MIN_ANKLE, GQ_MIN_KNEE, GQ_MIN_HIP };
    int ti, mi;
    size_t k;
    fprintf(md, "### Appendix K — Each fitted landing beside the thesis's simulation and the measurement\n\n");
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        for (mi = 0; mi < REPRO_N_MODELS; ++mi) {
            const repro_fit *f = &st->eval[mi][ti];
            fprintf(md, "**%s, model %d** — fitted in %ld evaluations (%s, %.1f s). Fixed-point flags 0x%x, model flags 0x%x.\n\n",
                    repro_trial_labels[ti], mi + 1, f->res.evaluations, opt_stop_name(f->res.stop), f->wall_s,
                    f->best.info.num_flags, f->best.info.model_flags);
            fprintf(md, "| quantity | measured | thesis model %d | ours at Appendix K | ours fitted | fitted vs measured | fixed vs double |\n"
                        "|---|---:|---:|---:|---:|---:|---:|\n", mi + 1);
            for (k = 0; k < sizeof qs / sizeof qs[0]; ++k) {
                int q = qs[k];
                char a[32], b[32], c[32], d[32], e[32], g[32];
                double ours = f->best.sum.v[q];
                double dbl = f->best_double.sum.v[q];
                repro_fmt(a, sizeof a, measured_of(f, q));
                repro_fmt(b, sizeof b, thesis_of(f, mi + 1, q));
                repro_fmt(c, sizeof c, f->start.sum.v[q]);
                repro_fmt(d, sizeof d, ours);
                if (isfinite(repro_pct_diff(ours, measured_of(f, q)))) {
                    snprintf(e, sizeof e, "%+.1f %%", repro_pct_diff(ours, measured_of(f, q)));
                } else {
                    snprintf(e, sizeof e, "-");
                }
                snprintf(g, sizeof g, "%.2g", fabs(ours - dbl));
                fprintf(md, "| %s | %s | %s | %s | %s | %s | %s |\n", gm_quantity_labels[q], a, b, c, d, e, g);
            }
            fprintf(md, "\nFitted activations (0–2 scale; start → end over the ramp time) and touchdown:\n\n");
            {
                int j;
                static const char *const jn[4] = { "ankle", "knee", "hip", "shoulder" };
                fprintf(md, "| joint | extensor (Appendix K) | extensor (ours) | flexor (Appendix K) | flexor (ours) |\n|---|---|---|---|---|\n");
                for (j = 0; j < 4; ++j) {
                    const fit_param *p = &f->space.p[6 * j];
                    const double *x = &f->x[6 * j];
                    fprintf(md, "| %s | %.3f → %.3f in %.3f s | %.3f → %.3f in %.3f s | %.3f → %.3f in %.3f s | %.3f → %.3f in %.3f s |\n",
                            jn[j], p[0].x0, p[1].x0, p[2].x0, x[0], x[1], x[2], p[3].x0, p[4].x0, p[5].x0, x[3], x[4], x[5]);
                }
                fprintf(md, "\nTouchdown (the trial data's, identified by `landing identify`; not fitted here): CoM %.3f m "
                            "ahead of the MP joint, angular momentum %.1f kg m²/s, MP rate %.0f °/s. Flexor levels: "
                            "Appendix K's Flexion column × %.2f (data/gymnast/model.ini). At a bound after the fit: %s.\n\n",
                        f->base.td.com_ahead_of_mp_m, f->base.td.angular_momentum_kgm2ps, f->base.td.mp_dps,
                        f->base.flexion_scale, repro_at_bounds(f));
            }
        }
    }
}

const char *repro_at_bounds(const repro_fit *f)
{
    static char buf[512]; /* the report is written on one thread */
    size_t u = 0;
    int i;
    buf[0] = '\0';
    for (i = 0; i < f->space.n; ++i) {
        const fit_param *p = &f->space.p[i];
        double w = p->upper - p->lower;
        int lo = f->x[i] <= p->lower + 1e-3 * w, hi = f->x[i] >= p->upper - 1e-3 * w;
        if ((lo || hi) && u < sizeof buf - 48) {
            u += (size_t)snprintf(buf + u, sizeof buf - u, "%s%s (%s %.3g)", u ? ", " : "", p->name, lo ? "lower" : "upper",
                                  f->x[i]);
        }
    }
    if (u == 0) {
        snprintf(buf, sizeof buf, "none");
    }
    return buf;
}

static void write_jrf(FILE *md, const repro_state *st)
{
    static const char *const jn[3] = { "Ankle", "Knee", "Hip" };
    int ti, j;
    fprintf(md, "### Table 5.6 — Estimated peak joint reaction forces, all four vault landings (model 3)\n\n");
    fprintf(md, "| skill | joint | thesis peak JRF (N) | ours (N) | difference | peak VGRF measured (N) | ours (N) |\n"
                "|---|---|---:|---:|---:|---:|---:|\n");
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        const repro_fit *f = &st->eval[2][ti];
        for (j = 0; j < 3; ++j) {
            double th = thesis_of(f, 3, GQ_PEAK_ANKLE_JRF + j);
            double ours = f->best.sum.v[GQ_PEAK_ANKLE_JRF + j];
            char a[32], b[32];
            repro_fmt(a, sizeof a, th);
            repro_fmt(b, sizeof b, ours);
            if (j == 0) {
                fprintf(md, "| %s | %s | %s | %s | %+.1f %% | %.0f | %.0f |\n", repro_trial_labels[ti], jn[j], a, b,
                        repro_pct_diff(ours, th), measured_of(f, GQ_PEAK_VGRF), f->best.sum.v[GQ_PEAK_VGRF]);
            } else {
                fprintf(md, "|  | %s | %s | %s | %+.1f %% |  |  |\n", jn[j], a, b, repro_pct_diff(ours, th));
            }
        }
    }
    fprintf(md, "\nOur joint reaction force is the magnitude of the force the distal segment exerts on the proximal one "
                "at the joint, including the compression of the lumped muscles that cross it (model 3).\n\n");
}

static void write_bone(FILE *md, const repro_state *st)
{
    static const char *const bn[2] = { "Shank", "Thigh" };
    int ti, b;
    fprintf(md, "### Table 5.7 — Maximum bone torques, models One and Three\n\n");
    fprintf(md, "| skill | bone | thesis model 1 (N m) | ours model 1 | thesis model 3 (N m) | ours model 3 | model 3 difference |\n"
                "|---|---|---:|---:|---:|---:|---:|\n");
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        for (b = 0; b < 2; ++b) {
            const repro_fit *f1 = &st->eval[0][ti];
            const repro_fit *f3 = &st->eval[2][ti];
            int q = GQ_PEAK_SHANK_T + b;
            fprintf(md, "| %s | %s | %.0f | %.0f | %.0f | %.0f | %+.1f %% |\n", b ? "" : repro_trial_labels[ti], bn[b],
                    thesis_of(f1, 1, q), f1->best.sum.v[q], thesis_of(f3, 3, q), f3->best.sum.v[q],
                    repro_pct_diff(f3->best.sum.v[q], thesis_of(f3, 3, q)));
        }
    }
    fprintf(md, "\n### Table 5.8 — Maximum bone deformations, models One and Three\n\n");
    fprintf(md, "The thesis assumed a linear load–strain relation (Turner & Burr 1993) without printing its constant. "
                "Its Tables 5.7 and 5.8 imply one ratio for every bone, skill and model: %.5f cm per N m "
                "(least squares over the 16 pairs; largest deviation of a single pair %.1f %%). Ours applies that "
                "ratio to our torques, so this table follows Table 5.7 by construction.\n\n",
            st->bone_cm_per_nm, st->bone_ratio_spread_pct);
    fprintf(md, "| skill | bone | thesis model 1 (cm) | ours model 1 | thesis model 3 (cm) | ours model 3 | model 3 difference |\n"
                "|---|---|---:|---:|---:|---:|---:|\n");
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        for (b = 0; b < 2; ++b) {
            const repro_fit *f1 = &st->eval[0][ti];
            const repro_fit *f3 = &st->eval[2][ti];
            int q = GQ_PEAK_SHANK_T + b;
            double o1 = f1->best.sum.v[q] * st->bone_cm_per_nm;
            double o3 = f3->best.sum.v[q] * st->bone_cm_per_nm;
            double t3 = f3->refs.thesis_bone_def_cm[3][b];
            fprintf(md, "| %s | %s | %.2f | %.2f | %.2f | %.2f | %+.1f %% |\n", b ? "" : repro_trial_labels[ti], bn[b],
                    f1->refs.thesis_bone_def_cm[1][b], o1, t3, o3, repro_pct_diff(o3, t3));
        }
    }
    fprintf(md, "\n");
}

/* The thesis's torque → deformation ratio from its own Tables 5.7/5.8. */
static void bone_ratio(repro_state *st)
{
    double sxy = 0.0, sxx = 0.0;
    double worst = 0.0;
    int ti, m, b;
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        for (m = 1; m <= 3; m += 2) {
            const repro_fit *f = &st->eval[m - 1][ti];
            for (b = 0; b < 2; ++b) {
                double t = thesis_of(f, m, GQ_PEAK_SHANK_T + b);
                double d = f->refs.thesis_bone_def_cm[m][b];
                if (isfinite(t) && isfinite(d)) {
                    sxy += t * d;
                    sxx += t * t;
                }
            }
        }
    }
    st->bone_cm_per_nm = sxx > 0.0 ? sxy / sxx : NAN;
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        for (m = 1; m <= 3; m += 2) {
            const repro_fit *f = &st->eval[m - 1][ti];
            for (b = 0; b < 2; ++b) {
                double t = thesis_of(f, m, GQ_PEAK_SHANK_T + b);
                double d = f->refs.thesis_bone_def_cm[m][b];
                if (isfinite(t) && isfinite(d) && d > 0.0) {
                    double e = fabs(t * st->bone_cm_per_nm - d) / d * 100.0;
                    if (e > worst) worst = e;
                }
            }
        }
    }
    st->bone_ratio_spread_pct = worst;
}

void repro_write_ch5(FILE *md, const repro_state *st)
{
    bone_ratio((repro_state *)st);
    fprintf(md, "## Chapter 5 — Evaluation of the gymnast–mat models\n\n");
    fprintf(md, "Twelve fits (models 1–3 × four skills), %.0f s in all. Each starts from Appendix K's activations and "
                "minimises the evaluation score with Nelder–Mead (%d restarts from the best point), in the fixed-point "
                "build (the product); the fixed-vs-double column of Appendix K below is the quantisation error of "
                "the fitted landing.\n\n",
            st->eval_wall_s, REPRO_NM_ROUNDS);
    write_bounds(md, st);
    write_scores(md, st);
    write_deformations(md, st);
    write_breakdown(md, st);
    write_jrf(md, st);
    write_bone(md, st);
    write_appendix_k(md, st);
}
