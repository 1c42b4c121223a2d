/*
 * test_rig_parts.c — the rig's pieces on their own: EMG-to-activation
 * (delay, first-order dynamics, mapping, 0-2 scale, hold), profile errors
 * reported as file:line, RIG_STATUS bits and saturating counters, the
 * latency histogram's quantiles, the event log's bounded ring (losses
 * counted and written), and the landing-cycle generator's continuity.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hal/rig_bus.h"
#include "host/rig/activation.h"
#include "host/rig/cycle.h"
#include "host/rig/evlog.h"
#include "host/rig/latency.h"
#include "host/rig/profile.h"
#include "host/rig/status.h"
#include "check.h"

static rig_profile prof;
static rig_models models;

static void test_activation(void)
{
    rig_act_config cfg;
    rig_act a;
    double pct[RIG_N_EMG];
    int k;
    int c;
    memset(&cfg, 0, sizeof cfg);
    cfg.tau_act_s = 0.015;
    cfg.tau_deact_s = 0.050;
    cfg.emd_samples = 25;
    cfg.scale = 2.0;
    cfg.floor = 0.1;
    cfg.weight[0][0] = 1.0;                       /* ankle_ext <- gastrocnemius */
    cfg.weight[2][3] = 0.6;                       /* knee_ext <- 0.6 vastus + 0.4 rectus */
    cfg.weight[2][4] = 0.4;
    cfg.from_ramp[6] = cfg.from_ramp[7] = 1;
    TEST_CASE("activation: nothing before the electromechanical delay has passed, then the first-order rise");
    rig_act_init(&a, &cfg, 0.001);
    for (c = 0; c < RIG_N_EMG; ++c) {
        pct[c] = 0.0;
    }
    pct[0] = 50.0; /* a step to 50 % MVC */
    for (k = 0; k < 25; ++k) {
        rig_act_step(&a, pct);
    }
    CHECK(a.a[0] == 0.0 && rig_act_level(&a, 0) == 0.1); /* floor */
    for (k = 0; k < 15; ++k) {
        rig_act_step(&a, pct);
    }
    /* 15 samples after the delay: 1 - (1 - k)^15, k = 1 - exp(-1/15): = 1 - exp(-1) of the step */
    CHECK_NEAR(a.a[0], 0.5 * (1.0 - exp(-1.0)), 1e-9);
    CHECK_NEAR(rig_act_level(&a, 0), 2.0 * 0.5 * (1.0 - exp(-1.0)), 1e-9);
    TEST_CASE("activation: falling with tau_deact; mixing weights; above MVC clamps at 1 (level 2)");
    for (k = 0; k < 400; ++k) {
        rig_act_step(&a, pct);
    }
    CHECK_NEAR(a.a[0], 0.5, 1e-6);
    pct[0] = 0.0;
    for (k = 0; k < 25 + 50; ++k) {
        rig_act_step(&a, pct);
    }
    CHECK_NEAR(a.a[0], 0.5 * exp(-1.0), 1e-6);
    pct[3] = 100.0;
    pct[4] = 50.0;
    for (k = 0; k < 600; ++k) {
        rig_act_step(&a, pct);
    }
    CHECK_NEAR(a.a[2], 0.6 * 1.0 + 0.4 * 0.5, 1e-6);
    pct[3] = 300.0;
    pct[4] = 300.0;
    for (k = 0; k < 600; ++k) {
        rig_act_step(&a, pct);
    }
    CHECK_NEAR(rig_act_level(&a, 2), 2.0, 1e-6);
    CHECK(a.a[6] == 0.0 && a.a[7] == 0.0); /* ramp muscles untouched */
    TEST_CASE("activation: a missing sample or a NaN channel holds the last excitation");
    pct[0] = 80.0;
    for (k = 0; k < 600; ++k) {
        rig_act_step(&a, pct);
    }
    for (k = 0; k < 300; ++k) {
        rig_act_step(&a, NULL);
    }
    CHECK_NEAR(a.a[0], 0.8, 1e-6);
    pct[0] = NAN;
    for (k = 0; k < 300; ++k) {
        rig_act_step(&a, pct);
    }
    CHECK_NEAR(a.a[0], 0.8, 1e-6);
}

static int load_text(const char *text, char *err, size_t err_size)
{
    char path[] = "/tmp/rig_parts_profile_XXXXXX";
    char errpath[] = "/tmp/rig_parts_err_XXXXXX";
    int fd = mkstemp(path);
    int efd = mkstemp(errpath);
    FILE *f = fdopen(fd, "w");
    FILE *ef;
    int saved;
    int r;
    size_t n;
    fputs(text, f);
    fclose(f);
    fflush(stderr);
    saved = dup(2);
    dup2(efd, 2);
    r = rig_profile_load(path, NULL, &prof, &models);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    ef = fopen(errpath, "r");
    n = ef != NULL ? fread(err, 1, err_size - 1, ef) : 0;
    err[n] = '\0';
    if (ef != NULL) {
        fclose(ef);
    }
    close(efd);
    remove(path);
    remove(errpath);
    return r;
}

static void test_profile_errors(void)
{
    char err[4096];
    TEST_CASE("profile: the examples load; the EMG map of handspring-emg as documented");
    CHECK(rig_profile_load("handspring-emg", NULL, &prof, &models) == 0);
    /* model 3 steps 0.25 ms: four steps per 1 kHz sample (data/gymnast/model.ini, issue 12) */
    CHECK(prof.model == 3 && models.n_sub == 4 && prof.n_trials == 4 && prof.act.source == RIG_ACT_EMG);
    CHECK(prof.act.weight[2][3] == 0.6 && prof.act.weight[2][4] == 0.4 && prof.act.from_ramp[6] == 1);
    CHECK(prof.select_to_trial[2] == 1 && prof.select_to_trial[5] == -1 && prof.landing_samples == 100);
    CHECK(rig_profile_load("handspring-ramps", NULL, &prof, &models) == 0 && prof.act.source == RIG_ACT_RAMPS);
    CHECK(rig_profile_load("bench", NULL, &prof, &models) == 0);
    TEST_CASE("profile: model 1 steps 5 times per sample");
    CHECK(load_text("[rig]\nmodel = 1 ; t\ntrial = handspring ; t\n", err, sizeof err) == 0 && models.n_sub == 5);
    TEST_CASE("profile: errors name file:line and what is wrong");
    CHECK(load_text("[rig]\nmodel = 3 ; t\ntrial = handspring ; t\nlanding_ms = 5000 ; t\n", err, sizeof err) > 0);
    CHECK_MSG(strstr(err, ":4: error:") != NULL && strstr(err, "landing_ms") != NULL, "%.400s", err);
    CHECK(load_text("[rig]\ntrial = handspring ; t\nactivation = emg ; t\n[emg]\nmvc_uv.gastrocnemius = 500 ; t\n", err,
                    sizeof err) > 0);
    CHECK_MSG(strstr(err, "mvc_uv.tibialis_anterior") != NULL, "%.400s", err); /* EMG needs every MVC */
    CHECK(load_text("[rig]\ntrial = handspring ; t\n[activation]\nmap.knee_ext = 0.5 vastus + 0.5 rectus_femoris ; t\n",
                    err, sizeof err) > 0);
    CHECK_MSG(strstr(err, ":4: error:") != NULL && strstr(err, "unknown EMG channel") != NULL, "%.400s", err);
    CHECK(load_text("[rig]\ntrial = handspring ; t\nforcast_every = 5 ; t (misspelt)\n", err, sizeof err) > 0);
    CHECK_MSG(strstr(err, ":3:") != NULL && strstr(err, "forcast_every") != NULL, "%.400s", err);
    CHECK(load_text("[rig]\ntrial = handspring\n", err, sizeof err) > 0); /* a value without its source */
    CHECK_MSG(strstr(err, ":2:") != NULL, "%.400s", err);
    CHECK(load_text("[rig]\ntrial = no-such-vault ; t\n", err, sizeof err) > 0);
    CHECK_MSG(strstr(err, "no-such-vault") != NULL, "%.400s", err);
    CHECK(load_text("[rig]\ntrial = handspring ; t\nforecast_every = 100 ; t\n", err, sizeof err) > 0);
    CHECK(load_text("[rig]\ntrial = handspring ; t\nplate_fy_sign = 0.5 ; t\n", err, sizeof err) > 0);
    CHECK_MSG(strstr(err, ":3: error:") != NULL, "%.400s", err);
    CHECK(load_text("[rig]\ntrial = handspring ; t\nforecast_mode = later ; t\n", err, sizeof err) > 0);
    CHECK(rig_profile_load("/nonexistent/profile.ini", NULL, &prof, &models) > 0);
}

static int field(const hal_can_frame *f, int i)
{
    rig_msg m;
    if (rig_decode(f, &m) != RIG_OK) {
        return -1;
    }
    return (int)m.raw[i];
}

static void test_status(void)
{
    rig_status st;
    rig_status_counts c;
    hal_can_frame f;
    uint8_t bits;
    TEST_CASE("status: bits say what happened since the last frame sent; counters since the start");
    memset(&c, 0, sizeof c);
    rig_status_init(&st, &c);
    bits = rig_status_frame(&st, &c, 1, 0, &f);
    CHECK(bits == 0 && f.id == RIG_ID_RIG_STATUS && field(&f, 0) == 1 && field(&f, 5) == 0);
    rig_status_sent(&st, &c);
    c.gaps = c.sample_gaps = 3;
    c.link_downs = 1;
    c.tx_failed = c.frames_dropped = 2;
    bits = rig_status_frame(&st, &c, 2, 1, &f);
    CHECK(bits == (RIG_ERR_INPUT_GAP | RIG_ERR_LINK | RIG_ERR_TX) && field(&f, 0) == 4 && field(&f, 2) == 2 &&
          field(&f, 3) == 3 && field(&f, 5) == 1);
    /* not sent (the link is down): the next one still carries the bits */
    c.arith = c.arith_samples = 300;
    bits = rig_status_frame(&st, &c, 2, 0, &f);
    CHECK(bits == (RIG_ERR_INPUT_GAP | RIG_ERR_LINK | RIG_ERR_TX | RIG_ERR_ARITH) && field(&f, 4) == 255);
    rig_status_sent(&st, &c);
    bits = rig_status_frame(&st, &c, 3, 0, &f);
    CHECK(bits == 0 && field(&f, 0) == 3 && field(&f, 5) == 2);
    TEST_CASE("status: counters saturate (uint16), reset restarts them");
    c.frames_dropped = 100000;
    c.bus_errors = 1;
    bits = rig_status_frame(&st, &c, 1, 0, &f);
    CHECK(field(&f, 2) == 65535 && (bits & RIG_ERR_BUS));
    rig_status_reset(&st, &c);
    c.frames_dropped += 7;
    rig_status_frame(&st, &c, 1, 0, &f);
    CHECK(field(&f, 2) == 7 && field(&f, 4) == 0);
}

static void test_latency(void)
{
    static rig_latency h;
    int i;
    TEST_CASE("latency: quantiles of a known distribution, overflow bin, clock steps counted");
    rig_lat_reset(&h);
    CHECK(rig_lat_quantile(&h, 0.5) == -1);
    for (i = 1; i <= 1000; ++i) {
        rig_lat_add(&h, i);
    }
    CHECK(rig_lat_quantile(&h, 0.5) == 500 && rig_lat_quantile(&h, 0.99) == 990 && rig_lat_quantile(&h, 0.999) == 999);
    CHECK(h.max_us == 1000 && h.min_us == 1 && h.count == 1000);
    rig_lat_add(&h, 5000000);
    rig_lat_add(&h, -3);
    CHECK(h.max_us == 5000000 && h.negative == 1 && rig_lat_quantile(&h, 1.0) == 5000000);
    TEST_CASE("latency: above 100 ms, 1 ms bins: quantiles keep their order instead of all reading the maximum");
    rig_lat_reset(&h);
    for (i = 0; i < 100; ++i) {
        rig_lat_add(&h, 200000 + 10000 * i); /* 200 .. 1190 ms */
    }
    rig_lat_add(&h, 20000000);
    CHECK(rig_lat_quantile(&h, 0.5) == 200000 + 10000 * 50 && /* the 51st of 101 */ rig_lat_quantile(&h, 0.99) == 200000 + 10000 * 99);
    CHECK(rig_lat_quantile(&h, 1.0) == 20000000);
}

static void test_evlog(void)
{
    static rig_evlog l;
    char path[] = "/tmp/rig_parts_evlog_XXXXXX";
    int fd = mkstemp(path);
    FILE *f;
    char line[512];
    int lines = 0;
    int lost_line = 0;
    int i;
    close(fd);
    TEST_CASE("event log: a full ring loses lines, counts them and says so in the log");
    CHECK(rig_evlog_open(&l, path, 1) == 0);
    for (i = 0; i < 3 * EVLOG_SLOTS; ++i) {
        rig_evlog_printf(&l, "line %d", i);
    }
    CHECK(rig_evlog_close(&l) == 0);
    f = fopen(path, "r");
    while (f != NULL && fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, "EVENT-LOG: lost", 15) == 0) {
            lost_line = 1;
        } else {
            lines++;
        }
    }
    if (f != NULL) {
        fclose(f);
    }
    remove(path);
    CHECK_MSG((uint64_t)lines + l.lost == 3u * EVLOG_SLOTS, "%d written + %llu lost", lines, (unsigned long long)l.lost);
    CHECK(l.lost == 0 || lost_line);
    CHECK(lines >= EVLOG_SLOTS);
}

static void test_cycle(void)
{
    rig_cycle c;
    rig_cycle_config cc;
    int64_t k;
    int bad = 0;
    int64_t last_t = 0;
    TEST_CASE("cycle: seq and time continuous over cycles; unloaded after step-off; bad phases refused");
    memset(&cc, 0, sizeof cc);
    cc.cycle_ms = 500;
    cc.touchdown_ms = 250;
    cc.unload_ms = 400;
    CHECK(rig_cycle_init(&c, &cc) == 0);
    for (k = 0; k < 1500; ++k) {
        hal_can_frame f[4];
        int16_t fz;
        rig_cycle_sample(&c, k, f);
        fz = (int16_t)(uint16_t)(f[0].data[4] | (f[0].data[5] << 8));
        if (f[0].data[6] != (uint8_t)(k % 256) || f[3].data[6] != (uint8_t)(k % 256) || f[0].t_us <= last_t) {
            bad++;
        }
        last_t = f[0].t_us;
        if ((k % 500 >= 400 || k % 500 < 240) && fz * 0.5 > 60.0) { /* offset 12.5 N + noise */
            bad++;
        }
        if (k % 500 == 300 && fz * 0.5 < 400.0) {
            bad++;
        }
    }
    CHECK(bad == 0);
    cc.unload_ms = 200;
    CHECK(rig_cycle_init(&c, &cc) != 0);
}

int main(void)
{
    (void)check_rand_uniform;
    test_activation();
    test_profile_errors();
    test_status();
    test_latency();
    test_evlog();
    test_cycle();
    return test_summary("test_rig_parts");
}
