/*
 * cycle.h — a SYNTHETIC stream of repeated landings for benches and test
 * logs: the HAL's synthetic trial (hal/rig_synth.h: hand-made shapes, not
 * a measurement and not the model) cut into cycles of cycle_ms, each with
 * first contact at touchdown_ms and the gymnast stepping off the plate at
 * unload_ms (from there the unloaded pre-contact part is repeated), with
 * seq and timestamps continuous over the whole stream.
 */
#ifndef LM_RIG_CYCLE_H
#define LM_RIG_CYCLE_H

#include <stdint.h>

#include "hal/can_frame.h"
#include "hal/rig_synth.h"

typedef struct rig_cycle_config {
    int cycle_ms;        /* default 1000 */
    int touchdown_ms;    /* default 400 */
    int unload_ms;       /* default 800 */
    double mass_kg;      /* default: rig_synth's */
    uint64_t seed;       /* default 1 */
    int64_t t0_us;       /* time of sample 0 (default: rig_synth's) */
} rig_cycle_config;

typedef struct rig_cycle {
    rig_cycle_config cfg;
    rig_synth g;
} rig_cycle;

/* Returns 0, or -1 if the phases do not fit (unload after touchdown, and
 * the stepped-off stretch cycle - unload no longer than touchdown). */
int rig_cycle_init(rig_cycle *c, const rig_cycle_config *cfg);
/* The four frames of global sample k (k = 0, 1, 2, ... in order). */
void rig_cycle_sample(rig_cycle *c, int64_t k, hal_can_frame out[4]);

#endif
