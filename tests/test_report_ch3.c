/*
 * test_report_ch3.c — the Chapter 3 report: every table heading is there,
 * the Table 3.19 numbers are computed (signs, a direct run, the sqrt
 * scaling law of gravity-free models), the 20 Hz filter has the
 * Butterworth response, and eq. 3.6 gives no effective mass for a mat
 * with no mass.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host/ch3/kin.h"
#include "host/ch3/sens.h"
#include "host/model/data_src.h"
#include "host/ch3/lowpass.h"
#include "host/model/mat_data.h"
#include "host/ch3/report.h"
#include "check.h"

#define PI 3.14159265358979323846

static char *report_text;
static report_ch3_result report_res;
static int report_rc = -1;

static void make_report(void)
{
    FILE *f = tmpfile();
    long n;
    if (f == NULL) {
        return;
    }
    report_rc = report_ch3_write(f, NULL, &report_res);
    n = ftell(f);
    if (n > 0 && (report_text = malloc((size_t)n + 1)) != NULL) {
        rewind(f);
        report_text[fread(report_text, 1, (size_t)n, f)] = '\0';
    }
    fclose(f);
}

static int count_of(const char *hay, const char *needle)
{
    int n = 0;
    const char *p = hay;
    while ((p = strstr(p, needle)) != NULL) {
        n++;
        p += strlen(needle);
    }
    return n;
}

static void test_headings(void)
{
    int n;
    TEST_CASE("report: written from the embedded data without errors");
    CHECK(report_rc == 0);
    CHECK(report_text != NULL);
    CHECK(report_res.data_errors == 0);
    CHECK(report_res.fixed_flags == 0u);
    if (report_text == NULL) {
        return;
    }
    TEST_CASE("report: one '### Table 3.N — ' heading for each N = 1..19, in order");
    {
        const char *last = report_text;
        for (n = 1; n <= 19; ++n) {
            char h[32];
            const char *at;
            snprintf(h, sizeof h, "\n### Table 3.%d — ", n);
            at = strstr(report_text, h);
            CHECK(at != NULL);
            CHECK(count_of(report_text, h) == 1);
            CHECK(at == NULL || at >= last);
            if (at != NULL) {
                last = at;
            }
        }
        CHECK(count_of(report_text, "\n### Table ") == 19);
        CHECK(report_res.tables == 19);
    }
    TEST_CASE("report: every table has the thesis | ours | difference columns");
    CHECK(count_of(report_text, "| trial | quantity | thesis | ours | difference | note |") == 19);
    TEST_CASE("report: no NaN or infinity printed");
    CHECK(strstr(report_text, "nan") == NULL && strstr(report_text, "inf ") == NULL);
    CHECK(strstr(report_text, "-nan") == NULL && strstr(report_text, "NaN") == NULL);
    TEST_CASE("report: the counts add up and Tables 3.14-3.15 are reproduced");
    CHECK(report_res.model_rows > 0 && report_res.model_within <= report_res.model_rows);
    CHECK(report_res.arith_rows > 0 && report_res.arith_within <= report_res.arith_rows);
    CHECK(report_res.gap_rows > 0);
    CHECK(strstr(report_text, "| 1541 | peak force (N) | 7054 | 7052.3 |") != NULL); /* Table 3.15, model 2 */
    CHECK(report_res.worst_fixed_double_pct < 0.05);
}

static int load_model(const char *section, double v_mps, drop_spec *s)
{
    ini_doc doc;
    mat_model_info info;
    int ok = data_load(&doc, NULL, "data/mat/ch3-models.ini") == 0 && mat_data_read_model(&doc, section, s, &info);
    ini_free(&doc);
    s->v_down_mps = v_mps;
    s->v_horiz_mps = 0.0;
    s->horiz_law = 0;
    return ok;
}

static void test_sensitivity(void)
{
    static const char *const models[5] = { "model.1", "model.2", "model.3", "model.4", "model.5" };
    sens_result r[5];
    drop_spec s;
    int m;
    TEST_CASE("sensitivity: +10 % on all springs raises the peak force, -10 % lowers it (models 1-5)");
    for (m = 0; m < 5; ++m) {
        CHECK(load_model(models[m], 5.25, &s));
        CHECK(ch3_sens_run(&s, 0.10, &r[m]) == 1 + 4 * s.n_springs + 2);
        CHECK(r[m].all.plus_pct[SENS_FIXED] > 0.0);
        CHECK(r[m].all.minus_pct[SENS_FIXED] < 0.0);
        CHECK(r[m].fixed_flags == 0u);
    }
    TEST_CASE("sensitivity: +10 % stiffness of the single spring raises model 1's peak force");
    CHECK(r[0].stiffness[0].plus_pct[SENS_FIXED] > 0.0 && r[0].stiffness[0].minus_pct[SENS_FIXED] < 0.0);

    TEST_CASE("sensitivity: model 1 stiffness +10 % equals a direct run with k x 1.1");
    {
        drop_result base;
        drop_result up;
        CHECK(load_model("model.1", 5.25, &s));
        drop_run_q(&s, &base, NULL, NULL);
        s.stiffness_n_per_m[0] *= 1.1;
        drop_run_q(&s, &up, NULL, NULL);
        CHECK_NEAR(r[0].stiffness[0].plus_pct[SENS_FIXED], 100.0 * (up.peak_vert_n - base.peak_vert_n) / base.peak_vert_n,
                   1e-12);
        CHECK(up.peak_vert_n > base.peak_vert_n);
    }
    TEST_CASE("sensitivity: gravity-free models 1 and 3 scale as sqrt(factor) when all k and r change together");
    /* F/(v sqrt(m k)) depends only on r v / k and ratios, so k, r x f gives F x sqrt(f) */
    CHECK_NEAR(r[0].all.plus_pct[SENS_DOUBLE], 100.0 * (sqrt(1.1) - 1.0), 0.01);
    CHECK_NEAR(r[0].all.minus_pct[SENS_DOUBLE], 100.0 * (sqrt(0.9) - 1.0), 0.01);
    CHECK_NEAR(r[2].all.plus_pct[SENS_DOUBLE], 100.0 * (sqrt(1.1) - 1.0), 0.01);
    CHECK_NEAR(r[2].all.minus_pct[SENS_DOUBLE], 100.0 * (sqrt(0.9) - 1.0), 0.01);
    TEST_CASE("sensitivity: fixed point and double agree within 0.001 pp");
    for (m = 0; m < 5; ++m) {
        CHECK_NEAR(r[m].all.plus_pct[SENS_FIXED], r[m].all.plus_pct[SENS_DOUBLE], 1e-3);
        CHECK_NEAR(r[m].all.minus_pct[SENS_FIXED], r[m].all.minus_pct[SENS_DOUBLE], 1e-3);
    }
    TEST_CASE("sensitivity: the report's Table 3.19 row shows the computed value");
    if (report_text != NULL) {
        char row[160];
        snprintf(row, sizeof row, "| model 1 | peak force change (%%), +10 %%, all together | 5.0 | %+.2f |",
                 r[0].all.plus_pct[SENS_FIXED]);
        CHECK(strstr(report_text, row) != NULL);
        snprintf(row, sizeof row, "| model 4 | peak force change (%%), −10 %%, all together | -1.2 | %+.2f |",
                 r[3].all.minus_pct[SENS_FIXED]);
        CHECK(strstr(report_text, row) != NULL);
    } else {
        CHECK(report_text != NULL);
    }
}

/* amplitude of a filtered sine in the middle of a long record */
static double filtered_gain(double f_hz)
{
    enum { N = 4000 };
    static double x[N];
    double peak = 0.0;
    int i;
    for (i = 0; i < N; ++i) {
        x[i] = sin(2.0 * PI * f_hz * i / 1000.0);
    }
    if (lowpass2_filtfilt(x, N, 1000.0, 20.0, 200) != 0) {
        return -1.0;
    }
    for (i = N / 4; i < 3 * N / 4; ++i) {
        peak = fmax(peak, fabs(x[i]));
    }
    return peak;
}

static void test_lowpass(void)
{
    double x[50];
    int i;
    TEST_CASE("lowpass: a constant passes unchanged (unit DC gain, no start-up transient)");
    for (i = 0; i < 50; ++i) {
        x[i] = 123.0;
    }
    CHECK(lowpass2_filtfilt(x, 50, 1000.0, 20.0, 10) == 0);
    for (i = 0; i < 50; ++i) {
        CHECK_NEAR(x[i], 123.0, 1e-9);
    }
    TEST_CASE("lowpass: forwards-backwards Butterworth gain |H|^2 = 1 / (1 + (f/fc)^4)");
    CHECK_NEAR(filtered_gain(20.0), 0.5, 0.01);   /* at the cut-off */
    CHECK_NEAR(filtered_gain(5.0), 1.0 / (1.0 + pow(5.0 / 20.0, 4)), 0.01);
    CHECK(filtered_gain(200.0) < 0.01);
    TEST_CASE("lowpass: bad arguments are refused");
    CHECK(lowpass2_filtfilt(x, 0, 1000.0, 20.0, 10) == -1);
    CHECK(lowpass2_filtfilt(x, 50, 1000.0, 600.0, 10) == -1);
    CHECK(lowpass2_filtfilt(x, 50, 1000.0, 20.0, -1) == -1);
    CHECK(lowpass2_filtfilt(NULL, 50, 1000.0, 20.0, 0) == -1);
}

static void test_effective_mass(void)
{
    drop_spec s;
    ch3_kin k;
    TEST_CASE("eq. 3.6: model 1 has no mat mass, so its effective mass is ~0 (raw and filtered)");
    CHECK(load_model("model.1", 5.25, &s));
    CHECK(ch3_kin_run(&s, CH3_KIN_FIXED, s.impactor_mass_kg, &k));
    CHECK_NEAR(k.eff_mass_unfilt_kg, 0.0, 1e-3);
    CHECK_NEAR(k.eff_mass_kg, 0.0, 0.05);
    CHECK(k.num_flags == 0u);
    TEST_CASE("eq. 3.6: filtering lowers model 4's peaks; fixed and double agree within 0.01 %");
    {
        ch3_kin kd;
        CHECK(load_model("model.4", 5.25, &s));
        CHECK(ch3_kin_run(&s, CH3_KIN_FIXED, 24.0, &k));
        CHECK(ch3_kin_run(&s, CH3_KIN_DOUBLE, 24.0, &kd));
        CHECK(k.peak_acc_filt_mps2 < k.peak_acc_mps2);
        CHECK(k.peak_plate_filt_n < k.peak_plate_n);
        CHECK(fabs(k.peak_acc_filt_mps2 - kd.peak_acc_filt_mps2) <= 1e-4 * fabs(kd.peak_acc_filt_mps2));
        CHECK(fabs(k.eff_mass_kg - kd.eff_mass_kg) <= 1e-3);
    }
}

int main(void)
{
    make_report();
    test_headings();
    test_sensitivity();
    test_lowpass();
    test_effective_mass();
    free(report_text);
    return test_summary("test_report_ch3");
}
