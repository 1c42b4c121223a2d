/*
 * mat_tables.h — the model runs behind `landing mat-tables` as a library:
 * Tables 3.14–3.17 (mat models 1–4 on the five vertical drop trials),
 * model 5 with the horizontal model on oblique trial 60lb (§3.8–3.9) and
 * the F.I.G. test of §2.1.2, each row holding the fixed-point and the
 * double result beside the thesis's value and the measured one.
 *
 * Used by cmd_mat_tables.c (printing) and report.c (the Chapter 3 part
 * of `landing reproduce`).
 */
#ifndef LM_CH3_MAT_TABLES_H
#define LM_CH3_MAT_TABLES_H

#include <stdint.h>

#include "host/model/drop_run.h"
#include "host/model/ini.h"

#define MT_MODELS_FILE "data/mat/ch3-models.ini"
#define MT_TABLES_FILE "data/thesis/ch3-tables.ini"
#define MT_MAX_ROWS 256
#define MT_N_FIG 3

typedef struct mt_row {
    char table[16];         /* "3.14" ... "3.17", "3.8", "3.9", "2.1.2" */
    char trial[32];
    const char *quantity;   /* peak_force_n | time_to_peak_s | max_deformation_m */
    const char *label;      /* human wording for Markdown */
    int has_thesis;
    double thesis;
    double fixed;
    double dbl;
    int has_measured;
    double measured;
    const char *measured_src;
} mt_row;

typedef struct mt_fig {
    const char *model;      /* section name, e.g. "model.4" */
    char title[128];
    drop_result q;
    drop_result d;
} mt_fig;

typedef struct mt_set {
    mt_row rows[MT_MAX_ROWS];
    int n_rows;
    mt_fig fig[MT_N_FIG];
    double fig_limits[3];   /* deflection_m, rebound_m, peak_force_n */
    uint32_t fixed_flags;   /* OR of the fixed-point runs' sticky flags */
    int n_runs;             /* set-ups run (each in both builds) */
    const char *who;        /* prefix of messages, e.g. "landing mat-tables" */
} mt_set;

/* Run everything. Returns 1 if the data were read without errors (the
 * errors are reported file:line and counted in the docs). */
int mat_tables_compute(mt_set *set, ini_doc *models, ini_doc *tables);

/* Run spec in both number types; a fixed-point overflow is reported and
 * OR-ed into *flags (may be NULL). */
void mt_run_both(const char *who, const drop_spec *s, drop_result *q, drop_result *d, uint32_t *flags);

/* (ours - ref) / |ref| in %, 0 when ref is 0. */
double mt_pct(double ours, double ref);
/* |fixed - double| / |double| in % (0 when double is ~0). */
double mt_agreement_pct(const mt_row *r);
/* The assumptions behind a table's reproduction ("" if none). */
const char *mt_table_note(const char *table);

#endif
