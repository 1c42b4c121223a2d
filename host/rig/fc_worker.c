/*
 * fc_worker.c — see fc_worker.h.
 */
#include "fc_worker.h"
#include "hal/clock.h"

#include <errno.h>
#include <string.h>
#include <time.h>

static void *worker_main(void *arg)
{
    rig_fc_worker *w = arg;
    for (;;) {
        int64_t c0;
        while (sem_wait(&w->go) != 0 && errno == EINTR) {
        }
        if (__atomic_load_n(&w->quit, __ATOMIC_ACQUIRE)) {
            break;
        }
        c0 = clock_thread_cpu_ns();
        while (!rig_fc_run(&w->job, 1L << 30) && w->job.running) {
        }
        __atomic_add_fetch(&w->cpu_ns, clock_thread_cpu_ns() - c0, __ATOMIC_RELAXED);
        w->jobs++;
        /* last: from here the loop may post the next job */
        __atomic_store_n(&w->epoch_done, w->epoch_posted, __ATOMIC_RELEASE);
    }
    return NULL;
}

int rig_fc_worker_start(rig_fc_worker *w, size_t stack_bytes)
{
    pthread_attr_t attr;
    int r;
    memset(w, 0, sizeof *w);
    w->model_id = UINT32_MAX;
    w->epoch_done = UINT32_MAX;
    if (sem_init(&w->go, 0, 0) != 0) {
        return -errno;
    }
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, stack_bytes ? stack_bytes : 256u * 1024u);
    r = pthread_create(&w->thread, &attr, worker_main, w);
    pthread_attr_destroy(&attr);
    if (r != 0) {
        sem_destroy(&w->go);
        return -r;
    }
    w->started = 1;
    return 0;
}

int rig_fc_worker_post(rig_fc_worker *w, uint32_t epoch, const gm_model *m, uint32_t model_id, const gm_data *snap,
                       const int from_ramp[GM_NM], int n_sub, int32_t base, int32_t end_sample,
                       const rig_fc_result *so_far)
{
    if (w->jobs_posted > 0 && __atomic_load_n(&w->epoch_done, __ATOMIC_ACQUIRE) != w->epoch_posted) {
        return -EBUSY; /* the previous job is still running */
    }
    /* the worker is idle: everything below is ours until sem_post */
    if (model_id != w->model_id) {
        memcpy(&w->model, m, sizeof w->model);
        w->model_id = model_id;
    }
    memcpy(w->from_ramp, from_ramp, sizeof w->from_ramp);
    rig_fc_begin(&w->job, &w->model, snap, w->from_ramp, n_sub, base, end_sample, so_far);
    w->epoch_posted = epoch;
    w->jobs_posted++;
    sem_post(&w->go); /* a release: the worker sees everything written above */
    return 0;
}

int rig_fc_worker_result(rig_fc_worker *w, uint32_t epoch, rig_fc_result *out)
{
    if (__atomic_load_n(&w->epoch_done, __ATOMIC_ACQUIRE) != epoch) {
        return 0;
    }
    *out = w->job.r;
    return 1;
}

void rig_fc_worker_stop(rig_fc_worker *w)
{
    if (!w->started) {
        return;
    }
    __atomic_store_n(&w->quit, 1, __ATOMIC_RELEASE);
    sem_post(&w->go);
    pthread_join(w->thread, NULL);
    sem_destroy(&w->go);
    w->started = 0;
}
