/*
 * gm_spec.h — the gymnast–mat model as the harness describes it: plain
 * doubles in the thesis's units, read from data/ (gm_load.c), turned into
 * the core's gm_model in either number type by the bridge (gm_build.c).
 */
#ifndef LM_MODEL_GM_SPEC_H
#define LM_MODEL_GM_SPEC_H

#include <stdint.h>

#include "core/gm_output_list.h"

#define GM_SPEC_NM 8
#define GM_SPEC_NJ 4

typedef struct gm_spec_segment {
    double mass_kg;
    double inertia_kgm2;
    double length_m;
    double com_from_proximal_m; /* thesis: proximal = nearer the hip */
} gm_spec_segment;

typedef struct gm_spec_wobble {
    double mass_kg;
    double inertia_kgm2;
    double com_from_proximal_m;
    double stiffness_n_per_m3;
    double damping_ns_per_m;
} gm_spec_wobble;

typedef struct gm_spec_ninep {
    double t0_nm, wmax_dps, wc_dps, amin, m_dps, w1_dps;
    double r_joint_per_deg2, opt_joint_deg;   /* Tables 4.9 / 4.10 */
    double r_muscle_per_deg2, opt_muscle_deg; /* Tables 4.15 / 4.16 */
    double r_long_joint_per_deg2, r_long_muscle_per_deg2; /* §5.2.3 adjusted curvature where
                                                            the muscle is long (= r if not given) */
} gm_spec_ninep;

typedef struct gm_spec_muscle {
    char name[24];
    gm_spec_ninep fn;
    double sec_rot_nm_per_deg; /* model 2 (Appendix F, both limbs) */
    double sec_lin_n_per_m;    /* model 3 (Appendix F, both legs) */
    double moment_arm_m;       /* Table 4.13 / Appendix J */
    int lumped_in_model3;      /* shoulder stays rotational (§4.1.3) */
    double act_start, act_end, act_duration_s; /* the run's activation ramp (0–2 scale) */
} gm_spec_muscle;

typedef struct gm_spec_mat {
    int n_springs;
    int law[4];
    double stiffness_n_per_m[4];
    double damping[4];
    double layer_mass_kg[3];
    int horiz_law; /* 1 linear, 2 poly */
    double horiz_k1, horiz_k2, horiz_k3, horiz_damping;
} gm_spec_mat;

typedef struct gm_spec_touchdown {
    char name[64];
    char skill[96];
    int travel_forward;         /* 1 forward (the way the gymnast faces), 0 backward */
    double v_down_mps, v_horiz_mps;
    double shoulder_deg, hip_deg, knee_deg, ankle_deg, mp_deg, elbow_deg;
    double shoulder_dps, hip_dps, knee_dps, ankle_dps; /* + extending */
    double mp_dps;
    int have_trunk_angle;       /* else: from the foot pitch, or the CoM offset */
    int have_shank_angle;
    double shank_deg;           /* shank to the vertical at touchdown, + knee ahead of the ankle */
    int have_foot_pitch;
    double foot_pitch_deg;      /* sole to the horizontal at touchdown, + toes down */
    double trunk_deg;           /* to the vertical, + leaning forward */
    double com_ahead_of_mp_m;
    double angular_momentum_kgm2ps; /* about the CoM, + = rotating forward (in the facing sense) */
    double duration_s;
} gm_spec_touchdown;

/* Optional physics that the thesis model leaves out (core/gm_extra.h; the
 * missing-effect workflow's effects set these, host/effect_*.c). All zero
 * = off = the thesis model, bit for bit. */
typedef struct gm_spec_series {
    int on;
    int has_pad;
    double c1_n_per_mm, c3_n_per_mm3, c5_n_per_mm5, c7_n_per_mm7; /* pad P(x), x in mm */
    double damping_n_s_per_mm2;                                   /* pad damper C x xdot */
    double max_mm;
    double compliance_mm_per_n;
} gm_spec_series;

typedef struct gm_spec_extra {
    double joint_damping_nms_per_rad[GM_SPEC_NJ]; /* ankle, knee, hip, shoulder */
    gm_spec_series series[3];                     /* heel, MP, toe tip */
    double activation_delay_s;                    /* every muscle's ramp starts this late */
} gm_spec_extra;

typedef struct gm_spec {
    int actuator_model;        /* 1, 2, 3 */
    double dt_s;
    double gravity_mps2;
    int gravity_on, damping_on, muscles_on, contact_on, wobble_on;
    gm_spec_segment toes, foot, shank, thigh, trunk, upper_arm, forearm;
    double foot_heel_to_mp_m, ankle_from_heel_m, ankle_height_m, foot_com_height_m;
    double shoulder_from_hip_m;
    gm_spec_wobble wob_shank, wob_thigh, wob_trunk;
    double mp_stiffness_nm_per_rad, mp_damping_nms_per_rad;
    gm_spec_muscle mus[GM_SPEC_NM]; /* ankle ext, ankle flex, knee ext, knee flex, hip ext, hip flex, sh ext, sh flex */
    double angle_factor_floor;
    double cc_speed_limit_dps;
    double sec_damping_time_s;  /* model 3: SEC damping = k × this (not given in the thesis) */
    double flexion_scale;       /* the flexor ramps are Appendix K's "Flexion" column × this
                                   (data/gymnast/model.ini says which reading) */
    gm_spec_mat mat;
    double contact_vert_share[3];  /* heel, MP, toe */
    double contact_horiz_share[3];
    double friction_coeff;
    double mat_depth_m, bottom_onset_m, bottom_n_per_m;
    double limit_min_deg[5], limit_max_deg[5], limit_k_nm_per_deg[5], limit_c_nms_per_deg[5];
    double limit_c_max_nms_per_deg[5]; /* the max stop's damper (= limit_c_nms_per_deg unless given) */
    int limits_on;
    int plate_zeroed;
    double hold_nm_per_rad, hold_nms_per_rad; /* tests: posture-holding springs (0 normally) */
    gm_spec_touchdown td;
    /* computed by gm_touchdown() from td */
    double q0[8];
    double qd0[8];
    double mp_rest_deg;
    gm_spec_extra extra;       /* optional physics, zero = off */
} gm_spec;

/* one traced step, in doubles: the outputs of core/gm_output_list.h, then
 * what the harness derives from them */
#define GM_SAMPLE_FIELD(name, column, format) double name;
#define GM_SAMPLE_ARRAY(name, count, columns, format) double name[count];
typedef struct gm_sample {
    GM_OUTPUT_LIST(GM_SAMPLE_FIELD, GM_SAMPLE_ARRAY)
    int contact_bits;          /* contact_flags as bits */
    uint32_t flags;            /* GM_F_* */
    uint32_t num_flags;        /* sticky fixed-point flags so far */
    /* the lowest of the body's points away from the foot (enum
     * gm_body_point) after the step, in m above the mat's undeformed
     * surface: the model has contact only under the foot, so a knee, hip,
     * shoulder or elbow below it is a landing the model does not hold
     * (gm_run fills it; NAN where not computed) */
    double lowest_body_y_m;
    int lowest_body_point;
} gm_sample;

enum gm_body_point { GM_BP_KNEE = 0, GM_BP_HIP, GM_BP_SHOULDER, GM_BP_ELBOW, GM_BP_COUNT };
extern const char *const gm_body_point_names[GM_BP_COUNT];

typedef void (*gm_sample_fn)(void *ctx, const gm_sample *s);

typedef struct gm_run_info {
    long steps;
    uint32_t num_flags;
    uint32_t num_events;
    uint32_t model_flags;
    uint64_t state_hash;       /* FNV-1a over the raw state after the run */
} gm_run_info;

#endif
