/*
 * report.h — the Chapter 3 part of `landing reproduce`: every thesis
 * table of Chapter 3 (3.1–3.19) as Markdown, each under a heading
 * "### Table 3.N — <caption>", with the columns thesis | ours | difference,
 * and one SVG figure of a drop test.
 *
 * "ours" is the fixed-point (Q32.32) build of the core, the product; every
 * model value is also computed in double and the worst fixed-vs-double
 * difference is printed under each table. What "ours" is differs by table
 * and is said above each one:
 *   model     the thesis's model result beside our run of the same model
 *             (Tables 3.14–3.17, 3.19; the thesis's simulated deformations
 *             of §3.9 in Table 3.12) — counted against a tolerance;
 *   arith     a number the thesis derived from other printed numbers,
 *             recomputed by us from those numbers (impact angles, mat
 *             volumes, the fitted line of §3.8, eq. 3.6) — counted against
 *             the rounding of the printed value;
 *   gap       a measurement beside our model's prediction of it (the
 *             difference is the model-vs-experiment gap, not a reproduction
 *             error; no tolerance);
 *   none      a measurement with no model counterpart ("ours: —").
 *
 * Data: data/mat/ch3-models.ini, data/thesis/ch3-tables.ini and
 * data/thesis/ch3-measured.ini (embedded copies, or under data_root).
 */
#ifndef LM_CH3_REPORT_H
#define LM_CH3_REPORT_H

#include <stdint.h>
#include <stdio.h>

#define REPORT_CH3_MEASURED_FILE "data/thesis/ch3-measured.ini"
#define REPORT_CH3_WHERE_MAX 160

/* Counts for a one-screen summary. "Difference" is (ours − thesis)/thesis
 * in %, or ours − thesis in percentage points (pp) where the values are
 * themselves percentages (Tables 3.8, 3.19). */
typedef struct report_ch3_result {
    int tables;                 /* "### Table 3.N" headings written (19 when complete) */
    int model_rows;             /* thesis model result vs ours */
    int model_within;           /*   of which within tolerance */
    int arith_rows;             /* thesis arithmetic vs our recomputation */
    int arith_within;           /*   of which within the printed rounding */
    int gap_rows;               /* measurement vs our model's prediction */
    int none_rows;              /* measurements with no counterpart, and values shown without a comparison */
    double worst_model_pct;     /* largest |difference| of a model row in % (pp rows excluded) */
    char worst_model[REPORT_CH3_WHERE_MAX];
    double worst_sens_pp;       /* largest |difference| of a Table 3.19 row, percentage points */
    char worst_sens[REPORT_CH3_WHERE_MAX];
    double worst_gap_pct;       /* largest |model − measured| / measured */
    char worst_gap[REPORT_CH3_WHERE_MAX];
    double worst_fixed_double_pct; /* largest |fixed − double| / |double| over all model values */
    char worst_fixed_double[REPORT_CH3_WHERE_MAX];
    int drop_runs;              /* drop simulations made (each in both builds) */
    uint32_t fixed_flags;       /* OR of every fixed-point run's sticky overflow flags (0 = none) */
    int data_errors;            /* errors in the data files (reported file:line on stderr) */
} report_ch3_result;

/* Write the Chapter 3 Markdown (a "## Chapter 3" heading, then the 19
 * tables) to md. data_root: the directory holding data/, or NULL for the
 * embedded copy. Data errors are reported on stderr as file:line and
 * nothing is written to md. res may be NULL. Returns 0 on success, 1 on
 * data errors, 2 if writing md failed. */
int report_ch3_write(FILE *md, const char *data_root, report_ch3_result *res);

/* A few lines for the reproduce summary (counts and worst errors). */
void report_ch3_print_summary(FILE *out, const report_ch3_result *res);

/* The SVG figure: the vertical models 1–4 on one vertical drop trial
 * (plate force against time since contact), with the measured peak of
 * Table 3.2 and the thesis's model peaks marked. trial NULL:
 * REPORT_CH3_PLOT_TRIAL. Returns 0, 1 on data errors (reported
 * file:line), 2 on an I/O error. */
#define REPORT_CH3_PLOT_TRIAL "2151"
int report_ch3_plot_drop(const char *svg_path, const char *data_root, const char *trial);

#endif
