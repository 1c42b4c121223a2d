/*
 * loop.h — the rig's receive/predict/send loop around any hal_can backend
 * (SocketCAN, a replayed log, the bench's socket pair).
 *
 *   wait for the interface (poll: the only place the loop blocks, and never
 *   longer than the next RIG_STATUS is due)
 *   -> each event, one at a time: recorder, decode, sample assembly, plate,
 *      EMG envelopes (hal/rig_input.h) -> engine (engine.h) -> PRED_* sent
 *      at once and recorded -> the forecast's share of work
 *   -> TD_* and RIG_CMD frames go to the engine in bus order
 *   -> RIG_STATUS every status_period_ms (wall clock when live; every
 *      status_period_ms samples offline)
 *
 * Live: memory locked, stack pre-faulted, optional SCHED_FIFO; the event
 * log and the recorder write from their own threads; PRED_GRF latency
 * (frame arrival, the kernel's receive timestamp where there is one, to
 * the send) goes into a histogram. Offline: the same engine, with the
 * forecast done at once (identical numbers, see forecast.h).
 */
#ifndef LM_RIG_LOOP_H
#define LM_RIG_LOOP_H

#include <signal.h>
#include <stdint.h>

#include "hal/can_if.h"
#include "hal/recorder.h"
#include "engine.h"
#include "latency.h"
#include "profile.h"
#include "rt.h"

typedef struct rig_loop_opts {
    hal_can *can;                 /* opened by the caller; not closed here */
    const char *source;           /* interface or log, for messages */
    int live;                     /* 1 real time, 0 offline */
    int arrival_now;              /* live replay: a frame's arrival is when it is read (the log's
                                     times are the recording's) */
    const char *record_path;      /* candump -l of every frame in and out (NULL: none) */
    const char *record_iface;     /* interface name in that log (default "can0") */
    const char *events_path;      /* event log (NULL: stderr) */
    const char *pred_out;         /* PRED_* frames only, candump -l (NULL: none) */
    int forecast_mode;            /* -1: the profile's; RIG_FC_SYNC: at once (offline) */
    double max_seconds;           /* stop after this long (0: until the log ends or a signal) */
    int lock_memory;              /* -1: the profile's, else 0/1/2 (enum rig_lock_mode) */
    int fifo_priority;            /* -1: the profile's */
    volatile sig_atomic_t *stop;  /* set by the caller's signal handler (may be NULL) */
    int measure;                  /* bench: CPU time per sample by state */
    const int32_t *eval_bases;    /* forecast evaluation bases (offline), n_eval of them */
    int n_eval;
} rig_loop_opts;

typedef struct rig_loop_stats {
    rig_engine_counts engine;
    uint64_t hal_issues[32];      /* hal_issues.events per kind */
    uint64_t hal_amount[32];
    uint64_t samples_missing;     /* from the assembler */
    uint64_t samples_incomplete;
    uint64_t frames_in;
    uint64_t frames_sent;
    uint64_t status_sent;
    uint64_t tx_failed;
    uint64_t kernel_drops;
    uint64_t recorder_lost;
    uint64_t pred_lost;           /* PRED_* frames --pred-out's queue refused (live only; offline waits) */
    uint64_t evlog_lost;
    uint64_t deadline_misses;     /* PRED_GRF later than one sample period */
    rig_latency *lat;             /* PRED_GRF latency (live); caller-owned, may be NULL */
    double wall_s;
    double cpu_s;                 /* loop thread */
    double worker_cpu_s;          /* forecast worker thread */
    double cpu_idle_s;            /* loop thread: inline forecast steps in idle time */
    double cpu_us_landing;        /* per landing sample (measure) */
    double cpu_us_other;          /* per other sample (measure) */
    uint64_t samples_landing;
    uint64_t samples_other;
    rig_rt_result rt;
    long minor_faults;            /* page faults while running (whole process) */
    long major_faults;
    int stopped_by_signal;
    int backend_error;            /* -errno of a fatal backend failure, 0 none */
    int io_error;                 /* recorder / event log / pred-out write failed */
    /* forecast evaluation, copied from the engine */
    int n_eval;
    int32_t eval_base[RIG_EVAL_BASES];
    int n_eval_landings;
    rig_fc_result eval[RIG_EVAL_LANDINGS][RIG_EVAL_BASES];
    rig_fc_result eval_final[RIG_EVAL_LANDINGS];
} rig_loop_stats;

/* Run until the log ends, max_seconds pass, *stop is set, or the backend
 * fails. Returns 0, or -errno for a set-up failure (nothing run). */
int rig_loop_run(const rig_profile *p, const rig_models *ms, const rig_loop_opts *o, rig_loop_stats *out);

#endif
