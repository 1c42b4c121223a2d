/*
 * recorder.c — see recorder.h.
 */
#include "recorder.h"

#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "candump_log.h"

#define BATCH 256

typedef enum { ENT_FRAME = 0, ENT_DROPS, ENT_OVERFLOW } ent_kind;

typedef struct entry {
    ent_kind kind;
    uint32_t a;   /* DROPS: dropped; OVERFLOW: lost */
    uint32_t b;   /* DROPS: total;   OVERFLOW: total */
    hal_can_frame frame;
} entry;

struct hal_recorder {
    pthread_mutex_t mu;
    pthread_cond_t cv;
    pthread_cond_t space;    /* the writer took entries out (blocking mode waits on it) */
    int blocking;
    pthread_t thread;
    entry *q;
    int cap;
    int head;
    int count;
    int closing;
    uint32_t lost_total;
    FILE *fp;
    int owns_fp;
    char iface[CANDUMP_IFNAME_MAX];
    hal_recorder_stats st;
    entry batch[BATCH];      /* the writer's copy, written without the lock */
};

static void write_entry(hal_recorder *r, const entry *e, hal_recorder_stats *local)
{
    char line[CANDUMP_LINE_MAX + 32];
    int n;
    switch (e->kind) {
    case ENT_FRAME: n = candump_format_line(line, sizeof line, &e->frame, r->iface); break;
    case ENT_DROPS: n = candump_format_dropcount(line, sizeof line, e->a, e->b, r->iface); break;
    default: n = candump_format_overflow(line, sizeof line, e->a, e->b); break;
    }
    if (n < 0) {
        /* a frame the format cannot express (invalid length): say so in the log */
        n = snprintf(line, sizeof line, "RECORDER-ERROR: unformattable frame id 0x%lX len %u\n",
                     (unsigned long)e->frame.id, (unsigned)e->frame.len);
    }
    if (fwrite(line, 1, (size_t)n, r->fp) != (size_t)n) {
        local->write_errors++;
        if (local->first_errno == 0) {
            local->first_errno = errno != 0 ? errno : EIO;
        }
        return;
    }
    if (e->kind == ENT_FRAME) {
        local->frames_written++;
    } else {
        local->notes_written++;
    }
}

static void *writer(void *arg)
{
    hal_recorder *r = arg;
    entry *batch = r->batch; /* only the writer touches it */
    for (;;) {
        int n = 0;
        int done;
        int i;
        hal_recorder_stats local;
        pthread_mutex_lock(&r->mu);
        while (r->count == 0 && !r->closing) {
            pthread_cond_wait(&r->cv, &r->mu);
        }
        while (n < BATCH && r->count > 0) {
            batch[n++] = r->q[r->head];
            r->head = (r->head + 1) % r->cap;
            r->count--;
        }
        if (n > 0) {
            pthread_cond_broadcast(&r->space);
        }
        done = r->closing && r->count == 0;
        pthread_mutex_unlock(&r->mu);
        memset(&local, 0, sizeof local);
        for (i = 0; i < n; ++i) {
            write_entry(r, &batch[i], &local);
        }
        if (n < BATCH && fflush(r->fp) != 0) {
            local.write_errors++;
            if (local.first_errno == 0) {
                local.first_errno = errno;
            }
        }
        pthread_mutex_lock(&r->mu);
        r->st.frames_written += local.frames_written;
        r->st.notes_written += local.notes_written;
        r->st.write_errors += local.write_errors;
        if (r->st.first_errno == 0) {
            r->st.first_errno = local.first_errno;
        }
        pthread_mutex_unlock(&r->mu);
        if (done && n == 0) {
            return NULL;
        }
        if (done) {
            continue; /* write the rest, then exit on the next pass */
        }
    }
}

int hal_recorder_open(hal_recorder **out, const char *path, const char *iface, int capacity)
{
    hal_recorder *r;
    int e;
    *out = NULL;
    if (iface == NULL || iface[0] == '\0' || strlen(iface) >= CANDUMP_IFNAME_MAX) {
        return -EINVAL;
    }
    if (capacity == 0) {
        capacity = 16384;
    }
    if (capacity < 4) {
        return -EINVAL;
    }
    r = calloc(1, sizeof *r);
    if (r == NULL) {
        return -ENOMEM;
    }
    r->q = calloc((size_t)capacity, sizeof *r->q);
    if (r->q == NULL) {
        free(r);
        return -ENOMEM;
    }
    r->cap = capacity;
    strcpy(r->iface, iface);
    if (strcmp(path, "-") == 0) {
        r->fp = stdout;
    } else {
        r->fp = fopen(path, "w");
        if (r->fp == NULL) {
            e = errno;
            free(r->q);
            free(r);
            return -e;
        }
        r->owns_fp = 1;
    }
    pthread_mutex_init(&r->mu, NULL);
    pthread_cond_init(&r->cv, NULL);
    pthread_cond_init(&r->space, NULL);
    e = pthread_create(&r->thread, NULL, writer, r);
    if (e != 0) {
        if (r->owns_fp) {
            fclose(r->fp);
        }
        pthread_mutex_destroy(&r->mu);
        pthread_cond_destroy(&r->cv);
        pthread_cond_destroy(&r->space);
        free(r->q);
        free(r);
        return -e;
    }
    *out = r;
    return 0;
}

/* with r->mu held */
static entry *tail(hal_recorder *r)
{
    return &r->q[(r->head + r->count - 1) % r->cap];
}

static int push(hal_recorder *r, const entry *e)
{
    int was_empty;
    int rc = 0;
    pthread_mutex_lock(&r->mu);
    while (r->blocking && r->count >= r->cap - 1) {
        pthread_cond_signal(&r->cv);
        pthread_cond_wait(&r->space, &r->mu); /* offline: wait for the writer, lose nothing */
    }
    was_empty = r->count == 0;
    if (r->count < r->cap - 1) {
        r->q[(r->head + r->count) % r->cap] = *e;
        r->count++;
        if (e->kind == ENT_FRAME) {
            r->st.frames_queued++;
        }
        if (r->count > r->st.max_queued) {
            r->st.max_queued = r->count;
        }
    } else {
        /* full: the last slot carries the loss note, at the place of the loss */
        uint32_t lost = (e->kind == ENT_FRAME) ? 1u : 0u;
        r->lost_total += lost;
        r->st.frames_lost += lost;
        if (r->count > 0 && tail(r)->kind == ENT_OVERFLOW) {
            tail(r)->a += lost;
            tail(r)->b = r->lost_total;
        } else if (r->count < r->cap) {
            entry *t = &r->q[(r->head + r->count) % r->cap];
            memset(t, 0, sizeof *t);
            t->kind = ENT_OVERFLOW;
            t->a = lost;
            t->b = r->lost_total;
            r->count++;
        }
        rc = -ENOBUFS;
    }
    if (was_empty) {
        pthread_cond_signal(&r->cv);
    }
    pthread_mutex_unlock(&r->mu);
    return rc;
}

int hal_recorder_frame(hal_recorder *r, const hal_can_frame *f)
{
    entry e;
    e.kind = ENT_FRAME;
    e.a = 0;
    e.b = 0;
    e.frame = *f;
    return push(r, &e);
}

int hal_recorder_drops(hal_recorder *r, uint32_t dropped, uint32_t total)
{
    entry e;
    memset(&e, 0, sizeof e);
    e.kind = ENT_DROPS;
    e.a = dropped;
    e.b = total;
    return push(r, &e);
}

void hal_recorder_set_blocking(hal_recorder *r, int on)
{
    pthread_mutex_lock(&r->mu);
    r->blocking = on;
    pthread_mutex_unlock(&r->mu);
}

void hal_recorder_stats_get(hal_recorder *r, hal_recorder_stats *out)
{
    pthread_mutex_lock(&r->mu);
    *out = r->st;
    pthread_mutex_unlock(&r->mu);
}

int hal_recorder_close(hal_recorder *r, hal_recorder_stats *out)
{
    int rc;
    if (r == NULL) {
        return 0;
    }
    pthread_mutex_lock(&r->mu);
    r->closing = 1;
    pthread_cond_signal(&r->cv);
    pthread_mutex_unlock(&r->mu);
    pthread_join(r->thread, NULL);
    /* closing (or, for stdout, flushing) is the last write: its error counts too */
    if (r->owns_fp) {
        rc = fclose(r->fp);
    } else {
        rc = fflush(r->fp); /* stdout: not ours to close */
    }
    if (rc != 0) {
        r->st.write_errors++;
        if (r->st.first_errno == 0) {
            r->st.first_errno = errno;
        }
    }
    rc = r->st.first_errno != 0 ? -r->st.first_errno : (r->st.write_errors ? -EIO : 0);
    if (out != NULL) {
        *out = r->st;
    }
    pthread_mutex_destroy(&r->mu);
    pthread_cond_destroy(&r->cv);
    pthread_cond_destroy(&r->space);
    free(r->q);
    free(r);
    return rc;
}
