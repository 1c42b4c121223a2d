/*
 * model_spec.h — a model description file for the missing-effect
 * workflow: which data model (a landing's trial and actuator model, or a
 * drop test's mat model), a few overrides of its values, and the effects
 * and base knobs added to it. `landing synth --base`, `landing diagnose
 * --base` read it; diagnose writes the extended model in it.
 *
 *     [spec]
 *     kind = landing             ; landing | drop
 *     trial = back-somersault    ; data/trials: the activations (and a touchdown if no recording gives one)
 *     model = 3                  ; actuator model 1..3
 *     wobble = no                ; wobbling masses (default: as the data, yes)
 *     duration_s = 0.1           ; simulated time after touchdown
 *     [override]
 *     muscle.ankle_ext.t0_nm = 138 ; Table 4.10
 *     [effect.1]
 *     id = strength:ankle        ; an effect (effect.h), or a base knob
 *     t0_factor = 1.85           ; its parameters by name
 * Drop tests: kind = drop, mat_model = model.4 (data/mat/ch3-models.ini),
 * optional dt_s; the impact velocities come from the recorded trial, or
 * for synth from [drop] v_down_mps / v_horiz_mps.
 * Like every data file, each value line ends with "; source".
 */
#ifndef LM_DIAGNOSE_MODEL_SPEC_H
#define LM_DIAGNOSE_MODEL_SPEC_H

#include "trial_model.h"

#define MS_MAX_OVERRIDES 16

typedef struct model_spec {
    unsigned kind;             /* EFFECT_LANDING / EFFECT_DROP */
    char trial[128];           /* landing: data trial name or path */
    int model;                 /* 1..3 */
    int wobble;                /* -1: as the data; 0 / 1 */
    char mat_model[32];        /* drop: section of data/mat/ch3-models.ini */
    double dt_s;               /* drop: 0 = the data's */
    double v_down_mps, v_horiz_mps; /* drop: for synth (a recorded drop gives its own) */
    double duration_s;
    int n_overrides;
    char ov_key[MS_MAX_OVERRIDES][96];
    double ov_value[MS_MAX_OVERRIDES];
    char ov_source[MS_MAX_OVERRIDES][256];
    int ov_line[MS_MAX_OVERRIDES];    /* line of the override in path (0: set by a program) */
    char path[256];                   /* the file read ("" if none), for messages */
    int n_uses;
    effect_use use[TM_MAX_USES];
} model_spec;

/* the default landing spec: trial, model 3, wobble as the data, 0.1 s */
void model_spec_default_landing(model_spec *s, const char *trial, int model);
void model_spec_default_drop(model_spec *s, const char *mat_model);

/* Read a spec file. Returns the number of errors (reported file:line). */
int model_spec_read(const char *path, model_spec *s);
/* Write one (header: comment lines, may be NULL). 0 or -1. */
int model_spec_write(const char *path, const model_spec *s, const char *header);

/* Build the trial model: the data model, overrides, then the uses.
 * Returns the number of errors (bad override keys, data errors), each
 * reported as path:line. The landing's touchdown is the data trial's until
 * the caller replaces it.
 *
 * Override keys (matched whole, values in the data files' ranges,
 * host/model/gm_load.c and mat_data.c):
 *   muscle.NAME.t0_nm              [0.1, 5000]   NAME as in data/gymnast/muscles.ini
 *   mat.spring.N.stiffness_n_per_m [1, 1e9]      N < the mat's springs
 *   mat.spring.N.damping           [0, 1e7]
 *   mat.layer.N.mass_kg            [0.01, 1000]  N < the mat's layers */
int model_spec_build(const model_spec *s, trial_model *tm);

/* Apply an "id:p1,p2" effect argument (command line) to a spec. Returns 1,
 * or 0 with a message in err. */
int model_spec_add_arg(model_spec *s, const char *arg, char *err, size_t err_size);

#endif
