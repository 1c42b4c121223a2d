/*
 * pool.c — the evaluation thread pool (see pool.h).
 *
 * Workers sleep on a condition variable until a batch is posted, then take
 * point indices one at a time under the mutex. A batch generation counter
 * tells a worker that wakes up whether there is new work; the poster
 * waits until every point is done before returning, so a batch never
 * outlives the arrays it points to.
 */
#include "pool.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <unistd.h>

struct opt_pool {
    int threads;
    int n_workers;
    pthread_t *workers;
    pthread_mutex_t lock;
    pthread_cond_t work_posted;
    pthread_cond_t work_done;
    unsigned long generation; /* incremented for every batch */
    int quit;
    /* the current batch */
    opt_objective f;
    void *ctx;
    const double *xs;
    double *fx;
    int n;
    int m;
    int next;      /* next point to hand out */
    int finished;  /* points evaluated */
};

int opt_default_threads(void)
{
    long k = sysconf(_SC_NPROCESSORS_ONLN);
    if (k < 1) {
        return 1;
    }
    return (k > 256) ? 256 : (int)k;
}

static double eval_one(opt_objective f, void *ctx, const double *x)
{
    double v = f(x, ctx);
    return isnan(v) ? HUGE_VAL : v;
}

/* Take and evaluate points of the current batch until none is left.
 * Called with the lock held; returns with it held. */
static void drain(opt_pool *p)
{
    while (p->next < p->m) {
        int j = p->next++;
        opt_objective f = p->f;
        void *ctx = p->ctx;
        const double *x = p->xs + (size_t)j * (size_t)p->n;
        double v;
        pthread_mutex_unlock(&p->lock);
        v = eval_one(f, ctx, x);
        pthread_mutex_lock(&p->lock);
        p->fx[j] = v;
        p->finished++;
        if (p->finished == p->m) {
            pthread_cond_signal(&p->work_done);
        }
    }
}

static void *worker_main(void *arg)
{
    opt_pool *p = arg;
    unsigned long seen = 0;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (!p->quit && p->generation == seen) {
            pthread_cond_wait(&p->work_posted, &p->lock);
        }
        if (p->quit) {
            break;
        }
        seen = p->generation;
        drain(p);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

opt_pool *opt_pool_create(int threads)
{
    opt_pool *p = calloc(1, sizeof *p);
    int i;
    if (p == NULL) {
        return NULL;
    }
    p->threads = (threads > 0) ? threads : opt_default_threads();
    if (p->threads == 1) {
        return p;
    }
    p->workers = calloc((size_t)(p->threads - 1), sizeof *p->workers);
    if (p->workers == NULL) {
        free(p);
        return NULL;
    }
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->work_posted, NULL);
    pthread_cond_init(&p->work_done, NULL);
    for (i = 0; i < p->threads - 1; ++i) {
        if (pthread_create(&p->workers[i], NULL, worker_main, p) != 0) {
            break;
        }
        p->n_workers++;
    }
    if (p->n_workers != p->threads - 1) {
        opt_pool_destroy(p);
        return NULL;
    }
    return p;
}

void opt_pool_destroy(opt_pool *p)
{
    int i;
    if (p == NULL) {
        return;
    }
    if (p->workers != NULL) {
        pthread_mutex_lock(&p->lock);
        p->quit = 1;
        pthread_cond_broadcast(&p->work_posted);
        pthread_mutex_unlock(&p->lock);
        for (i = 0; i < p->n_workers; ++i) {
            pthread_join(p->workers[i], NULL);
        }
        pthread_cond_destroy(&p->work_done);
        pthread_cond_destroy(&p->work_posted);
        pthread_mutex_destroy(&p->lock);
        free(p->workers);
    }
    free(p);
}

int opt_pool_threads(const opt_pool *p)
{
    return p->threads;
}

void opt_pool_eval(opt_pool *p, opt_objective f, void *ctx, const double *xs, int n, int m, double *fx)
{
    int j;
    if (m <= 0) {
        return;
    }
    if (p->threads == 1 || m == 1) {
        /* nothing to share: no locking, no wake-ups */
        for (j = 0; j < m; ++j) {
            fx[j] = eval_one(f, ctx, xs + (size_t)j * (size_t)n);
        }
        return;
    }
    pthread_mutex_lock(&p->lock);
    p->f = f;
    p->ctx = ctx;
    p->xs = xs;
    p->fx = fx;
    p->n = n;
    p->m = m;
    p->next = 0;
    p->finished = 0;
    p->generation++;
    pthread_cond_broadcast(&p->work_posted);
    drain(p);
    while (p->finished < p->m) {
        pthread_cond_wait(&p->work_done, &p->lock);
    }
    pthread_mutex_unlock(&p->lock);
}
