/*
 * rivals.c — the candidates side by side (diag.h, run_int.h): evidence
 * outside the fitted plate channels, what each refined candidate leaves
 * where, the margin a winner must beat its rivals by, and the trial that
 * would tell two undecided rivals apart.
 *
 * Evidence outside the fit:
 *   EMG timing   the EMG rides on the plate's clock: a clock offset between
 *                the kinematics and the plate shifts it with the plate
 *                forces; an effect in the mat or the body does not. The
 *                recorded EMG's lag behind the base model's activation is
 *                measured (maximum likelihood on the raw EMG, all channels
 *                and trials together); a candidate predicting another lag
 *                (by more than 3 ms and 4 bootstrap standard errors, which
 *                is about 3 of its observed spread) is contradicted.
 *   plate noise  a filter in the plate's chain filters its noise too: the
 *                zeroed plate before touchdown (80 ms, detrended, Fz and
 *                Fy) is white (lag-1 autocorrelation ~0) unless it does.
 *                White noise contradicts a plate-chain candidate whose
 *                filter would colour it (predicted >= 0.5); noise coloured
 *                beyond 0.5 (a filter below ~100 Hz at 1 kHz) contradicts a
 *                model without a plate-chain effect: it cannot be the whole
 *                explanation. The form of the filter may differ from the
 *                candidate's, so the size of the colour is not matched.
 *                This relies on the plate's own noise being broadband,
 *                which an amplifier's is; an anti-alias filter well above
 *                100 Hz keeps it below 0.5.
 *   inputs       a misstated touchdown quantity is named only when it is
 *                off by at least 2 x the uncertainty the sidecar states.
 */
#include "run_int.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/rig_bus.h"
#include "synth.h"

#define NOISE_T0_S -0.10       /* the noise window before touchdown (after a zero window's last load) */
#define NOISE_T1_S -0.02
#define EMG_LAG_MAX_MS 25
#define EMG_LAG_TOL_MS 3.0
#define NOISE_WHITE 0.2        /* below (and within 3 standard errors of 0): white */
#define NOISE_COLOURED 0.5     /* above (and 3 standard errors from 0): a filter in the chain */
#define EVIDENCE_SE 3.0        /* standard errors a contradiction needs */
/* the EMG lag's bootstrap error understates its spread: on 12 sets of three
 * effect-free SYNTHETIC landings the lag scattered by 2.0 ms against a
 * bootstrap error of 1.5 ms; 4 bootstrap errors ~ 3 of the observed */
#define EMG_EVIDENCE_SE 4.0
#define INPUT_MIN_SIGMAS 2.0

/* ---------------------------------------------------- plate noise --- */

/* one channel's noise samples before touchdown, detrended: sums for rho1 */
static void noise_sums(const trial_data *t, const double *y, double *sxx, double *sxy, long *n)
{
    double xs[TRIAL_MAX_SAMPLES];
    double ts[TRIAL_MAX_SAMPLES];
    double st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
    int m = 0;
    int k;
    for (k = 0; k < t->n && m < TRIAL_MAX_SAMPLES; ++k) {
        if (t->t_s[k] >= NOISE_T0_S && t->t_s[k] < NOISE_T1_S && t->valid[k]) {
            ts[m] = t->t_s[k];
            xs[m++] = y[k];
        }
    }
    if (m < 20) {
        return;
    }
    for (k = 0; k < m; ++k) {
        st += ts[k];
        sy += xs[k];
        stt += ts[k] * ts[k];
        sty += ts[k] * xs[k];
    }
    {
        double den = m * stt - st * st;
        double b = den != 0.0 ? (m * sty - st * sy) / den : 0.0;
        double a = (sy - b * st) / m;
        for (k = 0; k < m; ++k) {
            xs[k] -= a + b * ts[k];
        }
    }
    for (k = 0; k < m; ++k) {
        *sxx += xs[k] * xs[k];
        if (k + 1 < m) {
            *sxy += xs[k] * xs[k + 1];
        }
    }
    *n += m;
}

static void measure_noise(const diag_trial *trials, int n, diag_evidence *ev)
{
    double sxx = 0.0, sxy = 0.0;
    long m = 0;
    int i;
    for (i = 0; i < n; ++i) {
        noise_sums(trials[i].data, trials[i].data->fz_n, &sxx, &sxy, &m);
        if (trials[i].scale[DIAG_FY] > 0.0) {
            noise_sums(trials[i].data, trials[i].data->fy_n, &sxx, &sxy, &m);
        }
    }
    ev->noise_samples = (int)m;
    ev->noise_rho1 = sxx > 0.0 ? sxy / sxx : 0.0;
    ev->noise_rho1_se = m > 0 ? 1.0 / sqrt((double)m) : 1.0;
    ev->noise_var_n2 = m > 0 ? sxx / (double)m : 0.0;
}

/* the bus's force quantisation (docs/RIG-BUS.md: FP_FORCE) */
static double quant_var(void)
{
    const rig_message *m = rig_message_by_id(RIG_ID_FP_FORCE);
    double q = (m != NULL && m->n_signals > 0) ? m->signals[0].scale : 0.5;
    return q * q / 12.0;
}

double diag_predicted_rho1(const effect_use *u, double var_n2)
{
    sim_record *r = malloc(sizeof *r);
    unsigned long long x = 0x243F6A8885A308D3ull;
    double sxx = 0.0, sxy = 0.0, var_f, q2 = quant_var(), rho_f;
    int k;
    if (r == NULL || u->def->post == NULL) {
        free(r);
        return 0.0;
    }
    memset(r, 0, sizeof *r);
    r->n = 1024;
    r->dt_s = 1e-3; /* the plate's rate */
    r->finite = 1;
    for (k = 0; k < r->n; ++k) {
        /* white noise (SplitMix64 + Box-Muller) on every plate channel */
        double u1, u2;
        x += 0x9E3779B97F4A7C15ull;
        u1 = ((double)((x ^ (x >> 31)) * 0xBF58476D1CE4E5B9ull >> 11) + 0.5) / 9007199254740992.0;
        x += 0x9E3779B97F4A7C15ull;
        u2 = ((double)((x ^ (x >> 29)) * 0x94D049BB133111EBull >> 11) + 0.5) / 9007199254740992.0;
        r->fz_n[k] = r->fy_n[k] = r->mfz_nm[k] = sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
    }
    u->def->post(r, u->variant, u->p);
    for (k = 100; k + 1 < r->n - 100; ++k) {
        sxx += r->fz_n[k] * r->fz_n[k];
        sxy += r->fz_n[k] * r->fz_n[k + 1];
    }
    free(r);
    rho_f = sxx > 0.0 ? sxy / sxx : 0.0;
    /* the quantisation adds white noise after the filter */
    var_f = fmax(var_n2 - q2, 0.0);
    return var_n2 > 0.0 ? rho_f * var_f / var_n2 : rho_f;
}

/* ------------------------------------------------------- EMG lag --- */

/* The raw EMG is noise whose amplitude follows the muscle's activation
 * (synth.h: the rig's EMG model, the one the envelope comparison uses):
 * x_k ~ N(0, sigma(a(t_k - L))^2). The lag L of the recording against the
 * base model's neural activation is the maximum of the log-likelihood summed
 * over every channel and trial, on a 0.5 ms grid (parabola-refined). Its
 * standard error is a parametric bootstrap: EMG drawn from the model at the
 * estimated lag, the lag estimated again, EMG_BOOT times (the likelihood's
 * curvature alone understates it: the information is in slow ramps). */
#define EMG_LAG_STEP_MS 0.5
#define EMG_N_LAGS 101 /* 2 x EMG_LAG_MAX_MS / EMG_LAG_STEP_MS + 1 */
#define EMG_T0_S -0.10 /* from 100 ms before touchdown (the ramps' start level) */
#define EMG_BOOT 16

/* every compared EMG sample: its value and, per lag, log sigma and 1 / (2 sigma^2) */
typedef struct emg_table {
    int n;
    double *x;
    double *log_s;   /* [n][EMG_N_LAGS] */
    double *inv_2s2;
} emg_table;

static int emg_count(const diag_trial *trials, int n_trials)
{
    int n = 0;
    int i, c, k;
    for (i = 0; i < n_trials; ++i) {
        const trial_data *t = trials[i].data;
        for (c = 0; c < TRIAL_N_EMG && t->kind == EFFECT_LANDING; ++c) {
            for (k = 0; k < t->n && t->mvc_uv[c] > 0.0; ++k) {
                n += t->t_s[k] >= EMG_T0_S && t->t_s[k] <= trials[i].base.duration_s && !isnan(t->emg_uv[c][k]);
            }
        }
    }
    return n;
}

static void emg_fill(const diag_trial *dt, int c, emg_table *e)
{
    const trial_data *t = dt->data;
    gm_spec eff;
    synth_sensor sens;
    int m = synth_emg_muscle(c);
    int j;
    int k;
    trial_model_gm_spec(&dt->base, &eff);
    synth_sensor_defaults(&sens);
    sens.emg_noise_uv = t->emg_noise_uv;
    sens.emg_mvc_uv[c] = t->mvc_uv[c];
    for (k = 0; k < t->n; ++k) {
        double *ls = e->log_s + (size_t)e->n * EMG_N_LAGS;
        double *iv = e->inv_2s2 + (size_t)e->n * EMG_N_LAGS;
        if (t->t_s[k] < EMG_T0_S || t->t_s[k] > dt->base.duration_s || isnan(t->emg_uv[c][k])) {
            continue;
        }
        for (j = 0; j < EMG_N_LAGS; ++j) {
            double lag_s = 1e-3 * (EMG_LAG_STEP_MS * j - EMG_LAG_MAX_MS);
            double sg = synth_emg_sigma_uv(&sens, c, synth_neural_activation(&eff, m, t->t_s[k] - lag_s));
            ls[j] = log(sg);
            iv[j] = 1.0 / (2.0 * sg * sg);
        }
        e->x[e->n++] = t->emg_uv[c][k];
    }
}

/* the maximum-likelihood lag of samples x (ms), parabola-refined */
static double emg_ml_lag(const emg_table *e, const double *x)
{
    double ll[EMG_N_LAGS];
    double lag;
    int jb = 0;
    int j;
    int k;
    for (j = 0; j < EMG_N_LAGS; ++j) {
        ll[j] = 0.0;
    }
    for (k = 0; k < e->n; ++k) {
        const double *ls = e->log_s + (size_t)k * EMG_N_LAGS;
        const double *iv = e->inv_2s2 + (size_t)k * EMG_N_LAGS;
        double x2 = x[k] * x[k];
        for (j = 0; j < EMG_N_LAGS; ++j) {
            ll[j] -= ls[j] + x2 * iv[j];
        }
    }
    for (j = 1; j < EMG_N_LAGS; ++j) {
        jb = ll[j] > ll[jb] ? j : jb;
    }
    lag = EMG_LAG_STEP_MS * jb - EMG_LAG_MAX_MS;
    if (jb > 0 && jb < EMG_N_LAGS - 1) {
        double a = ll[jb - 1], b = ll[jb], d = ll[jb + 1];
        double den = a - 2.0 * b + d;
        lag += den < 0.0 ? 0.5 * EMG_LAG_STEP_MS * (a - d) / den : 0.0;
    }
    return lag;
}

static double gauss(unsigned long long *x)
{
    double u1, u2;
    *x += 0x9E3779B97F4A7C15ull;
    u1 = ((double)((*x ^ (*x >> 31)) * 0xBF58476D1CE4E5B9ull >> 11) + 0.5) / 9007199254740992.0;
    *x += 0x9E3779B97F4A7C15ull;
    u2 = ((double)((*x ^ (*x >> 29)) * 0x94D049BB133111EBull >> 11) + 0.5) / 9007199254740992.0;
    return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

/* the spread of the lag re-estimated on EMG drawn from the model at lag */
static double emg_bootstrap_se(const emg_table *e, double lag, double *xb)
{
    unsigned long long seed = 0x5851F42D4C957F2Dull;
    int jl = (int)floor((lag + EMG_LAG_MAX_MS) / EMG_LAG_STEP_MS + 0.5);
    double sum = 0.0, sq = 0.0;
    int b;
    int k;
    jl = jl < 0 ? 0 : (jl >= EMG_N_LAGS ? EMG_N_LAGS - 1 : jl);
    for (b = 0; b < EMG_BOOT; ++b) {
        double l;
        for (k = 0; k < e->n; ++k) {
            xb[k] = gauss(&seed) / sqrt(2.0 * e->inv_2s2[(size_t)k * EMG_N_LAGS + jl]);
        }
        l = emg_ml_lag(e, xb);
        sum += l;
        sq += l * l;
    }
    return sqrt(fmax(sq / EMG_BOOT - (sum / EMG_BOOT) * (sum / EMG_BOOT), 0.0) * EMG_BOOT / (EMG_BOOT - 1));
}

static void measure_emg(const diag_trial *trials, int n, diag_evidence *ev)
{
    emg_table e;
    int total = emg_count(trials, n);
    double *xb;
    int i;
    int c;
    memset(&e, 0, sizeof e);
    if (total < 60) {
        return;
    }
    e.x = malloc(sizeof(double) * (size_t)total);
    xb = malloc(sizeof(double) * (size_t)total);
    e.log_s = malloc(sizeof(double) * (size_t)total * EMG_N_LAGS);
    e.inv_2s2 = malloc(sizeof(double) * (size_t)total * EMG_N_LAGS);
    if (e.x != NULL && xb != NULL && e.log_s != NULL && e.inv_2s2 != NULL) {
        for (i = 0; i < n; ++i) {
            for (c = 0; c < TRIAL_N_EMG; ++c) {
                if (trials[i].data->kind == EFFECT_LANDING && trials[i].data->mvc_uv[c] > 0.0) {
                    emg_fill(&trials[i], c, &e);
                    ev->emg_channels++;
                }
            }
        }
        ev->emg_lag_ms = emg_ml_lag(&e, e.x);
        ev->emg_lag_se_ms = fmax(emg_bootstrap_se(&e, ev->emg_lag_ms, xb), 0.5 * EMG_LAG_STEP_MS);
    }
    free(e.x);
    free(xb);
    free(e.log_s);
    free(e.inv_2s2);
}

void diag_measure_evidence(const diag_trial *trials, int n, diag_evidence *ev)
{
    memset(ev, 0, sizeof *ev);
    measure_noise(trials, n, ev);
    measure_emg(trials, n, ev);
}

/* ------------------------------------------- a candidate's evidence --- */

static const effect_use *own_use(const diag_candidate *cd)
{
    int i;
    for (i = cd->n_uses - 1; i >= 0; --i) {
        if (cd->uses[i].def == cd->def && cd->uses[i].variant == cd->variant) {
            return &cd->uses[i];
        }
    }
    return NULL;
}

/* the stated uncertainty of a misstated touchdown input (0: none stated) */
static double input_sigma(const effect_def *d, const trial_data *t)
{
    if (strcmp(d->name, "td_velocity") == 0) {
        return t->sigma_velocity_mps;
    }
    if (strcmp(d->name, "td_angle") == 0) {
        return t->sigma_angle_deg;
    }
    if (strcmp(d->name, "td_rate") == 0) {
        return t->sigma_rate_dps;
    }
    if (strcmp(d->name, "td_com") == 0) {
        return t->sigma_position_m;
    }
    return 0.0;
}

static int contradicted_by_emg(diag_candidate *cd, const diag_evidence *ev)
{
    double pred = 0.0;
    int i;
    if (ev->emg_channels < 3) {
        return 0;
    }
    for (i = 0; i < cd->n_uses; ++i) {
        const effect_use *u = &cd->uses[i];
        if (u->def->emg_lag_ms != NULL) {
            double p[EFFECT_MAX_PARAMS];
            memcpy(p, u->p, sizeof p);
            /* a per-trial value: the EMG's lag is pooled over the trials,
             * so it is held against the trials' mean value (describe_fit) */
            if (effect_is_per_trial(u->def, u->variant) && isfinite(cd->trial_value_mean)) {
                p[0] = cd->trial_value_mean;
            }
            pred += u->def->emg_lag_ms(p);
        }
    }
    if (fabs(ev->emg_lag_ms - pred) > fmax(EMG_LAG_TOL_MS, EMG_EVIDENCE_SE * ev->emg_lag_se_ms)) {
        char id[sizeof cd->id];
        /* a copy: the compiler cannot tell cd->id from cd->contra (-Wrestrict) */
        memcpy(id, cd->id, sizeof id);
        snprintf(cd->contra, sizeof cd->contra,
                 "the EMG is %.1f ms late against the model's activation (+-%.1f); %s predicts %.1f ms", ev->emg_lag_ms,
                 ev->emg_lag_se_ms, id, pred);
        return 1;
    }
    return 0;
}

static int contradicted_by_noise(diag_candidate *cd, const diag_evidence *ev)
{
    const effect_use *u = own_use(cd);
    double se3 = EVIDENCE_SE * ev->noise_rho1_se;
    int white = ev->noise_rho1 < fmax(NOISE_WHITE, se3);
    int coloured = ev->noise_rho1 > NOISE_COLOURED && ev->noise_rho1 > se3;
    int chain = 0;
    int i;
    if (u == NULL || ev->noise_samples < 40) {
        return 0;
    }
    for (i = 0; i < cd->n_uses; ++i) {
        chain |= cd->uses[i].def->in_plate_chain;
    }
    if (u->def->in_plate_chain && white) {
        double pred = diag_predicted_rho1(u, ev->noise_var_n2);
        if (pred >= NOISE_COLOURED) {
            snprintf(cd->contra, sizeof cd->contra,
                     "the plate's noise before touchdown is white (lag-1 autocorrelation %.2f); a filter like this in "
                     "its chain would colour it (%.2f)",
                     ev->noise_rho1, pred);
            return 1;
        }
    } else if (!chain && coloured) {
        snprintf(cd->contra, sizeof cd->contra,
                 "the plate's noise before touchdown is coloured (lag-1 autocorrelation %.2f): its chain filters, "
                 "which a model without a plate filter does not explain",
                 ev->noise_rho1);
        return 1;
    }
    return 0;
}

static int within_uncertainty(diag_candidate *cd, const diag_trial *trials)
{
    const effect_use *u = own_use(cd);
    double sigma = u != NULL ? input_sigma(u->def, trials[0].data) : 0.0;
    if (!(sigma > 0.0)) {
        return 0;
    }
    cd->sigmas = fabs(u->p[0]) / sigma;
    if (cd->sigmas < INPUT_MIN_SIGMAS) {
        snprintf(cd->contra, sizeof cd->contra, "the fitted error is %.1f x the stated uncertainty: within %.0f sigma",
                 cd->sigmas, INPUT_MIN_SIGMAS);
        return 1;
    }
    return 0;
}

/* where a fitted candidate still disagrees: the vertical force per phase,
 * the time shift its residual shows, its peak against the measured */
static void describe_fit(diag_candidate *cd, const diag_trial *trials, int n_trials)
{
    sim_record *rec = malloc(sizeof *rec);
    double ss[DIAG_N_PHASES] = { 0.0, 0.0, 0.0 };
    double lag = 0.0, peak = 0.0, tv = 0.0;
    double tvs[DIAG_MAX_TRIALS];
    int n_tv = 0;
    int i;
    int k;
    if (rec == NULL) {
        return;
    }
    for (i = 0; i < n_trials; ++i) {
        diag_shape sh[DIAG_N_CH * DIAG_N_PHASES];
        diag_gap g;
        const diag_trial *dt = &trials[i];
        double pm = 0.0, ps = 0.0;
        int ns;
        diag_eval_uses(dt, cd->uses, cd->n_uses, &g, rec);
        if (isfinite(g.trial_value) && n_tv < DIAG_MAX_TRIALS) {
            tv += g.trial_value;
            tvs[n_tv++] = g.trial_value;
        }
        ns = diag_shapes(dt, rec, sh);
        for (k = 0; k < ns; ++k) {
            if (sh[k].ch == DIAG_FZ) {
                ss[sh[k].phase] += sh[k].pct * sh[k].pct;
                lag += sh[k].phase == 1 ? sh[k].lag_ms / n_trials : 0.0;
            }
        }
        for (k = dt->i0; k < dt->i0 + dt->n; ++k) {
            pm = fmax(pm, dt->data->valid[k] ? dt->data->fz_n[k] : 0.0);
            ps = fmax(ps, diag_sim_at(dt, rec, DIAG_FZ, k));
        }
        peak += pm > 0.0 ? 100.0 * (ps - pm) / pm / n_trials : 0.0;
    }
    for (k = 0; k < DIAG_N_PHASES; ++k) {
        cd->phase_gap[k] = sqrt(ss[k] / n_trials);
    }
    cd->resid_lag_ms = lag;
    cd->peak_err_pct = peak;
    cd->trial_value_mean = n_tv > 0 ? tv / n_tv : NAN;
    diag_recentre_per_trial(cd->uses, cd->n_uses, tvs, n_tv);
    free(rec);
}

/* ------------------------------------------- telling rivals apart --- */

typedef diag_probe probe;

void diag_probe_apply(trial_model *tm, const diag_probe *p)
{
    int i;
    if (p->kind == DIAG_PROBE_NONE) {
        return;
    }
    if (p->kind == DIAG_PROBE_SOFTER_MAT) {
        for (i = 0; i < 4; ++i) {
            tm->gm.mat.stiffness_n_per_m[i] *= p->value;
            tm->drop.stiffness_n_per_m[i] *= p->value;
        }
    } else if (tm->kind == EFFECT_LANDING) {
        tm->gm.td.v_down_mps = p->value;
    } else {
        tm->drop.v_down_mps = p->value;
    }
}

/* how far apart two fitted models' plate series are on a probe, % of A's peaks */
static double probe_difference(const diag_trial *dt, const probe *p, const diag_candidate *a,
                               const diag_candidate *b, sim_record *ra, sim_record *rb)
{
    trial_model ma = dt->base;
    trial_model mb;
    double csum = 0.0;
    int nch = 0;
    int ch;
    int i;
    diag_probe_apply(&ma, p);
    mb = ma;
    for (i = 0; i < a->n_uses; ++i) {
        trial_model_add(&ma, a->uses[i].def, a->uses[i].variant, a->uses[i].p);
    }
    for (i = 0; i < b->n_uses; ++i) {
        trial_model_add(&mb, b->uses[i].def, b->uses[i].variant, b->uses[i].p);
    }
    if (trial_model_run(&ma, ra) != 0 || trial_model_run(&mb, rb) != 0) {
        return 0.0;
    }
    diag_count_sims(2);
    for (ch = 0; ch < DIAG_N_CH; ++ch) {
        const double *ya = ch == DIAG_FZ ? ra->fz_n : (ch == DIAG_FY ? ra->fy_n : ra->mfz_nm);
        const double *yb = ch == DIAG_FZ ? rb->fz_n : (ch == DIAG_FY ? rb->fy_n : rb->mfz_nm);
        double peak = 0.0, ss = 0.0;
        int n = (int)(dt->base.duration_s / ra->dt_s);
        int k;
        n = n < ra->n && n < rb->n ? n : (ra->n < rb->n ? ra->n : rb->n);
        for (k = 0; k < n; ++k) {
            peak = fmax(peak, fabs(ya[k]));
            ss += (ya[k] - yb[k]) * (ya[k] - yb[k]);
        }
        if (dt->scale[ch] > 0.0 && peak > 0.0 && n > 0) {
            double pct = 100.0 * sqrt(ss / n) / peak;
            csum += pct * pct;
            nch++;
        }
    }
    return nch > 0 ? sqrt(csum / nch) : 0.0;
}

static void probe_words(char *buf, size_t n, const diag_trial *dt, const probe *p)
{
    const char *name = dt->data->name;
    if (p->kind == DIAG_PROBE_SOFTER_MAT) {
        snprintf(buf, n, "%s on a mat %.0f %% softer (a thicker or softer mat)", name, 100.0 * (1.0 - p->value));
    } else if (dt->base.kind == EFFECT_LANDING) {
        snprintf(buf, n, "a landing like %s at %.1f m/s vertical touchdown velocity (stated %.1f)", name, p->value,
                 dt->base.gm.td.v_down_mps);
    } else {
        snprintf(buf, n, "a drop like %s at %.1f m/s (this one %.2f)", name, p->value, dt->base.drop.v_down_mps);
    }
}

/* the probe (another velocity, a softer mat) on which A and B differ most */
static void tell_apart(diag_round *rd, const diag_candidate *a, const diag_candidate *b, const diag_trial *trials,
                       int n_trials, double floor_set)
{
    sim_record *ra = malloc(sizeof *ra);
    sim_record *rb = malloc(sizeof *rb);
    probe best = { DIAG_PROBE_NONE, 0, 0.0 };
    double best_d = -1.0;
    double here = 0.0;
    char words[200];
    int i;
    int k;
    if (ra == NULL || rb == NULL) {
        free(ra);
        free(rb);
        return;
    }
    for (i = 0; i < n_trials; ++i) {
        const diag_trial *dt = &trials[i];
        double v = dt->base.kind == EFFECT_LANDING ? dt->base.gm.td.v_down_mps : dt->base.drop.v_down_mps;
        probe ps[3] = { { DIAG_PROBE_SLOWER, i, 0.75 * v }, { DIAG_PROBE_FASTER, i, 1.25 * v },
                        { DIAG_PROBE_SOFTER_MAT, i, 0.6 } };
        probe same = { DIAG_PROBE_SOFTER_MAT, i, 1.0 };
        here += probe_difference(dt, &same, a, b, ra, rb) / n_trials;
        for (k = 0; k < 3; ++k) {
            double d = probe_difference(dt, &ps[k], a, b, ra, rb);
            if (d > best_d) {
                best_d = d;
                best = ps[k];
            }
        }
    }
    free(ra);
    free(rb);
    rd->probe.kind = DIAG_PROBE_NONE;
    if (best.kind == DIAG_PROBE_NONE) {
        return;
    }
    probe_words(words, sizeof words, &trials[best.trial], &best);
    rd->tell_apart_pct = best_d;
    if (best_d >= floor_set) {
        rd->probe = best;
        snprintf(rd->tell_apart, sizeof rd->tell_apart,
                 "%.200s would tell them apart: %.60s and %.60s predict plate forces %.1f %% apart there (%.1f %% on "
                 "these trials; noise floor %.1f %%). That is a prediction of these two forms: if the effect is in "
                 "a form neither holds, that trial can favour the wrong one (host/diagnose/README.md, Known "
                 "limits)",
                 words, a->id, b->id, best_d, here, floor_set);
    } else {
        snprintf(rd->tell_apart, sizeof rd->tell_apart,
                 "no other velocity or mat tells them apart in the plate forces (at most %.1f %%, for %.200s; noise "
                 "floor %.1f %%): it takes another measurement%s",
                 best_d, words, floor_set,
                 (a->def->emg_lag_ms != NULL) != (b->def->emg_lag_ms != NULL)
                     ? " — EMG recorded on the plate's clock (a clock offset shifts it, a delay in the mat does not)"
                     : " (e.g. an accelerometer on the impactor, or kinematics of the mat's surface)");
    }
}

/* ------------------------------------------------------ the verdict --- */

static int cmp_by_gap(const void *x, const void *y)
{
    const diag_candidate *a = *(const diag_candidate *const *)x;
    const diag_candidate *b = *(const diag_candidate *const *)y;
    return (a->gap > b->gap) - (a->gap < b->gap);
}

/* the refined singles that pay and that nothing contradicts, best first */
static int contenders(diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o, double floor_set,
                      const diag_evidence *ev, diag_candidate **out)
{
    int n = 0;
    int i;
    for (i = 0; i < rd->n_cand; ++i) {
        diag_candidate *cd = &rd->cand[i];
        if (!cd->refined || cd->is_pair) {
            continue;
        }
        describe_fit(cd, trials, n_trials);
        if (!passes_size(cd, rd, o, floor_set, 0.0)) {
            continue;
        }
        if (within_uncertainty(cd, trials) || contradicted_by_emg(cd, ev) || contradicted_by_noise(cd, ev)) {
            char why[sizeof cd->contra];
            memcpy(why, cd->contra, sizeof why); /* -Wrestrict cannot tell the two fields apart */
            snprintf(cd->verdict, sizeof cd->verdict, "contradicted: %.140s", why);
            continue;
        }
        cd->contender = 1;
        out[n++] = cd;
    }
    if (n > 1) {
        qsort(out, (size_t)n, sizeof out[0], cmp_by_gap);
    }
    return n;
}

/* How much a touchdown within its stated uncertainty (and the plate's
 * noise) could move the comparison of two fitted models: the difference of
 * their set gaps^2 changes, to first order, by (2/T) sum over the samples of
 * w (a - b) delta when the data move by delta, w the gap's weight of the
 * sample ((weight x 100 / peak)^2 / (samples x channels)). Each of the trial's 11
 * one-sigma inputs is an independent delta (diag_trial.td_sens), each trial
 * its own; the noise is white. Returns the standard deviation, in %^2. */
static double spread_of_difference(const diag_candidate *a, const diag_candidate *b, const diag_trial *trials,
                                   int n_trials, sim_record *ra, sim_record *rb)
{
    double var = 0.0;
    int t;
    for (t = 0; t < n_trials; ++t) {
        const diag_trial *dt = &trials[t];
        const trial_data *d = dt->data;
        const double noise[DIAG_N_CH] = { d->noise_fz_n, d->noise_fy_n, d->noise_m_nm };
        double proj[DIAG_FLOOR_INPUTS];
        diag_gap g;
        int nch = 0;
        int ch, i, k;
        diag_eval_uses(dt, a->uses, a->n_uses, &g, ra);
        diag_eval_uses(dt, b->uses, b->n_uses, &g, rb);
        for (ch = 0; ch < DIAG_N_CH; ++ch) {
            nch += dt->scale[ch] > 0.0;
        }
        memset(proj, 0, sizeof proj);
        for (ch = 0; ch < DIAG_N_CH && nch > 0; ++ch) {
            int n = dt->n < DIAG_SENS_MAX ? dt->n : DIAG_SENS_MAX;
            double wc = diag_weight(dt, ch); /* the channel's weight in the combined gap (compare.c) */
            double w = dt->scale[ch] > 0.0 ? wc * wc * 1e4 / (dt->scale[ch] * dt->scale[ch] * n * nch) : 0.0;
            for (k = 0; k < n && w > 0.0; ++k) {
                double diff = diag_sim_at(dt, ra, ch, dt->i0 + k) - diag_sim_at(dt, rb, ch, dt->i0 + k);
                if (!d->valid[dt->i0 + k]) {
                    continue;
                }
                for (i = 0; i < DIAG_FLOOR_INPUTS; ++i) {
                    proj[i] += w * diff * dt->td_sens[i][ch][k];
                }
                var += (2.0 * w * diff * noise[ch] / n_trials) * (2.0 * w * diff * noise[ch] / n_trials);
            }
        }
        for (i = 0; i < DIAG_FLOOR_INPUTS; ++i) {
            var += (2.0 * proj[i] / n_trials) * (2.0 * proj[i] / n_trials);
        }
    }
    return sqrt(var);
}

/* a and the contenders after it that it does not beat: their gap^2 exceeds
 * a's by less than z standard deviations of what the touchdown's stated
 * uncertainty could do to that difference, or by less than a tenth of a's
 * own gap^2 (the fits' own precision: Nelder-Mead from a grid stops at a
 * few per cent of the gap) */
#define RIVAL_FIT_PRECISION 0.1
static int rivals_of(diag_candidate **c, int n, int a, double z, const diag_trial *trials, int n_trials, int *rival,
                     int max)
{
    sim_record *ra = malloc(sizeof *ra);
    sim_record *rb = malloc(sizeof *rb);
    int m = 0;
    int i;
    for (i = a + 1; i < n && m < max && ra != NULL && rb != NULL; ++i) {
        double d2 = c[i]->gap * c[i]->gap - c[a]->gap * c[a]->gap;
        double sd = spread_of_difference(c[a], c[i], trials, n_trials, ra, rb);
        c[i]->rival_sd = sd;
        if (d2 < z * sd || d2 < RIVAL_FIT_PRECISION * c[a]->gap * c[a]->gap) {
            rival[m++] = i;
        }
    }
    free(ra);
    free(rb);
    return m;
}

static void undecided(diag_round *rd, diag_candidate **c, int a, const int *rv, int n_rv, diag_trial *trials,
                      int n_trials, double floor_set)
{
    int i;
    rd->winner = (int)(c[a] - rd->cand);
    rd->n_rivals = n_rv;
    snprintf(rd->reason, sizeof rd->reason, "%s", c[a]->id);
    for (i = 0; i < n_rv; ++i) {
        size_t used = strlen(rd->reason);
        rd->rival[i] = (int)(c[rv[i]] - rd->cand);
        snprintf(rd->reason + used, sizeof rd->reason - used, " or %s", c[rv[i]]->id);
        snprintf(c[rv[i]]->verdict, sizeof c[rv[i]]->verdict,
                 "undecided: leaves %.2f %% against %s's %.2f %% (within the margin)", c[rv[i]]->gap, c[a]->id,
                 c[a]->gap);
    }
    snprintf(c[a]->verdict, sizeof c[a]->verdict, "undecided: the best fit, but its rivals are within the margin");
    {
        size_t used = strlen(rd->reason);
        snprintf(rd->reason + used, sizeof rd->reason - used, ": these trials cannot tell them apart");
    }
    tell_apart(rd, c[a], c[rv[0]], trials, n_trials, floor_set);
}

/* Rivals that are other forms of a's own effect (variants that exclude
 * each other: a filter zero phase or causal, a gain on every channel or on
 * one, the touchdown velocity as a scale or one component, a clock offset
 * for the session or per trial; effect_variants_exclude) leave the effect
 * decided, only its form open: they are taken out of rv and named in
 * forms ("" when none). The form named is the one with the lowest BIC
 * (returned: a or one of the forms): a form with more parameters that
 * fits within the margin of a simpler one does not pay for them (a
 * per-trial clock offset always fits a little better than one for the
 * session: it fits each trial's noise too). Forms with as many parameters
 * as a keep a, the best fit. */
static int drop_own_forms(diag_candidate **c, int a, int *rv, int n_rv, char *forms, size_t n)
{
    int own[3] = { 0, 0, 0 };
    int n_own = 0;
    int named = a;
    int kept = 0;
    int i;
    forms[0] = '\0';
    for (i = 0; i < n_rv; ++i) {
        const diag_candidate *b = c[rv[i]];
        if (!b->is_pair && !c[a]->is_pair && b->def == c[a]->def &&
            effect_variants_exclude(b->def, b->variant, c[a]->variant) && n_own < 3) {
            own[n_own++] = rv[i];
            if (b->k_params < c[named]->k_params && b->dbic < c[named]->dbic) {
                named = rv[i];
            }
        } else {
            rv[kept++] = rv[i];
        }
    }
    if (kept > 0) {
        named = a; /* undecided against another effect: a stays the reference */
    }
    for (i = 0; i < n_own; ++i) {
        int f = own[i] == named ? a : own[i];
        size_t used = strlen(forms);
        snprintf(forms + used, n - used, " or %s", c[f]->id);
        snprintf(c[f]->verdict, sizeof c[f]->verdict, "another form of the same effect, within the margin of %s",
                 c[named]->id);
    }
    return kept > 0 ? -1 - kept : named;
}

int decide_round(diag_round *rd, diag_trial *trials, int n_trials, const diag_options *o, double floor_set,
                 const diag_evidence *ev, long *calls)
{
    diag_candidate *c[DIAG_MAX_CAND];
    int n = contenders(rd, trials, n_trials, o, floor_set, ev, c);
    int a;
    for (a = 0; a < n && a < 2; ++a) {
        int rv[3];
        char forms[200];
        int n_rv = rivals_of(c, n, a, o->rival_margin, trials, n_trials, rv, 3);
        int named = drop_own_forms(c, a, rv, n_rv, forms, sizeof forms);
        if (named < 0) {
            undecided(rd, c, a, rv, -1 - named, trials, n_trials, floor_set);
            return 0;
        }
        if (passes_heldout(c[named], rd, trials, n_trials, o, calls)) {
            accept_candidate(c[named], rd);
            if (forms[0] != '\0') {
                size_t used = strlen(rd->reason);
                snprintf(rd->reason + used, sizeof rd->reason - used,
                         "; its form (%s%s) these trials cannot tell apart", c[named]->id, forms);
            }
            return 1;
        }
        if (rd->reason[0] == '\0') {
            snprintf(rd->reason, sizeof rd->reason, "%s fits the trials it is fitted to but not held-out ones",
                     c[named]->id);
        }
    }
    return 0;
}
