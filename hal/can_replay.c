/*
 * can_replay.c — a `candump -l` log as a receive-only CAN interface.
 *
 * Each log line becomes one event: a frame (with the log's timestamp and
 * its line number), a drop note (DROPCOUNT / RECORDER-OVERFLOW lines), or
 * HAL_EV_BAD_INPUT naming the line and what is wrong with it — a malformed
 * line is reported, never skipped silently. HAL_EV_END ends the log.
 *
 * Timed mode releases each frame when as much time has passed since the
 * first frame (CLOCK_MONOTONIC) as the log says. A log's time that steps
 * back, or forward by more than HAL_REPLAY_MAX_PAUSE_US, is not replayed as
 * such: the frame is released at once and the pacing continues from it
 * (re-anchored), counted in stats.time_jumps. Without this, one frame
 * stamped in the far future stalled `replay --timed` with no output, and
 * after a step back every later frame came at once (issue 15 item 4). The
 * frames keep their log times; judging them is the sample assembler's job.
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "can_if.h"
#include "candump_log.h"
#include "clock.h"

typedef struct replay {
    FILE *fp;
    int owns_fp;
    candump_reader rd;
    hal_replay_timing timing;
    int have_pending;       /* an event read but not yet released (timed mode) */
    hal_can_event pending;
    int started;
    int64_t log_t0_us;      /* the pacing anchor: this log time ... */
    int64_t mono_t0_us;     /* ... was released at this CLOCK_MONOTONIC time */
    int64_t prev_log_us;    /* log time of the last frame released */
    int pending_judged;     /* the pending frame's step from prev_log_us was looked at */
    int ended;
} replay;

/* read the next line into rp->pending */
static int rp_read(hal_can *c, replay *rp)
{
    candump_entry e;
    int r = candump_reader_next(&rp->rd, &e);
    hal_can_event *ev = &rp->pending;
    memset(ev, 0, sizeof *ev);
    if (r < 0) {
        return -errno;
    }
    if (r == 0) {
        ev->kind = HAL_EV_END;
        ev->line = rp->rd.line_no;
        rp->have_pending = 1;
        return 1;
    }
    ev->line = rp->rd.line_no;
    switch (e.kind) {
    case CANDUMP_BLANK:
        return 0;
    case CANDUMP_FRAME:
        ev->kind = HAL_EV_FRAME;
        ev->frame = e.frame;
        if (c->iface[0] == '\0') {
            strcpy(c->iface, e.iface);
        }
        break;
    case CANDUMP_DROPCOUNT:
    case CANDUMP_OVERFLOW:
        ev->kind = HAL_EV_DROPS;
        ev->dropped = e.dropped;
        ev->drops_total = e.drops_total;
        ev->what = (e.kind == CANDUMP_DROPCOUNT) ? "DROPCOUNT note" : "RECORDER-OVERFLOW note";
        break;
    case CANDUMP_BAD:
        ev->kind = HAL_EV_BAD_INPUT;
        ev->what = e.error;
        break;
    }
    rp->have_pending = 1;
    return 1;
}

static void rp_anchor(replay *rp, int64_t log_us)
{
    rp->log_t0_us = log_us;
    rp->mono_t0_us = clock_mono_us();
}

/* µs until the pending frame is due (<= 0: due now) */
static int64_t rp_due_in_us(hal_can *c, replay *rp)
{
    int64_t t;
    if (rp->timing != HAL_REPLAY_TIMED || rp->pending.kind != HAL_EV_FRAME) {
        return 0;
    }
    t = rp->pending.frame.t_us;
    if (!rp->started) {
        rp->started = 1;
        rp->pending_judged = 1;
        rp_anchor(rp, t);
        return 0;
    }
    if (!rp->pending_judged) {
        rp->pending_judged = 1;
        if (t < rp->prev_log_us || t - rp->prev_log_us > HAL_REPLAY_MAX_PAUSE_US) {
            c->stats.time_jumps++;
            rp_anchor(rp, t);
            return 0;
        }
    }
    return (t - rp->log_t0_us) - (clock_mono_us() - rp->mono_t0_us);
}

/* the pending event goes out: remember a frame's log time for the next step */
static void rp_release(replay *rp, hal_can_event *ev)
{
    *ev = rp->pending;
    rp->have_pending = 0;
    if (ev->kind == HAL_EV_FRAME) {
        rp->prev_log_us = ev->frame.t_us;
        rp->pending_judged = 0;
    }
    if (ev->kind == HAL_EV_END) {
        rp->ended = 1;
    }
}

static int rp_recv(hal_can *c, hal_can_event *ev)
{
    replay *rp = c->impl;
    int guard;
    if (rp->ended) {
        ev->kind = HAL_EV_END;
        ev->line = rp->rd.line_no;
        return 1;
    }
    /* skip blank lines; the bound keeps a file of blank lines from looping here forever */
    for (guard = 0; !rp->have_pending && guard < 1024; ++guard) {
        int r = rp_read(c, rp);
        if (r < 0) {
            return r;
        }
    }
    if (!rp->have_pending || rp_due_in_us(c, rp) > 0) {
        return 0;
    }
    rp_release(rp, ev);
    return 1;
}

static int rp_send(hal_can *c, const hal_can_frame *f)
{
    (void)c;
    (void)f;
    return 0; /* a replay has no bus; the caller's recorder still logs what it sent */
}

static int rp_wait(hal_can *c, int timeout_ms)
{
    replay *rp = c->impl;
    int64_t due;
    if (rp->ended) {
        return 1;
    }
    if (!rp->have_pending) {
        int r = rp_read(c, rp);
        if (r <= 0) {
            return 1; /* blank line or error: let recv sort it out */
        }
    }
    due = rp_due_in_us(c, rp);
    if (due <= 0) {
        return 1;
    }
    if (due > (int64_t)timeout_ms * 1000) {
        due = (int64_t)timeout_ms * 1000;
    }
    clock_sleep_us(due);
    return rp_due_in_us(c, rp) <= 0;
}

static void rp_close(hal_can *c)
{
    replay *rp = c->impl;
    if (rp->owns_fp) {
        fclose(rp->fp);
    }
    free(rp);
    free(c);
}

static const hal_can_ops replay_ops = { "replay", rp_recv, rp_send, rp_wait, rp_close };

int hal_replay_open(hal_can **out, const char *path, hal_replay_timing timing)
{
    hal_can *c;
    replay *rp;
    FILE *fp;
    int owns = 0;
    *out = NULL;
    if (path == NULL) {
        return -EINVAL;
    }
    if (strcmp(path, "-") == 0) {
        fp = stdin;
    } else {
        struct stat st;
        fp = fopen(path, "r");
        if (fp == NULL) {
            return -errno;
        }
        /* a directory opens, then fails on the first read: say what it is instead */
        if (fstat(fileno(fp), &st) == 0 && S_ISDIR(st.st_mode)) {
            fclose(fp);
            return -EISDIR;
        }
        owns = 1;
    }
    c = calloc(1, sizeof *c);
    rp = calloc(1, sizeof *rp);
    if (c == NULL || rp == NULL) {
        free(c);
        free(rp);
        if (owns) {
            fclose(fp);
        }
        return -ENOMEM;
    }
    rp->fp = fp;
    rp->owns_fp = owns;
    rp->timing = timing;
    candump_reader_init(&rp->rd, fp);
    c->ops = &replay_ops;
    c->impl = rp;
    *out = c;
    return 0;
}
