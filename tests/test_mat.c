/*
 * test_mat.c — the landing-mat elements against hand values, and physics
 * checks of the drop test (energy, impulse, convergence, fixed vs double).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/mat.h"
#include "host/model/drop_run.h"
#include "host/model/mat_step.h"
#include "check.h"

static mat_spring spring(int law, double k, double r)
{
    mat_spring s;
    s.law = law;
    s.stiffness_n_per_m = r_from_double(k);
    s.damping = r_from_double(r);
    return s;
}

static double f_spring(int law, double k, double r, double z, double zd)
{
    num_status st = { 0u, 0u };
    mat_spring s = spring(law, k, r);
    return r_to_double(mat_spring_force(&st, &s, r_from_double(z), r_from_double(zd)));
}

static double f_horiz(int law, double k1, double k2, double k3, double r, double x, double v)
{
    num_status st = { 0u, 0u };
    mat_horiz h;
    h.law = law;
    h.k1 = r_from_double(k1);
    h.k2 = r_from_double(k2);
    h.k3 = r_from_double(k3);
    h.damping_ns_per_m2 = r_from_double(r);
    return r_to_double(mat_horiz_force(&st, &h, r_from_double(x), r_from_double(v)));
}

static void test_laws(void)
{
    TEST_CASE("spring laws: Hunt-Crossley k z + r z zdot and Kelvin-Voigt k z + r zdot (hand values)");
    /* 1000*0.1 + 10*0.1*2 = 102 ; 1000*0.1 + 10*2 = 120 */
    CHECK_NEAR(f_spring(MAT_LAW_HUNT_CROSSLEY, 1000, 10, 0.1, 2.0), 102.0, 1e-6);
    CHECK_NEAR(f_spring(MAT_LAW_KELVIN_VOIGT, 1000, 10, 0.1, 2.0), 120.0, 1e-6);
    /* thesis model 1 at z = 0.05 m, zdot = 3 m/s: 84183.6*0.05 + 5700*0.05*3 = 4209.18 + 855 */
    CHECK_NEAR(f_spring(MAT_LAW_HUNT_CROSSLEY, 84183.6, 5700, 0.05, 3.0), 5064.18, 1e-4);
    TEST_CASE("spring laws: compression only, never a pull");
    CHECK(f_spring(MAT_LAW_HUNT_CROSSLEY, 1000, 10, -0.01, 5.0) == 0.0);
    CHECK(f_spring(MAT_LAW_KELVIN_VOIGT, 1000, 10, -0.01, 5.0) == 0.0);
    CHECK(f_spring(MAT_LAW_KELVIN_VOIGT, 1000, 10, 0.0, 5.0) == 0.0);
    /* fast release: 1000*0.01 + 100*0.01*(-100) = 10 - 100 < 0 -> 0 */
    CHECK(f_spring(MAT_LAW_HUNT_CROSSLEY, 1000, 100, 0.01, -100.0) == 0.0);

    TEST_CASE("horizontal laws: linear and polynomial, odd and dissipative (hand values)");
    /* -15417*0.01 - 557*1*0.01 = -159.74 */
    CHECK_NEAR(f_horiz(MAT_HLAW_LINEAR, 15417, 0, 0, 557, 0.01, 1.0), -159.74, 1e-5);
    CHECK_NEAR(f_horiz(MAT_HLAW_LINEAR, 15417, 0, 0, 557, -0.01, -1.0), 159.74, 1e-5);
    /* springing back (x < 0, v > 0): elastic +154.17, damper -5.57 opposes v */
    CHECK_NEAR(f_horiz(MAT_HLAW_LINEAR, 15417, 0, 0, 557, -0.01, 1.0), 148.6, 1e-5);
    /* poly at x = 0.02, v = 0: -(5820*0.02^2 + 12805000*0.02^3 + 82e6*0.02^4)
     * = -(2.328 + 102.44 + 13.12) = -117.888 */
    CHECK_NEAR(f_horiz(MAT_HLAW_POLY, 5820, 12805000, 82000000, 1462, 0.02, 0.0), -117.888, 1e-5);
    CHECK_NEAR(f_horiz(MAT_HLAW_POLY, 5820, 12805000, 82000000, 1462, -0.02, 0.0), 117.888, 1e-5);
    CHECK(f_horiz(MAT_HLAW_NONE, 5820, 0, 0, 1462, 0.02, 1.0) == 0.0);
}

static void test_rest_state(void)
{
    num_status st = { 0u, 0u };
    mat_vert m;
    mat_vert_state s;
    real_t f[MAT_MAX_SPRINGS];
    TEST_CASE("mat at rest: static sag z_i = W_above / k_i and forces balance the weights");
    memset(&m, 0, sizeof m);
    m.n_springs = 3;
    m.spring[0] = spring(MAT_LAW_HUNT_CROSSLEY, 928120, 290);
    m.spring[1] = spring(MAT_LAW_HUNT_CROSSLEY, 57530, 430);
    m.spring[2] = spring(MAT_LAW_HUNT_CROSSLEY, 61080, 350);
    m.layer_mass_kg[0] = r_from_double(3.67);
    m.layer_mass_kg[1] = r_from_double(2.44);
    mat_vert_rest_state(&st, &m, r_from_double(9.81), &s);
    /* z0 = (3.67+2.44)*9.81/928120, z1 = 2.44*9.81/57530 */
    CHECK_NEAR(r_to_double(s.disp_m[0]), 6.11 * 9.81 / 928120.0, 1e-9);
    CHECK_NEAR(r_to_double(s.disp_m[1]), 6.11 * 9.81 / 928120.0 + 2.44 * 9.81 / 57530.0, 1e-9);
    mat_vert_spring_forces(&st, &m, &s, s.disp_m[1], R_ZERO, f);
    /* k * (one ulp of z) = 928120 * 2.3e-10 = 2e-4 N is the resolution here */
    CHECK_NEAR(r_to_double(f[0]), 6.11 * 9.81, 1e-3);
    CHECK_NEAR(r_to_double(f[1]), 2.44 * 9.81, 1e-3);
    CHECK(r_to_double(f[2]) == 0.0);
    CHECK(st.flags == 0u);
}

static drop_spec one_spring(double k, double r, double m_kg, double v)
{
    drop_spec s;
    memset(&s, 0, sizeof s);
    s.n_springs = 1;
    s.stiffness_n_per_m[0] = k;
    s.damping[0] = r;
    s.impactor_mass_kg = m_kg;
    s.dt_s = 1e-5;
    s.v_down_mps = v;
    s.t_max_s = 0.2;
    s.plate_zeroed = 1;
    return s;
}

/* trace collector: impulse of the plate force and the last state */
typedef struct impulse_ctx {
    double impulse_ns;
    double last_t;
    int n;
} impulse_ctx;

static void impulse_trace(void *vctx, double t, double fv, double fh, double def, double hdef)
{
    impulse_ctx *c = vctx;
    (void)fh;
    (void)def;
    (void)hdef;
    c->impulse_ns += fv * (t - c->last_t);
    c->last_t = t;
    c->n++;
}

static void test_drop_physics(void)
{
    drop_spec s;
    drop_result rq;
    drop_result rd;
    impulse_ctx ic;
    double w;
    TEST_CASE("undamped spring, no gravity: analytic peak k*v/omega at quarter period");
    s = one_spring(84183.6, 0.0, 24.0, 5.0);
    drop_run_d(&s, &rd, NULL, NULL);
    w = sqrt(84183.6 / 24.0);
    CHECK_NEAR(rd.peak_vert_n, 84183.6 * 5.0 / w, 0.001 * 84183.6 * 5.0 / w);
    CHECK_NEAR(rd.time_to_peak_vert_s, (M_PI / 2.0) / w, 2e-5);
    CHECK_NEAR(rd.max_deformation_m, 5.0 / w, 1e-4);

    TEST_CASE("drop test: plate impulse equals the impactor's change of momentum (no gravity)");
    s = one_spring(84183.6, 5700.0, 24.0, 5.25);
    memset(&ic, 0, sizeof ic);
    drop_run_d(&s, &rd, impulse_trace, &ic);
    {
        /* run again to get the exit velocity from the deformation trace end:
         * with no gravity the impactor leaves at constant speed, so the
         * impulse must be m * (v_in + v_out) with v_out >= 0 and <= v_in */
        double v_out = ic.impulse_ns / 24.0 - 5.25;
        CHECK_MSG(v_out > 0.0 && v_out < 5.25, "v_out %.4f", v_out);
    }
    {
        /* undamped: fully elastic, impulse = 2 m v */
        drop_spec e = one_spring(84183.6, 0.0, 24.0, 5.25);
        memset(&ic, 0, sizeof ic);
        drop_run_d(&e, &rd, impulse_trace, &ic);
        CHECK_NEAR(ic.impulse_ns, 2.0 * 24.0 * 5.25, 0.002 * 2.0 * 24.0 * 5.25);
    }

    TEST_CASE("drop test: step convergence, 10 us vs 1 us within 0.05 % on peak force (model 4)");
    {
        drop_spec m4;
        drop_result a;
        drop_result b;
        double k[3] = { 72075, 1061532, 748625 };
        double r[3] = { 263, 761, 1007 };
        int i;
        memset(&m4, 0, sizeof m4);
        m4.n_springs = 3;
        for (i = 0; i < 3; ++i) {
            m4.stiffness_n_per_m[i] = k[i];
            m4.damping[i] = r[i];
        }
        m4.layer_mass_kg[0] = 3.7;
        m4.layer_mass_kg[1] = 2.4;
        m4.impactor_mass_kg = 24.0;
        m4.gravity_mps2 = 9.81;
        m4.v_down_mps = 5.25;
        m4.t_max_s = 0.1;
        m4.dt_s = 1e-5;
        drop_run_d(&m4, &a, NULL, NULL);
        m4.dt_s = 1e-6;
        drop_run_d(&m4, &b, NULL, NULL);
        CHECK_MSG(fabs(a.peak_vert_n - b.peak_vert_n) / b.peak_vert_n < 5e-4, "%.3f vs %.3f", a.peak_vert_n,
                  b.peak_vert_n);
        CHECK_NEAR(a.time_to_peak_vert_s, b.time_to_peak_vert_s, 2e-5);
        TEST_CASE("drop test: fixed point agrees with double within 0.01 % (model 4, 1 us steps)");
        drop_run_q(&m4, &a, NULL, NULL);
        CHECK_MSG(fabs(a.peak_vert_n - b.peak_vert_n) / b.peak_vert_n < 1e-4, "%.6f vs %.6f", a.peak_vert_n,
                  b.peak_vert_n);
        CHECK_MSG(fabs(a.max_deformation_m - b.max_deformation_m) / b.max_deformation_m < 1e-4, "%.8f vs %.8f",
                  a.max_deformation_m, b.max_deformation_m);
        CHECK(a.num_flags == 0u);
    }

    TEST_CASE("drop test: the fixed build flags (not wraps) an overflowing set-up");
    s = one_spring(2e9, 0.0, 1000.0, 1e4); /* peak v*sqrt(k m) = 1.4e10 N, beyond +-2^31 */
    drop_run_q(&s, &rq, NULL, NULL);
    CHECK(rq.num_flags != 0u);
    CHECK(rq.num_events > 0u);
}

static void count_trace(void *vctx, double t, double fv, double fh, double def, double hdef)
{
    (void)t;
    (void)fv;
    (void)fh;
    (void)def;
    (void)hdef;
    ++*(long *)vctx;
}

/* every reported field of two runs, bit for bit, but `steps` */
static int same_but_steps(const drop_result *a, const drop_result *b)
{
    drop_result x = *a;
    drop_result y = *b;
    x.steps = 0;
    y.steps = 0;
    return memcmp(&x, &y, sizeof x) == 0;
}

/* draw i of the box Chapter 3's annealing searches (k 20 000..400 000 N/m,
 * r 0..20 000) at one of the five trials' speeds, to t_max 0.15 s: a
 * deterministic spread, Weyl sequences in k and r */
static drop_spec annealing_box_draw(int i)
{
    static const double v_mps[] = { 3.2, 4.6, 5.25, 5.75, 6.5 };
    double k = 20000.0 + 380000.0 * fmod(0.5 + 0.6180339887 * i, 1.0);
    double r = 20000.0 * fmod(0.25 + 0.4142135624 * i, 1.0);
    drop_spec s = one_spring(k, r, 24.0, v_mps[i % 5]);
    s.t_max_s = 0.15;
    return s;
}

/* s run twice in one build (fixed: 1): without a trace, where drop_run may
 * stop early, into *cut, and traced to t_max into *full (*traced counts
 * the trace's samples) */
static void run_cut_and_full(const drop_spec *s, int fixed, drop_result *cut, drop_result *full, long *traced)
{
    if (fixed) {
        drop_run_q(s, cut, NULL, NULL);
        drop_run_q(s, full, count_trace, traced);
    } else {
        drop_run_d(s, cut, NULL, NULL);
        drop_run_d(s, full, count_trace, traced);
    }
}

/* The inert tail (drop_run.c tail_is_inert) is not run without a trace; a
 * trace runs to t_max. Over the box Chapter 3's annealing searches (k
 * 20 000..400 000 N/m, r 0..20 000), at the five trials' speeds, plus an
 * oblique drop that drifts back and one with a 769 N offset, in both builds. */
static void test_inert_tail(void)
{
    int i;
    int same = 0;
    int shorter = 0;
    int n = 0;
    TEST_CASE("drop test: stopping once nothing can change gives the full run's results, bit for bit");
    for (i = 0; i < 60; ++i) {
        drop_spec s = annealing_box_draw(i);
        drop_result full;
        drop_result cut;
        long traced = 0;
        s.plate_zeroed = 0;
        if (i == 7) {
            s.v_horiz_mps = -1.5; /* drifts back: vx < 0 */
            s.horiz_law = MAT_HLAW_LINEAR;
            s.horiz_k1 = 15417.0;
            s.horiz_damping = 557.0;
        }
        if (i == 11) {
            s.reported_offset_n = 769.0;
        }
        run_cut_and_full(&s, i % 2, &cut, &full, &traced);
        n++;
        same += same_but_steps(&cut, &full) && full.steps == traced;
        shorter += cut.steps < full.steps && full.separated;
        if (!same_but_steps(&cut, &full)) {
            CHECK_MSG(0, "k %.0f r %.0f v %.2f: peak %.9g/%.9g t %.9g/%.9g def %.9g/%.9g", s.stiffness_n_per_m[0],
                      s.damping[0], s.v_down_mps, cut.peak_vert_n, full.peak_vert_n, cut.time_to_peak_vert_s,
                      full.time_to_peak_vert_s, cut.max_deformation_m, full.max_deformation_m);
        }
    }
    CHECK_MSG(same == n, "%d of %d runs equal", same, n);
    /* the stop must also happen: most of these leave the mat within 0.15 s */
    CHECK_MSG(shorter >= n / 2, "%d of %d runs cut short", shorter, n);
    TEST_CASE("drop test: with gravity or a drift away the tail is run as before");
    {
        drop_spec s = one_spring(84183.6, 5700.0, 24.0, 5.25);
        drop_result cut;
        drop_result full;
        long traced = 0;
        s.v_horiz_mps = 1.0; /* drifting on: the horizontal travel keeps growing */
        drop_run_d(&s, &cut, NULL, NULL);
        drop_run_d(&s, &full, count_trace, &traced);
        CHECK(cut.steps == full.steps && same_but_steps(&cut, &full));
    }
}

/* stop_after_peaks: the four quantities an objective reads and the
 * flags equal the full run's, bit for bit, over the annealing's box */
static void test_peaks_final(void)
{
    int i;
    int same = 0;
    int shorter = 0;
    TEST_CASE("drop test: stopping once the peaks are final keeps them, bit for bit");
    for (i = 0; i < 60; ++i) {
        drop_spec s = annealing_box_draw(i);
        drop_result full;
        drop_result cut;
        long traced = 0;
        int eq;
        if (i == 0) {
            s.damping[0] = 0.0; /* undamped: the peak at the deepest point */
        }
        s.plate_zeroed = (i % 3) == 0;
        s.reported_offset_n = (i % 4) == 1 ? 769.0 : 0.0;
        s.law[0] = (i % 5) == 2 ? MAT_LAW_KELVIN_VOIGT : MAT_LAW_HUNT_CROSSLEY;
        s.stop_after_peaks = 1; /* (a traced run never stops early) */
        run_cut_and_full(&s, i % 2, &cut, &full, &traced);
        eq = cut.peak_vert_n == full.peak_vert_n && cut.time_to_peak_vert_s == full.time_to_peak_vert_s &&
             cut.deformation_at_peak_m == full.deformation_at_peak_m &&
             cut.max_deformation_m == full.max_deformation_m && cut.num_flags == full.num_flags;
        same += eq;
        shorter += 2 * cut.steps < full.steps;
        if (!eq) {
            CHECK_MSG(0, "k %.0f r %.0f v %.2f: peak %.12g/%.12g t %.12g/%.12g def %.12g/%.12g",
                      s.stiffness_n_per_m[0], s.damping[0], s.v_down_mps, cut.peak_vert_n, full.peak_vert_n,
                      cut.time_to_peak_vert_s, full.time_to_peak_vert_s, cut.max_deformation_m, full.max_deformation_m);
        }
    }
    CHECK_MSG(same == 60, "%d of 60 equal", same);
    CHECK_MSG(shorter >= 30, "%d of 60 runs cut to less than half", shorter);
    TEST_CASE("drop test: with gravity the peaks-only stop does not apply");
    {
        drop_spec s = one_spring(84183.6, 5700.0, 24.0, 5.25);
        drop_result a;
        drop_result b;
        s.gravity_mps2 = 9.81;
        drop_run_d(&s, &a, NULL, NULL);
        s.stop_after_peaks = 1;
        drop_run_d(&s, &b, NULL, NULL);
        CHECK(a.steps == b.steps);
    }
}

/* A 10 g layer between two equal undamped springs under a 24 kg
 * impactor at the drop model's 10 us step, with k set for a layer omega dt
 * of w (sqrt(2 k / m) dt = w) */
static drop_spec light_layer(double w)
{
    drop_spec s = one_spring(0.0, 0.0, 24.0, 5.25);
    double m = 0.01;
    double k = 0.5 * m * (w / s.dt_s) * (w / s.dt_s);
    s.n_springs = 2;
    s.stiffness_n_per_m[0] = k;
    s.stiffness_n_per_m[1] = k;
    s.layer_mass_kg[0] = m;
    s.t_max_s = 0.05;
    return s;
}

static void test_step_bound(void)
{
    static const double w[5] = { 1.0, 1.9, 2.1, 2.5, 3.0 };
    int i;
    TEST_CASE("mat_step: a light layer's omega dt; beyond Euler's 2 the drop's numbers are not the model's, below "
              "they are");
    for (i = 0; i < 5; ++i) {
        drop_spec s = light_layer(w[i]);
        mat_step_check c =
            mat_step_worst(s.n_springs, s.law, s.stiffness_n_per_m, s.damping, s.layer_mass_kg, s.dt_s, MAT_STEP_EULER);
        drop_result r;
        drop_result fine;
        char why[300];
        double off;
        int wrong;
        drop_run_d(&s, &r, NULL, NULL);
        s.dt_s /= 10.0; /* the same model at a tenth of the step: omega dt w / 10 */
        drop_run_d(&s, &fine, NULL, NULL);
        off = fabs(r.peak_vert_n - fine.peak_vert_n) / fine.peak_vert_n;
        /* wrong: flagged, not finite, or half as far again as the converged peak */
        wrong = r.num_flags != 0u || !isfinite(r.peak_vert_n) || off > 0.5;
        mat_step_describe(&c, MAT_STEP_EULER, why, sizeof why);
        printf("  omega dt %.2f: layer %d, bound %.4f; peak %.4g N at 10 us, %.4g N at 1 us (%.3g), flags 0x%02x\n",
               w[i], c.layer, c.omega_dt, r.peak_vert_n, fine.peak_vert_n, off, (unsigned)r.num_flags);
        CHECK(c.layer == 0 && fabs(c.omega_dt - w[i]) < 1e-9 * w[i] && c.damping_dt == 0.0);
        CHECK(fine.num_flags == 0u && isfinite(fine.peak_vert_n));
        CHECK_MSG(wrong == (w[i] > 2.0), "omega dt %.2f", w[i]);
        if (!wrong) {
            CHECK_MSG(off < 0.03, "omega dt %.2f: %.3g off the converged peak", w[i], off);
        }
        CHECK((why[0] != '\0') == (w[i] > 2.0));
    }
    {
        static const int law[1] = { 0 };
        mat_step_check none = mat_step_worst(1, law, (const double[]){ 1e5 }, (const double[]){ 0.0 }, NULL, 1e-5,
                                             MAT_STEP_EULER);
        CHECK(none.layer == -1 && none.growth == 0.0);
    }
}

/* the growth a step against the limits known in closed form */
static void test_step_growth(void)
{
    static const int kv[2] = { 1, 1 };
    static const int hc[2] = { 0, 0 };
    double k[2];
    double c[2];
    double m[1] = { 1.0 };
    char why[300];
    mat_step_check r;
    TEST_CASE("mat_step: undamped limits 2 (Euler) and 2 sqrt 2 (RK4); linear damping counts, Hunt-Crossley's not");
    /* omega h = 2 sqrt 2 - 1e-6 and + 1e-6 with h = 1, m = 1: k_total = w^2 */
    k[0] = k[1] = 0.5 * (2.0 * sqrt(2.0) - 1e-6) * (2.0 * sqrt(2.0) - 1e-6);
    c[0] = c[1] = 0.0;
    r = mat_step_worst(2, kv, k, c, m, 1.0, MAT_STEP_RK4);
    CHECK_MSG(r.growth <= 1.0, "%.12f", r.growth);
    k[0] = k[1] = 0.5 * (2.0 * sqrt(2.0) + 1e-6) * (2.0 * sqrt(2.0) + 1e-6);
    r = mat_step_worst(2, kv, k, c, m, 1.0, MAT_STEP_RK4);
    CHECK_MSG(r.growth > 1.0, "%.12f", r.growth);
    k[0] = k[1] = 0.5 * 1.999 * 1.999;
    r = mat_step_worst(2, kv, k, c, m, 1.0, MAT_STEP_EULER);
    mat_step_describe(&r, MAT_STEP_EULER, why, sizeof why);
    CHECK(fabs(r.growth - 1.0) < 1e-9 && why[0] == '\0');
    k[0] = k[1] = 0.5 * 2.001 * 2.001;
    r = mat_step_worst(2, kv, k, c, m, 1.0, MAT_STEP_EULER);
    CHECK(r.growth > 1.01);
    /* a stiff-free, damped layer: RK4's real-axis limit 2.785, Euler's c h / m < 2 */
    k[0] = k[1] = 0.0;
    c[0] = c[1] = 0.5 * 2.7;
    CHECK(mat_step_worst(2, kv, k, c, m, 1.0, MAT_STEP_RK4).growth <= 1.0 + 1e-12); /* (the root 0: neutral) */
    c[0] = c[1] = 0.5 * 2.9;
    CHECK(mat_step_worst(2, kv, k, c, m, 1.0, MAT_STEP_RK4).growth > 1.0);
    c[0] = c[1] = 0.5 * 1.9;
    CHECK(mat_step_worst(2, kv, k, c, m, 1.0, MAT_STEP_EULER).growth <= 1.0 + 1e-12);
    c[0] = c[1] = 0.5 * 2.1;
    CHECK(mat_step_worst(2, kv, k, c, m, 1.0, MAT_STEP_EULER).growth > 1.0);
    r = mat_step_worst(2, hc, k, c, m, 1.0, MAT_STEP_EULER);
    CHECK(r.c_ns_per_m == 0.0 && r.growth <= 1.0 + 1e-12);
}

int main(void)
{
    test_laws();
    test_rest_state();
    test_drop_physics();
    test_inert_tail();
    test_peaks_final();
    test_step_bound();
    test_step_growth();
    return test_summary("test_mat");
}
