/*
 * setup.h — build the diagnosis's trials from recordings and a base
 * model spec (setup.c).
 */
#ifndef LM_DIAGNOSE_SETUP_H
#define LM_DIAGNOSE_SETUP_H

#include <stddef.h>

#include "diag.h"
#include "model_spec.h"

/* dt from trial t and the base spec; window_s 0 = the spec's duration.
 * Returns 0, or -1 with a message in err. */
int diag_setup_trial(diag_trial *dt, const trial_data *t, const model_spec *spec, double window_s, char *err,
                     size_t err_size);

/* The base spec when none is given: the data trial / mat model the
 * sidecar names, actuator model 3, the data's defaults. */
int diag_default_spec(const trial_data *t, model_spec *s, char *err, size_t err_size);

#endif
