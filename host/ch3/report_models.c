/*
 * report_models.c — the thesis's model tables: 3.14–3.17 (mat models
 * 1–4 on the vertical trials), 3.18 (the horizontal fit of §3.8) and 3.19
 * (the ±10 % sensitivity of §3.10), each beside our runs.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

/* tolerances of the reproduction (those of `landing mat-tables --check`,
 * with the 3 % deformation tolerance applied to every table) */
#define TOL_FORCE_PCT 1.0
#define TOL_TIME_PCT 5.0
#define TOL_DEFORMATION_PCT 3.0
#define TOL_SENS_PP 0.5

static void one_model_table(rc3_ctx *c, const char *id, int model)
{
    static const char *const quantities[3] = { "peak_force_n", "time_to_peak_s", "max_deformation_m" };
    static const char *const heads[3] = { "peak force (N)", "time to peak (s)", "maximum deformation (m)" };
    static const double tols[3] = { TOL_FORCE_PCT, TOL_TIME_PCT, TOL_DEFORMATION_PCT };
    char title[INI_VALUE_MAX];
    char ours_is[768];
    int i;
    snprintf(ours_is, sizeof ours_is,
             "our run of mat model %d ([model.%d] in data/mat/ch3-models.ini) on each trial of Table 3.1. %s "
             "Tolerances: peak force %g %%, time %g %%, deformation %g %%.",
             model, model, mt_table_note(id), TOL_FORCE_PCT, TOL_TIME_PCT, TOL_DEFORMATION_PCT);
    rc3_table_begin(c, id, rc3_title(c, &c->tables, id, title, sizeof title), ours_is);
    for (i = 0; i < c->mt->n_rows; ++i) {
        const mt_row *r = &c->mt->rows[i];
        char tsec[64];
        rc3_val v;
        int q;
        if (strcmp(r->table, id) != 0) {
            continue;
        }
        for (q = 0; q < 3 && strcmp(r->quantity, quantities[q]) != 0; ++q) {
        }
        if (q == 3) {
            continue;
        }
        snprintf(tsec, sizeof tsec, "table.%s.%s", id, r->trial);
        rc3_val_init(&v, r->has_thesis ? RC3_MODEL : RC3_NONE);
        v.has_thesis = r->has_thesis;
        v.thesis = r->thesis;
        v.thesis_decimals = rc3_printed_decimals(&c->tables, tsec, r->quantity);
        v.has_ours = 1;
        v.fixed = r->fixed;
        v.dbl = r->dbl;
        v.tol = tols[q];
        if (!r->has_thesis) {
            snprintf(v.note, sizeof v.note, "not printed by the thesis");
        }
        rc3_row(c, r->trial, heads[q], &v);
    }
    rc3_table_end(c, "");
}

void rc3_write_model_tables(rc3_ctx *c)
{
    one_model_table(c, "3.14", 1);
    one_model_table(c, "3.15", 2);
    one_model_table(c, "3.16", 3);
    one_model_table(c, "3.17", 4);
}

/* least-squares line y = a x + b through the rows of Tables 3.9/3.10,
 * leaving out `excluded` */
static int fit_line(const rc3_ctx *c, const char *excluded, double *slope, double *intercept)
{
    const rc3_grid *g9 = &c->g[9];
    const rc3_grid *g10 = &c->g[10];
    double sx = 0.0;
    double sy = 0.0;
    double sxx = 0.0;
    double sxy = 0.0;
    int n = 0;
    int r;
    for (r = 0; r < g10->n_rows; ++r) {
        int r9 = rc3_grid_find(g9, g10->row[r]);
        double x;
        double y;
        if (r9 < 0 || strcmp(g10->row[r], excluded) == 0) {
            continue;
        }
        x = g9->v[r9][C9_H];
        y = g10->v[r][C10_PH];
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        n++;
    }
    if (n < 2 || fabs(n * sxx - sx * sx) < 1e-12) {
        return 0;
    }
    *slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    *intercept = (sy - *slope * sx) / n;
    return n;
}

void rc3_write_horizontal_fit(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    char ours_is[512];
    char q[96];
    const rc3_grid *g = &c->g[18];
    const rc3_grid *g9 = &c->g[9];
    double slope = NAN;
    double intercept = NAN;
    int n_fit;
    int r;
    rc3_val v;
    snprintf(ours_is, sizeof ours_is,
             "(1) the thesis's line y = %.*f x + %.*f evaluated by us at each velocity; (2) the line itself, "
             "refitted by us by least squares to Table 3.10's peak horizontal force against Table 3.9's "
             "horizontal velocity without trial %s (§3.8); (3) our horizontal model's peak horizontal force "
             "(model 5 + §3.8.1, as Table 3.10) beside the recalculated force: a model-vs-data gap.",
             c->k.fit_slope_dec, c->k.fit_slope, c->k.fit_intercept_dec, c->k.fit_intercept, c->k.fit_excludes);
    rc3_table_begin(c, "3.18", rc3_title(c, &c->measured, "3.18", title, sizeof title), ours_is);
    for (r = 0; r < g->n_rows; ++r) {
        int r9 = rc3_grid_find(g9, g->row[r]);
        int i;
        rc3_val_init(&v, RC3_NONE);
        v.has_thesis = 1;
        v.thesis = g->v[r][C18_H];
        v.thesis_decimals = g->decimals[r][C18_H];
        v.ours_text = (r9 >= 0 && g9->v[r9][C9_H] == v.thesis) ? "— (measurement; = Table 3.9)"
                                                                : "— (measurement; DIFFERS from Table 3.9)";
        rc3_row(c, g->row[r], g->cols[C18_H].head, &v);

        rc3_val_init(&v, RC3_ARITH);
        v.has_thesis = 1;
        v.thesis = g->v[r][C18_F];
        v.thesis_decimals = g->decimals[r][C18_F];
        v.has_ours = 1;
        v.has_double = 0;
        v.fixed = c->k.fit_slope * g->v[r][C18_H] + c->k.fit_intercept;
        snprintf(q, sizeof q, "%s, from the printed line", g->cols[C18_F].head);
        rc3_row(c, g->row[r], q, &v);

        for (i = 0; i < c->n_oblique && strcmp(c->oblique[i].trial, g->row[r]) != 0; ++i) {
        }
        rc3_val_init(&v, RC3_GAP);
        v.has_thesis = 1;
        v.thesis = g->v[r][C18_F];
        v.thesis_decimals = g->decimals[r][C18_F];
        if (i < c->n_oblique) {
            v.has_ours = 1;
            v.fixed = c->oblique[i].q.peak_horiz_n;
            v.dbl = c->oblique[i].d.peak_horiz_n;
        }
        snprintf(q, sizeof q, "%s vs our horizontal model", g->cols[C18_F].head);
        rc3_row(c, g->row[r], q, &v);
    }
    n_fit = fit_line(c, c->k.fit_excludes, &slope, &intercept);
    rc3_val_init(&v, RC3_ARITH);
    v.has_thesis = 1;
    v.thesis = c->k.fit_slope;
    v.thesis_decimals = c->k.fit_slope_dec;
    v.has_ours = n_fit > 0;
    v.has_double = 0;
    v.fixed = slope;
    snprintf(v.note, sizeof v.note, "least squares over %d trials", n_fit);
    rc3_row(c, "fit", "slope (N s/m)", &v);
    v.thesis = c->k.fit_intercept;
    v.thesis_decimals = c->k.fit_intercept_dec;
    v.fixed = intercept;
    rc3_row(c, "fit", "intercept (N)", &v);
    rc3_table_end(c, "");
}

static const char *spring_position(int i, int n)
{
    if (n == 1) {
        return "single";
    }
    if (i == 0) {
        return "bottom";
    }
    return (i == n - 1) ? "top" : "middle";
}

/* the one-at-a-time table: every spring's stiffness and damping ±10 % */
static void sens_detail(rc3_ctx *c)
{
    int m;
    fprintf(c->out, "\nOne parameter at a time (ours; the thesis prints one number per model and sign), %% change "
                    "of the peak plate force on trial %s:\n\n", c->sens_trial);
    fprintf(c->out, "| model | spring (from the ground) | stiffness +10 %% | stiffness −10 %% | damping +10 %% | damping −10 %% |\n");
    fprintf(c->out, "|---|---|---:|---:|---:|---:|\n");
    for (m = 0; m < RC3_N_VERT_MODELS; ++m) {
        const sens_result *s = &c->sens[m];
        int i;
        for (i = 0; i < s->n_springs; ++i) {
            char row[32];
            snprintf(row, sizeof row, "model %d", m + 1);
            fprintf(c->out, "| %d (peak %.1f N) | %d, %s (k = %.10g N/m) | %+.2f | %+.2f | %+.2f | %+.2f |\n", m + 1,
                    s->base_peak_n[SENS_FIXED], i, spring_position(i, s->n_springs), c->sens_stiffness[m][i],
                    s->stiffness[i].plus_pct[SENS_FIXED], s->stiffness[i].minus_pct[SENS_FIXED],
                    s->damping[i].plus_pct[SENS_FIXED], s->damping[i].minus_pct[SENS_FIXED]);
            rc3_note_quantisation(c, row, "stiffness +10 %", s->stiffness[i].plus_pct[SENS_FIXED],
                                  s->stiffness[i].plus_pct[SENS_DOUBLE], 1);
            rc3_note_quantisation(c, row, "stiffness -10 %", s->stiffness[i].minus_pct[SENS_FIXED],
                                  s->stiffness[i].minus_pct[SENS_DOUBLE], 1);
            rc3_note_quantisation(c, row, "damping +10 %", s->damping[i].plus_pct[SENS_FIXED],
                                  s->damping[i].plus_pct[SENS_DOUBLE], 1);
            rc3_note_quantisation(c, row, "damping -10 %", s->damping[i].minus_pct[SENS_FIXED],
                                  s->damping[i].minus_pct[SENS_DOUBLE], 1);
        }
    }
}

void rc3_write_sensitivity(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    char ours_is[768];
    char notes[1024];
    size_t len = 0;
    int m;
    snprintf(ours_is, sizeof ours_is,
             "the %% change of the peak plate force of our runs of mat models 1–5 on trial %s when the springs' "
             "stiffness and damping are changed by ±10 %%. The thesis does not say whether it changed them "
             "together or one at a time: 'all together' (every stiffness and damping of the model × 1.1 or × 0.9, "
             "one run per sign) is the reading compared (tolerance %g pp); 'largest single' (the one-at-a-time "
             "change of largest magnitude) is shown beside it, not counted. Model 5 is run as a vertical drop "
             "(with gravity).",
             c->sens_trial, TOL_SENS_PP);
    rc3_table_begin(c, "3.19", rc3_title(c, &c->tables, "3.19", title, sizeof title), ours_is);
    for (m = 0; m < RC3_N_VERT_MODELS; ++m) {
        const sens_result *s = &c->sens[m];
        char row[32];
        int sign;
        snprintf(row, sizeof row, "model %d", m + 1);
        for (sign = 0; sign < 2; ++sign) {
            rc3_val v;
            int reading;
            for (reading = 0; reading < 2; ++reading) {
                const sens_pair *p = reading == 0 ? &s->all : &s->largest;
                char q[64];
                rc3_val_init(&v, reading == 0 ? RC3_MODEL : RC3_INFO);
                v.has_thesis = 1;
                v.thesis = c->sens_thesis[m][sign];
                v.thesis_decimals = c->sens_thesis_dec[m][sign];
                v.has_ours = 1;
                v.points = 1;
                v.tol = TOL_SENS_PP;
                v.fixed = sign == 0 ? p->plus_pct[SENS_FIXED] : p->minus_pct[SENS_FIXED];
                v.dbl = sign == 0 ? p->plus_pct[SENS_DOUBLE] : p->minus_pct[SENS_DOUBLE];
                snprintf(q, sizeof q, "peak force change (%%), %s, %s", sign == 0 ? "+10 %" : "−10 %",
                         reading == 0 ? "all together" : "largest single");
                rc3_row(c, row, q, &v);
            }
        }
    }
    sens_detail(c);
    len += (size_t)snprintf(notes + len, sizeof notes - len,
                            "Physics check: a model with no gravity and no force offset has a peak force "
                            "proportional to the square root of a common factor on all its k and r (the "
                            "dimensionless groups r v / k and the ratios stay fixed), so 'all together' must "
                            "give 100 (sqrt(1.1) − 1) = %+.4f %% and 100 (sqrt(0.9) − 1) = %+.4f %%.",
                            100.0 * (sqrt(1.1) - 1.0), 100.0 * (sqrt(0.9) - 1.0));
    for (m = 0; m < RC3_N_VERT_MODELS && len < sizeof notes; ++m) {
        if (c->sens_scale_free[m]) {
            len += (size_t)snprintf(notes + len, sizeof notes - len, " Model %d: %+.4f %% / %+.4f %%.", m + 1,
                                    c->sens[m].all.plus_pct[SENS_FIXED], c->sens[m].all.minus_pct[SENS_FIXED]);
        }
    }
    rc3_table_end(c, notes);
}
