/*
 * gm_model.h — the gymnast–mat model: const model (gm_model) and mutable
 * data (gm_data), after MuJoCo's mjModel/mjData split.
 *
 * Planar, x forward (the gymnast faces +x), y up, mat surface at rest at
 * y = 0. Angles inside the core are radians; the muscle functions take the
 * thesis's degrees and are converted at their boundary (muscle.c).
 *
 * Skeleton: a tree of six rigid bodies on a floating base at the MP joint,
 * described by generalised coordinates q = (x_mp, y_mp, φ0 … φ5), φk the
 * absolute angle of body k's axis to +x:
 *   0 toes   axis MP → toe tip
 *   1 foot   axis heel → MP (the sole); the ankle sits above the sole
 *   2 shank  bone, axis ankle → knee
 *   3 thigh  bone, axis knee → hip
 *   4 trunk  head+trunk bone, axis hip → head; shoulder on the axis
 *   5 arm    upper arm + forearm/hand rigid at the trial's elbow angle,
 *            axis shoulder → elbow
 * Wobbling masses (shank, thigh, trunk soft tissue) are free planar bodies
 * joined to their bone at both ends by non-linear spring-dampers. The mat
 * is the vertical layer chain of mat.h under three foot contact points
 * (heel, MP, toe tip) plus the horizontal element at each point.
 *
 * Everything is sized at compile time; gm_step() never allocates, prints
 * or loops without a fixed bound.
 */
#ifndef LM_GM_MODEL_H
#define LM_GM_MODEL_H

#include <stdint.h>
#include "mat.h"
#include "real.h"
#include "gm_sizes.h"
#include "gm_output_list.h"

#include "gm_extra.h" /* optional physics (off by default), uses GM_NJ / GM_NC sizes */

enum gm_body { GM_TOES = 0, GM_FOOT, GM_SHANK, GM_THIGH, GM_TRUNK, GM_ARM };
enum gm_wobble { GM_W_SHANK = 0, GM_W_THIGH, GM_W_TRUNK };
enum gm_contact { GM_C_HEEL = 0, GM_C_MP, GM_C_TOE };
enum gm_joint { GM_J_ANKLE = 0, GM_J_KNEE, GM_J_HIP, GM_J_SHOULDER };
/* muscle index = 2*joint + (0 extensor, 1 flexor) */
enum gm_actuator_model { GM_ACT_TORQUE = 1, GM_ACT_CC_SEC = 2, GM_ACT_LUMPED = 3 };

/* A point fixed in a body: offset from the body's origin joint, in the
 * body frame (u along the axis, v along its left normal). */
typedef struct gm_point {
    real_t u_m;
    real_t v_m;
} gm_point;

typedef struct gm_body_params {
    real_t mass_kg;
    real_t inertia_kgm2; /* about the CoM, somersault axis */
    gm_point com;        /* CoM in the body frame */
    gm_point distal;     /* the joint/point where the next body in the chain attaches */
} gm_body_params;

typedef struct gm_wobble_params {
    int32_t bone;          /* enum gm_body it rides on */
    real_t mass_kg;
    real_t inertia_kgm2;
    gm_point com;          /* rest position of its CoM in the bone frame */
    gm_point end[2];       /* attachment points in the bone frame ([0] origin end, [1] far end) */
    real_t stiffness_n_per_m3; /* F = -k |d|^2 d  (cubic, docs/MODEL.md §2) */
    real_t damping_ns_per_m;   /*   - c d'        */
} gm_wobble_params;

/* The nine-parameter torque function of §4.2.7 (degrees, °/s, N·m). */
typedef struct gm_ninep {
    real_t t0_nm;
    real_t wmax_dps;
    real_t wc_dps;
    real_t amin;
    real_t m_dps;      /* slope parameter of the differential activation (°/s) */
    real_t w1_dps;
    real_t r_per_deg2; /* torque–angle curvature */
    real_t opt_deg;    /* optimum angle */
    real_t r_long_per_deg2; /* curvature on the side where the muscle is longer than at
                               the optimum (§5.2.3 adjustment; = r_per_deg2 if none) */
    int32_t long_above;     /* 1: angles above opt_deg are the longer side */
    /* derived once (gm_model_derive): */
    real_t tc_nm;      /* T0 ωc / ωmax */
    real_t c_nm_dps;   /* Tc (ωmax + ωc) */
    real_t tmax_nm;    /* 1.5 T0 */
    real_t we_dps;     /* eccentric asymptote */
    real_t amid;       /* (amin + 1)/2 */
    real_t ecc_num_nm_dps; /* -(Tmax - T0) ωe: the eccentric branch's numerator */
} gm_ninep;

/* Activation ramp (§4.1.1, §5.3): level goes from start to end along the
 * quintic q(x) = x^3 (6x^2 - 15x + 10) over duration_s from t = 0.
 * Levels on the 0–2 scale of Appendix K (both limbs, docs/MODEL.md §3). */
typedef struct gm_ramp {
    real_t start;
    real_t end;
    real_t duration_s;
    real_t inv_duration_per_s; /* derived */
    real_t delay_s;            /* the ramp starts this long after touchdown (0 normally):
                                  electromechanical delay, gm_extra.h */
} gm_ramp;

typedef struct gm_muscle_params {
    gm_ninep fn;           /* joint-angle (model 1) or muscle-angle (2, 3) fit */
    gm_ramp act;
    real_t sec_nm_per_deg; /* models 2/3: SEC stiffness in joint terms */
    real_t sec_nms_per_deg;/* model 3: SEC damping in joint terms (0 for model 2) */
    real_t moment_arm_m;   /* model 3: lumped muscle moment arm (force = torque / arm) */
    int32_t lumped;        /* 1: linear lumped muscle (model 3, not the shoulder) */
} gm_muscle_params;

/* Joint angle θ (degrees, thesis convention) = offset + sign·(φchild − φparent) in degrees. */
typedef struct gm_joint_params {
    int32_t parent;
    int32_t child;
    int32_t sign;
    real_t offset_deg;
} gm_joint_params;

typedef struct gm_contact_params {
    int32_t body;          /* body the point belongs to */
    gm_point at;           /* in that body's frame */
    real_t vert_share;     /* stiffness of the mat column under this point, × the mat's */
    real_t horiz_share;    /* share of the horizontal element */
} gm_contact_params;

/* switches used by the physics tests (all 1 in normal runs) */
typedef struct gm_switches {
    int32_t gravity;
    int32_t damping;   /* MP, wobble, SEC, mat dampers */
    int32_t muscles;
    int32_t contact;
    int32_t wobble;    /* wobbling masses move on their springs (1) or are rigid with their bone (0) */
} gm_switches;

/* A point of a contractile-component solve: the quantities that depend on
 * the differential activation a alone (muscle.c, muscle_cc_point), on one
 * branch of the torque-velocity curve. */
typedef struct gm_cc_point {
    real_t w_dps;      /* ω(a) */
    real_t at_nm;      /* a T(ω(a)) */
    real_t dat_nm;     /* d(a T(ω(a)))/da */
    real_t dw_dps;     /* dω/da */
} gm_cc_point;

/* One branch of the torque-velocity curve in the form the CC solve uses,
 * T = base + num / (k0 + σ ω) with ω = ω1 + m n / p and
 * k0 + σ ω = (k1 p + σ m n) / p (muscle.c): σ = +1 concentric (base -Tc,
 * num C, k0 ωc), -1 eccentric (base Tmax, num -(Tmax - T0) ωe, k0 ωe). */
typedef struct gm_cc_branch {
    real_t base_nm;
    real_t num_nm_dps;
    real_t k1_dps;     /* k0 + σ ω1 */
    real_t msig_dps;   /* σ m */
} gm_cc_branch;

/* Constants the step would otherwise recompute at every stage (issue 14;
 * core/README.md, "Cost of a step"): filled by gm_model_derive() from the
 * model's parameters, read by the step only. */
typedef struct gm_derived {
    real_t inv_skeleton_mass;          /* 1 / skeleton mass (the floating base's block) */
    real_t inv_total_mass;             /* 1 / total_mass_kg (the outputs' CoM) */
    real_t mass_diag[GM_NB];           /* I + m |c|^2 + m_sub |d|^2: the mass matrix's angle
                                          diagonal, rotation invariant */
    real_t schur_diag[GM_NB];          /* mass_diag - |m c + m_sub d|^2 / M: the diagonal of the
                                          angle block once the base is eliminated */
    gm_cc_point at_zero[GM_NM][2];     /* each CC solve's point at a = a_zero (ω = 0) on the
                                          concentric [0] and eccentric [1] branch */
    gm_cc_branch cc_branch[GM_NM][2];  /* the two branches of each muscle's T(ω) */
    real_t inv_moment_arm[GM_NM];      /* 1 / moment_arm_m */
    gm_point wob_off[GM_NW][2];        /* each wobbling mass's attachments from its CoM (end - com) */
    real_t wob_weight_n[GM_NW];        /* m g */
    gm_point first_moment_body[GM_NB]; /* m C + m_sub D in the body frame (work.first_moment rotated) */
    real_t inv_wob_mass[GM_NW];
    real_t inv_wob_inertia[GM_NW];
    real_t inv_layer_mass[GM_NC][MAT_MAX_MASSES]; /* 1 / mat_col[c].layer_mass_kg[i] (0 if unused) */
    real_t bottom_k[GM_NC];            /* bottom_n_per_m x the point's vert_share */
    real_t residual_tol_nm[GM_NM];     /* 0.001 T0: a CC solve's residual beyond it is flagged */
    gm_cc_point cc_bound[GM_NM];       /* bounds of |ω|, |a T|, |d(aT)/da|, |dω/da| at every point of
                                          the CC solve (muscle_cc_box_derive) */
    int32_t cc_fast[GM_NM];            /* 1: the solve's range proof holds (it runs unchecked inside
                                          its box, muscle.c); 0: always checked */
    int32_t wob_fast[GM_NW];           /* 1: wobbling mass i's range proof holds (gm_wobble.c) */
    int32_t body_fast;                 /* 1: kinematics' and mass matrix's range proof holds (gm_body.c) */
    int32_t contact_fast[GM_NC];       /* 1: contact point c's range proof holds (gm_contact.c) */
    int32_t limits_fast;               /* 1: the joint stops' range proof holds (gm_joints.c) */
    int32_t rk4_fast;                  /* 1: the Runge-Kutta update's range proof holds (gm_step.c) */
    int32_t outputs_fast;              /* 1: the stage forces' range proof holds (gm_outputs.c) */
    int32_t momenta_fast;              /* 1: the momenta and energies' range proof holds (gm_outputs.c) */
    int32_t solve_fast;                /* 1: the floating-base solve's range proof holds (linsolve.c) */
} gm_derived;

typedef struct gm_model {
    int32_t actuator_model;            /* enum gm_actuator_model */
    gm_switches on;
    real_t dt_s;
    real_t gravity_mps2;
    gm_body_params body[GM_NB];
    gm_point shoulder_on_trunk;        /* = trunk.distal, kept for clarity */
    gm_wobble_params wob[GM_NW];
    gm_joint_params joint[GM_NJ];
    gm_joint_params mp_joint;
    real_t mp_stiffness_nm_per_rad;
    real_t mp_damping_nms_per_rad;
    real_t mp_rest_deg;
    gm_muscle_params mus[GM_NM];
    real_t angle_factor_floor;         /* lower bound of 1 - r(θ-θopt)^2 (§5.2.3) */
    real_t cc_speed_limit_dps;         /* clamp of the contractile velocity */
    /* passive range-of-motion stops (not in the thesis, see data/gymnast/model.ini):
     * beyond [min, max] a joint meets -k Δ - c ω (Δ in °, ω in °/s) */
    real_t limit_min_deg[GM_NJ + 1];   /* ankle, knee, hip, shoulder, MP */
    real_t limit_max_deg[GM_NJ + 1];
    real_t limit_k_nm_per_deg[GM_NJ + 1];
    real_t limit_c_nms_per_deg[GM_NJ + 1];   /* the damper at the min stop … */
    real_t limit_c_max_nms_per_deg[GM_NJ + 1]; /* … and at the max stop */
    real_t hold_nm_per_rad;            /* tests only: stiff springs holding every joint at its
                                          touchdown angle (0 in all real runs) */
    real_t hold_nms_per_rad;
    real_t hold_angle_deg[GM_NJ];      /* derived: the joint angles of q0 */
    /* mat and contact: the mat as described (Table 6.3) and, derived from
     * it, one column under each contact point (springs × the point's
     * share, layer masses split in proportion to the shares) */
    mat_vert mat;
    mat_vert mat_col[GM_NC];
    mat_horiz mat_h;
    gm_contact_params contact[GM_NC];
    real_t friction_coeff;             /* |Fh| <= μ Fv before a contact point slides */
    real_t mat_depth_m;                /* the mat's thickness (Table 6.3 mat: 0.20 m) */
    real_t bottom_onset_m;             /* surface depth where the mat starts to bottom out */
    real_t bottom_n_per_m;             /* stiffness of a bottomed-out column (× its share) */
    int32_t plate_zeroed;
    real_t rest_plate_force_n;         /* derived: the resting mat's weight on the plate */
    /* bone geometry for the mid-bone bending torque */
    real_t half_bone_inertia_frac;     /* I_half / I_bone (1/8 for a slender rod) */
    /* derived by gm_model_derive() (core/gm_step.c) */
    int32_t parent[GM_NB];             /* chain parent, -1 = the floating base (MP) */
    int32_t ancestor[GM_NB][GM_NB];    /* [i][j] = 1 if body i is a strict ancestor of body j */
    real_t subtree_mass_kg[GM_NB];     /* bone mass strictly below body k in the chain */
    real_t skeleton_mass_kg;
    real_t total_mass_kg;              /* skeleton + wobbling masses */
    real_t mus_a_lo[GM_NM];            /* differential-activation bracket of each CC solve */
    real_t mus_a_hi[GM_NM];
    real_t mus_a_zero[GM_NM];          /* a(ω = 0), the branch point of the CC solve */
    /* initial (touchdown) state: filled by the harness (host/model/touchdown.c) */
    real_t q0[GM_NQ];
    real_t qd0[GM_NQ];
    real_t travel_sign;                /* +1 travelling forward (the way it faces), -1 backward */
    gm_extra extra;                    /* optional physics, all off (zero) normally: gm_extra.h */
    gm_derived drv;                    /* constants of the step, derived by gm_model_derive() */
} gm_model;

/* Per-step outputs of the step [t, t + dt]: the fields of core/gm_output_list.h,
 * then the flags. Two kinds (issue 17; each field's comment in the list says
 * which):
 *   state   the state at t, the start of the step (stage 0): time, mat
 *           deformation, angles, CoM and its velocity, wobble displacement,
 *           activation, energies, angular momentum;
 *   [mean]  what acted over the step: the Runge–Kutta-weighted mean of the
 *           value at the four stages, (s0 + 2 s1 + 2 s2 + s3) / 6 — the
 *           force the integrator actually applied, so mean × dt is the
 *           step's impulse (work, for powers) and integrating a trace of
 *           them reproduces the state it reports;
 *   [any]   contact state: set if it held at any stage of the step.
 * The balances the step obeys (host/model/invariants.c checks them):
 *   Δ(M v_com)  = (Σ contact force + M g) dt     foot_mat_force_n, grf_horiz_n
 *   ΔH_com      = torque_com_ext_nm dt          (gravity has no moment about the CoM)
 *   ΔE          = (power_active_w + power_passive_w) dt + the next step's energy_reanchor_j
 * with E = kinetic + potential + elastic of the gymnast and the mat. */
#define GM_OUT_FIELD(name, column, format) real_t name;
#define GM_OUT_ARRAY(name, count, columns, format) real_t name[count];
typedef struct gm_outputs {
    GM_OUTPUT_LIST(GM_OUT_FIELD, GM_OUT_ARRAY)
    uint32_t flags; /* GM_F_* (sticky, after the step) */
} gm_outputs;

#define GM_F_MUSCLE_SOLVE 0x01u /* a contractile-velocity solve left a residual */
#define GM_F_SLIP 0x02u         /* a contact point slid (friction limit) */
#define GM_F_CC_CLAMP 0x04u     /* a contractile velocity was clamped */
#define GM_F_SINGULAR 0x08u     /* the mass matrix lost positive definiteness */

typedef struct gm_vec {
    real_t x;
    real_t y;
} gm_vec;

/* Scratch of one step, kept in the data (static allocation, inspectable
 * after the step; nothing in it survives to the next step). */
typedef struct gm_work {
    real_t cs[GM_NB];             /* cos φk */
    real_t sn[GM_NB];             /* sin φk */
    gm_vec origin[GM_NB];         /* world position of each body's origin joint */
    gm_vec origin_vel[GM_NB];
    gm_vec origin_bias[GM_NB];    /* velocity-product part of its acceleration */
    gm_vec to_distal[GM_NB];      /* origin -> distal joint, world */
    gm_vec to_com[GM_NB];         /* origin -> CoM, world */
    gm_vec com_bias[GM_NB];
    gm_vec com_acc[GM_NB];        /* after the solve */
    gm_vec first_moment[GM_NB];   /* m C + m_sub D: body k's mass and everything below it,
                                     about its origin (gravity, mass matrix) */
    real_t mass[GM_NQ][GM_NQ];
    real_t force[GM_NQ];          /* generalised forces */
    real_t bias[GM_NQ];           /* generalised velocity-product forces */
    gm_vec wob_force[GM_NW][2];   /* spring force on each wobbling mass at each end */
    gm_vec wob_acc[GM_NW];
    real_t wob_alpha[GM_NW];
    gm_vec contact_force[GM_NC];  /* on the foot (x horizontal, y vertical) */
    real_t joint_deg[GM_NJ + 1];  /* ankle, knee, hip, shoulder, MP angle (thesis convention) */
    real_t joint_dps[GM_NJ + 1];  /* and rate: computed once per stage (gm_kinematics) */
    real_t act[GM_NM];            /* the stage's activations (stage 2 reuses stage 1's: same time) */
    real_t joint_torque[GM_NJ];   /* net, extension positive */
    real_t mp_torque;
    real_t limit_torque[GM_NJ + 1];   /* passive stop torques, extension positive */
    real_t muscle_force[GM_NM];
    real_t cc_rate_dps[GM_NM];    /* dθcc/dt */
    real_t layer_acc[GM_NC][MAT_MAX_MASSES];
    real_t spring_force[GM_NC][MAT_MAX_SPRINGS];
    real_t slip_ratio[GM_NC];     /* 1 = sticking; < 1 the anchor moves */
    gm_vec contact_pos[GM_NC];
    gm_vec contact_vel[GM_NC];
    real_t contact_z[GM_NC];      /* top-layer compression under each point */
    real_t bottom_force[GM_NC];   /* bottoming-out force under each point (goes to the floor) */
    real_t contact_xrel[GM_NC];   /* horizontal deformation under each point */
    real_t wob_r2[GM_NW][2];      /* |Δ|² of each wobbling-mass spring */
    real_t sec_deg[GM_NM];        /* SEC stretch (models 2, 3) */
    real_t layer_z[GM_NC][MAT_MAX_SPRINGS]; /* compression of each column's springs below the top one */
    /* the stage's power balance, filled by the force functions (gm_outputs.h) */
    real_t power_active_w;        /* muscles (and the tests' hold springs) */
    real_t power_passive_w;       /* dampers, friction, clamps */
    real_t reanchor_j;            /* stage 0: energy change of the anchor moves */
    /* the step's accumulators of the [mean] / [any] outputs (gm_outputs.c) */
    gm_vec jrf_sum[3];            /* Σ weight × joint reaction vector */
    int32_t contact_any;          /* OR of the stages' contact bits */
    int32_t bottomed_any;
} gm_work;

typedef struct gm_muscle_state {
    real_t cc_deg;     /* contractile-component angle (models 2, 3) */
    real_t a_prev;     /* differential activation at the last solve (warm start) */
    gm_cc_point at;    /* models 2, 3: the solve's point at a_prev, on branch `branch` */
    int32_t branch;    /* +1 concentric, -1 eccentric: the bracket a_prev lies in */
} gm_muscle_state;

typedef struct gm_data {
    num_status num;                    /* sticky fixed-point flags */
    uint32_t flags;                    /* sticky GM_F_* */
    int32_t step;
    real_t time_s;
    real_t q[GM_NQ];
    real_t qd[GM_NQ];
    real_t qdd[GM_NQ];                 /* last solved accelerations */
    real_t wob_pos[GM_NW][3];          /* x, y, angle */
    real_t wob_vel[GM_NW][3];
    mat_vert_state mat[GM_NC];         /* the mat column under each contact point */
    real_t anchor_x_m[GM_NC];          /* horizontal anchor of each contact point */
    int32_t in_contact[GM_NC];
    int32_t stage;                     /* Runge–Kutta stage being evaluated (0 … 3) */
    gm_muscle_state mus[GM_NM];
    /* inputs the caller may set between steps: when act_ext_on is non-zero
     * each muscle's activation (0–2 scale, as the ramps) is act_ext[i]
     * instead of its ramp — the live rig drives the model from EMG this way.
     * Held constant over a step (all four Runge–Kutta stages). */
    int32_t act_ext_on;
    real_t act_ext[GM_NM];
    gm_outputs out;
    gm_work work;
} gm_data;

#endif
