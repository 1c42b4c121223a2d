/*
 * stepper.h — one fixed-point model step with the rig's activation inputs.
 *
 * With EMG activation (d->act_ext_on) the engine sets act_ext[] once per
 * sample for the EMG-driven muscles; the muscles the profile maps to
 * "ramp" get the trial's ramp at the step's start time here, so the main
 * model and its forecast copies treat them the same way.
 */
#ifndef LM_RIG_STEPPER_H
#define LM_RIG_STEPPER_H

#include "core/gm_model.h"

void rig_model_step(const gm_model *m, gm_data *d, const int from_ramp[GM_NM]);

#endif
