/*
 * test_hal_timeline.c — seq and time judged together (hal/seq_timeline.c,
 * issue 15 items 1, 2, 9): a bad timestamp, a step of the clock forward or
 * back, a restarted sensor counter, a corrupt seq and a stream stamped far
 * faster than real time each give the right sample indices and one located
 * report, and every frame is accounted for exactly once (merged, duplicate,
 * late or discarded). Before: one frame stamped +100 s made 100 095
 * "missing" samples and re-indexed the rest, a +1 s step did the same, a seq
 * restart lost its samples as "duplicate ... already emitted" with no gap,
 * and a 10 s step back was never reported.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/can_if.h"
#include "hal/rig_input.h"
#include "check.h"

#define N_MAX 2000
#define T0_US 1700000000000000ll

static int64_t got_index[N_MAX];
static uint8_t got_parts[N_MAX];
static int n_got;
static hal_issue last[HAL_ISSUE_COUNT];
static char last_detail[HAL_ISSUE_COUNT][160];
static hal_can *can;
static rig_input ri;

static void on_sample(void *ctx, const rig_processed *p)
{
    (void)ctx;
    if (n_got < N_MAX) {
        got_index[n_got] = p->sample->index;
        got_parts[n_got] = p->sample->parts;
        n_got++;
    }
}

static void keep(void *ctx, const hal_issue *is, const char *source)
{
    (void)ctx;
    (void)source;
    last[is->kind] = *is;
    snprintf(last_detail[is->kind], sizeof last_detail[0], "%s", is->detail != NULL ? is->detail : "");
    last[is->kind].detail = last_detail[is->kind];
}

static void setup(void)
{
    n_got = 0;
    memset(last, 0, sizeof last);
    if (can != NULL) {
        hal_can_close(can);
    }
    CHECK(hal_loopback_open(&can, 1 << 16, 0) == 0);
    CHECK(rig_input_init(&ri, can, NULL, NULL, "t.log", 1000, keep, NULL, on_sample, NULL) == 0);
}

static const uint32_t ids[4] = { RIG_ID_FP_FORCE, RIG_ID_FP_MOMENT, RIG_ID_EMG_A, RIG_ID_EMG_B };

static void inject(uint32_t id, unsigned seq, int64_t t_us)
{
    hal_can_frame f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.len = 8;
    f.data[4] = 0x40; /* Fz 8192 counts: a loaded plate, nothing special */
    f.data[6] = (uint8_t)seq;
    f.t_us = t_us;
    CHECK(hal_loopback_inject(can, &f) == 0);
}

/* the four frames of one sample: seq, and the time of its first frame */
static void sample(unsigned seq, int64_t t_us)
{
    int p;
    for (p = 0; p < 4; ++p) {
        inject(ids[p], seq, t_us + p * 120);
    }
}

static void run(void)
{
    while (rig_input_poll(&ri, 1 << 20) > 0) {
    }
    rig_input_finish(&ri);
}

/* indices first, first+1, ... n of them, every sample complete */
static int continuous(int64_t first, int n)
{
    int i;
    if (n_got != n) {
        printf("  %d samples, wanted %d\n", n_got, n);
        return 0;
    }
    for (i = 0; i < n; ++i) {
        if (got_index[i] != first + i || got_parts[i] != SAMPLE_ALL_PARTS) {
            printf("  sample %d: index %lld parts 0x%x\n", i, (long long)got_index[i], got_parts[i]);
            return 0;
        }
    }
    return 1;
}

static int accounted(void)
{
    const sample_asm_stats *s = &ri.assembly.stats;
    return s->frames == s->merged + s->duplicates + s->late + s->discarded;
}

static uint64_t ev(hal_issue_kind k)
{
    return ri.issues.events[k];
}

/* every condition but the plate's "no touchdown" (these frames never load it) */
static uint64_t conditions(void)
{
    return hal_issues_total(&ri.issues) - ri.issues.events[HAL_ISSUE_NO_TOUCHDOWN];
}

static void test_bad_stamp(void)
{
    int k;
    TEST_CASE("one frame stamped +100 s mid-trial: its seq kept, no gap, one located 'timestamp jump'");
    setup();
    for (k = 0; k < 600; ++k) {
        int p;
        for (p = 0; p < 4; ++p) {
            int64_t t = T0_US + k * 1000 + p * 120;
            inject(ids[p], (unsigned)(k % 256), (k == 300 && p == 0) ? t + 100000000 : t);
        }
    }
    run();
    CHECK(continuous(0, 600) && ri.assembly.stats.missing == 0 && accounted());
    CHECK(ev(HAL_ISSUE_TIME_JUMP) == 1 && last[HAL_ISSUE_TIME_JUMP].sample == 300 &&
          last[HAL_ISSUE_TIME_JUMP].frame_id == RIG_ID_FP_FORCE);
    CHECK(ev(HAL_ISSUE_SEQ_GAP) == 0 && ev(HAL_ISSUE_SEQ_RESTART) == 0 && ev(HAL_ISSUE_LATE) == 0);
}

static void test_clock_steps(void)
{
    int k;
    TEST_CASE("every frame from sample 300 on stamped +1 s: seq continues, one 'timestamp jump', re-anchored");
    setup();
    for (k = 0; k < 600; ++k) {
        sample((unsigned)(k % 256), T0_US + k * 1000 + (k >= 300 ? 1000000 : 0));
    }
    run();
    CHECK(continuous(0, 600) && ri.assembly.stats.missing == 0 && accounted());
    CHECK_MSG(ev(HAL_ISSUE_TIME_JUMP) == 1 && last[HAL_ISSUE_TIME_JUMP].sample == 300 &&
                  strstr(last_detail[HAL_ISSUE_TIME_JUMP], "+0.999") != NULL,
              "%llu: %s", (unsigned long long)ev(HAL_ISSUE_TIME_JUMP), last_detail[HAL_ISSUE_TIME_JUMP]);
    CHECK(ev(HAL_ISSUE_SEQ_GAP) == 0);

    TEST_CASE("the clock steps back 10 s at sample 300: reported (it was never), seq continues, no gap");
    setup();
    for (k = 0; k < 600; ++k) {
        sample((unsigned)(k % 256), T0_US + k * 1000 - (k >= 300 ? 10000000 : 0));
    }
    run();
    CHECK(continuous(0, 600) && ri.assembly.stats.missing == 0 && accounted());
    /* it is reported at all */
    CHECK(conditions() >= 1);
    CHECK_MSG(ev(HAL_ISSUE_TIME_JUMP) == 1 && last[HAL_ISSUE_TIME_JUMP].sample == 300 &&
                  strstr(last_detail[HAL_ISSUE_TIME_JUMP], "-10.00") != NULL,
              "%s", last_detail[HAL_ISSUE_TIME_JUMP]);

    TEST_CASE("a 2 ms step back inside the tolerance: the frame is taken, and reported as stamped earlier");
    setup();
    for (k = 0; k < 100; ++k) {
        sample((unsigned)k, T0_US + k * 1000 - (k >= 50 ? 2000 : 0));
    }
    run();
    CHECK(continuous(0, 100) && accounted());
    CHECK(conditions() == 1);
    CHECK(ev(HAL_ISSUE_TIME_BACKWARDS) == 1 && last[HAL_ISSUE_TIME_BACKWARDS].frame_id == RIG_ID_FP_FORCE);
}

static void test_restarts(void)
{
    int k;
    TEST_CASE("seq restarts at 0 mid-trial with the time going on: re-synchronised, nothing lost or "
              "called a duplicate, one 'seq restart'");
    setup();
    for (k = 0; k < 600; ++k) {
        sample((unsigned)(k < 300 ? k % 256 : (k - 300) % 256), T0_US + k * 1000);
    }
    run();
    CHECK(continuous(0, 600) && accounted());
    CHECK(ri.assembly.stats.duplicates == 0 && ri.assembly.stats.late == 0 && ri.assembly.stats.missing == 0);
    CHECK(ev(HAL_ISSUE_SEQ_RESTART) == 1 && last[HAL_ISSUE_SEQ_RESTART].sample == 300);

    TEST_CASE("seq restarts after 30 ms of silence: 30 missing samples in one gap, then re-synchronised");
    setup();
    for (k = 0; k < 600; ++k) {
        if (k < 300) {
            sample((unsigned)(k % 256), T0_US + k * 1000);
        } else {
            sample((unsigned)((k - 300) % 256), T0_US + (k + 30) * 1000);
        }
    }
    run();
    CHECK(n_got == 600 && got_index[299] == 299 && got_index[300] == 330 && got_index[599] == 629);
    CHECK(ri.assembly.stats.missing == 30 && ev(HAL_ISSUE_SEQ_GAP) == 1 && last[HAL_ISSUE_SEQ_GAP].sample == 300);
    CHECK(ev(HAL_ISSUE_SEQ_RESTART) == 1 && ri.assembly.stats.duplicates == 0 && accounted());

    TEST_CASE("seq restarts from 200 to 0 (a step forward by seq): cannot be told from 55 lost samples, "
              "taken and reported as a gap of them (the documented limit), nothing else disturbed");
    setup();
    for (k = 0; k < 500; ++k) {
        sample((unsigned)(k <= 200 ? k : (k - 201) % 256), T0_US + k * 1000);
    }
    run();
    CHECK(n_got == 500 && got_index[200] == 200 && got_index[201] == 256 && got_index[499] == 554 && accounted());
    CHECK(ri.assembly.stats.missing == 55 && ev(HAL_ISSUE_SEQ_GAP) == 1 && last[HAL_ISSUE_SEQ_GAP].sample == 201);
    CHECK(conditions() == 1);
}

static void test_seq_faults(void)
{
    int k;
    TEST_CASE("one frame with a corrupt seq (60 ahead of its time and of the frame after it): discarded and "
              "reported; its sample flagged incomplete");
    setup();
    for (k = 0; k < 400; ++k) {
        int p;
        for (p = 0; p < 4; ++p) {
            unsigned seq = (unsigned)(k % 256);
            inject(ids[p], (k == 300 && p == 2) ? (seq + 60) % 256 : seq, T0_US + k * 1000 + p * 120);
        }
    }
    run();
    CHECK(n_got == 400 && ri.assembly.stats.missing == 0 && ri.assembly.stats.incomplete == 1 && accounted());
    CHECK(ri.assembly.stats.discarded == 1 && ev(HAL_ISSUE_SEQ_JUMP) == 1 &&
          last[HAL_ISSUE_SEQ_JUMP].frame_id == RIG_ID_EMG_A);
    CHECK(n_got == 400 && got_index[300] == 300 && got_parts[300] == (SAMPLE_ALL_PARTS & ~(1u << PART_EMG_A)));

    TEST_CASE("a lone frame ahead of its time but followed by its own successor (a sender that bunched it early, "
              "then stalled): taken by seq, not discarded");
    setup();
    for (k = 0; k < 400; ++k) {
        int p;
        for (p = 0; p < 4 && (k < 300 || k >= 335); ++p) {
            /* samples 300..334 dropped; 335's EMG_B sent early (at 300's time), the rest on time */
            int64_t t = (k == 335 && p == 3) ? T0_US + 300000 : T0_US + k * 1000 + p * 120;
            if (k == 335 && p < 3) {
                continue;
            }
            inject(ids[p], (unsigned)(k % 256), t);
        }
    }
    run();
    CHECK(accounted() && ri.assembly.stats.discarded == 0 && ri.assembly.stats.missing == 35);

    TEST_CASE("a stream stamped 100x faster than real time with 50 samples dropped: a 50-sample gap, no restart");
    setup();
    for (k = 0; k < 600; ++k) {
        int p;
        for (p = 0; p < 4 && (k < 100 || k >= 150); ++p) {
            inject(ids[p], (unsigned)(k % 256), T0_US + k * 10 + p * 2);
        }
    }
    run();
    CHECK(n_got == 550 && ri.assembly.stats.missing == 50 && ev(HAL_ISSUE_SEQ_GAP) == 1);
    /* the gap, nothing else */
    CHECK(conditions() == 1 && accounted());


    TEST_CASE("a sender at 0.4x and one at 2x real time, 20 samples dropped now and then: gaps only, "
              "no restart and nothing discarded (the vcan guest's canplayer under load)");
    {
        static const int64_t us_per_sample[2] = { 2500, 500 };
        int r;
        for (r = 0; r < 2; ++r) {
            int64_t t = T0_US;
            setup();
            for (k = 0; k < 1200; ++k) {
                int p;
                t += us_per_sample[r];
                for (p = 0; p < 4 && k % 100 >= 20; ++p) {
                    inject(ids[p], (unsigned)(k % 256), t + p * 20);
                }
            }
            run();
            /* the stream starts at sample 20: 11 dropped runs of 20 after it */
            CHECK_MSG(ri.assembly.stats.missing == 220 && ev(HAL_ISSUE_SEQ_GAP) == 11 && accounted(),
                      "%lld us a sample: %llu missing, %llu gaps", (long long)us_per_sample[r],
                      (unsigned long long)ri.assembly.stats.missing, (unsigned long long)ev(HAL_ISSUE_SEQ_GAP));
            CHECK_MSG(conditions() == 11 && ri.assembly.stats.discarded == 0 && ri.assembly.stats.duplicates == 0,
                      "%llu conditions: restarts %llu, jumps %llu, seq jumps %llu", (unsigned long long)conditions(),
                      (unsigned long long)ev(HAL_ISSUE_SEQ_RESTART), (unsigned long long)ev(HAL_ISSUE_TIME_JUMP),
                      (unsigned long long)ev(HAL_ISSUE_SEQ_JUMP));
        }
    }

    TEST_CASE("a 30 ms stall of a real-time sender, then the burst that catches up: taken by seq, "
              "counted as a stall, not reported");
    setup();
    for (k = 0; k < 600; ++k) {
        int p;
        for (p = 0; p < 4; ++p) {
            /* samples 300..329 were held back and all sent in a burst at 329's time */
            int64_t t = (k >= 300 && k < 330) ? T0_US + 329000 + (k - 300) * 10 + p * 2 : T0_US + k * 1000 + p * 120;
            inject(ids[p], (unsigned)(k % 256), t);
        }
    }
    run();
    CHECK_MSG(continuous(0, 600) && accounted() && conditions() == 0 && ri.assembly.stats.stalls == 1,
              "%llu conditions (jumps %llu), %llu stalls", (unsigned long long)conditions(),
              (unsigned long long)ev(HAL_ISSUE_TIME_JUMP), (unsigned long long)ri.assembly.stats.stalls);


    TEST_CASE("a sender that stalls twice in a row (20 ms mid-sample, then 40 ms), catching up each time: "
              "taken by seq, nothing reported");
    setup();
    {
        int64_t prev_sent = 0;
        for (k = 0; k < 600; ++k) {
            int p;
            for (p = 0; p < 4; ++p) {
                /* canplayer's way: a frame due inside a stall goes out when it ends, in order */
                int64_t due = k * 1000 + p * 120;
                int64_t sent = due;
                if (due > 300000 && due < 320000) {
                    sent = 320000;
                } else if (due >= 320000 && due < 361000) {
                    sent = 361000;
                }
                if (sent <= prev_sent) {
                    sent = prev_sent + 2;
                }
                prev_sent = sent;
                inject(ids[p], (unsigned)(k % 256), T0_US + sent);
            }
        }
    }
    run();
    CHECK_MSG(continuous(0, 600) && accounted() && conditions() == 0, "%llu conditions, %llu time jumps",
              (unsigned long long)conditions(), (unsigned long long)ev(HAL_ISSUE_TIME_JUMP));

    TEST_CASE("16 samples dropped, the next two bunched early by the sender, then back on time: a 16-sample "
              "gap, the bunched samples kept (judged alone they were discarded, in the vcan guest)");
    setup();
    for (k = 0; k < 600; ++k) {
        int p;
        for (p = 0; p < 4 && (k < 300 || k >= 316); ++p) {
            int64_t t = (k == 316 || k == 317) ? T0_US + 300500 + (k - 316) * 40 + p * 8 : T0_US + k * 1000 + p * 120;
            inject(ids[p], (unsigned)(k % 256), t);
        }
    }
    run();
    CHECK_MSG(n_got == 584 && ri.assembly.stats.missing == 16 && ri.assembly.stats.discarded == 0 && accounted() &&
                  ri.assembly.stats.complete == 584,
              "%d samples, %llu missing, %llu discarded", n_got, (unsigned long long)ri.assembly.stats.missing,
              (unsigned long long)ri.assembly.stats.discarded);

    TEST_CASE("133 samples dropped by the kernel on a sender 5x faster than real time (more than seq can count, "
              "a time that cannot): the drop count says which samples follow, a 133-sample gap, no restart");
    setup();
    for (k = 0; k < 600; ++k) {
        int p;
        if (k >= 300 && k < 433) {
            continue;
        }
        if (k == 433) {
            hal_can_event dev;
            memset(&dev, 0, sizeof dev);
            dev.kind = HAL_EV_DROPS;
            dev.dropped = 133 * 4;
            dev.drops_total = 133 * 4;
            CHECK(hal_loopback_inject_event(can, &dev) == 0);
        }
        for (p = 0; p < 4; ++p) {
            inject(ids[p], (unsigned)(k % 256), T0_US + k * 200 + p * 20);
        }
    }
    run();
    CHECK_MSG(n_got == 467 && got_index[300] == 433 && ri.assembly.stats.missing == 133 && accounted() &&
                  ev(HAL_ISSUE_SEQ_RESTART) == 0,
              "%d samples, [300] = %lld, %llu missing, %llu restarts", n_got, (long long)got_index[300],
              (unsigned long long)ri.assembly.stats.missing, (unsigned long long)ev(HAL_ISSUE_SEQ_RESTART));

    TEST_CASE("frames without a time: seq alone (a 40-sample gap, a late frame), all accounted");
    setup();
    for (k = 0; k < 300; ++k) {
        if (k < 100 || k >= 140) {
            sample((unsigned)(k % 256), 0);
        }
    }
    inject(RIG_ID_EMG_B, 280 % 256, 0); /* a second EMG_B of sample 280, 19 samples back: a duplicate */
    run();
    CHECK(n_got == 260 && ri.assembly.stats.missing == 40 && ri.assembly.stats.duplicates == 1 && accounted());
}

/* Found in make test's vcan run (2 CPU hogs): canplayer stalled ~256 sample
 * periods between the EMG_A and EMG_B frames of one sample, then caught up
 * in a burst; seq agrees modulo 256, and that was taken for a 256-sample
 * outage: 255 missing, every later sample 256 too late. */
static void test_stall_of_a_wrap(void)
{
    int k;
    int p;
    TEST_CASE("a 256 ms sender stall mid-sample, then the burst that catches up: taken by seq "
              "(600 continuous, none missing), not a 256-sample outage");
    setup();
    for (k = 0; k < 600; ++k) {
        for (p = 0; p < 4; ++p) {
            int64_t t = T0_US + k * 1000 + p * 120;
            if (k == 300 && p == 3) {
                t += 256000;
            } else if (k > 300) {
                int64_t burst = T0_US + 300 * 1000 + 256000 + (k - 300) * 20 + p * 5;
                t = burst > t ? burst : t;
            }
            inject(ids[p], (unsigned)(k % 256), t);
        }
    }
    run();
    CHECK(continuous(0, 600) && ri.assembly.stats.missing == 0 && accounted());
    CHECK(ev(HAL_ISSUE_SEQ_GAP) == 0 && ev(HAL_ISSUE_SEQ_RESTART) == 0);

    TEST_CASE("a node silent for 256 samples that resumes at its pace (seq agreeing modulo 256): "
              "still a 256-sample gap");
    setup();
    for (k = 0; k < 600; ++k) {
        if (k >= 300 && k < 556) {
            continue;
        }
        sample((unsigned)(k % 256), T0_US + k * 1000);
    }
    run();
    CHECK_MSG(n_got == 344 && got_index[300] == 556 && ri.assembly.stats.missing == 256 && accounted(),
              "%d samples, [300] = %lld, %llu missing", n_got, n_got > 300 ? (long long)got_index[300] : -1LL,
              (unsigned long long)ri.assembly.stats.missing);
}

int main(void)
{
    (void)check_rand_uniform;
    (void)check_rand64;
    test_bad_stamp();
    test_clock_steps();
    test_restarts();
    test_seq_faults();
    test_stall_of_a_wrap();
    hal_can_close(can);
    return test_summary("test_hal_timeline");
}
