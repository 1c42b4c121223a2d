/*
 * can_loopback.c — an in-process CAN "bus" for unit tests: a bounded FIFO
 * of events. It behaves like a socket in the ways the HAL's users must
 * handle: a full queue loses frames and says so (HAL_EV_DROPS before the
 * next frame delivered), and tests can inject link changes.
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "can_if.h"

#define LB_SENT_MAX 4096 /* frames kept for hal_loopback_sent */

typedef struct loopback {
    hal_can_event *q;
    int cap;
    int head;   /* next to read */
    int count;
    int echo;
    uint32_t drops_total;
    uint32_t drops_reported;
    hal_can_frame *sent;
    int n_sent;
} loopback;

static int lb_push(loopback *lb, const hal_can_event *ev)
{
    if (lb->count == lb->cap) {
        if (ev->kind == HAL_EV_FRAME) {
            lb->drops_total++;
        }
        return -ENOBUFS;
    }
    lb->q[(lb->head + lb->count) % lb->cap] = *ev;
    lb->count++;
    return 0;
}

static int lb_recv(hal_can *c, hal_can_event *ev)
{
    loopback *lb = c->impl;
    if (lb->drops_total != lb->drops_reported) {
        /* like SO_RXQ_OVFL: the loss is reported before the next delivery */
        memset(ev, 0, sizeof *ev);
        ev->kind = HAL_EV_DROPS;
        ev->dropped = lb->drops_total - lb->drops_reported;
        ev->drops_total = lb->drops_total;
        lb->drops_reported = lb->drops_total;
        return 1;
    }
    if (lb->count == 0) {
        return 0;
    }
    *ev = lb->q[lb->head];
    lb->head = (lb->head + 1) % lb->cap;
    lb->count--;
    return 1;
}

static int lb_send(hal_can *c, const hal_can_frame *f)
{
    loopback *lb = c->impl;
    if (lb->n_sent < LB_SENT_MAX) {
        lb->sent[lb->n_sent++] = *f;
    }
    if (lb->echo) {
        hal_can_event ev;
        memset(&ev, 0, sizeof ev);
        ev.kind = HAL_EV_FRAME;
        ev.frame = *f;
        /* a full queue is the receiver's loss, not a send failure: counted as a drop */
        (void)lb_push(lb, &ev);
    }
    return 0;
}

static int lb_wait(hal_can *c, int timeout_ms)
{
    loopback *lb = c->impl;
    (void)timeout_ms; /* nothing arrives while we wait: the test is the only producer */
    return lb->count > 0 || lb->drops_total != lb->drops_reported;
}

static void lb_close(hal_can *c)
{
    loopback *lb = c->impl;
    free(lb->q);
    free(lb->sent);
    free(lb);
    free(c);
}

static const hal_can_ops loopback_ops = { "loopback", lb_recv, lb_send, lb_wait, lb_close };

int hal_loopback_open(hal_can **out, int capacity, int echo)
{
    hal_can *c;
    loopback *lb;
    *out = NULL;
    if (capacity < 1) {
        return -EINVAL;
    }
    c = calloc(1, sizeof *c);
    lb = calloc(1, sizeof *lb);
    if (c == NULL || lb == NULL) {
        free(c);
        free(lb);
        return -ENOMEM;
    }
    lb->q = calloc((size_t)capacity, sizeof *lb->q);
    lb->sent = calloc(LB_SENT_MAX, sizeof *lb->sent);
    if (lb->q == NULL || lb->sent == NULL) {
        free(lb->q);
        free(lb->sent);
        free(lb);
        free(c);
        return -ENOMEM;
    }
    lb->cap = capacity;
    lb->echo = echo;
    c->ops = &loopback_ops;
    c->impl = lb;
    strcpy(c->iface, "loop0");
    *out = c;
    return 0;
}

int hal_loopback_inject(hal_can *c, const hal_can_frame *f)
{
    hal_can_event ev;
    memset(&ev, 0, sizeof ev);
    ev.kind = HAL_EV_FRAME;
    ev.frame = *f;
    return hal_loopback_inject_event(c, &ev);
}

int hal_loopback_inject_event(hal_can *c, const hal_can_event *ev)
{
    if (c->ops != &loopback_ops) {
        return -EINVAL;
    }
    return lb_push(c->impl, ev);
}

int hal_loopback_sent(hal_can *c, hal_can_frame *out, int max)
{
    loopback *lb = c->impl;
    int n;
    if (c->ops != &loopback_ops) {
        return -EINVAL;
    }
    n = lb->n_sent < max ? lb->n_sent : max;
    memcpy(out, lb->sent, (size_t)n * sizeof *out);
    return n;
}
