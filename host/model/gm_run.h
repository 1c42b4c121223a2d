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
 * outputs. Returns the number of steps. */
long gm_run_q(const gm_spec *spec, double duration_s, gm_sample_fn cb, void *ctx, gm_run_info *info);
long gm_run_d(const gm_spec *spec, double duration_s, gm_sample_fn cb, void *ctx, gm_run_info *info);

#endif
