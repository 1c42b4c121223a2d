/*
 * cycle.c — see cycle.h.
 */
#include "cycle.h"

#include <string.h>

#include "hal/rig_bus.h"

int rig_cycle_init(rig_cycle *c, const rig_cycle_config *cfg)
{
    rig_synth_config sc;
    memset(c, 0, sizeof *c);
    c->cfg.cycle_ms = 1000;
    c->cfg.touchdown_ms = 400;
    c->cfg.unload_ms = 800;
    if (cfg != NULL) {
        if (cfg->cycle_ms > 0) {
            c->cfg.cycle_ms = cfg->cycle_ms;
        }
        if (cfg->touchdown_ms > 0) {
            c->cfg.touchdown_ms = cfg->touchdown_ms;
        }
        if (cfg->unload_ms > 0) {
            c->cfg.unload_ms = cfg->unload_ms;
        }
        c->cfg.mass_kg = cfg->mass_kg;
        c->cfg.seed = cfg->seed;
        c->cfg.t0_us = cfg->t0_us;
    }
    if (c->cfg.unload_ms <= c->cfg.touchdown_ms || c->cfg.unload_ms > c->cfg.cycle_ms ||
        c->cfg.cycle_ms - c->cfg.unload_ms > c->cfg.touchdown_ms) {
        return -1;
    }
    memset(&sc, 0, sizeof sc);
    sc.duration_s = c->cfg.cycle_ms / 1000.0;
    sc.touchdown_s = c->cfg.touchdown_ms / 1000.0;
    sc.mass_kg = c->cfg.mass_kg;
    sc.seed = c->cfg.seed;
    sc.t0_us = c->cfg.t0_us;
    rig_synth_init(&c->g, &sc);
    c->cfg.t0_us = c->g.cfg.t0_us;
    return 0;
}

void rig_cycle_sample(rig_cycle *c, int64_t k, hal_can_frame out[4])
{
    int64_t i = k % c->cfg.cycle_ms;
    int64_t src = i < c->cfg.unload_ms ? i : i - c->cfg.unload_ms;
    int f;
    rig_synth_sample(&c->g, src, out);
    for (f = 0; f < 4; ++f) {
        int64_t offset = out[f].t_us - (c->g.cfg.t0_us + src * 1000);
        out[f].data[6] = (uint8_t)(k % 256);
        out[f].t_us = c->cfg.t0_us + k * 1000 + offset;
        if ((out[f].id == RIG_ID_FP_FORCE || out[f].id == RIG_ID_FP_MOMENT) && k >= 100) {
            out[f].data[7] &= (uint8_t)~4u; /* the plate's own zeroing happens once, at the start */
        }
    }
}
