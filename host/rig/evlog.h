/*
 * evlog.h — the rig's event log: text lines (faults with their location,
 * landings, commands, the final summary) written by a thread of its own,
 * so the sample loop never waits on a disk or a terminal.
 *
 * The loop formats a line into a fixed ring slot (no allocation) and moves
 * on; the writer thread wakes every 20 ms (or when posted) and writes what
 * is there. A full ring loses the line, counts it, and the log says
 * "EVENT-LOG: lost N lines" at that place. Single producer (the loop
 * thread) — other threads must not log.
 */
#ifndef LM_RIG_EVLOG_H
#define LM_RIG_EVLOG_H

#include <pthread.h>
#include <semaphore.h>
#include <stdint.h>
#include <stdio.h>

#define EVLOG_SLOTS 1024
#define EVLOG_LINE 320

typedef struct rig_evlog {
    FILE *out;
    int owns_out;
    int threaded;             /* 0: written at once (offline tools) */
    char lines[EVLOG_SLOTS][EVLOG_LINE];
    uint32_t head;            /* atomic: next slot the loop writes */
    uint32_t tail;            /* atomic: next slot the writer reads */
    uint64_t written;
    uint64_t lost;            /* atomic */
    uint64_t lost_reported;
    int write_errors;
    int first_errno;          /* of the first failed write, 0 none */
    int quit;
    sem_t wake;
    pthread_t thread;
    int started;
    int64_t t0_us;            /* monotonic start: lines carry seconds since it */
} rig_evlog;

/* path NULL or "-" = stderr. threaded 0 writes synchronously. Returns 0 or -errno. */
int rig_evlog_open(rig_evlog *l, const char *path, int threaded);
void rig_evlog_line(rig_evlog *l, const char *text);
void rig_evlog_printf(rig_evlog *l, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Drain, stop the writer, close. Returns 0 or -1 on a write error. */
int rig_evlog_close(rig_evlog *l);

#endif
