/*
 * gm_run.h — run a landing of the gymnast–mat model in either number type
 * from a gm_spec (doubles): gm_run_q (fixed point, the product) and gm_run_d
 * (double, the reference). Safe to call from several threads at once.
 */
#ifndef LM_MODEL_GM_RUN_H
#define LM_MODEL_GM_RUN_H

#include "gm_spec.h"

/* Run duration_s of landing from spec's touchdown state (spec->q0/qd0 must
 * have been set by gm_touchdown). cb (may be NULL) gets every step's
 * outputs (their lowest_body_y_m NAN: not computed). Returns the number
 * of steps. */
long gm_run_q(const gm_spec *spec, double duration_s, gm_sample_fn cb, void *ctx, gm_run_info *info);
long gm_run_d(const gm_spec *spec, double duration_s, gm_sample_fn cb, void *ctx, gm_run_info *info);
/* The same with each sample's lowest_body_y_m computed (gm_sample): one
 * more kinematics per step (callgrind, handspring model 3: 1 738 instructions
 * against the step's 77 900, and a copy of the data), so only where it is read
 * (simulate, the landing tests), not in the optimisers' runs. */
long gm_run_heights_q(const gm_spec *spec, double duration_s, gm_sample_fn cb, void *ctx, gm_run_info *info);
long gm_run_heights_d(const gm_spec *spec, double duration_s, gm_sample_fn cb, void *ctx, gm_run_info *info);

#endif
