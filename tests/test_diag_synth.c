/*
 * test_diag_synth.c — the synthetic recording and its reading back
 * (synth -> candump log + sidecar -> HAL -> trial_data), the comparison
 * and the shape words, and one small diagnosis end to end.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "host/diagnose/diag.h"
#include "host/diagnose/run_int.h"
#include "host/diagnose/setup.h"
#include "host/diagnose/model_spec.h"
#include "host/diagnose/synth.h"
#include "check.h"

static sim_record rec;
static trial_data td[3];
static diag_trial dtr[3];
static char dir[] = "/tmp/test_diag_synth_XXXXXX";

static int write_trial(const char *name, const char *skill, const char *effect, unsigned long long seed, int dbl,
                       char *path, size_t n)
{
    model_spec s;
    trial_model tm;
    synth_sensor sens;
    synth_meta meta;
    char err[256];
    model_spec_default_landing(&s, skill, 3);
    s.wobble = 0;
    if (effect != NULL && !model_spec_add_arg(&s, effect, err, sizeof err)) {
        return -1;
    }
    if (model_spec_build(&s, &tm) != 0) {
        return -1;
    }
    tm.use_double = dbl;
    synth_sensor_defaults(&sens);
    memset(&meta, 0, sizeof meta);
    meta.seed = seed;
    meta.base_name = skill;
    snprintf(path, n, "%s/%s.log", dir, name);
    return synth_write(&tm, &sens, &meta, path, err, sizeof err);
}

static int file_contains(const char *path, const char *text)
{
    FILE *f = fopen(path, "r");
    char line[1024];
    int found = 0;
    if (f == NULL) {
        return 0;
    }
    while (!found && fgets(line, sizeof line, f)) {
        found = strstr(line, text) != NULL;
    }
    fclose(f);
    return found;
}

static int every_line_contains(const char *path, const char *text)
{
    FILE *f = fopen(path, "r");
    char line[1024];
    int all = 1;
    long n = 0;
    if (f == NULL) {
        return 0;
    }
    while (fgets(line, sizeof line, f)) {
        all &= strstr(line, text) != NULL;
        n++;
    }
    fclose(f);
    return all && n > 0;
}

static void test_round_trip(void)
{
    char path[600];
    char side[700];
    char err[600];
    model_spec s;
    diag_gap g;
    int k;
    int ok;
    TEST_CASE("synth writes a log and a sidecar that both say SYNTHETIC");
    ok = write_trial("plain", "back-somersault", NULL, 11, 1, path, sizeof path) == 0;
    CHECK(ok);
    snprintf(side, sizeof side, "%s.ini", path);
    CHECK(file_contains(side, "SYNTHETIC DATA - NOT A MEASUREMENT"));
    CHECK(file_contains(side, "effects = none"));
    CHECK(file_contains(side, "seed = 11"));
    CHECK(every_line_contains(path, " synthetic "));
    TEST_CASE("read back through the HAL: every sample, zeroed plate, aligned to the touchdown");
    CHECK(trial_read(path, &td[0], err, sizeof err) == 0);
    CHECK(td[0].synthetic && strcmp(td[0].truth_note, "none") == 0);
    CHECK(td[0].samples_total == 601 && td[0].samples_incomplete == 0 && td[0].samples_missing == 0);
    CHECK(td[0].conditions == 0);
    CHECK(td[0].kind == EFFECT_LANDING && strcmp(td[0].base_name, "back-somersault") == 0);
    CHECK_NEAR(td[0].td.v_down_mps, 6.4, 1e-6);
    CHECK(td[0].t_s[0] >= -TRIAL_PRE_S - 1e-3 && td[0].t_s[0] < -TRIAL_PRE_S + 1e-3);
    CHECK(td[0].plate_touched_down && td[0].plate_touchdown_t_s > 0.0 && td[0].plate_touchdown_t_s < 0.01);
    /* the plate's own noise, estimated before touchdown: about the 1 N set */
    CHECK(td[0].noise_fz_n > 0.7 && td[0].noise_fz_n < 1.4);
    TEST_CASE("the recording is the model through the sensor: gap = noise + quantisation");
    model_spec_default_landing(&s, "back-somersault", 3);
    s.wobble = 0;
    CHECK(diag_setup_trial(&dtr[0], &td[0], &s, 0.0, err, sizeof err) == 0);
    CHECK(dtr[0].n == 100 || dtr[0].n == 101);
    diag_eval_uses(&dtr[0], NULL, 0, &g, &rec);
    /* 1 N noise and 0.5 N steps on a ~9 kN peak: RMS about 1.03 N */
    CHECK_MSG(g.rms[DIAG_FZ] < 1.5 && g.rms[DIAG_FY] < 1.5, "RMS Fz %.3f Fy %.3f N", g.rms[DIAG_FZ], g.rms[DIAG_FY]);
    CHECK_MSG(g.rms[DIAG_MP] < 0.5, "moment RMS %.3f N m", g.rms[DIAG_MP]);
    /* and in the diagnosis's own units (% of each channel's peak), the gap
     * is the plate noise's: within 10 % of the noise-alone gap (the 0.5 N
     * steps add 1 % in quadrature to 1 N; the rest is the noise estimate
     * from 300 samples before touchdown). A fixed % bound would depend on
     * the landing's peaks, not on the recording. */
    diag_floors(&dtr[0], 1, 1);
    printf("  combined gap %.4f %%, plate noise alone %.4f %%\n", g.combined, dtr[0].noise_pct);
    CHECK_MSG(g.combined <= 1.1 * dtr[0].noise_pct, "combined %.4f %% vs plate noise alone %.4f %% (floor %.4f %%)",
              g.combined, dtr[0].noise_pct, dtr[0].floor);
    TEST_CASE("the EMG envelope reads what the model's activation predicts, within its noise");
    {
        double rms[TRIAL_N_EMG], noise[TRIAL_N_EMG], lag[TRIAL_N_EMG];
        CHECK(diag_emg(&dtr[0], NULL, 0, rms, noise, lag) == TRIAL_N_EMG);
        for (k = 0; k < TRIAL_N_EMG; ++k) {
            CHECK_MSG(rms[k] < 3.0 * noise[k] + 1.0, "EMG %d: RMS %.2f vs noise %.2f %% MVC", k, rms[k], noise[k]);
        }
    }
}

static void test_per_trial_value(void)
{
    char path[600];
    char err[600];
    model_spec s;
    diag_gap g;
    diag_gap g_common;
    effect_use u;
    const effect_def *d = NULL;
    int v = -1;
    TEST_CASE("a per-trial value: clock_offset:per_trial profiles a trial's own 3 ms out of a session value of 0");
    CHECK(write_trial("late3", "back-somersault", "clock_offset:common=3", 12, 1, path, sizeof path) == 0);
    CHECK(trial_read(path, &td[1], err, sizeof err) == 0);
    model_spec_default_landing(&s, "back-somersault", 3);
    s.wobble = 0;
    CHECK(diag_setup_trial(&dtr[1], &td[1], &s, 0.0, err, sizeof err) == 0);
    CHECK(effect_parse_id("clock_offset:per_trial", &d, &v) && effect_is_per_trial(d, v) && !effect_is_per_trial(d, 0));
    memset(&u, 0, sizeof u);
    u.def = d;
    u.variant = v;
    u.p[0] = 0.0;
    diag_eval_uses(&dtr[1], &u, 1, &g, &rec);
    printf("  profiled %.4f ms, gap %.4f %%\n", g.trial_value, g.combined);
    CHECK_NEAR(g.trial_value, 3.0, 0.05);
    /* the common form at the same value: what the profile found, no more */
    u.variant = 0;
    u.p[0] = g.trial_value;
    diag_eval_uses(&dtr[1], &u, 1, &g_common, &rec);
    CHECK(isnan(g_common.trial_value));
    CHECK_NEAR(g_common.combined, g.combined, 1e-12);
    /* and at the session value 0: the base, 3 ms off */
    u.p[0] = 0.0;
    diag_eval_uses(&dtr[1], &u, 1, &g_common, &rec);
    CHECK_MSG(g_common.combined > 5.0 * g.combined, "unprofiled %.4f %% vs profiled %.4f %%", g_common.combined,
              g.combined);
    TEST_CASE("a per-trial value stays in its window: from a session value of -6 ms it reaches 2 ms, no further");
    u.variant = v;
    u.p[0] = -6.0;
    diag_eval_uses(&dtr[1], &u, 1, &g, &rec);
    CHECK_NEAR(g.trial_value, -6.0 + d->per_trial->halfwidth, 0.011);
    TEST_CASE("a per-trial value costs one parameter per trial in a fit; the common form one");
    CHECK(effect_fit_params(d, v, 3) == 3 && effect_fit_params(d, v, 1) == 1 && effect_fit_params(d, 0, 3) == 1);
}

/* A candidate whose run leaves the model's number range gives a gap that
 * measures the saturation, not the effect: refused, counted, no fit. */
static void test_saturated_run(void)
{
    diag_counter counter;
    diag_gap g;
    effect_use u;
    fit_ctx c;
    const effect_def *d = NULL;
    int v = -1;
    int rc;
    TEST_CASE("a candidate run that saturates is refused (DIAG_RUN_SATURATED), counted, and is no fit");
    memset(&counter, 0, sizeof counter);
    pthread_mutex_init(&counter.lock, NULL);
    dtr[0].counter = &counter;
    CHECK(diag_eval_uses(&dtr[0], NULL, 0, &g, &rec) == 0 && rec.num_flags == 0u);
    CHECK(effect_parse_id("td_velocity:vertical", &d, &v));
    memset(&u, 0, sizeof u);
    u.def = d;
    u.variant = v;
    u.p[0] = 0.3; /* a plausible misstatement: runs in range */
    CHECK(diag_eval_uses(&dtr[0], &u, 1, &g, &rec) == 0 && rec.num_flags == 0u);
    u.p[0] = 30.0; /* 30 m/s faster: finite, but sums and products leave the Q32.32 range */
    rc = diag_eval_uses(&dtr[0], &u, 1, &g, &rec);
    printf("  rc %d, flags 0x%02x, gap %.3g %%\n", rc, (unsigned)rec.num_flags, g.combined);
    CHECK(rc == DIAG_RUN_SATURATED && rec.num_flags != 0u);
    CHECK(counter.runs == 3 && counter.saturated == 1 && counter.saturated_flags == rec.num_flags);
    fit_init(&c, dtr, 1, &u, 1);
    CHECK(isinf(fit_gap(&c)));
    CHECK(counter.saturated == 2); /* the fit's run, counted too */
    u.p[0] = 0.3;
    fit_init(&c, dtr, 1, &u, 1);
    CHECK(isfinite(fit_gap(&c)));
    CHECK(counter.runs == 5 && counter.saturated == 2);
    dtr[0].counter = NULL;
    pthread_mutex_destroy(&counter.lock);
}

static void test_shapes(void)
{
    diag_shape sh[DIAG_N_CH * DIAG_N_PHASES];
    trial_model m = dtr[0].base;
    double p = 6.0;
    int n;
    int k;
    int found_lag = 0;
    TEST_CASE("shape words: a model 6 ms early reads as a time shift of 6 ms");
    trial_model_add(&m, effect_find("shock_delay"), 0, &p);
    /* compare the recording (no delay) with a delayed model: the measurement is EARLIER */
    trial_model_run(&m, &rec);
    n = diag_shapes(&dtr[0], &rec, sh);
    CHECK(n >= 6);
    for (k = 0; k < n; ++k) {
        if (sh[k].ch == DIAG_FZ && sh[k].phase == 1) {
            found_lag = fabs(sh[k].lag_ms + 6.0) <= 1.0 && strstr(sh[k].words, "time shift") != NULL;
            CHECK_MSG(found_lag, "loading Fz: lag %.1f ms, '%s'", sh[k].lag_ms, sh[k].words);
        }
    }
    CHECK(found_lag);
}

static void test_small_diagnosis(void)
{
    char path[3][600];
    char err[600];
    model_spec s;
    diag_options o;
    diag_result *res = malloc(sizeof *res);
    const char *skills[3] = { "back-somersault", "front-somersault", "handspring" };
    int j;
    TEST_CASE("diagnosis: a hidden knee strength deficit (x0.6) is named and sized from three trials");
    model_spec_default_landing(&s, "back-somersault", 3);
    s.wobble = 0;
    for (j = 0; j < 3; ++j) {
        char name[32];
        snprintf(name, sizeof name, "knee-%d", j);
        CHECK(write_trial(name, skills[j], "strength:knee=0.6", 20 + (unsigned long long)j, 0, path[j], sizeof path[j]) == 0);
        CHECK(trial_read(path[j], &td[j], err, sizeof err) == 0);
        CHECK(diag_setup_trial(&dtr[j], &td[j], &s, 0.0, err, sizeof err) == 0);
    }
    diag_options_defaults(&o);
    o.threads = 2;
    o.max_rounds = 2;
    CHECK(res != NULL && diag_run(&o, dtr, 3, res) == 0);
    CHECK(res->n_added == 1);
    CHECK(res->n_final_uses == 1 && res->final_uses[0].def == effect_find("strength") &&
          res->final_uses[0].variant == 1);
    CHECK_NEAR(res->final_uses[0].p[0], 0.6, 0.012);
    CHECK(res->gap_after < 0.5 * res->gap_before);
    CHECK(res->gap_before > o.materiality * res->floor);
    CHECK(res->round[0].accepted && res->round[0].cand[res->round[0].winner].heldout_folds == 3);
    CHECK(res->saturated_runs == 0);
    TEST_CASE("diagnosis: the report names it, writes the extended spec, which then leaves nothing to add");
    {
        char rpath[700];
        char spath[700];
        FILE *f;
        diag_report_files files;
        model_spec ext;
        snprintf(rpath, sizeof rpath, "%s/report.md", dir);
        f = fopen(rpath, "w");
        memset(&files, 0, sizeof files);
        files.dir = dir;
        CHECK(f != NULL && diag_report(f, &o, dtr, 3, res, &s, &files) == 0);
        if (f != NULL) {
            fclose(f);
        }
        CHECK(file_contains(rpath, "**Added: strength error at one joint**"));
        CHECK(file_contains(rpath, "knee extensor strength x0.60"));
        CHECK(file_contains(rpath, "SYNTHETIC"));
        snprintf(spath, sizeof spath, "%s/extended.ini", dir);
        CHECK(model_spec_read(spath, &ext) == 0 && ext.n_uses == 1);
        for (j = 0; j < 3; ++j) {
            CHECK(diag_setup_trial(&dtr[j], &td[j], &ext, 0.0, err, sizeof err) == 0);
        }
        CHECK(diag_run(&o, dtr, 3, res) == 0);
        CHECK(res->n_added == 0 && res->within_noise);
    }
    free(res);
}

int main(void)
{
    char cmd[200];
    if (mkdtemp(dir) == NULL) {
        perror("mkdtemp");
        return 1;
    }
    test_round_trip();
    test_per_trial_value();
    test_saturated_run();
    test_shapes();
    test_small_diagnosis();
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) {
        fprintf(stderr, "could not remove %s\n", dir);
    }
    return test_summary("test_diag_synth");
}
