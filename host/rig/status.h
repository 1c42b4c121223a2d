/*
 * status.h — RIG_STATUS (0x210, 10 Hz): state, error bits, and counters
 * since the start or the last RIG_CMD reset.
 *
 *   byte 0  state (engine.h: 0 idle, 1 armed, 2 landing, 3 done, 4 fault;
 *           4 is also shown while the interface is down)
 *   byte 1  error bits: what happened since the previous RIG_STATUS
 *           0x01 input gap     samples missing or incomplete (held)
 *           0x02 frame error   malformed line, unknown id, wrong DLC, RTR, FD,
 *                              29-bit, duplicate, late or out-of-order frame
 *           0x04 bus error     CAN error frames received
 *           0x08 drops         frames lost by the kernel or the recorder,
 *                              event-log lines lost
 *           0x10 link          the interface went down (or is down)
 *           0x20 tx            a send was refused
 *           0x40 arithmetic    fixed-point saturation in the model or the
 *                              forecast, or an output value clamped
 *           0x80 timing        a PRED_GRF later than one period, a late
 *                              forecast, or an input burst
 *   bytes 2-3  frames dropped: kernel drops + recorder losses + refused sends
 *   bytes 4-5  sample gaps: samples missing or incomplete
 *   byte 6     arithmetic overflows: landing samples that saturated
 *   byte 7     sequence (this frame's counter, mod 256)
 * Counters saturate at their field's maximum instead of wrapping.
 */
#ifndef LM_RIG_STATUS_H
#define LM_RIG_STATUS_H

#include <stdint.h>

#include "hal/can_frame.h"

#define RIG_ERR_INPUT_GAP 0x01u
#define RIG_ERR_FRAME 0x02u
#define RIG_ERR_BUS 0x04u
#define RIG_ERR_DROPS 0x08u
#define RIG_ERR_LINK 0x10u
#define RIG_ERR_TX 0x20u
#define RIG_ERR_ARITH 0x40u
#define RIG_ERR_TIMING 0x80u

typedef struct rig_status_counts {
    uint64_t frames_dropped;   /* kernel drops + recorder lost + tx failed */
    uint64_t sample_gaps;      /* missing + incomplete samples */
    uint64_t arith_samples;    /* landing samples with saturation */
    /* for the error bits only */
    uint64_t gaps;
    uint64_t frame_errors;
    uint64_t bus_errors;
    uint64_t drops;            /* kernel + recorder + event-log losses */
    uint64_t link_downs;
    uint64_t tx_failed;
    uint64_t arith;            /* saturated samples + forecasts + clamped outputs */
    uint64_t timing;           /* deadline misses + late forecasts + bursts */
} rig_status_counts;

typedef struct rig_status {
    rig_status_counts base;    /* at start / last reset */
    rig_status_counts last;    /* at the previous RIG_STATUS */
    uint8_t seq;
    uint64_t sent;
} rig_status;

void rig_status_init(rig_status *st, const rig_status_counts *now);
/* RIG_CMD reset: counters start again from now. */
void rig_status_reset(rig_status *st, const rig_status_counts *now);
/* Build the next RIG_STATUS frame; returns its error bits. The bits cover
 * everything since the last frame that went out: call rig_status_sent
 * once this one was sent (a refused frame's bits carry over). */
uint8_t rig_status_frame(const rig_status *st, const rig_status_counts *now, int state, int link_down,
                         hal_can_frame *f);
void rig_status_sent(rig_status *st, const rig_status_counts *now);

#endif
