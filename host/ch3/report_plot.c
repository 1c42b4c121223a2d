/*
 * report_plot.c — the Chapter 3 figure: mat models 1–4 dropped as in
 * one vertical trial, plate force against time, with the measured peak
 * (Table 3.2) and the thesis's model peaks (Tables 3.14, 3.15) marked.
 * The default trial is 2151, the fastest drop, where the models fall
 * furthest below the measured peak; on 1541, the trial the models were
 * fitted to, every mark lies on the same point.
 * The measured force–time curve itself survives only in the thesis's
 * figures, so the measurement appears as its peak point.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host/model/data_src.h"
#include "host/model/mat_data.h"
#include "mat_tables.h"
#include "report.h"
#include "host/plot/svg.h"

#define N_MODELS 4
#define DECIMATE 10           /* keep every 10th step: 0.1 ms at dt = 1e-5 s */
#define PLOT_T_MAX_S 0.08
#define CURVE_CAP 4096          /* points kept per curve: 0.08 s at 0.1 ms is 801 */

typedef struct curve {
    double t_s[CURVE_CAP];
    double force_n[CURVE_CAP];
    int n;
    int cap;
    long step;
} curve;

static void trace_cb(void *ctx, double t_s, double plate_vert_n, double plate_horiz_n, double deformation_m,
                     double horiz_deformation_m)
{
    curve *cv = ctx;
    (void)plate_horiz_n;
    (void)deformation_m;
    (void)horiz_deformation_m;
    if (cv->step++ % DECIMATE == 0 && cv->n < cv->cap && t_s <= PLOT_T_MAX_S) {
        cv->t_s[cv->n] = t_s;
        cv->force_n[cv->n] = plate_vert_n;
        cv->n++;
    }
}

static int run_curve(ini_doc *models, const char *section, double v_mps, curve *cv)
{
    drop_spec spec;
    mat_model_info info;
    drop_result res;
    if (!mat_data_read_model(models, section, &spec, &info)) {
        return 0;
    }
    spec.v_down_mps = v_mps;
    spec.v_horiz_mps = 0.0;
    cv->cap = CURVE_CAP;
    cv->n = 0;
    cv->step = 0;
    drop_run_q(&spec, &res, trace_cb, cv);
    if (res.num_flags != 0u) {
        fprintf(stderr, "landing report-ch3: %s: fixed-point overflow flags 0x%x\n", section, res.num_flags);
    }
    return 1;
}

/* what the figure shows besides the model curves: the trial's measured and
 * the thesis's peaks (Tables 3.2, 3.14, 3.15) */
typedef struct drop_refs {
    double v_mps;
    double meas_t_s, meas_f_n;
    double th_t_s[2], th_f_n[2];
} drop_refs;

/* the trial's numbers and the four models' curves; 1 if all read and ran */
static int read_drop(ini_doc *models, ini_doc *tables, const char *trial, drop_refs *r, curve cv[N_MODELS])
{
    static const char *const thesis_tables[2] = { "3.14", "3.15" };
    char tsec[64];
    int ok = 1;
    int i;
    snprintf(tsec, sizeof tsec, "trial.%s", trial);
    if (!ini_has_section(tables, tsec)) {
        ini_error(tables, 0, "no [%s]: trial '%s' is not a vertical drop trial", tsec, trial);
    }
    ok &= ini_get_number(tables, tsec, "velocity_mps", 1, 0.1, 20.0, &r->v_mps);
    ok &= ini_get_number(tables, tsec, "measured.peak_force_n", 1, 0.0, 1e5, &r->meas_f_n);
    ok &= ini_get_number(tables, tsec, "measured.time_to_peak_s", 1, 0.0, 1.0, &r->meas_t_s);
    for (i = 0; i < 2; ++i) {
        char s[64];
        snprintf(s, sizeof s, "table.%s.%s", thesis_tables[i], trial);
        ok &= ini_get_number(tables, s, "peak_force_n", 1, 0.0, 1e5, &r->th_f_n[i]);
        ok &= ini_get_number(tables, s, "time_to_peak_s", 1, 0.0, 1.0, &r->th_t_s[i]);
    }
    for (i = 0; ok && i < N_MODELS; ++i) {
        char sec[32];
        snprintf(sec, sizeof sec, "model.%d", i + 1);
        ok &= run_curve(models, sec, r->v_mps, &cv[i]);
    }
    return ok;
}

/* the figure to svg_path; 0, or 2 on a write error (reported) */
static int write_drop_plot(const char *svg_path, const char *trial, drop_refs *r, const curve cv[N_MODELS])
{
    static const char *const labels[N_MODELS] = { "model 1 (ours)", "model 2 (ours, -769 N)",
                                                  "model 3 (ours)", "model 4 (ours)" };
    svg_series series[N_MODELS];
    svg_markers marks[2];
    svg_line_plot p;
    char title[160];
    int rc = 0;
    int i;
    FILE *f;
    memset(series, 0, sizeof series);
    for (i = 0; i < N_MODELS; ++i) {
        series[i].label = labels[i];
        series[i].x = cv[i].t_s;
        series[i].y = cv[i].force_n;
        series[i].n = cv[i].n;
    }
    memset(marks, 0, sizeof marks);
    marks[0].label = "measured (Table 3.2)";
    marks[0].x = &r->meas_t_s;
    marks[0].y = &r->meas_f_n;
    marks[0].n = 1;
    marks[1].label = "thesis, models 1-2";
    marks[1].x = r->th_t_s;
    marks[1].y = r->th_f_n;
    marks[1].n = 2;
    marks[1].color = "#777777";
    memset(&p, 0, sizeof p);
    snprintf(title, sizeof title, "Vertical drop, trial %s (%.2f m/s, 24 kg): plate force of mat models 1-4", trial,
             r->v_mps);
    p.title = title;
    p.x_label = "time since contact (s)";
    p.y_label = "vertical force on the plate (N)";
    p.series = series;
    p.n_series = N_MODELS;
    p.markers = marks;
    p.n_markers = 2;
    p.fix_x = 1;
    p.x_min = 0.0;
    p.x_max = PLOT_T_MAX_S;
    f = fopen(svg_path, "w");
    if (f == NULL) {
        perror(svg_path);
        return 2;
    }
    if (svg_line_plot_write(f, &p) != 0) {
        rc = 2;
    }
    if (fclose(f) != 0) {
        rc = 2;
    }
    if (rc == 2) {
        fprintf(stderr, "landing report-ch3: writing %s failed\n", svg_path);
    }
    return rc;
}

int report_ch3_plot_drop(const char *svg_path, const char *data_root, const char *trial)
{
    static curve cv[N_MODELS]; /* 130 kB: not on the stack (so not reentrant; called once per report) */
    ini_doc models;
    ini_doc tables;
    drop_refs r;
    int ok = 0;
    int rc;
    if (trial == NULL) {
        trial = REPORT_CH3_PLOT_TRIAL;
    }
    memset(cv, 0, sizeof cv);
    memset(&r, 0, sizeof r);
    data_load(&models, data_root, MT_MODELS_FILE);
    data_load(&tables, data_root, MT_TABLES_FILE);
    if (models.errors == 0 && tables.errors == 0) {
        ok = read_drop(&models, &tables, trial, &r, cv);
    }
    if (!ok || models.errors != 0 || tables.errors != 0) {
        fprintf(stderr, "landing report-ch3: %d error(s) in the data; no figure written\n",
                models.errors + tables.errors);
        rc = 1;
    } else {
        rc = write_drop_plot(svg_path, trial, &r, cv);
    }
    ini_free(&models);
    ini_free(&tables);
    return rc;
}
