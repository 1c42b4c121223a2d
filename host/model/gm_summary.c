/*
 * gm_summary.c — peaks, minima, end values of a landing (gm_summary.h).
 */
#include "gm_summary.h"

#include <math.h>
#include <string.h>

const char *const gm_quantity_names[GQ_COUNT] = {
    "peak_vgrf_n", "time_peak_vgrf_s", "peak_hgrf_n", "time_peak_hgrf_s", "max_mat_def_vert_m", "max_mat_def_hor_m",
    "end_com_vy_mps", "end_com_vx_mps", "min_ankle_deg", "min_knee_deg", "min_hip_deg",
    "peak_ankle_jrf_n", "peak_knee_jrf_n", "peak_hip_jrf_n", "peak_shank_torque_nm", "peak_thigh_torque_nm",
    "peak_foot_mat_force_n", "end_vgrf_n", "peak_ankle_ext_force_n", "peak_knee_ext_force_n",
    "peak_hip_ext_force_n", "mean_shank_wobble_m", "mean_thigh_wobble_m", "max_trunk_wobble_m"
};

const char *const gm_quantity_labels[GQ_COUNT] = {
    "peak vertical GRF (N)", "time of peak VGRF (s)", "peak horizontal GRF (N, - = braking)",
    "time of peak HGRF (s)", "max vertical mat deformation (m)", "max horizontal mat deformation (m)",
    "CoM vertical velocity at the end (m/s)", "CoM horizontal velocity at the end (m/s, + = travel)",
    "min ankle angle (deg)", "min knee angle (deg)", "min hip angle (deg)",
    "peak ankle joint reaction (N)", "peak knee joint reaction (N)", "peak hip joint reaction (N)",
    "peak mid-shank bending torque (N m)", "peak mid-thigh bending torque (N m)",
    "peak foot-mat force (N)", "vertical GRF at the end (N)", "peak ankle extensor force (N)",
    "peak knee extensor force (N)", "peak hip extensor force (N)", "mean shank soft-tissue displacement (m)",
    "mean thigh soft-tissue displacement (m)", "max trunk soft-tissue displacement (m)"
};

void gm_summary_init(gm_summary *s)
{
    memset(s, 0, sizeof *s);
    s->v[GQ_MIN_ANKLE] = 1e9;
    s->v[GQ_MIN_KNEE] = 1e9;
    s->v[GQ_MIN_HIP] = 1e9;
    s->lowest_body_y_m = INFINITY;
}

const char *const gm_body_point_names[GM_BP_COUNT] = { "knee", "hip", "shoulder", "elbow" };

int gm_summary_body_below_surface(const gm_summary *s) { return s->lowest_body_y_m < 0.0; }

static void peak(double *dst, double v) { if (fabs(v) > fabs(*dst)) *dst = v; }

void gm_summary_add(void *summary, const gm_sample *x)
{
    gm_summary *s = summary;
    int i;
    if (x->grf_vert_n > s->v[GQ_PEAK_VGRF]) {
        s->v[GQ_PEAK_VGRF] = x->grf_vert_n;
        s->v[GQ_TIME_PEAK_VGRF] = x->time_s;
    }
    if (fabs(x->grf_horiz_n) > fabs(s->v[GQ_PEAK_HGRF])) {
        s->v[GQ_PEAK_HGRF] = x->grf_horiz_n;
        s->v[GQ_TIME_PEAK_HGRF] = x->time_s;
    }
    if (x->mat_def_vert_m > s->v[GQ_MAX_DEF_V]) s->v[GQ_MAX_DEF_V] = x->mat_def_vert_m;
    if (x->mat_def_horiz_m > s->v[GQ_MAX_DEF_H]) s->v[GQ_MAX_DEF_H] = x->mat_def_horiz_m;
    s->v[GQ_END_VY] = x->com_vel_mps[1];
    s->v[GQ_END_VX] = x->com_vel_mps[0];
    s->v[GQ_END_VGRF] = x->grf_vert_n;
    if (x->joint_deg[0] < s->v[GQ_MIN_ANKLE]) s->v[GQ_MIN_ANKLE] = x->joint_deg[0];
    if (x->joint_deg[1] < s->v[GQ_MIN_KNEE]) s->v[GQ_MIN_KNEE] = x->joint_deg[1];
    if (x->joint_deg[2] < s->v[GQ_MIN_HIP]) s->v[GQ_MIN_HIP] = x->joint_deg[2];
    for (i = 0; i < 3; ++i) {
        if (x->jrf_n[i] > s->v[GQ_PEAK_ANKLE_JRF + i]) s->v[GQ_PEAK_ANKLE_JRF + i] = x->jrf_n[i];
    }
    if (fabs(x->bone_torque_nm[0]) > s->v[GQ_PEAK_SHANK_T]) s->v[GQ_PEAK_SHANK_T] = fabs(x->bone_torque_nm[0]);
    if (fabs(x->bone_torque_nm[1]) > s->v[GQ_PEAK_THIGH_T]) s->v[GQ_PEAK_THIGH_T] = fabs(x->bone_torque_nm[1]);
    if (x->foot_mat_force_n > s->v[GQ_PEAK_FOOT_MAT]) s->v[GQ_PEAK_FOOT_MAT] = x->foot_mat_force_n;
    peak(&s->v[GQ_PEAK_ANKLE_EXT_F], x->muscle_force_n[0]);
    peak(&s->v[GQ_PEAK_KNEE_EXT_F], x->muscle_force_n[2]);
    peak(&s->v[GQ_PEAK_HIP_EXT_F], x->muscle_force_n[4]);
    for (i = 0; i < 3; ++i) {
        s->wob_sum[i] += x->wobble_disp_m[i];
    }
    if (x->wobble_disp_m[2] > s->v[GQ_MAX_WOBBLE_TRUNK]) s->v[GQ_MAX_WOBBLE_TRUNK] = x->wobble_disp_m[2];
    s->samples++;
    s->v[GQ_MEAN_WOBBLE_SHANK] = s->wob_sum[0] / (double)s->samples;
    s->v[GQ_MEAN_WOBBLE_THIGH] = s->wob_sum[1] / (double)s->samples;
    s->flags |= x->flags;
    s->num_flags |= x->num_flags;
    if (x->lowest_body_y_m < s->lowest_body_y_m) { /* (false for NAN) */
        s->lowest_body_y_m = x->lowest_body_y_m;
        s->lowest_body_point = x->lowest_body_point;
        s->lowest_body_t_s = x->time_s;
    }
}
