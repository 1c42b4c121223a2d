/*
 * test_gm_landings.c — the four vault landings × models 1, 2, 3, driven by
 * the thesis's own activations (Appendix K), as issue 3 accepts them:
 *   - fixed point vs double on the identical algorithm: RMS difference of
 *     the vertical GRF ≤ 0.01 % of its peak (issue 14's bound; issue 3's
 *     was 0.1 %), joint angles within 0.01°, at every step;
 *   - a physically sane landing: no saturation or non-finite value, the
 *     feet on the mat (some contact point loaded at every step from first
 *     contact until the vertical GRF first falls back below 10 % of its
 *     peak), vertical mat deformation below the mat's 0.20 m depth, peak
 *     VGRF of the thesis's order (within a factor 2 of the measured peak),
 *     knees, hips, shoulders and elbows above the mat's surface;
 *   - and a touchdown posture no trial gives (the front somersault with
 *     its trunk 40 deg from the vertical, sole pitched 91 deg) falls
 *     through the mat, and the summary says so.
 * The measured numbers are printed so the test log records them.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "host/model/gm_load.h"
#include "host/model/gm_run.h"
#include "host/model/touchdown.h"
#include "check.h"

#define MAX_STEPS 6000

typedef struct trace {
    gm_sample s[MAX_STEPS];
    int n;
} trace;

static trace tq, td;

static void keep(void *ctx, const gm_sample *s)
{
    trace *t = ctx;
    if (t->n < MAX_STEPS) {
        t->s[t->n++] = *s;
    }
}

static void one(const char *trial, int model)
{
    gm_spec spec;
    gm_trial_refs refs;
    gm_run_info iq, id;
    double ss = 0.0, peak = 0.0, worst_deg = 0.0, max_def = 0.0, lowest_m = INFINITY;
    int i, j, first = -1, unload = -1, gaps = 0, finite = 1;
    char name[128];
    tq.n = td.n = 0;
    snprintf(name, sizeof name, "%s model %d: fixed vs double, RMS dVGRF <= 0.01 %% of peak, joints within 0.01 deg",
             trial, model);
    TEST_CASE(name);
    CHECK(gm_load(NULL, trial, model, &spec, &refs) == 0);
    gm_touchdown_d(&spec);
    gm_run_heights_q(&spec, spec.td.duration_s, keep, &tq, &iq);
    gm_run_d(&spec, spec.td.duration_s, keep, &td, &id);
    CHECK(tq.n == td.n && tq.n > 0);
    for (i = 0; i < tq.n && i < td.n; ++i) {
        double d = tq.s[i].grf_vert_n - td.s[i].grf_vert_n;
        ss += d * d;
        if (td.s[i].grf_vert_n > peak) peak = td.s[i].grf_vert_n;
        for (j = 0; j < 4; ++j) {
            double e = fabs(tq.s[i].joint_deg[j] - td.s[i].joint_deg[j]);
            if (e > worst_deg) worst_deg = e;
        }
        finite &= isfinite(tq.s[i].grf_vert_n) && isfinite(tq.s[i].com_m[1]);
    }
    ss = sqrt(ss / (double)(tq.n > 0 ? tq.n : 1));
    printf("  %s m%d: RMS dVGRF %.3g N = %.5f %% of peak %.0f N; worst joint difference %.2g deg\n", trial, model, ss,
           100.0 * ss / peak, peak, worst_deg);
    CHECK(ss <= 1e-4 * peak);
    CHECK(worst_deg <= 0.01);

    snprintf(name, sizeof name, "%s model %d: sane landing (no saturation, feet on the mat, mat < 0.20 m, VGRF order)",
             trial, model);
    TEST_CASE(name);
    CHECK_MSG(iq.num_flags == 0u, "fixed-point flags 0x%x", iq.num_flags);
    CHECK(finite);
    for (i = 0; i < tq.n; ++i) {
        if (first < 0 && tq.s[i].contact_bits != 0) first = i;
        if (first >= 0 && unload < 0 && tq.s[i].grf_vert_n > 0.5 * peak) unload = -2; /* past the rise */
        if (unload == -2 && tq.s[i].grf_vert_n < 0.1 * peak) unload = i;
        if (tq.s[i].mat_def_vert_m > max_def) max_def = tq.s[i].mat_def_vert_m;
        if (tq.s[i].lowest_body_y_m < lowest_m) lowest_m = tq.s[i].lowest_body_y_m;
    }
    if (unload < 0) unload = tq.n;
    for (i = first; first >= 0 && i < unload; ++i) {
        gaps += tq.s[i].contact_bits == 0;
    }
    printf("  %s m%d: first contact step %d, loaded until step %d of %d, %d steps without contact; max mat "
           "deformation %.4f m; peak VGRF %.0f N (measured %.0f N); knee, hip, shoulder, elbow at least %.3f m "
           "above the mat\n",
           trial, model, first, unload, tq.n, gaps, max_def, peak, refs.measured.v[GQ_PEAK_VGRF], lowest_m);
    CHECK(first >= 0 && first < tq.n / 10);
    CHECK(gaps == 0);
    CHECK(max_def < spec.mat_depth_m);
    CHECK(peak > 0.5 * refs.measured.v[GQ_PEAK_VGRF] && peak < 2.0 * refs.measured.v[GQ_PEAK_VGRF]);
    CHECK(lowest_m > 0.0 && isfinite(lowest_m));
}

static void falls_through(void)
{
    gm_spec spec;
    gm_trial_refs refs;
    gm_summary sum;
    TEST_CASE("front somersault with the trunk 40 deg from the vertical: falls through the mat, and is said to");
    CHECK(gm_load(NULL, "front-somersault", 3, &spec, &refs) == 0);
    spec.td.have_trunk_angle = 1;
    spec.td.trunk_deg = 40.0;
    gm_touchdown_d(&spec);
    gm_summary_init(&sum);
    gm_run_heights_q(&spec, spec.td.duration_s, gm_summary_add, &sum, NULL);
    printf("  lowest: the %s, %.3f m above the mat at t = %.4f s\n", gm_body_point_names[sum.lowest_body_point],
           sum.lowest_body_y_m, sum.lowest_body_t_s);
    CHECK(sum.samples > 0 && gm_summary_body_below_surface(&sum));
}

int main(void)
{
    static const char *const trials[] = GM_TRIAL_NAMES;
    int t, m;
    for (t = 0; t < 4; ++t) {
        for (m = 1; m <= 3; ++m) {
            one(trials[t], m);
        }
    }
    falls_through();
    return test_summary("test_gm_landings");
}
