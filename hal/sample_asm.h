/*
 * sample_asm.h — frames -> 1 kHz samples keyed by seq.
 *
 * A sample is one reading of every channel: the four sensor frames
 * FP_FORCE, FP_MOMENT, EMG_A and EMG_B with the same seq. seq is a sample
 * counter modulo 256; the assembler unwraps it into a sample index that
 * keeps counting. Which index a frame has is judged from its seq and its
 * time together (seq_timeline.h): a frame on which they disagree is held
 * (at most SAMPLE_HOLD_MAX frames) until the frames after it show whether
 * it was alone (late, a bad timestamp, a corrupt seq) or the timeline
 * changed (an outage longer than 128 samples, a step of the clock, a seq
 * restart). The time judged is the frame's mono_us, else its t_us.
 *
 * Samples stay open for `window` samples so that late and out-of-order
 * frames can still join them; a complete sample is emitted at once (in
 * index order). A sample that is still incomplete when the window moves
 * past it is emitted with its missing parts flagged.
 *
 * EMG is optional: a recording of the plate alone (FP_FORCE and FP_MOMENT,
 * as most labs have) is complete. A sample needs the plate's two frames
 * and the EMG frames the stream carries: EMG_A / EMG_B are expected from
 * the first frame of theirs on. Until the first `window` samples have been
 * seen nobody knows yet whether EMG is coming, so those samples wait for
 * all four frames or for the window; after that a plate-only stream's
 * samples are emitted at once, complete. `stats.without_emg` counts the
 * samples emitted with no EMG because the stream had none (yet). Counted and reported
 * (issues.h), each with the frame id, seq, sample index and log line:
 *   seq gap       no frame of a sample arrived (amount = samples)
 *   incomplete    a sample emitted with parts missing
 *   duplicate     a second frame of one id for one sample (the first is kept)
 *   late          a frame for a sample already emitted (not merged; it is in the recorder's log)
 *   out of order  a frame for an older sample than the newest seen (still merged)
 *   saturated     a channel at full scale (status bit 0, or the value at the int16 limits)
 *   lead-off      an EMG electrode off (status bit 0)
 *   time jump     a frame's time disagrees with its seq: one bad stamp (seq kept) or a step of
 *                 the clock (re-anchored); the samples are unaffected
 *   time back     a frame stamped earlier than the frame before it
 *   seq restart   the node's counter restarted while the time went on: re-synchronised
 *   seq jump      a frame's seq far ahead of its time and its neighbours: discarded
 * Every sensor frame ends in exactly one of: merged into a sample, a
 * duplicate, late, or discarded (stats: frames == merged + duplicates +
 * late + discarded once nothing is held, e.g. after sample_asm_flush).
 */
#ifndef HAL_SAMPLE_ASM_H
#define HAL_SAMPLE_ASM_H

#include <stdint.h>

#include "can_frame.h"
#include "issues.h"
#include "rig_bus.h"
#include "seq_timeline.h"

#define RIG_N_EMG 6
#define SAMPLE_ASM_MAX_WINDOW 64
#define SAMPLE_HISTORY 256  /* emitted samples remembered to tell late from duplicate */
#define SAMPLE_HOLD_MAX 16  /* frames held while the timeline is in doubt (four samples) */

/* parts of a sample (bit numbers in rig_sample.parts) */
enum { PART_FP_FORCE = 0, PART_FP_MOMENT = 1, PART_EMG_A = 2, PART_EMG_B = 3, N_PARTS = 4 };
#define SAMPLE_ALL_PARTS 0x0Fu

/* EMG channel order (emg_uv[]): EMG_A then EMG_B, as on the bus */
extern const char *const rig_emg_names[RIG_N_EMG];

typedef struct rig_sample {
    int64_t index;            /* sample number (unwrapped seq) */
    uint8_t seq;              /* index mod 256, as on the bus */
    uint8_t parts;            /* which frames arrived (bit PART_*) */
    int64_t t_us;             /* timestamp of the sample's first frame (wall clock, as logged) */
    int64_t mono_us;          /* its judged time (mono_us, else t_us; the timeline's estimate
                                 where that frame's time was found wrong); 0 = none */
    uint8_t missing;          /* parts expected but not arrived (0: complete) */
    long line;                /* log line of the sample's first frame (replay) */
    int16_t raw[N_PARTS][3];  /* channel values as sent */
    double force_n[3];        /* Fx, Fy, Fz, as measured (not zeroed) */
    double moment_nm[3];      /* Mx, My, Mz */
    double emg_uv[RIG_N_EMG]; /* raw EMG */
    uint16_t saturated;       /* bit per channel: 0-2 force, 3-5 moment, 6-11 EMG */
    uint8_t lead_off;         /* bit per EMG channel */
    uint8_t plate_trigger;    /* FP_FORCE status bit 1 as sent by the node */
    uint8_t plate_zeroing;    /* FP_FORCE status bit 2 */
} rig_sample;

typedef void (*rig_sample_fn)(void *ctx, const rig_sample *s);

typedef struct sample_asm_config {
    int window;               /* samples kept open, 1..64 (default 8) */
    int64_t period_us;        /* sample period (default 1000) */
} sample_asm_config;

typedef struct sample_asm_stats {
    uint64_t frames;          /* sensor frames accepted */
    uint64_t merged;          /* of which merged into a sample */
    uint64_t discarded;       /* of which discarded as faults (seq jump) */
    uint64_t samples;         /* samples emitted */
    uint64_t complete;        /* emitted with every expected frame */
    uint64_t incomplete;
    uint64_t without_emg;     /* of the complete, emitted without EMG: the stream had none (yet) */
    int64_t emg_first_index;  /* sample of the first EMG frame, -1 none */
    uint64_t missing;         /* samples with no frame at all (seq gaps) */
    uint64_t gap_events;
    uint64_t duplicates;
    uint64_t late;
    uint64_t out_of_order;
    uint64_t saturated;       /* samples with any channel saturated */
    uint64_t lead_off;        /* samples with any electrode off */
    uint64_t time_jumps;      /* frames whose time was not used (bad stamp) or re-anchored the timeline */
    uint64_t time_backwards;
    uint64_t seq_restarts;
    uint64_t stalls;          /* the frames' time stepped < 128 samples ahead with seq going on */
} sample_asm_stats;

/* a frame waiting for the frames after it (see above) */
typedef struct sample_held {
    rig_msg m;
    hal_can_frame f;
    long line;
    seq_view v;               /* as judged when it arrived */
} sample_held;

typedef struct sample_asm {
    sample_asm_config cfg;
    rig_sample slots[SAMPLE_ASM_MAX_WINDOW];
    int64_t history_index[SAMPLE_HISTORY];   /* index emitted in this history slot, -1 none */
    uint8_t history_parts[SAMPLE_HISTORY];
    int started;
    int64_t next_out;         /* index of the next sample to emit */
    int64_t newest;           /* newest index seen */
    int64_t newest_t_us;
    int64_t gap_start;        /* the current run of missing samples, reported when it ends */
    int64_t gap_len;
    seq_timeline tl;          /* seq + time -> index */
    sample_held held[SAMPLE_HOLD_MAX];
    int n_held;
    uint64_t dropped_pending; /* frames the kernel (or a log's notes) said were lost before the next frame */
    int64_t first_index;      /* the first sample seen */
    uint8_t seen_parts;       /* parts any frame so far carried */
    sample_asm_stats stats;
    hal_issues *issues;
    rig_sample_fn on_sample;
    void *ctx;
} sample_asm;

/* cfg may be NULL (defaults). issues may be NULL (count in stats only). */
void sample_asm_init(sample_asm *sa, const sample_asm_config *cfg, hal_issues *issues, rig_sample_fn on_sample,
                     void *ctx);

/* Feed one decoded sensor frame (m from rig_decode == RIG_OK). Frames of
 * other messages are ignored (returns 0); sensor frames return 1. */
int sample_asm_push(sample_asm *sa, const rig_msg *m, const hal_can_frame *f, long line);

/* The kernel dropped `frames` frames before the next one (HAL_EV_DROPS, or
 * a log's DROPCOUNT note): the next frame's seq step is judged against
 * that count (frames / 4 samples) rather than against its time, which on a
 * sender whose pace varies cannot count samples. */
void sample_asm_dropped(sample_asm *sa, uint64_t frames);

/* Parts a sample needs now: the plate's two, and EMG once the stream carried it. */
unsigned sample_asm_expected(const sample_asm *sa);

/* Emit everything still open (end of a trial); frames still held are
 * judged alone. */
void sample_asm_flush(sample_asm *sa);

#endif
