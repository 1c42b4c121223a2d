/*
 * jobs.c — a shared counter hands out job indices to the threads.
 */
#include "jobs.h"

#include <pthread.h>

#include "opt.h"

typedef struct jobs_state {
    pthread_mutex_t lock;
    int next;
    int n;
    jobs_fn fn;
    void *ctx;
} jobs_state;

static void *worker(void *arg)
{
    jobs_state *s = arg;
    for (;;) {
        int j;
        pthread_mutex_lock(&s->lock);
        j = s->next < s->n ? s->next++ : -1;
        pthread_mutex_unlock(&s->lock);
        if (j < 0) {
            return NULL;
        }
        s->fn(s->ctx, j);
    }
}

int jobs_run(int n, int threads, jobs_fn fn, void *ctx)
{
    enum { MAX_THREADS = 64 };
    pthread_t tid[MAX_THREADS];
    jobs_state s;
    int started = 0;
    int i;
    int rc = 0;
    if (threads <= 0) {
        threads = opt_default_threads();
    }
    if (threads > MAX_THREADS) {
        threads = MAX_THREADS;
    }
    if (threads > n) {
        threads = n;
    }
    pthread_mutex_init(&s.lock, NULL);
    s.next = 0;
    s.n = n;
    s.fn = fn;
    s.ctx = ctx;
    /* the calling thread is one of the workers */
    for (i = 1; i < threads; ++i) {
        if (pthread_create(&tid[started], NULL, worker, &s) == 0) {
            started++;
        }
    }
    if (threads > 1 && started == 0) {
        rc = -1;
    }
    worker(&s);
    for (i = 0; i < started; ++i) {
        pthread_join(tid[i], NULL);
    }
    pthread_mutex_destroy(&s.lock);
    return rc;
}
