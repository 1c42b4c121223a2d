/*
 * gm_build_extra.h — the optional physics of gm_spec.extra into the core's
 * gm_model.extra (core/gm_extra.h) and ramp delays; called by gm_build.
 * Include after choosing the number type, like any core header.
 */
#ifndef LM_MODEL_GM_BUILD_EXTRA_H
#define LM_MODEL_GM_BUILD_EXTRA_H

#include "core/gm_model.h"
#include "gm_spec.h"

#define gm_build_extra LM_NS(gm_build_extra)

void gm_build_extra(const gm_spec *s, gm_model *m);

#endif
