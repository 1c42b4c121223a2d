/*
 * target.h — what the target start-up (startup.c) offers main.c.
 */
#ifndef LM_TARGET_H
#define LM_TARGET_H

#include <stdint.h>

/* exit codes of a target program (qemu's exit status) */
#define LM_EXIT_OK 0u
#define LM_EXIT_USAGE 1u     /* unknown scenario name on the command line */
#define LM_EXIT_OUTPUT 2u    /* a result line did not fit its buffer */
#define LM_EXIT_FAULT 3u     /* a CPU fault or unexpected exception */
#define LM_EXIT_STARTUP 4u   /* .data not copied or .bss not zeroed */

/* bytes of the fixed stack section, and the most of it ever used (stack
 * painted at reset, scanned for the first overwritten word) */
uint32_t lm_stack_size(void);
uint32_t lm_stack_used(void);

#endif
