/*
 * drop_model_conv.h — the core's drop_model from a plain-double drop_spec,
 * in the number type of the build that includes it (drop_spec_to_model_q in
 * the fixed-point build, _d in the double one; host/model/drop_run.c). The runners
 * and the Cortex-M model generator (tests/target/tools/gen_drop.c) share it, so
 * both run a model with the same bits.
 */
#ifndef LM_MODEL_DROP_MODEL_CONV_H
#define LM_MODEL_DROP_MODEL_CONV_H

#include "core/drop.h"
#include "drop_run.h"

#define drop_spec_to_model LM_NS(drop_spec_to_model)

void drop_spec_to_model(const drop_spec *s, drop_model *m);

#endif
