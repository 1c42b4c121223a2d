/*
 * score.c — series helpers, eq. 5.1 and the peak-and-timing score (see
 * score.h for the definitions and the readings chosen).
 */
#include "score.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>

/* ------------------------------------------------------------ series */

double score_series_at(const score_series *s, double t_s)
{
    double u;
    int i;
    if (s == NULL || s->y == NULL || s->n < 1 || !(s->dt_s > 0.0) || !isfinite(t_s)) {
        return NAN;
    }
    u = (t_s - s->t0_s) / s->dt_s;
    /* a time within a millionth of a sample of either end is at the end:
     * t0 + j·dt computed by the caller may miss the last sample by an ulp */
    if (u < 0.0 && u > -1e-6) {
        u = 0.0;
    }
    if (u > (double)(s->n - 1) && u < (double)(s->n - 1) + 1e-6) {
        u = (double)(s->n - 1);
    }
    if (!(u >= 0.0 && u <= (double)(s->n - 1))) {
        return NAN;
    }
    i = (int)u;
    if (i >= s->n - 1) {
        return s->y[s->n - 1];
    }
    u -= (double)i;
    return s->y[i] + u * (s->y[i + 1] - s->y[i]);
}

int score_resample(const score_series *src, double t0_s, double dt_s, int n, double *out)
{
    int j;
    if (src == NULL || out == NULL || n < 1 || !(dt_s > 0.0)) {
        return -EINVAL;
    }
    for (j = 0; j < n; ++j) {
        double v = score_series_at(src, t0_s + (double)j * dt_s);
        if (isnan(v)) {
            return -EDOM;
        }
        out[j] = v;
    }
    return 0;
}

int score_resample_at(const double *t_src_s, const double *y_src, int n_src, const double *t_q_s, int n_q,
                      double *out)
{
    int i = 0;
    int j;
    if (t_src_s == NULL || y_src == NULL || t_q_s == NULL || out == NULL || n_src < 1 || n_q < 1) {
        return -EINVAL;
    }
    for (j = 1; j < n_src; ++j) {
        if (!(t_src_s[j] > t_src_s[j - 1])) {
            return -EINVAL;
        }
    }
    for (j = 0; j < n_q; ++j) {
        double t = t_q_s[j];
        if (!(t >= t_src_s[0] && t <= t_src_s[n_src - 1])) {
            return -EDOM;
        }
        if (n_src == 1) {
            out[j] = y_src[0];
            continue;
        }
        /* queries usually increase: walk on from the last interval */
        if (i > 0 && t < t_src_s[i]) {
            i = 0;
        }
        while (i < n_src - 2 && t > t_src_s[i + 1]) {
            i++;
        }
        out[j] = y_src[i] + (t - t_src_s[i]) / (t_src_s[i + 1] - t_src_s[i]) * (y_src[i + 1] - y_src[i]);
    }
    return 0;
}

double score_rms_diff(const double *a, const double *b, int n)
{
    double s = 0.0;
    int i;
    if (a == NULL || b == NULL || n < 1) {
        return NAN;
    }
    for (i = 0; i < n; ++i) {
        double d = a[i] - b[i];
        s += d * d;
    }
    return sqrt(s / n);
}

double score_max(const double *y, int n)
{
    double m;
    int i;
    if (y == NULL || n < 1) {
        return NAN;
    }
    m = y[0];
    for (i = 1; i < n; ++i) {
        if (y[i] > m) {
            m = y[i];
        }
    }
    return m;
}

double score_min(const double *y, int n)
{
    double m;
    int i;
    if (y == NULL || n < 1) {
        return NAN;
    }
    m = y[0];
    for (i = 1; i < n; ++i) {
        if (y[i] < m) {
            m = y[i];
        }
    }
    return m;
}

int score_index_of_peak_abs(const double *y, int n)
{
    int k = 0;
    int i;
    if (y == NULL || n < 1) {
        return -1;
    }
    for (i = 1; i < n; ++i) {
        if (fabs(y[i]) > fabs(y[k])) {
            k = i;
        }
    }
    return k;
}

/* ----------------------------------------------------------- eq. 5.1 */

double score_eq51_combine(double vgrf_pct, double hgrf_pct, double joints_pct, double trunk_deg)
{
    return (vgrf_pct + hgrf_pct + joints_pct + trunk_deg) / 4.0;
}

/* RMS difference as a percentage of scale; NaN when scale is not > 0 */
static double rms_pct(const double *meas, const double *sim, int n, double scale)
{
    if (!(scale > 0.0)) {
        return NAN;
    }
    return score_rms_diff(sim, meas, n) / scale * 100.0;
}

int score_eq51_compute(const score_eq51_input *in, score_eq51 *out)
{
    int j;
    double joint_sum_pct = 0.0;
    double joint_sum_deg = 0.0;
    if (in == NULL || out == NULL || in->n < 1 || in->vgrf_meas_n == NULL || in->vgrf_sim_n == NULL ||
        in->hgrf_meas_n == NULL || in->hgrf_sim_n == NULL || in->trunk_meas_deg == NULL ||
        in->trunk_sim_deg == NULL) {
        return -EINVAL;
    }
    out->vgrf_pct = rms_pct(in->vgrf_meas_n, in->vgrf_sim_n, in->n,
                            fabs(in->vgrf_meas_n[score_index_of_peak_abs(in->vgrf_meas_n, in->n)]));
    out->hgrf_pct = rms_pct(in->hgrf_meas_n, in->hgrf_sim_n, in->n,
                            fabs(in->hgrf_meas_n[score_index_of_peak_abs(in->hgrf_meas_n, in->n)]));
    for (j = 0; j < SCORE_N_JOINTS; ++j) {
        const double *m = in->joint_meas_deg[j];
        const double *s = in->joint_sim_deg[j];
        if (m == NULL || s == NULL) {
            return -EINVAL;
        }
        out->joint_rms_deg[j] = score_rms_diff(s, m, in->n);
        out->joint_pct[j] = rms_pct(m, s, in->n, score_max(m, in->n) - score_min(m, in->n));
        joint_sum_pct += out->joint_pct[j];
        joint_sum_deg += out->joint_rms_deg[j];
    }
    out->joints_pct = joint_sum_pct / SCORE_N_JOINTS;
    out->joints_rms_deg = joint_sum_deg / SCORE_N_JOINTS;
    out->trunk_deg = score_rms_diff(in->trunk_sim_deg, in->trunk_meas_deg, in->n);
    out->score = score_eq51_combine(out->vgrf_pct, out->hgrf_pct, out->joints_pct, out->trunk_deg);
    /* a zero measured peak or a joint that does not move cannot be normalised */
    return isfinite(out->score) ? 0 : -EINVAL;
}

/* --------------------------------------------- peak-and-timing score */

void score_summary_unknown(score_summary *s)
{
    s->peak_vgrf_n = NAN;
    s->peak_vgrf_time_s = NAN;
    s->peak_hgrf_n = NAN;
    s->peak_hgrf_time_s = NAN;
    s->mat_def_vert_m = NAN;
    s->mat_def_horiz_m = NAN;
    s->com_vel_vert_end_mps = NAN;
    s->com_vel_horiz_end_mps = NAN;
}

void score_pt_defaults(score_pt_config *c, double touchdown_speed_mps)
{
    c->weight[SCORE_PT_PEAK_VGRF] = 1.0;
    c->weight[SCORE_PT_TIME_VGRF] = 1.0;
    c->weight[SCORE_PT_PEAK_HGRF] = 1.0;
    c->weight[SCORE_PT_TIME_HGRF] = 1.0;
    c->weight[SCORE_PT_MAT_VERT] = 0.5;
    c->weight[SCORE_PT_MAT_HORIZ] = 0.5;
    c->weight[SCORE_PT_VEL_VERT] = 0.5;
    c->weight[SCORE_PT_VEL_HORIZ] = 0.5;
    c->mat_scale_m = 0.10;
    c->vel_scale_mps = touchdown_speed_mps;
}

/* |sim − meas| / scale × 100, NaN when either is unknown */
static double pct_error(double meas, double sim, double scale)
{
    if (isnan(meas) || isnan(sim) || !(scale > 0.0)) {
        return NAN;
    }
    return fabs(sim - meas) / scale * 100.0;
}

int score_peak_timing(const score_summary *meas, const score_summary *sim, const score_pt_config *c, score_pt *out)
{
    double sum_we = 0.0;
    double sum_w = 0.0;
    int k;
    if (meas == NULL || sim == NULL || c == NULL || out == NULL || !(c->mat_scale_m > 0.0) ||
        !(c->vel_scale_mps > 0.0)) {
        return -EINVAL;
    }
    for (k = 0; k < SCORE_PT_N_ITEMS; ++k) {
        if (!(c->weight[k] > 0.0) || !isfinite(c->weight[k])) {
            return -EINVAL;
        }
    }
    out->error_pct[SCORE_PT_PEAK_VGRF] = pct_error(meas->peak_vgrf_n, sim->peak_vgrf_n, fabs(meas->peak_vgrf_n));
    out->error_pct[SCORE_PT_TIME_VGRF] =
        pct_error(meas->peak_vgrf_time_s, sim->peak_vgrf_time_s, meas->peak_vgrf_time_s);
    out->error_pct[SCORE_PT_PEAK_HGRF] = pct_error(meas->peak_hgrf_n, sim->peak_hgrf_n, fabs(meas->peak_hgrf_n));
    out->error_pct[SCORE_PT_TIME_HGRF] =
        pct_error(meas->peak_hgrf_time_s, sim->peak_hgrf_time_s, meas->peak_hgrf_time_s);
    out->error_pct[SCORE_PT_MAT_VERT] = pct_error(meas->mat_def_vert_m, sim->mat_def_vert_m, c->mat_scale_m);
    out->error_pct[SCORE_PT_MAT_HORIZ] = pct_error(meas->mat_def_horiz_m, sim->mat_def_horiz_m, c->mat_scale_m);
    out->error_pct[SCORE_PT_VEL_VERT] =
        pct_error(meas->com_vel_vert_end_mps, sim->com_vel_vert_end_mps, c->vel_scale_mps);
    out->error_pct[SCORE_PT_VEL_HORIZ] =
        pct_error(meas->com_vel_horiz_end_mps, sim->com_vel_horiz_end_mps, c->vel_scale_mps);
    out->n_items = 0;
    for (k = 0; k < SCORE_PT_N_ITEMS; ++k) {
        if (!isnan(out->error_pct[k])) {
            sum_we += c->weight[k] * out->error_pct[k];
            sum_w += c->weight[k];
            out->n_items++;
        }
    }
    out->score = (out->n_items > 0) ? sum_we / sum_w : NAN;
    return (out->n_items > 0 && isfinite(out->score)) ? 0 : -EINVAL;
}
