/*
 * scn_fx_exact.c — fx_div and fx_sqrt against their bit-serial references
 * on the CPU itself: each step draws 64 operand pairs (log-uniform
 * magnitudes, random signs, one in eight an edge value) and checks that
 * fx_div and fx_div_portable equal fx_div_ref, and fx_sqrt equals
 * fx_sqrt_ref — value, flags and event count.
 *
 * On a Cortex-M, fx_div and fx_div_portable are both the reciprocal path;
 * on the x86-64 host runner fx_div is one divq and fx_div_portable the
 * reciprocal path (the -DFX_PORTABLE_128 host variants use it for both).
 *
 * What the result line shows:
 *   hash   the fast results (and their flags) folded into `acc` every step,
 *          so equal hashes on host and target mean equal results on all
 *          64000 pairs (host gcc-O2: divq; target: the reciprocal path)
 *   flags/events  the fast operations' status over the run
 *   final  NOT a state hash here: the number of mismatches against the
 *          references, (div << 32) | sqrt; tests/sh/target.sh requires 0
 */
#include "core/fx.h"
#include "fields.h"
#include "scenario.h"

#define FX_EXACT_PAIRS 64 /* operand pairs per step */

typedef struct fx_exact_data {
    fx_status num;          /* status of the fast operations */
    int32_t step;
    uint32_t bad_div;       /* mismatches against fx_div_ref */
    uint32_t bad_sqrt;      /* mismatches against fx_sqrt_ref */
    int64_t rng;            /* xorshift64 state */
    int64_t acc;            /* fold of every fast result and its flags */
    fx_t a;                 /* the step's last operands and results */
    fx_t b;
    fx_t quot;
    fx_t root;
} fx_exact_data;

static const lm_field fx_exact_fields[] = {
    LM_FIELD(fx_exact_data, num.flags, LM_F_U32),
    LM_FIELD(fx_exact_data, num.events, LM_F_U32),
    LM_FIELD(fx_exact_data, step, LM_F_I32),
    LM_FIELD(fx_exact_data, bad_div, LM_F_U32),
    LM_FIELD(fx_exact_data, bad_sqrt, LM_F_U32),
    LM_FIELD(fx_exact_data, rng, LM_F_REAL),
    LM_FIELD(fx_exact_data, acc, LM_F_REAL),
    LM_FIELD(fx_exact_data, a, LM_F_REAL),
    LM_FIELD(fx_exact_data, b, LM_F_REAL),
    LM_FIELD(fx_exact_data, quot, LM_F_REAL),
    LM_FIELD(fx_exact_data, root, LM_F_REAL),
};

static fx_exact_data fx_exact;

static const fx_t fx_exact_edges[16] = {
    0, 1, -1, FX_ONE, -FX_ONE, FX_MAX, FX_MIN_SAT, INT64_MIN,
    (fx_t)1 << 62, ((fx_t)1 << 62) - 1, (fx_t)1 << 32, ((fx_t)1 << 31) - 1,
    (fx_t)0xFFFFFFFF, FX_MAX - 1, 2, -((fx_t)1 << 40),
};

static uint64_t fx_exact_rand(void)
{
    uint64_t x = (uint64_t)fx_exact.rng;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    fx_exact.rng = (int64_t)x;
    return x;
}

/* bit length uniform in 0..63 (so every exponent is as likely), random sign;
 * one draw in eight is an edge value */
static fx_t fx_exact_operand(void)
{
    uint64_t r = fx_exact_rand();
    uint32_t bits = (uint32_t)(r >> 58); /* 0..63 */
    uint64_t mag;
    if ((r & 0x70u) == 0u) {
        return fx_exact_edges[(r >> 8) & 15u];
    }
    mag = (bits == 0u) ? 0u : (fx_exact_rand() >> (64u - bits));
    return ((r & 1u) != 0u) ? -(fx_t)mag : (fx_t)mag;
}

/* mix a value into the accumulator (multiply-xorshift; not a cryptographic hash) */
static void fx_exact_fold(uint64_t v)
{
    uint64_t h = (uint64_t)fx_exact.acc ^ v;
    h *= 0x9E3779B97F4A7C15u;
    h ^= h >> 29;
    fx_exact.acc = (int64_t)h;
}

static int fx_exact_same(fx_t r1, const fx_status *s1, fx_t r2, const fx_status *s2)
{
    return (r1 == r2) && (s1->flags == s2->flags) && (s1->events == s2->events);
}

static void fx_exact_init(void)
{
    fx_status_reset(&fx_exact.num);
    fx_exact.step = 0;
    fx_exact.bad_div = 0u;
    fx_exact.bad_sqrt = 0u;
    fx_exact.rng = (int64_t)0x9E3779B97F4A7C15u;
    fx_exact.acc = 0;
    fx_exact.a = 0;
    fx_exact.b = 0;
    fx_exact.quot = 0;
    fx_exact.root = 0;
}

static void fx_exact_step(void)
{
    int i;
    for (i = 0; i < FX_EXACT_PAIRS; ++i) {
        fx_t a = fx_exact_operand();
        fx_t b = fx_exact_operand();
        fx_status s_fast;
        fx_status s_port;
        fx_status s_ref;
        fx_t q_fast;
        fx_t q_port;
        fx_t q_ref;
        fx_t r_fast;
        fx_t r_ref;
        fx_status_reset(&s_fast);
        fx_status_reset(&s_port);
        fx_status_reset(&s_ref);
        q_fast = fx_div(&s_fast, a, b);
        q_port = fx_div_portable(&s_port, a, b);
        q_ref = fx_div_ref(&s_ref, a, b);
        if (!fx_exact_same(q_fast, &s_fast, q_ref, &s_ref) || !fx_exact_same(q_port, &s_port, q_ref, &s_ref)) {
            fx_exact.bad_div++;
        }
        fx_exact_fold((uint64_t)q_fast);
        fx_exact_fold((uint64_t)q_port ^ ((uint64_t)s_fast.flags << 32) ^ s_port.flags);
        fx_status_reset(&s_fast);
        fx_status_reset(&s_ref);
        r_fast = fx_sqrt(&s_fast, a);
        r_ref = fx_sqrt_ref(&s_ref, a);
        if (!fx_exact_same(r_fast, &s_fast, r_ref, &s_ref)) {
            fx_exact.bad_sqrt++;
        }
        fx_exact_fold((uint64_t)r_fast ^ ((uint64_t)s_fast.flags << 48));
        /* the run's status: the fast division and root on the same operands */
        (void)fx_div(&fx_exact.num, a, b);
        (void)fx_sqrt(&fx_exact.num, a);
        fx_exact.a = a;
        fx_exact.b = b;
        fx_exact.quot = q_fast;
        fx_exact.root = r_fast;
    }
    fx_exact.step++;
}

static uint64_t fx_exact_mismatches(void)
{
    return ((uint64_t)fx_exact.bad_div << 32) | fx_exact.bad_sqrt;
}

const lm_scenario LM_SCENARIO(fx_exact) = {
    "fx_exact", 1000u, fx_exact_init, fx_exact_step,
    &fx_exact, (uint32_t)sizeof fx_exact, fx_exact_fields, LM_N_FIELDS(fx_exact_fields),
    0, 0u, 0, 0u,
    &fx_exact.num, fx_exact_mismatches,
};
