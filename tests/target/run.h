/*
 * run.h — run a scenario and hash it (shared by the target program and the
 * host runner, so both print the very same line).
 *
 * Hash protocol (tests/target/README.md): h = FNV-1a 64 offset basis; fold the
 * model's fields (if any) once; init; fold the state's fields; then for each
 * of `steps` steps: step, fold the state's fields. Fields are folded in
 * table order, each value as its little-endian bytes (fields.h).
 */
#ifndef LM_RUN_H
#define LM_RUN_H

#include <stdint.h>

#include "scenario.h"

typedef struct lm_run_result {
    uint64_t hash;
    uint32_t steps;
    uint32_t num_flags;
    uint32_t num_events;
    int has_final;             /* the scenario has a final_hash */
    uint64_t final_hash;
} lm_run_result;

void lm_run(const lm_scenario *s, lm_run_result *r);

/* The result line, identical on host and target:
 * "scenario NAME steps N hash 0x%016x flags 0x%08x events N[ final 0x%016x]\n" */
/* Returns 1, or 0 if the line was truncated to fit size. */
int lm_format_result(char *buf, uint32_t size, const lm_scenario *s, const lm_run_result *r);

/* Find a scenario by name; NULL if none. */
const lm_scenario *lm_find_scenario(const char *name);

/* Per-step markers around each scenario step: empty, never inlined, called
 * once before and once after every step. The instruction-count plugin
 * (tools/qemu-plugin/insn_count.c) counts the instructions executed between
 * them; callgrind can toggle on them too. */
void lm_step_begin(void);
void lm_step_end(void);
/* lm_step_begin(); s->step(); lm_step_end(); — never inlined */
void lm_run_step(const lm_scenario *s);

#endif
