/*
 * can_if.c — the backend-independent wrappers of can_if.h: dispatch and
 * the statistics every backend gets for free.
 */
#include "can_if.h"

#include <errno.h>
#include <stddef.h>

int hal_can_recv(hal_can *c, hal_can_event *ev)
{
    int r = c->ops->recv(c, ev);
    if (r == 1) {
        switch (ev->kind) {
        case HAL_EV_FRAME: c->stats.rx_frames++; break;
        case HAL_EV_DROPS: c->stats.rx_dropped += ev->dropped; break;
        case HAL_EV_LINK_DOWN: c->stats.link_downs++; break;
        case HAL_EV_BAD_INPUT: c->stats.bad_input++; break;
        case HAL_EV_LINK_UP:
        case HAL_EV_END: break;
        }
    }
    return r;
}

int hal_can_send(hal_can *c, const hal_can_frame *f)
{
    int r = c->ops->send(c, f);
    if (r == 0) {
        c->stats.tx_frames++;
    } else if (r == -EAGAIN || r == -ENOBUFS) {
        c->stats.tx_busy++;
    } else {
        c->stats.tx_errors++;
    }
    return r;
}

int hal_can_wait(hal_can *c, int timeout_ms)
{
    return c->ops->wait(c, timeout_ms);
}

void hal_can_close(hal_can *c)
{
    if (c != NULL) {
        c->ops->close(c);
    }
}
