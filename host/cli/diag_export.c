/*
 * diag_export.c — see diag_export.h. The ground reaction in OpenSim's
 * ground frame with x along the gymnast's facing direction (the plate's y
 * of docs/RIG-BUS.md, and the model's sim_record), y up; the centre of
 * pressure along x from the vertical force's first moment about the MP's
 * touchdown point (px = moment / Fz, the MP at the origin), 0 where Fz is
 * below 20 N (undefined there).
 */
#include "diag_export.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "host/io/landing_export.h"
#include "host/model/gm_run.h"

#define COP_MIN_N 20.0

static void on_sample(void *ctx, const gm_sample *s)
{
    io_landing_add(ctx, s);
}

/* the cop column of the rows just added from a record of the plate's view */
static void set_cop(io_landing *l, long row, double fz_n, double moment_nm)
{
    if (row < l->n && fz_n >= COP_MIN_N) {
        l->grf[row * IO_GRF_COLS + 4] = moment_nm / fz_n;
    }
}

static int write_measured(const char *dir, const diag_trial *dt)
{
    const trial_data *t = dt->data;
    io_landing l;
    char prefix[700];
    char err[800];
    int k;
    int r;
    io_landing_init(&l);
    for (k = 0; k < t->n; ++k) {
        if (t->valid[k]) { /* an incomplete or saturated sample is left out, never filled in */
            io_landing_add_grf(&l, t->t_s[k], t->fz_n[k], t->fy_n[k]);
            set_cop(&l, l.n - 1, t->fz_n[k], t->mmp_nm[k]);
        }
    }
    snprintf(prefix, sizeof prefix, "%s/%s_measured", dir, t->name);
    r = io_landing_write(&l, prefix, t->name, err, sizeof err);
    io_landing_free(&l);
    if (r != 0) {
        fprintf(stderr, "landing diagnose: %s\n", err);
    }
    return r;
}

/* a model of the trial: its landing's kinematics (landings) and what the plate under the mat sees */
static int write_model(const char *dir, const diag_trial *dt, const effect_use *uses, int n_uses, const char *what)
{
    static sim_record rec;
    trial_model tm = dt->base;
    io_landing kin;
    io_landing l;
    char prefix[700];
    char err[800];
    int i;
    int r;
    for (i = 0; i < n_uses; ++i) {
        trial_model_add(&tm, uses[i].def, uses[i].variant, uses[i].p);
    }
    if (trial_model_run(&tm, &rec) != 0) {
        fprintf(stderr, "landing diagnose: %s model of %s: the run failed, not exported\n", what, dt->data->name);
        return -1;
    }
    io_landing_init(&kin);
    io_landing_init(&l);
    if (tm.kind == EFFECT_LANDING) {
        gm_spec s;
        trial_model_gm_spec(&tm, &s);
        kin.horiz_sign = s.td.travel_forward ? 1.0 : -1.0;
        gm_run_d(&s, tm.duration_s, on_sample, &kin, NULL);
    }
    for (i = 0; i < rec.n; ++i) {
        io_landing_add_grf(&l, i * rec.dt_s, rec.fz_n[i], rec.fy_n[i]);
        set_cop(&l, l.n - 1, rec.fz_n[i], rec.mfz_nm[i]);
    }
    snprintf(prefix, sizeof prefix, "%s/%s_%s", dir, dt->data->name, what);
    r = kin.n > 0 ? io_landing_write(&kin, prefix, dt->data->name, err, sizeof err) : 0; /* kinematics (and its grf) */
    if (r == 0) {
        r = io_landing_write(&l, prefix, dt->data->name, err, sizeof err); /* the plate's view replaces that grf */
    }
    io_landing_free(&kin);
    io_landing_free(&l);
    if (r != 0) {
        fprintf(stderr, "landing diagnose: %s\n", err);
    }
    return r;
}

int diag_export_opensim(const char *dir, const diag_trial *trials, int n, const diag_result *res)
{
    int i;
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "landing diagnose: %s: %s\n", dir, strerror(errno));
        return -1;
    }
    for (i = 0; i < n; ++i) {
        if (write_measured(dir, &trials[i]) != 0 || write_model(dir, &trials[i], NULL, 0, "base") != 0 ||
            write_model(dir, &trials[i], res->final_uses, res->n_final_uses, "extended") != 0) {
            return -1;
        }
    }
    return 0;
}
