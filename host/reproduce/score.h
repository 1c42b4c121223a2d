/*
 * score.h — how well a simulation matches a performance (Chapter 5) and
 * how good a landing is (Chapter 6), as pure functions on time series and
 * summary numbers. Units are in the names: _n newtons, _deg degrees,
 * _m metres, _mps m/s, _s seconds, _nm newton metres, _pct percent.
 *
 * Functions that can fail return 0 or -EINVAL (bad sizes, NULL series, a
 * zero measured peak or joint range) or -EDOM (a resampling time outside
 * the source series).
 */
#ifndef LM_REPRODUCE_SCORE_H
#define LM_REPRODUCE_SCORE_H

/* ---------------------------------------------------------- series --- */

/* A series sampled uniformly: y[i] at t0_s + i·dt_s (force plate 1000 Hz,
 * Vicon 250 Hz, a simulation's output step). */
typedef struct score_series {
    const double *y;
    int n;
    double t0_s;
    double dt_s;
} score_series;

/* y at t_s by linear interpolation; NaN outside [t0, t0 + (n−1)dt]. */
double score_series_at(const score_series *s, double t_s);

/* out[j] = src at t0_s + j·dt_s, j < n, by linear interpolation. -EDOM if
 * a time falls outside src (compare over the span both series cover). */
int score_resample(const score_series *src, double t0_s, double dt_s, int n, double *out);

/* The same for samples at increasing times t_src_s[0..n_src−1], read at
 * t_q_s[0..n_q−1] (a variable-step simulation). */
int score_resample_at(const double *t_src_s, const double *y_src, int n_src, const double *t_q_s, int n_q,
                      double *out);

/* sqrt(mean((a−b)²)) over n samples; NaN for n < 1. */
double score_rms_diff(const double *a, const double *b, int n);

double score_max(const double *y, int n);      /* NaN for n < 1 */
double score_min(const double *y, int n);      /* NaN for n < 1 */
int score_index_of_peak_abs(const double *y, int n); /* first max |y|; -1 for n < 1 */

/* ------------------------------------------------- eq. 5.1 (§5.3.2) ---
 *
 * Score = [ %VGRF + %HGRF + (Σ %joint)/4 + °trunk ] / 4
 *   %VGRF  = RMS(VGRF_sim − VGRF_meas) / pFz × 100, pFz the measured peak
 *   %HGRF  = the same for the horizontal force, pFy = max |HGRF_meas|
 *            (the measured horizontal peaks are negative, Table 4.21)
 *   %joint = RMS(θ_sim − θ_meas) / range × 100 for ankle, knee, hip,
 *            shoulder; range = max − min of the measured angle over the
 *            compared window (our reading of "joint range")
 *   °trunk = RMS trunk-orientation difference in degrees, unnormalised.
 * The joint mean is taken once: Table 5.5 adds up this way (front
 * somersault (16.8 + 12.3 + 6.6 + 4.6)/4 = 10.1, Table 5.3).
 */
enum { SCORE_ANKLE = 0, SCORE_KNEE, SCORE_HIP, SCORE_SHOULDER, SCORE_N_JOINTS };

/* Measured and simulated series on one time base (see score_resample). */
typedef struct score_eq51_input {
    int n;
    const double *vgrf_meas_n;
    const double *vgrf_sim_n;
    const double *hgrf_meas_n;
    const double *hgrf_sim_n;
    const double *joint_meas_deg[SCORE_N_JOINTS];
    const double *joint_sim_deg[SCORE_N_JOINTS];
    const double *trunk_meas_deg;
    const double *trunk_sim_deg;
} score_eq51_input;

typedef struct score_eq51 {
    double vgrf_pct;
    double hgrf_pct;
    double joint_rms_deg[SCORE_N_JOINTS];
    double joint_pct[SCORE_N_JOINTS];
    double joints_pct;      /* (Σ %joint)/4: Table 5.5 "All joints (%)" */
    double joints_rms_deg;  /* mean joint RMS: Table 5.5 "All joints (°)" */
    double trunk_deg;
    double score;           /* eq. 5.1, percent */
} score_eq51;

int score_eq51_compute(const score_eq51_input *in, score_eq51 *out);

/* eq. 5.1 from its four parts (for tables that give the parts). */
double score_eq51_combine(double vgrf_pct, double hgrf_pct, double joints_pct, double trunk_deg);

/* ------------------------------------------- peak-and-timing score ---
 *
 * For performances where only the thesis's summary numbers exist: peaks
 * and times of Table 4.21, mat deformations of Table 5.4, end CoM
 * velocities of Appendix K. NaN in either summary leaves that item out.
 *
 * Every item becomes a percentage error, so the result reads on the same
 * scale as eq. 5.1 (which is a mean of percentages):
 *   peak force   |sim − meas| / |meas| × 100   (as %VGRF is per peak)
 *   peak time    |sim − meas| / meas × 100     (time from touchdown: a
 *                peak 5 ms late on 50 ms costs what a 10 % force error
 *                costs; the thesis dropped peak-only scores because the
 *                optimiser matched peaks shifted in time, Fig. 5.5)
 *   deformation  |sim − meas| / mat_scale_m × 100, mat_scale 0.10 m: not
 *                relative, because a 0.02 m estimate would make 1 cm cost
 *                50 %; 0.10 m makes 1 cm cost 10 points, near the
 *                thesis's own equivalence "1 cm ≈ 1000 N" (§6.2) on
 *                ~8000 N peaks
 *   end velocity |sim − meas| / vel_scale_mps × 100, vel_scale the
 *                touchdown speed: §6.1 weighs 0.1 m/s like 100 N, about
 *                1.2 % of a peak, and 0.1 m/s is 1.2–1.9 % of the
 *                touchdown speeds 5.2–8.3 m/s.
 * Score = Σ w·e / Σ w. Weights: peaks 1, times 1, deformations 0.5 and
 * velocities 0.5 — the last two halved because Table 5.4 gives estimates
 * ("the actual amount of mat deformation is not known", §5.3.4) and the
 * velocities are derived from video kinematics.
 */
typedef struct score_summary {
    double peak_vgrf_n;
    double peak_vgrf_time_s;
    double peak_hgrf_n;          /* signed, as Table 4.21 */
    double peak_hgrf_time_s;
    double mat_def_vert_m;
    double mat_def_horiz_m;
    double com_vel_vert_end_mps;
    double com_vel_horiz_end_mps;
} score_summary;

enum {
    SCORE_PT_PEAK_VGRF = 0,
    SCORE_PT_TIME_VGRF,
    SCORE_PT_PEAK_HGRF,
    SCORE_PT_TIME_HGRF,
    SCORE_PT_MAT_VERT,
    SCORE_PT_MAT_HORIZ,
    SCORE_PT_VEL_VERT,
    SCORE_PT_VEL_HORIZ,
    SCORE_PT_N_ITEMS
};

typedef struct score_pt_config {
    double weight[SCORE_PT_N_ITEMS];
    double mat_scale_m;
    double vel_scale_mps;
} score_pt_config;

typedef struct score_pt {
    double error_pct[SCORE_PT_N_ITEMS]; /* NaN for items left out */
    int n_items;
    double score;                       /* weighted mean, percent */
} score_pt;

/* summary with every field NaN (nothing known) */
void score_summary_unknown(score_summary *s);

/* The weights and scales explained above; touchdown_speed_mps is the
 * resultant CoM speed at touchdown of the skill. */
void score_pt_defaults(score_pt_config *c, double touchdown_speed_mps);

/* -EINVAL when no item is known in both or a scale/weight is not > 0. */
int score_peak_timing(const score_summary *meas, const score_summary *sim, const score_pt_config *c, score_pt *out);

/* ------------------------------------ evaluation penalties (§5.3.3) ---
 *
 * The thesis names these but prints no formula or value. Our choice: a
 * wall of SCORE_EVAL_PENALTY_STEP points — above every eq. 5.1 score of
 * Table 5.3 (10.1–23.9 %) — plus SCORE_EVAL_PENALTY_PER_M per metre of
 * excess, so that an optimiser still sees which way is better.
 */
#define SCORE_EVAL_PENALTY_STEP 100.0
#define SCORE_EVAL_PENALTY_PER_M 1000.0
#define SCORE_EVAL_HORIZ_DEF_LIMIT_M 0.12 /* "20 % larger than found in the experimental data" */
#define SCORE_EVAL_FORCE_ABORT_FACTOR 1.15
#define SCORE_EVAL_ABORT_SCORE 1000.0     /* "would return a high score" (value not printed) */

/* peak vertical mat deformation deeper than the mat (0.20 m, §2.1.2) */
double score_eval_pen_mat_vert(double peak_def_vert_m, double mat_depth_m);
/* peak horizontal mat deformation beyond 0.12 m (magnitude) */
double score_eval_pen_mat_horiz(double peak_def_horiz_m);
/* 1 when |force| exceeds 115 % of |measured peak| of that force in the
 * skill: stop the simulation and score it SCORE_EVAL_ABORT_SCORE. */
int score_eval_force_abort(double force_n, double measured_peak_n);

/* --------------------------------- Chapter 6 scores and penalties ---
 *
 * pen1–pen8 exactly as the MatLab code printed in §6.1–6.2 (each 0 inside
 * its band; the band edges themselves carry no penalty):
 *   pen1 end vertical GRF F: F > 2000 → (F − 2000)^1.3; F < 500 → |500 − F|^1.3
 *   pen2 ankle min a < 60° → (60 − a)²·500
 *   pen3 knee min k < 80° → (80 − k)^1.5·250
 *   pen4 hip min h < 80° → (80 − h)^1.5·250
 *   pen5 CoM vertical velocity at the end |v| > 1.0 → (|v| − 1.0)·10000
 *   pen6 CoM horizontal velocity at the end |v| > 2.0 → (|v| − 2.0)·10000
 *   pen7 peak vertical mat deformation d < 0.08 → |0.08 − d|^1.5·1e7;
 *        d > 0.18 → |d − 0.18|²·1e7
 *   pen8 peak horizontal mat deformation d < 0.01 → |0.02 − d|^1.5·1e7
 *        (sic: 0.02, so pen8 jumps from 0 to 10000 just below 0.01 m);
 *        d > 0.10 → |d − 0.10|²·1e7
 * The deformations are max(matvertdef) and max(mathordef) — signed
 * maxima in the thesis's code. A NaN input gives 0, as MatLab's `if`
 * would: score a failed simulation before asking for its penalties.
 */
double score_pen1_end_force(double end_vgrf_n);
double score_pen2_ankle_min(double ankle_min_deg);
double score_pen3_knee_min(double knee_min_deg);
double score_pen4_hip_min(double hip_min_deg);
double score_pen5_com_vel_vert(double com_vel_vert_end_mps);
double score_pen6_com_vel_horiz(double com_vel_horiz_end_mps);
double score_pen7_mat_def_vert(double peak_mat_def_vert_m);
double score_pen8_mat_def_horiz(double peak_mat_def_horiz_m);

/* What pen1–pen8 look at in one simulation. */
typedef struct score_landing {
    double end_vgrf_n;
    double ankle_min_deg;
    double knee_min_deg;
    double hip_min_deg;
    double com_vel_vert_end_mps;
    double com_vel_horiz_end_mps;
    double peak_mat_def_vert_m;
    double peak_mat_def_horiz_m;
} score_landing;

/* pen[0..7] = pen1..pen8 */
void score_penalties(const score_landing *l, double pen[8]);
/* landing-strategy optimisation (§6.1): pen1 + … + pen6 */
double score_strategy_penalties(const score_landing *l);
/* mat optimisation (§6.2): "the same constraints" + pen7 + pen8 */
double score_mat_penalties(const score_landing *l);

/* S1 = Fz + Fy + penalties with the peak magnitudes (evaluation, front
 * somersault: 7725 + 900 = 8625 N, §6.3). */
double score_s1(double peak_vgrf_n, double peak_hgrf_n, double penalties);
/* S2 = Ts + Tt + penalties, peak shank and thigh bone torques (377 + 266
 * = 643 Nm). */
double score_s2(double peak_shank_torque_nm, double peak_thigh_torque_nm, double penalties);

#endif
