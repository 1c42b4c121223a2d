/*
 * identify.h — `landing identify` (issue 12): the readings of the thesis
 * that decide how model 3 lands, each measured alone and in combination,
 * and the identification of the touchdown quantities the thesis lost with
 * Figure 4.28, by a documented fit to the thesis's printed outcomes.
 *
 * Readings (each an absolute setting, applied to the loaded data):
 *   mat      the gymnast's mat law: Hunt–Crossley F = kz + r z ż (the law
 *            that reproduces Chapter 3's MatLab models 1–4, docs/MODEL.md
 *            §1.1) or Kelvin–Voigt F = kz + r ż (§3.2.5 prints model five,
 *            the VN4D mat the gymnast sat on, as F = kz − rż)
 *   flexion  Appendix K's "Flexion" column: on the 0–2 scale of its
 *            "Extension" column (two limbs on one-limb torque functions,
 *            docs/MODEL.md §3), on the printed 0–1 scale of Table 5.2 (half
 *            of that), or no co-activation at all (a diagnostic bound, not
 *            a reading of the text)
 *   contact  heel, MP and toe tip each on a full column of the mat, or on
 *            a third of it each (one mat chain under the whole foot)
 *   mp       a passive stop of the MP joint at [150°, 220°] (the estimate
 *            of data/gymnast/model.ini) or §4.2.16's spring alone
 *   td       the touchdown estimates of issue 3 (the CoM arrives over the
 *            MP joint after 0.1 s, no angular momentum) or the identified
 *            values (the fit below)
 *
 * Identification: per trial, the lost quantities x = (CoM ahead of the MP
 * joint, whole-body angular momentum about the CoM, MP angular velocity)
 * minimise Σ e_i² + constraint penalties, e_i the error of outcome i in
 * units of its acceptance tolerance (issue 12: peak VGRF 15 %, peak HGRF
 * 40 % with its sign, end CoM velocities 0.5 m/s, JRFs and extensor forces
 * 30 %, shank and thigh torques 50 %), driven by Appendix K's activations.
 * Bounds and constraints (identify.c says why):
 *   - the CoM offset within the range where the sole is pitched between
 *     0° (flat) and ID_PITCH_MAX_DEG (toes first);
 *   - the angular momentum in the skill's sense of rotation (§4.2.22: the
 *     front somersault and the handspring rotate forward, the back
 *     somersault and the Tsukahara backward), at most ID_H_MAX_KGM2PS;
 *   - the MP rate 0 (a passive joint: the toes' motion relative to the foot
 *     decays within a millisecond of flight, identify.c);
 *   - (constraint) the feet do not move toward the vault at touchdown
 *     (§5.3.5: Vicon shows no such movement; the model reproduces no
 *     initial positive HGRF peak);
 *   - (constraint, backward-rotating skills) the heel touches within
 *     ID_HEEL_LAG_MAX_S of the first contact (§5.3.5: "a few milliseconds
 *     later the heel contacts").
 */
#ifndef LM_IDENTIFY_H
#define LM_IDENTIFY_H

#include "host/model/gm_load.h"
#include "host/model/gm_spec.h"
#include "landing_eval.h"

#define ID_N_TRIALS 4
#define ID_NX 3                /* the lost quantities */
#define ID_PITCH_MAX_DEG 60.0
#define ID_H_MAX_KGM2PS 80.0
#define ID_MP_RATE_MAX_DPS 0.0
#define ID_HEEL_LAG_MAX_S 0.010

enum id_mat { ID_MAT_HC = 0, ID_MAT_KV, ID_N_MAT };
enum id_flex { ID_FLEX_DOUBLED = 0, ID_FLEX_PRINTED, ID_FLEX_OFF, ID_N_FLEX };
enum id_contact { ID_CONTACT_COLUMNS = 0, ID_CONTACT_CHAIN, ID_N_CONTACT };
enum id_mp { ID_MP_STOP = 0, ID_MP_FREE, ID_N_MP };
enum id_td { ID_TD_ESTIMATE = 0, ID_TD_DATA, ID_TD_FIT, ID_N_TD };

typedef struct id_readings {
    int mat;     /* enum id_mat */
    int flex;    /* enum id_flex */
    int contact; /* enum id_contact */
    int mp;      /* enum id_mp */
} id_readings;

extern const char *const id_mat_names[ID_N_MAT];
extern const char *const id_flex_names[ID_N_FLEX];
extern const char *const id_contact_names[ID_N_CONTACT];
extern const char *const id_mp_names[ID_N_MP];
extern const char *const id_trial_names[ID_N_TRIALS]; /* front, back, handspring, tsukahara */

/* The outcomes the identification fits and issue 12 accepts. */
enum id_q {
    IDQ_VGRF = 0, IDQ_HGRF, IDQ_VY, IDQ_VX, IDQ_JRF_A, IDQ_JRF_K, IDQ_JRF_H, IDQ_EXT_A, IDQ_EXT_K, IDQ_EXT_H,
    IDQ_SHANK_T, IDQ_THIGH_T, ID_NQ
};
extern const char *const id_q_names[ID_NQ];

typedef struct id_target {
    int has[ID_NQ];
    double v[ID_NQ];
    double tol[ID_NQ];    /* relative (fraction) or absolute (m/s) */
    int relative[ID_NQ];
    int accepted[ID_NQ];  /* counts in issue 12's acceptance (end vx only fits) */
} id_target;

/* One trial as the identification sees it. */
typedef struct id_trial {
    const char *name;
    gm_spec data;          /* as loaded (touchdown keys as in the data), touchdown not computed */
    gm_trial_refs refs;
    id_target tgt;
    int forward_rotation;  /* 1 front somersault, handspring; 0 back somersault, Tsukahara */
    double est_com_m;      /* issue 3's estimate: the CoM arrives over the MP after 0.1 s */
    int relax;             /* diagnostic (landing identify --relax): no constraints, and the
                              angular momentum in either sense — to show what binds */
} id_trial;

/* The outcome of one landing against the targets. */
typedef struct id_outcome {
    landing_eval le;
    double q[ID_NQ];
    double e[ID_NQ];       /* error in tolerance units (0 where no target) */
    int pass[ID_NQ];
    int n_pass, n_accepted; /* accepted quantities within tolerance / present */
    double worst;          /* largest e over the accepted quantities */
    int worst_q;
    double sum_e2;         /* Σ e² over all targets */
    double penalty;        /* the constraints' penalty */
    double objective;      /* sum_e2 + penalty */
    /* the touchdown state */
    double x[ID_NX];       /* CoM ahead of MP (m), H (kg m²/s, + rotating forward), MP rate (°/s) */
    double trunk_deg, foot_pitch_deg, omega_dps;
    double mp_vx_travel_mps;  /* MP horizontal velocity at touchdown, + in the travel direction */
    double heel_lag_s;     /* heel contact after the first contact (inf: never) */
} id_outcome;

typedef struct id_fit_opts {
    long evals;            /* SA evaluations (a Nelder–Mead polish adds evals/4) */
    int threads;
    unsigned long long seed;
    int use_double;        /* evaluate in double (1, the fit) or fixed point */
} id_fit_opts;

typedef struct id_fit_result {
    id_outcome best;       /* in fixed point, at the fitted x */
    id_outcome best_double;
    double lo[ID_NX], hi[ID_NX];
    long evaluations;
    double wall_s;
    int at_bound[ID_NX];   /* 1 lower, 2 upper */
    double edge_step_h;    /* the step of H that moved the result off a fixed/double-fragile edge (0: none needed) */
    int edge_left;         /* 1: no step up to ID_EDGE_MAX_H made fixed and double agree */
    /* the best each accepted quantity can reach alone within the bounds
     * (its own fit): the binding constraints */
    int alone_done;
    double alone_e[ID_NQ];
    double alone_q[ID_NQ];
    double alone_x[ID_NQ][ID_NX];
} id_fit_result;

/* The knee moment balance of a landing (identify_knee.c). Moments about
 * the knee of the ground force on the foot, + extending the knee, and the
 * knee muscles' net torque, + extension. */
typedef struct id_knee {
    double t_peak_s;               /* time of the peak foot-mat force */
    double peak_foot_force_n;
    double grf_moment_knee_nm;     /* at the peak */
    double knee_muscle_torque_nm;  /* at the peak */
    double cop_ahead_of_mp_m;      /* centre of pressure ahead of the MP joint, at the peak */
    double knee_ahead_of_cop_m;
    double hgrf_at_peak_n;
    double knee_deg;
    double mean_grf_moment_knee_nm;    /* means over the loaded phase (foot force > 100 N) */
    double mean_knee_muscle_torque_nm;
    double loaded_s;
    double foot_impulse_ns;        /* ∫ vertical foot-mat force dt over the landing */
    double mass_kg;
} id_knee;

void id_knee_balance(const gm_spec *spec, id_knee *out);

/* Load trial t (ID_N_TRIALS order) for model 3 and its targets. Returns errors. */
int id_trial_load(id_trial *tr, const char *data_root, int t);
/* spec = the trial's data with the readings applied. */
void id_apply_readings(const id_trial *tr, const id_readings *r, gm_spec *spec);
/* The readings the data hold (so the table can mark them). */
void id_readings_of_data(const id_trial *tr, id_readings *r);
/* Set the lost quantities x into spec (touchdown computed). */
void id_set_touchdown(gm_spec *spec, const double x[ID_NX]);
/* x of issue 3's estimate and of the data. */
void id_x_estimate(const id_trial *tr, double x[ID_NX]);
void id_x_data(const id_trial *tr, double x[ID_NX]);
/* Moving a result off a fixed/double-fragile edge (id_fit): steps of H of
 * ID_EDGE_STEP_H up to ID_EDGE_MAX_H, until the fixed and double
 * objectives agree within ID_EDGE_REL. */
#define ID_EDGE_STEP_H 0.01
#define ID_EDGE_MAX_H 0.2
#define ID_EDGE_REL 1e-3

/* Decimals `landing identify --write` stores for x[i] (6 for the CoM
 * offset in m, 4 for the angular momentum and the MP rate). */
int id_x_decimals(int i);
/* x rounded to those decimals: the fit reports the landing of the value
 * it writes (the objective has steps: a 1e-6 m change of the CoM offset
 * can move the front somersault's peak VGRF by 4 N). */
void id_x_round_written(double x[ID_NX]);
/* The bounds of x (the CoM range follows from the foot-pitch range). */
void id_bounds(const id_trial *tr, const gm_spec *spec, double lo[ID_NX], double hi[ID_NX]);
/* Run spec (touchdown set) and score it. */
void id_evaluate(const id_trial *tr, const gm_spec *spec, int use_double, id_outcome *out);
/* Fit x for the readings in spec (touchdown not yet set). alone: also fit
 * each accepted quantity on its own. Thread-safe for distinct results. */
int id_fit(const id_trial *tr, const gm_spec *spec, const id_fit_opts *o, int alone, id_fit_result *res);

#endif
