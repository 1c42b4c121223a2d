/*
 * test_hal_assembly.c — frames -> samples through the whole receive
 * pipeline (rig_input on the loopback backend): complete samples, seq
 * wrap, gaps, duplicates, out-of-order and late frames, unwrap across an
 * outage longer than 256 samples, saturation and lead-off flags, and the
 * frames that cannot be decoded (unknown id, wrong DLC, RTR, error, FD,
 * 29-bit). Every condition must be counted AND located (frame id, seq,
 * sample index).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/can_if.h"
#include "hal/rig_input.h"
#include "check.h"

#define MAX_SAMPLES 20000

static rig_sample got[MAX_SAMPLES];
static int n_got;
static hal_issue last_issue[HAL_ISSUE_COUNT];
static char last_detail[HAL_ISSUE_COUNT][128]; /* the issue's detail is only valid during the call */

static void on_sample(void *ctx, const rig_processed *p)
{
    (void)ctx;
    if (n_got < MAX_SAMPLES) {
        got[n_got++] = *p->sample;
    }
}

static void keep_issue(void *ctx, const hal_issue *is, const char *source)
{
    (void)ctx;
    (void)source;
    last_issue[is->kind] = *is;
    snprintf(last_detail[is->kind], sizeof last_detail[is->kind], "%s", is->detail != NULL ? is->detail : "");
    last_issue[is->kind].detail = last_detail[is->kind];
}

static hal_can *can;
static rig_input ri;

static void setup(void)
{
    n_got = 0;
    memset(last_issue, 0, sizeof last_issue);
    if (can != NULL) {
        hal_can_close(can);
    }
    CHECK(hal_loopback_open(&can, 1 << 16, 0) == 0);
    CHECK(rig_input_init(&ri, can, NULL, NULL, "test", 1000000, keep_issue, NULL, on_sample, NULL) == 0);
}

/* the frame of one part of sample k (seq k mod 256) with channel values v */
static hal_can_frame sensor(uint32_t id, int64_t k, int v0, int v1, int v2, unsigned status)
{
    hal_can_frame f;
    uint16_t u[3];
    int c;
    memset(&f, 0, sizeof f);
    u[0] = (uint16_t)v0;
    u[1] = (uint16_t)v1;
    u[2] = (uint16_t)v2;
    f.id = id;
    f.len = 8;
    for (c = 0; c < 3; ++c) {
        f.data[2 * c] = (uint8_t)(u[c] & 0xFF);
        f.data[2 * c + 1] = (uint8_t)(u[c] >> 8);
    }
    f.data[6] = (uint8_t)(k % 256);
    f.data[7] = (uint8_t)status;
    f.t_us = 1700000000000000ll + k * 1000 + (id & 0xF) * 100;
    return f;
}

static const uint32_t ids[4] = { RIG_ID_FP_FORCE, RIG_ID_FP_MOMENT, RIG_ID_EMG_A, RIG_ID_EMG_B };

static void inject_sample(int64_t k, unsigned skip_mask)
{
    int p;
    for (p = 0; p < 4; ++p) {
        if (!(skip_mask & (1u << p))) {
            hal_can_frame f = sensor(ids[p], k, (int)(k % 1000), -(int)(k % 1000), p, 0);
            CHECK(hal_loopback_inject(can, &f) == 0);
        }
    }
}

static void pump(void)
{
    while (rig_input_poll(&ri, 1 << 20) > 0) {
    }
}

static void test_complete(void)
{
    int i;
    int ok = 1;
    TEST_CASE("1000 complete samples across seq wrap: indices, values and units");
    setup();
    for (i = 0; i < 1000; ++i) {
        inject_sample(i, 0);
    }
    pump();
    rig_input_finish(&ri);
    CHECK(n_got == 1000);
    for (i = 0; i < n_got && i < 1000; ++i) {
        if (got[i].index != i || got[i].seq != i % 256 || got[i].parts != SAMPLE_ALL_PARTS ||
            got[i].force_n[0] != 0.5 * (i % 1000) || got[i].moment_nm[1] != -0.1 * (i % 1000) + 0.0 * i ||
            got[i].emg_uv[2] != 2.0 || got[i].emg_uv[5] != 3.0) {
            ok = 0;
        }
    }
    CHECK(ok);
    CHECK(ri.assembly.stats.complete == 1000 && ri.assembly.stats.missing == 0);
    CHECK(ri.issues.events[HAL_ISSUE_SEQ_GAP] == 0 && ri.issues.events[HAL_ISSUE_DUPLICATE] == 0);
}

static void test_gap_and_incomplete(void)
{
    int i;
    TEST_CASE("seq gap: 3 samples with no frames are counted once, located at the first missing sample");
    setup();
    for (i = 0; i < 100; ++i) {
        if (i < 40 || i > 42) {
            inject_sample(i, 0);
        }
    }
    pump();
    rig_input_finish(&ri);
    CHECK(n_got == 97);
    CHECK(ri.assembly.stats.missing == 3 && ri.assembly.stats.gap_events == 1);
    CHECK(ri.issues.events[HAL_ISSUE_SEQ_GAP] == 1 && ri.issues.amount[HAL_ISSUE_SEQ_GAP] == 3);
    CHECK(last_issue[HAL_ISSUE_SEQ_GAP].sample == 40 && last_issue[HAL_ISSUE_SEQ_GAP].seq == 40);
    CHECK(n_got > 40 && got[40].index == 43);

    TEST_CASE("a sample missing its EMG_B frame is emitted flagged incomplete, in order");
    setup();
    for (i = 0; i < 50; ++i) {
        inject_sample(i, i == 20 ? (1u << PART_EMG_B) : 0u);
    }
    pump();
    rig_input_finish(&ri);
    CHECK(n_got == 50);
    CHECK(n_got == 50 && got[20].parts == (SAMPLE_ALL_PARTS & ~(1u << PART_EMG_B)) && got[20].index == 20);
    CHECK(n_got == 50 && got[21].index == 21 && got[19].index == 19);
    CHECK(ri.assembly.stats.incomplete == 1 && ri.issues.events[HAL_ISSUE_INCOMPLETE] == 1);
    CHECK(last_issue[HAL_ISSUE_INCOMPLETE].sample == 20);
}

static void test_dup_order_late(void)
{
    int i;
    hal_can_frame f;
    TEST_CASE("duplicate frame: counted with its id, seq and sample; the first copy is kept");
    setup();
    for (i = 0; i < 10; ++i) {
        inject_sample(i, i == 5 ? (1u << PART_EMG_B) : 0u);
        if (i == 5) {
            f = sensor(RIG_ID_FP_FORCE, 5, 9999, 0, 0, 0);
            hal_loopback_inject(can, &f); /* second FP_FORCE for sample 5, different value */
            f = sensor(RIG_ID_EMG_B, 5, 0, 0, 3, 0);
            hal_loopback_inject(can, &f);
        }
    }
    pump();
    rig_input_finish(&ri);
    CHECK(n_got == 10 && ri.assembly.stats.duplicates == 1);
    CHECK(last_issue[HAL_ISSUE_DUPLICATE].frame_id == RIG_ID_FP_FORCE && last_issue[HAL_ISSUE_DUPLICATE].sample == 5 &&
          last_issue[HAL_ISSUE_DUPLICATE].seq == 5);
    CHECK(n_got == 10 && got[5].force_n[0] == 2.5);

    TEST_CASE("out-of-order frame inside the window is merged and counted");
    setup();
    inject_sample(0, 0);
    inject_sample(1, 1u << PART_EMG_A);
    inject_sample(2, 0);
    f = sensor(RIG_ID_EMG_A, 1, 0, 0, 2, 0);
    hal_loopback_inject(can, &f);
    inject_sample(3, 0);
    pump();
    rig_input_finish(&ri);
    CHECK(n_got == 4 && got[1].parts == SAMPLE_ALL_PARTS);
    CHECK(ri.assembly.stats.out_of_order == 1 && last_issue[HAL_ISSUE_OUT_OF_ORDER].sample == 1 &&
          last_issue[HAL_ISSUE_OUT_OF_ORDER].frame_id == RIG_ID_EMG_A);
    CHECK(ri.assembly.stats.incomplete == 0);

    TEST_CASE("late frame (its sample already emitted incomplete) and a duplicate of an emitted one");
    setup();
    for (i = 0; i < 30; ++i) {
        inject_sample(i, i == 3 ? (1u << PART_FP_MOMENT) : 0u);
    }
    f = sensor(RIG_ID_FP_MOMENT, 3, 0, 0, 1, 0); /* 27 samples later: window (8) long gone */
    hal_loopback_inject(can, &f);
    f = sensor(RIG_ID_FP_FORCE, 4, 0, 0, 0, 0);  /* sample 4 was complete */
    hal_loopback_inject(can, &f);
    pump();
    rig_input_finish(&ri);
    CHECK(ri.assembly.stats.late == 1 && last_issue[HAL_ISSUE_LATE].sample == 3 &&
          last_issue[HAL_ISSUE_LATE].frame_id == RIG_ID_FP_MOMENT);
    CHECK(ri.assembly.stats.duplicates == 1 && last_issue[HAL_ISSUE_DUPLICATE].sample == 4);
    CHECK(ri.assembly.stats.incomplete == 1 && n_got == 30);
}

static void test_long_outage(void)
{
    int i;
    TEST_CASE("outage of 1000 samples (> 256): timestamps resolve seq, 1000 missing counted exactly");
    setup();
    for (i = 0; i < 2100; ++i) {
        if (i < 100 || i >= 1100) {
            inject_sample(i, 0);
        }
    }
    pump();
    rig_input_finish(&ri);
    CHECK(n_got == 1100);
    CHECK(ri.assembly.stats.missing == 1000 && ri.assembly.stats.gap_events == 1);
    CHECK(last_issue[HAL_ISSUE_SEQ_GAP].sample == 100 && last_issue[HAL_ISSUE_SEQ_GAP].amount == 1000);
    CHECK(n_got == 1100 && got[100].index == 1100 && got[1099].index == 2099);
}

static void test_flags(void)
{
    hal_can_frame f;
    int i;
    TEST_CASE("saturation: status bit marks the frame's channels, a full-scale value marks its channel");
    setup();
    for (i = 0; i < 5; ++i) {
        unsigned fp_status = (i == 1) ? 1u : 0u;
        int fz = (i == 2) ? 32767 : 100;
        int emg = (i == 3) ? -32768 : 5;
        f = sensor(RIG_ID_FP_FORCE, i, 0, 0, fz, fp_status);
        hal_loopback_inject(can, &f);
        f = sensor(RIG_ID_FP_MOMENT, i, 0, 0, 0, 0);
        hal_loopback_inject(can, &f);
        f = sensor(RIG_ID_EMG_A, i, emg, 0, 0, 0);
        hal_loopback_inject(can, &f);
        f = sensor(RIG_ID_EMG_B, i, 0, 0, 0, i == 4 ? 1u : 0u);
        hal_loopback_inject(can, &f);
    }
    pump();
    rig_input_finish(&ri);
    CHECK(n_got == 5);
    CHECK(n_got == 5 && got[0].saturated == 0 && got[0].lead_off == 0);
    CHECK(n_got == 5 && got[1].saturated == 0x7);        /* Fx Fy Fz */
    CHECK(n_got == 5 && got[2].saturated == (1u << 2));  /* Fz only */
    CHECK(n_got == 5 && got[3].saturated == (1u << 6));  /* gastrocnemius */
    CHECK(n_got == 5 && got[4].lead_off == 0x38);        /* EMG_B: channels 3-5 */
    CHECK(ri.assembly.stats.saturated == 3 && ri.assembly.stats.lead_off == 1);
    CHECK(last_issue[HAL_ISSUE_SATURATED].sample == 3 && last_issue[HAL_ISSUE_LEAD_OFF].sample == 4);
}

static void test_undecodable(void)
{
    hal_can_frame f;
    hal_can_event ev;
    TEST_CASE("unknown id, wrong DLC, RTR, error, FD and 29-bit frames: each counted with its id, none a sample");
    setup();
    inject_sample(0, 0);
    f = sensor(0x555, 1, 0, 0, 0, 0);
    hal_loopback_inject(can, &f);
    f = sensor(RIG_ID_FP_FORCE, 1, 0, 0, 0, 0);
    f.len = 6;
    hal_loopback_inject(can, &f);
    f = sensor(RIG_ID_EMG_A, 1, 0, 0, 0, 0);
    f.flags = HAL_CAN_FLAG_RTR;
    f.len = 0;
    hal_loopback_inject(can, &f);
    memset(&f, 0, sizeof f);
    f.id = 0x004; /* CAN_ERR_CRTL */
    f.flags = HAL_CAN_FLAG_ERR;
    f.len = 8;
    f.data[1] = 0x04;
    hal_loopback_inject(can, &f);
    f = sensor(RIG_ID_EMG_B, 1, 0, 0, 0, 0);
    f.flags = HAL_CAN_FLAG_FD;
    f.len = 12;
    hal_loopback_inject(can, &f);
    f = sensor(RIG_ID_FP_MOMENT, 1, 0, 0, 0, 0);
    f.flags = HAL_CAN_FLAG_EFF;
    hal_loopback_inject(can, &f);
    inject_sample(1, 0);
    pump();
    rig_input_finish(&ri);
    CHECK(ri.issues.events[HAL_ISSUE_UNKNOWN_ID] == 1 && last_issue[HAL_ISSUE_UNKNOWN_ID].frame_id == 0x555);
    CHECK(ri.issues.events[HAL_ISSUE_WRONG_DLC] == 1 && last_issue[HAL_ISSUE_WRONG_DLC].frame_id == RIG_ID_FP_FORCE);
    CHECK(ri.issues.events[HAL_ISSUE_RTR] == 1 && last_issue[HAL_ISSUE_RTR].frame_id == RIG_ID_EMG_A);
    CHECK(ri.issues.events[HAL_ISSUE_ERROR_FRAME] == 1 && last_issue[HAL_ISSUE_ERROR_FRAME].frame_id == 0x004);
    CHECK(ri.issues.events[HAL_ISSUE_FD_FRAME] == 1 && last_issue[HAL_ISSUE_FD_FRAME].frame_id == RIG_ID_EMG_B);
    CHECK(ri.issues.events[HAL_ISSUE_EXTENDED_ID] == 1);
    CHECK(n_got == 2 && ri.assembly.stats.complete == 2 && ri.stats.frames == 14);
    {
        char buf[256];
        hal_issue_format(buf, sizeof buf, &last_issue[HAL_ISSUE_WRONG_DLC], "x.log");
        CHECK_MSG(strstr(buf, "frame 0x100") != NULL && strstr(buf, "DLC 6, expected 8") != NULL, "%s", buf);
    }

    TEST_CASE("loopback queue overflow: lost frames reported as drops before the next frame");
    hal_can_close(can);
    CHECK(hal_loopback_open(&can, 4, 1) == 0);
    CHECK(rig_input_init(&ri, can, NULL, NULL, "test", 100, keep_issue, NULL, on_sample, NULL) == 0);
    {
        int i;
        for (i = 0; i < 10; ++i) {
            f = sensor(RIG_ID_FP_FORCE, i, 0, 0, 0, 0);
            hal_can_send(can, &f); /* echo into a 4-deep queue: 6 lost */
        }
    }
    CHECK(hal_can_recv(can, &ev) == 1 && ev.kind == HAL_EV_DROPS && ev.dropped == 6 && ev.drops_total == 6);
    CHECK(hal_can_recv(can, &ev) == 1 && ev.kind == HAL_EV_FRAME);
    CHECK(can->stats.rx_dropped == 6 && can->stats.tx_frames == 10);

    TEST_CASE("link down / up events are counted and reported");
    pump(); /* empty the 4-deep queue first */
    memset(&ev, 0, sizeof ev);
    ev.kind = HAL_EV_LINK_DOWN;
    ev.err = 100; /* ENETDOWN */
    hal_loopback_inject_event(can, &ev);
    ev.kind = HAL_EV_LINK_UP;
    hal_loopback_inject_event(can, &ev);
    pump();
    CHECK(ri.issues.events[HAL_ISSUE_LINK_DOWN] == 1 && ri.issues.events[HAL_ISSUE_LINK_UP] == 1 && ri.link_up == 1);
    hal_can_close(can);
    can = NULL;
}

static void test_plate_only(void)
{
    int i;
    int ok = 1;
    unsigned emg = (1u << PART_EMG_A) | (1u << PART_EMG_B);
    TEST_CASE("plate-only stream (FP_FORCE + FP_MOMENT, no EMG): every sample complete, none waits after the first window");
    setup();
    for (i = 0; i < 300; ++i) {
        inject_sample(i, emg);
        pump();
        /* after the first `window` (8) samples the stream's parts are known: a sample goes out at once */
        if (i >= 20 && n_got != i + 1) {
            ok = 0;
        }
    }
    rig_input_finish(&ri);
    CHECK(ok);
    CHECK(n_got == 300 && ri.assembly.stats.complete == 300 && ri.assembly.stats.incomplete == 0);
    CHECK(ri.assembly.stats.without_emg == 300 && ri.assembly.stats.emg_first_index == -1);
    CHECK(ri.issues.events[HAL_ISSUE_INCOMPLETE] == 0);
    CHECK(n_got == 300 && got[150].missing == 0 && got[150].parts == 3u && got[150].index == 150);

    TEST_CASE("plate-only stream: a lost FP_MOMENT frame is still an incomplete sample, located");
    setup();
    for (i = 0; i < 100; ++i) {
        inject_sample(i, emg | (i == 50 ? (1u << PART_FP_MOMENT) : 0u));
    }
    pump();
    rig_input_finish(&ri);
    CHECK(n_got == 100 && ri.assembly.stats.incomplete == 1 && got[50].missing == (1u << PART_FP_MOMENT));
    CHECK(last_issue[HAL_ISSUE_INCOMPLETE].sample == 50 && strstr(last_detail[HAL_ISSUE_INCOMPLETE], "FP_MOMENT"));

    TEST_CASE("EMG from sample 100 on: expected from then; sample 100 went out with its plate frames (EMG not known "
              "yet: its two EMG frames are late, counted); a later gap flagged");
    setup();
    for (i = 0; i < 200; ++i) {
        unsigned skip = i < 100 ? emg : 0u;
        if (i == 150) {
            skip = 1u << PART_EMG_A;
        }
        inject_sample(i, skip);
    }
    pump();
    rig_input_finish(&ri);
    CHECK(n_got == 200 && ri.assembly.stats.without_emg == 101 && ri.assembly.stats.emg_first_index == 100);
    CHECK(ri.assembly.stats.late == 2 && last_issue[HAL_ISSUE_LATE].sample == 100);
    CHECK(ri.assembly.stats.incomplete == 1 && n_got == 200 && got[150].missing == (1u << PART_EMG_A));

    TEST_CASE("a full stream is unchanged: a sample missing EMG_A after the first window is incomplete");
    setup();
    for (i = 0; i < 60; ++i) {
        inject_sample(i, i == 30 ? (1u << PART_EMG_A) : 0u);
    }
    pump();
    rig_input_finish(&ri);
    CHECK(n_got == 60 && ri.assembly.stats.incomplete == 1 && ri.assembly.stats.without_emg == 0);
    CHECK(n_got == 60 && got[30].missing == (1u << PART_EMG_A) && got[29].missing == 0);
}

int main(void)
{
    (void)check_rand_uniform;
    (void)check_rand64;
    test_complete();
    test_gap_and_incomplete();
    test_dup_order_late();
    test_long_outage();
    test_flags();
    test_undecodable();
    test_plate_only();
    return test_summary("test_hal_assembly");
}
