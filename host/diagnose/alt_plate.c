/*
 * alt_plate.c — the plate's effect and the misstated inputs in other
 * forms than the library's candidates (alt.h).
 *
 * Plate low-pass: in the plate's electronics, on all six raw channels
 * (the noise, the bias and the mat's weight included), a causal 4th-order
 * Butterworth, two first-order RC stages, or a centred moving average (the
 * library's candidates: a 2nd-order Butterworth on the load, zero-phase or
 * causal; a causal 2nd-order Butterworth form was dropped from here when
 * the library gained that candidate — the forms must differ from it).
 * Misstated inputs: a camera scale error (every velocity and the CoM
 * placement off by one factor; since the sixth session's
 * td_velocity:scale candidate this is close to a library form, kept as
 * the regression of that candidate on this generator's code), a frame
 * rate error (every velocity and rate off by one factor, positions right)
 * or trial-by-trial velocity errors of one sign (the candidates: one
 * additive offset, or the scale error); one of the four vertical load
 * cells misreading (close to the plate_gain:cell_* candidates, kept
 * likewise), two diagonal cells misreading the opposite ways, or a
 * load-dependent sensitivity (the candidates: one gain on every channel,
 * on the vertical channel alone, or on one cell); a load on the plate while it was zeroed or the mat
 * settling onto it (the candidate: a constant offset); a clock offset with jitter or
 * drifting from trial to trial (the candidates: one constant offset, and
 * since the ninth session one offset per trial, which these two are), a
 * clock off by an offset and a rate, or samples stamped on arrival with a
 * latency that varies from sample to sample (neither a pure shift).
 */
#include "alt.h"

#include <math.h>

#include "host/model/series.h"

/* ------------------------------------------------------ low-pass --- */

static void butter4_chain(synth_raw *raw, const double *p)
{
    int c;
    for (c = 0; c < SYNTH_N_PLATE; ++c) {
        alt_butter_causal(raw->plate[c], raw->n, raw->dt_s, p[0], 4);
    }
}

static void rc2_chain(synth_raw *raw, const double *p)
{
    int c;
    for (c = 0; c < SYNTH_N_PLATE; ++c) {
        alt_rc_causal(raw->plate[c], raw->n, raw->dt_s, p[0], 2);
    }
}

static void average_chain(synth_raw *raw, const double *p)
{
    int c;
    for (c = 0; c < SYNTH_N_PLATE; ++c) {
        alt_moving_average(raw->plate[c], raw->n, raw->dt_s, p[0] * 1e-3);
    }
}

const alt_form alt_lowpass_butter4 = {
    "plate_lowpass", "butter4_causal",
    "a causal 4th-order Butterworth in the plate's amplifier (phase lag), on all six channels with their noise",
    EFFECT_LANDING | EFFECT_DROP, 0, 1, { { "cutoff_hz", 15.0, 45.0, 1, 0 } },
    NULL, NULL, NULL, butter4_chain, NULL
};

const alt_form alt_lowpass_rc2 = {
    "plate_lowpass", "rc2_causal",
    "two first-order RC stages at one corner (an amplifier's and the ADC's: Q = 0.5, phase lag), on all six channels",
    EFFECT_LANDING | EFFECT_DROP, 0, 1, { { "corner_hz", 20.0, 70.0, 1, 0 } },
    NULL, NULL, NULL, rc2_chain, NULL
};

const alt_form alt_lowpass_average = {
    "plate_lowpass", "moving_average",
    "a centred moving average (zero lag, sinc response) applied to the recorded channels",
    EFFECT_LANDING | EFFECT_DROP, 0, 1, { { "width_ms", 20.0, 45.0, 1, 0 } },
    NULL, NULL, NULL, average_chain, NULL
};

/* ------------------------------------------- per-trial draws --- */

/* SplitMix64's finaliser of z: a uniform value in (0, 1) */
static double mix_unit(unsigned long long z)
{
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return ((double)(z >> 11) + 0.5) / 9007199254740992.0;
}

static double trial_unit(const alt_where *w, int salt)
{
    return mix_unit(w->seed * 0x9E3779B97F4A7C15ull + (unsigned long long)(w->trial * 131 + salt) * 0xBF58476D1CE4E5B9ull);
}

/* --------------------------------------------- touchdown velocity --- */

static void camera_scale_misstate(trial_model *m, double *td_offset_s, const double *p, const alt_where *w)
{
    double f = 1.0 + p[0];
    (void)td_offset_s;
    (void)w;
    if (m->kind == EFFECT_LANDING) {
        m->gm.td.v_down_mps *= f;
        m->gm.td.v_horiz_mps *= f;
        m->gm.td.com_ahead_of_mp_m *= f;
    } else {
        m->drop.v_down_mps *= f;
        m->drop.v_horiz_mps *= f;
    }
}

static void per_trial_velocity_misstate(trial_model *m, double *td_offset_s, const double *p, const alt_where *w)
{
    /* each trial its own error, all of one sign: 0.6-1.4 x |p| */
    double d = p[0] * (0.6 + 0.8 * trial_unit(w, 1));
    (void)td_offset_s;
    if (m->kind == EFFECT_LANDING) {
        m->gm.td.v_down_mps += d;
    } else {
        m->drop.v_down_mps += d;
    }
}

const alt_form alt_velocity_scale = {
    "td_velocity", "camera_scale",
    "a camera scale error: every stated velocity and the CoM placement off by one factor",
    EFFECT_LANDING | EFFECT_DROP, 1, 1, { { "scale_error", 0.08, 0.16, 0, 1 } },
    NULL, NULL, NULL, NULL, camera_scale_misstate
};

/* The camera's frame rate misstated (a high-speed camera set to another
 * rate than the digitising software assumed): every time derivative the
 * video gives is off by one factor, the velocities and every angular rate
 * and the angular momentum, while positions and angles are right. The
 * library's candidates: one velocity component off by an amount, or a
 * scale error (velocities and the CoM placement, no rates). */
static void frame_rate_misstate(trial_model *m, double *td_offset_s, const double *p, const alt_where *w)
{
    double f = 1.0 + p[0];
    gm_spec_touchdown *td = &m->gm.td;
    (void)td_offset_s;
    (void)w;
    if (m->kind != EFFECT_LANDING) {
        m->drop.v_down_mps *= f;
        m->drop.v_horiz_mps *= f;
        return;
    }
    td->v_down_mps *= f;
    td->v_horiz_mps *= f;
    td->shoulder_dps *= f;
    td->hip_dps *= f;
    td->knee_dps *= f;
    td->ankle_dps *= f;
    td->mp_dps *= f;
    td->angular_momentum_kgm2ps *= f;
}

const alt_form alt_velocity_frame_rate = {
    "td_velocity", "frame_rate",
    "the camera's frame rate misstated: every velocity, angular rate and the angular momentum off by one factor, the "
    "positions right",
    EFFECT_LANDING, 1, 1, { { "rate_error", 0.08, 0.16, 0, 1 } },
    NULL, NULL, NULL, NULL, frame_rate_misstate
};

const alt_form alt_velocity_per_trial = {
    "td_velocity:vertical", "per_trial",
    "each trial's stated vertical velocity off by its own amount (0.6-1.4 x the size), all in one direction",
    EFFECT_LANDING | EFFECT_DROP, 1, 1, { { "velocity_error_mps", 0.45, 0.9, 0, 1 } },
    NULL, NULL, NULL, NULL, per_trial_velocity_misstate
};

/* ----------------------------------------------------- plate gain --- */

/* One of the plate's four vertical load cells misreads (a piezo cell's
 * charge amplifier set to the wrong sensitivity, or a cell failing). The
 * plate sums the cells: Fz = F1 + F2 + F3 + F4, Mx = -sum F_i y_i, My =
 * sum F_i x_i, so the error e F1 enters Fz and both moments, by a share
 * of the load that moves with the centre of pressure (a rigid plate on
 * four supports: F1 = Fz (1 + x/a)(1 + y/b) / 4). The cells sit at
 * (+-a, +-b) = (+-0.12, +-0.20) m, a Kistler 9281's 40 x 60 cm plate; the
 * one that misreads is the (+a, +b) cell. The share is of the load
 * (each channel less its mean over the zeroing window), so it is 1/4 while
 * the plate is unloaded. The library's candidates: one gain on every
 * channel, or on the vertical channel alone. */
#define CELL_X_M 0.12
#define CELL_Y_M 0.20
#define CELL_MIN_LOAD_N 50.0 /* below it the centre of pressure is noise: the share 1/4 */

static double channel_zero(const synth_raw *raw, int c)
{
    double zero = 0.0;
    long nz = raw->zero_n > 0 ? raw->zero_n : 1;
    long k;
    for (k = 0; k < nz && k < raw->n; ++k) {
        zero += raw->plate[c][k];
    }
    return zero / (double)nz;
}

/* cell (sx a, sy b) reads (1 + e) x its share of the load (sx, sy = +-1) */
static void cell_chain(synth_raw *raw, double sx, double sy, double e)
{
    double z_fz = channel_zero(raw, 2);
    double z_mx = channel_zero(raw, 3);
    double z_my = channel_zero(raw, 4);
    long k;
    for (k = 0; k < raw->n; ++k) {
        double fz = raw->plate[2][k] - z_fz;
        double share = 0.25;
        double f1;
        if (fz > CELL_MIN_LOAD_N) {
            double y = -(raw->plate[3][k] - z_mx) / fz;
            double x = (raw->plate[4][k] - z_my) / fz;
            share = 0.25 * (1.0 + sx * x / CELL_X_M) * (1.0 + sy * y / CELL_Y_M);
            share = share < 0.0 ? 0.0 : (share > 1.0 ? 1.0 : share);
        }
        f1 = share * fz;
        raw->plate[2][k] += e * f1;
        raw->plate[3][k] -= e * f1 * sy * CELL_Y_M;
        raw->plate[4][k] += e * f1 * sx * CELL_X_M;
    }
}

static void one_cell_chain(synth_raw *raw, const double *p)
{
    cell_chain(raw, 1.0, 1.0, p[0]);
}

/* Two cells misreading, diagonally opposite, the other way and by half as
 * much (two charge amplifiers' sensitivities set wrong): no single cell's
 * error and no one gain reproduces it. The second cell's share is taken
 * from the channels the first already changed, as a chain of two
 * amplifiers would not: the difference is second order in e (below
 * 10 % of it for |e| <= 0.8) and leaves the form what it is. */
static void two_cells_chain(synth_raw *raw, const double *p)
{
    cell_chain(raw, 1.0, 1.0, p[0]);
    cell_chain(raw, -1.0, -1.0, -0.5 * p[0]);
}

#define GAIN_LOAD_REF_N 2000.0

/* the load cells' sensitivity rises (or falls) with the load: every
 * channel scaled by 1 + e Fz_load / 2 kN */
static void gain_load_chain(synth_raw *raw, const double *p)
{
    double zero = channel_zero(raw, 2);
    long k;
    int c;
    for (k = 0; k < raw->n; ++k) {
        double g = 1.0 + p[0] * (raw->plate[2][k] - zero) / GAIN_LOAD_REF_N;
        for (c = 0; c < SYNTH_N_PLATE; ++c) {
            raw->plate[c][k] *= g;
        }
    }
}

const alt_form alt_gain_cell = {
    "plate_gain", "one_load_cell",
    "one of the plate's four vertical load cells misreads: an error in Fz and both moments by a share that moves with the centre of pressure",
    EFFECT_LANDING | EFFECT_DROP, 1, 1, { { "cell_gain_error", 0.4, 0.8, 0, 1 } },
    NULL, NULL, NULL, one_cell_chain, NULL
};

const alt_form alt_gain_two_cells = {
    "plate_gain", "two_cells",
    "two diagonally opposite load cells misread, the other way and by half as much: an error in Fz and both moments "
    "that neither one cell's error nor one gain reproduces",
    EFFECT_LANDING | EFFECT_DROP, 1, 1, { { "cell_gain_error", 0.4, 0.8, 0, 1 } },
    NULL, NULL, NULL, two_cells_chain, NULL
};

const alt_form alt_gain_load = {
    "plate_gain", "load_dependent",
    "a load-dependent sensitivity of every channel: 1 + e x Fz / 2 kN (the candidate: one constant gain)",
    EFFECT_LANDING | EFFECT_DROP, 1, 1, { { "error_per_2kn", 0.08, 0.2, 0, 1 } },
    NULL, NULL, NULL, gain_load_chain, NULL
};

/* --------------------------------------------------- plate offset --- */

/* The HAL zeroes the plate from a window sliding until the trigger (the
 * 200 samples ending 100 before it: about 0.3-0.1 s before touchdown,
 * hal/forceplate.h), so a constant offset never survives: only a load that
 * changes between the zero window and the landing does. At a landing's
 * peaks (4-10 kN) against its noise floor (4-9 %) such an offset is not
 * identifiable; the forms are drawn for drops (floor 0.5-0.7 %). */
#define BAD_ZERO_UNTIL_S -0.12 /* the load lifted 120 ms before touchdown */
#define BAD_ZERO_Y_M 0.30      /* where on the plate it rested */

static void bad_zero_chain(synth_raw *raw, const double *p)
{
    long k;
    for (k = 0; k < raw->n && raw->tau_s[k] < BAD_ZERO_UNTIL_S; ++k) {
        raw->plate[2][k] += p[0];
        raw->plate[3][k] -= p[0] * BAD_ZERO_Y_M;
    }
}

#define CREEP_TAU_S 0.25 /* the mat settling onto the plate after it was put down */

static void creep_chain(synth_raw *raw, const double *p)
{
    long k;
    for (k = 0; k < raw->n; ++k) {
        double t = (double)k * raw->dt_s;
        raw->plate[2][k] += p[0] * exp(-t / CREEP_TAU_S);
    }
}

const alt_form alt_offset_bad_zero = {
    "plate_offset", "bad_zero",
    "a load on the plate (a hand on the mat) while it was zeroed, lifted 120 ms before touchdown: the zero is wrong",
    EFFECT_DROP, 1, 1, { { "load_while_zeroing_n", 60.0, 200.0, 1, 0 } },
    NULL, NULL, NULL, bad_zero_chain, NULL
};

const alt_form alt_offset_creep = {
    "plate_offset", "creep",
    "the mat still settling onto the plate (a load decaying over 0.25 s from the log's start): the zero goes stale",
    EFFECT_DROP, 1, 1, { { "settling_load_n", 300.0, 900.0, 1, 0 } },
    NULL, NULL, NULL, creep_chain, NULL
};

/* --------------------------------------------------- clock offset --- */

static void clock_jitter_misstate(trial_model *m, double *td_offset_s, const double *p, const alt_where *w)
{
    (void)m;
    /* the sync pulse found with up to 2 ms of jitter */
    *td_offset_s = 1e-3 * (p[0] + 4.0 * (trial_unit(w, 2) - 0.5));
}

static void clock_drift_misstate(trial_model *m, double *td_offset_s, const double *p, const alt_where *w)
{
    (void)m;
    /* synchronised once, the clocks drifting apart from trial to trial */
    *td_offset_s = 1e-3 * p[0] * (0.5 + 0.5 * (double)w->trial);
}

const alt_form alt_clock_jitter = {
    "clock_offset", "jitter",
    "the kinematics' clock off the plate's by a constant plus up to 2 ms of jitter per trial",
    EFFECT_LANDING | EFFECT_DROP, 1, 1, { { "offset_ms", 4.0, 12.0, 0, 1 } },
    NULL, NULL, NULL, NULL, clock_jitter_misstate
};

const alt_form alt_clock_drift = {
    "clock_offset", "drift",
    "the clocks drifting apart over the session: trial j off by (0.5 + 0.5 j) x the offset",
    EFFECT_LANDING | EFFECT_DROP, 1, 1, { { "offset_ms", 4.0, 12.0, 0, 1 } },
    NULL, NULL, NULL, NULL, clock_drift_misstate
};

/* The two forms above are, since the ninth session, the library's own
 * clock_offset:per_trial candidate (a pure shift per trial): kept as its
 * regression here. The two below are timing errors that are not a shift. */

/* the plate's three channels re-timed: sample k reports the load at true
 * time source_t(k) (linear interpolation, read from a copy) */
static void retime_plate(sim_record *r, double (*source_t)(long k, double dt_s, double a), double a)
{
    double src[SIMREC_MAX];
    double *ch[3] = { r->fz_n, r->fy_n, r->mfz_nm };
    long n = r->n < SIMREC_MAX ? r->n : SIMREC_MAX;
    int c;
    long k;
    for (c = 0; c < 3; ++c) {
        for (k = 0; k < n; ++k) {
            src[k] = ch[c][k];
        }
        for (k = 0; k < n; ++k) {
            ch[c][k] = series_at(src, (int)n, r->dt_s, source_t(k, r->dt_s, a));
        }
    }
}

/* the time base t_plate = s t: the load at true time t reported at t / s */
static double stretched_t(long k, double dt_s, double s)
{
    return (double)k * dt_s * s;
}

static void rate_through(sim_record *r, const double *p)
{
    /* the plate's converter runs rate_pct fast: what happens t after
     * touchdown is stamped t / (1 + rate) (the EMG, on its own converter,
     * is not stretched; the offset moves both); a fast clock reads past
     * the record's end, where the last value holds */
    retime_plate(r, stretched_t, 1.0 + 1e-2 * p[1]);
}

static void rate_misstate(trial_model *m, double *td_offset_s, const double *p, const alt_where *w)
{
    (void)m;
    (void)w;
    *td_offset_s = 1e-3 * p[0];
}

const alt_form alt_clock_rate = {
    "clock_offset", "rate",
    "the plate's clock off by an offset and running fast or slow by a rate error (a sample rate misstated, "
    "1024 Hz logged as 1000 Hz is 2.4 %): the record stretched about touchdown, not only shifted",
    EFFECT_LANDING | EFFECT_DROP, 1, 2, { { "offset_ms", 2.0, 8.0, 0, 1 }, { "rate_pct", 1.0, 4.0, 0, 1 } },
    NULL, NULL, rate_through, NULL, rate_misstate
};

/* the bus's frames stamped on arrival: each plate sample late by its own
 * latency, uniform in [0, 2 x the mean] (SplitMix64 of the sample index:
 * the same pattern in every trial). The EMG shares the bus: the mean moves
 * it with the plate (the stated touchdown early by the mean, below), the
 * sample-to-sample part is put on the plate's channels (here) */
static double latency_t(long k, double dt_s, double mean_s)
{
    double unit = mix_unit((unsigned long long)k * 0x9E3779B97F4A7C15ull + 0xD6E8FEB86659FD93ull);
    return (double)k * dt_s - mean_s * (2.0 * unit - 1.0);
}

static void latency_through(sim_record *r, const double *p)
{
    retime_plate(r, latency_t, 1e-3 * p[0]);
}

static void latency_misstate(trial_model *m, double *td_offset_s, const double *p, const alt_where *w)
{
    (void)m;
    (void)w;
    /* plate and EMG late by the mean: the kinematics' touchdown early on their clock */
    *td_offset_s = -1e-3 * p[0];
}

const alt_form alt_clock_latency = {
    "clock_offset", "receive_latency",
    "the plate's samples time-stamped on arrival, each late by its own latency (uniform, up to twice the mean): "
    "a shift by the mean with a jitter from sample to sample, where the library's forms shift whole trials",
    EFFECT_LANDING | EFFECT_DROP, 1, 1, { { "mean_latency_ms", 2.0, 8.0, 0, 0 } },
    NULL, NULL, latency_through, NULL, latency_misstate
};
