/*
 * report_internal.h — the pieces report_ch3*.c share: the context
 * (data, model runs, output), the grid reader for measured tables, and the
 * Markdown row writer that also keeps the counts of report_ch3_result.
 */
#ifndef LM_CH3_REPORT_INTERNAL_H
#define LM_CH3_REPORT_INTERNAL_H

#include <stdio.h>

#include "sens.h"
#include "host/model/drop_run.h"
#include "host/model/ini.h"
#include "mat_tables.h"
#include "report.h"

#define RC3_N_VERT_MODELS 5   /* models 1–5 of Table 3.19 */
#define RC3_MAX_TRIALS 8

/* ---------------------------------------------------------------- grid */

/* A measured table read from [table.<id>.<row>] sections, in file order. */
#define RC3_GRID_ROWS 8
#define RC3_GRID_COLS 6

typedef struct rc3_col {
    const char *key;     /* e.g. "peak_force_n" */
    const char *head;    /* quantity wording, e.g. "peak vertical force (N)" */
    double min;          /* accepted range */
    double max;
} rc3_col;

typedef struct rc3_grid {
    int n_rows;
    int n_cols;
    char row[RC3_GRID_ROWS][32];           /* the part after "table.<id>." */
    double v[RC3_GRID_ROWS][RC3_GRID_COLS];
    int decimals[RC3_GRID_ROWS][RC3_GRID_COLS]; /* digits printed after the point */
    const rc3_col *cols;
} rc3_grid;

/* Read every [table.<id>.*] section; each column key is required. Returns
 * 1 if read without errors (errors go to the doc, file:line). */
int rc3_grid_read(ini_doc *doc, const char *id, const rc3_col *cols, int n_cols, rc3_grid *g);
/* Row index of `row` (e.g. a trial), or -1. */
int rc3_grid_find(const rc3_grid *g, const char *row);
/* Smallest and largest |value| of column col (for notes quoting a range). */
void rc3_grid_abs_range(const rc3_grid *g, int col, double *lo, double *hi);
/* Digits after the decimal point of a key's printed value (0 if none). */
int rc3_printed_decimals(const ini_doc *doc, const char *section, const char *key);

/* column indices of the measured grids (see report_data.c for keys) */
enum { C1_V };
enum { C2_PEAK, C2_TIME };
enum { C3_ACC, C3_VIDEO };
enum { C4_DEF };
enum { C5_M1, C5_M2 };
enum { C6_ACC, C6_VIDEO };
enum { C7_FILT_ACC, C7_FILT_VIDEO, C7_CORR_ACC, C7_CORR_VIDEO, C7_UNF_ACC };
enum { C8_A, C8_B, C8_C };
enum { C9_H, C9_V, C9_ANGLE };
enum { C10_PV, C10_TV, C10_PH, C10_TH };
enum { C11_PROP };
enum { C12_H, C12_V };
enum { C13_M1 };
enum { C18_H, C18_F };

/* the constants the thesis's formulas of §3.5–3.8 use (ch3-measured.ini) */
typedef struct rc3_consts {
    double impactor_length_m;    /* L_I, §3.5.5 */
    double mat_width_m;          /* W */
    double mat_length_m;         /* L_M */
    double eq36_mass_kg;         /* M_i of eq. 3.6 (Table 3.7) */
    double t38_mass_kg[3];       /* the effective masses heading Table 3.8 */
    double t38_impactor_kg;
    double t38_gravity_mps2;
    double fit_slope;            /* y = slope x + intercept, §3.8 */
    double fit_intercept;
    int fit_slope_dec;
    int fit_intercept_dec;
    char fit_excludes[32];
} rc3_consts;

/* ------------------------------------------------------------- context */

/* model 5 + the horizontal model on one oblique trial (Table 3.9 velocities) */
typedef struct rc3_oblique {
    char trial[32];
    drop_result q;
    drop_result d;
} rc3_oblique;

/* model 4 on one vertical trial, for Tables 3.6 and 3.7; [fixed, double].
 * "Filtered": resampled to 1 kHz and low-pass filtered at 20 Hz as the
 * thesis filtered its measurements (§3.5.1, lowpass.h). */
typedef struct rc3_kin {
    char trial[32];
    double peak_acc_mps2[2];      /* largest upward impactor acceleration, unfiltered */
    double peak_acc_filt_mps2[2]; /* the same, filtered */
    double peak_plate_filt_n[2];  /* largest plate force, filtered */
    double eff_mass_kg[2];        /* eq. 3.6 with the filtered peaks: R1 / (g + a) − M_i */
    double eff_mass_unfilt_kg[2]; /* eq. 3.6 with the unfiltered peaks */
} rc3_kin;

typedef struct rc3_table_stats {
    char id[8];
    int n_model_values;          /* values with a fixed and a double run */
    double worst_rel_pct;        /* worst |fixed − double| / |double| */
    double worst_pp;             /* for pp quantities: worst |fixed − double| */
    int n_pp_values;
    char worst_where[128];
} rc3_table_stats;

typedef struct rc3_ctx {
    FILE *out;                   /* the Markdown (a temporary file until the data are known good) */
    ini_doc models;
    ini_doc tables;
    ini_doc measured;
    mt_set *mt;                  /* the runs of `landing mat-tables` */
    rc3_grid g[20];              /* g[N]: measured Table 3.N (N = 1..13, 18) */
    rc3_consts k;
    sens_result sens[RC3_N_VERT_MODELS];
    double sens_thesis[RC3_N_VERT_MODELS][2];  /* Table 3.19: +10 %, −10 % */
    int sens_thesis_dec[RC3_N_VERT_MODELS][2];
    int sens_scale_free[RC3_N_VERT_MODELS];    /* no gravity, no force offset: see Table 3.19 notes */
    double sens_stiffness[RC3_N_VERT_MODELS][DROP_MAX_SPRINGS]; /* the unchanged values, for labels */
    char sens_trial[32];
    rc3_oblique oblique[RC3_MAX_TRIALS];
    int n_oblique;
    rc3_kin kin[RC3_MAX_TRIALS];
    int n_kin;
    char kin_model[16];          /* section of the model used for Tables 3.6/3.7 */
    report_ch3_result *res;
    rc3_table_stats tab;         /* the table being written */
} rc3_ctx;

/* ---------------------------------------------------------- row writer */

typedef enum rc3_kind {
    RC3_NONE,   /* no comparison (measurement; or a value of ours the thesis does not print) */
    RC3_MODEL,  /* thesis model result vs our model run: tolerance `tol` */
    RC3_ARITH,  /* thesis arithmetic vs our recomputation: printed rounding */
    RC3_GAP,    /* measurement vs our model: no tolerance */
    RC3_INFO    /* thesis vs ours shown with a difference, not counted (an alternative reading) */
} rc3_kind;

typedef struct rc3_val {
    rc3_kind kind;
    int has_thesis;
    double thesis;
    int thesis_decimals;         /* as printed */
    int has_ours;
    double fixed;                /* ours */
    double dbl;                  /* the double build; has_double = 0 for arithmetic done in double */
    int has_double;
    int points;                  /* values are % and the difference is in percentage points */
    double tol;                  /* RC3_MODEL: allowed |difference| (% or pp) */
    const char *ours_text;       /* shown instead of a number when !has_ours */
    char note[160];              /* appended to the note cell */
} rc3_val;

void rc3_val_init(rc3_val *v, rc3_kind kind);
/* the thesis value of doc[section].key with its printed decimals (required) */
int rc3_val_thesis(rc3_val *v, ini_doc *doc, const char *section, const char *key, double min, double max);

/* "### Table <id> — <title>", the "ours:" paragraph, the header row. */
void rc3_table_begin(rc3_ctx *c, const char *id, const char *title, const char *ours_is);
void rc3_row(rc3_ctx *c, const char *row, const char *quantity, const rc3_val *v);
/* Ends the Markdown table, prints the fixed-vs-double line and the notes. */
void rc3_table_end(rc3_ctx *c, const char *notes);
/* Count a model value shown outside rc3_row in the table's fixed-vs-double line. */
void rc3_note_quantisation(rc3_ctx *c, const char *row, const char *quantity, double fixed, double dbl, int points);
/* The caption of Table <id> from [table.<id>] title in doc. */
const char *rc3_title(rc3_ctx *c, ini_doc *doc, const char *id, char *buf, size_t size);

/* ------------------------------------------------------ data and runs */

/* Read the measured grids and constants, and check them against the
 * copies in ch3-tables.ini (report_data.c). Returns 1 if clean. */
int rc3_read_measured(rc3_ctx *c);
/* Model 5 on the oblique trials, model 4 kinematics on the vertical
 * trials, the Table 3.19 sensitivity (report_runs.c). Returns 1 if
 * the data needed were read without errors. */
int rc3_run_models(rc3_ctx *c);

/* Volume per metre of depression D of the thesis's deformation-volume
 * estimates (§3.5.5): method 1, V = L_I W D + 0.5 (L_M − L_I) W D;
 * method 2, V = 8/3 b c D + 2 L_I b D + L_I² D with b = (L_M − L_I)/2,
 * c = (W − L_I)/2. In m^3 per m. */
double rc3_volume_per_depth(const rc3_consts *k, int method);

/* ----------------------------------------------------- table writers */

void rc3_write_vertical_measured(rc3_ctx *c);   /* Tables 3.1–3.8 */
void rc3_write_oblique_measured(rc3_ctx *c);    /* Tables 3.9–3.13 */
void rc3_write_model_tables(rc3_ctx *c);        /* Tables 3.14–3.17 */
void rc3_write_horizontal_fit(rc3_ctx *c);      /* Table 3.18 */
void rc3_write_sensitivity(rc3_ctx *c);         /* Table 3.19 */

/* The mat-tables row for (table, trial, quantity), or NULL. */
const mt_row *rc3_mt_find(const mt_set *mt, const char *table, const char *trial, const char *quantity);

#endif
