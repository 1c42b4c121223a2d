/*
 * run.c — see run.h.
 */
#include "run.h"

#include "fmt.h"

#define LM_MAX_SCENARIOS 64u /* bound on the registry walk */

__attribute__((noinline)) void lm_step_begin(void)
{
    __asm__ volatile("" ::: "memory");
}

__attribute__((noinline)) void lm_step_end(void)
{
    __asm__ volatile("" ::: "memory");
}

/* One step between the markers; a separate, never-inlined function so that
 * callgrind can collect exactly the steps (--toggle-collect='lm_run_step*'). */
__attribute__((noinline)) void lm_run_step(const lm_scenario *s)
{
    lm_step_begin();
    s->step();
    lm_step_end();
}

void lm_run(const lm_scenario *s, lm_run_result *r)
{
    uint64_t h = LM_FNV64_OFFSET;
    uint32_t k;
    if (s->model != 0) {
        h = lm_hash_fields(h, s->model, s->model_fields, s->n_model_fields);
    }
    s->init();
    h = lm_hash_fields(h, s->state, s->state_fields, s->n_state_fields);
    for (k = 0u; k < s->steps; ++k) {
        lm_run_step(s);
        h = lm_hash_fields(h, s->state, s->state_fields, s->n_state_fields);
    }
    r->hash = h;
    r->steps = k;
    r->num_flags = (s->status != 0) ? s->status->flags : 0u;
    r->num_events = (s->status != 0) ? s->status->events : 0u;
    r->has_final = (s->final_hash != 0);
    r->final_hash = r->has_final ? s->final_hash() : 0u;
}

int lm_format_result(char *buf, uint32_t size, const lm_scenario *s, const lm_run_result *r)
{
    lm_fmt f;
    lm_fmt_init(&f, buf, size);
    lm_fmt_str(&f, "scenario ");
    lm_fmt_str(&f, s->name);
    lm_fmt_str(&f, " steps ");
    lm_fmt_u64(&f, r->steps);
    lm_fmt_str(&f, " hash ");
    lm_fmt_hex(&f, r->hash, 16u);
    lm_fmt_str(&f, " flags ");
    lm_fmt_hex(&f, r->num_flags, 8u);
    lm_fmt_str(&f, " events ");
    lm_fmt_u64(&f, r->num_events);
    if (r->has_final) {
        lm_fmt_str(&f, " final ");
        lm_fmt_hex(&f, r->final_hash, 16u);
    }
    lm_fmt_char(&f, '\n');
    return f.truncated ? 0 : 1;
}

static int lm_str_eq(const char *a, const char *b)
{
    uint32_t i;
    for (i = 0u; i < 256u; ++i) {
        if (a[i] != b[i]) {
            return 0;
        }
        if (a[i] == '\0') {
            return 1;
        }
    }
    return 0;
}

const lm_scenario *lm_find_scenario(const char *name)
{
    uint32_t i;
    for (i = 0u; (i < LM_MAX_SCENARIOS) && (lm_scenarios[i] != 0); ++i) {
        if (lm_str_eq(lm_scenarios[i]->name, name)) {
            return lm_scenarios[i];
        }
    }
    return 0;
}
