/*
 * engine.h — the live rig's deterministic core: samples, TD_* frames and
 * RIG_CMD in, prediction frames out. No I/O, no clock, no allocation: the
 * same inputs in the same order give the same frames, whether they come
 * from a socket in real time (host/rig/loop.c) or from a log offline.
 *
 * States (RIG_STATUS byte 0):
 *   idle (0)    disarmed by RIG_CMD 2 (or profile start = idle)
 *   armed (1)   waiting for the force plate's touchdown (hal/forceplate.h)
 *   landing (2) the model runs: one PRED_GRF per sample for landing_ms,
 *               PRED_INTERNAL every internal_every samples, PRED_FORECAST
 *               every forecast_every samples
 *   done (3)    the landing window is over; when the plate has been
 *               unloaded for rearm_unloaded_ms the engine asks for the plate
 *               to be re-zeroed and is armed again
 *   fault (4)   a landing was aborted (input gap longer than max_gap_ms);
 *               re-arms like done
 *
 * At touchdown the model starts from the TD_* frames if fresh ones came
 * (td_frames.h), else from the selected trial's touchdown state. Its t = 0
 * is the contact, fitted to the plate's pre-trigger samples (onset.h,
 * profile model_start = contact; or the trigger sample, model_start =
 * trigger): on the trigger sample the model first catches up over the
 * n_back steps from the contact to it. Each sample then steps the model
 * n_sub times (1 ms / dt: 4 for models 2 and 3, 5 for model 1); the
 * prediction of landing sample j is the model's output at n_back dt + j ms
 * after the contact (the first of those steps), the time that sample was
 * taken.
 *
 * A missing sample (seq gap) or one with a frame missing is held: the
 * model still steps, the EMG excitation and the measured force are the
 * last ones, and the frame says so (flag bit 2).
 */
#ifndef LM_RIG_ENGINE_H
#define LM_RIG_ENGINE_H

#include <stdint.h>

#include "core/gm_model.h"
#include "hal/can_frame.h"
#include "hal/rig_input.h"
#include "activation.h"
#include "fc_worker.h"
#include "forecast.h"
#include "profile.h"
#include "td_frames.h"

#define RIG_EVAL_BASES 8
#define RIG_EVAL_LANDINGS 32

enum rig_state { RIG_IDLE = 0, RIG_ARMED = 1, RIG_LANDING = 2, RIG_DONE = 3, RIG_FAULT = 4 };

/* flag bits of PRED_GRF / PRED_FORECAST / PRED_INTERNAL byte 7 */
#define RIG_FLAG_RUNNING 0x01u
#define RIG_FLAG_OVERFLOW 0x02u
#define RIG_FLAG_HELD 0x04u
#define RIG_FLAG_FORECAST_VALID 0x08u
#define RIG_FLAG_RISK 0x10u

/* Everything the engine counts (cumulative; RIG_STATUS shows some of them). */
typedef struct rig_engine_counts {
    uint64_t samples;           /* samples processed (received) */
    uint64_t held;              /* missing samples held during a landing */
    uint64_t gaps_seen;         /* missing samples seen in any state */
    uint64_t incomplete;        /* received samples with a frame missing (held, flagged) */
    uint64_t saturated;         /* received samples with a saturated channel */
    uint64_t landings;
    uint64_t landings_aborted;  /* gap longer than max_gap, or RIG_CMD disarm */
    uint64_t landings_from_td;  /* started from TD_* frames */
    uint64_t td_frames;
    uint64_t td_stale;          /* TD frames too old at touchdown, unused */
    uint64_t td_late;           /* TD frames during a landing, unused */
    uint64_t td_rejected;       /* TD values out of range, trial state used */
    uint64_t pred_grf;          /* frames produced, by kind */
    uint64_t pred_internal;
    uint64_t pred_forecast;
    uint64_t overflow_samples;  /* landing samples whose steps saturated (core sticky flags grew) */
    uint64_t encode_clamped;    /* output values outside their signal's range (clamped) */
    uint64_t forecasts;         /* forecasts begun */
    uint64_t forecasts_late;    /* worker not done at the publishing sample */
    uint64_t forecasts_skipped; /* worker still busy at the next base */
    uint64_t forecast_overflow; /* forecast runs that saturated */
    uint64_t forecast_idle_steps;   /* inline: forecast steps run in the loop's idle time */
    uint64_t forecast_forced_steps; /* inline: steps left at the publishing sample, run then */
    uint64_t bursts;            /* runs of >= burst_samples samples < 1/4 period apart */
    uint64_t commands;
    uint64_t commands_refused;
} rig_engine_counts;

/* Output: one frame to send now (PRED_*). */
typedef void (*rig_emit_fn)(void *ctx, const hal_can_frame *f, int64_t sample_index, int held);
/* Event-log line (no trailing newline). */
typedef void (*rig_note_fn)(void *ctx, const char *line);

typedef struct rig_engine {
    const rig_profile *prof;
    const rig_models *models;
    int fc_mode;                /* enum rig_forecast_mode actually used */
    rig_emit_fn emit;
    rig_note_fn note;
    void *ctx;

    int state;
    int trial;                  /* selected trial index */
    int landing_td;             /* this landing started from TD frames */
    uint32_t landing_id;
    int64_t next_index;         /* sample index expected next (-1: none yet) */
    int64_t td_index;           /* sample index of the touchdown */
    int32_t j;                  /* landing sample of the next step */
    int unloaded_run;           /* samples in a row with the plate unloaded (done/fault) */
    int want_plate_reset;       /* the loop re-zeroes the plate and clears this */
    double last_fz_n;           /* last measured, zeroed Fz (held when missing) */
    int64_t last_t_us;          /* timestamp of the last sample, for burst detection */
    int fast_run;
    int fast_run_counted;
    int held_run;               /* consecutive held samples in this landing */

    rig_act act;
    rig_td_frames td;
    int td_ready;               /* td_model holds the state of all three TD frames */
    int td_ready_trial;
    gm_model td_model;          /* built when the TD frames came (before touchdown) */
    gm_model model;             /* this landing's model (trial or TD state) */
    gm_data data;               /* the live model */
    gm_spec spec_scratch;       /* for building a model from TD frames */
    int fc_from_ramp[GM_NM];    /* muscles that follow their ramp during this landing */
    rig_fc_result main_peak;    /* the live model's peak so far this landing */
    rig_onset td_onset;         /* td_model's plate force from its contact (onset.h) */
    int32_t n_back;             /* this landing: model steps run from the fitted contact to the trigger sample */
    double contact_lag_s;       /* ... the fitted lag itself (-1: not fitted, started at the trigger) */

    /* forecast */
    rig_forecast fc;            /* inline / sync */
    rig_fc_worker *worker;      /* thread mode (owned by the caller) */
    uint32_t fc_epoch;
    int fc_pending;             /* a forecast begun and not yet published */
    rig_fc_result published;    /* latest published forecast (for the risk flag) */

    /* forecast evaluation (offline accuracy report): extra forecasts from
     * these landing samples, results per landing */
    int n_eval;
    int32_t eval_base[RIG_EVAL_BASES];
    int n_eval_landings;
    rig_fc_result eval[RIG_EVAL_LANDINGS][RIG_EVAL_BASES];
    rig_fc_result eval_final[RIG_EVAL_LANDINGS];  /* the live model's own peak over the landing */
    rig_forecast eval_fc;

    rig_engine_counts n;
    int reset_requested;        /* RIG_CMD 3: the loop restarts the RIG_STATUS counters and clears this */
} rig_engine;

/* fc_mode: the profile's forecast_mode, or RIG_FC_SYNC (offline). worker:
 * a started worker for RIG_FC_THREAD, else NULL. */
void rig_engine_init(rig_engine *e, const rig_profile *p, const rig_models *ms, int fc_mode, rig_fc_worker *worker,
                     rig_emit_fn emit, rig_note_fn note, void *ctx);

/* One sample from the HAL (in index order). Handles any gap before it. */
void rig_engine_sample(rig_engine *e, const rig_processed *p);
/* Inline forecast: run up to max_steps of the pending forecast (the loop
 * calls this when no input is waiting). Returns 1 while work remains.
 * Whatever is left at the publishing sample is run then, after that
 * sample's PRED_GRF went out, so the result never depends on timing. */
int rig_engine_idle(rig_engine *e, long max_steps);
/* A decoded TD_* frame / RIG_CMD frame, in bus order with the samples. */
void rig_engine_td(rig_engine *e, const rig_msg *m);
void rig_engine_cmd(rig_engine *e, const rig_msg *m);

/* The input ended (log, signal, --seconds): a landing still open ends here,
 * with its line in the event log. */
void rig_engine_finish(rig_engine *e);

/* Evaluate forecasts from these landing samples (ms after touchdown) in
 * every landing, alongside the normal ones (offline use: it costs a whole
 * forecast per base on the sample path). */
void rig_engine_eval_forecasts(rig_engine *e, const int32_t *bases, int n);

const char *rig_state_name(int state);

#endif
