/*
 * fc_worker.h — the forecast on a worker thread (profile forecast_mode =
 * thread), so that the per-sample loop does none of its steps.
 *
 * One job at a time. The loop posts a job (a copy of the live data, and of
 * the landing model when it changed) only when the worker is idle, and at
 * the publishing sample asks whether that job is done; it never waits. A
 * job still running then is "late": counted, published as not valid, and
 * its result dropped, so what is published never depends on timing except
 * through that counted fault. Handshake: a POSIX semaphore to wake the
 * worker, and an acquire/release atomic "done" epoch (no lock on the loop's
 * side).
 */
#ifndef LM_RIG_FC_WORKER_H
#define LM_RIG_FC_WORKER_H

#include <pthread.h>
#include <semaphore.h>
#include <stdint.h>

#include "forecast.h"

typedef struct rig_fc_worker {
    pthread_t thread;
    sem_t go;
    int started;
    int quit;                /* set before the final sem_post */
    uint32_t epoch_posted;   /* written by the loop before posting */
    uint32_t epoch_done;     /* atomic: epoch of the last finished job (== epoch_posted: idle) */
    uint64_t jobs_posted;    /* loop side */
    gm_model model;          /* the worker's copy of the landing model */
    uint32_t model_id;       /* which landing's model is in `model` */
    int from_ramp[GM_NM];
    rig_forecast job;
    int64_t cpu_ns;          /* worker CPU time, for the bench (atomic) */
    uint64_t jobs;
} rig_fc_worker;

/* Start the thread (stack_bytes 0 = 256 KB). Returns 0 or -errno. */
int rig_fc_worker_start(rig_fc_worker *w, size_t stack_bytes);
/* Post a job; -EBUSY if the previous one still runs (nothing posted). */
int rig_fc_worker_post(rig_fc_worker *w, uint32_t epoch, const gm_model *m, uint32_t model_id, const gm_data *snap,
                       const int from_ramp[GM_NM], int n_sub, int32_t base, int32_t end_sample,
                       const rig_fc_result *so_far);
/* 1 and *out if the job of `epoch` is done; 0 if not (yet). */
int rig_fc_worker_result(rig_fc_worker *w, uint32_t epoch, rig_fc_result *out);
void rig_fc_worker_stop(rig_fc_worker *w);

#endif
