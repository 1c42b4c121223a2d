/*
 * rt.c — see rt.h.
 */
#include "rt.h"

#include <errno.h>
#include <pthread.h>
#include <sched.h>
#include <string.h>
#include <sys/mman.h>

void rig_rt_prefault_stack(unsigned stack_bytes)
{
    volatile unsigned char buf[256 * 1024];
    unsigned i;
    unsigned n = stack_bytes < sizeof buf ? stack_bytes : (unsigned)sizeof buf;
    for (i = 0; i < n; i += 4096) {
        buf[i] = 0;
    }
}

void rig_rt_setup(int lock, int fifo_priority, rig_rt_result *out)
{
    memset(out, 0, sizeof *out);
#if defined(__SANITIZE_ADDRESS__)
    /* AddressSanitizer maps terabytes of shadow memory: locking it all is
     * not possible (nor wanted in a test build) */
    if (lock) {
        lock = 0;
        out->lock_errno = ENOTSUP;
    }
#endif
    if (lock) {
        if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
            out->locked = 1;
        } else {
            out->lock_errno = errno;
        }
    }
    rig_rt_prefault_stack(256u * 1024u);
    if (fifo_priority > 0) {
        struct sched_param sp;
        int r;
        memset(&sp, 0, sizeof sp);
        sp.sched_priority = fifo_priority;
        r = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
        if (r == 0) {
            out->fifo = 1;
            out->fifo_priority = fifo_priority;
        } else {
            out->fifo_errno = r;
        }
    }
}
