/*
 * report_oblique.c — Tables 3.9–3.13 (oblique drop tests, §3.6): the
 * measurements beside our run of mat model 5 with the horizontal model
 * (§3.7.10, §3.8.1) on each trial, and the thesis's arithmetic recomputed.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

#define RC3_PI 3.14159265358979323846

static void measured_val(rc3_val *v, const rc3_grid *g, int r, int col)
{
    v->has_thesis = 1;
    v->thesis = g->v[r][col];
    v->thesis_decimals = g->decimals[r][col];
}

static const rc3_oblique *find_run(const rc3_ctx *c, const char *trial)
{
    int i;
    for (i = 0; i < c->n_oblique; ++i) {
        if (strcmp(c->oblique[i].trial, trial) == 0) {
            return &c->oblique[i];
        }
    }
    return NULL;
}

static void table_3_9(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    const rc3_grid *g = &c->g[9];
    int r;
    rc3_table_begin(c, "3.9", rc3_title(c, &c->measured, "3.9", title, sizeof title),
                    "the velocities are measurements (no model counterpart) and the initial velocities of our "
                    "model 5 runs in Tables 3.10, 3.12 and 3.18; the angle is recomputed by us as "
                    "atan(vertical / horizontal velocity).");
    for (r = 0; r < g->n_rows; ++r) {
        int k;
        for (k = 0; k < 3; ++k) {
            rc3_val v;
            rc3_val_init(&v, k == C9_ANGLE ? RC3_ARITH : RC3_NONE);
            measured_val(&v, g, r, k);
            if (k == C9_ANGLE) {
                v.has_ours = 1;
                v.has_double = 0;
                v.fixed = atan2(g->v[r][C9_V], g->v[r][C9_H]) * 180.0 / RC3_PI;
            } else {
                v.ours_text = "— (measurement)";
            }
            rc3_row(c, g->row[r], g->cols[k].head, &v);
        }
    }
    rc3_table_end(c, "");
}

static void table_3_10(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    const rc3_grid *g = &c->g[10];
    int r;
    rc3_table_begin(c, "3.10", rc3_title(c, &c->measured, "3.10", title, sizeof title),
                    "our run of mat model 5 (vertical, with gravity) and the polynomial horizontal model of "
                    "§3.8.1 (12 kg horizontal mass) on each trial with its Table 3.9 velocities; the "
                    "difference is the model-vs-experiment gap. The thesis ran these models on trial 60lb only "
                    "(§3.9; its curves are the lost Figures 3.33–3.35) and fitted the horizontal model to it.");
    for (r = 0; r < g->n_rows; ++r) {
        const rc3_oblique *o = find_run(c, g->row[r]);
        int k;
        for (k = 0; k < 4; ++k) {
            rc3_val v;
            rc3_val_init(&v, RC3_GAP);
            measured_val(&v, g, r, k);
            if (o != NULL) {
                v.has_ours = 1;
                switch (k) {
                case C10_PV: v.fixed = o->q.peak_vert_n; v.dbl = o->d.peak_vert_n; break;
                case C10_TV: v.fixed = o->q.time_to_peak_vert_s; v.dbl = o->d.time_to_peak_vert_s; break;
                case C10_PH: v.fixed = o->q.peak_horiz_n; v.dbl = o->d.peak_horiz_n; break;
                default: v.fixed = o->q.time_to_peak_horiz_s; v.dbl = o->d.time_to_peak_horiz_s; break;
                }
            } else {
                v.ours_text = "— (trial not in Table 3.9)";
            }
            rc3_row(c, g->row[r], g->cols[k].head, &v);
        }
    }
    {
        char notes[512];
        double lo;
        double hi;
        rc3_grid_abs_range(&c->g[11], C11_PROP, &lo, &hi);
        rc3_table_end(c, "");
        snprintf(notes, sizeof notes,
                 "Times: ours from first contact; the thesis does not state the origin of its times (contact "
                 "preceded the force plate trigger by %.0f–%.0f ms, Table 3.11). By the high-speed video the "
                 "impactor landed front edge first in 45max, flat in 50nb and 50b, and back edge first in 60lb "
                 "and 65b (§3.6.2); our point-mass impactor lands flat.", lo, hi);
        fprintf(c->out, "\n%s\n", notes);
    }
}

static void table_3_11(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    const rc3_grid *g = &c->g[11];
    int r;
    rc3_table_begin(c, "3.11", rc3_title(c, &c->measured, "3.11", title, sizeof title),
                    "— (measurement; no model counterpart: the lumped models have no travelling compression wave, "
                    "and the detection thresholds behind these times are not given).");
    for (r = 0; r < g->n_rows; ++r) {
        rc3_val v;
        rc3_val_init(&v, RC3_NONE);
        measured_val(&v, g, r, C11_PROP);
        v.ours_text = "— (measurement)";
        rc3_row(c, g->row[r], g->cols[C11_PROP].head, &v);
    }
    rc3_table_end(c, "");
}

static void table_3_12(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    const rc3_grid *g = &c->g[12];
    static const char *const mt_tables[2] = { "3.8", "3.9" }; /* horizontal model, model 5 */
    static const char *const keys[2] = { "thesis.horizontal_max_deformation_m",
                                         "thesis.model5_max_vertical_deformation_m" };
    static const char *const what[2] = { "max horizontal deformation (m), thesis's simulation (§3.8.2, §3.9)",
                                         "max vertical deformation (m), thesis's simulation (§3.9)" };
    int r;
    int k;
    rc3_table_begin(c, "3.12", rc3_title(c, &c->measured, "3.12", title, sizeof title),
                    "the impactor's deepest vertical travel and largest horizontal travel while in contact in "
                    "our model 5 + horizontal model runs (as Table 3.10): the gap to the measured marker "
                    "deformations. For trial 60lb the thesis quotes its own simulated deformations; those two "
                    "rows compare our run with its simulation.");
    for (r = 0; r < g->n_rows; ++r) {
        const rc3_oblique *o = find_run(c, g->row[r]);
        for (k = 0; k < 2; ++k) {
            rc3_val v;
            rc3_val_init(&v, RC3_GAP);
            measured_val(&v, g, r, k);
            if (o != NULL) {
                v.has_ours = 1;
                v.fixed = (k == C12_H) ? o->q.max_horiz_deformation_m : o->q.max_deformation_m;
                v.dbl = (k == C12_H) ? o->d.max_horiz_deformation_m : o->d.max_deformation_m;
            }
            rc3_row(c, g->row[r], g->cols[k].head, &v);
        }
    }
    for (k = 0; k < 2; ++k) {
        const mt_row *mr = rc3_mt_find(c->mt, mt_tables[k], "60lb", "max_deformation_m");
        rc3_val v;
        if (mr == NULL || !mr->has_thesis) {
            continue;
        }
        rc3_val_init(&v, RC3_MODEL);
        v.has_thesis = 1;
        v.thesis = mr->thesis;
        v.thesis_decimals = rc3_printed_decimals(&c->tables, "oblique.60lb", keys[k]);
        v.has_ours = 1;
        v.fixed = mr->fixed;
        v.dbl = mr->dbl;
        /* allow the rounding of the printed value, and at least the 3 % of the vertical tables */
        v.tol = fmax(3.0, 100.0 * 0.5 * pow(10.0, -v.thesis_decimals) / mr->thesis);
        rc3_row(c, "60lb", what[k], &v);
    }
    rc3_table_end(c, "Tolerance of the two simulation rows: the larger of 3 % and the rounding of the printed "
                     "value. The thesis's horizontal fit aimed to keep the simulated deformation within twice "
                     "the measured one and the force within 25 % of the measured force (§3.8.2).");
}

static void table_3_13(rc3_ctx *c)
{
    char title[INI_VALUE_MAX];
    char notes[256];
    const rc3_grid *g = &c->g[13];
    const rc3_grid *g12 = &c->g[12];
    double per_m = rc3_volume_per_depth(&c->k, 1);
    int r;
    rc3_table_begin(c, "3.13", rc3_title(c, &c->measured, "3.13", title, sizeof title),
                    "method 1 of §3.5.5 evaluated by us with the maximum vertical deformation of Table 3.12 as "
                    "the depression D (no model involved).");
    for (r = 0; r < g->n_rows; ++r) {
        int r12 = rc3_grid_find(g12, g->row[r]);
        rc3_val v;
        rc3_val_init(&v, RC3_ARITH);
        measured_val(&v, g, r, C13_M1);
        v.has_double = 0;
        if (r12 >= 0) {
            v.has_ours = 1;
            v.fixed = per_m * g12->v[r12][C12_V];
            snprintf(v.note, sizeof v.note, "D implied by the printed volume: %.4f m", v.thesis / per_m);
        }
        rc3_row(c, g->row[r], g->cols[C13_M1].head, &v);
    }
    rc3_table_end(c, "");
    snprintf(notes, sizeof notes,
             "Table 3.12 prints D to two decimals only (±0.005 m, ±%.4f m^3 of volume), so small mismatches "
             "here may be rounding of D rather than of the volume.", 0.005 * per_m);
    fprintf(c->out, "\n%s\n", notes);
}

void rc3_write_oblique_measured(rc3_ctx *c)
{
    table_3_9(c);
    table_3_10(c);
    table_3_11(c);
    table_3_12(c);
    table_3_13(c);
}
