/*
 * clock.c — the operating system's clocks (clock.h).
 */
#include "clock.h"

#include <errno.h>

static int64_t read_ns(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

static struct timespec to_timespec(int64_t t_ns)
{
    struct timespec ts;
    ts.tv_sec = (time_t)(t_ns / 1000000000);
    ts.tv_nsec = (long)(t_ns % 1000000000);
    return ts;
}

int64_t clock_mono_us(void)
{
    return read_ns(CLOCK_MONOTONIC) / 1000;
}

int64_t clock_mono_ns(void)
{
    return read_ns(CLOCK_MONOTONIC);
}

double clock_mono_s(void)
{
    return (double)read_ns(CLOCK_MONOTONIC) * 1e-9;
}

int64_t clock_real_us(void)
{
    return read_ns(CLOCK_REALTIME) / 1000;
}

int64_t clock_thread_cpu_ns(void)
{
    return read_ns(CLOCK_THREAD_CPUTIME_ID);
}

struct timespec clock_real_deadline(int64_t delta_ns)
{
    return to_timespec(read_ns(CLOCK_REALTIME) + delta_ns);
}

void clock_sleep_until_mono_ns(int64_t t_ns)
{
    struct timespec ts = to_timespec(t_ns);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
    }
}

void clock_sleep_us(int64_t delta_us)
{
    struct timespec ts;
    if (delta_us <= 0) {
        return;
    }
    ts = to_timespec(delta_us * 1000);
    nanosleep(&ts, NULL);
}
