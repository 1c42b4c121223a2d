/*
 * plate_record.c — record the plate-side series of a landing or drop test
 * (plate_record.h); a bridge, compiled once per number type.
 */
#include "plate_record.h"

#include <math.h>
#include <string.h>

#include "core/drop.h"
#include "core/gm.h"
#include "gm_build.h"
#include "plate_reading.h"

#define gm_record LM_NS(gm_record)
#define drop_record LM_NS(drop_record)
#define drop_run LM_NS(drop_run)

/* Σ F_c and Σ F_c·(x_c − x0) over the columns, from the bottom springs'
 * forces of the last evaluation (RK4 stage 3, i.e. near the step's end). */
static void column_moment(const gm_model *m, const gm_data *d, real_t rest_per_col[GM_NC], double x0,
                          double *sum_f, double *sum_fx)
{
    int c;
    *sum_f = 0.0;
    *sum_fx = 0.0;
    for (c = 0; c < GM_NC; ++c) {
        double f = r_to_double(d->work.spring_force[c][0]) + r_to_double(d->work.bottom_force[c]) -
                   r_to_double(rest_per_col[c]);
        *sum_f += f;
        *sum_fx += f * (r_to_double(d->anchor_x_m[c]) - x0);
    }
    (void)m;
}

int gm_record(const gm_spec *spec, double duration_s, sim_record *out)
{
    gm_model model;
    gm_data data;
    real_t rest[GM_NC];
    long n = (long)(duration_s / spec->dt_s + 0.5) + 1;
    long k;
    double x0;
    double ratio = 0.0; /* CoP offset from x0, carried from the step before */
    int c;
    if (n > SIMREC_MAX) {
        n = SIMREC_MAX;
    }
    memset(out, 0, sizeof *out);
    out->dt_s = spec->dt_s;
    out->travel_forward = spec->td.travel_forward;
    out->finite = 1;
    gm_build(spec, &model);
    gm_init(&model, &data);
    x0 = r_to_double(data.q[0]);
    for (c = 0; c < GM_NC; ++c) {
        /* a column's plate force at rest: the weight of its layers */
        real_t w = R_ZERO;
        int i;
        for (i = 0; i < model.mat.n_springs - 1; ++i) {
            w = r_add(&data.num, w, r_mul(&data.num, model.mat_col[c].layer_mass_kg[i], model.gravity_mps2));
        }
        rest[c] = w;
    }
    for (k = 0; k < n; ++k) {
        gm_sample s;
        double sf;
        double sfx;
        gm_step(&model, &data); /* outputs of time t_k, state advanced to t_k + dt */
        gm_to_sample(&data, &s);
        out->fz_n[k] = plate_reading_fz_n(s.grf_vert_n); /* the plate under the resting mat: plate_reading.h */
        /* grf_horiz_n is + in the travel direction; the plate's axis is the facing one */
        out->fy_n[k] = spec->td.travel_forward ? s.grf_horiz_n : -s.grf_horiz_n;
        out->mfz_nm[k] = s.grf_vert_n * ratio;
        out->mat_def_m[k] = s.mat_def_vert_m;
        out->bottomed_out |= s.bottomed_out > 0.5;
        if (!isfinite(s.grf_vert_n) || !isfinite(s.grf_horiz_n) || fabs(s.grf_vert_n) > 1e6) {
            out->finite = 0;
        }
        /* CoP of the columns near t_k + dt, used with the vertical force of
         * the next output (half a step's lag at most in the position) */
        column_moment(&model, &data, rest, x0, &sf, &sfx);
        ratio = (fabs(sf) > 1.0) ? sfx / sf : 0.0;
    }
    out->n = (int)n;
    out->model_flags = data.flags;
    out->num_flags = data.num.flags;
    return out->n;
}

typedef struct drop_rec_ctx {
    sim_record *out;
    long step;
    long decim;
    int cap;
} drop_rec_ctx;

static void drop_trace(void *vctx, double t_s, double plate_vert_n, double plate_horiz_n, double deformation_m,
                       double horiz_deformation_m)
{
    drop_rec_ctx *c = vctx;
    sim_record *r = c->out;
    (void)t_s;
    (void)horiz_deformation_m;
    c->step++;
    if (c->step % c->decim != 0 || r->n >= c->cap) {
        return;
    }
    r->fz_n[r->n] = plate_vert_n;
    r->fy_n[r->n] = plate_horiz_n;
    r->mfz_nm[r->n] = 0.0;
    r->mat_def_m[r->n] = deformation_m;
    if (!isfinite(plate_vert_n) || !isfinite(plate_horiz_n)) {
        r->finite = 0;
    }
    r->n++;
}

int drop_record(const drop_spec *spec, double duration_s, sim_record *out)
{
    drop_spec s = *spec;
    drop_result res;
    drop_rec_ctx ctx;
    double rec_dt;
    memset(out, 0, sizeof *out);
    out->finite = 1;
    out->travel_forward = 1;
    ctx.out = out;
    ctx.step = 0;
    ctx.decim = (long)(1e-4 / spec->dt_s + 0.5);
    if (ctx.decim < 1) {
        ctx.decim = 1;
    }
    rec_dt = (double)ctx.decim * spec->dt_s;
    ctx.cap = (int)(duration_s / rec_dt + 0.5) + 1;
    if (ctx.cap > SIMREC_MAX) {
        ctx.cap = SIMREC_MAX;
    }
    out->dt_s = rec_dt;
    /* sample 0 is the instant of contact: nothing on the plate yet */
    out->n = 1;
    s.t_max_s = duration_s + rec_dt;
    drop_run(&s, &res, drop_trace, &ctx);
    /* a drop that ended early (rebound in free flight) leaves the plate
     * unloaded for the rest of the window: the zeros memset wrote */
    out->n = ctx.cap;
    out->num_flags = res.num_flags;
    return out->n;
}
