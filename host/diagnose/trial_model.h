/*
 * trial_model.h — one model of one trial for the missing-effect workflow:
 * a base description (a landing's gm_spec or a drop test's drop_spec) plus
 * the effects and base knobs applied to it, and how to run it.
 */
#ifndef LM_DIAGNOSE_TRIAL_MODEL_H
#define LM_DIAGNOSE_TRIAL_MODEL_H

#include "effect.h"
#include <stddef.h>

#include "host/model/plate_record.h"

#define TM_MAX_USES 8

typedef struct trial_model {
    unsigned kind;                /* EFFECT_LANDING or EFFECT_DROP */
    gm_spec gm;                   /* landing: the base, touchdown not yet computed */
    drop_spec drop;               /* drop test: the base (with its velocities) */
    int n_uses;
    effect_use use[TM_MAX_USES];  /* applied in order: description changes, then post in post_order */
    int use_double;               /* 1: the double build (fits); 0: fixed point (the product) */
    double duration_s;            /* simulated time after touchdown */
    double mp_on_plate_y_m;       /* the plate y of the MP (the trial's sidecar): copied into the
                                     record for the plate's own effects (sim_record) */
} trial_model;

/* The base a "not applicable" check or a description sees. */
effect_base trial_model_base(const trial_model *tm);

/* Append a use (returns 0, or -1 when full). */
int trial_model_add(trial_model *tm, const effect_def *def, int variant, const double *p);

/* The effective description: base + every use's apply_*, touchdown
 * computed (landing). */
void trial_model_gm_spec(const trial_model *tm, gm_spec *out);
void trial_model_drop_spec(const trial_model *tm, drop_spec *out);

/* Whether the effective mat's layers can be integrated at the model's
 * step (host/model/mat_step.h, with the model's integrator): "" if so,
 * else one sentence on the worst layer (n bytes at most) */
void trial_model_mat_step(const trial_model *tm, char *why, size_t n);

/* Run it: returns 0, or -1 if the run failed (non-finite output). */
int trial_model_run(const trial_model *tm, sim_record *rec);
/* The two halves of a run: the model alone (what the body and the mat do;
 * returns as trial_model_run), then what the plate reports of it (every
 * use's post hook, in post_order). A per-trial parameter re-runs the
 * second half only. */
int trial_model_simulate(const trial_model *tm, sim_record *rec);
void trial_model_post(const trial_model *tm, sim_record *rec);

#endif
