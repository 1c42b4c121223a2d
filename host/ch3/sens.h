/*
 * sens.h — sensitivity of a drop model's peak vertical (plate) force
 * to ±10 % changes of its spring parameters, as in §3.10 / Table 3.19.
 *
 * Every spring's stiffness and damping is changed on its own (one at a
 * time), and all stiffnesses and dampings are changed together; each
 * change is run in the fixed-point and the double build.
 */
#ifndef LM_CH3_SENS_H
#define LM_CH3_SENS_H

#include <stdint.h>

#include "host/model/drop_run.h"

#define SENS_FIXED 0
#define SENS_DOUBLE 1

/* a % change of the peak force, [SENS_FIXED] and [SENS_DOUBLE] */
typedef struct sens_pair {
    double plus_pct[2];   /* parameter(s) × 1 + step */
    double minus_pct[2];  /* parameter(s) × 1 − step */
} sens_pair;

typedef struct sens_result {
    int n_springs;
    double step;                         /* relative change, 0.10 for ±10 % */
    double base_peak_n[2];               /* unchanged model */
    sens_pair stiffness[DROP_MAX_SPRINGS]; /* spring i's stiffness alone */
    sens_pair damping[DROP_MAX_SPRINGS];   /* spring i's damping alone */
    sens_pair all;                       /* every stiffness and damping together */
    sens_pair largest;                   /* the one-at-a-time change of largest magnitude, per sign */
    uint32_t fixed_flags;                /* OR of the fixed-point runs' sticky flags */
} sens_result;

/* Run the analysis for `base` (velocities set by the caller). step in
 * (0, 1). Returns the number of set-ups run (each in both builds). */
int ch3_sens_run(const drop_spec *base, double step, sens_result *out);

/* 100 × (peak − base) / base: the % change a run gives. */
double sens_pct(double peak_n, double base_n);

#endif
