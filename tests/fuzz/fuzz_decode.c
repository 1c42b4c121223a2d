/*
 * fuzz_decode.c — libFuzzer target: the frame decoder and everything after
 * it. The input is a stream of 13-byte records (id 2, flags 1, len 1, 8
 * data, time step 1) fed as frames through the loopback backend into the
 * full receive pipeline (decode, sample assembly, plate, EMG envelopes).
 * Invariant: every frame is counted, decoded or reported, exactly once.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hal/can_if.h"
#include "hal/rig_input.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static rig_input ri;
    hal_can *can = NULL;
    size_t i;
    int64_t t_us = 1700000000000000ll;
    uint64_t n = 0;
    uint64_t reported;
    if (hal_loopback_open(&can, 512, 0) != 0) {
        return 0;
    }
    rig_input_init(&ri, can, NULL, NULL, "fuzz", 0, NULL, NULL, NULL, NULL);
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
        t_us += (int64_t)data[i + 12] * 100;
        f.t_us = t_us;
        (void)rig_decode(&f, &m); /* the decoder alone, then in the pipeline */
        hal_loopback_inject(can, &f);
        n++;
        rig_input_poll(&ri, 1 << 15);
    }
    rig_input_poll(&ri, 1 << 15);
    rig_input_finish(&ri);
    reported = ri.issues.events[HAL_ISSUE_UNKNOWN_ID] + ri.issues.events[HAL_ISSUE_WRONG_DLC] +
               ri.issues.events[HAL_ISSUE_RTR] + ri.issues.events[HAL_ISSUE_ERROR_FRAME] +
               ri.issues.events[HAL_ISSUE_FD_FRAME] + ri.issues.events[HAL_ISSUE_EXTENDED_ID];
    if (ri.stats.frames != n || ri.stats.decoded + reported != n ||
        ri.assembly.stats.frames != ri.stats.sensor_frames) {
        abort();
    }
    hal_can_close(can);
    return 0;
}
