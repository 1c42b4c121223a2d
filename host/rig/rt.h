/*
 * rt.h — real-time set-up of the loop thread: memory locked (no page
 * faults once running), the stack pre-faulted, optionally SCHED_FIFO.
 * Each step says what it did; a step that fails is reported, not fatal,
 * unless the profile requires it (lock_memory = required).
 */
#ifndef LM_RIG_RT_H
#define LM_RIG_RT_H

typedef struct rig_rt_result {
    int locked;          /* mlockall succeeded */
    int lock_errno;
    int fifo;            /* SCHED_FIFO in effect */
    int fifo_errno;
    int fifo_priority;
} rig_rt_result;

/* lock: 0 no, 1 yes. fifo_priority 0 = leave the scheduling alone. */
void rig_rt_setup(int lock, int fifo_priority, rig_rt_result *out);
/* Touch stack_bytes of stack so that its pages exist (and are locked). */
void rig_rt_prefault_stack(unsigned stack_bytes);

#endif
