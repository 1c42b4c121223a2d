/*
 * synth.h — a SYNTHETIC recorded trial from a model: what the landing rig
 * would have logged had the model been the truth. `landing synth` and the
 * diagnosis self-test write trials with it.
 *
 * Sensor model (applied to the model's plate series, host/model/plate_record.h, after
 * the model's own post-processing effects such as a plate low-pass):
 *   force plate  the mat's resting weight and a bias on every channel
 *                (the rig zeroes them from the pre-touchdown window),
 *                Gaussian noise, quantised to the bus's 0.5 N / 0.1 N·m and
 *                saturated at its int16 range (status bit 0 then set);
 *                Mx from the centre of pressure along the gymnast's facing
 *                direction, My and Mz noise only (a sagittal model)
 *   EMG          six muscles (docs/RIG-BUS.md order), Gaussian noise whose
 *                amplitude follows the muscle's NEURAL activation (its ramp
 *                without any electromechanical delay: EMG leads force), so
 *                its 6 Hz envelope reads activation/2 × 100 % MVC, plus
 *                baseline noise; 1 µV steps
 *   kinematics   the touchdown state written to the sidecar, optionally
 *                with Gaussian errors added; TD_BODY / TD_ANGLES /
 *                TD_RATES frames 5 ms before touchdown
 * Timeline: pre_touchdown_s of unloaded plate (for zeroing), the kinematic
 * touchdown at a random sub-millisecond phase, then the model's duration.
 *
 * Files: LOG (candump -l; the interface is named "synthetic" on every
 * line, since the format has no comments) and LOG.ini, the sidecar: it
 * says SYNTHETIC, names every effect with its parameters, the seed, the
 * sensor model and the touchdown state (data/trials keys).
 */
#ifndef LM_DIAGNOSE_SYNTH_H
#define LM_DIAGNOSE_SYNTH_H

#include <stddef.h>
#include <stdint.h>

#include "trial_model.h"

#define SYNTH_N_EMG 6

typedef struct synth_sensor {
    double noise_force_n;         /* plate noise, 1 sigma (default 1.0 N) */
    double noise_moment_nm;       /* (0.2 N m) */
    double bias_force_n[3];       /* Fx Fy Fz offsets (-3, 2, 12.5 N) */
    double bias_moment_nm[3];     /* (0.5, -0.3, 0.1 N m) */
    double mp_on_plate_y_m;       /* plate y of the MP joint at touchdown (0.10 m) */
    double emg_mvc_uv[SYNTH_N_EMG];/* MVC amplitudes (500 400 300 600 450 400 uV) */
    double emg_noise_uv;          /* baseline (5 uV) */
    double pre_touchdown_s;       /* unloaded plate before touchdown (0.5 s) */
    /* kinematic touchdown state: errors added to what the sidecar states
     * (0 = exact, the default), and the uncertainty the sidecar states */
    int add_kinematic_error;
    double sigma_angle_deg;       /* 1.0 */
    double sigma_rate_dps;        /* 20 */
    double sigma_velocity_mps;    /* 0.05 */
    double sigma_position_m;      /* 0.005 (CoM ahead of the MP) */
} synth_sensor;

void synth_sensor_defaults(synth_sensor *s);

/* What the sidecar says made the trial (besides the truth's effects). */
typedef struct synth_meta {
    uint64_t seed;
    const char *base_name;        /* landing: data trial ("back-somersault"); drop: "model.4" */
    const char *base_note;        /* free text about the base (e.g. overrides), may be NULL */
    const char *command;          /* the command line, may be NULL */
} synth_meta;

/* Write LOG and LOG.ini for the truth model. Returns 0, or -1 with a
 * message in err. */
int synth_write(const trial_model *truth, const synth_sensor *sens, const synth_meta *meta, const char *log_path,
                char *err, size_t err_size);

/* What the plate's electronics put out, sample by sample over the whole
 * log (1 kHz from its first sample): the load, the mat's resting weight,
 * the bias and the noise, before the bus's quantisation and int16 range.
 * A sensor chain (synth_alter.chain) may change it in place. */
#define SYNTH_N_PLATE 6
typedef struct synth_raw {
    long n;                         /* samples */
    double dt_s;                    /* 0.001 */
    const double *tau_s;            /* time since the true touchdown, per sample */
    double *plate[SYNTH_N_PLATE];   /* Fx Fy Fz (N), Mx My Mz (N m) */
    long zero_n;                    /* samples the plate's zeroing bit is set for (the first ones) */
} synth_raw;

/* How an independent generator (alt_*.c) changes what is written, without
 * going through the effect library: every field may be left zero / NULL. */
typedef struct synth_alter {
    const sim_record *rec;          /* the plate series after touchdown (NULL: the truth's run) */
    const gm_spec *neural;          /* the ramps the EMG follows (NULL: the truth's own) */
    void (*chain)(void *ctx, synth_raw *raw); /* the sensor chain, on the raw plate channels */
    void *chain_ctx;
    const trial_model *stated;      /* the touchdown state / drop velocities the sidecar states
                                       (NULL: the truth's, with the sensor's kinematic error if asked) */
    double stated_td_offset_s;      /* the sidecar's touchdown_t_us minus the true touchdown (a clock offset) */
    const char *hidden_id;          /* sidecar "effects =": what is hidden (NULL: the truth's effect uses) */
    const char *hidden_note;        /* a sentence on how it is hidden, with its parameters */
} synth_alter;

/* synth_write with an alteration (alt may be NULL: synth_write). */
int synth_write_alt(const trial_model *truth, const synth_sensor *sens, const synth_meta *meta,
                    const synth_alter *alt, const char *log_path, char *err, size_t err_size);

/* The muscle (gm_spec.mus index) behind EMG channel c (RIG-BUS order:
 * gastrocnemius, tibialis anterior, biceps femoris, vastus lateralis,
 * rectus femoris, gluteus maximus). */
int synth_emg_muscle(int channel);
/* A muscle's neural activation (0-2 scale) at t_s after touchdown: its
 * ramp WITHOUT the electromechanical delay (t < 0: the start level). */
double synth_neural_activation(const gm_spec *s, int muscle, double t_s);
/* Standard deviation (uV) of the raw EMG of channel c at activation a:
 * the amplitude that makes the rectified mean mvc·a/2, plus baseline. */
double synth_emg_sigma_uv(const synth_sensor *sens, int channel, double activation);

#endif
