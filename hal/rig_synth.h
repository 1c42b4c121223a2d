/*
 * rig_synth.h — a SYNTHETIC landing trial: plausible force-plate and EMG
 * frames for tests and demos. Not a measurement and not a model: shapes
 * are hand-made (see rig_synth.c), meant only to exercise the HAL with
 * realistic magnitudes, timing (4 frames per 1 ms sample) and noise. A
 * model-driven generator is a later issue.
 *
 * Every log written by rig_synth_write_log starts no line with a comment
 * (candump logs have none), so tools/vcan/rig-synth also writes a sidecar
 * FILE.txt saying the log is synthetic and how it was made.
 */
#ifndef HAL_RIG_SYNTH_H
#define HAL_RIG_SYNTH_H

#include <stdint.h>
#include <stdio.h>

#include "can_frame.h"

typedef struct rig_synth_config {
    double duration_s;     /* default 60 */
    double touchdown_s;    /* time of first contact (default 5) */
    double mass_kg;        /* gymnast (default 50) */
    int64_t t0_us;         /* time of sample 0 (default 1700000000 s) */
    uint64_t seed;         /* noise seed (default 1) */
} rig_synth_config;

typedef struct rig_synth {
    rig_synth_config cfg;
    uint64_t rng;
    int64_t n_samples;
} rig_synth;

/* cfg may be NULL; zero fields take defaults. */
void rig_synth_init(rig_synth *g, const rig_synth_config *cfg);

/* The four frames of sample k (FP_FORCE, FP_MOMENT, EMG_A, EMG_B), with
 * timestamps t0 + k ms + 0/120/240/360 µs (one 8-byte frame takes about
 * 120 µs at 1 Mbit/s). Call for k = 0, 1, 2, ... in order (noise state). */
void rig_synth_sample(rig_synth *g, int64_t k, hal_can_frame out[4]);

/* The noise-free vertical force of the synthetic landing at time t after
 * first contact (N, plate zeroed): for tests of peak detection. */
double rig_synth_fz_n(const rig_synth_config *cfg, double t_s);

/* Write the whole trial as a candump -l log on iface. Returns the number
 * of frames written, or -1 on a write error. */
long rig_synth_write_log(const rig_synth_config *cfg, FILE *out, const char *iface);

#endif
