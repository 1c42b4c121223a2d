/*
 * clock.h — the one place that reads the operating system's clocks. Every
 * layer above the core that needs a time (the HAL's receive stamps and
 * pacing, the rig's event log and loop, the optimisers' progress and the
 * benchmarks) calls these; nothing else calls clock_gettime().
 *
 * Which clock for what:
 *   monotonic  intervals, timeouts and pacing: never steps (NTP, the
 *              operator setting the date), so a landing is never cut by a
 *              clock change;
 *   realtime   the wall-clock stamp of a frame written to a candump log,
 *              which readers of the log expect to be seconds since 1970;
 *   thread CPU what the calling thread itself has used, for load figures.
 * Microseconds and nanoseconds in int64_t hold ±292 000 years / ±292 years.
 */
#ifndef LM_HAL_CLOCK_H
#define LM_HAL_CLOCK_H

#include <stdint.h>
#include <time.h>

int64_t clock_mono_us(void);       /* CLOCK_MONOTONIC, µs */
int64_t clock_mono_ns(void);       /* CLOCK_MONOTONIC, ns */
double clock_mono_s(void);         /* CLOCK_MONOTONIC, s (for elapsed-time reports) */
int64_t clock_real_us(void);       /* CLOCK_REALTIME, µs since 1970 */
int64_t clock_thread_cpu_ns(void); /* CLOCK_THREAD_CPUTIME_ID, ns */

/* The CLOCK_REALTIME time delta_ns from now, as a timespec: the deadline
 * that pthread_cond_timedwait() takes. */
struct timespec clock_real_deadline(int64_t delta_ns);

/* Sleep until CLOCK_MONOTONIC reaches t_ns (absolute), resuming after
 * signals; returns at once if that time has passed. */
void clock_sleep_until_mono_ns(int64_t t_ns);

/* Sleep for delta_us (relative, CLOCK_MONOTONIC); a signal ends it early,
 * so a caller waiting for a deadline checks the time again. */
void clock_sleep_us(int64_t delta_us);

#endif
