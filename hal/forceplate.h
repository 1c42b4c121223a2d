/*
 * forceplate.h — force-plate conditioning for a landing: offset zeroing
 * from a pre-touchdown window and touchdown detection with the samples
 * before it kept.
 *
 * Zeroing: until touchdown, the offset of each of the six channels is the
 * mean of the `zero_window` samples that end `pretrigger` samples before
 * the current one — a sliding window over the unloaded plate that stays
 * clear of the onset of the landing. At touchdown the offset is frozen for
 * the rest of the trial. No touchdown is declared before the window is
 * full (the plate is not zeroed yet).
 *
 * Touchdown: the first sample whose zeroed Fz reaches threshold_n (25 N by
 * docs/RIG-BUS.md). The `pretrigger` samples before it are kept (raw and
 * zeroed with the frozen offset) so the landing's onset is not lost.
 *
 * Missing samples (seq gaps) are skipped, not invented: the windows count
 * samples received.
 */
#ifndef HAL_FORCEPLATE_H
#define HAL_FORCEPLATE_H

#include <stdint.h>

#include "sample_asm.h"

#define FP_MAX_WINDOW 2000
#define FP_MAX_PRETRIGGER 1000

typedef struct forceplate_config { /* a zero field means its default */
    double threshold_n;   /* touchdown threshold on zeroed Fz (default 25) */
    int zero_window;      /* samples averaged for the offset (default 200, max 2000) */
    int pretrigger;       /* samples kept before touchdown (default 100, max 1000) */
} forceplate_config;

typedef struct fp_kept {
    int64_t index;
    int64_t t_us;
    double force_n[3];    /* zeroed with the frozen offset */
    double moment_nm[3];
} fp_kept;

typedef struct forceplate {
    forceplate_config cfg;
    double ring[FP_MAX_WINDOW + FP_MAX_PRETRIGGER][6];   /* last raw channel values */
    int64_t ring_index[FP_MAX_WINDOW + FP_MAX_PRETRIGGER];
    int64_t ring_t_us[FP_MAX_WINDOW + FP_MAX_PRETRIGGER];
    int ring_len;         /* zero_window + pretrigger */
    int64_t n_seen;       /* samples received (with force and moment) */
    double offset[6];     /* Fx Fy Fz Mx My Mz */
    int zeroed;           /* the offset window is full */
    int touched_down;
    int64_t touchdown_index;
    int64_t touchdown_t_us;
    fp_kept kept[FP_MAX_PRETRIGGER];   /* the pretrigger samples, oldest first */
    int n_kept;
} forceplate;

void forceplate_init(forceplate *fp, const forceplate_config *cfg);

/* Process one sample (needs its FP_FORCE and FP_MOMENT parts; others are
 * ignored and return 0). Writes the zeroed force/moment (offset as of
 * now). Returns 1 if this sample is the touchdown. */
int forceplate_step(forceplate *fp, const rig_sample *s, double force_n[3], double moment_nm[3]);

#endif
