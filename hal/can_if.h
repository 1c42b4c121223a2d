/*
 * can_if.h — the HAL's CAN interface: one small ops table, three backends.
 *
 *   hal_socketcan_open   a Linux SocketCAN raw socket (hal/can_socketcan.c,
 *                        the only file with SocketCAN system calls)
 *   hal_replay_open      a `candump -l` log, as fast as possible or with the
 *                        log's timing (hal/can_replay.c)
 *   hal_loopback_open    an in-process queue for unit tests (hal/can_loopback.c)
 *
 * Every call is non-blocking except hal_can_wait. Results are 0 / 1 or a
 * negative errno value, as in Zephyr's CAN API. Receiving returns *events*,
 * not only frames, so that nothing the interface knows is lost: kernel
 * drops, the link going down or away and coming back, and (replay) a
 * malformed log line with its line number.
 *
 * Typical rig loop (issue 6):
 *     hal_can *can;  hal_can_event ev;
 *     hal_socketcan_open(&can, "can0", NULL);
 *     for (;;) {
 *         hal_can_wait(can, 1);                 // or the loop's own timer
 *         while (hal_can_recv(can, &ev) == 1) { ... }
 *         hal_can_send(can, &out_frame);        // -EAGAIN/-ENOBUFS: counted, retry later
 *     }
 *     hal_can_close(can);
 */
#ifndef HAL_CAN_IF_H
#define HAL_CAN_IF_H

#include <stdint.h>

#include "can_frame.h"

typedef enum hal_can_event_kind {
    HAL_EV_FRAME = 1,   /* ev.frame holds a received frame (any kind: check its flags) */
    HAL_EV_DROPS,       /* frames were lost before we could read them: ev.dropped new, ev.drops_total.
                           SocketCAN: from SO_RXQ_OVFL (with a frame) or SO_MEMINFO (queue empty),
                           so it may follow frames that were queued before those drops */
    HAL_EV_LINK_DOWN,   /* interface went down (ENETDOWN) or away (ENODEV): ev.err */
    HAL_EV_LINK_UP,     /* interface is up again (after HAL_EV_LINK_DOWN) */
    HAL_EV_BAD_INPUT,   /* replay: malformed log line ev.line, reason ev.what */
    HAL_EV_END          /* replay: end of the log; no more events */
} hal_can_event_kind;

typedef struct hal_can_event {
    hal_can_event_kind kind;
    hal_can_frame frame;   /* HAL_EV_FRAME */
    uint32_t dropped;      /* HAL_EV_DROPS: lost since the previous HAL_EV_DROPS */
    uint32_t drops_total;  /* HAL_EV_DROPS: running total */
    int err;               /* HAL_EV_LINK_DOWN: positive errno (ENETDOWN, ENODEV) */
    long line;             /* replay: log line of this event; 0 otherwise */
    const char *what;      /* HAL_EV_BAD_INPUT: static description; HAL_EV_DROPS (replay): which note */
} hal_can_event;

typedef struct hal_can_stats {
    uint64_t rx_frames;     /* HAL_EV_FRAME events delivered */
    uint64_t tx_frames;     /* frames accepted by send */
    uint64_t tx_busy;       /* sends refused because the queue was full (-EAGAIN/-ENOBUFS) */
    uint64_t tx_errors;     /* other send failures (link down, invalid frame, ...) */
    uint64_t rx_dropped;    /* frames lost before reading (kernel SO_RXQ_OVFL, loopback queue full, log notes) */
    uint64_t link_downs;    /* HAL_EV_LINK_DOWN events */
    uint64_t bad_input;     /* replay: malformed lines */
    uint64_t time_jumps;    /* timed replay: steps of the log's time back or forward by more than
                               HAL_REPLAY_MAX_PAUSE_US, not waited for (the pacing re-anchored) */
} hal_can_stats;

typedef struct hal_can hal_can;

typedef struct hal_can_ops {
    const char *name;
    /* 1: *ev filled; 0: nothing now; <0: -errno (a fatal backend error) */
    int (*recv)(hal_can *c, hal_can_event *ev);
    /* 0: sent; -EAGAIN/-ENOBUFS: busy, try later; other -errno: failed */
    int (*send)(hal_can *c, const hal_can_frame *f);
    /* wait until recv may return something, at most timeout_ms; 1 ready, 0 timeout */
    int (*wait)(hal_can *c, int timeout_ms);
    void (*close)(hal_can *c);
} hal_can_ops;

struct hal_can {
    const hal_can_ops *ops;
    hal_can_stats stats;     /* updated by the hal_can_* wrappers */
    char iface[16];          /* interface name for logs ("can0", or the log's) */
    void *impl;              /* the backend's state */
};

/* Wrappers: dispatch to the backend and keep c->stats. */
int hal_can_recv(hal_can *c, hal_can_event *ev);
int hal_can_send(hal_can *c, const hal_can_frame *f);
int hal_can_wait(hal_can *c, int timeout_ms);
void hal_can_close(hal_can *c);

/* ---- SocketCAN ---------------------------------------------------------- */

typedef struct hal_socketcan_config {
    int rcvbuf_bytes;       /* receive buffer request (SO_RCVBUFFORCE, else SO_RCVBUF); 0 = kernel
                               default, with which vcan drops past ~278 unread frames */
    int no_fd_frames;       /* 0 (default): also receive CAN FD frames, so they are reported, not ignored */
    int retry_ms;           /* while the link is down/away, how often to check it (default 100) */
} hal_socketcan_config;

/* Open a non-blocking raw socket on iface with SO_TIMESTAMP, SO_RXQ_OVFL and
 * all error classes enabled. cfg may be NULL (defaults). Returns 0 or -errno
 * (-EAFNOSUPPORT: the kernel has no CAN; -ENODEV: no such interface). */
int hal_socketcan_open(hal_can **out, const char *iface, const hal_socketcan_config *cfg);

/* ---- replay of a candump -l log ---------------------------------------- */

typedef enum hal_replay_timing {
    HAL_REPLAY_FAST = 0,    /* every event as soon as it is asked for */
    HAL_REPLAY_TIMED        /* frames released at the log's pace (from the first frame) */
} hal_replay_timing;

/* The longest pause of a log a timed replay waits through (10 s: longer
 * than any pause inside a trial, far shorter than an unattended wait). */
#define HAL_REPLAY_MAX_PAUSE_US 10000000

/* Open path ("-" = stdin). Frames keep their log timestamps. send() is
 * accepted and counted but goes nowhere. Timed: a step of the log's time
 * back, or forward by more than HAL_REPLAY_MAX_PAUSE_US, is released at
 * once and the pacing re-anchored there (stats.time_jumps). Returns 0 or
 * -errno (-EISDIR: path is a directory). */
int hal_replay_open(hal_can **out, const char *path, hal_replay_timing timing);

/* ---- in-process loopback ------------------------------------------------ */

/* A bounded queue of capacity events. Frames sent are queued for recv (as a
 * bus with echo would deliver them) when echo is 1; a full queue drops the
 * frame and reports it as HAL_EV_DROPS, as the kernel does. */
int hal_loopback_open(hal_can **out, int capacity, int echo);
/* Test hooks: queue a received frame / a link change / kernel drops. 0 or -ENOBUFS. */
int hal_loopback_inject(hal_can *c, const hal_can_frame *f);
int hal_loopback_inject_event(hal_can *c, const hal_can_event *ev);
/* The frames sent so far (echo or not), oldest first; returns how many copied. */
int hal_loopback_sent(hal_can *c, hal_can_frame *out, int max);

#endif
