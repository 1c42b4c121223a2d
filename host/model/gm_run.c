/*
 * gm_run.c — run a landing of the core's gymnast–mat model from a gm_spec
 * and read its outputs back in doubles; compiled once per build of the core
 * (gm_run_q / gm_run_d, gm_run.h; the core-typed helpers in gm_build.h).
 */
#include "gm_run.h"

#include <math.h>
#include <stddef.h>

#include "core/gm.h"
#include "core/gm_body.h"
#include "gm_build.h"

#define gm_run LM_NS(gm_run)
#define gm_run_heights LM_NS(gm_run_heights)

static void fnv(uint64_t *h, const void *p, size_t n)
{
    const unsigned char *b = p;
    size_t i;
    for (i = 0; i < n; ++i) {
        *h ^= b[i];
        *h *= 1099511628211ull;
    }
}

uint64_t gm_state_hash(const gm_data *d)
{
    uint64_t h = 14695981039346656037ull; /* FNV-1a 64 offset basis 0xcbf29ce484222325 */
    int i;
    fnv(&h, d->q, sizeof d->q);
    fnv(&h, d->qd, sizeof d->qd);
    fnv(&h, d->wob_pos, sizeof d->wob_pos);
    fnv(&h, d->wob_vel, sizeof d->wob_vel);
    for (i = 0; i < GM_NC; ++i) {
        fnv(&h, d->mat[i].disp_m, sizeof d->mat[i].disp_m);
        fnv(&h, d->mat[i].vel_mps, sizeof d->mat[i].vel_mps);
    }
    fnv(&h, d->anchor_x_m, sizeof d->anchor_x_m);
    for (i = 0; i < GM_NM; ++i) {
        fnv(&h, &d->mus[i].cc_deg, sizeof d->mus[i].cc_deg);
        fnv(&h, &d->mus[i].a_prev, sizeof d->mus[i].a_prev);
    }
    return h;
}

/* each output of core/gm_output_list.h into its double twin */
#define TO_DOUBLE(name, column, format) s->name = r_to_double(o->name);
#define TO_DOUBLE_ARRAY(name, count, columns, format)                                                         \
    for (i = 0; i < (count); ++i) {                                                                         \
        s->name[i] = r_to_double(o->name[i]);                                                               \
    }

void gm_to_sample(const gm_data *d, gm_sample *s)
{
    const gm_outputs *o = &d->out;
    int i;
    GM_OUTPUT_LIST(TO_DOUBLE, TO_DOUBLE_ARRAY)
    s->contact_bits = (int)(s->contact_flags + 0.5);
    s->flags = o->flags;
    s->num_flags = d->num.flags;
    s->lowest_body_y_m = NAN;
    s->lowest_body_point = 0;
}

/* The lowest of the knee, hip, shoulder and elbow at the state in d: the
 * core's own kinematics on a copy (its scratch and flags are the copy's,
 * so the run's bits and flags are untouched). */
static void lowest_body_point(const gm_model *m, const gm_data *d, gm_data *scratch, double *y_m, int *point)
{
    double y[GM_BP_COUNT];
    int i;
    *scratch = *d;
    gm_kinematics(m, scratch);
    y[GM_BP_KNEE] = r_to_double(scratch->work.origin[GM_THIGH].y);
    y[GM_BP_HIP] = r_to_double(scratch->work.origin[GM_TRUNK].y);
    y[GM_BP_SHOULDER] = r_to_double(scratch->work.origin[GM_ARM].y);
    y[GM_BP_ELBOW] = y[GM_BP_SHOULDER] + r_to_double(scratch->work.to_distal[GM_ARM].y); /* the arm body's distal point */
    *point = 0;
    for (i = 1; i < GM_BP_COUNT; ++i) {
        if (y[i] < y[*point]) {
            *point = i;
        }
    }
    *y_m = y[*point];
}

static long run(const gm_spec *spec, double duration_s, gm_sample_fn cb, void *ctx, gm_run_info *info, int heights)
{
    /* on the caller's stack, not static: optimisers run landings on
     * several threads at once */
    gm_model model;
    gm_data data;
    gm_data scratch;
    long n = (long)(duration_s / spec->dt_s + 0.5);
    long k;
    gm_build(spec, &model);
    gm_init(&model, &data);
    for (k = 0; k < n; ++k) {
        double low_y_m = NAN;
        int low_point = 0;
        if (cb != NULL && heights) {
            /* at the state the step starts from, whose time and outputs
             * the sample carries */
            lowest_body_point(&model, &data, &scratch, &low_y_m, &low_point);
        }
        gm_step(&model, &data);
        if (cb != NULL) {
            gm_sample s;
            gm_to_sample(&data, &s);
            s.lowest_body_y_m = low_y_m;
            s.lowest_body_point = low_point;
            cb(ctx, &s);
        }
    }
    if (info != NULL) {
        info->steps = n;
        info->num_flags = data.num.flags;
        info->num_events = data.num.events;
        info->model_flags = data.flags;
        info->state_hash = gm_state_hash(&data);
    }
    return n;
}

long gm_run(const gm_spec *spec, double duration_s, gm_sample_fn cb, void *ctx, gm_run_info *info)
{
    return run(spec, duration_s, cb, ctx, info, 0);
}

long gm_run_heights(const gm_spec *spec, double duration_s, gm_sample_fn cb, void *ctx, gm_run_info *info)
{
    return run(spec, duration_s, cb, ctx, info, 1);
}
