/*
 * par.c — a small parallel map for the diagnosis: grid screens, noise
 * floors and self-test cases run on a few threads (the machine's cores).
 */
#include <pthread.h>
#include <stdlib.h>

#include "diag.h"
#include "host/opt/opt.h"

typedef struct par_job {
    diag_task_fn fn;
    void *ctx;
    int n;
    int next;
    pthread_mutex_t lock;
} par_job;

static void *worker(void *arg)
{
    par_job *j = arg;
    for (;;) {
        int i;
        pthread_mutex_lock(&j->lock);
        i = j->next++;
        pthread_mutex_unlock(&j->lock);
        if (i >= j->n) {
            return NULL;
        }
        j->fn(j->ctx, i);
    }
}

void diag_parallel(diag_task_fn fn, void *ctx, int n, int threads)
{
    par_job j;
    pthread_t tid[16];
    int started = 0;
    int i;
    if (threads <= 0) {
        threads = opt_default_threads();
    }
    if (threads > 16) {
        threads = 16;
    }
    if (threads > n) {
        threads = n;
    }
    j.fn = fn;
    j.ctx = ctx;
    j.n = n;
    j.next = 0;
    pthread_mutex_init(&j.lock, NULL);
    for (i = 1; i < threads; ++i) {
        if (pthread_create(&tid[started], NULL, worker, &j) == 0) {
            started++;
        }
    }
    worker(&j); /* this thread works too */
    for (i = 0; i < started; ++i) {
        pthread_join(tid[i], NULL);
    }
    pthread_mutex_destroy(&j.lock);
}
