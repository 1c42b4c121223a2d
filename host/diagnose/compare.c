/*
 * compare.c — trial against model: gaps per channel, the noise
 * floor, the residuals' effective sample count (diag.h).
 */
#include "diag.h"
#include "host/model/series.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

const char *const diag_channel_names[DIAG_N_CH] = { "vertical force", "horizontal force", "moment about the MP" };
const char *const diag_channel_units[DIAG_N_CH] = { "N", "N", "N m" };

/* below these measured peaks a channel carries no landing signal (a
 * vertical drop's horizontal force, a drop's moment): left out */
static const double min_scale[DIAG_N_CH] = { 100.0, 50.0, 10.0 };

static pthread_mutex_t sims_lock = PTHREAD_MUTEX_INITIALIZER;
static long sims_total;

void diag_count_sims(long n)
{
    pthread_mutex_lock(&sims_lock);
    sims_total += n;
    pthread_mutex_unlock(&sims_lock);
}

long diag_sims_total(void)
{
    long n;
    pthread_mutex_lock(&sims_lock);
    n = sims_total;
    pthread_mutex_unlock(&sims_lock);
    return n;
}

static const double *meas_channel(const trial_data *t, int ch)
{
    return ch == DIAG_FZ ? t->fz_n : (ch == DIAG_FY ? t->fy_n : t->mmp_nm);
}

static const double *sim_channel(const sim_record *r, int ch)
{
    return ch == DIAG_FZ ? r->fz_n : (ch == DIAG_FY ? r->fy_n : r->mfz_nm);
}

int diag_trial_prepare(diag_trial *dt, const trial_data *t, const trial_model *base, double window_s)
{
    int k;
    int ch;
    memset(dt, 0, sizeof *dt);
    dt->data = t;
    dt->base = *base;
    if (window_s > 0.0) {
        dt->base.duration_s = window_s;
    }
    window_s = dt->base.duration_s;
    for (k = 0; k < t->n && t->t_s[k] < 0.0; ++k) {
    }
    dt->i0 = k;
    for (; k < t->n && t->t_s[k] <= window_s + 1e-9; ++k) {
        dt->n++;
    }
    for (ch = 0; ch < DIAG_N_CH; ++ch) {
        const double *y = meas_channel(t, ch);
        double peak = 0.0;
        for (k = dt->i0; k < dt->i0 + dt->n; ++k) {
            if (t->valid[k] && fabs(y[k]) > peak) {
                peak = fabs(y[k]);
            }
        }
        dt->scale[ch] = peak >= min_scale[ch] ? peak : 0.0;
    }
    return dt->n >= 10 && dt->scale[DIAG_FZ] > 0.0 ? 0 : -1;
}

double diag_sim_at(const diag_trial *dt, const sim_record *r, int ch, int k)
{
    return series_at(sim_channel(r, ch), r->n, r->dt_s, dt->data->t_s[k]);
}

double diag_weight(const diag_trial *dt, int ch)
{
    return dt->weight_ch[ch] > 0.0 ? dt->weight_ch[ch] : 1.0;
}

void diag_compare(const diag_trial *dt, const sim_record *r, diag_gap *g, double (*resid)[TRIAL_MAX_SAMPLES])
{
    const trial_data *t = dt->data;
    double wsum = 0.0;
    double csum = 0.0;
    int ch;
    int k;
    memset(g, 0, sizeof *g);
    for (ch = 0; ch < DIAG_N_CH; ++ch) {
        const double *y = meas_channel(t, ch);
        double ss = 0.0;
        int n = 0;
        for (k = 0; k < dt->n; ++k) {
            int i = dt->i0 + k;
            double d = 0.0;
            if (t->valid[i]) {
                d = y[i] - diag_sim_at(dt, r, ch, i);
                ss += d * d;
                n++;
            }
            if (resid != NULL) {
                resid[ch][k] = dt->scale[ch] > 0.0 ? diag_weight(dt, ch) * 100.0 * d / dt->scale[ch] : 0.0;
            }
        }
        g->rms[ch] = n > 0 ? sqrt(ss / n) : 0.0;
        g->ch[ch] = dt->scale[ch] > 0.0 ? 100.0 * g->rms[ch] / dt->scale[ch] : 0.0;
        if (dt->scale[ch] > 0.0) {
            double wc = diag_weight(dt, ch) * g->ch[ch];
            wsum += 1.0;
            csum += wc * wc;
        }
    }
    g->combined = wsum > 0.0 ? sqrt(csum / wsum) : 0.0;
    g->trial_value = NAN;
    if (!r->finite) {
        g->combined = NAN;
    }
}

/* ---------------------------------------- a per-trial parameter --- */

/* the use of tm whose first parameter holds per trial, or -1 */
static int per_trial_use(const trial_model *tm)
{
    int i;
    for (i = 0; i < tm->n_uses; ++i) {
        if (effect_is_per_trial(tm->use[i].def, tm->use[i].variant)) {
            return i;
        }
    }
    return -1;
}

/* use k of tm at value v (held to its fit bounds): the plate's report of
 * the raw run, against the trial; the gap (+inf for none) */
static double profile_gap(const diag_trial *dt, trial_model *tm, int k, double v, const sim_record *raw,
                          sim_record *rec, diag_gap *g)
{
    const effect_param *pa = &tm->use[k].def->param[0];
    tm->use[k].p[0] = fmin(fmax(v, pa->lo), pa->hi);
    memcpy(rec, raw, sizeof *rec);
    trial_model_post(tm, rec);
    diag_compare(dt, rec, g, NULL);
    g->trial_value = tm->use[k].p[0];
    return isfinite(g->combined) ? g->combined : INFINITY;
}

/* Run tm (use k holding its first parameter per trial) into rec: the
 * model once, its plate report once per trial value tried. The value is
 * this trial's best within +-halfwidth of the session's (the use's p[0],
 * the halfwidth rounded to whole steps):
 * a coarse grid at the effect's step, then golden-section search over
 * the best grid point's two neighbouring steps, down to 1/100 of a step.
 * rec and *g end at that value (g->trial_value). Returns as
 * trial_model_run; -1 also when out of memory. */
static int run_profiled(const diag_trial *dt, trial_model *tm, int k, sim_record *rec, diag_gap *g)
{
    static const double golden = 0.6180339887498949;
    const effect_per_trial *pt = tm->use[k].def->per_trial;
    const double centre = tm->use[k].p[0];
    const int half = (int)(pt->halfwidth / pt->step + 0.5);
    sim_record *raw = malloc(sizeof *raw);
    double best_v = centre;
    double best = INFINITY;
    double a, b, x1, x2, f1, f2;
    int rc;
    int i;
    if (raw == NULL) {
        return -1;
    }
    rc = trial_model_simulate(tm, raw);
    for (i = -half; i <= half; ++i) {
        double v = centre + pt->step * (double)i;
        double f = profile_gap(dt, tm, k, v, raw, rec, g);
        if (f < best) {
            best = f;
            best_v = v;
        }
    }
    /* the neighbouring steps, inside the window */
    a = fmax(best_v - pt->step, centre - pt->step * (double)half);
    b = fmin(best_v + pt->step, centre + pt->step * (double)half);
    x1 = b - golden * (b - a);
    x2 = a + golden * (b - a);
    f1 = profile_gap(dt, tm, k, x1, raw, rec, g);
    f2 = profile_gap(dt, tm, k, x2, raw, rec, g);
    while (b - a > 0.01 * pt->step) {
        if (f1 <= f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - golden * (b - a);
            f1 = profile_gap(dt, tm, k, x1, raw, rec, g);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + golden * (b - a);
            f2 = profile_gap(dt, tm, k, x2, raw, rec, g);
        }
    }
    if (fmin(f1, f2) < best) {
        best_v = f1 <= f2 ? x1 : x2;
    }
    profile_gap(dt, tm, k, best_v, raw, rec, g);
    free(raw);
    return rc;
}

/* A per-trial value is profiled around the use's first parameter, which
 * a fit leaves anywhere the trials' own values stay within reach of
 * (shifting it and every trial's deviation the other way fits the same):
 * put it on the trials' mean, so that what is reported as the session's
 * value is theirs. Only when every trial's value stays inside the new
 * window, so that each trial profiles to the same value and the fitted
 * gaps hold. */
void diag_recentre_per_trial(effect_use *uses, int n_uses, const double *values, int n)
{
    effect_use *u = NULL;
    double mean = 0.0;
    int i;
    for (i = 0; i < n_uses && u == NULL; ++i) {
        if (effect_is_per_trial(uses[i].def, uses[i].variant)) {
            u = &uses[i];
        }
    }
    for (i = 0; i < n; ++i) {
        mean += values[i] / n;
    }
    if (u == NULL || n == 0 || !isfinite(mean)) {
        return;
    }
    for (i = 0; i < n; ++i) {
        if (fabs(values[i] - mean) > 0.99 * u->def->per_trial->halfwidth) {
            return;
        }
    }
    u->p[0] = mean;
}

/* tm run into rec and compared with the trial (a per-trial use profiled) */
static int run_and_compare(const diag_trial *dt, trial_model *tm, sim_record *rec, diag_gap *g,
                           double (*resid)[TRIAL_MAX_SAMPLES])
{
    int k = per_trial_use(tm);
    int rc;
    if (k < 0) {
        rc = trial_model_run(tm, rec);
        diag_compare(dt, rec, g, resid);
        return rc;
    }
    rc = run_profiled(dt, tm, k, rec, g);
    if (resid != NULL) {
        /* the residuals at the profiled value, which the comparison resets */
        double v = g->trial_value;
        diag_compare(dt, rec, g, resid);
        g->trial_value = v;
    }
    return rc;
}

int diag_eval_uses(const diag_trial *dt, const effect_use *uses, int n_uses, diag_gap *g, sim_record *rec)
{
    trial_model tm = dt->base;
    int i;
    int rc;
    for (i = 0; i < n_uses; ++i) {
        if (trial_model_add(&tm, uses[i].def, uses[i].variant, uses[i].p) != 0) {
            return -1;
        }
    }
    rc = run_and_compare(dt, &tm, rec, g, NULL);
    if (rc == 0 && rec->num_flags != 0u) {
        rc = DIAG_RUN_SATURATED;
    }
    diag_count_sims(1);
    if (dt->counter != NULL) {
        pthread_mutex_lock(&dt->counter->lock);
        dt->counter->runs++;
        if (rc == DIAG_RUN_SATURATED) {
            dt->counter->saturated++;
            dt->counter->saturated_flags |= rec->num_flags;
        }
        pthread_mutex_unlock(&dt->counter->lock);
    }
    return rc;
}

double diag_set_gap(const diag_gap *g, int n)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        s += g[i].combined * g[i].combined;
    }
    return n > 0 ? sqrt(s / n) : 0.0;
}

/* ------------------------------------------------------ the floor --- */

typedef struct floor_task {
    diag_trial *trials;
    int n_inputs;       /* per trial */
    double (*gaps)[DIAG_N_CH + 1];
    sim_record *base_rec; /* per trial */
} floor_task;

/* input i of a landing: the touchdown quantity moved by one sigma */
static int perturb_landing(trial_model *tm, const trial_data *t, int i)
{
    gm_spec_touchdown *td = &tm->gm.td;
    switch (i) {
    case 0: td->v_down_mps += t->sigma_velocity_mps; return 1;
    case 1: td->v_horiz_mps += t->sigma_velocity_mps; return 1;
    case 2: td->shoulder_deg += t->sigma_angle_deg; return 1;
    case 3: td->hip_deg += t->sigma_angle_deg; return 1;
    case 4: td->knee_deg += t->sigma_angle_deg; return 1;
    case 5: td->ankle_deg += t->sigma_angle_deg; return 1;
    case 6: td->shoulder_dps += t->sigma_rate_dps; return 1;
    case 7: td->hip_dps += t->sigma_rate_dps; return 1;
    case 8: td->knee_dps += t->sigma_rate_dps; return 1;
    case 9: td->ankle_dps += t->sigma_rate_dps; return 1;
    case 10:
        if (td->have_trunk_angle || td->have_shank_angle || td->have_foot_pitch) {
            td->trunk_deg += t->sigma_angle_deg;
            td->shank_deg += t->sigma_angle_deg;
            td->foot_pitch_deg += t->sigma_angle_deg;
        } else {
            td->com_ahead_of_mp_m += t->sigma_position_m;
        }
        return 1;
    default: return 0;
    }
}

#define FLOOR_INPUTS DIAG_FLOOR_INPUTS

static void floor_one(void *vctx, int index)
{
    floor_task *f = vctx;
    int trial = index / FLOOR_INPUTS;
    int input = index % FLOOR_INPUTS;
    diag_trial *dt = &f->trials[trial];
    sim_record *rec;
    trial_model tm = dt->base;
    diag_gap g;
    int ok;
    int ch;
    if (tm.kind == EFFECT_LANDING) {
        ok = perturb_landing(&tm, dt->data, input);
    } else {
        ok = input < 2;
        if (input == 0) {
            tm.drop.v_down_mps += dt->data->sigma_velocity_mps;
        } else if (input == 1) {
            ok = fabs(tm.drop.v_horiz_mps) > 0.0;
            tm.drop.v_horiz_mps += dt->data->sigma_velocity_mps;
        }
    }
    f->gaps[index][DIAG_N_CH] = 0.0;
    for (ch = 0; ch < DIAG_N_CH; ++ch) {
        f->gaps[index][ch] = 0.0;
    }
    rec = malloc(sizeof *rec);
    if (!ok || rec == NULL) {
        free(rec);
        return;
    }
    trial_model_run(&tm, rec);
    diag_count_sims(1);
    /* the perturbed model against the unperturbed one: compare the two
     * simulations through the trial's sample times and scales */
    {
        const sim_record *b = &f->base_rec[trial];
        double wsum = 0.0;
        double csum = 0.0;
        for (ch = 0; ch < DIAG_N_CH; ++ch) {
            double ss = 0.0;
            int n = 0;
            int k;
            for (k = 0; k < dt->n; ++k) {
                double d = diag_sim_at(dt, rec, ch, dt->i0 + k) - diag_sim_at(dt, b, ch, dt->i0 + k);
                if (k < DIAG_SENS_MAX) {
                    dt->td_sens[input][ch][k] = d; /* this task's own slice */
                }
                ss += d * d;
                n++;
            }
            g.ch[ch] = (dt->scale[ch] > 0.0 && n > 0) ? 100.0 * sqrt(ss / n) / dt->scale[ch] : 0.0;
            f->gaps[index][ch] = g.ch[ch];
            if (dt->scale[ch] > 0.0) {
                wsum += 1.0;
                csum += g.ch[ch] * g.ch[ch];
            }
        }
        f->gaps[index][DIAG_N_CH] = wsum > 0.0 ? sqrt(csum / wsum) : 0.0;
    }
    free(rec);
}

typedef struct base_task {
    diag_trial *trials;
    sim_record *recs;
} base_task;

static void base_one(void *vctx, int i)
{
    base_task *b = vctx;
    trial_model_run(&b->trials[i].base, &b->recs[i]);
    diag_count_sims(1);
}

void diag_floors(diag_trial *trials, int n, int threads)
{
    floor_task f;
    base_task b;
    int i;
    int ch;
    sim_record *recs = malloc(sizeof *recs * (size_t)n);
    double (*gaps)[DIAG_N_CH + 1] = malloc(sizeof *gaps * (size_t)(n * FLOOR_INPUTS));
    if (recs == NULL || gaps == NULL) {
        free(recs);
        free(gaps);
        return;
    }
    b.trials = trials;
    b.recs = recs;
    diag_parallel(base_one, &b, n, threads);
    f.trials = trials;
    f.n_inputs = FLOOR_INPUTS;
    f.gaps = gaps;
    f.base_rec = recs;
    diag_parallel(floor_one, &f, n * FLOOR_INPUTS, threads);
    for (i = 0; i < n; ++i) {
        diag_trial *dt = &trials[i];
        const trial_data *t = dt->data;
        const double noise[DIAG_N_CH] = { t->noise_fz_n, t->noise_fy_n, t->noise_m_nm };
        double wsum = 0.0;
        double csum = 0.0;
        double nsum = 0.0;
        for (ch = 0; ch < DIAG_N_CH; ++ch) {
            double s = 0.0;
            double npct = dt->scale[ch] > 0.0 ? 100.0 * noise[ch] / dt->scale[ch] : 0.0;
            int k;
            for (k = 0; k < FLOOR_INPUTS; ++k) {
                s += gaps[i * FLOOR_INPUTS + k][ch] * gaps[i * FLOOR_INPUTS + k][ch];
            }
            dt->floor_ch[ch] = sqrt(s + npct * npct);
            if (dt->scale[ch] > 0.0) {
                wsum += 1.0;
                csum += dt->floor_ch[ch] * dt->floor_ch[ch];
                nsum += npct * npct;
            }
        }
        dt->floor = wsum > 0.0 ? sqrt(csum / wsum) : 0.0;
        dt->noise_pct = wsum > 0.0 ? sqrt(nsum / wsum) : 0.0;
    }
    free(recs);
    free(gaps);
}

void diag_set_weights(diag_trial *trials, int n, double set_floor)
{
    int i;
    int ch;
    for (i = 0; i < n; ++i) {
        for (ch = 0; ch < DIAG_N_CH; ++ch) {
            double f = trials[i].floor_ch[ch];
            trials[i].weight_ch[ch] = (f > 0.0 && set_floor > 0.0) ? set_floor / f : 0.0;
        }
    }
}

/* ------------------------------------------------------ n_eff ------ */

double diag_neff(const diag_trial *trials, int n, const effect_use *uses, int n_uses)
{
    static double resid[DIAG_N_CH][TRIAL_MAX_SAMPLES];
    static sim_record rec;
    static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
    double total = 0.0;
    int i;
    pthread_mutex_lock(&lock);
    for (i = 0; i < n; ++i) {
        const diag_trial *dt = &trials[i];
        diag_gap g;
        trial_model tm = dt->base;
        int ch;
        int j;
        for (j = 0; j < n_uses; ++j) {
            trial_model_add(&tm, uses[j].def, uses[j].variant, uses[j].p);
        }
        run_and_compare(dt, &tm, &rec, &g, resid);
        diag_count_sims(1);
        for (ch = 0; ch < DIAG_N_CH; ++ch) {
            double s0 = 0.0;
            double s1 = 0.0;
            double rho;
            double ne;
            int k;
            if (dt->scale[ch] <= 0.0) {
                continue;
            }
            for (k = 0; k < dt->n; ++k) {
                s0 += resid[ch][k] * resid[ch][k];
                if (k + 1 < dt->n) {
                    s1 += resid[ch][k] * resid[ch][k + 1];
                }
            }
            rho = s0 > 0.0 ? s1 / s0 : 0.0;
            rho = rho < 0.0 ? 0.0 : (rho > 0.999 ? 0.999 : rho);
            /* AR(1): n (1 - rho) / (1 + rho) independent samples */
            ne = (double)dt->n * (1.0 - rho) / (1.0 + rho);
            total += ne < 1.0 ? 1.0 : ne;
        }
    }
    pthread_mutex_unlock(&lock);
    return total < 2.0 ? 2.0 : total;
}
