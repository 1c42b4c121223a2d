/*
 * report_vertical.c — Tables 3.1–3.8 (vertical drop tests, §3.5):
 * the measurements, beside our models' predictions where the models have
 * a counterpart, and the thesis's arithmetic recomputed.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

/* the four vertical models of Tables 3.14–3.17, in the mat-tables rows */
static const char *const vtables[4] = { "3.14", "3.15", "3.16", "3.17" };

static void measured_val(rc3_val *v, const rc3_grid *g, int r, int col)
{
    v->has_thesis = 1;
    v->thesis = g->v[r][col];
    v->thesis_decimals = g->decimals[r][col];
}

/* rows "quantity, model N" for models 1–4 against a measured column */
static void model_gap_rows(rc3_ctx *c, const rc3_grid *g, int r, int col, const char *quantity)
{
    int m;
    for (m = 0; m < 4; ++m) {
        const mt_row *mr = rc3_mt_find(c->mt, vtables[m], g->row[r], quantity);
        char q[96];
        rc3_val v;
        rc3_val_init(&v, RC3_GAP);
        measured_val(&v, g, r, col);
        snprintf(q, sizeof q, "%s, model %d", g->cols[col].head, m + 1);
        if (mr != NULL) {
            v.has_ours = 1;
            v.fixed = mr->fixed;
            v.dbl = mr->dbl;
            if (mr->has_thesis) {
                double gap = mt_pct(mr->thesis, v.thesis);
                snprintf(v.note, sizeof v.note, "thesis's model %d: %+.1f %% (Table %s)", m + 1,
                         fabs(gap) < 0.05 ? 0.0 : gap, vtables[m]);
            } else {
                snprintf(v.note, sizeof v.note, "thesis's model %d: not printed", m + 1);
            }
        } else {
            v.ours_text = "— (no run)";
        }
        rc3_row(c, g->row[r], q, &v);
    }
}

static void measurement_rows(rc3_ctx *c, const rc3_grid *g, const char *ours_text)
{
    int r;
    int k;
    for (r = 0; r < g->n_rows; ++r) {
        for (k = 0; k < g->n_cols; ++k) {
            rc3_val v;
            rc3_val_init(&v, RC3_NONE);
            measured_val(&v, g, r, k);
            v.ours_text = ours_text;
            rc3_row(c, g->row[r], g->cols[k].head, &v);
        }
    }
}

static void table_3_1_to_3_4(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    const rc3_grid *g;
    int r;

    rc3_table_begin(c, "3.1", rc3_title(c, &c->measured, "3.1", title, sizeof title),
                    "— (measurement; no model counterpart). These velocities are the initial velocities of "
                    "every vertical model run below (Tables 3.14–3.17, 3.19).");
    measurement_rows(c, &c->g[1], "— (measurement)");
    rc3_table_end(c, "");

    g = &c->g[2];
    rc3_table_begin(c, "3.2", rc3_title(c, &c->measured, "3.2", title, sizeof title),
                    "our runs of mat models 1–4 (Tables 3.14–3.17) on each trial: these measurements are the "
                    "targets the thesis fitted those models to, so the difference is the model-vs-experiment "
                    "gap, not a reproduction error. The note gives the thesis's own model's gap for comparison.");
    for (r = 0; r < g->n_rows; ++r) {
        model_gap_rows(c, g, r, C2_PEAK, "peak_force_n");
        model_gap_rows(c, g, r, C2_TIME, "time_to_peak_s");
    }
    {
        char notes[512];
        double lo;
        double hi;
        rc3_grid_abs_range(&c->g[3], C3_ACC, &lo, &hi);
        rc3_table_end(c, "");
        snprintf(notes, sizeof notes,
                 "Our peak is the largest plate force after contact; time is from first contact. The thesis does "
                 "not state the time origin of its measured times (its accelerometer detected the impact %.0f–%.0f "
                 "ms before the force plate triggered, Table 3.3). Tables 3.16 and 3.17 print no time to peak.",
                 lo, hi);
        fprintf(c->out, "\n%s\n", notes);
    }

    rc3_table_begin(c, "3.3", rc3_title(c, &c->measured, "3.3", title, sizeof title),
                    "— (measurement; no model counterpart: the lumped models have no travelling compression wave, "
                    "and the detection thresholds behind these times are not given, so no delay can be defined "
                    "for them).");
    measurement_rows(c, &c->g[3], "— (measurement)");
    rc3_table_end(c, "");

    g = &c->g[4];
    rc3_table_begin(c, "3.4", rc3_title(c, &c->measured, "3.4", title, sizeof title),
                    "the maximum deformation (impactor's deepest travel below the undeformed surface) of our "
                    "runs of models 1–4: measured targets of Tables 3.14–3.17, so the difference is the "
                    "model-vs-experiment gap.");
    for (r = 0; r < g->n_rows; ++r) {
        model_gap_rows(c, g, r, C4_DEF, "max_deformation_m");
    }
    rc3_table_end(c, "");
}

static void table_3_5(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    char notes[512];
    const rc3_grid *g = &c->g[5];
    const rc3_grid *g4 = &c->g[4];
    double per_m[2];
    double implied_sum[2] = { 0.0, 0.0 };
    int implied_n[2] = { 0, 0 };
    int r;
    int k;
    per_m[0] = rc3_volume_per_depth(&c->k, 1);
    per_m[1] = rc3_volume_per_depth(&c->k, 2);
    rc3_table_begin(c, "3.5", rc3_title(c, &c->measured, "3.5", title, sizeof title),
                    "the thesis's volume formulas of §3.5.5 (methods 1 and 2) evaluated by us with the mat "
                    "dimensions of §3.5.5 and the depression D of Table 3.4 (no model involved).");
    for (r = 0; r < g->n_rows; ++r) {
        int r4 = rc3_grid_find(g4, g->row[r]);
        for (k = 0; k < 2; ++k) {
            rc3_val v;
            rc3_val_init(&v, RC3_ARITH);
            measured_val(&v, g, r, k);
            v.has_double = 0;
            if (r4 >= 0) {
                v.has_ours = 1;
                v.fixed = per_m[k] * g4->v[r4][C4_DEF];
                snprintf(v.note, sizeof v.note, "D implied by the printed volume: %.4f m", v.thesis / per_m[k]);
                implied_sum[k] += v.thesis / per_m[k] / g4->v[r4][C4_DEF];
                implied_n[k]++;
            } else {
                v.ours_text = "— (trial not in Table 3.4)";
            }
            rc3_row(c, g->row[r], g->cols[k].head, &v);
        }
    }
    rc3_table_end(c, "");
    snprintf(notes, sizeof notes,
             "The formulas give %.4f m^3 (method 1) and %.4f m^3 (method 2) per metre of depression. The printed "
             "volumes correspond on average to a depression of %.1f %% (method 1) and %.1f %% (method 2) of "
             "Table 3.4's: the thesis seems to have used a smaller D than Table 3.4's, which it does not print.",
             per_m[0], per_m[1], implied_n[0] ? 100.0 * implied_sum[0] / implied_n[0] : NAN,
             implied_n[1] ? 100.0 * implied_sum[1] / implied_n[1] : NAN);
    fprintf(c->out, "\n%s\n", notes);
}

static const rc3_kin *find_kin(const rc3_ctx *c, const char *trial)
{
    int i;
    for (i = 0; i < c->n_kin; ++i) {
        if (strcmp(c->kin[i].trial, trial) == 0) {
            return &c->kin[i];
        }
    }
    return NULL;
}

static void table_3_6(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    char ours_is[512];
    const rc3_grid *g = &c->g[6];
    int r;
    int k;
    snprintf(ours_is, sizeof ours_is,
             "the largest upward acceleration of the impactor in our run of %s (mat model 4, with gravity) on "
             "each trial, treated as the thesis treated its data (§3.5.1): sampled at 1 kHz and low-pass "
             "filtered at 20 Hz (2nd-order Butterworth, forwards and backwards). The note gives the unfiltered "
             "peak (impactor–mat force / impactor mass − g).", c->kin_model);
    rc3_table_begin(c, "3.6", rc3_title(c, &c->measured, "3.6", title, sizeof title), ours_is);
    for (r = 0; r < g->n_rows; ++r) {
        const rc3_kin *kin = find_kin(c, g->row[r]);
        for (k = 0; k < 2; ++k) {
            rc3_val v;
            rc3_val_init(&v, RC3_GAP);
            measured_val(&v, g, r, k);
            if (kin != NULL && isfinite(kin->peak_acc_filt_mps2[SENS_FIXED])) {
                v.has_ours = 1;
                v.fixed = kin->peak_acc_filt_mps2[SENS_FIXED];
                v.dbl = kin->peak_acc_filt_mps2[SENS_DOUBLE];
                snprintf(v.note, sizeof v.note, "unfiltered: %.1f m/s^2", kin->peak_acc_mps2[SENS_FIXED]);
            }
            rc3_row(c, g->row[r], g->cols[k].head, &v);
        }
    }
    rc3_table_end(c, "");
}

static void table_3_7(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    char ours_is[768];
    char notes[768];
    const rc3_grid *g = &c->g[7];
    double ours_sum = 0.0;
    double ours_min = INFINITY;
    double ours_max = -INFINITY;
    double off_min = INFINITY;
    double off_max = -INFINITY;
    int n_ours = 0;
    int r;
    int k;
    snprintf(ours_is, sizeof ours_is,
             "eq. 3.6, R1 = (M_i + m)(g + a), solved for m with the peaks of our run of %s (mat model 4: "
             "3.7 + 2.4 kg of mat) filtered as in Table 3.6: m = R1 / (g + a) − M_i, M_i = %.4g kg, R1 the "
             "filtered peak plate force, a the filtered peak impactor acceleration. Compared with the thesis's "
             "filtered columns, which are the same computation on the measured data; the other columns are "
             "shown as printed. The Mean row is recomputed from each printed column.",
             c->kin_model, c->k.eq36_mass_kg);
    rc3_table_begin(c, "3.7", rc3_title(c, &c->measured, "3.7", title, sizeof title), ours_is);
    for (r = 0; r < g->n_rows; ++r) {
        int is_mean = strcmp(g->row[r], "mean") == 0;
        const rc3_kin *kin = find_kin(c, g->row[r]);
        if (!is_mean) {
            double o1 = g->v[r][C7_CORR_ACC] - g->v[r][C7_FILT_ACC];
            double o2 = g->v[r][C7_CORR_VIDEO] - g->v[r][C7_FILT_VIDEO];
            off_min = fmin(off_min, fmin(o1, o2));
            off_max = fmax(off_max, fmax(o1, o2));
        }
        for (k = 0; k < g->n_cols; ++k) {
            rc3_val v;
            int filtered = (k == C7_FILT_ACC || k == C7_FILT_VIDEO);
            rc3_val_init(&v, RC3_NONE);
            measured_val(&v, g, r, k);
            v.ours_text = "— (as printed)";
            if (is_mean) {
                double sum = 0.0;
                int n = 0;
                int rr;
                for (rr = 0; rr < g->n_rows; ++rr) {
                    if (strcmp(g->row[rr], "mean") != 0) {
                        sum += g->v[rr][k];
                        n++;
                    }
                }
                v.kind = RC3_ARITH;
                v.has_ours = n > 0;
                v.has_double = 0;
                v.fixed = n > 0 ? sum / n : 0.0;
                snprintf(v.note, sizeof v.note, "mean of the %d printed rows", n);
            } else if (filtered && kin != NULL && isfinite(kin->eff_mass_kg[SENS_FIXED])) {
                v.kind = RC3_GAP;
                v.has_ours = 1;
                v.fixed = kin->eff_mass_kg[SENS_FIXED];
                v.dbl = kin->eff_mass_kg[SENS_DOUBLE];
                snprintf(v.note, sizeof v.note, "from the unfiltered peaks: %.2f kg", kin->eff_mass_unfilt_kg[SENS_FIXED]);
                if (k == C7_FILT_ACC) {
                    ours_sum += v.fixed;
                    ours_min = fmin(ours_min, v.fixed);
                    ours_max = fmax(ours_max, v.fixed);
                    n_ours++;
                }
            }
            rc3_row(c, g->row[r], g->cols[k].head, &v);
        }
    }
    rc3_table_end(c, "");
    snprintf(notes, sizeof notes,
             "Our model 4's effective mass from the filtered peaks: mean %.2f kg (%.2f to %.2f kg over %d trials); "
             "the model's mat has 6.1 kg. The thesis's filtered forces, from which its columns are computed, are "
             "not printed, so its columns cannot be recomputed from Tables 3.2 and 3.6. Its corrected columns "
             "exceed its filtered ones by %.2f to %.2f kg in every row.",
             n_ours ? ours_sum / n_ours : NAN, ours_min, ours_max, n_ours, off_min, off_max);
    fprintf(c->out, "\n%s\n", notes);
}

static void table_3_8(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    char ours_is[512];
    const rc3_grid *g = &c->g[8];
    const rc3_grid *g2 = &c->g[2];
    const rc3_grid *g6 = &c->g[6];
    char notes[768];
    double spread_max = 0.0;
    double ratio_min = INFINITY;
    double ratio_max = -INFINITY;
    int r;
    int k;
    snprintf(ours_is, sizeof ours_is,
             "eq. 3.6 evaluated by us: calculated force (M_i + m)(g + a) with M_i = %.4g kg, g = %.4g m/s^2, a = "
             "the video peak acceleration of Table 3.6 and m = %.4g / %.4g / %.4g kg (mass a / b / c), against the "
             "peak force of Table 3.2; difference in percentage points.",
             c->k.t38_impactor_kg, c->k.t38_gravity_mps2, c->k.t38_mass_kg[0], c->k.t38_mass_kg[1],
             c->k.t38_mass_kg[2]);
    rc3_table_begin(c, "3.8", rc3_title(c, &c->measured, "3.8", title, sizeof title), ours_is);
    for (r = 0; r < g->n_rows; ++r) {
        int r2 = rc3_grid_find(g2, g->row[r]);
        int r6 = rc3_grid_find(g6, g->row[r]);
        double f_lo = INFINITY;
        double f_hi = -INFINITY;
        for (k = 0; k < 3; ++k) {
            rc3_val v;
            rc3_val_init(&v, RC3_ARITH);
            measured_val(&v, g, r, k);
            v.points = 1;
            v.has_double = 0;
            if (r2 >= 0 && r6 >= 0) {
                double f_calc = (c->k.t38_impactor_kg + c->k.t38_mass_kg[k]) *
                                (c->k.t38_gravity_mps2 + g6->v[r6][C6_VIDEO]);
                double implied = f_calc / (1.0 + v.thesis / 100.0);
                v.has_ours = 1;
                v.fixed = mt_pct(f_calc, g2->v[r2][C2_PEAK]);
                snprintf(v.note, sizeof v.note, "the printed %% implies an 'actual' force of %.0f N", implied);
                f_lo = fmin(f_lo, implied);
                f_hi = fmax(f_hi, implied);
                ratio_min = fmin(ratio_min, implied / g2->v[r2][C2_PEAK]);
                ratio_max = fmax(ratio_max, implied / g2->v[r2][C2_PEAK]);
            }
            rc3_row(c, g->row[r], g->cols[k].head, &v);
        }
        if (f_hi >= f_lo) {
            spread_max = fmax(spread_max, 100.0 * (f_hi - f_lo) / f_lo);
        }
    }
    rc3_table_end(c, "");
    snprintf(notes, sizeof notes,
             "The 'actual' force the printed percentages imply differs by at most %.2f %% between the three "
             "masses of a trial, and is %.1f %% to %.1f %% of Table 3.2's peak: the thesis compared against a "
             "force it does not print (perhaps the 20 Hz filtered peak, §3.5.6). Recomputed from the printed "
             "tables, the percentages are not reproduced.",
             spread_max, 100.0 * ratio_min, 100.0 * ratio_max);
    fprintf(c->out, "\n%s\n", notes);
}

void rc3_write_vertical_measured(rc3_ctx *c)
{
    table_3_1_to_3_4(c);
    table_3_5(c);
    table_3_6(c);
    table_3_7(c);
    table_3_8(c);
}
