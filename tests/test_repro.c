/*
 * test_repro.c — the pieces of `landing reproduce` that decide its
 * numbers: the parameter spaces and their bounds (Tables 5.1/5.2 doubled,
 * widened only to contain Appendix K), writing a point into a spec, the
 * composition of the evaluation and Chapter 6 scores of one landing, the
 * finding verdict rules, and the job runner.
 */
#include <math.h>
#include <pthread.h>
#include <string.h>

#include "host/reproduce/fit_space.h"
#include "host/opt/jobs.h"
#include "host/reproduce/landing_eval.h"
#include "host/reproduce/repro.h"
#include "host/model/touchdown.h"
#include "check.h"

static gm_spec spec;
static gm_trial_refs refs;

static void bounds_from_tables(void)
{
    fit_act_bounds b;
    fit_space s;
    int i;
    TEST_CASE("activation bounds are Tables 5.1/5.2 doubled, widened only to contain Appendix K");
    CHECK(fit_act_bounds_load(NULL, &b) == 0);
    CHECK_NEAR(b.ext_start_lo, 0.10, 0);
    CHECK_NEAR(b.ext_end_hi, 1.00, 0);
    CHECK_NEAR(b.flex_end_hi, 0.25, 0);
    CHECK_NEAR(b.flex_time_lo_s, 0.06, 0);
    CHECK(gm_load(NULL, "front-somersault", 3, &spec, &refs) == 0);
    fit_space_init(&s);
    fit_space_add_activation(&s, &spec, &b);
    CHECK(s.n == 24);
    i = fit_space_find(&s, "knee.ext.start");
    CHECK(i >= 0);
    if (i >= 0) {
        CHECK_NEAR(s.p[i].lower, 0.20, 1e-12); /* 2 x 0.10 */
        CHECK_NEAR(s.p[i].upper, 1.50, 1e-12); /* 2 x 0.75 */
        CHECK(!s.p[i].widened);
        CHECK_NEAR(s.p[i].x0, spec.mus[2].act_start, 0);
    }
    i = fit_space_find(&s, "knee.ext.duration_s"); /* model 3: 0.01 s lower bound */
    CHECK(i >= 0 && fabs(s.p[i].lower - 0.01) < 1e-12 && fabs(s.p[i].upper - 0.50) < 1e-12);
    /* front somersault: Appendix K's hip flexor ends at 0.6 > 2 x 0.25, both
     * times the data's reading of the Flexion column (model.ini) */
    i = fit_space_find(&s, "hip.flex.end");
    CHECK(spec.flexion_scale > 0.0);
    CHECK(i >= 0 && s.p[i].widened && fabs(s.p[i].upper - 0.6 * spec.flexion_scale) < 1e-12 &&
          fabs(s.p[i].lower - 0.1 * spec.flexion_scale) < 1e-12);
    for (i = 0; i < s.n; ++i) {
        CHECK_MSG(s.p[i].lower <= s.p[i].x0 && s.p[i].x0 <= s.p[i].upper, "%s", s.p[i].name);
    }
    {
        gm_spec s1;
        fit_space s2;
        TEST_CASE("model 1's extensor ramp time starts at 0.06 s");
        CHECK(gm_load(NULL, "front-somersault", 1, &s1, &refs) == 0);
        fit_space_init(&s2);
        fit_space_add_activation(&s2, &s1, &b);
        i = fit_space_find(&s2, "ankle.ext.duration_s");
        CHECK(i >= 0 && fabs(s2.p[i].lower - 0.06) < 1e-12);
    }
}

static void apply_point(void)
{
    fit_act_bounds b;
    fit_space s;
    double x[FIT_MAX_PARAMS];
    gm_spec out;
    int i;
    TEST_CASE("a point is written into the right spec fields; touchdown recomputed");
    CHECK(fit_act_bounds_load(NULL, &b) == 0);
    CHECK(gm_load(NULL, "back-somersault", 3, &spec, &refs) == 0);
    gm_touchdown_d(&spec);
    fit_space_init(&s);
    fit_space_add_activation(&s, &spec, &b);
    fit_space_add_touchdown(&s, &spec);
    fit_space_add_mat(&s, &spec, 20.0, 20.0, 1000.0);
    CHECK(s.n == 32);
    fit_space_x0(&s, x);
    fit_space_apply(&s, x, &spec, &out);
    CHECK(memcmp(out.q0, spec.q0, sizeof out.q0) == 0); /* x0 gives the base back */
    x[fit_space_find(&s, "hip.ext.end")] = 1.75;
    x[fit_space_find(&s, "shoulder.flex.duration_s")] = 0.3;
    x[fit_space_find(&s, "td.com_ahead_of_mp_m")] = spec.td.com_ahead_of_mp_m + 0.05;
    x[fit_space_find(&s, "mat.top.c")] = 700.0;
    x[fit_space_find(&s, "mat.bottom.k_n_per_m")] = 1.1e6;
    fit_space_apply(&s, x, &spec, &out);
    CHECK_NEAR(out.mus[4].act_end, 1.75, 0);
    CHECK_NEAR(out.mus[7].act_duration_s, 0.3, 0);
    CHECK_NEAR(out.mat.damping[2], 700.0, 0);           /* spring 2 = top */
    CHECK_NEAR(out.mat.stiffness_n_per_m[0], 1.1e6, 0); /* spring 0 = bottom */
    CHECK(out.q0[6] != spec.q0[6]);                     /* trunk orientation moved with the CoM */
    i = fit_space_find(&s, "mat.top.c");
    CHECK_NEAR(s.p[i].upper, 11.0 * spec.mat.damping[2], 1e-9);
    CHECK_NEAR(s.p[i].lower, 0.8 * spec.mat.damping[2], 1e-9);
}

static void scores_compose(void)
{
    landing_eval q, d;
    double pen_sum = 0.0;
    int i;
    TEST_CASE("one landing's scores are composed as documented");
    CHECK(gm_load(NULL, "back-somersault", 3, &spec, &refs) == 0);
    gm_touchdown_d(&spec);
    landing_run(&spec, 0, &refs, &q, NULL);
    landing_run(&spec, 1, &refs, &d, NULL);
    CHECK(q.info.steps == (long)(spec.td.duration_s / spec.dt_s + 0.5));
    for (i = 0; i < 6; ++i) {
        pen_sum += q.pen[i];
    }
    CHECK_NEAR(q.s1_n, fabs(q.sum.v[GQ_PEAK_VGRF]) + fabs(q.sum.v[GQ_PEAK_HGRF]) + pen_sum, 1e-6);
    CHECK_NEAR(q.s2_nm, q.sum.v[GQ_PEAK_SHANK_T] + q.sum.v[GQ_PEAK_THIGH_T] + pen_sum, 1e-6);
    CHECK_NEAR(q.s1_mat_n, q.s1_n + q.pen[6] + q.pen[7], 1e-6);
    CHECK_NEAR(q.pen[4], score_pen5_com_vel_vert(q.sum.v[GQ_END_VY]), 0);
    if (q.aborted) {
        CHECK(q.eval_score >= SCORE_EVAL_ABORT_SCORE);
    } else {
        CHECK_NEAR(q.eval_score, q.pt.score + q.eval_pen + q.angle_pen, 1e-9);
    }
    /* the starting landing (Appendix K) folds at the hip: every degree below
     * the section 6.1 limits (ankle 60, knee, hip 80) costs the angle term */
    CHECK(q.sum.v[GQ_MIN_HIP] < 80.0);
    CHECK_NEAR(q.angle_pen,
               LE_ANGLE_PEN_PER_DEG * (fmax(60.0 - q.sum.v[GQ_MIN_ANKLE], 0.0) + fmax(80.0 - q.sum.v[GQ_MIN_KNEE], 0.0) +
                                       fmax(80.0 - q.sum.v[GQ_MIN_HIP], 0.0)),
               1e-9);
    CHECK(q.initial_foot_mat_n > 0.0 && q.initial_foot_mat_n <= q.sum.v[GQ_PEAK_FOOT_MAT]);
    TEST_CASE("fixed point and double agree on the scored landing");
    CHECK(fabs(q.sum.v[GQ_PEAK_VGRF] - d.sum.v[GQ_PEAK_VGRF]) < 1e-3 * q.sum.v[GQ_PEAK_VGRF]);
    CHECK(fabs(q.s2_nm - d.s2_nm) < 1e-3 * q.s2_nm);
}

static repro_state st;

static void set_landing(landing_eval *le, double vgrf, double hgrf, double shank, double thigh, double foot0)
{
    memset(le, 0, sizeof *le);
    le->sum.v[GQ_PEAK_VGRF] = vgrf;
    le->sum.v[GQ_PEAK_HGRF] = hgrf;
    le->sum.v[GQ_PEAK_SHANK_T] = shank;
    le->sum.v[GQ_PEAK_THIGH_T] = thigh;
    le->initial_foot_mat_n = foot0;
}

static void findings_rules(void)
{
    int k, t, j;
    TEST_CASE("finding verdicts follow their stated rules");
    memset(&st, 0, sizeof st);
    for (k = 0; k < 2; ++k) {
        int ti = repro_ch6_trial[k];
        set_landing(&st.eval[2][ti].best, 8000, -900, 300, 300, 1000);
        set_landing(&st.ch6.s1[k].best, 7000, -500, 400, 300, 1000);            /* (a) bone up */
        set_landing(&st.ch6.s2[k].best, k == 0 ? 7500 : 8100, -900, 250, 250, 0); /* (b) one skill only */
    }
    set_landing(&st.ch6.damp20_front, 7920, -900, 300, 300, 1100);     /* (c) -1 %: yes */
    st.ch6.mat1000.start.initial_foot_mat_n = 1000;
    st.ch6.mat1000.best.initial_foot_mat_n = 1100;                      /* (d) +10 %: partly */
    for (t = 0; t < 4; ++t) {
        for (j = 0; j < 3; ++j) {
            st.eval[2][t].best.sum.v[GQ_PEAK_ANKLE_JRF + j] = t == 3 ? 13000.0 : 10000.0 + 100.0 * t; /* (e) yes */
        }
    }
    fit_space_init(&st.ch6.mat20[0].space);
    fit_space_add_mat(&st.ch6.mat20[0].space, &spec, 20, 20, 20);
    repro_findings(&st);
    CHECK(strcmp(st.findings[0].reproduced, "yes") == 0);
    CHECK(strcmp(st.findings[1].reproduced, "partly") == 0);
    CHECK(strcmp(st.findings[2].reproduced, "yes") == 0);
    CHECK(strcmp(st.findings[3].reproduced, "partly") == 0);
    CHECK(strcmp(st.findings[4].reproduced, "yes") == 0);
    /* and the other way */
    set_landing(&st.ch6.damp20_front, 8100, -900, 300, 300, 900);
    st.ch6.mat1000.best.initial_foot_mat_n = 900;
    st.eval[2][3].best.sum.v[GQ_PEAK_ANKLE_JRF] = 9000.0;
    st.eval[2][3].best.sum.v[GQ_PEAK_KNEE_JRF] = 9000.0;
    st.eval[2][3].best.sum.v[GQ_PEAK_HIP_JRF] = 9000.0;
    for (k = 0; k < 2; ++k) {
        set_landing(&st.ch6.s1[k].best, 7000, -500, 200, 200, 1000);
        set_landing(&st.ch6.s2[k].best, 9000, -900, 250, 250, 0);
    }
    repro_findings(&st);
    for (k = 0; k < 5; ++k) {
        CHECK_MSG(strcmp(st.findings[k].reproduced, "no") == 0, "finding %s: %s", st.findings[k].id,
                  st.findings[k].reproduced);
    }
    /* the thesis's own Table 5.6 passes rule (e) */
    {
        static const double jrf[4][3] = { { 13107, 8452, 9486 }, { 13550, 10978, 7998 }, { 12234, 7489, 6490 },
                                          { 18237, 10809, 11605 } };
        for (t = 0; t < 4; ++t) {
            for (j = 0; j < 3; ++j) {
                st.eval[2][t].best.sum.v[GQ_PEAK_ANKLE_JRF + j] = jrf[t][j];
            }
        }
        repro_findings(&st);
        CHECK(strcmp(st.findings[4].reproduced, "yes") == 0);
    }
}

static int hits[64];
static pthread_mutex_t hit_lock = PTHREAD_MUTEX_INITIALIZER;

static void count_job(void *ctx, int j)
{
    (void)ctx;
    pthread_mutex_lock(&hit_lock);
    hits[j]++;
    pthread_mutex_unlock(&hit_lock);
}

static void jobs(void)
{
    int threads, j;
    TEST_CASE("every job runs exactly once, on 1, 2 or 5 threads");
    for (threads = 1; threads <= 5; threads += (threads == 1 ? 1 : 3)) {
        memset(hits, 0, sizeof hits);
        CHECK(jobs_run(37, threads, count_job, NULL) == 0);
        for (j = 0; j < 64; ++j) {
            CHECK_MSG(hits[j] == (j < 37), "job %d ran %d times on %d threads", j, hits[j], threads);
        }
    }
}

static void ch3fit_objective(void)
{
    const double measured[RC3_NQ] = { 7054.0, 0.020, 0.107 };
    const double sim[RC3_NQ] = { 7054.0 * 1.10, 0.020 * 0.95, 0.107 * 0.80 };
    const double all[RC3_NQ] = { 1.0, 1.0, 1.0 };
    const double ft[RC3_NQ] = { 1.0, 1.0, 0.0 };
    TEST_CASE("ch3 SA refit objective: weighted squared relative errors (hand values)");
    /* 0.1^2 + 0.05^2 + 0.2^2 = 0.0525; without the deformation 0.0125 */
    CHECK_NEAR(repro_ch3fit_objective(sim, measured, all), 0.0525, 1e-12);
    CHECK_NEAR(repro_ch3fit_objective(sim, measured, ft), 0.0125, 1e-12);
    CHECK_NEAR(repro_ch3fit_objective(measured, measured, all), 0.0, 0.0);
}

int main(void)
{
    ch3fit_objective();
    bounds_from_tables();
    apply_point();
    scores_compose();
    findings_rules();
    jobs();
    return test_summary("test_repro");
}
