/*
 * gm_build.h — the model compiler (gm_build.c) and the core-typed helpers
 * of the runner (gm_run.c), for code that works with gm_model/gm_data directly (the Cortex-M target generator, the
 * live rig loop). Include after choosing the number type (LM_REAL_DOUBLE or
 * not), like any core header.
 */
#ifndef LM_MODEL_GM_BUILD_H
#define LM_MODEL_GM_BUILD_H

#include "core/gm_model.h"
#include "gm_spec.h"
#include "gm_run.h"

#define gm_build LM_NS(gm_build)
#define gm_state_hash LM_NS(gm_state_hash)
#define gm_to_sample LM_NS(gm_to_sample)

/* Build the const model from the description (runs gm_model_derive). */
void gm_build(const gm_spec *spec, gm_model *m);
/* FNV-1a 64 over the raw integration state (q, qd, wobbling masses, mat
 * layers, contact anchors, muscle states), in that order. */
uint64_t gm_state_hash(const gm_data *d);
/* The outputs of the last step (d->out) and the flags, in doubles. */
void gm_to_sample(const gm_data *d, gm_sample *s);

#endif
