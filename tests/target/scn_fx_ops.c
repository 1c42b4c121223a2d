/*
 * scn_fx_ops.c — the Q32.32 operations themselves on pseudo-random operands
 * of every magnitude (including ones that saturate): each step draws a and b
 * and computes add, sub, mul, div, sqrt, sin and cos. Checks that
 * core/fx.c gives bit-identical results on the host (native __int128 and
 * portable paths) and on Cortex-M, including the saturation and domain
 * paths, and — under `make bench-insn` — shows how much an operation's cost
 * depends on its operands.
 *
 * Also the smallest example of a scenario written as one file: its own
 * state struct, field table and init/step.
 */
#include "core/fx.h"
#include "fields.h"
#include "scenario.h"

typedef struct fx_ops_data {
    fx_status num;
    int32_t step;
    int64_t rng;   /* xorshift64 state, kept as int64_t for the field table */
    fx_t a;
    fx_t b;
    fx_t sum;
    fx_t diff;
    fx_t prod;
    fx_t quot;
    fx_t root;     /* sqrt(a) (a < 0: domain flag, 0) */
    fx_t sin_a;
    fx_t cos_a;
} fx_ops_data;

static const lm_field fx_ops_fields[] = {
    LM_FIELD(fx_ops_data, num.flags, LM_F_U32),
    LM_FIELD(fx_ops_data, num.events, LM_F_U32),
    LM_FIELD(fx_ops_data, step, LM_F_I32),
    LM_FIELD(fx_ops_data, rng, LM_F_REAL),
    LM_FIELD(fx_ops_data, a, LM_F_REAL),
    LM_FIELD(fx_ops_data, b, LM_F_REAL),
    LM_FIELD(fx_ops_data, sum, LM_F_REAL),
    LM_FIELD(fx_ops_data, diff, LM_F_REAL),
    LM_FIELD(fx_ops_data, prod, LM_F_REAL),
    LM_FIELD(fx_ops_data, quot, LM_F_REAL),
    LM_FIELD(fx_ops_data, root, LM_F_REAL),
    LM_FIELD(fx_ops_data, sin_a, LM_F_REAL),
    LM_FIELD(fx_ops_data, cos_a, LM_F_REAL),
};

static fx_ops_data fx_ops;

static uint64_t next_rand(void)
{
    uint64_t x = (uint64_t)fx_ops.rng;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    fx_ops.rng = (int64_t)x;
    return x;
}

/* a signed value with a random number of significant bits (1..63) */
static fx_t random_operand(void)
{
    uint64_t r = next_rand();
    uint32_t bits = 1u + (uint32_t)((r >> 58) % 63u);
    uint64_t mag = (next_rand() >> 1) >> (63u - bits);
    return ((r & 1u) != 0u) ? -(fx_t)mag : (fx_t)mag;
}

static void fx_ops_init(void)
{
    fx_status_reset(&fx_ops.num);
    fx_ops.step = 0;
    fx_ops.rng = (int64_t)0x2545F4914F6CDD1Du;
    fx_ops.a = 0;
    fx_ops.b = 0;
    fx_ops.sum = 0;
    fx_ops.diff = 0;
    fx_ops.prod = 0;
    fx_ops.quot = 0;
    fx_ops.root = 0;
    fx_ops.sin_a = 0;
    fx_ops.cos_a = 0;
}

static void fx_ops_step(void)
{
    fx_status *st = &fx_ops.num;
    fx_ops.a = random_operand();
    fx_ops.b = random_operand();
    fx_ops.sum = fx_add(st, fx_ops.a, fx_ops.b);
    fx_ops.diff = fx_sub(st, fx_ops.a, fx_ops.b);
    fx_ops.prod = fx_mul(st, fx_ops.a, fx_ops.b);
    fx_ops.quot = fx_div(st, fx_ops.a, fx_ops.b);
    fx_ops.root = fx_sqrt(st, fx_ops.a);
    fx_sincos(st, fx_ops.a, &fx_ops.sin_a, &fx_ops.cos_a);
    fx_ops.step++;
}

const lm_scenario LM_SCENARIO(fx_ops) = {
    "fx_ops", 2000u, fx_ops_init, fx_ops_step,
    &fx_ops, (uint32_t)sizeof fx_ops, fx_ops_fields, LM_N_FIELDS(fx_ops_fields),
    0, 0u, 0, 0u,
    &fx_ops.num, 0,
};
