/*
 * test_score.c — every penalty branch against a value worked out by hand
 * (the arithmetic is in the comments), eq. 5.1 on a small example done by
 * hand, the thesis's own totals where it prints them, resampling, and the
 * peak-and-timing score.
 */
#include <errno.h>
#include <math.h>

#include "host/reproduce/score.h"
#include "check.h"


static void pen1(void)
{
    TEST_CASE("pen1 end force: both branches, band and edges");
    /* 3024 − 2000 = 1024 = 2^10; 1024^1.3 = 2^13 = 8192 */
    CHECK_NEAR(score_pen1_end_force(3024.0), 8192.0, 1e-9);
    /* |500 − 468| = 32 = 2^5; 32^1.3 = 2^6.5 = 64·√2 = 90.50966799187809 */
    CHECK_NEAR(score_pen1_end_force(468.0), 64.0 * sqrt(2.0), 1e-9);
    /* one newton outside either edge: 1^1.3 = 1 */
    CHECK_NEAR(score_pen1_end_force(2001.0), 1.0, 1e-12);
    CHECK_NEAR(score_pen1_end_force(499.0), 1.0, 1e-12);
    /* the edges and the band: 0 */
    CHECK(score_pen1_end_force(2000.0) == 0.0);
    CHECK(score_pen1_end_force(500.0) == 0.0);
    CHECK(score_pen1_end_force(1200.0) == 0.0);
}

static void pen2_to_4(void)
{
    TEST_CASE("pen2–pen4 joint minima: below the limit and at/above it");
    /* ankle: (60 − 50)² · 500 = 100 · 500 = 50000; (60 − 59)² · 500 = 500 */
    CHECK_NEAR(score_pen2_ankle_min(50.0), 50000.0, 1e-9);
    CHECK_NEAR(score_pen2_ankle_min(59.0), 500.0, 1e-9);
    CHECK(score_pen2_ankle_min(60.0) == 0.0);
    CHECK(score_pen2_ankle_min(75.0) == 0.0);
    /* knee: (80 − 71)^1.5 · 250 = 9^1.5 · 250 = 27 · 250 = 6750; (80 − 79)^1.5 · 250 = 250 */
    CHECK_NEAR(score_pen3_knee_min(71.0), 6750.0, 1e-9);
    CHECK_NEAR(score_pen3_knee_min(79.0), 250.0, 1e-9);
    CHECK(score_pen3_knee_min(80.0) == 0.0);
    CHECK(score_pen3_knee_min(140.0) == 0.0);
    /* hip: (80 − 76)^1.5 · 250 = 4^1.5 · 250 = 8 · 250 = 2000 */
    CHECK_NEAR(score_pen4_hip_min(76.0), 2000.0, 1e-9);
    CHECK(score_pen4_hip_min(80.0) == 0.0);
    CHECK(score_pen4_hip_min(120.0) == 0.0);
}

static void pen5_6(void)
{
    TEST_CASE("pen5–pen6 end CoM velocities: both signs, edges, band");
    /* (|−1.5| − 1.0) · 10000 = 5000; (1.25 − 1.0) · 10000 = 2500 */
    CHECK_NEAR(score_pen5_com_vel_vert(-1.5), 5000.0, 1e-9);
    CHECK_NEAR(score_pen5_com_vel_vert(1.25), 2500.0, 1e-9);
    CHECK(score_pen5_com_vel_vert(-1.0) == 0.0);
    CHECK(score_pen5_com_vel_vert(1.0) == 0.0);
    CHECK(score_pen5_com_vel_vert(0.3) == 0.0);
    /* (|−2.5| − 2.0) · 10000 = 5000; (3.0 − 2.0) · 10000 = 10000 */
    CHECK_NEAR(score_pen6_com_vel_horiz(-2.5), 5000.0, 1e-9);
    CHECK_NEAR(score_pen6_com_vel_horiz(3.0), 10000.0, 1e-9);
    CHECK(score_pen6_com_vel_horiz(-2.0) == 0.0);
    CHECK(score_pen6_com_vel_horiz(2.0) == 0.0);
    CHECK(score_pen6_com_vel_horiz(-1.9) == 0.0);
}

static void pen7_8(void)
{
    double just_below = nextafter(0.01, 0.0);
    TEST_CASE("pen7–pen8 mat deformations: both branches, edges, pen8's 0.02 (sic)");
    /* |0.08 − 0.04|^1.5 · 1e7 = 0.04 · √0.04 · 1e7 = 0.04 · 0.2 · 1e7 = 80000 */
    CHECK_NEAR(score_pen7_mat_def_vert(0.04), 80000.0, 1e-6);
    /* |0.08 − 0.07|^1.5 · 1e7 = 0.01 · 0.1 · 1e7 = 10000 */
    CHECK_NEAR(score_pen7_mat_def_vert(0.07), 10000.0, 1e-6);
    /* |0.19 − 0.18|² · 1e7 = 1e-4 · 1e7 = 1000 */
    CHECK_NEAR(score_pen7_mat_def_vert(0.19), 1000.0, 1e-6);
    CHECK(score_pen7_mat_def_vert(0.08) == 0.0);
    CHECK(score_pen7_mat_def_vert(0.18) == 0.0);
    CHECK(score_pen7_mat_def_vert(0.12) == 0.0);
    /* |0.02 − 0|^1.5 · 1e7 = 0.02 · √0.02 · 1e7 = 0.02 · 0.14142135624 · 1e7 = 28284.271247 */
    CHECK_NEAR(score_pen8_mat_def_horiz(0.0), 0.02 * sqrt(0.02) * 1e7, 1e-6);
    CHECK_NEAR(score_pen8_mat_def_horiz(0.0), 28284.2712474619, 1e-6);
    /* |0.02 − 0.009|^1.5 · 1e7 = 0.011 · √0.011 · 1e7 = 0.011 · 0.104880885 · 1e7 = 11536.897 */
    CHECK_NEAR(score_pen8_mat_def_horiz(0.009), 11536.897329871668, 1e-6);
    /* the printed 0.02: just below the 0.01 edge the penalty is already
     * |0.02 − 0.01|^1.5 · 1e7 = 0.001 · 1e7 = 10000, at 0.01 it is 0 */
    CHECK_NEAR(score_pen8_mat_def_horiz(just_below), 10000.0, 1e-6);
    CHECK(score_pen8_mat_def_horiz(0.01) == 0.0);
    /* |0.11 − 0.10|² · 1e7 = 1000 */
    CHECK_NEAR(score_pen8_mat_def_horiz(0.11), 1000.0, 1e-6);
    CHECK(score_pen8_mat_def_horiz(0.10) == 0.0);
    CHECK(score_pen8_mat_def_horiz(0.06) == 0.0);
}

static void penalty_sums(void)
{
    score_landing l;
    double pen[8];
    int i;
    TEST_CASE("penalty sets: strategy = pen1..pen6, mat = pen1..pen8");
    l.end_vgrf_n = 3024.0;          /* pen1 = 8192 */
    l.ankle_min_deg = 59.0;         /* pen2 = 500 */
    l.knee_min_deg = 95.0;          /* pen3 = 0 */
    l.hip_min_deg = 90.0;           /* pen4 = 0 */
    l.com_vel_vert_end_mps = -1.5;  /* pen5 = 5000 */
    l.com_vel_horiz_end_mps = 1.0;  /* pen6 = 0 */
    l.peak_mat_def_vert_m = 0.12;   /* pen7 = 0 */
    l.peak_mat_def_horiz_m = 0.11;  /* pen8 = 1000 */
    score_penalties(&l, pen);
    CHECK_NEAR(pen[0], 8192.0, 1e-9);
    CHECK_NEAR(pen[1], 500.0, 1e-9);
    CHECK_NEAR(pen[4], 5000.0, 1e-9);
    CHECK_NEAR(pen[7], 1000.0, 1e-6);
    for (i = 0; i < 8; ++i) {
        if (i != 0 && i != 1 && i != 4 && i != 7) {
            CHECK(pen[i] == 0.0);
        }
    }
    /* 8192 + 500 + 5000 = 13692; + 1000 = 14692 */
    CHECK_NEAR(score_strategy_penalties(&l), 13692.0, 1e-6);
    CHECK_NEAR(score_mat_penalties(&l), 14692.0, 1e-6);
}

static void s1_s2_thesis(void)
{
    TEST_CASE("S1/S2: the thesis's own totals (§6.3)");
    /* front somersault evaluation: 7725 N + 900 N = 8625 N; 377 + 266 = 643 Nm */
    CHECK_NEAR(score_s1(7725.0, 900.0, 0.0), 8625.0, 1e-9);
    CHECK_NEAR(score_s1(7725.0, -900.0, 0.0), 8625.0, 1e-9); /* sign of Fy irrelevant */
    CHECK_NEAR(score_s2(377.0, 266.0, 0.0), 643.0, 1e-9);
    /* back somersault mat optimisation: 7219 + 801 + 2859 = 10879 ("10880 N");
     * its evaluation 7304 + 831 + 2859 = 10994 */
    CHECK_NEAR(score_s1(7219.0, 801.0, 2859.0), 10879.0, 1e-9);
    CHECK_NEAR(score_s1(7304.0, 831.0, 2859.0), 10994.0, 1e-9);
    /* back landing strategy: 6667 + 759 + 0.15 + 23.07 = 7449.22 ("7450 N") */
    CHECK_NEAR(score_s1(6667.0, 759.0, 0.15 + 23.07), 7450.0, 1.0);
    /* its ankle penalty 23.07 "equivalent to 0.21° below the limit":
     * 500 · 0.2148² = 23.0695 */
    CHECK_NEAR(score_pen2_ankle_min(60.0 - 0.2148), 23.07, 0.01);
}

static void eval_penalties(void)
{
    TEST_CASE("Chapter 5 penalties: mat depth, 0.12 m horizontal, 115 % abort");
    /* 100 + 1000 · (0.22 − 0.20) = 120 */
    CHECK_NEAR(score_eval_pen_mat_vert(0.22, 0.20), 120.0, 1e-9);
    CHECK(score_eval_pen_mat_vert(0.20, 0.20) == 0.0);
    CHECK(score_eval_pen_mat_vert(0.15, 0.20) == 0.0);
    /* |−0.15| = 0.15: 100 + 1000 · 0.03 = 130 */
    CHECK_NEAR(score_eval_pen_mat_horiz(-0.15), 130.0, 1e-9);
    CHECK_NEAR(score_eval_pen_mat_horiz(0.13), 110.0, 1e-9);
    CHECK(score_eval_pen_mat_horiz(0.12) == 0.0);
    CHECK(score_eval_pen_mat_horiz(-0.06) == 0.0);
    /* 1.15 · 8107 = 9323.05 (back somersault VGRF, Table 4.21) */
    CHECK(score_eval_force_abort(9324.0, 8107.0) == 1);
    CHECK(score_eval_force_abort(9323.0, 8107.0) == 0);
    /* 1.15 · |−1395| = 1604.25 (its HGRF) */
    CHECK(score_eval_force_abort(-1605.0, -1395.0) == 1);
    CHECK(score_eval_force_abort(-1604.0, -1395.0) == 0);
    CHECK(SCORE_EVAL_ABORT_SCORE > SCORE_EVAL_PENALTY_STEP);
}

static void eq51_hand(void)
{
    /* four samples on one time base */
    static const double vm[4] = { 0, 1000, 2000, 1000 };
    static const double vs[4] = { 0, 1100, 1800, 1000 };
    static const double hm[4] = { 0, -200, -400, -100 };
    static const double hs[4] = { 0, -200, -300, -100 };
    static const double am[4] = { 100, 90, 80, 70 };
    static const double as[4] = { 102, 88, 80, 70 };
    static const double km[4] = { 160, 140, 120, 100 };
    static const double ks[4] = { 163, 143, 123, 103 };
    static const double pm[4] = { 150, 140, 130, 120 };
    static const double sm[4] = { 60, 70, 80, 90 };
    static const double ss[4] = { 60, 70, 80, 96 };
    static const double tm[4] = { 10, 20, 30, 40 };
    static const double ts[4] = { 12, 22, 32, 42 };
    static const double flat[4] = { 90, 90, 90, 90 };
    score_eq51_input in;
    score_eq51 e;
    TEST_CASE("eq. 5.1 on a hand-computed example");
    in.n = 4;
    in.vgrf_meas_n = vm;
    in.vgrf_sim_n = vs;
    in.hgrf_meas_n = hm;
    in.hgrf_sim_n = hs;
    in.joint_meas_deg[SCORE_ANKLE] = am;
    in.joint_sim_deg[SCORE_ANKLE] = as;
    in.joint_meas_deg[SCORE_KNEE] = km;
    in.joint_sim_deg[SCORE_KNEE] = ks;
    in.joint_meas_deg[SCORE_HIP] = pm;
    in.joint_sim_deg[SCORE_HIP] = pm;
    in.joint_meas_deg[SCORE_SHOULDER] = sm;
    in.joint_sim_deg[SCORE_SHOULDER] = ss;
    in.trunk_meas_deg = tm;
    in.trunk_sim_deg = ts;
    CHECK(score_eq51_compute(&in, &e) == 0);
    /* VGRF: differences 0, 100, −200, 0 → mean square (1e4 + 4e4)/4 = 12500,
     * RMS 111.8034; peak 2000 → 5.590170 % */
    CHECK_NEAR(e.vgrf_pct, sqrt(12500.0) / 2000.0 * 100.0, 1e-9);
    CHECK_NEAR(e.vgrf_pct, 5.5901699437, 1e-9);
    /* HGRF: differences 0, 0, 100, 0 → mean square 2500, RMS 50; peak |−400| → 12.5 % */
    CHECK_NEAR(e.hgrf_pct, 12.5, 1e-9);
    /* ankle: 2, −2, 0, 0 → RMS √2 = 1.414214°, range 30° → 4.714045 % */
    CHECK_NEAR(e.joint_rms_deg[SCORE_ANKLE], sqrt(2.0), 1e-12);
    CHECK_NEAR(e.joint_pct[SCORE_ANKLE], sqrt(2.0) / 30.0 * 100.0, 1e-9);
    /* knee: all +3 → RMS 3°, range 60° → 5 %; hip identical → 0 % */
    CHECK_NEAR(e.joint_pct[SCORE_KNEE], 5.0, 1e-9);
    CHECK_NEAR(e.joint_pct[SCORE_HIP], 0.0, 1e-12);
    /* shoulder: 0, 0, 0, 6 → mean square 9, RMS 3°, range 30° → 10 % */
    CHECK_NEAR(e.joint_pct[SCORE_SHOULDER], 10.0, 1e-9);
    /* joints: (4.714045 + 5 + 0 + 10)/4 = 4.928511 %; (1.414214 + 3 + 0 + 3)/4 = 1.853553° */
    CHECK_NEAR(e.joints_pct, 4.928511301977579, 1e-9);
    CHECK_NEAR(e.joints_rms_deg, (sqrt(2.0) + 6.0) / 4.0, 1e-12);
    /* trunk: all +2 → 2° */
    CHECK_NEAR(e.trunk_deg, 2.0, 1e-12);
    /* (5.590170 + 12.5 + 4.928511 + 2)/4 = 25.018681/4 = 6.254670 */
    CHECK_NEAR(e.score, 6.254670311431763, 1e-9);
    /* a joint that does not move cannot be normalised by its range */
    in.joint_meas_deg[SCORE_HIP] = flat;
    CHECK(score_eq51_compute(&in, &e) == -EINVAL);
    in.joint_meas_deg[SCORE_HIP] = pm;
    in.n = 0;
    CHECK(score_eq51_compute(&in, &e) == -EINVAL);
}

static void eq51_table55(void)
{
    TEST_CASE("eq. 5.1 from Table 5.5's parts gives Table 5.3's model-3 scores");
    /* (VGRF + HGRF + all joints % + trunk °)/4 */
    CHECK_NEAR(score_eq51_combine(16.8, 12.3, 6.6, 4.6), 10.1, 0.05);  /* 40.3/4 = 10.075 */
    CHECK_NEAR(score_eq51_combine(12.1, 36.1, 15.7, 0.8), 16.2, 0.05); /* 64.7/4 = 16.175 */
    CHECK_NEAR(score_eq51_combine(22.4, 29.6, 15.7, 1.1), 17.2, 0.05); /* 68.8/4 = 17.2 */
    CHECK_NEAR(score_eq51_combine(25.8, 25.4, 34.3, 9.1), 23.6, 0.06); /* 94.6/4 = 23.65 */
}

static void series(void)
{
    /* y = i² sampled at 250 Hz (4 ms) */
    static const double y250[5] = { 0, 1, 4, 9, 16 };
    static const double t_src[4] = { 0.0, 0.001, 0.003, 0.007 };
    static const double y_src[4] = { 10, 20, 0, 40 };
    static const double t_q[4] = { 0.0005, 0.002, 0.005, 0.007 };
    static const double d[3] = { 1, -3, 2 };
    static const double z[3] = { 0, 0, 0 };
    score_series s;
    double out[17];
    int j;
    TEST_CASE("series: linear interpolation, resampling 250 → 1000 Hz, RMS, extremes");
    s.y = y250;
    s.n = 5;
    s.t0_s = 0.0;
    s.dt_s = 0.004;
    /* t = 5 ms lies 1/4 of the way from sample 1 (1) to sample 2 (4): 1.75;
     * t = 6 ms half-way: 2.5 */
    CHECK_NEAR(score_series_at(&s, 0.005), 1.75, 1e-12);
    CHECK_NEAR(score_series_at(&s, 0.006), 2.5, 1e-12);
    CHECK(isnan(score_series_at(&s, 0.0161)));
    CHECK(isnan(score_series_at(&s, -0.001)));
    CHECK(score_resample(&s, 0.0, 0.001, 17, out) == 0); /* 0..16 ms at 1 kHz */
    CHECK_NEAR(out[4], 1.0, 1e-12);
    CHECK_NEAR(out[10], 6.5, 1e-12); /* 10 ms: half-way 4 → 9 */
    CHECK_NEAR(out[16], 16.0, 1e-12);
    for (j = 0; j < 17; ++j) {
        CHECK(out[j] >= 0.0 && out[j] <= 16.0);
    }
    CHECK(score_resample(&s, 0.0, 0.001, 18, out) == -EDOM); /* 17 ms is past the end */
    /* variable steps: 0.5 ms → 15; 2 ms → 10; 5 ms → 20; 7 ms → 40 */
    CHECK(score_resample_at(t_src, y_src, 4, t_q, 4, out) == 0);
    CHECK_NEAR(out[0], 15.0, 1e-12);
    CHECK_NEAR(out[1], 10.0, 1e-12);
    CHECK_NEAR(out[2], 20.0, 1e-12);
    CHECK_NEAR(out[3], 40.0, 1e-12);
    CHECK(score_resample_at(t_q, y_src, 4, t_src, 4, out) == -EDOM); /* 0 s precedes 0.5 ms */
    /* RMS of (1, −3, 2) = √(14/3) = 2.160247 */
    CHECK_NEAR(score_rms_diff(d, z, 3), sqrt(14.0 / 3.0), 1e-12);
    CHECK(score_max(d, 3) == 2.0 && score_min(d, 3) == -3.0);
    CHECK(score_index_of_peak_abs(d, 3) == 1);
    CHECK(isnan(score_rms_diff(d, z, 0)));
}

static void peak_timing(void)
{
    score_summary meas;
    score_summary sim;
    score_pt_config c;
    score_pt pt;
    TEST_CASE("peak-and-timing score on a hand-computed example");
    score_summary_unknown(&meas);
    score_summary_unknown(&sim);
    meas.peak_vgrf_n = 8107.0;         /* back somersault, Table 4.21 */
    meas.peak_vgrf_time_s = 0.052;
    meas.peak_hgrf_n = -1395.0;
    meas.peak_hgrf_time_s = 0.058;
    meas.mat_def_vert_m = 0.15;        /* Table 5.4 */
    meas.mat_def_horiz_m = 0.06;
    meas.com_vel_vert_end_mps = -0.5;  /* made-up end velocities */
    meas.com_vel_horiz_end_mps = 0.5;
    sim.peak_vgrf_n = 8107.0 * 1.1;    /* 10 % high */
    sim.peak_vgrf_time_s = 0.0572;     /* 5.2 ms late on 52 ms: 10 % */
    sim.peak_hgrf_n = -1395.0 * 0.8;   /* 20 % low */
    sim.peak_hgrf_time_s = 0.058;      /* 0 % */
    sim.mat_def_vert_m = 0.16;         /* 0.01 m / 0.10 m scale: 10 % */
    /* sim.mat_def_horiz_m unknown: left out */
    sim.com_vel_vert_end_mps = -0.3;   /* 0.2 / 5.0: 4 % */
    sim.com_vel_horiz_end_mps = 0.75;  /* 0.25 / 5.0: 5 % */
    score_pt_defaults(&c, 5.0);
    CHECK(score_peak_timing(&meas, &sim, &c, &pt) == 0);
    CHECK(pt.n_items == 7);
    CHECK(isnan(pt.error_pct[SCORE_PT_MAT_HORIZ]));
    CHECK_NEAR(pt.error_pct[SCORE_PT_PEAK_VGRF], 10.0, 1e-9);
    CHECK_NEAR(pt.error_pct[SCORE_PT_TIME_VGRF], 10.0, 1e-9);
    CHECK_NEAR(pt.error_pct[SCORE_PT_PEAK_HGRF], 20.0, 1e-9);
    CHECK_NEAR(pt.error_pct[SCORE_PT_TIME_HGRF], 0.0, 1e-9);
    CHECK_NEAR(pt.error_pct[SCORE_PT_MAT_VERT], 10.0, 1e-9);
    CHECK_NEAR(pt.error_pct[SCORE_PT_VEL_VERT], 4.0, 1e-9);
    CHECK_NEAR(pt.error_pct[SCORE_PT_VEL_HORIZ], 5.0, 1e-9);
    /* Σ w·e = 10 + 10 + 20 + 0 + 0.5·10 + 0.5·4 + 0.5·5 = 49.5;
     * Σ w = 4 + 0.5 + 0.5 + 0.5 = 5.5; 49.5/5.5 = 9.0 */
    CHECK_NEAR(pt.score, 9.0, 1e-9);
    score_summary_unknown(&sim);
    CHECK(score_peak_timing(&meas, &sim, &c, &pt) == -EINVAL);
    c.vel_scale_mps = 0.0;
    CHECK(score_peak_timing(&meas, &meas, &c, &pt) == -EINVAL);
}

int main(void)
{
    (void)check_rand_uniform;
    pen1();
    pen2_to_4();
    pen5_6();
    pen7_8();
    penalty_sums();
    s1_s2_thesis();
    eval_penalties();
    eq51_hand();
    eq51_table55();
    series();
    peak_timing();
    return test_summary("test_score");
}
