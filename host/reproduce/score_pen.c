/*
 * score_pen.c — the Chapter 6 scores S1, S2 and penalties pen1–pen8,
 * transcribed from the MatLab code of §6.1–6.2 (one function each, the
 * thesis's branch conditions and constants unchanged), and the Chapter 5
 * evaluation penalties (§5.3.3). See score.h.
 */
#include "score.h"

#include <math.h>

/* if endforce > 2000: (endforce − 2000)^1.3; if endforce < 500: (abs(500 − endforce))^1.3 */
double score_pen1_end_force(double end_vgrf_n)
{
    if (end_vgrf_n > 2000.0) {
        return pow(end_vgrf_n - 2000.0, 1.3);
    }
    if (end_vgrf_n < 500.0) {
        return pow(fabs(500.0 - end_vgrf_n), 1.3);
    }
    return 0.0;
}

/* if anklemin < 60: (60 − anklemin)^2 × 500 */
double score_pen2_ankle_min(double ankle_min_deg)
{
    if (ankle_min_deg < 60.0) {
        return pow(60.0 - ankle_min_deg, 2.0) * 500.0;
    }
    return 0.0;
}

/* if kneemin < 80: (80 − kneemin)^1.5 × 250 */
double score_pen3_knee_min(double knee_min_deg)
{
    if (knee_min_deg < 80.0) {
        return pow(80.0 - knee_min_deg, 1.5) * 250.0;
    }
    return 0.0;
}

/* if hipmin < 80: (80 − hipmin)^1.5 × 250 */
double score_pen4_hip_min(double hip_min_deg)
{
    if (hip_min_deg < 80.0) {
        return pow(80.0 - hip_min_deg, 1.5) * 250.0;
    }
    return 0.0;
}

/* if cofmvertvel < −1.0 or > 1.0: ((abs(cofmvertvel)) − 1.0) × 10000 */
double score_pen5_com_vel_vert(double com_vel_vert_end_mps)
{
    if (com_vel_vert_end_mps < -1.0 || com_vel_vert_end_mps > 1.0) {
        return (fabs(com_vel_vert_end_mps) - 1.0) * 10000.0;
    }
    return 0.0;
}

/* if cofmhorvel < −2.0 or > 2.0: ((abs(cofmhorvel)) − 2.0) × 10000 */
double score_pen6_com_vel_horiz(double com_vel_horiz_end_mps)
{
    if (com_vel_horiz_end_mps < -2.0 || com_vel_horiz_end_mps > 2.0) {
        return (fabs(com_vel_horiz_end_mps) - 2.0) * 10000.0;
    }
    return 0.0;
}

/* if peakmatdefvert < 0.08: abs(0.08 − d)^1.5 × 1e7; if > 0.18: abs(d − 0.18)^2 × 1e7 */
double score_pen7_mat_def_vert(double peak_mat_def_vert_m)
{
    if (peak_mat_def_vert_m < 0.08) {
        return pow(fabs(0.08 - peak_mat_def_vert_m), 1.5) * 10000000.0;
    }
    if (peak_mat_def_vert_m > 0.18) {
        return pow(fabs(peak_mat_def_vert_m - 0.18), 2.0) * 10000000.0;
    }
    return 0.0;
}

/* if peakmatdefhor < 0.01: abs(0.02 − d)^1.5 × 1e7 (0.02 sic); if > 0.10: abs(d − 0.10)^2 × 1e7 */
double score_pen8_mat_def_horiz(double peak_mat_def_horiz_m)
{
    if (peak_mat_def_horiz_m < 0.01) {
        return pow(fabs(0.02 - peak_mat_def_horiz_m), 1.5) * 10000000.0;
    }
    if (peak_mat_def_horiz_m > 0.10) {
        return pow(fabs(peak_mat_def_horiz_m - 0.10), 2.0) * 10000000.0;
    }
    return 0.0;
}

void score_penalties(const score_landing *l, double pen[8])
{
    pen[0] = score_pen1_end_force(l->end_vgrf_n);
    pen[1] = score_pen2_ankle_min(l->ankle_min_deg);
    pen[2] = score_pen3_knee_min(l->knee_min_deg);
    pen[3] = score_pen4_hip_min(l->hip_min_deg);
    pen[4] = score_pen5_com_vel_vert(l->com_vel_vert_end_mps);
    pen[5] = score_pen6_com_vel_horiz(l->com_vel_horiz_end_mps);
    pen[6] = score_pen7_mat_def_vert(l->peak_mat_def_vert_m);
    pen[7] = score_pen8_mat_def_horiz(l->peak_mat_def_horiz_m);
}

double score_strategy_penalties(const score_landing *l)
{
    double pen[8];
    score_penalties(l, pen);
    return pen[0] + pen[1] + pen[2] + pen[3] + pen[4] + pen[5];
}

double score_mat_penalties(const score_landing *l)
{
    double pen[8];
    score_penalties(l, pen);
    return pen[0] + pen[1] + pen[2] + pen[3] + pen[4] + pen[5] + pen[6] + pen[7];
}

double score_s1(double peak_vgrf_n, double peak_hgrf_n, double penalties)
{
    return fabs(peak_vgrf_n) + fabs(peak_hgrf_n) + penalties;
}

double score_s2(double peak_shank_torque_nm, double peak_thigh_torque_nm, double penalties)
{
    return fabs(peak_shank_torque_nm) + fabs(peak_thigh_torque_nm) + penalties;
}

/* ------------------------------------------------------- Chapter 5 */

static double wall_penalty(double excess_m)
{
    return SCORE_EVAL_PENALTY_STEP + SCORE_EVAL_PENALTY_PER_M * excess_m;
}

double score_eval_pen_mat_vert(double peak_def_vert_m, double mat_depth_m)
{
    if (peak_def_vert_m > mat_depth_m) {
        return wall_penalty(peak_def_vert_m - mat_depth_m);
    }
    return 0.0;
}

double score_eval_pen_mat_horiz(double peak_def_horiz_m)
{
    double d = fabs(peak_def_horiz_m);
    if (d > SCORE_EVAL_HORIZ_DEF_LIMIT_M) {
        return wall_penalty(d - SCORE_EVAL_HORIZ_DEF_LIMIT_M);
    }
    return 0.0;
}

int score_eval_force_abort(double force_n, double measured_peak_n)
{
    return fabs(force_n) > SCORE_EVAL_FORCE_ABORT_FACTOR * fabs(measured_peak_n);
}
