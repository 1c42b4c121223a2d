/*
 * evlog.c — see evlog.h.
 */
#include "evlog.h"
#include "hal/clock.h"

#include <errno.h>
#include <stdarg.h>
#include <string.h>
#include <time.h>

static void write_error(rig_evlog *l)
{
    l->write_errors++;
    if (l->first_errno == 0) {
        l->first_errno = errno != 0 ? errno : EIO;
    }
}

static void write_out(rig_evlog *l, const char *s)
{
    if (fputs(s, l->out) < 0 || fputc('\n', l->out) == EOF) {
        write_error(l);
    }
    l->written++;
}

static void drain(rig_evlog *l)
{
    uint32_t head = __atomic_load_n(&l->head, __ATOMIC_ACQUIRE);
    uint32_t tail = l->tail;
    uint64_t lost;
    while (tail != head) {
        write_out(l, l->lines[tail % EVLOG_SLOTS]);
        tail++;
    }
    __atomic_store_n(&l->tail, tail, __ATOMIC_RELEASE);
    lost = __atomic_load_n(&l->lost, __ATOMIC_ACQUIRE);
    if (lost != l->lost_reported) {
        char buf[96];
        snprintf(buf, sizeof buf, "EVENT-LOG: lost %llu lines (ring full; total %llu)",
                 (unsigned long long)(lost - l->lost_reported), (unsigned long long)lost);
        write_out(l, buf);
        l->lost_reported = lost;
    }
    if (fflush(l->out) != 0) {
        write_error(l);
    }
}

static void *writer(void *arg)
{
    rig_evlog *l = arg;
    for (;;) {
        /* sem_timedwait takes a CLOCK_REALTIME deadline */
        struct timespec ts = clock_real_deadline(20 * 1000000L);
        int quit;
        (void)sem_timedwait(&l->wake, &ts);
        quit = __atomic_load_n(&l->quit, __ATOMIC_ACQUIRE);
        drain(l);
        if (quit) {
            break;
        }
    }
    return NULL;
}

int rig_evlog_open(rig_evlog *l, const char *path, int threaded)
{
    memset(l, 0, sizeof *l);
    l->t0_us = clock_mono_us();
    if (path == NULL || strcmp(path, "-") == 0) {
        l->out = stderr;
    } else {
        l->out = fopen(path, "w");
        if (l->out == NULL) {
            return -errno;
        }
        l->owns_out = 1;
    }
    l->threaded = threaded;
    if (threaded) {
        pthread_attr_t attr;
        int r;
        if (sem_init(&l->wake, 0, 0) != 0) {
            return -errno;
        }
        pthread_attr_init(&attr);
        pthread_attr_setstacksize(&attr, 256u * 1024u);
        r = pthread_create(&l->thread, &attr, writer, l);
        pthread_attr_destroy(&attr);
        if (r != 0) {
            sem_destroy(&l->wake);
            l->threaded = 0;
            return -r;
        }
        l->started = 1;
    }
    return 0;
}

void rig_evlog_line(rig_evlog *l, const char *text)
{
    uint32_t head;
    if (!l->threaded) {
        write_out(l, text);
        return;
    }
    head = l->head;
    if (head - __atomic_load_n(&l->tail, __ATOMIC_ACQUIRE) >= EVLOG_SLOTS) {
        __atomic_add_fetch(&l->lost, 1, __ATOMIC_RELEASE);
        return;
    }
    snprintf(l->lines[head % EVLOG_SLOTS], EVLOG_LINE, "%s", text);
    __atomic_store_n(&l->head, head + 1, __ATOMIC_RELEASE);
}

void rig_evlog_printf(rig_evlog *l, const char *fmt, ...)
{
    char buf[EVLOG_LINE];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    rig_evlog_line(l, buf);
}

int rig_evlog_close(rig_evlog *l)
{
    int err;
    if (l->started) {
        __atomic_store_n(&l->quit, 1, __ATOMIC_RELEASE);
        sem_post(&l->wake);
        pthread_join(l->thread, NULL);
        sem_destroy(&l->wake);
        l->started = 0;
    } else if (l->out != NULL && fflush(l->out) != 0) {
        /* buffered lines fail here, not at fputs: a full disk must not pass for a log written */
        write_error(l);
    }
    if (l->owns_out && l->out != NULL && fclose(l->out) != 0) {
        write_error(l);
    }
    err = l->write_errors;
    l->out = NULL;
    return err ? -1 : 0;
}
