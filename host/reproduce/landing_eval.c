/*
 * landing_eval.c — run one landing and score it (see landing_eval.h).
 */
#include "landing_eval.h"

#include <math.h>
#include <string.h>

#include "host/model/gm_run.h"

typedef struct run_ctx {
    landing_eval *le;
    landing_trace *trace;
} run_ctx;

static void on_sample(void *vctx, const gm_sample *s)
{
    run_ctx *c = vctx;
    gm_summary_add(&c->le->sum, s);
    if (s->time_s <= LE_INITIAL_WINDOW_S && s->foot_mat_force_n > c->le->initial_foot_mat_n) {
        c->le->initial_foot_mat_n = s->foot_mat_force_n;
    }
    if (c->trace != NULL && c->trace->n < c->trace->cap) {
        c->trace->s[c->trace->n++] = *s;
    }
}

static double ref_or_nan(const gm_ref *r, int q)
{
    return r->has[q] ? r->v[q] : NAN;
}

void landing_measured_summary(const gm_trial_refs *refs, score_summary *m)
{
    const gm_ref *r = &refs->measured;
    m->peak_vgrf_n = ref_or_nan(r, GQ_PEAK_VGRF);
    m->peak_vgrf_time_s = ref_or_nan(r, GQ_TIME_PEAK_VGRF);
    m->peak_hgrf_n = ref_or_nan(r, GQ_PEAK_HGRF);
    m->peak_hgrf_time_s = ref_or_nan(r, GQ_TIME_PEAK_HGRF);
    m->mat_def_vert_m = ref_or_nan(r, GQ_MAX_DEF_V);
    m->mat_def_horiz_m = ref_or_nan(r, GQ_MAX_DEF_H);
    m->com_vel_vert_end_mps = ref_or_nan(r, GQ_END_VY);
    m->com_vel_horiz_end_mps = ref_or_nan(r, GQ_END_VX);
}

static double below(double v, double limit)
{
    return v < limit ? limit - v : 0.0;
}

long landing_run(const gm_spec *spec, int use_double, const gm_trial_refs *refs, landing_eval *out,
                 landing_trace *trace)
{
    run_ctx c;
    long n;
    const double *v;
    score_summary meas, sim;
    score_pt_config cfg;
    double penalties;
    memset(out, 0, sizeof *out);
    gm_summary_init(&out->sum);
    if (trace != NULL) {
        trace->n = 0;
    }
    c.le = out;
    c.trace = trace;
    n = use_double ? gm_run_d(spec, spec->td.duration_s, on_sample, &c, &out->info)
                   : gm_run_q(spec, spec->td.duration_s, on_sample, &c, &out->info);
    v = out->sum.v;

    /* Chapter 6 */
    out->sl.end_vgrf_n = v[GQ_END_VGRF];
    out->sl.ankle_min_deg = v[GQ_MIN_ANKLE];
    out->sl.knee_min_deg = v[GQ_MIN_KNEE];
    out->sl.hip_min_deg = v[GQ_MIN_HIP];
    out->sl.com_vel_vert_end_mps = v[GQ_END_VY];
    out->sl.com_vel_horiz_end_mps = v[GQ_END_VX];
    out->sl.peak_mat_def_vert_m = v[GQ_MAX_DEF_V];
    out->sl.peak_mat_def_horiz_m = v[GQ_MAX_DEF_H];
    score_penalties(&out->sl, out->pen);
    penalties = score_strategy_penalties(&out->sl);
    out->s1_n = score_s1(fabs(v[GQ_PEAK_VGRF]), fabs(v[GQ_PEAK_HGRF]), penalties);
    out->s2_nm = score_s2(v[GQ_PEAK_SHANK_T], v[GQ_PEAK_THIGH_T], penalties);
    out->s1_mat_n = score_s1(fabs(v[GQ_PEAK_VGRF]), fabs(v[GQ_PEAK_HGRF]), score_mat_penalties(&out->sl));

    /* Chapter 5 */
    if (refs == NULL) {
        out->eval_score = NAN;
        return n;
    }
    landing_measured_summary(refs, &meas);
    sim.peak_vgrf_n = v[GQ_PEAK_VGRF];
    sim.peak_vgrf_time_s = v[GQ_TIME_PEAK_VGRF];
    sim.peak_hgrf_n = v[GQ_PEAK_HGRF];
    sim.peak_hgrf_time_s = v[GQ_TIME_PEAK_HGRF];
    sim.mat_def_vert_m = v[GQ_MAX_DEF_V];
    sim.mat_def_horiz_m = v[GQ_MAX_DEF_H];
    sim.com_vel_vert_end_mps = v[GQ_END_VY];
    sim.com_vel_horiz_end_mps = v[GQ_END_VX];
    score_pt_defaults(&cfg, hypot(spec->td.v_down_mps, spec->td.v_horiz_mps));
    if (score_peak_timing(&meas, &sim, &cfg, &out->pt) != 0) {
        out->eval_score = NAN;
        return n;
    }
    out->eval_pen = score_eval_pen_mat_vert(v[GQ_MAX_DEF_V], spec->mat_depth_m) +
                    score_eval_pen_mat_horiz(v[GQ_MAX_DEF_H]);
    out->angle_pen = LE_ANGLE_PEN_PER_DEG * (below(v[GQ_MIN_ANKLE], 60.0) + below(v[GQ_MIN_KNEE], 80.0) +
                                             below(v[GQ_MIN_HIP], 80.0));
    if (score_eval_force_abort(v[GQ_PEAK_VGRF], meas.peak_vgrf_n) ||
        score_eval_force_abort(v[GQ_PEAK_HGRF], meas.peak_hgrf_n)) {
        double ev = fabs(v[GQ_PEAK_VGRF]) / fabs(meas.peak_vgrf_n);
        double eh = fabs(v[GQ_PEAK_HGRF]) / fabs(meas.peak_hgrf_n);
        double excess = (ev > eh ? ev : eh) - SCORE_EVAL_FORCE_ABORT_FACTOR;
        out->aborted = 1;
        out->eval_score = SCORE_EVAL_ABORT_SCORE + 100.0 * excess;
    } else {
        out->eval_score = out->pt.score + out->eval_pen + out->angle_pen;
    }
    if (out->info.num_flags != 0u || !isfinite(out->eval_score)) {
        /* a saturated fixed-point result is not a landing: never let the
         * optimiser prefer it */
        out->eval_score = NAN;
    }
    return n;
}
