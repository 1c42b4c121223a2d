/*
 * test_diag_alt.c — the independent generator of the hidden-effect
 * self-test (host/diagnose/alt.h): its filters against their textbook
 * responses, its size draws, and that every form changes what it claims to
 * change (the load series, the plate's electronics, or what the sidecar
 * states) and nothing at zero size.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host/diagnose/alt.h"
#include "host/diagnose/model_spec.h"
#include "host/diagnose/selftest_int.h"
#include "check.h"

#define N 4000

static double y[N];

/* amplitude of a sine of f_hz after a filter, in steady state */
static double gain_at(void (*filter)(double *, long, double, double, int), double fc, int order, double f_hz)
{
    const double dt = 1e-3;
    double amp = 0.0;
    int k;
    for (k = 0; k < N; ++k) {
        y[k] = sin(2.0 * M_PI * f_hz * k * dt);
    }
    filter(y, N, dt, fc, order);
    for (k = N / 2; k < N; ++k) {
        amp = fmax(amp, fabs(y[k]));
    }
    return amp;
}

static void test_filters(void)
{
    int k;
    TEST_CASE("causal Butterworth: unit gain at DC, 1/sqrt(2) at the cut-off, 1/sqrt(1 + 4^(2n)) two octaves up");
    CHECK_NEAR(gain_at(alt_butter_causal, 30.0, 4, 1.0), 1.0, 1e-3);
    CHECK_NEAR(gain_at(alt_butter_causal, 30.0, 4, 30.0), 1.0 / sqrt(2.0), 0.01);
    CHECK_NEAR(gain_at(alt_butter_causal, 30.0, 2, 30.0), 1.0 / sqrt(2.0), 0.01);
    /* the bilinear transform warps frequency: a few per cent at 120 Hz of 1 kHz */
    CHECK_NEAR(gain_at(alt_butter_causal, 30.0, 4, 120.0), 1.0 / sqrt(1.0 + pow(4.0, 8.0)), 0.002);
    CHECK_NEAR(gain_at(alt_butter_causal, 30.0, 2, 120.0), 1.0 / sqrt(1.0 + pow(4.0, 4.0)), 0.01);
    TEST_CASE("causal Butterworth lags: a 4th-order's group delay at low frequency is 2.613 / (2 pi fc)");
    for (k = 0; k < N; ++k) {
        y[k] = k < 100 ? 0.0 : (k < 600 ? (k - 100) * 1.0 : 500.0); /* a ramp: the output trails it by the delay */
    }
    alt_butter_causal(y, N, 1e-3, 20.0, 4);
    CHECK_NEAR(300.0 - y[400], 1e3 * 2.6131 / (2.0 * M_PI * 20.0), 0.3);
    TEST_CASE("two RC stages: half the amplitude at the corner, settled on the first value");
    CHECK_NEAR(gain_at(alt_rc_causal, 40.0, 2, 40.0), 0.5, 0.01);
    for (k = 0; k < 100; ++k) {
        y[k] = 7.0;
    }
    alt_rc_causal(y, 100, 1e-3, 40.0, 2);
    CHECK_NEAR(y[50], 7.0, 1e-12);
    TEST_CASE("moving average: a constant stays, a symmetric pulse keeps its peak where it was (zero lag)");
    for (k = 0; k < 200; ++k) {
        y[k] = 3.0 + exp(-0.5 * ((k - 100) / 8.0) * ((k - 100) / 8.0));
    }
    alt_moving_average(y, 200, 1e-3, 0.021);
    CHECK(y[100] > y[99] && y[100] > y[101]);
    CHECK_NEAR(y[5], 3.0, 1e-9);
    TEST_CASE("dispersive delay: the impulse response's centroid is the mean delay, and it spreads");
    for (k = 0; k < N; ++k) {
        y[k] = k == 10 ? 1.0 : 0.0;
    }
    alt_dispersive_delay(y, N, 5e-4, 0.006, 4);
    {
        double m0 = 0.0, m1 = 0.0, peak = 0.0;
        for (k = 0; k < N; ++k) {
            m0 += y[k];
            m1 += k * y[k];
            peak = fmax(peak, y[k]);
        }
        CHECK_NEAR(m0, 1.0, 1e-9);
        CHECK_NEAR((m1 / m0 - 10.0) * 5e-4, 0.006, 1e-6);
        CHECK(peak < 0.2);
    }
    TEST_CASE("pure delay: the series shifted, zero before");
    for (k = 0; k < 100; ++k) {
        y[k] = 1.0 + k;
    }
    alt_pure_delay(y, 100, 1e-3, 0.005);
    CHECK(y[3] == 0.0);
    CHECK_NEAR(y[50], 46.0, 1e-12);
}

static sim_record clock_rec;

static void test_clock_forms(void)
{
    const alt_form *rate = alt_find("clock_offset@rate");
    const alt_form *lat = alt_find("clock_offset@receive_latency");
    double p[ALT_MAX_PARAMS] = { 5.0, 2.0 };
    double dev_sum = 0.0, dev_max = 0.0;
    int k;
    TEST_CASE("clock_offset@rate: the plate's record stretched about touchdown, t reported at t / 1.02");
    CHECK(rate != NULL && rate->through_mat != NULL && rate->misstate != NULL);
    memset(&clock_rec, 0, sizeof clock_rec);
    clock_rec.n = 200;
    clock_rec.dt_s = 1e-3;
    for (k = 0; k < clock_rec.n; ++k) {
        clock_rec.fz_n[k] = clock_rec.fy_n[k] = clock_rec.mfz_nm[k] = (double)k; /* the load = t in ms */
    }
    if (rate != NULL && rate->through_mat != NULL) {
        rate->through_mat(&clock_rec, p);
    }
    CHECK_NEAR(clock_rec.fz_n[0], 0.0, 1e-12);
    CHECK_NEAR(clock_rec.fz_n[100], 102.0, 1e-9);
    CHECK_NEAR(clock_rec.mfz_nm[150], 153.0, 1e-9);
    CHECK_NEAR(clock_rec.fz_n[199], 199.0, 1e-9); /* past the record's end: its last value */
    TEST_CASE("clock_offset@receive_latency: every sample late by 0 to 2 x the mean; the mean moves the touchdown");
    CHECK(lat != NULL && lat->through_mat != NULL && lat->misstate != NULL);
    for (k = 0; k < clock_rec.n; ++k) {
        clock_rec.fz_n[k] = clock_rec.fy_n[k] = clock_rec.mfz_nm[k] = (double)k;
    }
    p[0] = 3.0;
    if (lat != NULL && lat->through_mat != NULL) {
        lat->through_mat(&clock_rec, p);
    }
    /* on the ramp the value is the time it was taken at: k - (late - mean) ms */
    for (k = 10; k < 190; ++k) {
        double dev = clock_rec.fz_n[k] - (double)k;
        dev_sum += dev;
        dev_max = fmax(dev_max, fabs(dev));
    }
    CHECK_MSG(dev_max <= 3.0 + 1e-9 && dev_max > 2.5, "largest deviation %.3f ms", dev_max);
    CHECK_MSG(fabs(dev_sum / 180.0) < 0.5, "mean deviation %.3f ms", dev_sum / 180.0);
    if (lat != NULL && lat->misstate != NULL) {
        double td_offset_s = 0.0;
        alt_where w = { 0, 1 };
        lat->misstate(NULL, &td_offset_s, p, &w);
        CHECK_NEAR(td_offset_s, -0.003, 1e-15);
    }
}

static void test_draws(void)
{
    int i;
    int k;
    TEST_CASE("draws: inside each form's range, case i of n in the i-th stratum, either sign where asked");
    for (i = 0; i < alt_form_count; ++i) {
        const alt_form *f = alt_forms[i];
        int neg[ALT_MAX_PARAMS] = { 0 };
        int idx;
        for (idx = 0; idx < 10; ++idx) {
            double p[ALT_MAX_PARAMS];
            alt_draw(f, 99 + (unsigned long long)idx, idx, 10, p);
            for (k = 0; k < f->n_params; ++k) {
                double v = f->param[k].either_sign ? fabs(p[k]) : p[k];
                CHECK_MSG(v >= f->param[k].lo && v <= f->param[k].hi, "%s@%s %s = %g outside", f->hides, f->name,
                          f->param[k].name, p[k]);
                neg[k] += p[k] < 0.0;
            }
            if (!f->param[0].log_scale) {
                double lo = f->param[0].lo + (f->param[0].hi - f->param[0].lo) * idx / 10.0;
                double hi = f->param[0].lo + (f->param[0].hi - f->param[0].lo) * (idx + 1) / 10.0;
                double v = f->param[0].either_sign ? fabs(p[0]) : p[0];
                CHECK_MSG(v >= lo - 1e-12 && v <= hi + 1e-12, "%s@%s: case %d not in its stratum", f->hides, f->name,
                          idx);
            }
        }
        for (k = 0; k < f->n_params; ++k) {
            CHECK_MSG(f->param[k].either_sign ? neg[k] > 0 && neg[k] < 10 : neg[k] == 0, "%s@%s %s: signs", f->hides,
                      f->name, f->param[k].name);
        }
    }
}

static trial_model base_of(int drop)
{
    model_spec s;
    trial_model tm;
    if (drop) {
        model_spec_default_drop(&s, "model.1");
        s.v_down_mps = 5.25;
    } else {
        model_spec_default_landing(&s, "back-somersault", 3);
        s.wobble = 0;
    }
    model_spec_build(&s, &tm);
    tm.use_double = 1;
    return tm;
}

static int series_differ(const sim_record *a, const sim_record *b)
{
    int k;
    for (k = 0; k < a->n && k < b->n; ++k) {
        if (a->fz_n[k] != b->fz_n[k] || a->fy_n[k] != b->fy_n[k] || a->mfz_nm[k] != b->mfz_nm[k]) {
            return 1;
        }
    }
    return 0;
}

static int stated_differ(const trial_model *a, const trial_model *b, double offset_s)
{
    return offset_s != 0.0 || memcmp(&a->gm.td, &b->gm.td, sizeof a->gm.td) != 0 ||
           a->drop.v_down_mps != b->drop.v_down_mps;
}

/* a chain form's change of a raw plate record: a load pulse on every
 * force channel, the moments of that load 0.1 m along the plate's y
 * (Mx = -0.1 Fz, My = 0: a centre of pressure on the plate) */
static int chain_changes(const alt_form *f, const double *p)
{
    static double ch[SYNTH_N_PLATE][600];
    static double tau[600];
    synth_raw raw;
    int c;
    int k;
    int changed = 0;
    memset(&raw, 0, sizeof raw);
    raw.n = 600;
    raw.dt_s = 1e-3;
    raw.tau_s = tau;
    raw.zero_n = 100;
    for (c = 0; c < SYNTH_N_PLATE; ++c) {
        raw.plate[c] = ch[c];
        for (k = 0; k < 600; ++k) {
            tau[k] = (k - 500) * 1e-3;
            double load = k > 500 ? 3000.0 * sin((k - 500) * 0.03) : 0.0;
            ch[c][k] = 20.0 + (c == 3 ? -0.1 * load : (c == 4 ? 0.0 : load));
        }
    }
    f->chain(&raw, p);
    for (k = 0; k < 600; ++k) {
        changed |= ch[2][k] != 20.0 + (k > 500 ? 3000.0 * sin((k - 500) * 0.03) : 0.0);
    }
    return changed;
}

static void test_forms(void)
{
    static alt_trial at;
    static sim_record plain;
    int i;
    int kind;
    TEST_CASE("every form: it runs, stays finite, and changes what it says it changes");
    for (kind = 0; kind < 2; ++kind) {
        trial_model base = base_of(kind);
        alt_where w = { 1, 5 };
        char err[300];
        trial_model_run(&base, &plain);
        for (i = 0; i < alt_form_count; ++i) {
            const alt_form *f = alt_forms[i];
            double p[ALT_MAX_PARAMS];
            int changed;
            if (!(f->kinds & (kind ? EFFECT_DROP : EFFECT_LANDING))) {
                continue;
            }
            alt_draw(f, 3, 0, 1, p);
            CHECK_MSG(alt_prepare(&at, f, p, &base, &w, err, sizeof err) == 0, "%s", err);
            CHECK_MSG(at.rec.finite, "%s@%s: not finite", f->hides, f->name);
            changed = series_differ(&plain, &at.rec) ||
                      stated_differ(&base, &at.stated, at.alter.stated_td_offset_s) ||
                      (f->chain != NULL && chain_changes(f, p));
            CHECK_MSG(changed, "%s@%s changes nothing", f->hides, f->name);
            CHECK_MSG(strstr(at.note, f->name) != NULL && at.alter.hidden_id != NULL, "%s@%s: no note", f->hides,
                      f->name);
        }
    }
    TEST_CASE("alt_find: every form by its id; unknown ids refused");
    for (i = 0; i < alt_form_count; ++i) {
        char id[96];
        alt_form_id(id, sizeof id, alt_forms[i]);
        CHECK_MSG(alt_find(id) == alt_forms[i], "%s", id);
    }
    CHECK(alt_find("plate_lowpass@no_such_form") == NULL);
    CHECK(alt_find("") == NULL);
}

static void test_coverage(void)
{
    int e;
    int v;
    TEST_CASE("every effect and variant the self-test hides has at least two forms here (inputs: velocity, gain, clock)");
    for (e = 0; e < effect_count; ++e) {
        const effect_def *d = effect_table[e];
        int nv = d->n_variants > 0 ? d->n_variants : 1;
        for (v = 0; v < nv; ++v) {
            char id[64];
            int forms = 0;
            int i;
            effect_id(id, sizeof id, d, v);
            if ((d->kinds & EFFECT_INPUT) ? strcmp(id, "td_velocity:vertical") != 0 && strcmp(id, "td_velocity:scale") != 0 &&
                                                strncmp(id, "plate_gain:", 11) != 0 &&
                                                strncmp(id, "clock_offset:", 13) != 0 && strcmp(id, "plate_offset") != 0
                                          : strcmp(id, "strength:hip") == 0) {
                continue; /* inputs the matrix does not hide; hip strength is below the floor (README) */
            }
            for (i = 0; i < alt_form_count; ++i) {
                const char *h = alt_forms[i]->hides;
                size_t len = strlen(h);
                forms += strcmp(h, id) == 0 || (strchr(h, ':') == NULL && strncmp(h, id, len) == 0 && id[len] == ':');
            }
            CHECK_MSG(forms >= 2, "%s: %d form(s)", id, forms);
        }
    }
}

static int verdict_of(const st_row *r, int n, const char *const *named)
{
    static st_case c;
    int i;
    memset(&c, 0, sizeof c);
    c.n_named = n;
    for (i = 0; i < n; ++i) {
        snprintf(c.named[i], sizeof c.named[i], "%s", named[i]);
    }
    st_classify(r, &c);
    return c.verdict;
}

static void test_verdicts(void)
{
    static st_row damping;
    static st_row knee;
    static const char *const two_places[2] = { "joint_damping:knee", "joint_damping:hip" };
    static const char *const place_and_other[2] = { "joint_damping:knee", "td_angle:hip" };
    static const char *const one_place[1] = { "joint_damping:knee" };
    static const char *const two_strengths[2] = { "strength:knee", "strength:hip" };
    TEST_CASE("verdicts: an effect named at two places is one naming; another effect beside it is not");
    damping.kind = ROW_ALT;
    damping.form = alt_find("joint_damping@knee_hip_only");
    snprintf(damping.expect, sizeof damping.expect, "joint_damping");
    CHECK(damping.form != NULL);
    CHECK(verdict_of(&damping, 1, one_place) == V_CORRECT);
    CHECK(verdict_of(&damping, 2, two_places) == V_CORRECT);
    CHECK(verdict_of(&damping, 2, place_and_other) == V_OTHER);
    CHECK(verdict_of(&damping, 0, NULL) == V_NOTHING);
    /* a row that hides one place: the other place is a wrong naming */
    knee.kind = ROW_ALT;
    knee.form = alt_find("strength:knee@biarticular");
    snprintf(knee.expect, sizeof knee.expect, "strength:knee");
    CHECK(knee.form != NULL);
    CHECK(verdict_of(&knee, 1, two_strengths) == V_CORRECT);
    CHECK(verdict_of(&knee, 2, two_strengths) == V_OTHER);
    CHECK(verdict_of(&knee, 1, two_strengths + 1) == V_OTHER);
}

int main(void)
{
    test_filters();
    test_clock_forms();
    test_draws();
    test_forms();
    test_coverage();
    test_verdicts();
    return test_summary("test_diag_alt");
}
