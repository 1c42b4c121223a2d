/*
 * synth.c — write a SYNTHETIC recorded trial (synth.h).
 */
#include "synth.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/candump_log.h"
#include "hal/rig_bus.h"
#include "host/model/series.h"
#include "host/model/touchdown.h"

#define SAMPLE_US 1000
#define T0_US 1700000000000000ll /* arbitrary epoch of the first sample */
#define IFACE "synthetic"
#define TD_FRAMES_BEFORE_S 0.005

static const char *const emg_names[SYNTH_N_EMG] = { "gastrocnemius", "tibialis_anterior", "biceps_femoris",
                                                    "vastus_lateralis", "rectus_femoris", "gluteus_maximus" };
/* gm_spec.mus index behind each EMG channel (ankle ext/flex, knee flex/ext, hip flex/ext) */
static const int emg_muscle[SYNTH_N_EMG] = { 0, 1, 3, 2, 5, 4 };

void synth_sensor_defaults(synth_sensor *s)
{
    static const double mvc[SYNTH_N_EMG] = { 500, 400, 300, 600, 450, 400 };
    int i;
    memset(s, 0, sizeof *s);
    s->noise_force_n = 1.0;
    s->noise_moment_nm = 0.2;
    s->bias_force_n[0] = -3.0;
    s->bias_force_n[1] = 2.0;
    s->bias_force_n[2] = 12.5;
    s->bias_moment_nm[0] = 0.5;
    s->bias_moment_nm[1] = -0.3;
    s->bias_moment_nm[2] = 0.1;
    s->mp_on_plate_y_m = 0.10;
    for (i = 0; i < SYNTH_N_EMG; ++i) {
        s->emg_mvc_uv[i] = mvc[i];
    }
    s->emg_noise_uv = 5.0;
    s->pre_touchdown_s = 0.5;
    s->sigma_angle_deg = 1.0;
    s->sigma_rate_dps = 20.0;
    s->sigma_velocity_mps = 0.05;
    s->sigma_position_m = 0.005;
}

int synth_emg_muscle(int channel)
{
    return emg_muscle[channel];
}

double synth_neural_activation(const gm_spec *s, int muscle, double t_s)
{
    const gm_spec_muscle *m = &s->mus[muscle];
    double x = (m->act_duration_s > 0.0) ? t_s / m->act_duration_s : 1.0;
    double q;
    x = x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
    q = x * x * x * (x * (6.0 * x - 15.0) + 10.0);
    return m->act_start + (m->act_end - m->act_start) * q;
}

double synth_emg_sigma_uv(const synth_sensor *sens, int channel, double activation)
{
    /* E|X| = sigma sqrt(2/pi): sigma = mvc (a/2) sqrt(pi/2) reads a/2 of MVC */
    double a = activation > 0.0 ? activation : 0.0;
    double s1 = sens->emg_mvc_uv[channel] * 0.5 * a * sqrt(M_PI / 2.0);
    return sqrt(s1 * s1 + sens->emg_noise_uv * sens->emg_noise_uv);
}

/* --------------------------------------------------------- random --- */

typedef struct rng {
    uint64_t s;
} rng;

static uint64_t rng_next(rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double rng_uniform(rng *r)
{
    return ((double)(rng_next(r) >> 11) + 0.5) / 9007199254740992.0;
}

static double rng_gauss(rng *r)
{
    double u1 = rng_uniform(r);
    double u2 = rng_uniform(r);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

/* ------------------------------------------------------- the log --- */

static double rec_at(const sim_record *r, const double *y, double t_s)
{
    return series_at(y, r->n, r->dt_s, t_s);
}

static int put_line(FILE *out, const hal_can_frame *f)
{
    char line[CANDUMP_LINE_MAX];
    int len = candump_format_line(line, sizeof line, f, IFACE);
    return (len > 0 && fwrite(line, 1, (size_t)len, out) == (size_t)len) ? 0 : -1;
}

/* encode phys[] into msg id at t_us; returns clamped-value count or -1 on a write error */
static int put_msg(FILE *out, uint32_t id, const double *phys, int64_t t_us)
{
    hal_can_frame f;
    const rig_message *m = rig_message_by_id(id);
    int clamped;
    memset(&f, 0, sizeof f);
    clamped = rig_encode(m, phys, &f);
    f.t_us = t_us;
    return put_line(out, &f) == 0 ? clamped : -1;
}

/* a sensor frame: three channels, seq, status bits. Plate frames: bit 0
 * saturated (a channel had to be clamped to the int16 range), bit 1
 * trigger, bit 2 zeroing; EMG frames: bit 0 lead-off (never set here; a
 * clamped EMG value sits at full scale, which the HAL flags by value). */
static int put_sensor(FILE *out, uint32_t id, const double ch[3], unsigned seq, int trigger, int zeroing,
                      int64_t t_us, long *saturated)
{
    double phys[RIG_MAX_SIGNALS];
    hal_can_frame probe;
    const rig_message *m = rig_message_by_id(id);
    int clamped;
    int i;
    memset(phys, 0, sizeof phys);
    for (i = 0; i < 3; ++i) {
        phys[i] = ch[i];
    }
    phys[3] = (double)seq;
    clamped = rig_encode(m, phys, &probe);
    if (clamped > 0) {
        (*saturated)++;
    }
    if (m->n_signals >= 7) {
        phys[4] = clamped > 0 ? 1.0 : 0.0;
        phys[5] = trigger ? 1.0 : 0.0;
        phys[6] = zeroing ? 1.0 : 0.0;
    }
    return put_msg(out, id, phys, t_us) < 0 ? -1 : 0;
}

static double rest_plate_n(const trial_model *truth)
{
    double w = 0.0;
    int i;
    if (truth->kind == EFFECT_LANDING) {
        gm_spec s;
        trial_model_gm_spec(truth, &s);
        for (i = 0; i < s.mat.n_springs - 1; ++i) {
            w += s.mat.layer_mass_kg[i] * s.gravity_mps2;
        }
    } else {
        drop_spec s;
        trial_model_drop_spec(truth, &s);
        for (i = 0; i < s.n_springs - 1; ++i) {
            w += s.layer_mass_kg[i] * s.gravity_mps2;
        }
    }
    return w;
}

/* TD_BODY carries the trunk's angle from the vertical and its rate (+
 * forward, host/rig/td_frames.h): those of the touchdown state itself,
 * whichever way the trial gave its posture (a trunk angle, a shank angle,
 * the CoM's place over the MP) and its spin (the angular momentum). They
 * were sent as 0 and 0 for a trial without a trunk angle, so a rig built
 * the landing from another state than the recording's (issue 15, the live
 * path: the handspring's PRED_GRF peaked 329 N low and 8 ms early). */
static void trunk_of_state(const gm_spec *s, double *angle_deg, double *rate_dps)
{
    static gm_spec st;
    const double deg = M_PI / 180.0;
    st = *s;
    gm_touchdown_d(&st);
    *angle_deg = 90.0 - st.q0[6] / deg;  /* host/model/touchdown.c: trunk φ = 90° − trunk_deg */
    *rate_dps = -st.qd0[6] / deg;        /* + forward = clockwise for a gymnast facing +x */
}

static int write_td_frames(FILE *out, const gm_spec *s, int64_t t_us)
{
    const gm_spec_touchdown *t = &s->td;
    double body[4] = { -t->v_down_mps, t->v_horiz_mps, 0.0, 0.0 };
    double angles[4] = { t->shoulder_deg, t->hip_deg, t->knee_deg, t->ankle_deg };
    double rates[4] = { t->shoulder_dps, t->hip_dps, t->knee_dps, t->ankle_dps };
    trunk_of_state(s, &body[2], &body[3]);
    if (put_msg(out, RIG_ID_TD_BODY, body, t_us) < 0 || put_msg(out, RIG_ID_TD_ANGLES, angles, t_us + 120) < 0 ||
        put_msg(out, RIG_ID_TD_RATES, rates, t_us + 240) < 0) {
        return -1;
    }
    return 0;
}

/* --------------------------------------------------- the sidecar --- */

#define SRC "; landing synth"

static void write_touchdown(FILE *f, const gm_spec_touchdown *t, int with_error)
{
    const char *why = with_error ? "; landing synth (the truth plus the synthetic kinematics' error)"
                                 : "; landing synth (the truth: exact synthetic kinematics)";
    fprintf(f, "\n[touchdown]\n");
    fprintf(f, "skill = %s %s\n", t->skill[0] ? t->skill : "synthetic", SRC);
    fprintf(f, "travel = %s %s\n", t->travel_forward ? "forward" : "backward", SRC);
    fprintf(f, "vertical_velocity_mps = %.6f %s\n", t->v_down_mps, why);
    fprintf(f, "horizontal_velocity_mps = %.6f %s\n", t->v_horiz_mps, why);
    fprintf(f, "shoulder_deg = %.5f %s\nhip_deg = %.5f %s\nknee_deg = %.5f %s\nankle_deg = %.5f %s\n",
            t->shoulder_deg, why, t->hip_deg, why, t->knee_deg, why, t->ankle_deg, why);
    fprintf(f, "mp_deg = %.5f %s\nelbow_deg = %.5f %s\n", t->mp_deg, why, t->elbow_deg, why);
    fprintf(f, "shoulder_dps = %.4f %s\nhip_dps = %.4f %s\nknee_dps = %.4f %s\nankle_dps = %.4f %s\nmp_dps = %.4f %s\n",
            t->shoulder_dps, why, t->hip_dps, why, t->knee_dps, why, t->ankle_dps, why, t->mp_dps, why);
    if (t->have_trunk_angle) {
        fprintf(f, "trunk_deg = %.5f %s\n", t->trunk_deg, why);
    }
    if (t->have_shank_angle) {
        fprintf(f, "shank_deg = %.5f %s\n", t->shank_deg, why);
    }
    if (t->have_foot_pitch) {
        fprintf(f, "foot_pitch_deg = %.5f %s\n", t->foot_pitch_deg, why);
    }
    if (!t->have_trunk_angle && !t->have_shank_angle && !t->have_foot_pitch) {
        fprintf(f, "com_ahead_of_mp_m = %.6f %s\n", t->com_ahead_of_mp_m, why);
    }
    fprintf(f, "angular_momentum_kgm2ps = %.5f %s\n", t->angular_momentum_kgm2ps, why);
    fprintf(f, "duration_s = %.4f %s\n", t->duration_s, SRC);
}

/* what the sidecar says besides the truth */
typedef struct sidecar_info {
    const char *log_path;
    const trial_model *truth;
    const trial_model *stated;
    const synth_sensor *sens;
    const synth_meta *meta;
    const synth_alter *alt;       /* may be NULL */
    int64_t td_us;                /* the touchdown the sidecar states */
    long n_samples, frames, saturated;
} sidecar_info;

static void write_sidecar_synthetic(FILE *f, const sidecar_info *si)
{
    const trial_model *truth = si->truth;
    const synth_meta *meta = si->meta;
    effect_base eb = trial_model_base(truth);
    int n_effects = 0;
    int i;
    int k;
    fprintf(f, "\n[synthetic]\n");
    fprintf(f, "note = SYNTHETIC DATA - NOT A MEASUREMENT %s\n", SRC);
    fprintf(f, "generator = landing synth (host/diagnose/synth.c) %s\n", SRC);
    fprintf(f, "seed = %llu %s\n", (unsigned long long)meta->seed, SRC);
    fprintf(f, "number = %s %s (number type of the simulation)\n", truth->use_double ? "double" : "fixed", SRC);
    fprintf(f, "base = %s %s (the data the model was built from)\n", meta->base_name ? meta->base_name : "-", SRC);
    if (meta->base_note != NULL) {
        fprintf(f, "base_note = %s %s\n", meta->base_note, SRC);
    }
    if (truth->kind == EFFECT_LANDING) {
        fprintf(f, "actuator_model = %d %s\nwobble = %s %s\n", truth->gm.actuator_model, SRC,
                truth->gm.wobble_on ? "yes" : "no", SRC);
    }
    fprintf(f, "effects = ");
    if (si->alt != NULL && si->alt->hidden_id != NULL) {
        fprintf(f, "%s", si->alt->hidden_id);
        n_effects++;
    }
    for (i = 0; i < truth->n_uses; ++i) {
        char id[64];
        effect_id(id, sizeof id, truth->use[i].def, truth->use[i].variant);
        fprintf(f, "%s%s", n_effects++ ? "," : "", id);
    }
    fprintf(f, "%s %s (hidden in this trial; none = the base model alone)\n", n_effects ? "" : "none", SRC);
    if (si->alt != NULL && si->alt->hidden_note != NULL) {
        fprintf(f, "\n[synthetic.independent]\n");
        fprintf(f, "generator = host/diagnose/alt_*.c, not the effect library %s\n", SRC);
        fprintf(f, "hidden = %s %s\n", si->alt->hidden_note, SRC);
    }
    for (i = 0; i < truth->n_uses; ++i) {
        const effect_use *u = &truth->use[i];
        char id[64];
        char desc[256];
        effect_id(id, sizeof id, u->def, u->variant);
        effect_describe_use(desc, sizeof desc, u, &eb);
        fprintf(f, "\n[synthetic.effect.%d]\n", i + 1);
        fprintf(f, "id = %s %s\n", id, SRC);
        for (k = 0; k < u->def->n_params; ++k) {
            fprintf(f, "%s = %.9g %s\n", u->def->param[k].name, u->p[k], SRC);
        }
        fprintf(f, "described = %s %s\n", desc, SRC);
    }
}

static void write_sidecar_recording(FILE *f, const sidecar_info *si, const char *base_log)
{
    const trial_model *truth = si->truth;
    const synth_sensor *sens = si->sens;
    int i;
    fprintf(f, "\n[recording]\n");
    fprintf(f, "kind = %s %s\n", truth->kind == EFFECT_LANDING ? "landing" : "drop", SRC);
    if (truth->kind == EFFECT_LANDING && si->meta->base_name != NULL) {
        fprintf(f, "data_trial = %s %s (data/trials: the gymnast and the activations of this landing)\n",
                si->meta->base_name, SRC);
    }
    fprintf(f, "log = %s %s (candump -l; interface name 'synthetic')\n", base_log, SRC);
    fprintf(f, "samples = %ld %s\nframes = %ld %s\nsaturated_frames = %ld %s\n", si->n_samples, SRC, si->frames, SRC,
            si->saturated, SRC);
    fprintf(f, "sample_rate_hz = 1000 %s\n", SRC);
    fprintf(f, "first_sample_t_us = %lld %s\n", (long long)T0_US, SRC);
    fprintf(f, "touchdown_t_us = %lld %s (kinematic touchdown: the contact reaches the mat surface)\n",
            (long long)si->td_us, SRC);
    fprintf(f, "pre_touchdown_s = %.4f %s\nduration_s = %.4f %s (after touchdown)\n", sens->pre_touchdown_s, SRC,
            truth->duration_s, SRC);
    fprintf(f, "plate_y_axis = facing %s (Fy and the centre of pressure along the way the gymnast faces)\n", SRC);
    fprintf(f, "mp_on_plate_y_m = %.4f %s (plate y of the MP joint at touchdown)\n", sens->mp_on_plate_y_m, SRC);
    fprintf(f, "noise_force_n = %.4g %s\nnoise_moment_nm = %.4g %s\n", sens->noise_force_n, SRC,
            sens->noise_moment_nm, SRC);
    fprintf(f, "bias_fx_n = %.4g %s\nbias_fy_n = %.4g %s\nbias_fz_n = %.4g %s (plus the mat's resting weight)\n",
            sens->bias_force_n[0], SRC, sens->bias_force_n[1], SRC, sens->bias_force_n[2], SRC);
    for (i = 0; i < SYNTH_N_EMG; ++i) {
        fprintf(f, "emg.%s.mvc_uv = %.4g %s\n", emg_names[i], sens->emg_mvc_uv[i], SRC);
    }
    fprintf(f, "emg_noise_uv = %.4g %s\n", sens->emg_noise_uv, SRC);
    fprintf(f, "kinematic_error_added = %s %s\n", sens->add_kinematic_error ? "yes" : "no", SRC);
    fprintf(f, "sigma_angle_deg = %.4g %s (stated uncertainty of the touchdown angles)\n", sens->sigma_angle_deg, SRC);
    fprintf(f, "sigma_rate_dps = %.4g %s\nsigma_velocity_mps = %.4g %s\nsigma_position_m = %.4g %s\n",
            sens->sigma_rate_dps, SRC, sens->sigma_velocity_mps, SRC, sens->sigma_position_m, SRC);
}

static int write_sidecar(const char *path, const sidecar_info *si)
{
    FILE *f = fopen(path, "w");
    const char *base_log = strrchr(si->log_path, '/');
    if (f == NULL) {
        return -1;
    }
    base_log = base_log ? base_log + 1 : si->log_path;
    fprintf(f, "# SYNTHETIC DATA - NOT A MEASUREMENT.\n"
               "# %s was written by `landing synth` (host/diagnose/synth.c) from the gymnast-mat model: no\n"
               "# gymnast, rig or mat was involved, and no number in it describes a real landing.\n"
               "# The sections say which effects, parameters, seed and sensor model made it.\n",
            base_log);
    if (si->meta->command != NULL) {
        fprintf(f, "# command: %s\n", si->meta->command);
    }
    write_sidecar_synthetic(f, si);
    write_sidecar_recording(f, si, base_log);
    if (si->truth->kind == EFFECT_LANDING) {
        write_touchdown(f, &si->stated->gm.td, si->sens->add_kinematic_error);
    } else {
        const drop_spec *d = &si->stated->drop;
        fprintf(f, "\n[drop]\n");
        fprintf(f, "mat_model = %s %s (data/mat/ch3-models.ini)\n", si->meta->base_name ? si->meta->base_name : "-",
                SRC);
        fprintf(f, "impactor_mass_kg = %.4f %s\n", d->impactor_mass_kg, SRC);
        fprintf(f, "v_down_mps = %.6f %s (impact velocity as the video gave it)\n", d->v_down_mps, SRC);
        fprintf(f, "v_horiz_mps = %.6f %s\n", d->v_horiz_mps, SRC);
    }
    return fclose(f) == 0 ? 0 : -1;
}

/* the touchdown state as the (synthetic) kinematics system measured it */
static void stated_touchdown(trial_model *m, const synth_sensor *s, rng *r)
{
    if (!s->add_kinematic_error) {
        return;
    }
    if (m->kind == EFFECT_LANDING) {
        gm_spec_touchdown *t = &m->gm.td;
        t->v_down_mps += s->sigma_velocity_mps * rng_gauss(r);
        t->v_horiz_mps += s->sigma_velocity_mps * rng_gauss(r);
        t->shoulder_deg += s->sigma_angle_deg * rng_gauss(r);
        t->hip_deg += s->sigma_angle_deg * rng_gauss(r);
        t->knee_deg += s->sigma_angle_deg * rng_gauss(r);
        t->ankle_deg += s->sigma_angle_deg * rng_gauss(r);
        t->shoulder_dps += s->sigma_rate_dps * rng_gauss(r);
        t->hip_dps += s->sigma_rate_dps * rng_gauss(r);
        t->knee_dps += s->sigma_rate_dps * rng_gauss(r);
        t->ankle_dps += s->sigma_rate_dps * rng_gauss(r);
        t->com_ahead_of_mp_m += s->sigma_position_m * rng_gauss(r);
    } else {
        m->drop.v_down_mps += s->sigma_velocity_mps * rng_gauss(r);
    }
}

/* ------------------------------------------------------ the writer --- */

/* everything one log needs, built in steps */
typedef struct synth_job {
    const trial_model *truth;
    const synth_sensor *sens;
    const synth_alter *alt;       /* may be NULL */
    sim_record *rec;              /* the plate series after touchdown */
    const sim_record *plate;      /* rec, or the alteration's */
    gm_spec neural;               /* landing: the ramps the EMG follows */
    double emg_lag_s;             /* the truth's effects move the EMG this much later (a clock offset) */
    int n_chain;                  /* the truth's effects in the plate's own chain: run on the raw */
    effect_use chain[TM_MAX_USES];/*   channels, noise included, not on the load */
    trial_model stated;
    rng r;
    long pre, n;
    int64_t td_us;                /* the true touchdown on the bus clock */
    double rest_w;
    double *block;                /* one allocation for the series below */
    double *tau_s;
    double *load_fz;              /* the load alone (the trigger bit) */
    double *emg[SYNTH_N_EMG];
    synth_raw raw;
    long frames, saturated;
} synth_job;

/* The truth's effects as a real rig would show them: one in the plate's
 * chain (a filter) acts on what the plate puts out, its noise included,
 * so it is taken out of the model run and applied to the raw channels
 * (job_chain); one that moves the plate's clock moves the EMG too. */
static void split_uses(synth_job *j, trial_model *run)
{
    int i;
    *run = *j->truth;
    run->n_uses = 0;
    for (i = 0; i < j->truth->n_uses; ++i) {
        const effect_use *u = &j->truth->use[i];
        if (u->def->emg_lag_ms != NULL) {
            j->emg_lag_s += 1e-3 * u->def->emg_lag_ms(u->p);
        }
        if (u->def->in_plate_chain && u->def->post != NULL) {
            j->chain[j->n_chain++] = *u;
        } else {
            run->use[run->n_uses++] = *u;
        }
    }
}

static int job_plate_series(synth_job *j, char *err, size_t err_size)
{
    const trial_model *truth = j->truth;
    trial_model run;
    if (j->alt != NULL && j->alt->rec != NULL) {
        j->plate = j->alt->rec;
    } else {
        j->rec = malloc(sizeof *j->rec);
        if (j->rec == NULL) {
            snprintf(err, err_size, "out of memory");
            return -1;
        }
        split_uses(j, &run);
        run.mp_on_plate_y_m = j->sens->mp_on_plate_y_m;
        if (trial_model_run(&run, j->rec) != 0) {
            snprintf(err, err_size, "the model run failed (non-finite output): nothing written");
            return -1;
        }
        j->plate = j->rec;
    }
    memset(&j->neural, 0, sizeof j->neural);
    if (truth->kind == EFFECT_LANDING) {
        if (j->alt != NULL && j->alt->neural != NULL) {
            j->neural = *j->alt->neural;
        } else {
            trial_model_gm_spec(truth, &j->neural);
        }
    }
    return 0;
}

static int job_alloc(synth_job *j, char *err, size_t err_size)
{
    /* tau, the load, 6 plate channels, 6 EMG channels */
    const int n_series = 2 + SYNTH_N_PLATE + SYNTH_N_EMG;
    int c;
    j->block = malloc(sizeof(double) * (size_t)j->n * (size_t)n_series);
    if (j->block == NULL) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    j->tau_s = j->block;
    j->load_fz = j->block + j->n;
    for (c = 0; c < SYNTH_N_PLATE; ++c) {
        j->raw.plate[c] = j->block + (size_t)(2 + c) * (size_t)j->n;
    }
    for (c = 0; c < SYNTH_N_EMG; ++c) {
        j->emg[c] = j->block + (size_t)(2 + SYNTH_N_PLATE + c) * (size_t)j->n;
    }
    j->raw.n = j->n;
    j->raw.dt_s = SAMPLE_US * 1e-6;
    j->raw.tau_s = j->tau_s;
    j->raw.zero_n = 100;
    return 0;
}

/* the plate's outputs and the EMG, sample by sample (the noise drawn in
 * the order the log's frames carry it) */
static void job_fill(synth_job *j)
{
    const synth_sensor *sens = j->sens;
    const sim_record *rec = j->plate;
    long k;
    int c;
    for (k = 0; k < j->n; ++k) {
        int64_t t_us = T0_US + (int64_t)k * SAMPLE_US;
        double tau = (double)(t_us - j->td_us) * 1e-6; /* time since touchdown */
        double fz = 0.0, fy = 0.0, mfz = 0.0;
        if (tau >= 0.0) {
            fz = rec_at(rec, rec->fz_n, tau);
            fy = rec_at(rec, rec->fy_n, tau);
            mfz = rec_at(rec, rec->mfz_nm, tau);
        }
        j->tau_s[k] = tau;
        j->load_fz[k] = fz;
        /* FP_FORCE: Fx, Fy, Fz as the plate reads them (mat weight, bias, noise) */
        j->raw.plate[0][k] = sens->bias_force_n[0] + sens->noise_force_n * rng_gauss(&j->r);
        j->raw.plate[1][k] = fy + sens->bias_force_n[1] + sens->noise_force_n * rng_gauss(&j->r);
        j->raw.plate[2][k] = fz + j->rest_w + sens->bias_force_n[2] + sens->noise_force_n * rng_gauss(&j->r);
        /* FP_MOMENT: Mx = -Fz y_cop, y_cop = MP's plate y + the model's CoP offset */
        j->raw.plate[3][k] = -(mfz + fz * sens->mp_on_plate_y_m) + sens->bias_moment_nm[0] +
                             sens->noise_moment_nm * rng_gauss(&j->r);
        j->raw.plate[4][k] = sens->bias_moment_nm[1] + sens->noise_moment_nm * rng_gauss(&j->r);
        j->raw.plate[5][k] = sens->bias_moment_nm[2] + sens->noise_moment_nm * rng_gauss(&j->r);
        for (c = 0; c < SYNTH_N_EMG; ++c) {
            double a = (j->truth->kind == EFFECT_LANDING)
                           ? synth_neural_activation(&j->neural, emg_muscle[c], tau - j->emg_lag_s)
                           : 0.0;
            j->emg[c][k] = synth_emg_sigma_uv(sens, c, a) * rng_gauss(&j->r);
        }
    }
}

/* two raw channels through a chain effect's post, from their first value
 * (the post's series start from the unloaded plate, 0) */
static void chain_pair(const effect_use *u, double *a, double *b, double *c, long n, sim_record *r)
{
    double *ch[3] = { a, b, c };
    double *rs[3] = { r->fz_n, r->fy_n, r->mfz_nm };
    double base[3];
    int m;
    long k;
    memset(r, 0, sizeof *r);
    r->n = (int)n;
    r->dt_s = SAMPLE_US * 1e-6;
    r->finite = 1;
    for (m = 0; m < 3; ++m) {
        base[m] = ch[m][0];
        for (k = 0; k < n; ++k) {
            rs[m][k] = ch[m][k] - base[m];
        }
    }
    u->def->post(r, u->variant, u->p);
    for (m = 0; m < 3; ++m) {
        for (k = 0; k < n; ++k) {
            ch[m][k] = rs[m][k] + base[m];
        }
    }
}

static void job_chain(synth_job *j)
{
    sim_record *r;
    int i;
    if (j->n_chain == 0 || j->n > SIMREC_MAX || (r = malloc(sizeof *r)) == NULL) {
        return;
    }
    for (i = 0; i < j->n_chain; ++i) {
        chain_pair(&j->chain[i], j->raw.plate[2], j->raw.plate[1], j->raw.plate[3], j->n, r);
        chain_pair(&j->chain[i], j->raw.plate[0], j->raw.plate[4], j->raw.plate[5], j->n, r);
    }
    free(r);
}

static int job_write_log(synth_job *j, FILE *out)
{
    int td_sent = 0;
    int rc = 0;
    long k;
    for (k = 0; k < j->n && rc == 0; ++k) {
        int64_t t_us = T0_US + (int64_t)k * SAMPLE_US;
        double ch[3];
        unsigned seq = (unsigned)(k % 256);
        int trigger = j->load_fz[k] > 25.0;
        int zeroing = k < j->raw.zero_n;
        int c;
        if (!td_sent && j->tau_s[k] >= -TD_FRAMES_BEFORE_S && j->truth->kind == EFFECT_LANDING) {
            /* the kinematics system's touchdown frames, just before contact */
            rc = write_td_frames(out, &j->stated.gm, t_us - 600);
            j->frames += 3;
            td_sent = 1;
        }
        for (c = 0; c < 3; ++c) {
            ch[c] = j->raw.plate[c][k];
        }
        rc |= put_sensor(out, RIG_ID_FP_FORCE, ch, seq, trigger, zeroing, t_us, &j->saturated);
        for (c = 0; c < 3; ++c) {
            ch[c] = j->raw.plate[3 + c][k];
        }
        rc |= put_sensor(out, RIG_ID_FP_MOMENT, ch, seq, trigger, zeroing, t_us + 120, &j->saturated);
        rc |= put_sensor(out, RIG_ID_EMG_A, (const double[3]){ j->emg[0][k], j->emg[1][k], j->emg[2][k] }, seq, 0, 0,
                         t_us + 240, &j->saturated);
        rc |= put_sensor(out, RIG_ID_EMG_B, (const double[3]){ j->emg[3][k], j->emg[4][k], j->emg[5][k] }, seq, 0, 0,
                         t_us + 360, &j->saturated);
        j->frames += 4;
    }
    return rc;
}

static int job_setup(synth_job *j, const synth_meta *meta, char *err, size_t err_size)
{
    static const double td_frac_max = 0.999; /* touchdown phase within its millisecond */
    long n_after = (long)(j->truth->duration_s * 1000.0 + 0.5) + 1;
    j->pre = (long)(j->sens->pre_touchdown_s * 1000.0 + 0.5);
    j->n = j->pre + n_after;
    j->r.s = meta->seed * 0x2545F4914F6CDD1Dull + 0x1234567ull;
    if (job_plate_series(j, err, err_size) != 0 || job_alloc(j, err, err_size) != 0) {
        return -1;
    }
    j->rest_w = rest_plate_n(j->truth);
    j->td_us = T0_US + (int64_t)j->pre * SAMPLE_US + (int64_t)(rng_uniform(&j->r) * td_frac_max * SAMPLE_US);
    /* what the kinematics state: the truth, or the alteration's misstated
     * inputs, with the sensor's random error on top if asked for */
    j->stated = (j->alt != NULL && j->alt->stated != NULL) ? *j->alt->stated : *j->truth;
    stated_touchdown(&j->stated, j->sens, &j->r);
    return 0;
}

int synth_write_alt(const trial_model *truth, const synth_sensor *sens, const synth_meta *meta,
                    const synth_alter *alt, const char *log_path, char *err, size_t err_size)
{
    synth_job j;
    sidecar_info si;
    FILE *out;
    char side[1024];
    int rc;
    memset(&j, 0, sizeof j);
    j.truth = truth;
    j.sens = sens;
    j.alt = alt;
    rc = job_setup(&j, meta, err, err_size);
    if (rc == 0) {
        job_fill(&j);
        job_chain(&j);
        if (alt != NULL && alt->chain != NULL) {
            alt->chain(alt->chain_ctx, &j.raw);
        }
        out = fopen(log_path, "w");
        if (out == NULL) {
            snprintf(err, err_size, "%s: cannot write: %s", log_path, strerror(errno));
            rc = -1;
        } else if ((job_write_log(&j, out) != 0) | (fclose(out) != 0)) {
            snprintf(err, err_size, "%s: write error", log_path);
            rc = -1;
        }
    }
    if (rc == 0) {
        memset(&si, 0, sizeof si);
        si.log_path = log_path;
        si.truth = truth;
        si.stated = &j.stated;
        si.sens = sens;
        si.meta = meta;
        si.alt = alt;
        si.td_us = j.td_us + (int64_t)llround((alt != NULL ? alt->stated_td_offset_s : 0.0) * 1e6);
        si.n_samples = j.n;
        si.frames = j.frames;
        si.saturated = j.saturated;
        snprintf(side, sizeof side, "%s.ini", log_path);
        if (write_sidecar(side, &si) != 0) {
            snprintf(err, err_size, "%s: write error", side);
            rc = -1;
        }
    }
    free(j.rec);
    free(j.block);
    return rc;
}

int synth_write(const trial_model *truth, const synth_sensor *sens, const synth_meta *meta, const char *log_path,
                char *err, size_t err_size)
{
    return synth_write_alt(truth, sens, meta, NULL, log_path, err, err_size);
}
