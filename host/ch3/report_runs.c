/*
 * report_runs.c — the model runs the Chapter 3 report needs beyond
 * those of `landing mat-tables`: model 5 with the horizontal model on
 * every oblique trial (Tables 3.10, 3.12, 3.18), model 4's impactor
 * kinematics on the vertical trials (Tables 3.6, 3.7) and the ±10 %
 * sensitivity of models 1–5 (Table 3.19).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kin.h"
#include "host/model/mat_data.h"
#include "report_internal.h"

#define OBLIQUE_MODEL "model.5"
#define KIN_MODEL "model.4"

static int oblique_runs(rc3_ctx *c)
{
    const rc3_grid *g = &c->g[9];
    drop_spec spec;
    mat_model_info info;
    int r;
    if (!mat_data_read_model(&c->models, OBLIQUE_MODEL, &spec, &info)) {
        return 0;
    }
    c->n_oblique = 0;
    for (r = 0; r < g->n_rows && r < RC3_MAX_TRIALS; ++r) {
        rc3_oblique *o = &c->oblique[c->n_oblique++];
        snprintf(o->trial, sizeof o->trial, "%s", g->row[r]);
        spec.v_down_mps = g->v[r][C9_V];
        spec.v_horiz_mps = g->v[r][C9_H];
        mt_run_both("landing report-ch3", &spec, &o->q, &o->d, &c->res->fixed_flags);
        c->res->drop_runs++;
    }
    return 1;
}

static int kin_runs(rc3_ctx *c)
{
    const rc3_grid *g = &c->g[1];
    drop_spec spec;
    mat_model_info info;
    int r;
    snprintf(c->kin_model, sizeof c->kin_model, "%s", KIN_MODEL);
    if (!mat_data_read_model(&c->models, KIN_MODEL, &spec, &info)) {
        return 0;
    }
    c->n_kin = 0;
    for (r = 0; r < g->n_rows && r < RC3_MAX_TRIALS; ++r) {
        rc3_kin *k = &c->kin[c->n_kin++];
        int build;
        snprintf(k->trial, sizeof k->trial, "%s", g->row[r]);
        spec.v_down_mps = g->v[r][C1_V];
        spec.v_horiz_mps = 0.0;
        for (build = 0; build < 2; ++build) {
            ch3_kin kin;
            if (!ch3_kin_run(&spec, build == SENS_FIXED ? CH3_KIN_FIXED : CH3_KIN_DOUBLE, c->k.eq36_mass_kg, &kin)) {
                fprintf(stderr, "landing report-ch3: out of memory\n");
                return 0;
            }
            if (build == SENS_FIXED) {
                c->res->fixed_flags |= kin.num_flags;
            }
            k->peak_acc_mps2[build] = kin.peak_acc_mps2;
            k->peak_acc_filt_mps2[build] = kin.peak_acc_filt_mps2;
            k->peak_plate_filt_n[build] = kin.peak_plate_filt_n;
            k->eff_mass_kg[build] = kin.eff_mass_kg;
            k->eff_mass_unfilt_kg[build] = kin.eff_mass_unfilt_kg;
        }
        c->res->drop_runs++;
    }
    return 1;
}

static int sensitivity_runs(rc3_ctx *c)
{
    int ok = 1;
    int m;
    int r;
    ini_get_string(&c->tables, "table.3.19", "trial", 1, c->sens_trial, sizeof c->sens_trial);
    r = rc3_grid_find(&c->g[1], c->sens_trial);
    if (r < 0) {
        const ini_entry *e = ini_find(&c->tables, "table.3.19", "trial");
        ini_error(&c->tables, e != NULL ? e->line : 0, "Table 3.19 trial '%s' is not a trial of Table 3.1",
                  c->sens_trial);
        return 0;
    }
    for (m = 0; m < RC3_N_VERT_MODELS; ++m) {
        char msec[32];
        char tsec[32];
        drop_spec spec;
        mat_model_info info;
        snprintf(msec, sizeof msec, "model.%d", m + 1);
        snprintf(tsec, sizeof tsec, "table.3.19.%d", m + 1);
        ok &= ini_get_number(&c->tables, tsec, "plus_10_pct", 1, -100.0, 100.0, &c->sens_thesis[m][0]);
        ok &= ini_get_number(&c->tables, tsec, "minus_10_pct", 1, -100.0, 100.0, &c->sens_thesis[m][1]);
        c->sens_thesis_dec[m][0] = rc3_printed_decimals(&c->tables, tsec, "plus_10_pct");
        c->sens_thesis_dec[m][1] = rc3_printed_decimals(&c->tables, tsec, "minus_10_pct");
        ini_report_unused(&c->tables, tsec);
        if (!mat_data_read_model(&c->models, msec, &spec, &info)) {
            ok = 0;
            continue;
        }
        spec.v_down_mps = c->g[1].v[r][C1_V];
        spec.v_horiz_mps = 0.0;
        spec.horiz_law = 0; /* Table 3.19 is about the vertical models */
        c->sens_scale_free[m] = spec.gravity_mps2 == 0.0 && spec.reported_offset_n == 0.0;
        memcpy(c->sens_stiffness[m], spec.stiffness_n_per_m, sizeof c->sens_stiffness[m]);
        c->res->drop_runs += ch3_sens_run(&spec, 0.10, &c->sens[m]);
        c->res->fixed_flags |= c->sens[m].fixed_flags;
    }
    return ok;
}

int rc3_run_models(rc3_ctx *c)
{
    int ok = 1;
    ok &= oblique_runs(c);
    ok &= kin_runs(c);
    ok &= sensitivity_runs(c);
    return ok;
}
