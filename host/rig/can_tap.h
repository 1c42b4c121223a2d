/*
 * can_tap.h — a pass-through hal_can that remembers the last event it
 * delivered (kind, frame id, arrival time), so the loop knows which frame
 * made the HAL emit a sample (its kernel timestamp starts the latency
 * clock) and which TD_* / RIG_CMD frame was just decoded, in bus order.
 */
#ifndef LM_RIG_CAN_TAP_H
#define LM_RIG_CAN_TAP_H

#include "hal/can_if.h"

typedef struct rig_tap {
    hal_can can;              /* give &tap.can to rig_input */
    hal_can *inner;
    int last_kind;            /* hal_can_event_kind, 0 = none */
    uint32_t last_id;
    uint8_t last_flags;
    int64_t last_t_us;        /* the frame's receive time (kernel timestamp, or the log's) */
    int64_t last_arrival_us;  /* when it arrived, on CLOCK_MONOTONIC (the latency clock): the
                                 frame's mono_us (the kernel's stamp), or with arrival_now
                                 (or no stamp) the time it was read here — for a replayed
                                 log, whose own times are the recording's */
    int arrival_now;
} rig_tap;

void rig_tap_init(rig_tap *t, hal_can *inner);

#endif
