/*
 * shape.c — what a disagreement looks like, in words a biomechanist
 * uses: for each plate channel and phase of the landing (impact, loading
 * to the force peak, unloading), how big it is and whether it is a time
 * shift, a gain, a missing or extra peak, an oscillation or an offset;
 * and the EMG envelopes against the model's activation.
 */
#include "diag.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "synth.h"
#include "host/model/series.h"
#include "hal/emg_envelope.h"

const char *const diag_phase_names[DIAG_N_PHASES] = { "impact", "loading", "unloading" };

#define IMPACT_END_S 0.030  /* the foot and mat surface: the first 30 ms (section 3.5.2's double peak) */
#define LAG_MAX_MS 15.0
#define PEAK_PROMINENCE 0.10 /* of the channel's peak */
#define PEAK_MATCH_S 0.005

static const double *meas_of(const trial_data *t, int ch)
{
    return ch == DIAG_FZ ? t->fz_n : (ch == DIAG_FY ? t->fy_n : t->mmp_nm);
}

static const double *rec_of(const sim_record *r, int ch)
{
    return ch == DIAG_FZ ? r->fz_n : (ch == DIAG_FY ? r->fy_n : r->mfz_nm);
}

static double rec_at(const sim_record *r, int ch, double t)
{
    return series_at(rec_of(r, ch), r->n, r->dt_s, t);
}

/* local maxima of |y| (sign kept) above prominence p over [a, b) */
static int peaks(const double *y, const double *t, int a, int b, double p, double *pt, double *pv, int max)
{
    int n = 0;
    int k;
    for (k = a + 1; k + 1 < b && n < max; ++k) {
        double v = fabs(y[k]);
        if (v >= p && v >= fabs(y[k - 1]) && v > fabs(y[k + 1])) {
            /* prominence: it must rise p/2 above the lowest point on each side within 10 samples */
            double lo_l = v;
            double lo_r = v;
            int j;
            for (j = k - 1; j >= a && j >= k - 10; --j) {
                lo_l = fmin(lo_l, fabs(y[j]));
            }
            for (j = k + 1; j < b && j <= k + 10; ++j) {
                lo_r = fmin(lo_r, fabs(y[j]));
            }
            if (v - lo_l >= 0.5 * p && v - lo_r >= 0.5 * p) {
                pt[n] = t[k];
                pv[n] = y[k];
                n++;
            }
        }
    }
    return n;
}

static void describe(diag_shape *s, int ch)
{
    const char *unit = diag_channel_units[ch];
    if (s->lag_explains >= 0.5 && fabs(s->lag_ms) >= 0.5) {
        snprintf(s->words, sizeof s->words, "a time shift: the measurement is %.1f ms %s than the model", fabs(s->lag_ms),
                 s->lag_ms > 0 ? "later" : "earlier");
    } else if (s->gain_explains >= 0.5) {
        double ratio = s->gain != 0.0 ? 1.0 / s->gain : 0.0; /* model / measured */
        if (ratio > 0.0 && fabs(ratio - 1.0) < 1.0) {
            snprintf(s->words, sizeof s->words, "a gain: the model is %.0f %% too %s", 100.0 * fabs(ratio - 1.0),
                     ratio > 1.0 ? "high" : "low");
        } else {
            snprintf(s->words, sizeof s->words, "a gain: the model is %.2g x the measurement", ratio);
        }
    } else if (s->peak_missing > 0) {
        snprintf(s->words, sizeof s->words, "a missing peak: %.0f %s at %.0f ms that the model does not have",
                 s->peak_value, unit, 1e3 * s->peak_t_s);
    } else if (s->peak_missing < 0) {
        snprintf(s->words, sizeof s->words, "an extra peak: the model has %.0f %s at %.0f ms that was not measured",
                 s->peak_value, unit, 1e3 * s->peak_t_s);
    } else if (s->osc_hz > 0.0) {
        snprintf(s->words, sizeof s->words, "an oscillation of about %.0f Hz in the difference", s->osc_hz);
    } else if (fabs(s->bias) > 0.6 * s->rms) {
        snprintf(s->words, sizeof s->words, "an offset: the model is %.0f %s too %s on average", fabs(s->bias), unit,
                 s->bias > 0 ? "low" : "high");
    } else if (s->lag_explains >= 0.3 && fabs(s->lag_ms) >= 0.5) {
        snprintf(s->words, sizeof s->words, "partly a time shift (the measurement %.1f ms %s), partly shape",
                 fabs(s->lag_ms), s->lag_ms > 0 ? "later" : "earlier");
    } else {
        snprintf(s->words, sizeof s->words, "the shape differs (no single shift, gain or peak explains it)");
    }
}

/* the phases' bounds: impact (the first 30 ms, or to the peak if sooner),
 * loading (to the vertical force peak), unloading */
static void phase_bounds(const diag_trial *dt, double tb[DIAG_N_PHASES + 1])
{
    const trial_data *t = dt->data;
    int a = dt->i0;
    int b = dt->i0 + dt->n;
    int kpeak = a;
    int k;
    for (k = a; k < b; ++k) {
        if (t->valid[k] && t->fz_n[k] > t->fz_n[kpeak]) {
            kpeak = k;
        }
    }
    tb[0] = 0.0;
    tb[1] = fmin(IMPACT_END_S, t->t_s[kpeak]);
    tb[2] = fmax(tb[1], t->t_s[kpeak]);
    tb[3] = t->t_s[b - 1] + 1e-6;
}

/* one channel in one phase: the samples [lo, hi) and the model there */
typedef struct phase_view {
    const trial_data *t;
    const sim_record *r;
    const double *m;           /* measured */
    double sim[TRIAL_MAX_SAMPLES];
    int ch, lo, hi;
    double ss;                 /* squared difference, valid samples */
    int n;
} phase_view;

/* size, bias and gain; 0 when too few samples */
static int phase_size(phase_view *v, diag_shape *s, double scale)
{
    double sb = 0.0, sms = 0.0, sss = 0.0, e = 0.0;
    int k;
    v->ss = 0.0;
    v->n = 0;
    for (k = v->lo; k < v->hi; ++k) {
        v->sim[k] = rec_at(v->r, v->ch, v->t->t_s[k]);
        if (!v->t->valid[k]) {
            continue;
        }
        v->ss += (v->m[k] - v->sim[k]) * (v->m[k] - v->sim[k]);
        sb += v->m[k] - v->sim[k];
        sms += v->m[k] * v->sim[k];
        sss += v->sim[k] * v->sim[k];
        v->n++;
    }
    if (v->n < 5) {
        return 0;
    }
    s->rms = sqrt(v->ss / v->n);
    s->pct = 100.0 * s->rms / scale;
    s->bias = sb / v->n;
    s->gain = sss > 0.0 ? sms / sss : 1.0;
    for (k = v->lo; k < v->hi; ++k) {
        if (v->t->valid[k]) {
            double d = v->m[k] - s->gain * v->sim[k];
            e += d * d;
        }
    }
    s->gain_explains = v->ss > 0.0 ? 1.0 - sqrt(e / v->ss) : 0.0;
    return 1;
}

/* the time shift of the model that fits best, on a 0.5 ms grid */
static void phase_lag(const phase_view *v, diag_shape *s)
{
    double best = v->ss;
    double tau;
    int k;
    for (tau = -LAG_MAX_MS; tau <= LAG_MAX_MS + 1e-9; tau += 0.5) {
        double e = 0.0;
        for (k = v->lo; k < v->hi; ++k) {
            if (v->t->valid[k]) {
                double d = v->m[k] - rec_at(v->r, v->ch, v->t->t_s[k] - 1e-3 * tau);
                e += d * d;
            }
        }
        if (e < best) {
            best = e;
            s->lag_ms = tau;
        }
    }
    s->lag_explains = v->ss > 0.0 ? 1.0 - sqrt(best / v->ss) : 0.0;
}

/* a peak of one without a peak of the other within 5 ms: +1 measured-only, -1 model-only */
static void phase_peaks(const phase_view *v, diag_shape *s, double scale)
{
    double pmt[16], pmv[16], pst[16], psv[16];
    int npm = peaks(v->m, v->t->t_s, v->lo, v->hi, PEAK_PROMINENCE * scale, pmt, pmv, 16);
    int nps = peaks(v->sim, v->t->t_s, v->lo, v->hi, PEAK_PROMINENCE * scale, pst, psv, 16);
    int k;
    int j;
    for (k = 0; k < npm && s->peak_missing == 0; ++k) {
        int found = 0;
        for (j = 0; j < nps; ++j) {
            found |= fabs(pst[j] - pmt[k]) <= PEAK_MATCH_S;
        }
        if (!found) {
            s->peak_missing = 1;
            s->peak_t_s = pmt[k];
            s->peak_value = pmv[k];
        }
    }
    for (k = 0; k < nps && s->peak_missing == 0; ++k) {
        int found = 0;
        for (j = 0; j < npm; ++j) {
            found |= fabs(pmt[j] - pst[k]) <= PEAK_MATCH_S;
        }
        if (!found) {
            s->peak_missing = -1;
            s->peak_t_s = pst[k];
            s->peak_value = psv[k];
        }
    }
}

/* an oscillation: the difference (less its mean) changing sign often */
static void phase_oscillation(const phase_view *v, diag_shape *s)
{
    int changes = 0;
    int last_sign = 0;
    int k;
    for (k = v->lo; k < v->hi; ++k) {
        double d = v->m[k] - v->sim[k] - s->bias;
        int sg = (fabs(d) < 0.3 * s->rms) ? 0 : (d > 0 ? 1 : -1);
        if (sg != 0 && last_sign != 0 && sg != last_sign) {
            changes++;
        }
        if (sg != 0) {
            last_sign = sg;
        }
    }
    if (changes >= 4) {
        s->osc_hz = changes / (2.0 * (v->t->t_s[v->hi - 1] - v->t->t_s[v->lo]));
    }
}

int diag_shapes(const diag_trial *dt, const sim_record *r, diag_shape out[DIAG_N_CH * DIAG_N_PHASES])
{
    const trial_data *t = dt->data;
    phase_view *v = malloc(sizeof *v);
    double tb[DIAG_N_PHASES + 1];
    int n_out = 0;
    int ch;
    int ph;
    int k;
    if (v == NULL) {
        return 0;
    }
    phase_bounds(dt, tb);
    for (ch = 0; ch < DIAG_N_CH; ++ch) {
        if (dt->scale[ch] <= 0.0) {
            continue;
        }
        for (ph = 0; ph < DIAG_N_PHASES; ++ph) {
            diag_shape *s = &out[n_out];
            memset(s, 0, sizeof *s);
            s->ch = ch;
            s->phase = ph;
            s->t0_s = tb[ph];
            s->t1_s = tb[ph + 1];
            v->t = t;
            v->r = r;
            v->m = meas_of(t, ch);
            v->ch = ch;
            v->lo = v->hi = -1;
            for (k = dt->i0; k < dt->i0 + dt->n; ++k) {
                if (t->t_s[k] >= tb[ph] && t->t_s[k] < tb[ph + 1]) {
                    v->lo = v->lo < 0 ? k : v->lo;
                    v->hi = k + 1;
                }
            }
            if (v->lo < 0 || v->hi - v->lo < 5 || !phase_size(v, s, dt->scale[ch])) {
                continue;
            }
            phase_lag(v, s);
            phase_peaks(v, s, dt->scale[ch]);
            phase_oscillation(v, s);
            describe(s, ch);
            n_out++;
        }
    }
    free(v);
    return n_out;
}

int diag_emg_predict(const diag_trial *dt, const effect_use *uses, int n_uses, int c, double *pred)
{
    const trial_data *t = dt->data;
    trial_model tm = dt->base;
    gm_spec eff;
    synth_sensor sens;
    emg_envelope env;
    double tt;
    int m = synth_emg_muscle(c);
    int j;
    int k;
    /* a drop, or a plate-only recording (samples_with_emg 0): nothing to compare */
    if (t->kind != EFFECT_LANDING || t->samples_with_emg == 0 || !(t->mvc_uv[c] > 0.0) ||
        !emg_envelope_init(&env, t->mvc_uv[c], 6.0, 1000.0)) {
        return 0;
    }
    for (k = 0; k < n_uses; ++k) {
        trial_model_add(&tm, uses[k].def, uses[k].variant, uses[k].p);
    }
    trial_model_gm_spec(&tm, &eff);
    synth_sensor_defaults(&sens);
    sens.emg_noise_uv = t->emg_noise_uv;
    sens.emg_mvc_uv[c] = t->mvc_uv[c];
    /* the filter runs from the log's first sample, as the rig's did, on
     * the rectified signal's expected value */
    j = 0;
    for (tt = t->first_sample_t_s; j < t->n; tt += 1e-3) {
        double a = synth_neural_activation(&eff, m, tt);
        double pct = emg_envelope_step(&env, sqrt(2.0 / M_PI) * synth_emg_sigma_uv(&sens, c, a), 0);
        while (j < t->n && t->t_s[j] <= tt + 0.5e-3) {
            pred[j++] = pct;
        }
        if (tt > t->t_s[t->n - 1] + 0.01) {
            break;
        }
    }
    for (; j < t->n; ++j) {
        pred[j] = j > 0 ? pred[j - 1] : 0.0; /* no sample reached: no activation */
    }
    return 1;
}

/* the envelope's own noise: its relative spread where the activation is
 * steady (before touchdown) scaled to the level the model predicts in the
 * window (the noise grows with the EMG) */
static double emg_noise(const diag_trial *dt, int c, const double *pred)
{
    const trial_data *t = dt->data;
    double s1 = 0.0, s2 = 0.0, lvl = 0.0, pm = 0.0;
    int np = 0;
    int nl = 0;
    int k;
    for (k = 0; k < dt->i0; ++k) {
        if (t->t_s[k] < -0.005 && !isnan(t->emg_pct[c][k])) {
            double d = t->emg_pct[c][k] - pred[k];
            s1 += d;
            s2 += d * d;
            pm += pred[k];
            np++;
        }
    }
    for (k = dt->i0; k < dt->i0 + dt->n; ++k) {
        lvl += pred[k] * pred[k];
        nl++;
    }
    pm = np > 0 ? pm / np : 0.0;
    lvl = nl > 0 ? sqrt(lvl / nl) : 0.0;
    return (np > 1 && pm > 0.0) ? sqrt(fmax(s2 / np - (s1 / np) * (s1 / np), 0.0)) / pm * lvl : NAN;
}

/* the recorded envelope against the predicted one shifted by j ms: mean
 * squared difference over the window (NAN: nothing to compare) */
double diag_emg_misfit(const diag_trial *dt, int c, const double *pred, int j)
{
    const trial_data *t = dt->data;
    double e = 0.0;
    int ne = 0;
    int k;
    for (k = dt->i0; k < dt->i0 + dt->n; ++k) {
        int kk = k - j;
        if (kk >= 0 && kk < t->n && !isnan(t->emg_pct[c][k])) {
            double d = t->emg_pct[c][k] - pred[kk];
            e += d * d;
            ne++;
        }
    }
    return ne > 0 ? e / ne : NAN;
}

int diag_emg(const diag_trial *dt, const effect_use *uses, int n_uses, double rms_pct[TRIAL_N_EMG],
             double noise_pct[TRIAL_N_EMG], double lag_ms[TRIAL_N_EMG])
{
    double pred[TRIAL_MAX_SAMPLES];
    int c;
    int n = 0;
    for (c = 0; c < TRIAL_N_EMG; ++c) {
        double best = INFINITY;
        int j;
        rms_pct[c] = noise_pct[c] = lag_ms[c] = NAN;
        if (!diag_emg_predict(dt, uses, n_uses, c, pred)) {
            continue;
        }
        noise_pct[c] = emg_noise(dt, c, pred);
        for (j = -30; j <= 30; ++j) {
            double e = diag_emg_misfit(dt, c, pred, j);
            if (isfinite(e) && e < best) {
                best = e;
                lag_ms[c] = (double)j;
            }
        }
        rms_pct[c] = sqrt(diag_emg_misfit(dt, c, pred, 0));
        n++;
    }
    return n;
}
