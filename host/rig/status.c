/*
 * status.c — see status.h.
 */
#include "status.h"

#include <string.h>

#include "hal/rig_bus.h"

void rig_status_init(rig_status *st, const rig_status_counts *now)
{
    memset(st, 0, sizeof *st);
    st->base = *now;
    st->last = *now;
}

void rig_status_reset(rig_status *st, const rig_status_counts *now)
{
    st->base = *now;
}

static double sat(uint64_t v, uint64_t max)
{
    return (double)(v > max ? max : v);
}

uint8_t rig_status_frame(const rig_status *st, const rig_status_counts *now, int state, int link_down,
                         hal_can_frame *f)
{
    uint8_t bits = 0;
    double phys[6];
    if (now->gaps != st->last.gaps) {
        bits |= RIG_ERR_INPUT_GAP;
    }
    if (now->frame_errors != st->last.frame_errors) {
        bits |= RIG_ERR_FRAME;
    }
    if (now->bus_errors != st->last.bus_errors) {
        bits |= RIG_ERR_BUS;
    }
    if (now->drops != st->last.drops) {
        bits |= RIG_ERR_DROPS;
    }
    if (now->link_downs != st->last.link_downs || link_down) {
        bits |= RIG_ERR_LINK;
    }
    if (now->tx_failed != st->last.tx_failed) {
        bits |= RIG_ERR_TX;
    }
    if (now->arith != st->last.arith) {
        bits |= RIG_ERR_ARITH;
    }
    if (now->timing != st->last.timing) {
        bits |= RIG_ERR_TIMING;
    }
    phys[0] = link_down ? 4.0 : (double)state;
    phys[1] = (double)bits;
    phys[2] = sat(now->frames_dropped - st->base.frames_dropped, 65535u);
    phys[3] = sat(now->sample_gaps - st->base.sample_gaps, 65535u);
    phys[4] = sat(now->arith_samples - st->base.arith_samples, 255u);
    phys[5] = (double)st->seq;
    rig_encode(rig_message_by_id(RIG_ID_RIG_STATUS), phys, f);
    return bits;
}

void rig_status_sent(rig_status *st, const rig_status_counts *now)
{
    st->seq = (uint8_t)(st->seq + 1u);
    st->last = *now;
    st->sent++;
}
