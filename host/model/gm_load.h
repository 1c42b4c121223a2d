/*
 * gm_load.h — the gymnast–mat model and the vault-landing trials from
 * data/ (gymnast/body.ini, gymnast/muscles.ini, gymnast/model.ini,
 * trials/NAME.ini) into a gm_spec, with the thesis's reference values.
 */
#ifndef LM_MODEL_GM_LOAD_H
#define LM_MODEL_GM_LOAD_H

#include "gm_spec.h"
#include "gm_summary.h"

#define GM_TRIAL_NAMES { "back-somersault", "front-somersault", "handspring", "tsukahara" }

typedef struct gm_trial_refs {
    gm_ref measured;        /* [measured]: Table 4.21, Table 5.4, Appendix K actual */
    gm_ref thesis[4];       /* [thesis.modelN], N = 1..3 */
    double thesis_score_pct[4];
    double thesis_bone_def_cm[4][2]; /* Table 5.8: [model][shank, thigh], NaN = not given */
} gm_trial_refs;

/* Load the model for actuator model 1..3 and trial `trial` (a name such
 * as "back-somersault" or a path to a trial .ini file); fills spec
 * (touchdown not yet computed) and refs. data_root NULL = embedded data.
 * Returns the number of errors (reported as file:line). */
int gm_load(const char *data_root, const char *trial, int model, gm_spec *spec, gm_trial_refs *refs);

#endif
