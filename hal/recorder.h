/*
 * recorder.h — logs every frame in and out in `candump -l` format without
 * blocking the caller: a bounded queue and a writer thread.
 *
 * The rig loop calls hal_recorder_frame() for each frame as it arrives
 * (before decoding, so a frame that fails to decode is still kept) and for
 * each frame it sends (flag HAL_CAN_FLAG_TX: written with a " T" suffix as
 * `candump -x` does; canplayer ignores it). Kernel drops go in with
 * hal_recorder_drops() as can-utils' "DROPCOUNT: ..." line, in order.
 *
 * The caller never waits on the disk: it takes a mutex for a copy of one
 * entry, and the writer holds that mutex only to copy out a batch of at
 * most 256 entries (~20 KB). When the queue is full the frame is not
 * logged and counted; the log gets a "RECORDER-OVERFLOW: lost N CAN
 * frames (total M)" line at the place of the loss (one queue slot is kept
 * for it), and hal_recorder_stats() reports it. Write errors (disk full)
 * are counted, the first errno kept, and the writer keeps draining.
 */
#ifndef HAL_RECORDER_H
#define HAL_RECORDER_H

#include <stdint.h>
#include <stdio.h>

#include "can_frame.h"

typedef struct hal_recorder hal_recorder;

typedef struct hal_recorder_stats {
    uint64_t frames_queued;     /* accepted into the queue */
    uint64_t frames_written;    /* written to the log */
    uint64_t frames_lost;       /* refused: queue full (also noted in the log) */
    uint64_t notes_written;     /* DROPCOUNT / RECORDER-OVERFLOW lines */
    uint64_t write_errors;      /* failed writes */
    int first_errno;            /* of the first failed write, 0 none */
    int max_queued;             /* high-water mark of the queue */
} hal_recorder_stats;

/* Open path for writing ("-" = stdout) and start the writer thread.
 * iface names the interface in each line. capacity: queue entries (>= 4;
 * 0 = 16384, 4 s of the rig's 4 frames/ms). Returns 0 or -errno. */
int hal_recorder_open(hal_recorder **out, const char *path, const char *iface, int capacity);

/* Queue one frame (its t_us is the line's time). Never blocks on I/O.
 * Returns 0, or -ENOBUFS when the queue was full (counted and noted). */
int hal_recorder_frame(hal_recorder *r, const hal_can_frame *f);
/* Queue a DROPCOUNT note: dropped new frames, total so far. */
int hal_recorder_drops(hal_recorder *r, uint32_t dropped, uint32_t total);

/* Blocking mode (for offline runs, where nothing waits on the caller): a
 * full queue makes hal_recorder_frame wait for the writer instead of
 * losing the frame. Off by default (the live loop must never wait). */
void hal_recorder_set_blocking(hal_recorder *r, int on);

/* A consistent snapshot of the counters (may be called at any time). */
void hal_recorder_stats_get(hal_recorder *r, hal_recorder_stats *out);

/* Drain the queue, stop the thread, close the file. Fills *out (may be
 * NULL). Returns 0, or -errno of the first write/close error. */
int hal_recorder_close(hal_recorder *r, hal_recorder_stats *out);

#endif
