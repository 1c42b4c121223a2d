/*
 * setup.c — recorded trials + a base model spec -> the diagnosis's
 * trials (diag.h): each trial's base model gets that trial's touchdown
 * state (a landing) or impact velocities (a drop test).
 */
#include "setup.h"

#include <stdio.h>
#include <string.h>

int diag_setup_trial(diag_trial *dt, const trial_data *t, const model_spec *spec, double window_s, char *err,
                     size_t err_size)
{
    trial_model tm;
    model_spec s = *spec;
    if (s.kind != t->kind) {
        snprintf(err, err_size, "%s is a %s trial but the base model is a %s model", t->name,
                 t->kind == EFFECT_LANDING ? "landing" : "drop-test", s.kind == EFFECT_LANDING ? "landing" : "drop-test");
        return -1;
    }
    if (t->kind == EFFECT_LANDING && t->base_name[0] != '\0') {
        /* the gymnast and activations of the skill this trial is a landing of */
        snprintf(s.trial, sizeof s.trial, "%s", t->base_name);
    }
    if (model_spec_build(&s, &tm) != 0) {
        snprintf(err, err_size, "the base model has errors (reported above)");
        return -1;
    }
    tm.mp_on_plate_y_m = t->mp_on_plate_y_m;
    if (t->kind == EFFECT_LANDING) {
        double duration = tm.gm.td.duration_s;
        tm.gm.td = t->td; /* the touchdown as this trial's kinematics measured it */
        tm.gm.td.duration_s = duration;
    } else {
        tm.drop.v_down_mps = t->drop_v_down_mps;
        tm.drop.v_horiz_mps = t->drop_v_horiz_mps;
    }
    if (diag_trial_prepare(dt, t, &tm, window_s) != 0) {
        snprintf(err, err_size, "%s: too few valid samples after touchdown, or no vertical force", t->name);
        return -1;
    }
    return 0;
}

int diag_default_spec(const trial_data *t, model_spec *s, char *err, size_t err_size)
{
    if (t->base_name[0] == '\0') {
        snprintf(err, err_size,
                 "%s: its sidecar names no data trial / mat model to build a base from: give --base SPEC", t->name);
        return -1;
    }
    if (t->kind == EFFECT_LANDING) {
        model_spec_default_landing(s, t->base_name, 3);
    } else {
        model_spec_default_drop(s, t->base_name);
    }
    return 0;
}
