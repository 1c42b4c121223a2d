/*
 * fuzz_decode.c — libFuzzer target: the frame decoder and everything after
 * it. The input is a stream of 13-byte records (id 2, flags 1, len 1, 8
 * data, time step 1) fed as frames through the loopback backend into the
 * full receive pipeline (decode, sample assembly, plate, EMG envelopes).
 * The time step byte s moves the frames' clock: s < 0xF0 forward s × 100 µs,
 * 0xF0..0xF7 back (s & 7) + 1 ms, 0xF8..0xFB back 10 s, 0xFC..0xFD forward
 * 1 s, 0xFE forward 100 s, 0xFF to 0 (no time); seq (data byte 6) is the
 * input's, so restarts and jumps of it come for free. Invariants:
 *   - every frame is counted, decoded or reported, exactly once;
 *   - every sensor frame ends exactly once as merged into a sample, a
 *     duplicate, late, or discarded (nothing is still held after finish);
 *   - samples come out in strictly increasing index order, and every index
 *     from the first to the last is either a sample or counted missing;
 *   - complete + incomplete = samples.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hal/can_if.h"
#include "hal/rig_input.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct order {
    int64_t first;
    int64_t last;
    uint64_t n;
} order;

static void on_sample(void *ctx, const rig_processed *p)
{
    order *o = ctx;
    if (o->n > 0 && p->sample->index <= o->last) {
        abort(); /* out of order or repeated */
    }
    if (o->n == 0) {
        o->first = p->sample->index;
    }
    o->last = p->sample->index;
    o->n++;
}

static int64_t step_time(int64_t t_us, uint8_t s)
{
    if (s < 0xF0u) {
        return t_us + (int64_t)s * 100;
    }
    if (s < 0xF8u) {
        return t_us - ((int64_t)(s & 7u) + 1) * 1000;
    }
    if (s < 0xFCu) {
        return t_us - 10000000;
    }
    if (s < 0xFEu) {
        return t_us + 1000000;
    }
    return s == 0xFEu ? t_us + 100000000 : 0;
}

static void check(const rig_input *ri, const order *o, uint64_t n)
{
    const sample_asm_stats *a = &ri->assembly.stats;
    uint64_t reported = ri->issues.events[HAL_ISSUE_UNKNOWN_ID] + ri->issues.events[HAL_ISSUE_WRONG_DLC] +
                        ri->issues.events[HAL_ISSUE_RTR] + ri->issues.events[HAL_ISSUE_ERROR_FRAME] +
                        ri->issues.events[HAL_ISSUE_FD_FRAME] + ri->issues.events[HAL_ISSUE_EXTENDED_ID];
    if (ri->stats.frames != n || ri->stats.decoded + reported != n || a->frames != ri->stats.sensor_frames) {
        abort();
    }
    if (a->frames != a->merged + a->duplicates + a->late + a->discarded || ri->assembly.n_held != 0) {
        abort();
    }
    if (a->samples != o->n || a->complete + a->incomplete != a->samples) {
        abort();
    }
    if (o->n > 0 && (uint64_t)(o->last - o->first + 1) != o->n + a->missing) {
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static rig_input ri;
    hal_can *can = NULL;
    order o;
    size_t i;
    int64_t t_us = 1700000000000000ll;
    uint64_t n = 0;
    memset(&o, 0, sizeof o);
    if (hal_loopback_open(&can, 512, 0) != 0) {
        return 0;
    }
    rig_input_init(&ri, can, NULL, NULL, "fuzz", 0, NULL, NULL, on_sample, &o);
    for (i = 0; i + 13 <= size; i += 13) {
        hal_can_frame f;
        rig_msg m;
        memset(&f, 0, sizeof f);
        f.id = ((uint32_t)data[i] << 8 | data[i + 1]) & 0x7FFu;
        /* mostly sensor ids, so that assembly is exercised */
        if (data[i] & 0x80u) {
            static const uint32_t ids[4] = { 0x100, 0x101, 0x110, 0x111 };
            f.id = ids[data[i + 1] & 3u];
        }
        f.flags = (uint8_t)(data[i + 2] & 0x3Fu);
        f.len = (uint8_t)(data[i + 3] % 9u);
        if (data[i + 3] & 0x80u) {
            f.len = 8;
        }
        memcpy(f.data, data + i + 4, 8);
        t_us = step_time(t_us != 0 ? t_us : 1700000000000000ll, data[i + 12]);
        f.t_us = t_us;
        (void)rig_decode(&f, &m); /* the decoder alone, then in the pipeline */
        hal_loopback_inject(can, &f);
        n++;
        rig_input_poll(&ri, 1 << 15);
    }
    rig_input_poll(&ri, 1 << 15);
    rig_input_finish(&ri);
    check(&ri, &o, n);
    hal_can_close(can);
    return 0;
}
