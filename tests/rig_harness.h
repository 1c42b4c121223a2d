/*
 * rig_harness.h — drive the rig engine from synthetic frames in a test,
 * the way host/rig/loop.c does, without threads or clocks: frames go into the
 * HAL's loopback backend, rig_input assembles samples, the engine's frames
 * are collected in memory. Included by tests/test_rig_*.c (not a test itself).
 */
#ifndef RIG_HARNESS_H
#define RIG_HARNESS_H

#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "hal/can_if.h"
#include "hal/clock.h"
#include "hal/rig_input.h"
#include "host/rig/cycle.h"
#include "host/rig/engine.h"
#include "host/rig/fc_worker.h"
#include "host/rig/profile.h"

#define H_MAX_OUT 20000

typedef struct harness {
    hal_can *lb;
    rig_input ri;
    rig_engine e;
    rig_fc_worker worker;
    int use_worker;
    int idle_steps;              /* inline: idle forecast steps after each sample (-1: all) */
    hal_can_frame out[H_MAX_OUT];
    int64_t out_index[H_MAX_OUT];
    int n_out;
    uint64_t td_seen;
    uint64_t cmd_seen;
    int notes;
    char last_note[256];
} harness;

static void h_emit(void *ctx, const hal_can_frame *f, int64_t index, int held)
{
    harness *h = ctx;
    (void)held;
    if (h->n_out < H_MAX_OUT) {
        h->out[h->n_out] = *f;
        h->out_index[h->n_out] = index;
        h->n_out++;
    }
}

static void h_note(void *ctx, const char *line)
{
    harness *h = ctx;
    h->notes++;
    snprintf(h->last_note, sizeof h->last_note, "%s", line);
    if (getenv("RIG_TEST_VERBOSE") != NULL) {
        printf("  note: %s\n", line);
    }
}

static void h_on_sample(void *ctx, const rig_processed *p)
{
    harness *h = ctx;
    rig_engine_sample(&h->e, p);
    if (h->e.want_plate_reset) {
        forceplate_config cfg = h->ri.plate.cfg;
        forceplate_init(&h->ri.plate, &cfg);
        h->e.want_plate_reset = 0;
    }
    if (h->use_worker && h->e.fc_pending) {
        /* the thread path, made deterministic: wait for each job (never late) */
        int spins = 0;
        while (__atomic_load_n(&h->worker.epoch_done, __ATOMIC_ACQUIRE) != h->worker.epoch_posted && spins < 100000) {
            clock_sleep_us(20);
            spins++;
        }
    }
    if (h->e.fc_mode == RIG_FC_INLINE && h->idle_steps != 0) {
        rig_engine_idle(&h->e, h->idle_steps < 0 ? (1L << 30) : h->idle_steps);
    }
}

static int h_init(harness *h, const rig_profile *p, const rig_models *ms, int fc_mode)
{
    rig_input_config cfg;
    int c;
    memset(h, 0, sizeof *h);
    if (hal_loopback_open(&h->lb, 64, 0) != 0) {
        return -1;
    }
    memset(&cfg, 0, sizeof cfg);
    cfg.assembly.window = p->assembly_window;
    cfg.plate.threshold_n = p->plate_threshold_n;
    cfg.plate.zero_window = p->plate_zero_window;
    cfg.plate.pretrigger = p->plate_pretrigger;
    for (c = 0; c < RIG_N_EMG; ++c) {
        cfg.mvc_uv[c] = p->mvc_uv[c];
    }
    cfg.envelope_fc_hz = p->envelope_fc_hz;
    if (rig_input_init(&h->ri, h->lb, NULL, &cfg, "test", 0, NULL, NULL, h_on_sample, h) != 0) {
        return -1;
    }
    if (fc_mode == RIG_FC_THREAD) {
        if (rig_fc_worker_start(&h->worker, 0) != 0) {
            return -1;
        }
        h->use_worker = 1;
    }
    rig_engine_init(&h->e, p, ms, fc_mode, h->use_worker ? &h->worker : NULL, h_emit, h_note, h);
    return 0;
}

static void h_free(harness *h)
{
    if (h->use_worker) {
        rig_fc_worker_stop(&h->worker);
    }
    hal_can_close(h->lb);
}

/* one frame through the HAL and into the engine (TD_* and RIG_CMD too) */
static void h_frame(harness *h, const hal_can_frame *f)
{
    hal_loopback_inject(h->lb, f);
    while (rig_input_poll(&h->ri, 1) == 1) {
        if (h->ri.stats.touchdown_frames != h->td_seen) {
            h->td_seen = h->ri.stats.touchdown_frames;
            rig_engine_td(&h->e, &h->ri.last_td[f->id - RIG_ID_TD_BODY]);
        }
        if (h->ri.stats.command_frames != h->cmd_seen) {
            h->cmd_seen = h->ri.stats.command_frames;
            rig_engine_cmd(&h->e, &h->ri.last_cmd);
        }
    }
}

static void h_finish(harness *h)
{
    sample_asm_flush(&h->ri.assembly);
}

/* samples first..last of a landing stream (host/rig/cycle.h) */
static void h_samples(harness *h, rig_cycle *cyc, int64_t first, int64_t last)
{
    int64_t k;
    for (k = first; k <= last; ++k) {
        hal_can_frame f[4];
        int i;
        rig_cycle_sample(cyc, k, f);
        for (i = 0; i < 4; ++i) {
            h_frame(h, &f[i]);
        }
    }
}

static void h_cmd(harness *h, int cmd, int arg, int64_t t_us)
{
    double v[2];
    hal_can_frame f;
    v[0] = cmd;
    v[1] = arg;
    rig_encode(rig_message_by_id(RIG_ID_RIG_CMD), v, &f);
    f.t_us = t_us;
    h_frame(h, &f);
}

/* count the collected frames with this id (and, if flag_mask, those flags set) */
static int h_count(const harness *h, uint32_t id, unsigned flag_mask)
{
    int i;
    int n = 0;
    for (i = 0; i < h->n_out; ++i) {
        if (h->out[i].id == id && (flag_mask == 0 || (h->out[i].data[7] & flag_mask) == flag_mask)) {
            n++;
        }
    }
    return n;
}

/* the profile from a text written to a temporary file */
static int h_profile_text(const char *text, rig_profile *p, rig_models *ms)
{
    char path[] = "/tmp/rig_test_profile_XXXXXX";
    int fd = mkstemp(path);
    FILE *f;
    int r;
    if (fd < 0) {
        return -1;
    }
    f = fdopen(fd, "w");
    fputs(text, f);
    fclose(f);
    r = rig_profile_load(path, NULL, p, ms);
    remove(path);
    return r;
}

#endif
