/*
 * fuzz_rig_engine.c — libFuzzer target: the live rig's engine
 * (host/rig/engine.c) behind the HAL's receive pipeline, on the
 * handspring-emg profile (forecasts every 15 samples, 30-sample landings,
 * at most 3 landing records an input: a landing is ~100 model steps under
 * the sanitizers, and the inputs must stay many per second). Every input starts with 320 quiet samples (the
 * plate zeroes), then 6-byte records:
 *   kind 0-3  one sample: Fz = a*64 + b counts (0.5 N), EMG from c; seq
 *             advances by d & 3 (0: repeated), d & 0x80 restarts it at e;
 *             the time steps by e (s < 0xF0: s x 100 us; as fuzz_decode else)
 *   kind 4    TD_BODY, TD_ANGLES, TD_RATES from a..e (the first 4 only: each builds a
 *             model and its onset)
 *   kind 5    RIG_CMD a % 6, argument b % 10
 *   kind 6-7  a landing (the first 3 only): a % 80 samples of 4000 N
 * Invariants: PRED_GRF only in the landing state, one per sample with
 * consecutive samples in a landing, at most landing_ms of them; the
 * engine's counters agree with the frames it sent; every frame is
 * accounted for exactly once by the HAL.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hal/can_if.h"
#include "hal/rig_input.h"
#include "host/rig/engine.h"
#include "host/rig/profile.h"
#include "fuzz_quiet.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct ctx {
    hal_can *lb;
    rig_input ri;
    rig_engine e;
    uint64_t grf;
    uint32_t landing;
    int64_t last_index;
    long in_landing;
    int64_t t_us;
    unsigned seq;
    int landing_records;
    int td_records;
} ctx;

static rig_profile prof;
static rig_models models;
static ctx c;

static void emit(void *vc, const hal_can_frame *f, int64_t index, int held)
{
    ctx *x = vc;
    (void)held;
    if (f->id != RIG_ID_PRED_GRF) {
        return;
    }
    if (x->e.state != RIG_LANDING) {
        abort();
    }
    if (x->e.landing_id != x->landing) {
        x->landing = x->e.landing_id;
        x->in_landing = 0;
    } else if (index != x->last_index + 1) {
        abort(); /* a landing's samples are consecutive (gaps are held, not skipped) */
    }
    if (++x->in_landing > prof.landing_samples || f->data[6] != (uint8_t)(index % 256)) {
        abort();
    }
    x->last_index = index;
    x->grf++;
}

static void note(void *vc, const char *line)
{
    (void)vc;
    (void)line;
}

static void on_sample(void *vc, const rig_processed *p)
{
    ctx *x = vc;
    rig_engine_sample(&x->e, p);
    if (x->e.want_plate_reset) {
        forceplate_config cfg = x->ri.plate.cfg;
        forceplate_init(&x->ri.plate, &cfg);
        x->e.want_plate_reset = 0;
    }
}

static void inject(ctx *x, uint32_t id, const uint8_t d[8])
{
    hal_can_frame f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.len = 8;
    memcpy(f.data, d, 8);
    f.t_us = x->t_us;
    hal_loopback_inject(x->lb, &f);
    while (rig_input_poll(&x->ri, 64) > 0) {
        if (x->ri.stats.touchdown_frames != 0 && id >= RIG_ID_TD_BODY && id <= RIG_ID_TD_RATES) {
            rig_engine_td(&x->e, &x->ri.last_td[id - RIG_ID_TD_BODY]);
        } else if (id == RIG_ID_RIG_CMD) {
            rig_engine_cmd(&x->e, &x->ri.last_cmd);
        }
    }
}

static void sample(ctx *x, int fz_counts, int emg)
{
    static const uint32_t ids[4] = { RIG_ID_FP_FORCE, RIG_ID_FP_MOMENT, RIG_ID_EMG_A, RIG_ID_EMG_B };
    int p;
    for (p = 0; p < 4; ++p) {
        uint8_t d[8] = { 0 };
        int v = p == 0 ? fz_counts : (p >= 2 ? emg : 0);
        d[p == 0 ? 4 : 0] = (uint8_t)(v & 0xFF);
        d[p == 0 ? 5 : 1] = (uint8_t)((v >> 8) & 0xFF);
        d[6] = (uint8_t)x->seq;
        inject(x, ids[p], d);
        x->t_us += 100;
    }
}

static int64_t step_time(int64_t t_us, uint8_t s)
{
    if (s < 0xF0u) {
        return t_us + (int64_t)s * 100;
    }
    if (s < 0xF8u) {
        return t_us - ((int64_t)(s & 7u) + 1) * 1000;
    }
    return s < 0xFCu ? t_us - 10000000 : (s < 0xFEu ? t_us + 1000000 : t_us + 100000000);
}

static void record(ctx *x, const uint8_t *r)
{
    int kind = r[0] & 7;
    int k;
    if (kind <= 3) {
        x->seq = (r[4] & 0x80u) ? r[5] : (x->seq + (r[4] & 3u)) & 0xFFu;
        x->t_us = step_time(x->t_us, r[5]);
        sample(x, r[1] * 64 + r[2], r[3]);
    } else if (kind == 4 && x->td_records++ < 4) {
        uint8_t d[8] = { r[1], r[2], r[3], r[4], r[5], r[1], r[2], r[3] };
        inject(x, RIG_ID_TD_BODY, d);
        inject(x, RIG_ID_TD_ANGLES, d);
        inject(x, RIG_ID_TD_RATES, d);
    } else if (kind == 5) {
        uint8_t d[8] = { (uint8_t)(r[1] % 6u), (uint8_t)(r[2] % 10u), 0, 0, 0, 0, 0, 0 };
        inject(x, RIG_ID_RIG_CMD, d);
    } else if (x->landing_records++ < 3) {
        for (k = 0; k < r[1] % 80; ++k) {
            x->seq = (x->seq + 1) & 0xFFu;
            x->t_us += 600; /* 4 frames x 100 us above: 1 ms a sample */
            sample(x, 8000, 200);
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const sample_asm_stats *a;
    size_t i;
    int k;
    if (prof.landing_samples == 0) {
        fuzz_quiet_begin();
        if (rig_profile_load("handspring-emg", NULL, &prof, &models) != 0) {
            abort();
        }
        fuzz_quiet_end();
        prof.landing_samples = 30;
        prof.forecast_every = 15;
    }
    memset(&c, 0, sizeof c);
    c.t_us = 1700000000000000ll;
    if (hal_loopback_open(&c.lb, 256, 0) != 0) {
        return 0;
    }
    rig_input_init(&c.ri, c.lb, NULL, NULL, "fuzz", 0, NULL, NULL, on_sample, &c);
    rig_engine_init(&c.e, &prof, &models, RIG_FC_INLINE, NULL, emit, note, &c);
    for (k = 0; k < 320; ++k) {
        c.seq = (unsigned)k & 0xFFu;
        c.t_us += 600;
        sample(&c, 0, 10);
    }
    for (i = 0; i + 6 <= size; i += 6) {
        record(&c, data + i);
    }
    rig_input_finish(&c.ri);
    rig_engine_finish(&c.e);
    a = &c.ri.assembly.stats;
    if (c.e.n.pred_grf != c.grf || c.e.n.landings_aborted > c.e.n.landings || c.e.state < RIG_IDLE ||
        c.e.state > RIG_FAULT || a->frames != a->merged + a->duplicates + a->late + a->discarded) {
        abort();
    }
    hal_can_close(c.lb);
    return 0;
}
