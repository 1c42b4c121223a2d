/*
 * test_hal_replay_timing.c — a timed replay of a log whose time jumps
 * (issue 15 item 4): one frame stamped in the far future must not stall it
 * (it waited for that time, with no output), and after the log's time steps
 * back the later frames still come at the log's pace (they came at once).
 * Bounds: the lower ones are what pacing must take (robust to a loaded
 * machine); the upper ones only tell pacing from a stall (seconds of slack).
 * A directory as the log is refused as one (item 10).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hal/can_if.h"
#include "hal/clock.h"
#include "check.h"

static char path[64];

/* n frames 1 ms apart from t0_s, then n more from t1_s (seconds); one extra
 * frame stamped far_s in the middle if far_s > 0 */
static void write_log(double t0_s, double t1_s, int n, double far_s)
{
    FILE *f = fopen(path, "w");
    int i;
    for (i = 0; i < 2 * n; ++i) {
        double t = (i < n ? t0_s : t1_s) + (i % n) * 0.001;
        fprintf(f, "(%017.6f) can0 100#%02X\n", t, i & 0xFF);
        if (i == n / 2 && far_s > 0.0) {
            fprintf(f, "(%017.6f) can0 101#00\n", far_s);
        }
    }
    fclose(f);
}

/* replay at the log's pace until the end or deadline_ms; frames and ms taken */
static int64_t run_timed(int64_t deadline_ms, long *frames, uint64_t *jumps)
{
    hal_can *can;
    hal_can_event ev;
    int64_t t0 = clock_mono_us();
    *frames = 0;
    if (hal_replay_open(&can, path, HAL_REPLAY_TIMED) != 0) {
        return -1;
    }
    while ((clock_mono_us() - t0) / 1000 < deadline_ms) {
        int r = hal_can_recv(can, &ev);
        if (r == 1 && ev.kind == HAL_EV_END) {
            break;
        }
        if (r == 1) {
            (*frames)++;
        } else {
            hal_can_wait(can, 10);
        }
    }
    *jumps = can->stats.time_jumps;
    hal_can_close(can);
    return (clock_mono_us() - t0) / 1000;
}

static void test_far_future(void)
{
    long frames;
    uint64_t jumps;
    int64_t ms;
    TEST_CASE("timed replay: a frame stamped in the year 2286 does not stall it; the rest keep the log's pace");
    /* 2 x 150 frames over 0.3 s in all, one frame at 9999999999 s in between */
    write_log(1700000000.0, 1700000000.150, 150, 9999999999.0);
    ms = run_timed(10000, &frames, &jumps);
    printf("  %ld frames in %lld ms, %llu time jumps\n", frames, (long long)ms, (unsigned long long)jumps);
    CHECK_MSG(frames == 301 && ms >= 280 && ms < 5000, "%ld frames, %lld ms", frames, (long long)ms);
    /* the jump to 2286 and the step back from it */
    CHECK(jumps == 2);
}

static void test_step_back(void)
{
    long frames;
    uint64_t jumps;
    int64_t ms;
    TEST_CASE("timed replay: after the log's time steps back 10 s, the later frames still come at its pace");
    write_log(1700000010.0, 1700000000.0, 200, 0.0); /* 0.2 s, then 0.2 s stamped 10 s earlier */
    ms = run_timed(10000, &frames, &jumps);
    printf("  %ld frames in %lld ms, %llu time jumps\n", frames, (long long)ms, (unsigned long long)jumps);
    /* at the log's pace 0.199 + 0.199 s; all at once after the step was ~0.2 s in all */
    CHECK_MSG(frames == 400 && ms >= 380 && ms < 5000, "%ld frames, %lld ms", frames, (long long)ms);
    CHECK(jumps == 1);
}

static void test_directory(void)
{
    hal_can *can = NULL;
    TEST_CASE("a directory as the log is refused as one (-EISDIR), before anything is read");
    CHECK(hal_replay_open(&can, "/tmp", HAL_REPLAY_FAST) == -EISDIR && can == NULL);
}

int main(void)
{
    (void)check_rand_uniform;
    (void)check_rand64;
    snprintf(path, sizeof path, "/tmp/test_hal_replay_timing_%d.log", (int)getpid());
    test_far_future();
    test_step_back();
    test_directory();
    remove(path);
    return test_summary("test_hal_replay_timing");
}
