/*
 * profile.h — a live-rig profile: which model and trial(s), how the
 * muscles are activated, output rates, landing timing and the real-time
 * settings. Read from an ini file in the project's format (host/model/ini.h:
 * `key = value ; source`, errors as file:line); the keys are documented in
 * host/rig/README.md and the examples are data/rig/ (one file per setup).
 *
 * rig_profile_load also builds the fixed-point model of every trial the
 * profile can select (RIG_CMD 4), so nothing is loaded or allocated once
 * the rig is running.
 */
#ifndef LM_RIG_PROFILE_H
#define LM_RIG_PROFILE_H

#include "core/gm_model.h"
#include "hal/sample_asm.h"
#include "onset.h"
#include "host/model/gm_spec.h"

#define RIG_MAX_TRIALS 8      /* selectable trials (RIG_CMD 4 argument 1..8) */
#define RIG_MAX_EMD_SAMPLES 200

enum rig_act_source { RIG_ACT_RAMPS = 0, RIG_ACT_EMG = 1 };
enum rig_forecast_mode { RIG_FC_INLINE = 0, RIG_FC_THREAD = 1, RIG_FC_SYNC = 2 };
enum rig_lock_mode { RIG_LOCK_NO = 0, RIG_LOCK_YES = 1, RIG_LOCK_REQUIRED = 2 };
enum rig_start_state { RIG_START_ARMED = 0, RIG_START_IDLE = 1 };
enum rig_model_start { RIG_START_AT_CONTACT = 0, RIG_START_AT_TRIGGER = 1 };

/* How the eight model muscles (GM_NM, order of core/gm_model.h) get
 * their activation (0-2 scale, both limbs) from the six EMG channels
 * (hal/sample_asm.h order). */
typedef struct rig_act_config {
    int source;                          /* enum rig_act_source */
    double weight[GM_NM][RIG_N_EMG];     /* excitation_m = sum_c weight * (envelope_c / MVC_c) */
    int from_ramp[GM_NM];                /* 1: this muscle keeps the trial's ramp (no EMG for it) */
    double tau_act_s;                    /* first-order activation time constant (rising) */
    double tau_deact_s;                  /* ... and falling */
    int emd_samples;                     /* electromechanical delay, samples (0..200) */
    double scale;                        /* 0-2 level = scale * activation (2: both limbs) */
    double floor;                        /* lowest 0-2 level given to the model */
} rig_act_config;

typedef struct rig_profile {
    char path[256];
    int model;                           /* actuator model 1, 2, 3 */
    int n_trials;                        /* trials loaded: [0] = the default */
    char trial_name[RIG_MAX_TRIALS][96];
    int select_to_trial[RIG_MAX_TRIALS + 1]; /* RIG_CMD 4 argument -> trial index, -1 none */
    rig_act_config act;
    double mvc_uv[RIG_N_EMG];            /* per EMG channel (0 = not given: ramps only) */
    double envelope_fc_hz;
    int landing_samples;                 /* samples predicted after touchdown */
    int forecast_every;                  /* samples between PRED_FORECAST (0 = no forecast) */
    int internal_every;                  /* samples between PRED_INTERNAL (0 = none) */
    int forecast_mode;                   /* enum rig_forecast_mode (inline | thread) */
    double risk_shank_torque_nm;         /* forecast |bone torque| above this sets the risk flag */
    double plate_fy_sign;                /* +1: plate +y is the gymnast's travel direction, -1 opposite */
    int assembly_window;                 /* samples an incomplete sample may wait for a frame */
    int td_max_age_samples;              /* TD_* frames older than this at touchdown are stale */
    int rearm_unloaded_samples;          /* after a landing: unloaded this long -> armed again */
    double unload_threshold_n;           /* "unloaded" = zeroed Fz below this */
    int max_gap_samples;                 /* a longer input gap during a landing aborts it */
    int burst_samples;                   /* this many samples arriving < 1/4 period apart = a burst */
    int start_state;                     /* enum rig_start_state */
    int model_start;                     /* enum rig_model_start: the model's t = 0 at the fitted contact
                                            (host/rig/onset.h) or at the 25 N trigger sample */
    int contact_max_samples;             /* the contact is fitted at most this long before the trigger */
    int status_period_ms;                /* RIG_STATUS period (100 = 10 Hz) */
    /* force plate (hal/forceplate.h) */
    double plate_threshold_n;
    int plate_zero_window;
    int plate_pretrigger;
    int plate_zero_min;                  /* fewest quiet samples the plate offset may average (hal/forceplate.h) */
    /* real time */
    int lock_memory;                     /* enum rig_lock_mode */
    int fifo_priority;                   /* 0 = normal scheduling, 1..99 SCHED_FIFO */
    int rcvbuf_bytes;
    int recorder_queue;
} rig_profile;

/* The trials a profile can select, built for the profile's model. */
typedef struct rig_models {
    int n_sub;                           /* model steps per 1 ms sample (1 ms / dt) */
    gm_spec spec[RIG_MAX_TRIALS];        /* with the touchdown state computed (gm_touchdown_d) */
    gm_model model[RIG_MAX_TRIALS];      /* fixed point, derived */
    rig_onset onset[RIG_MAX_TRIALS];     /* each model's plate force from its contact (host/rig/onset.h) */
} rig_models;

/* Load path (a file, or the name of an embedded data/rig/NAME.ini) and
 * build the models. data_root: NULL = embedded data/, else the directory
 * holding data/. Errors go to stderr as file:line; returns their number. */
int rig_profile_load(const char *path, const char *data_root, rig_profile *p, rig_models *ms);

extern const char *const rig_muscle_names[GM_NM]; /* ankle_ext ... shoulder_flex */

#endif
