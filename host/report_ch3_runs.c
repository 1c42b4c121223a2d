/*
 * report_ch3_runs.c — the model runs the Chapter 3 report needs beyond
 * those of `landing mat-tables`: model 5 with the horizontal model on
 * every oblique trial (Tables 3.10, 3.12, 3.18), model 4's impactor
 * kinematics on the vertical trials (Tables 3.6, 3.7) and the ±10 %
 * sensitivity of models 1–5 (Table 3.19).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lowpass.h"
#include "mat_data.h"
#include "report_ch3_internal.h"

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

/* the trace of one run: the impactor's deformation and the plate force */
typedef struct trace_buf {
    double *def_m;
    double *plate_n;
    long n;
    long cap;
} trace_buf;

static void trace_cb(void *ctx, double t_s, double plate_vert_n, double plate_horiz_n, double deformation_m,
                     double horiz_deformation_m)
{
    trace_buf *b = ctx;
    (void)t_s;
    (void)plate_horiz_n;
    (void)horiz_deformation_m;
    if (b->n < b->cap) {
        b->def_m[b->n] = deformation_m;
        b->plate_n[b->n] = plate_vert_n;
        b->n++;
    }
}

#define KIN_FS_HZ 1000.0     /* the thesis's video and (probably) force sampling rate */
#define KIN_FC_HZ 20.0       /* its filter cut-off, §3.5.1 */
#define KIN_PAD 200          /* 200 ms of padding each side */

/* The model's plate force and impactor acceleration as the thesis would
 * have measured them: 1 ms block means of the run (fs = 1 kHz), the
 * impactor's upward acceleration from a central second difference of its
 * travel (Q32.32 resolves the travel to 2.3e-10 m; the 1 ms second
 * difference is ~1e-4 m), both low-pass filtered at 20 Hz. Fills the
 * filtered peaks; returns 0 if the run is too short or out of memory. */
static int filtered_peaks(const trace_buf *b, const drop_spec *s, double *peak_plate_n, double *peak_acc_mps2)
{
    long per = (long)(1.0 / (KIN_FS_HZ * s->dt_s) + 0.5);
    int n = (per > 0) ? (int)(b->n / per) : 0;
    double h = per * s->dt_s;
    double *x;
    double *f;
    double *a;
    int k;
    int ok = 0;
    if (n < 3) {
        return 0;
    }
    x = malloc((size_t)n * sizeof *x);
    f = malloc((size_t)n * sizeof *f);
    a = malloc((size_t)n * sizeof *a);
    if (x != NULL && f != NULL && a != NULL) {
        for (k = 0; k < n; ++k) {
            double sx = 0.0;
            double sf = 0.0;
            long j;
            for (j = 0; j < per; ++j) {
                sx += b->def_m[k * per + j];
                sf += b->plate_n[k * per + j];
            }
            x[k] = sx / per;
            f[k] = sf / per;
        }
        for (k = 1; k < n - 1; ++k) {
            a[k] = -(x[k + 1] - 2.0 * x[k] + x[k - 1]) / (h * h); /* travel is downward */
        }
        a[0] = a[1];
        a[n - 1] = a[n - 2];
        if (lowpass2_filtfilt(f, n, KIN_FS_HZ, KIN_FC_HZ, KIN_PAD) == 0 &&
            lowpass2_filtfilt(a, n, KIN_FS_HZ, KIN_FC_HZ, KIN_PAD) == 0) {
            *peak_plate_n = f[0];
            *peak_acc_mps2 = a[0];
            for (k = 1; k < n; ++k) {
                *peak_plate_n = fmax(*peak_plate_n, f[k]);
                *peak_acc_mps2 = fmax(*peak_acc_mps2, a[k]);
            }
            ok = 1;
        }
    }
    free(x);
    free(f);
    free(a);
    return ok;
}

static int kin_runs(rc3_ctx *c)
{
    const rc3_grid *g = &c->g[1];
    drop_spec spec;
    mat_model_info info;
    trace_buf b;
    int r;
    snprintf(c->kin_model, sizeof c->kin_model, "%s", KIN_MODEL);
    if (!mat_data_read_model(&c->models, KIN_MODEL, &spec, &info)) {
        return 0;
    }
    b.cap = (long)(spec.t_max_s / spec.dt_s) + 2;
    b.def_m = malloc((size_t)b.cap * sizeof *b.def_m);
    b.plate_n = malloc((size_t)b.cap * sizeof *b.plate_n);
    if (b.def_m == NULL || b.plate_n == NULL) {
        free(b.def_m);
        free(b.plate_n);
        fprintf(stderr, "landing report-ch3: out of memory\n");
        return 0;
    }
    c->n_kin = 0;
    for (r = 0; r < g->n_rows && r < RC3_MAX_TRIALS; ++r) {
        rc3_kin *k = &c->kin[c->n_kin++];
        drop_result res[2];
        int build;
        snprintf(k->trial, sizeof k->trial, "%s", g->row[r]);
        spec.v_down_mps = g->v[r][C1_V];
        spec.v_horiz_mps = 0.0;
        for (build = 0; build < 2; ++build) {
            b.n = 0;
            if (build == SENS_FIXED) {
                drop_run_q(&spec, &res[build], trace_cb, &b);
                c->res->fixed_flags |= res[build].num_flags;
            } else {
                drop_run_d(&spec, &res[build], trace_cb, &b);
            }
            k->peak_acc_mps2[build] = res[build].peak_top_n / spec.impactor_mass_kg - spec.gravity_mps2;
            k->eff_mass_unfilt_kg[build] =
                res[build].peak_vert_n / (spec.gravity_mps2 + k->peak_acc_mps2[build]) - c->k.eq36_mass_kg;
            if (filtered_peaks(&b, &spec, &k->peak_plate_filt_n[build], &k->peak_acc_filt_mps2[build])) {
                k->eff_mass_kg[build] =
                    k->peak_plate_filt_n[build] / (spec.gravity_mps2 + k->peak_acc_filt_mps2[build]) -
                    c->k.eq36_mass_kg;
            } else {
                k->peak_acc_filt_mps2[build] = NAN;
                k->peak_plate_filt_n[build] = NAN;
                k->eff_mass_kg[build] = NAN;
            }
        }
        c->res->drop_runs++;
    }
    free(b.def_m);
    free(b.plate_n);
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
