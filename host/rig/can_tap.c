/*
 * can_tap.c — see can_tap.h.
 */
#include "can_tap.h"

#include <string.h>
#include <time.h>
#include "hal/clock.h"

static int tap_recv(hal_can *c, hal_can_event *ev)
{
    rig_tap *t = c->impl;
    int r = hal_can_recv(t->inner, ev);
    if (r == 1) {
        t->last_kind = (int)ev->kind;
        if (ev->kind == HAL_EV_FRAME) {
            t->last_id = ev->frame.id;
            t->last_flags = ev->frame.flags;
            t->last_t_us = ev->frame.t_us;
            /* the latency clock is CLOCK_MONOTONIC: the kernel's stamp moved onto it
             * (hal/can_socketcan.c), or the time the frame was read */
            t->last_arrival_us = ev->frame.mono_us != 0 ? ev->frame.mono_us : clock_mono_us();
            if (t->arrival_now) {
                t->last_arrival_us = clock_mono_us();
            }
        }
    }
    return r;
}

static int tap_send(hal_can *c, const hal_can_frame *f)
{
    rig_tap *t = c->impl;
    return hal_can_send(t->inner, f);
}

static int tap_wait(hal_can *c, int timeout_ms)
{
    rig_tap *t = c->impl;
    return hal_can_wait(t->inner, timeout_ms);
}

static void tap_close(hal_can *c)
{
    (void)c; /* the inner interface belongs to the caller */
}

static const hal_can_ops tap_ops = { "tap", tap_recv, tap_send, tap_wait, tap_close };

void rig_tap_init(rig_tap *t, hal_can *inner)
{
    memset(t, 0, sizeof *t);
    t->inner = inner;
    t->can.ops = &tap_ops;
    t->can.impl = t;
    memcpy(t->can.iface, inner->iface, sizeof t->can.iface);
}
