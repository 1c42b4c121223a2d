/*
 * report.c — the diagnosis as a report a biomechanist can read
 * (Markdown), SVG overlays of measured, base and extended model, and the
 * extended model spec.
 */
#include "diag.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model_spec.h"
#include "host/plot/svg.h"

static const char *const emg_label[TRIAL_N_EMG] = { "gastrocnemius", "tibialis anterior", "biceps femoris",
                                                    "vastus lateralis", "rectus femoris", "gluteus maximus" };

static void fmt_params(char *buf, size_t n, const effect_use *u)
{
    size_t used = 0;
    int k;
    buf[0] = '\0';
    for (k = 0; k < u->def->n_params && used < n; ++k) {
        snprintf(buf + used, n - used, "%s%s = %.4g", k ? ", " : "", u->def->param[k].name, u->p[k]);
        used = strlen(buf);
    }
}

/* the candidate's own use inside its fitted model */
static const effect_use *cand_use(const diag_candidate *c)
{
    int i;
    for (i = c->n_uses - 1; i >= 0; --i) {
        if (c->uses[i].def == c->def && c->uses[i].variant == c->variant) {
            return &c->uses[i];
        }
    }
    return NULL;
}

static void run_model(const diag_trial *dt, const effect_use *uses, int n, sim_record *rec)
{
    diag_gap g;
    diag_eval_uses(dt, uses, n, &g, rec);
}

typedef struct overlay_series {
    double x[TRIAL_MAX_SAMPLES];
    double y[6][TRIAL_MAX_SAMPLES];
} overlay_series;

static int write_overlay(const char *path, const diag_trial *dt, const sim_record *base, const sim_record *fin,
                         int added)
{
    const trial_data *t = dt->data;
    overlay_series *d = malloc(sizeof *d); /* one per call: reports are written from several threads */
    svg_series s[6];
    svg_band band;
    svg_line_plot p;
    char title[256];
    FILE *f;
    int n = 0;
    int k;
    int ns = 0;
    int rc;
    if (d == NULL) {
        return -1;
    }
    for (k = 0; k < dt->i0 + dt->n; ++k) {
        if (t->t_s[k] < -0.005) {
            continue;
        }
        d->x[n] = 1e3 * t->t_s[k];
        d->y[0][n] = t->valid[k] ? t->fz_n[k] : NAN;
        d->y[1][n] = diag_sim_at(dt, base, DIAG_FZ, k);
        d->y[2][n] = diag_sim_at(dt, fin, DIAG_FZ, k);
        d->y[3][n] = (t->valid[k] && dt->scale[DIAG_FY] > 0.0) ? t->fy_n[k] : NAN;
        d->y[4][n] = dt->scale[DIAG_FY] > 0.0 ? diag_sim_at(dt, base, DIAG_FY, k) : NAN;
        d->y[5][n] = dt->scale[DIAG_FY] > 0.0 ? diag_sim_at(dt, fin, DIAG_FY, k) : NAN;
        n++;
    }
    memset(s, 0, sizeof s);
    s[ns].label = "vertical, measured";
    s[ns].palette_slot = 1;
    s[ns].dash = SVG_DASH_SOLID;
    s[ns].x = d->x, s[ns].y = d->y[0], s[ns].n = n, ns++;
    s[ns].label = "vertical, base model";
    s[ns].palette_slot = 1;
    s[ns].dash = SVG_DASH_DOTTED;
    s[ns].x = d->x, s[ns].y = d->y[1], s[ns].n = n, ns++;
    if (added) {
        s[ns].label = "vertical, extended model";
        s[ns].palette_slot = 2;
        s[ns].dash = SVG_DASH_DASHED;
        s[ns].x = d->x, s[ns].y = d->y[2], s[ns].n = n, ns++;
    }
    if (dt->scale[DIAG_FY] > 0.0) {
        s[ns].label = "horizontal, measured";
        s[ns].palette_slot = 3;
        s[ns].dash = SVG_DASH_SOLID;
        s[ns].x = d->x, s[ns].y = d->y[3], s[ns].n = n, ns++;
        s[ns].label = "horizontal, base model";
        s[ns].palette_slot = 3;
        s[ns].dash = SVG_DASH_DOTTED;
        s[ns].x = d->x, s[ns].y = d->y[4], s[ns].n = n, ns++;
        if (added) {
            s[ns].label = "horizontal, extended model";
            s[ns].palette_slot = 4;
            s[ns].dash = SVG_DASH_DASHED;
            s[ns].x = d->x, s[ns].y = d->y[5], s[ns].n = n, ns++;
        }
    }
    snprintf(title, sizeof title, "%s%s: plate forces, measured vs model", t->synthetic ? "SYNTHETIC " : "", t->name);
    memset(&p, 0, sizeof p);
    p.title = title;
    p.x_label = "time after touchdown (ms)";
    p.y_label = "force (N)";
    p.series = s;
    p.n_series = ns;
    band.x0 = 0.0;
    band.x1 = 1e3 * dt->base.duration_s;
    band.label = "compared window";
    p.bands = &band;
    p.n_bands = 1;
    f = fopen(path, "w");
    if (f == NULL) {
        free(d);
        return -1;
    }
    rc = svg_line_plot_write(f, &p);
    rc = (fclose(f) == 0 && rc == 0) ? 0 : -1;
    free(d);
    return rc;
}

static int write_gap_chart(const char *path, diag_trial *trials, int n_trials, const diag_result *res)
{
    char cat_text[DIAG_MAX_TRIALS * DIAG_N_CH][96];
    const char *cats[DIAG_MAX_TRIALS * DIAG_N_CH];
    const char *groups[3] = { "base model", "extended model", "noise floor" };
    double values[DIAG_MAX_TRIALS * DIAG_N_CH * 3];
    svg_bar_chart c;
    FILE *f;
    int nc = 0;
    int i;
    int ch;
    int rc;
    for (i = 0; i < n_trials; ++i) {
        for (ch = 0; ch < DIAG_N_CH; ++ch) {
            if (trials[i].scale[ch] <= 0.0) {
                continue;
            }
            snprintf(cat_text[nc], sizeof cat_text[nc], "%.40s %s", trials[i].data->name,
                     ch == DIAG_FZ ? "Fz" : (ch == DIAG_FY ? "Fy" : "M"));
            cats[nc] = cat_text[nc];
            values[nc * 3 + 0] = res->before[i].ch[ch];
            values[nc * 3 + 1] = res->after[i].ch[ch];
            values[nc * 3 + 2] = trials[i].floor_ch[ch];
            nc++;
        }
    }
    memset(&c, 0, sizeof c);
    c.title = "gap per trial and channel (% of the measured peak)";
    c.y_label = "RMS difference (% of peak)";
    c.categories = cats;
    c.n_categories = nc;
    c.groups = groups;
    c.n_groups = 3;
    c.values = values;
    c.show_values = 1;
    f = fopen(path, "w");
    if (f == NULL) {
        return -1;
    }
    rc = svg_bar_chart_write(f, &c);
    return (fclose(f) == 0 && rc == 0) ? 0 : -1;
}

/* how each plate was zeroed: a log that starts shortly before the impact
 * has fewer quiet samples than the window, and the offset says how many
 * it averaged (the impact never enters it: hal/forceplate.h) */
static void report_zero(FILE *out, diag_trial *trials, int n_trials)
{
    int short_logs = 0;
    int i;
    for (i = 0; i < n_trials; ++i) {
        short_logs += trials[i].data->zero_used < trials[i].data->zero_window;
    }
    if (short_logs == 0) {
        fprintf(out, "Plate zero: the mean of the full %d-sample window ending %d samples before the trigger, in "
                     "every trial.\n\n",
                trials[0].data->zero_window, trials[0].data->zero_pretrigger);
        return;
    }
    fprintf(out, "Plate zero: the mean of the quiet samples before the trigger (the window adapts to the data "
                 "there is):");
    for (i = 0; i < n_trials; ++i) {
        const trial_data *d = trials[i].data;
        fprintf(out, "%s %s %d of %d samples ending %d before it", i ? ";" : "", d->name, d->zero_used, d->zero_window,
                d->zero_pretrigger);
    }
    fprintf(out, ".\n\n");
}

static void report_base(FILE *out, const diag_options *o, diag_trial *trials, int n_trials, const model_spec *spec)
{
    int i;
    int synthetic = 0;
    const trial_model *b = &trials[0].base;
    for (i = 0; i < n_trials; ++i) {
        synthetic += trials[i].data->synthetic;
    }
    fprintf(out, "# Missing-effect diagnosis\n\n");
    if (synthetic) {
        fprintf(out, "**%d of the %d trials are SYNTHETIC** (their sidecars say so): made by `landing synth` from the "
                     "model, not measured.\n\n",
                synthetic, n_trials);
    }
    fprintf(out, "Trials: ");
    for (i = 0; i < n_trials; ++i) {
        fprintf(out, "%s`%s`", i ? ", " : "", trials[i].data->log_path);
    }
    fprintf(out, ".\n\n");
    report_zero(out, trials, n_trials);
    if (b->kind == EFFECT_LANDING) {
        fprintf(out, "Base model: the gymnast-mat landing (each trial with the gymnast and activations of the skill "
                     "its sidecar names, Appendix K), actuator model %d, wobbling masses %s",
                b->gm.actuator_model, b->gm.wobble_on ? "on" : "locked");
    } else {
        fprintf(out, "Base model: a drop test on mat `%s` (%d springs, impactor %.1f kg)", spec ? spec->mat_model : "?",
                b->drop.n_springs, b->drop.impactor_mass_kg);
    }
    if (spec != NULL) {
        for (i = 0; i < spec->n_overrides; ++i) {
            fprintf(out, "; %s = %g (%s)", spec->ov_key[i], spec->ov_value[i], spec->ov_source[i]);
        }
        for (i = 0; i < spec->n_uses; ++i) {
            char id[64];
            effect_id(id, sizeof id, spec->use[i].def, spec->use[i].variant);
            fprintf(out, "; with %s", id);
        }
    }
    fprintf(out, "; each trial's own touchdown state from its sidecar. Compared: the first %.0f ms after the "
                 "kinematic touchdown, at the plate's 1 kHz.",
            1e3 * b->duration_s);
    if (o->n_knobs > 0) {
        fprintf(out, " Base knobs refitted with every candidate:");
        for (i = 0; i < o->n_knobs; ++i) {
            fprintf(out, " %s", o->knobs[i]->name);
        }
        fprintf(out, ".");
    }
    fprintf(out, "\n\nHow to read the numbers: a channel's *gap* is its RMS difference as a %% of the measured peak "
                 "(%%VGRF of eq. 5.1 for the vertical force). The *noise floor* "
                 "is what the plate noise and the stated uncertainty of the touchdown kinematics (%.2g deg, %.2g deg/s, "
                 "%.2g m/s) alone would produce: a disagreement within %.1f x the floor cannot be told from a "
                 "mis-measured touchdown. A trial's *combined* gap weights each channel by the set's floor over that "
                 "channel's own, so that every channel counts in units of what its touchdown uncertainty already "
                 "explains (a channel the touchdown moves a lot counts less); the set's floor is the RMS of the "
                 "trials' floors, and the candidates' fits, gaps and BIC are in these weighted units.\n\n",
            trials[0].data->sigma_angle_deg, trials[0].data->sigma_rate_dps, trials[0].data->sigma_velocity_mps,
            o->materiality);
}

/* EMG envelopes against the model's neural activation; a plate-only
 * recording has none, and the comparison says it is skipped. */
static void report_emg(FILE *out, diag_trial *trials, int n_trials)
{
    int n_emg;
    int i;
    int k;
    n_emg = 0;
    for (i = 0; i < n_trials; ++i) {
        n_emg += trials[i].data->samples_with_emg > 0;
    }
    if (trials[0].base.kind == EFFECT_LANDING && n_emg == 0) {
        fprintf(out, "EMG: no recording carries EMG frames (plate only): the EMG comparison is skipped.\n\n");
    } else if (trials[0].base.kind == EFFECT_LANDING) {
        fprintf(out, "EMG envelopes against the model's (neural) activation: RMS difference in %% MVC over the "
                     "window, and in brackets what the envelope's own noise explains (its relative spread before "
                     "touchdown at the level the model predicts):\n\n");
        fprintf(out, "| trial |");
        for (k = 0; k < TRIAL_N_EMG; ++k) {
            fprintf(out, " %s |", emg_label[k]);
        }
        fprintf(out, "\n|---|");
        for (k = 0; k < TRIAL_N_EMG; ++k) {
            fprintf(out, "---:|");
        }
        fprintf(out, "\n");
        for (i = 0; i < n_trials; ++i) {
            double rms[TRIAL_N_EMG], noise[TRIAL_N_EMG], lag[TRIAL_N_EMG];
            diag_emg(&trials[i], NULL, 0, rms, noise, lag);
            fprintf(out, "| %s |", trials[i].data->name);
            if (trials[i].data->samples_with_emg == 0) {
                fprintf(out, " no EMG in the recording (plate only): skipped |\n");
                continue;
            }
            for (k = 0; k < TRIAL_N_EMG; ++k) {
                if (isnan(rms[k])) {
                    fprintf(out, " - |");
                } else {
                    fprintf(out, " %.1f (%.1f) |", rms[k], noise[k]);
                }
            }
            fprintf(out, "\n");
        }
        fprintf(out, "\nWhere the EMG agrees but the forces do not, the activation timing is not the problem: what "
                     "the muscles do with it is (strength, tendon, delay of force after EMG).\n\n");
    }
}

static void report_gap_table(FILE *out, diag_trial *trials, int n_trials, const diag_result *res)
{
    int i;
    fprintf(out, "## 1. Where the base model disagrees with the trials\n\n");
    fprintf(out, "| trial | vertical force | horizontal force | moment about the MP | combined | noise floor |\n");
    fprintf(out, "|---|---:|---:|---:|---:|---:|\n");
    for (i = 0; i < n_trials; ++i) {
        const diag_gap *g = &res->before[i];
        fprintf(out, "| %s | %.2f %% (%.0f N) | ", trials[i].data->name, g->ch[0], g->rms[0]);
        if (trials[i].scale[DIAG_FY] > 0.0) {
            fprintf(out, "%.2f %% (%.0f N) | ", g->ch[1], g->rms[1]);
        } else {
            fprintf(out, "- | ");
        }
        if (trials[i].scale[DIAG_MP] > 0.0) {
            fprintf(out, "%.2f %% (%.1f N m) | ", g->ch[2], g->rms[2]);
        } else {
            fprintf(out, "- | ");
        }
        fprintf(out, "%.2f %% | %.2f %% |\n", g->combined, trials[i].floor);
    }
    fprintf(out, "\nAll trials: gap %.2f %%, noise floor %.2f %%.", res->gap_before, res->floor);
    if (res->within_noise) {
        fprintf(out, " The base model is within %.1f x the noise floor of the trials already.\n\n",
                res->gap_before / (res->floor > 0 ? res->floor : 1));
    } else {
        fprintf(out, "\n\n");
    }
}

/* the eight largest disagreements over every trial, channel and phase */
static void report_largest(FILE *out, diag_trial *trials, int n_trials, sim_record *rec)
{
    diag_shape *all = malloc(sizeof(diag_shape) * DIAG_MAX_TRIALS * DIAG_N_CH * DIAG_N_PHASES);
    int owner[DIAG_MAX_TRIALS * DIAG_N_CH * DIAG_N_PHASES];
    int n_all = 0;
    int i;
    int k;
    if (all == NULL) {
        return;
    }
    for (i = 0; i < n_trials; ++i) {
        diag_shape sh[DIAG_N_CH * DIAG_N_PHASES];
        int n;
        run_model(&trials[i], NULL, 0, rec);
        n = diag_shapes(&trials[i], rec, sh);
        for (k = 0; k < n && n_all < DIAG_MAX_TRIALS * DIAG_N_CH * DIAG_N_PHASES; ++k) {
            owner[n_all] = i;
            all[n_all++] = sh[k];
        }
    }
    fprintf(out, "The largest disagreements (channel and phase of the landing: impact = first 30 ms, loading = to the "
                 "vertical force peak, unloading = after it):\n\n");
    fprintf(out, "| trial | channel | phase (ms) | RMS | %% of peak | what it looks like |\n|---|---|---|---:|---:|---|\n");
    for (k = 0; k < 8 && k < n_all; ++k) {
        int best = k;
        int j;
        for (j = k + 1; j < n_all; ++j) {
            best = all[j].pct > all[best].pct ? j : best;
        }
        if (best != k) {
            diag_shape ts = all[k];
            int to = owner[k];
            all[k] = all[best];
            owner[k] = owner[best];
            all[best] = ts;
            owner[best] = to;
        }
        fprintf(out, "| %s | %s | %s (%.0f-%.0f) | %.0f %s | %.1f | %s |\n", trials[owner[k]].data->name,
                diag_channel_names[all[k].ch], diag_phase_names[all[k].phase], 1e3 * all[k].t0_s, 1e3 * all[k].t1_s,
                all[k].rms, diag_channel_units[all[k].ch], all[k].pct, all[k].words);
    }
    fprintf(out, "\n");
    free(all);
}

static void report_disagreement(FILE *out, diag_trial *trials, int n_trials, const diag_result *res, sim_record *rec)
{
    report_gap_table(out, trials, n_trials, res);
    report_largest(out, trials, n_trials, rec);
    report_emg(out, trials, n_trials);
}

static void candidate_params(char *params, size_t n, const diag_candidate *c)
{
    const effect_use *u = cand_use(c);
    params[0] = '\0';
    if (c->is_pair && c->n_uses >= 2) {
        char a[150], b[150];
        fmt_params(a, sizeof a, &c->uses[c->n_uses - 2]);
        fmt_params(b, sizeof b, &c->uses[c->n_uses - 1]);
        snprintf(params, n, "%s; %s", a, b);
    } else if (u != NULL) {
        fmt_params(params, n, u);
    }
}

static void report_candidates(FILE *out, const diag_round *rd)
{
    int i;
    int first = 1;
    fprintf(out, "| effect | fitted | gap left | closes | BIC change | held-out | verdict |\n");
    fprintf(out, "|---|---|---:|---:|---:|---:|---|\n");
    for (i = 0; i < rd->n_cand; ++i) {
        const diag_candidate *c = &rd->cand[i];
        char params[320];
        if (c->why_not != NULL) {
            continue; /* listed below the table */
        }
        candidate_params(params, sizeof params, c);
        fprintf(out, "| %s%s%s | %s | %.2f %% | %.2f | %+.1f | ", c->pays ? "**" : "", c->id, c->pays ? "**" : "", params,
                c->gap, c->gain, c->dbic);
        if (c->heldout_folds > 0) {
            fprintf(out, "%.2f (in-sample %.2f) | ", c->heldout_gain, c->heldout_in_gain);
        } else {
            fprintf(out, "- | ");
        }
        fprintf(out, "%s |\n", c->verdict);
    }
    for (i = 0; i < rd->n_cand; ++i) {
        if (rd->cand[i].why_not != NULL) {
            fprintf(out, "%s%s (%s)", first ? "\nNot applicable to this base: " : "; ", rd->cand[i].id,
                    rd->cand[i].why_not);
            first = 0;
        }
    }
    fprintf(out, "%s\n", first ? "" : ".\n");
}

static int cmp_refined(const void *a, const void *b)
{
    const diag_candidate *x = *(const diag_candidate *const *)a;
    const diag_candidate *y = *(const diag_candidate *const *)b;
    return (x->gap > y->gap) - (x->gap < y->gap);
}

/* the refined rivals ranked, with what in the signal sets them apart */
static void report_rivals(FILE *out, const diag_options *o, const diag_round *rd)
{
    const diag_candidate *c[DIAG_MAX_CAND];
    int n = 0;
    int i;
    for (i = 0; i < rd->n_cand; ++i) {
        if (rd->cand[i].refined && !rd->cand[i].is_pair) {
            c[n++] = &rd->cand[i];
        }
    }
    if (n == 0) {
        return;
    }
    qsort(c, (size_t)n, sizeof c[0], cmp_refined);
    fprintf(out, "The rivals side by side (each refitted with every parameter free), best first. The best is named "
                 "only when every other that pays leaves more of the gap by %.1f standard deviations of what a "
                 "touchdown within its stated uncertainty (and the plate noise) could do to the difference (gap_B^2 - "
                 "gap_A^2, in %%^2), and nothing outside the fit contradicts it. Vertical force left per phase "
                 "(impact 0-30 ms / loading / unloading), the time shift its residual still shows, its peak against "
                 "the measured:\n\n",
            o->rival_margin);
    fprintf(out, "| rank | candidate | gap left | gap^2 beyond the best (sd) | impact / loading / unloading | residual "
                 "shift | peak | outside the fit |\n|---:|---|---:|---:|---|---:|---:|---|\n");
    for (i = 0; i < n; ++i) {
        double d2 = c[i]->gap * c[i]->gap - c[0]->gap * c[0]->gap;
        char sd[32] = "";
        if (i > 0 && c[i]->rival_sd > 0.0) {
            snprintf(sd, sizeof sd, " (%.2f)", c[i]->rival_sd);
        }
        fprintf(out, "| %d | %s | %.2f %% | %.2f%s | %.1f / %.1f / %.1f %% | %+.1f ms | %+.1f %% | %s |\n", i + 1,
                c[i]->id, c[i]->gap, d2, sd, c[i]->phase_gap[0], c[i]->phase_gap[1], c[i]->phase_gap[2],
                c[i]->resid_lag_ms, c[i]->peak_err_pct,
                c[i]->contra[0] ? c[i]->contra : (c[i]->sigmas > 0.0 ? "input error outside its uncertainty" : "-"));
    }
    fprintf(out, "\n");
}

static void report_added(FILE *out, const diag_round *rd, const diag_result *res, const effect_base *eb)
{
    const diag_candidate *w = &rd->cand[rd->winner];
    int m;
    if (w->is_pair) {
        fprintf(out, "**Added together: %s.** Neither alone closed enough of the gap; fitted together they do, "
                     "and the pair closes more than its better member by the same margin.\n\n",
                w->id);
    }
    for (m = w->is_pair ? 2 : 1; m >= 1; --m) {
        const effect_use *u = &w->uses[w->n_uses - m];
        char desc[256] = "";
        effect_describe_use(desc, sizeof desc, u, eb);
        if (u->def->kinds & EFFECT_INPUT) {
            fprintf(out, "**The input looks wrong: %s** — %s%s.\n\n", u->def->title, desc,
                    w->sigmas > 0.0 ? "" : " (no uncertainty stated for it)");
        } else {
            fprintf(out, "**Added: %s** — %s.\n\n", u->def->title, desc);
        }
        fprintf(out, "- What it is: %s\n- What to look for in the data: %s.\n- Thesis: %s.\n\n", u->def->physics,
                u->def->evidence, u->def->thesis_ref);
    }
    fprintf(out, "- Evidence: it closes the gap from %.2f %% to %.2f %% (%.1f x the noise floor closed), the BIC "
                 "falls by %.1f",
            rd->null_gap, w->gap, w->gain / (res->floor > 0 ? res->floor : 1), -w->dbic);
    if (w->sigmas > 0.0) {
        fprintf(out, ", the input is off by %.1f x its stated uncertainty", w->sigmas);
    }
    if (w->heldout_folds > 0) {
        fprintf(out, ", and fitted without each trial in turn it still closes %.2f %% points of the left-out "
                     "trial's gap (%.2f in-sample)",
                w->heldout_gain, w->heldout_in_gain);
    }
    fprintf(out, ".\n\n");
    if (strstr(rd->reason, "; its form (") != NULL) {
        /* rivals.c: other forms of the same effect within the margin */
        fprintf(out, "- Its form: %s; the model takes the best fit.\n\n", strstr(rd->reason, "; its form (") + 2);
    }
}

static void report_round(FILE *out, const diag_options *o, int r, const diag_round *rd, const diag_result *res,
                         const effect_base *eb)
{
    double need = o->materiality * res->floor;
    fprintf(out, "## %d. Candidate effects, round %d\n\n", r + 2, r + 1);
    fprintf(out, "Before this round the model's gap is %.2f %% (noise floor %.2f %%): a candidate must close at least "
                 "%.2f %% points, lower the BIC (%.0f effective samples in the residuals) and, with several trials, "
                 "close held-out trials' gaps too.\n\n",
            rd->null_gap, res->floor, need, rd->neff);
    report_candidates(out, rd);
    report_rivals(out, o, rd);
    if (rd->accepted) {
        report_added(out, rd, res, eb);
    } else if (rd->n_rivals > 0) {
        fprintf(out, "**Undecided: %s.** %s%s.\n\n", rd->reason, rd->tell_apart[0] ? "What would tell them apart: " : "",
                rd->tell_apart);
    } else {
        fprintf(out, "Nothing more is added: %s.\n\n", rd->reason);
    }
}

/* what the diagnosis saw outside the plate channels */
static void report_evidence(FILE *out, const diag_result *res)
{
    const diag_evidence *ev = &res->ev;
    fprintf(out, "Outside the fitted channels: ");
    if (ev->noise_samples > 0) {
        fprintf(out, "the plate's noise before touchdown (%d samples, detrended) has a lag-1 autocorrelation of "
                     "%.2f +- %.2f (white: 0; a filter in the plate's chain raises it)",
                ev->noise_samples, ev->noise_rho1, ev->noise_rho1_se);
    } else {
        fprintf(out, "no quiet plate data before touchdown");
    }
    if (ev->emg_channels > 0) {
        fprintf(out, "; the EMG envelopes (%d channels) are %.1f +- %.1f ms late against the base model's activation "
                     "(0 unless the plate's clock, which the EMG shares, is off the kinematics')",
                ev->emg_channels, ev->emg_lag_ms, ev->emg_lag_se_ms);
    } else {
        fprintf(out, "; no EMG to time against the model");
    }
    fprintf(out, ".\n\n");
}

/* the extended model's per-trial value (effect_per_trial), trial by trial */
static void report_per_trial_values(FILE *out, const diag_trial *trials, int n_trials, const diag_result *res)
{
    const effect_use *u = NULL;
    char id[64];
    int i;
    for (i = 0; i < res->n_final_uses; ++i) {
        if (effect_is_per_trial(res->final_uses[i].def, res->final_uses[i].variant)) {
            u = &res->final_uses[i];
            break;
        }
    }
    if (u == NULL) {
        return;
    }
    effect_id(id, sizeof id, u->def, u->variant);
    fprintf(out, "%s holds its %s per trial (within %.1f of %.3f):\n\n| trial | %s |\n|---|---:|\n", id,
            u->def->param[0].name, u->def->per_trial->halfwidth, u->p[0], u->def->param[0].name);
    for (i = 0; i < n_trials; ++i) {
        if (isfinite(res->after[i].trial_value)) {
            fprintf(out, "| %s | %.3f |\n", trials[i].data->name, res->after[i].trial_value);
        } else {
            fprintf(out, "| %s | (the run failed) |\n", trials[i].data->name);
        }
    }
    fprintf(out, "\n");
}

static void report_before_after(FILE *out, diag_trial *trials, int n_trials, const diag_result *res)
{
    int i;
    int ch;
    fprintf(out, "## %d. Before and after\n\n", res->n_rounds + 2);
    fprintf(out, "| trial | channel | base model | extended model | noise floor |\n|---|---|---:|---:|---:|\n");
    for (i = 0; i < n_trials; ++i) {
        for (ch = 0; ch < DIAG_N_CH; ++ch) {
            if (trials[i].scale[ch] <= 0.0) {
                continue;
            }
            fprintf(out, "| %s | %s | %.2f %% | %.2f %% | %.2f %% |\n", trials[i].data->name, diag_channel_names[ch],
                    res->before[i].ch[ch], res->after[i].ch[ch], trials[i].floor_ch[ch]);
        }
    }
    fprintf(out, "| all | combined | %.2f %% | %.2f %% | %.2f %% |\n\n", res->gap_before, res->gap_after, res->floor);
    report_per_trial_values(out, trials, n_trials, res);
}

static void conclude_nothing(FILE *out, const diag_options *o, const diag_result *res, const effect_base *eb)
{
    const diag_round *r0 = &res->round[0];
    if (res->within_noise) {
        fprintf(out, "Nothing is missing beyond noise: the base model's gap (%.2f %%) is within %.1f x what the "
                     "plate noise and the touchdown's measurement uncertainty produce (%.2f %%).",
                res->gap_before, o->materiality, res->floor);
    } else if (res->n_undecided > 0) {
        fprintf(out, "Undecided: %s. Each would close the gap (%.2f %%) beyond the noise, but neither beats the other "
                     "by the margin. %s.",
                r0->reason, res->gap_before, res->tell_apart);
    } else {
        fprintf(out, "No effect of the library pays for itself (%s); the remaining gap of %.2f %% is something "
                     "the library does not describe.",
                r0->reason, res->gap_before);
    }
    if (res->n_rounds > 0 && r0->winner >= 0 && res->n_undecided == 0) {
        const diag_candidate *w = &r0->cand[r0->winner];
        const effect_use *u = cand_use(w);
        char desc[256] = "";
        if (u != NULL) {
            effect_describe_use(desc, sizeof desc, u, eb);
        }
        fprintf(out, " The candidate that explains most is %s (%s): it would close %.2f of the %.2f %% points, "
                     "but %s — so it does not pay for itself: %s.",
                w->def->title, desc, w->gain, r0->null_gap,
                w->gain < o->materiality * res->floor
                    ? "what it changes is smaller than what the touchdown measurement's own uncertainty could produce"
                    : "it fails another test",
                w->verdict);
    }
    fprintf(out, "\n\n");
}

static void conclude_added(FILE *out, const diag_result *res, const effect_base *eb)
{
    int i;
    fprintf(out, "Missing from the base model, or wrong in its inputs, in the order found:\n\n");
    for (i = 0; i < res->n_final_uses; ++i) {
        const effect_use *u = &res->final_uses[i];
        char desc[256];
        if (u->def->kinds & EFFECT_KNOB) {
            continue;
        }
        effect_describe_use(desc, sizeof desc, u, eb);
        fprintf(out, "- %s**%s**: %s (%s)\n", (u->def->kinds & EFFECT_INPUT) ? "the input looks wrong — " : "",
                u->def->title, desc, u->def->thesis_ref);
    }
    fprintf(out, "\n%s the gap from %.2f %% to %.2f %% (noise floor %.2f %%); after %s, %s.\n\n",
            res->n_added > 1 ? "Together they close" : "It closes", res->gap_before, res->gap_after, res->floor,
            res->n_added > 1 ? "them" : "it",
            res->stopped[0] ? res->stopped : res->round[res->n_rounds - 1].reason);
    for (i = 0; i < res->n_pruned; ++i) {
        fprintf(out, "Taken out again: %s — once the effects after it were in the model it no longer paid for "
                     "itself (it had soaked up part of their misfit).\n\n",
                res->pruned[i]);
    }
}

static void report_conclusion(FILE *out, const diag_options *o, const diag_result *res, const effect_base *eb)
{
    int i;
    fprintf(out, "## Conclusion\n\n");
    report_evidence(out, res);
    if (res->n_added == 0) {
        conclude_nothing(out, o, res, eb);
    } else {
        conclude_added(out, res, eb);
    }
    for (i = 0; i < res->n_final_uses; ++i) {
        const effect_use *u = &res->final_uses[i];
        if (u->def->kinds & EFFECT_KNOB) {
            char desc[128];
            effect_describe_use(desc, sizeof desc, u, eb);
            fprintf(out, "Base knob refitted: %s.\n", desc);
        }
    }
    if (res->saturated_runs > 0) {
        char words[200];
        diag_flag_words(res->saturated_flags, words, sizeof words);
        fprintf(out,
                "\nRefused: %ld candidate run(s) saturated (%s, flags 0x%02x) and were taken as failed fits; the "
                "candidates were fitted where the model stays in its number range.\n",
                res->saturated_runs, words, (unsigned)res->saturated_flags);
    }
    fprintf(out, "\nCost: %ld model runs in %.1f s.\n", res->sims, res->seconds);
}

static int write_extended(FILE *out, diag_trial *trials, int n_trials, const diag_result *res,
                          const model_spec *base_spec, const diag_report_files *files)
{
    model_spec ext = *base_spec;
    char header[512];
    char path[1024];
    int i;
    for (i = 0; i < res->n_final_uses && ext.n_uses < TM_MAX_USES; ++i) {
        ext.use[ext.n_uses++] = res->final_uses[i];
    }
    if (files->spec_path != NULL) {
        snprintf(path, sizeof path, "%s", files->spec_path);
    } else {
        snprintf(path, sizeof path, "%s/extended.ini", files->dir);
    }
    snprintf(header, sizeof header,
             "# The base model extended by `landing diagnose` (%d effect(s) added; gap %.2f %% -> %.2f %%).\n"
             "# Fitted to %d trial(s)%s.\n\n",
             res->n_added, res->gap_before, res->gap_after, n_trials, trials[0].data->synthetic ? ", SYNTHETIC" : "");
    if (model_spec_write(path, &ext, header) != 0) {
        fprintf(stderr, "landing diagnose: cannot write %s\n", path);
        return -1;
    }
    fprintf(out, "- `%s`: the extended model spec (`landing diagnose --base %s ...` re-runs with it)\n", path, path);
    return 0;
}

static int report_files(FILE *out, diag_trial *trials, int n_trials, const diag_result *res,
                        const model_spec *base_spec, const diag_report_files *files, sim_record *base, sim_record *fin)
{
    char path[1024];
    int rc = 0;
    int i;
    fprintf(out, "\nFiles:\n");
    for (i = 0; i < n_trials; ++i) {
        run_model(&trials[i], NULL, 0, base);
        run_model(&trials[i], res->final_uses, res->n_final_uses, fin);
        snprintf(path, sizeof path, "%s/overlay-%d-%s.svg", files->dir, i + 1, trials[i].data->name);
        if (write_overlay(path, &trials[i], base, fin, res->n_final_uses > 0) != 0) {
            fprintf(stderr, "landing diagnose: cannot write %s\n", path);
            rc = -1;
        } else {
            fprintf(out, "- `%s`: measured, base and extended model\n", path);
        }
    }
    snprintf(path, sizeof path, "%s/gaps.svg", files->dir);
    if (write_gap_chart(path, trials, n_trials, res) == 0) {
        fprintf(out, "- `%s`: gap per trial and channel, before and after\n", path);
    } else {
        rc = -1;
    }
    if (base_spec != NULL && write_extended(out, trials, n_trials, res, base_spec, files) != 0) {
        rc = -1;
    }
    return rc;
}

int diag_report(FILE *out, const diag_options *o, diag_trial *trials, int n_trials, const diag_result *res,
                const model_spec *base_spec, const diag_report_files *files)
{
    sim_record *base = malloc(sizeof *base);
    sim_record *fin = malloc(sizeof *fin);
    effect_base eb = trial_model_base(&trials[0].base);
    int r;
    int rc = 0;
    if (base == NULL || fin == NULL) {
        free(base);
        free(fin);
        return -1;
    }
    report_base(out, o, trials, n_trials, base_spec);
    report_disagreement(out, trials, n_trials, res, base);
    for (r = 0; r < res->n_rounds; ++r) {
        report_round(out, o, r, &res->round[r], res, &eb);
    }
    report_before_after(out, trials, n_trials, res);
    report_conclusion(out, o, res, &eb);
    if (files != NULL && files->dir != NULL) {
        rc = report_files(out, trials, n_trials, res, base_spec, files, base, fin);
    }
    free(base);
    free(fin);
    return rc;
}
