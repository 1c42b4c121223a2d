/*
 * test_hal_replay.c — the replay backend and the recorder on files:
 * a synthetic 10 s trial read back completely (every frame, every sample,
 * touchdown and peak force where the generator put them), re-recorded
 * identically; malformed lines reported at their line numbers; DROPCOUNT
 * notes counted as losses; timed replay keeps the log's pace; the
 * recorder's overflow accounting adds up; a full disk is reported.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "hal/can_if.h"
#include "hal/candump_log.h"
#include "hal/recorder.h"
#include "hal/rig_input.h"
#include "hal/rig_synth.h"
#include "check.h"
#include "hal/clock.h"

static char dir[] = "/tmp/test_hal_replay.XXXXXX";
static char path_log[256];
static char path_rec[256];

typedef struct collect {
    int64_t n;
    int64_t td_index;
    double peak_fz_n;
    int64_t peak_index;
} collect;

static void on_sample(void *ctx, const rig_processed *p)
{
    collect *c = ctx;
    c->n++;
    if (p->touchdown) {
        c->td_index = p->sample->index;
    }
    if (p->plate_zeroed && p->force_n[2] > c->peak_fz_n) {
        c->peak_fz_n = p->force_n[2];
        c->peak_index = p->sample->index;
    }
}

/* compare two logs frame line by frame line; returns the number of differences */
static long compare_logs(const char *a, const char *b, long *n_frames)
{
    FILE *fa = fopen(a, "r");
    FILE *fb = fopen(b, "r");
    candump_reader ra;
    candump_reader rb;
    candump_entry ea;
    candump_entry eb;
    long diff = 0;
    *n_frames = 0;
    if (fa == NULL || fb == NULL) {
        if (fa) fclose(fa);
        if (fb) fclose(fb);
        return -1;
    }
    candump_reader_init(&ra, fa);
    candump_reader_init(&rb, fb);
    for (;;) {
        int ka = candump_reader_next(&ra, &ea);
        int kb = candump_reader_next(&rb, &eb);
        if (ka != kb) {
            diff++;
            break;
        }
        if (ka <= 0) {
            break;
        }
        if (ea.kind != eb.kind || ea.frame.id != eb.frame.id || ea.frame.len != eb.frame.len ||
            ea.frame.t_us != eb.frame.t_us || memcmp(ea.frame.data, eb.frame.data, ea.frame.len) != 0) {
            diff++;
        }
        if (ea.kind == CANDUMP_FRAME) {
            (*n_frames)++;
        }
    }
    fclose(fa);
    fclose(fb);
    return diff;
}

static void test_trial(void)
{
    rig_synth_config sc;
    FILE *f;
    hal_can *can;
    hal_recorder *rec;
    hal_recorder_stats rst;
    static rig_input ri;
    collect c;
    long n_frames;
    double peak_ref = 0.0;
    double t;
    memset(&sc, 0, sizeof sc);
    sc.duration_s = 10.0;
    sc.touchdown_s = 5.0;
    TEST_CASE("synthetic 10 s trial: 40000 frames -> 10000 complete samples, no condition");
    f = fopen(path_log, "w");
    CHECK(f != NULL);
    if (f == NULL) {
        return;
    }
    CHECK(rig_synth_write_log(&sc, f, "can0") == 40000);
    fclose(f);
    CHECK(hal_replay_open(&can, path_log, HAL_REPLAY_FAST) == 0);
    /* the whole trial fits in the queue: replayed as fast as possible, the
     * 40000 frames arrive faster than the writer thread drains them on a
     * loaded machine, and a loss there (counted, as designed) is not what
     * this case tests; test_recorder_overflow covers the loss path */
    CHECK(hal_recorder_open(&rec, path_rec, "can0", 65536) == 0);
    memset(&c, 0, sizeof c);
    CHECK(rig_input_init(&ri, can, rec, NULL, path_log, 5, hal_issue_print_file, stdout, on_sample, &c) == 0);
    while (!ri.ended) {
        if (rig_input_poll(&ri, 1000) < 0) {
            break;
        }
    }
    rig_input_finish(&ri);
    CHECK(hal_recorder_close(rec, &rst) == 0);
    hal_can_close(can);
    CHECK(ri.stats.frames == 40000 && ri.stats.sensor_frames == 40000);
    CHECK(c.n == 10000 && ri.assembly.stats.complete == 10000);
    CHECK_MSG(hal_issues_total(&ri.issues) == 0, "%llu conditions", (unsigned long long)hal_issues_total(&ri.issues));
    TEST_CASE("touchdown and peak Fz where the generator put them");
    CHECK_MSG(c.td_index >= 5000 && c.td_index <= 5005, "touchdown at sample %lld", (long long)c.td_index);
    for (t = 0.0; t < 0.2; t += 0.0001) {
        double v = rig_synth_fz_n(&sc, t);
        if (v > peak_ref) {
            peak_ref = v;
        }
    }
    /* 1 N noise, 0.5 N steps, offset estimated from 200 samples */
    CHECK_NEAR(c.peak_fz_n, peak_ref, 5.0);
    CHECK(c.peak_index >= 5030 && c.peak_index <= 5040);
    TEST_CASE("the recorder's log of the replay equals the input, frame for frame with timestamps");
    CHECK(rst.frames_written == 40000 && rst.frames_lost == 0);
    CHECK(compare_logs(path_log, path_rec, &n_frames) == 0 && n_frames == 40000);
}

static void test_malformed(void)
{
    static const char *const lines[] = {
        "(1700000000.000000) can0 100#00000000000000A0",  /* 1 */
        "garbage",                                        /* 2 bad */
        "(1700000000.000100) can0 101#0000000000000000",  /* 3 */
        "(1700000000.000200) can0 110#00000000000000",    /* 4: wrong DLC 7 */
        "",                                               /* 5 blank */
        "(1700000000.000300) can0 111#000000000000000",   /* 6 bad: odd digits */
        "DROPCOUNT: dropped 4 CAN frames on 'can0' socket (total drops 4)", /* 7 */
        "(1700000000.000400) can0 123#R",                 /* 8: RTR */
        "(1700000000.000500) can0 20000004#0004000000000000", /* 9: error frame */
        "(1700000000.000600) can0 110##0112233",          /* 10: CAN FD (3 bytes) */
        "(1700000000.000700) can0 7FF#01",                /* 11: unknown id */
    };
    FILE *f = fopen(path_log, "w");
    hal_can *can;
    static rig_input ri;
    size_t i;
    TEST_CASE("malformed log: each bad line counted at its line; decoding goes on after it");
    if (f == NULL) {
        CHECK(0);
        return;
    }
    for (i = 0; i < sizeof lines / sizeof lines[0]; ++i) {
        fprintf(f, "%s\n", lines[i]);
    }
    fclose(f);
    CHECK(hal_replay_open(&can, path_log, HAL_REPLAY_FAST) == 0);
    CHECK(rig_input_init(&ri, can, NULL, NULL, "malformed.log", 100, hal_issue_print_file, stdout, NULL, NULL) == 0);
    while (!ri.ended && rig_input_poll(&ri, 100) >= 0) {
    }
    rig_input_finish(&ri);
    hal_can_close(can);
    CHECK(ri.issues.events[HAL_ISSUE_BAD_LINE] == 2);
    CHECK(ri.issues.events[HAL_ISSUE_WRONG_DLC] == 1);
    CHECK(ri.issues.events[HAL_ISSUE_KERNEL_DROPS] == 1 && ri.issues.amount[HAL_ISSUE_KERNEL_DROPS] == 4);
    CHECK(ri.issues.events[HAL_ISSUE_RTR] == 1);
    CHECK(ri.issues.events[HAL_ISSUE_ERROR_FRAME] == 1);
    CHECK(ri.issues.events[HAL_ISSUE_FD_FRAME] == 1);
    CHECK(ri.issues.events[HAL_ISSUE_UNKNOWN_ID] == 1);
    CHECK(ri.stats.frames == 7); /* lines 1, 3, 4, 8, 9, 10, 11 */
    TEST_CASE("malformed log: the replay backend names the lines");
    {
        hal_can_event ev;
        long bad_lines[4];
        int nb = 0;
        CHECK(hal_replay_open(&can, path_log, HAL_REPLAY_FAST) == 0);
        while (hal_can_recv(can, &ev) == 1 && ev.kind != HAL_EV_END) {
            if (ev.kind == HAL_EV_BAD_INPUT && nb < 4) {
                bad_lines[nb++] = ev.line;
            }
        }
        hal_can_close(can);
        CHECK(nb == 2 && bad_lines[0] == 2 && bad_lines[1] == 6);
    }
}

static void test_timed(void)
{
    rig_synth_config sc;
    FILE *f;
    hal_can *can;
    hal_can_event ev;
    int64_t t0;
    int64_t dt;
    long frames = 0;
    memset(&sc, 0, sizeof sc);
    sc.duration_s = 0.3;
    TEST_CASE("timed replay of 0.3 s of log takes 0.3 s");
    f = fopen(path_log, "w");
    if (f == NULL) {
        CHECK(0);
        return;
    }
    rig_synth_write_log(&sc, f, "can0");
    fclose(f);
    CHECK(hal_replay_open(&can, path_log, HAL_REPLAY_TIMED) == 0);
    t0 = (clock_mono_us() / 1000);
    for (;;) {
        int r = hal_can_recv(can, &ev);
        if (r == 1 && ev.kind == HAL_EV_END) {
            break;
        }
        if (r == 1) {
            frames++;
        } else {
            hal_can_wait(can, 10);
        }
    }
    dt = (clock_mono_us() / 1000) - t0;
    hal_can_close(can);
    CHECK(frames == 1200);
    /* the last frame is at 299.36 ms */
    CHECK_MSG(dt >= 295 && dt < 1000, "took %lld ms", (long long)dt);
}

static void test_recorder_overflow(void)
{
    hal_recorder *rec;
    hal_recorder_stats st;
    FILE *f;
    candump_reader rd;
    candump_entry e;
    long frame_lines = 0;
    unsigned long noted_lost = 0;
    int i;
    int refused = 0;
    TEST_CASE("recorder overflow: queued + lost = offered; the log's notes add up to the loss");
    CHECK(hal_recorder_open(&rec, path_rec, "can0", 4) == 0);
    for (i = 0; i < 20000; ++i) {
        hal_can_frame fr;
        memset(&fr, 0, sizeof fr);
        fr.id = (uint32_t)(i & 0x7FF);
        fr.len = 8;
        fr.t_us = i;
        if (hal_recorder_frame(rec, &fr) != 0) {
            refused++;
        }
    }
    CHECK(hal_recorder_close(rec, &st) == 0);
    CHECK(st.frames_queued + st.frames_lost == 20000);
    CHECK((long)st.frames_lost == refused);
    f = fopen(path_rec, "r");
    if (f == NULL) {
        CHECK(0);
        return;
    }
    candump_reader_init(&rd, f);
    while (candump_reader_next(&rd, &e) == 1) {
        if (e.kind == CANDUMP_FRAME) {
            frame_lines++;
        } else if (e.kind == CANDUMP_OVERFLOW) {
            noted_lost += e.dropped;
        }
    }
    fclose(f);
    CHECK((uint64_t)frame_lines == st.frames_written && st.frames_written == st.frames_queued);
    CHECK(noted_lost == st.frames_lost);
    printf("  (recorder with a 4-entry queue: %llu of 20000 frames lost and noted)\n",
           (unsigned long long)st.frames_lost);

    TEST_CASE("recorder on a full disk (/dev/full): write errors counted, close reports ENOSPC");
    if (access("/dev/full", W_OK) == 0) {
        CHECK(hal_recorder_open(&rec, "/dev/full", "can0", 0) == 0);
        for (i = 0; i < 5000; ++i) {
            hal_can_frame fr;
            memset(&fr, 0, sizeof fr);
            fr.id = 0x100;
            fr.len = 8;
            hal_recorder_frame(rec, &fr);
        }
        CHECK(hal_recorder_close(rec, &st) == -ENOSPC);
        CHECK(st.write_errors > 0 && st.frames_written < 5000);
    } else {
        printf("  /dev/full not writable here: case not run\n");
        CHECK(0);
    }
}

int main(void)
{
    (void)check_rand_uniform;
    (void)check_rand64;
    if (mkdtemp(dir) == NULL) {
        printf("mkdtemp failed\n");
        return 1;
    }
    snprintf(path_log, sizeof path_log, "%s/trial.log", dir);
    snprintf(path_rec, sizeof path_rec, "%s/recorded.log", dir);
    test_trial();
    test_malformed();
    test_timed();
    test_recorder_overflow();
    remove(path_log);
    remove(path_rec);
    rmdir(dir);
    return test_summary("test_hal_replay");
}
