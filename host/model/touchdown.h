/*
 * touchdown.h — touchdown state from a trial's description (see
 * touchdown.c for the estimates used). Fills spec->q0, qd0, mp_rest_deg.
 * gm_touchdown_d (double) is the one the harness uses.
 */
#ifndef LM_MODEL_TOUCHDOWN_H
#define LM_MODEL_TOUCHDOWN_H

#include "gm_spec.h"

void gm_touchdown_d(gm_spec *spec);
void gm_touchdown_q(gm_spec *spec);

#endif
