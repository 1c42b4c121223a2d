/*
 * rig_input.h — the rig's receive pipeline on top of any hal_can backend:
 *
 *   event -> recorder (raw frame, before decoding) -> rig_decode
 *         -> sample assembly (seq) -> force-plate zeroing/touchdown
 *         -> EMG envelopes (% MVC) -> the caller's callback, one per sample
 *
 * Every abnormal condition is counted and reported through ri->issues with
 * its location (issues.h). rig_input_send() sends a frame and records it
 * (marked " T"), so the log holds what went out as well as what came in. This is what the live rig loop (issue 6), `landing replay` and the
 * vcan tests all use.
 */
#ifndef HAL_RIG_INPUT_H
#define HAL_RIG_INPUT_H

#include <stdint.h>

#include "can_if.h"
#include "emg_envelope.h"
#include "forceplate.h"
#include "issues.h"
#include "recorder.h"
#include "rig_bus.h"
#include "sample_asm.h"

typedef struct rig_input_config {
    sample_asm_config assembly;   /* zero = defaults */
    forceplate_config plate;      /* zero = defaults (25 N, 200 + 100 samples) */
    double mvc_uv[RIG_N_EMG];     /* per channel; 0 = not configured (% MVC is NaN) */
    double envelope_fc_hz;        /* 0 = 6 Hz (§4.2.23) */
    double sample_rate_hz;        /* 0 = 1000 */
} rig_input_config;

/* One processed sample, as the callback receives it. */
typedef struct rig_processed {
    const rig_sample *sample;     /* raw, as assembled */
    double force_n[3];            /* zeroed Fx, Fy, Fz (offset as of this sample) */
    double moment_nm[3];          /* zeroed Mx, My, Mz */
    double emg_env_uv[RIG_N_EMG]; /* linear envelope, µV */
    double emg_pct_mvc[RIG_N_EMG];/* envelope, % MVC (NaN without MVC) */
    int plate_zeroed;             /* the offset window holds at least zero_min samples */
    int plate_zero_failed;        /* a trigger came before the plate could be zeroed (forceplate.h) */
    int touchdown;                /* this sample is the touchdown */
    const fp_kept *pre;           /* touchdown: the plate's pre-trigger samples (oldest first), else NULL */
    int n_pre;
} rig_processed;

typedef void (*rig_processed_fn)(void *ctx, const rig_processed *p);

typedef struct rig_input_stats {
    uint64_t events;
    uint64_t frames;              /* frames received (all kinds) */
    uint64_t decoded;             /* frames that decoded (RIG_OK) */
    uint64_t sensor_frames;       /* of which FP_FORCE, FP_MOMENT, EMG_A, EMG_B */
    uint64_t touchdown_frames;    /* TD_BODY / TD_ANGLES / TD_RATES */
    uint64_t command_frames;      /* RIG_CMD */
    uint64_t output_frames;       /* PRED_* / RIG_STATUS seen on the bus */
    uint64_t sent;                /* rig_input_send successes */
} rig_input_stats;

typedef struct rig_input {
    hal_can *can;
    hal_recorder *rec;            /* may be NULL */
    hal_issues issues;
    sample_asm assembly;
    forceplate plate;
    emg_envelope env[RIG_N_EMG];
    rig_input_stats stats;
    rig_msg last_td[3];           /* latest TD_BODY, TD_ANGLES, TD_RATES (msg NULL = none) */
    rig_msg last_cmd;             /* latest RIG_CMD */
    int ended;                    /* replay: the log ended */
    int link_up;                  /* 0 after HAL_EV_LINK_DOWN until HAL_EV_LINK_UP */
    rig_processed_fn on_sample;
    void *ctx;
} rig_input;

/* Returns 0, or -EINVAL for an invalid configuration (negative MVC, a
 * cut-off at or above half the sample rate). cfg may be NULL. Issues are
 * printed (first print_limit per kind) to the printer; source names the
 * log or interface in the messages. */
int rig_input_init(rig_input *ri, hal_can *can, hal_recorder *rec, const rig_input_config *cfg,
                   const char *source, unsigned print_limit, hal_issue_printer printer, void *printer_ctx,
                   rig_processed_fn on_sample, void *ctx);

/* Handle up to max_events pending events without blocking. Returns the
 * number handled (0: nothing pending), or -errno of a backend failure. */
int rig_input_poll(rig_input *ri, int max_events);

/* Send, then record the frame (flag TX, " T" in the log). A refused send
 * is not recorded as sent: it is counted and reported (HAL_ISSUE_TX_FAILED,
 * with the errno text) and its -errno returned. */
int rig_input_send(rig_input *ri, const hal_can_frame *f);

/* End of a trial: emit the samples still open; report a missing touchdown. */
void rig_input_finish(rig_input *ri);

/* Why a plate has no touchdown, in words (for the "no touchdown" reports). */
const char *rig_input_no_touchdown_why(const forceplate *fp);

#endif
