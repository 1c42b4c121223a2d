/*
 * test_muscle.c — the torque-generator elements against hand values: the
 * quintic ramp, the nine-parameter function (torque–velocity, differential
 * activation, torque–angle), and the contractile-component solve of the
 * CC + SEC models, including a simulated isometric and isovelocity test.
 * Fixed-point build (the product), with tolerances stated per check.
 */
#include <math.h>
#include <string.h>

#include "core/muscle.h"
#include "check.h"

/* knee extension, Table 4.9 */
static gm_ninep knee_ext(void)
{
    num_status st = { 0u, 0u };
    gm_ninep f;
    memset(&f, 0, sizeof f);
    f.t0_nm = r_from_double(242.2);
    f.wmax_dps = r_from_double(2000.0);
    f.wc_dps = r_from_double(664.8);
    f.amin = r_from_double(0.9);
    f.m_dps = r_from_double(15.5);
    f.w1_dps = r_from_double(-130.9);
    f.r_per_deg2 = r_from_double(0.00036);
    f.r_long_per_deg2 = r_from_double(0.0002);
    f.opt_deg = r_from_double(127.3);
    f.long_above = 0;
    muscle_ninep_derive(&st, &f);
    return f;
}

static double vt(const gm_ninep *f, double w, double *slope)
{
    num_status st = { 0u, 0u };
    real_t s;
    double t = r_to_double(muscle_velocity_torque(&st, f, r_from_double(w), &s));
    if (slope != NULL) {
        *slope = r_to_double(s);
    }
    return t;
}

static void test_ramp(void)
{
    num_status st = { 0u, 0u };
    gm_ramp r;
    memset(&r, 0, sizeof r); /* delay_s and any later field: 0 */
    TEST_CASE("quintic ramp q(x) = x^3 (6x^2 - 15x + 10): hand values, flat ends, clamped");
    r.start = r_from_double(0.4);
    r.end = r_from_double(1.6);
    r.duration_s = r_from_double(0.1);
    r.inv_duration_per_s = r_from_double(10.0);
    CHECK_NEAR(r_to_double(muscle_ramp_level(&st, &r, r_from_double(0.0))), 0.4, 1e-9);
    /* x = 0.5: q = 0.125 (1.5 - 7.5 + 10) = 0.5 -> 0.4 + 1.2 * 0.5 = 1.0 */
    CHECK_NEAR(r_to_double(muscle_ramp_level(&st, &r, r_from_double(0.05))), 1.0, 1e-8);
    /* x = 0.25: q = 0.015625 (0.375 - 3.75 + 10) = 0.103515625 */
    CHECK_NEAR(r_to_double(muscle_ramp_level(&st, &r, r_from_double(0.025))), 0.4 + 1.2 * 0.103515625, 1e-8);
    CHECK_NEAR(r_to_double(muscle_ramp_level(&st, &r, r_from_double(0.1))), 1.6, 1e-8);
    CHECK_NEAR(r_to_double(muscle_ramp_level(&st, &r, r_from_double(0.3))), 1.6, 1e-8);
    /* a ramp down (flexors) */
    r.start = r_from_double(1.4);
    r.end = r_from_double(0.5);
    CHECK_NEAR(r_to_double(muscle_ramp_level(&st, &r, r_from_double(0.05))), 0.95, 1e-8);
    CHECK(st.flags == 0u);
}

/* the ramp as written before its range analysis (every operation checked) */
static real_t ramp_checked(num_status *st, const gm_ramp *r, real_t t_s)
{
    real_t x = r_clamp(r_mul(st, r_sub(st, t_s, r->delay_s), r->inv_duration_per_s), R_ZERO, R_ONE);
    real_t inner = r_add(st, r_mul(st, x, r_sub(st, r_mul(st, x, RC(6.0)), RC(15.0))), RC(10.0));
    real_t q = r_mul(st, r_mul(st, r_mul(st, x, x), x), inner);
    return r_add(st, r->start, r_mul(st, r_sub(st, r->end, r->start), q));
}

static void test_ramp_bounds(void)
{
    long n;
    long bad = 0;
    TEST_CASE("ramp with unchecked bounded steps == every step checked (value, flags), t over and past the ramp");
    for (n = 0; n < 200000; ++n) {
        num_status s1 = { 0u, 0u };
        num_status s2 = { 0u, 0u };
        gm_ramp r;
        double dur = check_rand_uniform(0.001, 0.5);
        double t = check_rand_uniform(-0.2, 1.2);
        memset(&r, 0, sizeof r);
        r.start = r_from_double(check_rand_uniform(0.0, 2.0));
        r.end = r_from_double(check_rand_uniform(0.0, 2.0));
        r.duration_s = r_from_double(dur);
        r.inv_duration_per_s = r_from_double(1.0 / dur);
        r.delay_s = r_from_double((n & 1) ? check_rand_uniform(0.0, 0.05) : 0.0);
        if (n < 1000) {
            t = (double)n * 1e-4; /* a grid over the first 0.1 s */
        }
        bad += (muscle_ramp_level(&s1, &r, r_from_double(t)) != ramp_checked(&s2, &r, r_from_double(t))) ||
               (s1.flags != s2.flags) || (s2.flags != 0u);
    }
    CHECK_MSG(bad == 0, "%ld of 200000 differ", bad);
}

static void test_velocity(void)
{
    gm_ninep f = knee_ext();
    double slope_c;
    double slope_e;
    TEST_CASE("torque-velocity: T(0) = T0, T(wmax) = 0, hand values, eccentric -> 1.5 T0, slope ratio 4.3");
    /* Tc = 242.2 * 664.8 / 2000 = 80.5073; C = Tc * 2664.8 = 214536.7 */
    CHECK_NEAR(r_to_double(f.tc_nm), 242.2 * 664.8 / 2000.0, 1e-6);
    /* tolerance: the branch divides once (1/den) and multiplies, so C x
     * one ulp of 1/den = 214537 x 2^-32 = 5e-5 N m is the resolution */
    CHECK_NEAR(vt(&f, 0.0, &slope_c), 242.2, 1e-4);
    CHECK_NEAR(vt(&f, 2000.0, NULL), 0.0, 1e-4);
    /* 214536.7 / 864.8 - 80.5073 = 167.5694 */
    CHECK_NEAR(vt(&f, 200.0, NULL), (242.2 * 664.8 / 2000.0) * 2664.8 / 864.8 - 242.2 * 664.8 / 2000.0, 1e-4);
    CHECK_NEAR(vt(&f, -1e6, NULL), 1.5 * 242.2, 0.1);
    (void)vt(&f, -1e-6, &slope_e);
    CHECK_NEAR(slope_e / slope_c, 4.3, 1e-3);
    /* eccentric hand value: we = (0.5/4.3) * 2000 * 664.8 / 2664.8 = 58.018;
     * T(-100) = 363.3 - 121.1 * 58.018 / 158.018 = 318.837 */
    CHECK_NEAR(vt(&f, -100.0, NULL), 363.3 - 121.1 * 58.01797 / 158.01797, 1e-3);
}

static void test_diff_activation(void)
{
    num_status st = { 0u, 0u };
    gm_ninep f = knee_ext();
    double w;
    TEST_CASE("differential activation: a(w1) = (1+amin)/2, amin < a < 1, satisfies its relation");
    CHECK_NEAR(r_to_double(muscle_diff_activation(&st, &f, f.w1_dps, f.amid)), 0.95, 1e-6);
    for (w = -1500.0; w <= 1500.0; w += 100.0) {
        /* cold start: iterate as the model's set-up does */
        real_t a = f.amid;
        int i;
        double ad;
        double lhs;
        double rhs;
        for (i = 0; i < 40; ++i) {
            a = muscle_diff_activation(&st, &f, r_from_double(w), a);
        }
        ad = r_to_double(a);
        /* (w - w1)(1 - a)(a - amin) = m (a - amid) */
        lhs = (w + 130.9) * (1.0 - ad) * (ad - 0.9);
        rhs = 15.5 * (ad - 0.95);
        CHECK_MSG(ad > 0.9 && ad < 1.0, "a(%g) = %g", w, ad);
        CHECK_MSG(fabs(lhs - rhs) < 1e-6, "relation off at w = %g: %g vs %g", w, lhs, rhs);
    }
    /* monotone: faster shortening, more activation */
    {
        real_t a1 = muscle_diff_activation(&st, &f, RC(-500.0), f.amid);
        real_t a2 = muscle_diff_activation(&st, &f, RC(500.0), f.amid);
        int i;
        for (i = 0; i < 40; ++i) {
            a1 = muscle_diff_activation(&st, &f, RC(-500.0), a1);
            a2 = muscle_diff_activation(&st, &f, RC(500.0), a2);
        }
        CHECK(a1 < a2);
    }
    TEST_CASE("omega(a) inverts a(omega)");
    {
        real_t a = RC(0.97);
        real_t dw;
        real_t w_at = muscle_omega_of_a(&st, &f, a, &dw);
        real_t back = f.amid;
        int i;
        for (i = 0; i < 40; ++i) {
            back = muscle_diff_activation(&st, &f, w_at, back);
        }
        CHECK_NEAR(r_to_double(back), 0.97, 1e-7);
        /* dω/da by finite difference */
        {
            real_t dw2;
            double w1v = r_to_double(muscle_omega_of_a(&st, &f, RC(0.9701), &dw2));
            double w0v = r_to_double(muscle_omega_of_a(&st, &f, RC(0.9699), &dw2));
            CHECK_NEAR((w1v - w0v) / 0.0002, r_to_double(dw), 0.01 * fabs(r_to_double(dw)));
        }
    }
}

static void test_angle_factor(void)
{
    num_status st = { 0u, 0u };
    gm_ninep f = knee_ext();
    TEST_CASE("torque-angle factor: 1 at the optimum, r or r_long by side, floored");
    CHECK_NEAR(r_to_double(muscle_angle_factor(&st, &f, RC(127.3), RC(0.1))), 1.0, 1e-9);
    /* 157.3 deg (extended: the extensor is short): 1 - 0.00036 * 900 = 0.676 */
    CHECK_NEAR(r_to_double(muscle_angle_factor(&st, &f, RC(157.3), RC(0.1))), 0.676, 1e-6);
    /* 97.3 deg (flexed: long side): 1 - 0.0002 * 900 = 0.82 */
    CHECK_NEAR(r_to_double(muscle_angle_factor(&st, &f, RC(97.3), RC(0.1))), 0.82, 1e-6);
    /* far out: floored */
    CHECK_NEAR(r_to_double(muscle_angle_factor(&st, &f, RC(227.3), RC(0.1))), 0.1, 1e-9);
}

/* A single CC + SEC unit on a joint driven at a set rate: integrate the CC
 * angle with the solved CC velocity and return the SEC torque at the end. */
static double drive(const gm_ninep *f, double act, double k, double r, double joint0, double joint_rate, double t_end,
                    double *residual_max)
{
    num_status st = { 0u, 0u };
    real_t a_lo;
    real_t a_hi;
    real_t a_zero;
    gm_cc_point at_zero[2];
    gm_cc_branch branch[2];
    gm_muscle_state ms;
    double cc = 360.0 - joint0 - 10.0; /* extensor: 360 = θ + θcc + θsec */
    double dt = 0.0005;
    double t;
    double tsec = 0.0;
    muscle_a_bounds(&st, f, RC(3000.0), &a_lo, &a_hi, &a_zero);
    muscle_cc_branch_of(&st, f, 1, &branch[0]);
    muscle_cc_branch_of(&st, f, -1, &branch[1]);
    muscle_cc_point(&st, f, 1, a_zero, &at_zero[0]);
    muscle_cc_point(&st, f, -1, a_zero, &at_zero[1]);
    ms.a_prev = f->amid;
    {
        muscle_cc_in in0;
        in0.a_lo = a_lo;
        in0.a_hi = a_hi;
        in0.a_zero = a_zero;
        in0.at_zero = at_zero;
        in0.branch = branch;
        in0.fast = 0;
        in0.bound = at_zero; /* (not read while fast = 0) */
        muscle_cc_start(&st, f, &in0, &ms);
    }
    *residual_max = 0.0;
    for (t = 0.0; t < t_end; t += dt) {
        muscle_cc_in in;
        real_t ts;
        real_t res;
        double joint = joint0 + joint_rate * t;
        double w;
        in.activation = r_from_double(act);
        in.cc_angle_deg = r_from_double(cc);
        in.sec_angle_deg = r_from_double(360.0 - joint - cc);
        in.sec_rate_joint_dps = r_from_double(-joint_rate);
        in.sec_k_nm_per_deg = r_from_double(k);
        in.sec_r_nms_per_deg = r_from_double(r);
        in.floor = RC(0.1);
        in.a_lo = a_lo;
        in.a_hi = a_hi;
        in.a_zero = a_zero;
        in.at_zero = at_zero;
        in.branch = branch;
        in.fast = 0;
        in.bound = at_zero; /* (not read while fast = 0) */
        w = r_to_double(muscle_cc_solve(&st, f, &in, &ms, &ts, &res));
        tsec = r_to_double(ts);
        if (t > 0.05 && r_to_double(res) > *residual_max) {
            *residual_max = r_to_double(res);
        }
        cc -= w * dt; /* concentric velocity shortens the CC angle */
    }
    return tsec;
}

static void test_cc_solve(void)
{
    gm_ninep f = knee_ext();
    double res;
    double t;
    double expect;
    double f_ang;
    TEST_CASE("CC+SEC, isometric: the SEC settles at A f(θcc) a(0) T0");
    f.r_per_deg2 = 0;
    f.r_long_per_deg2 = 0; /* no angle dependence: a clean hand value */
    t = drive(&f, 0.8, 22.3, 0.0, 120.0, 0.0, 0.5, &res);
    /* a(0) for knee extension: root of 130.9 (1-a)(a-0.9) = 15.5 (a - 0.95) */
    {
        double lo = 0.9;
        double hi = 1.0;
        int i;
        for (i = 0; i < 200; ++i) {
            double mid = 0.5 * (lo + hi);
            double g = 130.9 * (1 - mid) * (mid - 0.9) - 15.5 * (mid - 0.95);
            if (g > 0) lo = mid; else hi = mid;
        }
        expect = 0.8 * lo * 242.2;
    }
    printf("  isometric SEC torque %.3f N m, expected %.3f; residual %.2e\n", t, expect, res);
    CHECK_NEAR(t, expect, 0.002 * expect);
    CHECK(res < 0.01);
    TEST_CASE("CC+SEC, isovelocity: after the transient the SEC carries A f a(w) T(w) (concentric and eccentric)");
    {
        double w;
        for (w = -300.0; w <= 300.0; w += 150.0) {
            num_status st = { 0u, 0u };
            real_t a = f.amid;
            int i;
            /* extending joint = the extensor shortens: concentric velocity = joint rate */
            t = drive(&f, 1.0, 22.3, 0.0, 60.0, w, 0.3, &res);
            for (i = 0; i < 60; ++i) {
                a = muscle_diff_activation(&st, &f, r_from_double(w), a);
            }
            expect = r_to_double(a) * vt(&f, w, NULL);
            printf("  joint %+5.0f deg/s: SEC %.2f N m, A a(w) T(w) = %.2f\n", w, t, expect);
            CHECK_NEAR(t, expect, 0.005 * expect + 0.05);
        }
    }
    TEST_CASE("CC+SEC with an SEC damper (model 3): same steady state, residual small");
    t = drive(&f, 1.0, 20.2, 0.0202, 60.0, 100.0, 0.3, &res);
    {
        num_status st = { 0u, 0u };
        real_t a = f.amid;
        int i;
        for (i = 0; i < 60; ++i) {
            a = muscle_diff_activation(&st, &f, RC(100.0), a);
        }
        expect = r_to_double(a) * vt(&f, 100.0, NULL);
    }
    CHECK_NEAR(t, expect, 0.005 * expect);
    CHECK_MSG(res < 0.25, "residual %.3g N m", res);
    (void)f_ang;
}

/* ---- the CC solve's guarded form (issue 14, third pass) ---------------- */

/* a muscle's CC solve inputs as gm_derive_consts makes them */
typedef struct cc_setup {
    gm_ninep f;
    gm_cc_point at_zero[2];
    gm_cc_branch branch[2];
    gm_cc_point bound;
    muscle_cc_in in;
} cc_setup;

static void cc_setup_make(cc_setup *c, const gm_ninep *f, double speed, double k, double r, double floor)
{
    num_status st = { 0u, 0u };
    memset(c, 0, sizeof *c);
    c->f = *f;
    muscle_a_bounds(&st, &c->f, r_from_double(speed), &c->in.a_lo, &c->in.a_hi, &c->in.a_zero);
    muscle_cc_branch_of(&st, &c->f, 1, &c->branch[0]);
    muscle_cc_branch_of(&st, &c->f, -1, &c->branch[1]);
    muscle_cc_point(&st, &c->f, 1, c->in.a_zero, &c->at_zero[0]);
    muscle_cc_point(&st, &c->f, -1, c->in.a_zero, &c->at_zero[1]);
    c->in.sec_k_nm_per_deg = r_from_double(k);
    c->in.sec_r_nms_per_deg = r_from_double(r);
    c->in.floor = r_from_double(floor);
    c->in.at_zero = c->at_zero;
    c->in.branch = c->branch;
    c->in.bound = &c->bound;
    c->in.fast = muscle_cc_box_derive(&c->f, &c->in, &c->bound);
}

/* a value for one box coordinate: mostly inside (the edges included),
 * sometimes just beyond the edge or far beyond */
static real_t box_draw(real_t box, int *outside)
{
    double u = check_rand_uniform(0.0, 1.0);
    double sgn = (check_rand64() & 1u) ? 1.0 : -1.0;
    real_t v;
    if (u < 0.25) {
        v = (sgn > 0) ? box : -box; /* the edge */
    } else if (u < 0.80) {
        v = r_from_double(sgn * check_rand_uniform(0.0, r_to_double(box)));
    } else if (u < 0.90) {
        v = (sgn > 0) ? box + 1 : -box - 1; /* one raw step beyond (fixed: 2^-32) */
        *outside = 1;
    } else {
        v = r_from_double(sgn * r_to_double(box) * check_rand_uniform(1.0, 1e5));
        *outside = 1;
    }
#if defined(LM_REAL_DOUBLE)
    if (v == box + 1 || v == -box - 1) {
        v = (sgn > 0) ? box * (1.0 + 1e-15) : -box * (1.0 + 1e-15);
    }
#endif
    return v;
}

static int same_point(const gm_cc_point *a, const gm_cc_point *b)
{
    return a->w_dps == b->w_dps && a->at_nm == b->at_nm && a->dat_nm == b->dat_nm && a->dw_dps == b->dw_dps;
}

/* muscle_cc_solve (guarded) against muscle_cc_solve_checked on inputs at,
 * inside and beyond the box; returns the number that differ in any value,
 * flag or event count, and counts the draws inside / the flagged ones */
static long cc_box_trials(const cc_setup *c, long n, long *inside, long *flagged_out)
{
    long i;
    long bad = 0;
    for (i = 0; i < n; ++i) {
        num_status s1 = { 0u, 0u };
        num_status s2 = { 0u, 0u };
        muscle_cc_in in = c->in;
        gm_muscle_state m1;
        gm_muscle_state m2;
        real_t w1, w2, t1, t2, r1, r2;
        int outside = 0;
        memset(&m1, 0, sizeof m1);
        in.activation = box_draw(MUSCLE_BOX_ACT, &outside);
        in.cc_angle_deg = box_draw(MUSCLE_BOX_ANGLE_DEG, &outside);
        in.sec_angle_deg = box_draw(MUSCLE_BOX_ANGLE_DEG, &outside);
        in.sec_rate_joint_dps = box_draw(MUSCLE_BOX_RATE_DPS, &outside);
        m1.branch = (check_rand64() & 1u) ? 1 : -1;
        m1.a_prev = r_from_double(check_rand_uniform(r_to_double(c->in.a_lo) - 0.05, r_to_double(c->in.a_hi) + 0.05));
        if (i & 1) {
            /* a warm start the solve itself left: a point of its branch */
            num_status s0 = { 0u, 0u };
            real_t a = r_clamp(m1.a_prev, (m1.branch > 0) ? c->in.a_zero : c->in.a_lo,
                               (m1.branch > 0) ? c->in.a_hi : c->in.a_zero);
            muscle_cc_point(&s0, &c->f, m1.branch, a, &m1.at);
        } else {
            m1.at.w_dps = box_draw(c->bound.w_dps, &outside);
            m1.at.at_nm = box_draw(c->bound.at_nm, &outside);
            m1.at.dat_nm = box_draw(c->bound.dat_nm, &outside);
            m1.at.dw_dps = box_draw(c->bound.dw_dps, &outside);
        }
        m2 = m1;
        w1 = muscle_cc_solve(&s1, &c->f, &in, &m1, &t1, &r1);
        w2 = muscle_cc_solve_checked(&s2, &c->f, &in, &m2, &t2, &r2);
        bad += (w1 != w2) || (t1 != t2) || (r1 != r2) || (m1.a_prev != m2.a_prev) || (m1.branch != m2.branch) ||
               !same_point(&m1.at, &m2.at) || (s1.flags != s2.flags) || (s1.events != s2.events);
        *inside += !outside;
        *flagged_out += outside && (s2.flags != 0u);
    }
    return bad;
}

/* every point the solve can compute lies within the derived bounds: the
 * ends of each branch's bracket, a grid and random a in it */
static long cc_bound_trials(const cc_setup *c, long n)
{
    long i;
    long bad = 0;
    for (i = 0; i < n; ++i) {
        int br = (int)(i & 1);
        real_t lo = br ? c->in.a_lo : c->in.a_zero;
        real_t hi = br ? c->in.a_zero : c->in.a_hi;
        real_t a;
        num_status st = { 0u, 0u };
        gm_cc_point p;
        if (i < 4) {
            a = (i < 2) ? lo : hi;
        } else if (i < 2004) {
            a = lo + (hi - lo) / 1000 * (real_t)((i - 4) / 2);
        } else {
            a = r_from_double(check_rand_uniform(r_to_double(lo), r_to_double(hi)));
            a = r_clamp(a, lo, hi);
        }
        muscle_cc_point(&st, &c->f, br ? -1 : 1, a, &p);
        bad += !r_within(p.w_dps, c->bound.w_dps) || !r_within(p.at_nm, c->bound.at_nm) ||
               !r_within(p.dat_nm, c->bound.dat_nm) || !r_within(p.dw_dps, c->bound.dw_dps) || (st.flags != 0u);
    }
    return bad;
}

static void test_cc_box(void)
{
    gm_ninep f = knee_ext();
    cc_setup c;
    long inside = 0;
    long flagged = 0;
    long bad;
    TEST_CASE("CC solve range proof: holds for the knee extensor (model 3 SEC), refused where it cannot hold");
    cc_setup_make(&c, &f, 3000.0, 20.2, 0.0202, 0.1);
    printf("  bounds: |w| %.4g, |aT| %.4g, |d(aT)/da| %.4g, |dw/da| %.4g\n", r_to_double(c.bound.w_dps),
           r_to_double(c.bound.at_nm), r_to_double(c.bound.dat_nm), r_to_double(c.bound.dw_dps));
    CHECK(c.in.fast == 1);
    {
        cc_setup c2;
        cc_setup_make(&c2, &f, 3000.0, 1e6, 0.0202, 0.1); /* K x 4096 deg > 2^28 */
        CHECK(c2.in.fast == 0);
        cc_setup_make(&c2, &f, 3000.0, 20.2, 1e4, 0.1); /* R x 65536 deg/s > 2^28 */
        CHECK(c2.in.fast == 0);
        f.r_per_deg2 = r_from_double(-0.001); /* the angle factor is no longer at most 1 */
        cc_setup_make(&c2, &f, 3000.0, 20.2, 0.0202, 0.1);
        CHECK(c2.in.fast == 0);
        f = knee_ext();
    }
    TEST_CASE("CC solve: every point in the brackets lies within the derived bounds (ends, grid, random)");
    bad = cc_bound_trials(&c, 100000);
    CHECK_MSG(bad == 0, "%ld of 100000 outside", bad);
    TEST_CASE("CC solve guarded == all checked (value, state, flags, events), inputs at, inside, beyond the box");
    bad = cc_box_trials(&c, 200000, &inside, &flagged);
    printf("  %ld of 200000 draws inside the box; %ld beyond it set a flag\n", inside, flagged);
    CHECK_MSG(bad == 0, "%ld of 200000 differ", bad);
    CHECK(inside > 20000);
    CHECK(flagged > 1000);
}

int main(void)
{
    test_ramp();
    test_ramp_bounds();
    test_velocity();
    test_diff_activation();
    test_angle_factor();
    test_cc_solve();
    test_cc_box();
    return test_summary("test_muscle");
}
