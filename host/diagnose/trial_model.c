/*
 * trial_model.c — build and run a base model with effects (trial_model.h).
 */
#include "trial_model.h"

#include <math.h>
#include <string.h>

#include "host/model/mat_step.h"
#include "host/model/touchdown.h"

effect_base trial_model_base(const trial_model *tm)
{
    effect_base b;
    b.gm = (tm->kind == EFFECT_LANDING) ? &tm->gm : NULL;
    b.drop = (tm->kind == EFFECT_DROP) ? &tm->drop : NULL;
    return b;
}

int trial_model_add(trial_model *tm, const effect_def *def, int variant, const double *p)
{
    effect_use *u;
    int i;
    if (tm->n_uses >= TM_MAX_USES) {
        return -1;
    }
    u = &tm->use[tm->n_uses++];
    memset(u, 0, sizeof *u);
    u->def = def;
    u->variant = variant;
    for (i = 0; i < def->n_params; ++i) {
        u->p[i] = p[i];
    }
    return 0;
}

void trial_model_gm_spec(const trial_model *tm, gm_spec *out)
{
    int i;
    *out = tm->gm;
    for (i = 0; i < tm->n_uses; ++i) {
        if (tm->use[i].def->apply_gm != NULL) {
            tm->use[i].def->apply_gm(out, tm->use[i].variant, tm->use[i].p);
        }
    }
    gm_touchdown_d(out);
}

void trial_model_mat_step(const trial_model *tm, char *why, size_t n)
{
    mat_step_check c;
    if (tm->kind == EFFECT_LANDING) {
        gm_spec g;
        trial_model_gm_spec(tm, &g);
        c = mat_step_worst(g.mat.n_springs, g.mat.law, g.mat.stiffness_n_per_m, g.mat.damping, g.mat.layer_mass_kg,
                           g.dt_s, MAT_STEP_RK4);
        mat_step_describe(&c, MAT_STEP_RK4, why, n);
    } else {
        drop_spec d;
        trial_model_drop_spec(tm, &d);
        c = mat_step_worst(d.n_springs, d.law, d.stiffness_n_per_m, d.damping, d.layer_mass_kg, d.dt_s,
                           MAT_STEP_EULER);
        mat_step_describe(&c, MAT_STEP_EULER, why, n);
    }
}

void trial_model_drop_spec(const trial_model *tm, drop_spec *out)
{
    int i;
    *out = tm->drop;
    for (i = 0; i < tm->n_uses; ++i) {
        if (tm->use[i].def->apply_drop != NULL) {
            tm->use[i].def->apply_drop(out, tm->use[i].variant, tm->use[i].p);
        }
    }
}

int trial_model_simulate(const trial_model *tm, sim_record *rec)
{
    double duration_s = tm->duration_s;
    int i;
    /* an effect that moves the record earlier needs the model past the window */
    for (i = 0; i < tm->n_uses; ++i) {
        duration_s = fmax(duration_s, tm->duration_s + tm->use[i].def->run_extra_s);
    }
    if (tm->kind == EFFECT_LANDING) {
        gm_spec s;
        trial_model_gm_spec(tm, &s);
        if (tm->use_double) {
            gm_record_d(&s, duration_s, rec);
        } else {
            gm_record_q(&s, duration_s, rec);
        }
    } else {
        drop_spec s;
        trial_model_drop_spec(tm, &s);
        if (tm->use_double) {
            drop_record_d(&s, duration_s, rec);
        } else {
            drop_record_q(&s, duration_s, rec);
        }
    }
    rec->mp_on_plate_y_m = tm->mp_on_plate_y_m;
    return rec->finite ? 0 : -1;
}

void trial_model_post(const trial_model *tm, sim_record *rec)
{
    int order;
    int i;
    /* what the plate reports: post-processing effects, lowest order first */
    for (order = 0; order <= 100; order += 10) {
        for (i = 0; i < tm->n_uses; ++i) {
            const effect_def *d = tm->use[i].def;
            if (d->post != NULL && d->post_order == order) {
                d->post(rec, tm->use[i].variant, tm->use[i].p);
            }
        }
    }
}

int trial_model_run(const trial_model *tm, sim_record *rec)
{
    int rc = trial_model_simulate(tm, rec);
    trial_model_post(tm, rec);
    return rc;
}
