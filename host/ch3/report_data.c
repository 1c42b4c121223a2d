/*
 * report_data.c — the measured tables of Chapter 3 (ch3-measured.ini)
 * read into grids, the constants of the thesis's formulas, and the check
 * that the copies of measured values in ch3-tables.ini (the model runs'
 * inputs and targets) agree with them.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_internal.h"
#include "host/model/numtext.h"

#define N_OF(a) ((int)(sizeof(a) / sizeof((a)[0])))

static const rc3_col t1[] = { { "velocity_mps", "vertical impact velocity (m/s)", 0.1, 20.0 } };
static const rc3_col t2[] = { { "peak_force_n", "peak vertical force (N)", 0.0, 1e5 },
                              { "time_to_peak_s", "time to peak (s)", 0.0, 1.0 } };
static const rc3_col t3[] = { { "accelerometer_ms", "impact detection, accelerometer (ms)", -100.0, 100.0 },
                              { "video_ms", "impact detection, video (ms)", -100.0, 100.0 } };
static const rc3_col t4[] = { { "max_deformation_m", "maximum vertical deformation (m)", 0.0, 1.0 } };
static const rc3_col t5[] = { { "method1_m3", "volume, method 1 (m^3)", 0.0, 1.0 },
                              { "method2_m3", "volume, method 2 (m^3)", 0.0, 1.0 } };
static const rc3_col t6[] = { { "accelerometer_mps2", "peak acceleration, accelerometer (m/s^2)", 0.0, 1e4 },
                              { "video_mps2", "peak acceleration, video (m/s^2)", 0.0, 1e4 } };
static const rc3_col t7[] = { { "filtered_acc_kg", "effective mass, filtered, accelerometer (kg)", -100.0, 100.0 },
                              { "filtered_video_kg", "effective mass, filtered, video (kg)", -100.0, 100.0 },
                              { "corrected_acc_kg", "effective mass, corrected, accelerometer (kg)", -100.0, 100.0 },
                              { "corrected_video_kg", "effective mass, corrected, video (kg)", -100.0, 100.0 },
                              { "unfiltered_acc_kg", "effective mass, unfiltered, accelerometer (kg)", -100.0, 100.0 } };
static const rc3_col t8[] = { { "mass_a_pct", "difference with mass a (%)", -100.0, 100.0 },
                              { "mass_b_pct", "difference with mass b (%)", -100.0, 100.0 },
                              { "mass_c_pct", "difference with mass c (%)", -100.0, 100.0 } };
static const rc3_col t9[] = { { "horizontal_velocity_mps", "horizontal velocity (m/s)", -20.0, 20.0 },
                              { "vertical_velocity_mps", "vertical velocity (m/s)", 0.1, 20.0 },
                              { "angle_deg", "angle at impact (deg)", 0.0, 90.0 } };
static const rc3_col t10[] = { { "peak_vertical_force_n", "peak vertical force (N)", 0.0, 1e5 },
                               { "time_to_peak_vertical_s", "time to vertical peak (s)", 0.0, 1.0 },
                               { "peak_horizontal_force_n", "peak horizontal force (N)", 0.0, 1e5 },
                               { "time_to_peak_horizontal_s", "time to horizontal peak (s)", 0.0, 1.0 } };
static const rc3_col t11[] = { { "propagation_ms", "propagation time (ms)", -100.0, 100.0 } };
static const rc3_col t12[] = { { "max_horizontal_m", "max horizontal deformation (m)", 0.0, 1.0 },
                               { "max_vertical_m", "max vertical deformation (m)", 0.0, 1.0 } };
static const rc3_col t13[] = { { "method1_m3", "volume, method 1 (m^3)", 0.0, 1.0 } };
static const rc3_col t18[] = { { "horizontal_velocity_mps", "horizontal velocity (m/s)", -20.0, 20.0 },
                               { "peak_horizontal_force_n", "recalculated peak horizontal force (N)", 0.0, 1e5 } };

typedef struct grid_spec {
    int n;            /* Table 3.n */
    const rc3_col *cols;
    int n_cols;
} grid_spec;

static const grid_spec grids[] = {
    { 1, t1, N_OF(t1) },    { 2, t2, N_OF(t2) },    { 3, t3, N_OF(t3) },    { 4, t4, N_OF(t4) },
    { 5, t5, N_OF(t5) },    { 6, t6, N_OF(t6) },    { 7, t7, N_OF(t7) },    { 8, t8, N_OF(t8) },
    { 9, t9, N_OF(t9) },    { 10, t10, N_OF(t10) }, { 11, t11, N_OF(t11) }, { 12, t12, N_OF(t12) },
    { 13, t13, N_OF(t13) }, { 18, t18, N_OF(t18) },
};

static void read_consts(rc3_ctx *c)
{
    ini_doc *m = &c->measured;
    rc3_consts *k = &c->k;
    ini_get_number(m, "table.3.5", "impactor_length_m", 1, 0.01, 10.0, &k->impactor_length_m);
    ini_get_number(m, "table.3.5", "mat_width_m", 1, 0.01, 10.0, &k->mat_width_m);
    ini_get_number(m, "table.3.5", "mat_length_m", 1, 0.01, 10.0, &k->mat_length_m);
    ini_get_number(m, "table.3.7", "impactor_mass_kg", 1, 0.1, 1000.0, &k->eq36_mass_kg);
    ini_get_number(m, "table.3.8", "mass_a_kg", 1, 0.0, 100.0, &k->t38_mass_kg[0]);
    ini_get_number(m, "table.3.8", "mass_b_kg", 1, 0.0, 100.0, &k->t38_mass_kg[1]);
    ini_get_number(m, "table.3.8", "mass_c_kg", 1, 0.0, 100.0, &k->t38_mass_kg[2]);
    ini_get_number(m, "table.3.8", "impactor_mass_kg", 1, 0.1, 1000.0, &k->t38_impactor_kg);
    ini_get_number(m, "table.3.8", "gravity_mps2", 1, 0.0, 20.0, &k->t38_gravity_mps2);
    ini_get_number(m, "table.3.18", "fit_slope_n_s_per_m", 1, -1e6, 1e6, &k->fit_slope);
    ini_get_number(m, "table.3.18", "fit_intercept_n", 1, -1e6, 1e6, &k->fit_intercept);
    k->fit_slope_dec = rc3_printed_decimals(m, "table.3.18", "fit_slope_n_s_per_m");
    k->fit_intercept_dec = rc3_printed_decimals(m, "table.3.18", "fit_intercept_n");
    ini_get_string(m, "table.3.18", "fit_excludes", 1, k->fit_excludes, sizeof k->fit_excludes);
}

/* measured[msec].mkey must equal tables[tsec].tkey where the latter exists
 * (both are transcriptions of the same printed number) */
static void same_value(rc3_ctx *c, const char *msec, const char *mkey, const char *tsec, const char *tkey)
{
    const ini_entry *m = ini_find(&c->measured, msec, mkey);
    const ini_entry *t = ini_find(&c->tables, tsec, tkey);
    double mv;
    double tv;
    if (m == NULL || t == NULL) {
        if (t != NULL) {
            ini_error(&c->tables, t->line, "[%s] %s has no counterpart [%s] %s in %s", tsec, tkey, msec, mkey,
                      c->measured.path);
        }
        return;
    }
    /* a malformed number is reported where it is read as one; here it is 0 */
    mv = 0.0;
    tv = 0.0;
    (void)numtext_real(m->value, &mv);
    (void)numtext_real(t->value, &tv);
    if (fabs(mv - tv) > 1e-9 * (fabs(mv) + fabs(tv))) {
        ini_error(&c->measured, m->line, "[%s] %s = %s, but %s:%d has [%s] %s = %s (the same printed number)", msec,
                  mkey, m->value, c->tables.path, t->line, tsec, tkey, t->value);
    }
}

static void cross_check(rc3_ctx *c)
{
    const char *trials[RC3_MAX_TRIALS];
    int n = ini_sections_with_prefix(&c->tables, "trial.", trials, RC3_MAX_TRIALS);
    int i;
    for (i = 0; i < n; ++i) {
        const char *t = trials[i] + strlen("trial.");
        char s1[64];
        char s2[64];
        char s4[64];
        snprintf(s1, sizeof s1, "table.3.1.%s", t);
        snprintf(s2, sizeof s2, "table.3.2.%s", t);
        snprintf(s4, sizeof s4, "table.3.4.%s", t);
        same_value(c, s1, "velocity_mps", trials[i], "velocity_mps");
        same_value(c, s2, "peak_force_n", trials[i], "measured.peak_force_n");
        same_value(c, s2, "time_to_peak_s", trials[i], "measured.time_to_peak_s");
        same_value(c, s4, "max_deformation_m", trials[i], "measured.max_deformation_m");
    }
    same_value(c, "table.3.9.60lb", "vertical_velocity_mps", "oblique.60lb", "vertical_velocity_mps");
    same_value(c, "table.3.9.60lb", "horizontal_velocity_mps", "oblique.60lb", "horizontal_velocity_mps");
    same_value(c, "table.3.10.60lb", "peak_vertical_force_n", "oblique.60lb", "measured.peak_vertical_force_n");
    same_value(c, "table.3.10.60lb", "time_to_peak_vertical_s", "oblique.60lb", "measured.time_to_peak_vertical_s");
    same_value(c, "table.3.10.60lb", "peak_horizontal_force_n", "oblique.60lb", "measured.peak_horizontal_force_n");
    same_value(c, "table.3.10.60lb", "time_to_peak_horizontal_s", "oblique.60lb",
               "measured.time_to_peak_horizontal_s");
    same_value(c, "table.3.12.60lb", "max_horizontal_m", "oblique.60lb", "measured.max_horizontal_deformation_m");
    same_value(c, "table.3.12.60lb", "max_vertical_m", "oblique.60lb", "measured.max_vertical_deformation_m");
    same_value(c, "table.3.18.60lb", "peak_horizontal_force_n", "oblique.60lb",
               "recalculated_peak_horizontal_force_n");
}

int rc3_read_measured(rc3_ctx *c)
{
    int i;
    int before = c->measured.errors + c->tables.errors;
    for (i = 0; i < N_OF(grids); ++i) {
        char id[8];
        snprintf(id, sizeof id, "3.%d", grids[i].n);
        rc3_grid_read(&c->measured, id, grids[i].cols, grids[i].n_cols, &c->g[grids[i].n]);
    }
    read_consts(c);
    cross_check(c);
    return c->measured.errors + c->tables.errors == before;
}

double rc3_volume_per_depth(const rc3_consts *k, int method)
{
    double li = k->impactor_length_m;
    double w = k->mat_width_m;
    double lm = k->mat_length_m;
    if (method == 1) {
        return li * w + 0.5 * (lm - li) * w;
    }
    {
        double b = 0.5 * (lm - li);
        double cc = 0.5 * (w - li);
        return 8.0 / 3.0 * b * cc + 2.0 * li * b + li * li;
    }
}
