/*
 * seq_timeline.h — which sample a sensor frame belongs to, judged from its
 * seq (the node's sample counter, modulo 256) and its time together, so
 * that neither a bad timestamp nor a restarted counter gives a wrong answer
 * (issue 15 items 1, 2, 9).
 *
 * The seq counter is exact but ambiguous beyond ±128 samples; the time is
 * unambiguous but can be wrong (a frame stamped +100 s, a clock stepped by
 * NTP in a log, a sender that stalled). A frame is taken at once when both
 * agree: seq moved forward by a_step samples and the time by e periods with
 * |a_step − e| <= tol. Otherwise the sample assembler holds it and looks at
 * the frames after it:
 *   - the next frames agree with the old timeline: the held frame was alone
 *     in its disagreement. Taken by its seq (late or out of order: counted
 *     as such; a bad timestamp: reported, the time not used), unless its seq
 *     is far ahead of its neighbours (a corrupt seq: discarded, reported);
 *   - frames of two later samples agree with the held one (SEQ_CONFIRM_SAMPLES;
 *     one is not enough: a few late frames of consecutive old samples
 *     delivered together agree among themselves too): the timeline itself
 *     changed (seq_decide): a long outage (the time says > 128
 *     samples and seq agrees modulo 256: the missing samples are a gap), a
 *     time step with seq continuing (reported, the time re-anchored), a
 *     forward jump of seq (lost samples: a gap), or seq going back with the
 *     time continuing: a restart (reported, seq re-synchronised: later
 *     frames map through an offset). A restart to a higher seq (from 200 to
 *     0) cannot be told from lost samples — kernel drops on a sender whose
 *     pace varies look the same (measured in the vcan guest under load) —
 *     and is taken as a gap, reported as one.
 * A stream whose time does not run at real time (a log replayed as fast as
 * it goes; a sender slower than the node's clock, as canplayer in a loaded
 * emulator) says nothing about elapsed samples: then ("untrusted": the last
 * 32 samples took less than 3/4 or more than 4/3 of their real time) a
 * forward seq step is a gap whatever the time says, as the seq counter
 * alone would have it, and a restart is not timed by the clock.
 * A time step forward of less than 128 samples with seq going on is a
 * delivery stall (frames late on the wire or in the sender, then a burst):
 * taken by seq, counted (stats.stalls), not reported as a fault.
 * Frames without a time (t = 0) are judged by seq alone.
 */
#ifndef HAL_SEQ_TIMELINE_H
#define HAL_SEQ_TIMELINE_H

#include <stdint.h>

#define SEQ_TOL_PERIODS 8     /* timestamp jitter tolerated between seq and time, in sample periods */
#define SEQ_PACE_SAMPLES 32   /* samples over which the stream's pace is judged */
#define SEQ_CONFIRM_SAMPLES 2 /* samples after a held frame that confirm a change of the timeline */

typedef struct seq_timeline {
    int64_t period_us;
    int started;
    int64_t newest;          /* newest sample index placed */
    int64_t newest_t_us;     /* the time it was placed with (0: none trusted yet) */
    unsigned offset;         /* added to seq (mod 256) since the last restart */
    int64_t pace_index;      /* start of the current pace window */
    int64_t pace_t_us;
    int trusted;             /* the last window ran at >= 3/4 of real time */
    int64_t prev_t_us;       /* time of the previous frame seen (for steps back) */
} seq_timeline;

/* What one frame says against the timeline. */
typedef struct seq_view {
    unsigned seq;            /* as on the bus */
    int64_t t_us;            /* its time (0: none) */
    int64_t a_index;         /* nearest index to newest with its (re-synchronised) seq */
    int64_t a_step;          /* a_index − newest, −128..127 */
    int have_t;              /* the frame and the timeline both have a time */
    int64_t e;               /* periods elapsed since newest by the time (if have_t) */
    int consistent;          /* seq and time agree: take it now */
    int64_t back_us;         /* > 0: stamped this much earlier than the previous frame */
} seq_view;

typedef enum seq_decision {
    SEQ_OUTAGE = 0,          /* > 128 samples missing: index from the time, seq agrees */
    SEQ_TIME_STEP,           /* seq continued, the time stepped: index by seq, time re-anchored */
    SEQ_RESTARTED            /* seq restarted, the time continued: index from the time, offset re-set */
} seq_decision;

void seq_timeline_init(seq_timeline *tl, int64_t period_us);
/* The first frame: its seq is its index. */
void seq_timeline_start(seq_timeline *tl, unsigned seq, int64_t t_us);
void seq_judge(const seq_timeline *tl, unsigned seq, int64_t t_us, seq_view *v);
/* Does frame (seq, t) continue after held frame h (seq forward, the time
 * not behind it; ahead is a sender that stalled again)? *samples_after:
 * how many samples after h's it is. */
int seq_follows(const seq_timeline *tl, const seq_view *h, unsigned seq, int64_t t_us, int64_t *samples_after);
/* A confirmed change of the timeline at held frame h: what it is and h's index. */
seq_decision seq_decide(const seq_timeline *tl, const seq_view *h, int64_t *index);
/* Map seq to index from now on (a restart). */
void seq_resync(seq_timeline *tl, unsigned seq, int64_t index);
/* A frame was placed at index; time_ok: its time is trusted (re-anchors). */
void seq_timeline_placed(seq_timeline *tl, int64_t index, int64_t t_us, int time_ok);
/* Every frame seen (for steps back). */
void seq_timeline_saw(seq_timeline *tl, int64_t t_us);

#endif
