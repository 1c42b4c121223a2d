/*
 * test_rig_engine.c — the live rig's engine (host/rig/engine.h) on SYNTHETIC
 * landing streams (host/rig/cycle.h):
 *   - with the trial's ramps, PRED_GRF / PRED_INTERNAL equal the model run of
 *     `landing simulate` (gm_run_q) at each sample's time, value for value;
 *   - the forecast done at once, inline (any split of idle work) and on the
 *     worker thread gives identical frames; with ramps it equals the final
 *     peak exactly (the inputs ahead are known);
 *   - states: touchdown, landing length, re-arm after unloading, a second
 *     landing; RIG_CMD arm / disarm / reset / select and their refusals;
 *   - TD_* frames: used when fresh (the model's start differs), stale ones
 *     counted and not used, late ones counted;
 *   - faults: a short gap held and flagged, a long one aborts the landing,
 *     an incomplete sample held, a saturated channel flagged, arithmetic
 *     saturation in a too-long landing flagged and counted (no crash).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host/model/gm_build.h"
#include "host/model/gm_run.h"
#include "check.h"
#include "rig_harness.h"

/* count heap allocations while `counting`. Normally by interposing malloc,
 * calloc and realloc (glibc: forward to its allocator); under AddressSanitizer
 * (make check) that would bypass ASan's allocator, so its allocation hook
 * counts instead — the no-allocation check stays real in both builds. */
static volatile int counting; /* volatile: the compiler may assume malloc reads no program state */
static volatile long n_alloc;
#if defined(__SANITIZE_ADDRESS__)
int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void *, size_t),
                                               void (*free_hook)(const volatile void *));
static void on_malloc(const volatile void *p, size_t n)
{
    (void)p;
    (void)n;
    n_alloc += counting;
}
static void on_free(const volatile void *p)
{
    (void)p;
}
static void install_alloc_counter(void)
{
    __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}
#else
extern void *__libc_malloc(size_t n);
extern void *__libc_calloc(size_t n, size_t m);
extern void *__libc_realloc(void *p, size_t n);
void *malloc(size_t n)
{
    n_alloc += counting;
    return __libc_malloc(n);
}
void *calloc(size_t n, size_t m)
{
    n_alloc += counting;
    return __libc_calloc(n, m);
}
void *realloc(void *p, size_t n)
{
    n_alloc += counting;
    return __libc_realloc(p, n);
}
static void install_alloc_counter(void)
{
}
#endif

static rig_profile prof_ramps;
static rig_models ms_ramps;
static rig_profile prof_emg;
static rig_models ms_emg;
static harness h;
static harness h2;

typedef struct sim_trace {
    int n;
    double fz[4000];
    double jrf_ankle[4000];
    double jrf_knee[4000];
    double shank[4000];
} sim_trace;
static sim_trace tr;

static void on_sim(void *ctx, const gm_sample *s)
{
    sim_trace *t = ctx;
    if (t->n < 4000) {
        t->fz[t->n] = s->grf_vert_n;
        t->jrf_ankle[t->n] = s->jrf_n[0];
        t->jrf_knee[t->n] = s->jrf_n[1];
        t->shank[t->n] = s->bone_torque_nm[0];
        t->n++;
    }
}

static int16_t raw16(const hal_can_frame *f, int off)
{
    return (int16_t)(uint16_t)(f->data[off] | (f->data[off + 1] << 8));
}

static int16_t enc(double v, double scale)
{
    double r = floor(v / scale + 0.5);
    return (int16_t)(r > 32767 ? 32767 : (r < -32768 ? -32768 : r));
}

static void cycle(rig_cycle *c, uint64_t seed)
{
    rig_cycle_config cc;
    memset(&cc, 0, sizeof cc);
    cc.seed = seed;
    rig_cycle_init(c, &cc);
}

static int frames_equal_q(const harness *a, const harness *b, int quiet)
{
    int i;
    if (a->n_out != b->n_out) {
        if (!quiet) {
            printf("  %d frames vs %d\n", a->n_out, b->n_out);
        }
        return 0;
    }
    for (i = 0; i < a->n_out; ++i) {
        if (a->out[i].id != b->out[i].id || memcmp(a->out[i].data, b->out[i].data, 8) != 0) {
            if (!quiet) {
                printf("  frame %d differs (id 0x%X)\n", i, (unsigned)a->out[i].id);
            }
            return 0;
        }
    }
    return 1;
}

static int frames_equal(const harness *a, const harness *b)
{
    return frames_equal_q(a, b, 0);
}

/* PRED_GRF / PRED_INTERNAL of h against simulate's run: sample j is the
 * model at n_back + n_sub j steps from the contact (the first of the
 * sample's n_sub steps; n_back: the steps from the fitted contact to the
 * trigger sample), as the zeroed plate reads it (never below zero). */
static void check_vs_simulate(const harness *hh, int n_back)
{
    gm_run_info info;
    int i;
    int j = 0;
    int mism = 0;
    int mism_int = 0;
    tr.n = 0;
    gm_run_q(&ms_ramps.spec[0], prof_ramps.landing_samples * 0.001 + n_back * ms_ramps.spec[0].dt_s + 0.001, on_sim,
             &tr, &info);
    CHECK(tr.n >= n_back + ms_ramps.n_sub * prof_ramps.landing_samples);
    CHECK(h_count(hh, RIG_ID_PRED_GRF, 0) == prof_ramps.landing_samples);
    for (i = 0; i < hh->n_out; ++i) {
        const hal_can_frame *f = &hh->out[i];
        if (f->id == RIG_ID_PRED_GRF) {
            int k = n_back + ms_ramps.n_sub * j; /* the first of the sample's model steps */
            double want = tr.fz[k] < 0.0 ? 0.0 : tr.fz[k];
            if (raw16(f, 0) != enc(want, 0.5)) {
                if (mism++ < 3) {
                    printf("  sample %d: PRED_GRF Fz raw %d, simulate %d\n", j, raw16(f, 0), enc(want, 0.5));
                }
            }
            j++;
        } else if (f->id == RIG_ID_PRED_INTERNAL) {
            int k = n_back + ms_ramps.n_sub * (j - 1);
            if (raw16(f, 0) != enc(tr.jrf_ankle[k], 1.0) || raw16(f, 2) != enc(tr.jrf_knee[k], 1.0) ||
                raw16(f, 4) != enc(tr.shank[k], 0.1)) {
                mism_int++;
            }
        }
    }
    CHECK_MSG(mism == 0, "%d of %d PRED_GRF differ from simulate", mism, j);
    CHECK(mism_int == 0 && h_count(hh, RIG_ID_PRED_INTERNAL, 0) == prof_ramps.landing_samples / 10);
    CHECK(hh->e.n.landings == 1 && hh->e.n.overflow_samples == 0);
}

static void test_ramps_equal_simulate(void)
{
    rig_cycle c;
    int i;
    int j = 0;
    TEST_CASE("ramps, model from the trigger sample (model_start = trigger): PRED_GRF and PRED_INTERNAL are "
              "landing simulate's run, sample for sample");
    cycle(&c, 1);
    prof_ramps.model_start = RIG_START_AT_TRIGGER;
    CHECK(h_init(&h, &prof_ramps, &ms_ramps, RIG_FC_SYNC) == 0);
    h_samples(&h, &c, 0, 999);
    h_finish(&h);
    CHECK(h.e.n_back == 0);
    check_vs_simulate(&h, 0);
    h_free(&h);
    prof_ramps.model_start = RIG_START_AT_CONTACT;
    TEST_CASE("ramps, model from the fitted contact (the profile's): the same run, n_back steps on, sample for sample");
    cycle(&c, 1);
    CHECK(h_init(&h, &prof_ramps, &ms_ramps, RIG_FC_SYNC) == 0);
    h_samples(&h, &c, 0, 999);
    h_finish(&h);
    printf("  contact fitted %.2f ms before the trigger: %d steps\n", h.e.contact_lag_s * 1e3, (int)h.e.n_back);
    CHECK(h.e.contact_lag_s >= 0.0 && h.e.n_back >= 1 && h.e.n_back <= 2 * prof_ramps.contact_max_samples);
    check_vs_simulate(&h, (int)h.e.n_back);
    TEST_CASE("ramps: every forecast equals the landing's final peak (nothing ahead is unknown)");
    {
        double peak = -1e9;
        int peak_j = -1;
        int bad = 0;
        int n_fc = 0;
        for (i = 0, j = 0; i < h.n_out; ++i) {
            if (h.out[i].id == RIG_ID_PRED_GRF) {
                if (raw16(&h.out[i], 0) * 0.5 > peak) {
                    peak = raw16(&h.out[i], 0) * 0.5;
                    peak_j = j;
                }
                j++;
            }
        }
        for (i = 0; i < h.n_out; ++i) {
            if (h.out[i].id == RIG_ID_PRED_FORECAST) {
                n_fc++;
                if (raw16(&h.out[i], 0) * 0.5 != peak || (uint16_t)raw16(&h.out[i], 2) != (uint16_t)(peak_j * 10) ||
                    !(h.out[i].data[7] & RIG_FLAG_FORECAST_VALID)) {
                    bad++;
                }
            }
        }
        CHECK(n_fc == prof_ramps.landing_samples / 10 - 1 && bad == 0);
    }
    h_free(&h);
}

static void run_emg(harness *hh, int mode, int idle, uint64_t seed)
{
    rig_cycle c;
    cycle(&c, seed);
    h_init(hh, &prof_emg, &ms_emg, mode);
    hh->idle_steps = idle;
    h_samples(hh, &c, 0, 1999);
    h_finish(hh);
}

static void test_modes_identical(void)
{
    TEST_CASE("EMG: forecast at once, inline (no idle / 3-step chunks / all idle) and threaded: identical frames");
    run_emg(&h, RIG_FC_SYNC, 0, 3);
    CHECK(h.e.n.landings == 2 && h_count(&h, RIG_ID_PRED_GRF, 0) == 200);
    CHECK(h_count(&h, RIG_ID_PRED_FORECAST, RIG_FLAG_FORECAST_VALID) == 18);
    run_emg(&h2, RIG_FC_INLINE, 0, 3);
    CHECK(frames_equal(&h, &h2) && h2.e.n.forecast_idle_steps == 0 && h2.e.n.forecast_forced_steps > 0);
    h_free(&h2);
    run_emg(&h2, RIG_FC_INLINE, 3, 3);
    CHECK(frames_equal(&h, &h2) && h2.e.n.forecast_idle_steps > 0 && h2.e.n.forecast_forced_steps > 0);
    h_free(&h2);
    run_emg(&h2, RIG_FC_INLINE, -1, 3);
    CHECK(frames_equal(&h, &h2) && h2.e.n.forecast_forced_steps == 0);
    h_free(&h2);
    run_emg(&h2, RIG_FC_THREAD, 0, 3);
    CHECK(frames_equal(&h, &h2) && h2.e.n.forecasts_late == 0 && h2.worker.jobs == 18);
    h_free(&h2);
    TEST_CASE("EMG: the predictions follow the EMG (another noise seed, other frames)");
    run_emg(&h2, RIG_FC_SYNC, 0, 4);
    CHECK(!frames_equal_q(&h, &h2, 1));
    h_free(&h2);
    h_free(&h);
}

static void test_states_and_commands(void)
{
    rig_cycle c;
    int64_t t0;
    TEST_CASE("states: landing -> done -> re-armed after the plate is unloaded -> second landing");
    cycle(&c, 1);
    t0 = c.cfg.t0_us;
    h_init(&h, &prof_emg, &ms_emg, RIG_FC_SYNC);
    h_samples(&h, &c, 0, 450);
    CHECK(h.e.state == RIG_LANDING || h.e.state == RIG_DONE);
    h_samples(&h, &c, 451, 898);
    CHECK(h.e.state == RIG_DONE && h.e.n.landings == 1);
    h_samples(&h, &c, 899, 899); /* the 100th unloaded sample since the step-off at 800 */
    CHECK(h.e.state == RIG_ARMED);
    h_samples(&h, &c, 900, 1400);
    CHECK(h.e.state == RIG_LANDING && h.e.n.landings == 2 && h.e.td_index == 1400);
    TEST_CASE("commands: refused during a landing (arm, reset, select), disarm stops it");
    h_cmd(&h, 1, 0, t0 + 1400500);
    h_cmd(&h, 3, 0, t0 + 1400600);
    h_cmd(&h, 4, 2, t0 + 1400700);
    CHECK(h.e.n.commands_refused == 3 && h.e.state == RIG_LANDING && h.e.trial == 0);
    h_samples(&h, &c, 1401, 1410);
    h_cmd(&h, 2, 0, t0 + 1410500);
    CHECK(h.e.state == RIG_IDLE && h.e.n.landings_aborted == 1);
    TEST_CASE("commands: idle ignores touchdown; select 2 then arm: the next landing uses back-somersault");
    h_samples(&h, &c, 1411, 2399);
    CHECK(h.e.n.landings == 2);
    h_cmd(&h, 4, 2, t0 + 2399500);
    h_cmd(&h, 4, 7, t0 + 2399600); /* not in the profile's select list */
    h_cmd(&h, 9, 0, t0 + 2399700); /* unknown command */
    h_cmd(&h, 1, 0, t0 + 2399800);
    CHECK(h.e.trial == 1 && h.e.state == RIG_ARMED && h.e.n.commands_refused == 5);
    h_samples(&h, &c, 2400, 3499);
    CHECK(h.e.n.landings == 3 && strcmp(prof_emg.trial_name[h.e.trial], "back-somersault") == 0);
    TEST_CASE("commands: reset restarts the counters (loop) and re-arms");
    h_cmd(&h, 3, 0, t0 + 3499500);
    CHECK(h.e.reset_requested == 1 && h.e.state == RIG_ARMED);
    h_free(&h);
}

static void td_frames_at(harness *hh, const gm_spec *s, double v_down, int64_t t_us, int groups)
{
    const double deg = 180.0 / M_PI;
    double body[4] = { -v_down, s->td.v_horiz_mps, 90.0 - s->q0[6] * deg, -s->qd0[6] * deg };
    double ang[4] = { s->td.shoulder_deg, s->td.hip_deg, s->td.knee_deg, s->td.ankle_deg };
    double rat[4] = { s->td.shoulder_dps, s->td.hip_dps, s->td.knee_dps, s->td.ankle_dps };
    const double *v[3] = { body, ang, rat };
    int g;
    for (g = 0; g < 3; ++g) {
        hal_can_frame f;
        if (!(groups & (1 << g))) {
            continue;
        }
        rig_encode(rig_message_by_id(RIG_ID_TD_BODY + (uint32_t)g), v[g], &f);
        f.t_us = t_us + g;
        h_frame(hh, &f);
    }
}

static void test_td_frames(void)
{
    rig_cycle c;
    int64_t t0;
    const gm_spec *s = &ms_emg.spec[0];
    double q_trial;
    TEST_CASE("TD frames: the trial's own values reproduce its touchdown state (to the frames' resolution)");
    cycle(&c, 1);
    t0 = c.cfg.t0_us;
    h_init(&h, &prof_emg, &ms_emg, RIG_FC_SYNC);
    h_samples(&h, &c, 0, 349);
    td_frames_at(&h, s, s->td.v_down_mps, t0 + 349600, 7);
    CHECK(h.e.td_ready == 1);
    h_samples(&h, &c, 350, 400);
    CHECK(h.e.n.landings_from_td == 1 && h.e.landing_td == 1);
    q_trial = s->qd0[1];
    CHECK_NEAR(r_to_double(h.e.model.qd0[1]), q_trial, 0.002);
    CHECK_NEAR(r_to_double(h.e.model.qd0[6]), s->qd0[6], 0.1 * M_PI / 180.0);
    CHECK_NEAR(r_to_double(h.e.model.q0[6]), s->q0[6], 0.0002);
    TEST_CASE("TD frames: a different vertical velocity changes the landing; late frames counted, unused");
    td_frames_at(&h, s, 3.0, t0 + 400700, 1);
    CHECK(h.e.n.td_late == 1);
    h_samples(&h, &c, 401, 1349);
    td_frames_at(&h, s, 3.0, t0 + 1349600, 7);
    h_samples(&h, &c, 1350, 1401);
    CHECK(h.e.n.landings_from_td == 2);
    CHECK(fabs(r_to_double(h.e.model.qd0[1]) - q_trial) > 2.0);
    TEST_CASE("TD frames: older than td_max_age at touchdown: stale, counted, the trial's state used");
    h_samples(&h, &c, 1402, 1799);
    td_frames_at(&h, s, 3.0, t0 + 1799600, 7); /* 601 samples before the next touchdown */
    h_samples(&h, &c, 1800, 2401);
    CHECK(h.e.n.td_stale == 3 && h.e.landing_td == 0 && h.e.n.landings == 3);
    TEST_CASE("TD frames: only TD_BODY came: used, the angles and rates from the trial");
    h_samples(&h, &c, 2402, 3349);
    td_frames_at(&h, s, 4.0, t0 + 3349600, 1);
    h_samples(&h, &c, 3350, 3401);
    CHECK(h.e.landing_td == 1 && h.e.n.landings_from_td == 3);
    TEST_CASE("TD frames: impossible values (upward CoM velocity) rejected, the trial's state used");
    h_samples(&h, &c, 3402, 4349);
    td_frames_at(&h, s, -2.0, t0 + 4349600, 7);
    h_samples(&h, &c, 4350, 4401);
    CHECK(h.e.n.td_rejected >= 1 && h.e.landing_td == 0);
    h_free(&h);
}

/* the frames of sample k, minus those in skip_mask (bit = frame 0..3) */
static void sample_minus(harness *hh, rig_cycle *c, int64_t k, unsigned skip_mask, int saturate)
{
    hal_can_frame f[4];
    int i;
    rig_cycle_sample(c, k, f);
    if (saturate) {
        f[0].data[7] |= 1u;
    }
    for (i = 0; i < 4; ++i) {
        if (!(skip_mask & (1u << i))) {
            h_frame(hh, &f[i]);
        }
    }
}

static void test_faults(void)
{
    rig_cycle c;
    int i;
    int held = 0;
    int sat = 0;
    TEST_CASE("faults: a 5-sample gap in a landing: 5 held PRED_GRF (flag bit 2), seq continuous, counted");
    cycle(&c, 1);
    h_init(&h, &prof_emg, &ms_emg, RIG_FC_SYNC);
    h_samples(&h, &c, 0, 419);
    h_samples(&h, &c, 425, 429);
    sample_minus(&h, &c, 430, 1u, 0);      /* FP_FORCE missing */
    sample_minus(&h, &c, 431, 4u, 1);      /* EMG_A missing, plate saturated */
    h_samples(&h, &c, 432, 999);
    h_finish(&h);
    for (i = 0; i < h.n_out; ++i) {
        if (h.out[i].id == RIG_ID_PRED_GRF) {
            held += (h.out[i].data[7] & RIG_FLAG_HELD) != 0;
            sat += (h.out[i].data[7] & RIG_FLAG_OVERFLOW) != 0;
        }
    }
    CHECK(h_count(&h, RIG_ID_PRED_GRF, 0) == 100 && h.e.n.held == 5 && h.e.n.gaps_seen == 5);
    CHECK_MSG(held == 7 && h.e.n.incomplete == 2, "held %d incomplete %llu", held,
              (unsigned long long)h.e.n.incomplete);
    CHECK(sat >= 1 && h.e.n.saturated == 1);
    {
        int ok = 1;
        int last = -1;
        for (i = 0; i < h.n_out; ++i) {
            if (h.out[i].id == RIG_ID_PRED_GRF) {
                if (last >= 0 && h.out[i].data[6] != (uint8_t)(last + 1)) {
                    ok = 0;
                }
                last = h.out[i].data[6];
            }
        }
        CHECK(ok);
    }
    h_free(&h);
    TEST_CASE("faults: a gap longer than max_gap_ms aborts the landing (fault state), then re-arms");
    h_init(&h, &prof_emg, &ms_emg, RIG_FC_SYNC);
    h_samples(&h, &c, 0, 419);
    h_samples(&h, &c, 480, 490); /* the assembler emits 480.. once its window has moved on */
    CHECK(h.e.state == RIG_FAULT && h.e.n.landings_aborted == 1 && h_count(&h, RIG_ID_PRED_GRF, 0) == 20);
    h_samples(&h, &c, 482, 1499);
    CHECK(h.e.n.landings == 2);
    h_free(&h);
}

static void test_no_allocation(void)
{
    rig_cycle c;
    TEST_CASE("step path: no heap allocation from frame to prediction (decode, assembly, plate, EMG, model, "
              "forecast, TD frames, commands, faults)");
    cycle(&c, 5);
    h_init(&h, &prof_emg, &ms_emg, RIG_FC_INLINE);
    h.idle_steps = 4;
    h_samples(&h, &c, 0, 299);
    n_alloc = 0;
    counting = 1;
    td_frames_at(&h, &ms_emg.spec[0], 5.0, c.cfg.t0_us + 349600, 7);
    h_samples(&h, &c, 300, 419);
    h_samples(&h, &c, 425, 1399); /* a gap, two landings, re-arming */
    h_cmd(&h, 4, 2, c.cfg.t0_us + 1399500);
    h_samples(&h, &c, 1400, 1999);
    counting = 0;
    CHECK(h.e.n.landings == 2 && h.e.n.landings_from_td == 1 && h.e.n.held == 5);
    CHECK_MSG(n_alloc == 0, "%ld allocations", n_alloc);
    h_free(&h);
    {
        /* the counter itself counts (else the check above could not fail) */
        void *volatile p;
        counting = 1;
        p = malloc(64);
        counting = 0;
        CHECK_MSG(n_alloc == 1, "the allocation counter saw %ld of 1 allocation", n_alloc);
        free(p);
        n_alloc = 0;
    }
}

static void test_overflow(void)
{
    static rig_profile p;
    static rig_models m;
    static const char *text =
        "[rig]\nmodel = 3 ; test\ntrial = handspring ; test\nactivation = ramps ; test\n"
        "landing_ms = 300 ; test: beyond the model's 0.1 s, with the old stop damper below, the run saturates\n"
        "forecast_every = 50 ; test\n";
    rig_cycle c;
    int flagged = 0;
    int i;
    TEST_CASE("overflow: a 300 ms landing saturates the core: frames flagged (bit 1), counted, no crash");
    CHECK(h_profile_text(text, &p, &m) == 0);
    /* The landings of data/ no longer saturate (issue 17 made the ankle's
     * plantarflexion stop critically damped; issue 12 halved model 3's
     * step to 0.25 ms). With the 0.5 N m s/deg the stop had and the 0.5 ms
     * step it ran at, this one's foot mode sits at RK4's stability limit
     * and the run diverges from about 0.17 s: a model known to saturate. */
    m.spec[0].limit_c_max_nms_per_deg[0] = 0.5;
    m.spec[0].dt_s = 0.0005;
    m.n_sub = 2;
    gm_build(&m.spec[0], &m.model[0]);
    cycle(&c, 1);
    h_init(&h, &p, &m, RIG_FC_SYNC);
    h_samples(&h, &c, 0, 999);
    for (i = 0; i < h.n_out; ++i) {
        if (h.out[i].id == RIG_ID_PRED_GRF && (h.out[i].data[7] & RIG_FLAG_OVERFLOW)) {
            flagged++;
        }
    }
    CHECK_MSG(h.e.n.overflow_samples > 0 && flagged >= (int)h.e.n.overflow_samples, "overflow samples %llu, flagged %d",
              (unsigned long long)h.e.n.overflow_samples, flagged);
    CHECK(h_count(&h, RIG_ID_PRED_GRF, 0) == 300 && h.e.n.landings == 1);
    CHECK(h.e.n.forecast_overflow > 0);
    h_free(&h);
}

int main(void)
{
    install_alloc_counter();
    (void)check_rand_uniform;
    if (rig_profile_load("handspring-ramps", NULL, &prof_ramps, &ms_ramps) != 0 ||
        rig_profile_load("handspring-emg", NULL, &prof_emg, &ms_emg) != 0) {
        printf("FAIL cannot load the example profiles\n");
        return test_summary("test_rig_engine");
    }
    test_ramps_equal_simulate();
    test_modes_identical();
    test_states_and_commands();
    test_td_frames();
    test_faults();
    test_no_allocation();
    test_overflow();
    return test_summary("test_rig_engine");
}
