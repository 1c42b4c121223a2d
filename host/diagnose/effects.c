/*
 * effects.c — the missing-effect library's table (effect.h) and what the
 * effect files share. To add an effect: write host/diagnose/effects/NAME.c with one
 * `const effect_def effect_NAME`, and add it to effect_table below.
 */
#include "effect.h"
#include "host/model/series.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hal/emg_envelope.h"

extern const effect_def effect_mat_mass;
extern const effect_def effect_mat_layer;
extern const effect_def effect_shock_delay;
extern const effect_def effect_horiz_nonlin;
extern const effect_def effect_wobble;
extern const effect_def effect_tendon;
extern const effect_def effect_strength;
extern const effect_def effect_heel_pad;
extern const effect_def effect_joint_damping;
extern const effect_def effect_bone;
extern const effect_def effect_emd;
extern const effect_def effect_plate_lowpass;
extern const effect_def input_velocity;
extern const effect_def input_angle;
extern const effect_def input_rate;
extern const effect_def input_com;
extern const effect_def input_plate_gain;
extern const effect_def input_plate_offset;
extern const effect_def input_clock_offset;
extern const effect_def knob_activation;
extern const effect_def knob_mat_stiffness;

const effect_def *const effect_table[] = {
    &effect_mat_mass,      /* section 3.5.6 */
    &effect_mat_layer,     /* section 3.5.2 */
    &effect_shock_delay,   /* section 3.5.3 */
    &effect_horiz_nonlin,  /* section 3.8 */
    &effect_wobble,        /* section 4.2.9 */
    &effect_tendon,        /* section 4.1.2 */
    &effect_strength,      /* section 5.2.2 */
    &effect_heel_pad,      /* section 4.2.20 */
    &effect_joint_damping, /* section 7.3.7 */
    &effect_bone,          /* section 4.2.12 */
    &effect_emd,           /* section 2.3.3 */
    &effect_plate_lowpass, /* section 3.5.1 */
    /* misstated inputs, fitted like effects (EFFECT_INPUT) */
    &input_velocity,
    &input_angle,
    &input_rate,
    &input_com,
    &input_plate_gain,
    &input_plate_offset,
    &input_clock_offset,
};
const int effect_count = (int)(sizeof effect_table / sizeof effect_table[0]);

const effect_def *const knob_table[] = {
    &knob_activation,
    &knob_mat_stiffness,
};
const int knob_count = (int)(sizeof knob_table / sizeof knob_table[0]);

int effect_variants_exclude(const effect_def *d, int va, int vb)
{
    if (va == vb || va < 0 || vb < 0 || va >= 32 || vb >= 32) {
        return 0;
    }
    return d->variants_exclusive || ((d->alone_variants >> va) & 1u) || ((d->alone_variants >> vb) & 1u);
}

int effect_is_per_trial(const effect_def *d, int variant)
{
    return d->per_trial != NULL && variant >= 0 && variant < 32 && ((d->per_trial->variants >> variant) & 1u);
}

int effect_fit_params(const effect_def *d, int variant, int n_trials)
{
    /* per trial: the first parameter is one per trial; the session's value
     * it is profiled around is not a degree of freedom of its own */
    return d->n_params + (effect_is_per_trial(d, variant) ? n_trials - 1 : 0);
}

const effect_def *effect_find(const char *name)
{
    int i;
    for (i = 0; i < effect_count; ++i) {
        if (strcmp(effect_table[i]->name, name) == 0) {
            return effect_table[i];
        }
    }
    for (i = 0; i < knob_count; ++i) {
        if (strcmp(knob_table[i]->name, name) == 0) {
            return knob_table[i];
        }
    }
    return NULL;
}

/* why effect_parse_id refused id, for the user: an unknown name, or a
 * name whose variant is missing or unknown (with the variants listed) */
void effect_id_problem(char *buf, size_t n, const char *id)
{
    const effect_def *def;
    const char *colon = strchr(id, ':');
    char name[64];
    size_t len = colon ? (size_t)(colon - id) : strlen(id);
    size_t used;
    int v;
    snprintf(name, sizeof name, "%.*s", (int)(len < sizeof name ? len : sizeof name - 1), id);
    def = effect_find(name);
    if (def == NULL) {
        snprintf(buf, n, "unknown effect '%s' (see 'landing diagnose --list')", id);
        return;
    }
    if (def->n_variants == 0) {
        snprintf(buf, n, "effect '%s' has no variants: write '%s'", id, def->name);
        return;
    }
    snprintf(buf, n, "effect '%s' %s: write one of", id, colon == NULL ? "needs a variant" : "has no such variant");
    for (v = 0; v < def->n_variants; ++v) {
        used = strlen(buf);
        snprintf(buf + used, n - used, "%s %s:%s", v == 0 ? "" : ",", def->name, def->variant[v]);
    }
}

int effect_parse_id(const char *id, const effect_def **def, int *variant)
{
    char name[64];
    const char *colon = strchr(id, ':');
    size_t len = colon ? (size_t)(colon - id) : strlen(id);
    int v;
    if (len == 0 || len >= sizeof name) {
        return 0;
    }
    memcpy(name, id, len);
    name[len] = '\0';
    *def = effect_find(name);
    *variant = 0;
    if (*def == NULL) {
        return 0;
    }
    if ((*def)->n_variants == 0) {
        return colon == NULL;
    }
    if (colon == NULL) {
        return 0;
    }
    for (v = 0; v < (*def)->n_variants; ++v) {
        if (strcmp(colon + 1, (*def)->variant[v]) == 0) {
            *variant = v;
            return 1;
        }
    }
    return 0;
}

void effect_id(char *buf, size_t n, const effect_def *def, int variant)
{
    if (def->n_variants > 0) {
        snprintf(buf, n, "%s:%s", def->name, def->variant[variant]);
    } else {
        snprintf(buf, n, "%s", def->name);
    }
}

void effect_describe_use(char *buf, size_t n, const effect_use *u, const effect_base *base)
{
    if (u->def->describe != NULL) {
        u->def->describe(buf, n, base, u->variant, u->p);
    } else {
        size_t used;
        int i;
        effect_id(buf, n, u->def, u->variant);
        used = strlen(buf);
        for (i = 0; i < u->def->n_params && used < n; ++i) {
            snprintf(buf + used, n - used, "%s %s = %.4g", i ? "," : ":", u->def->param[i].name, u->p[i]);
            used = strlen(buf);
        }
    }
}

int effect_usable(const effect_def *def, int variant, const effect_base *base, const char **why)
{
    unsigned want = (base->gm != NULL) ? EFFECT_LANDING : EFFECT_DROP;
    *why = NULL;
    if (!(def->kinds & want)) {
        *why = (want == EFFECT_LANDING) ? "not an effect of a landing" : "not an effect of a drop test";
        return 0;
    }
    if (def->not_applicable != NULL) {
        *why = def->not_applicable(base, variant);
    }
    return *why == NULL;
}

void effect_draw_hidden(const effect_def *def, unsigned long long seed, double *p)
{
    unsigned long long x = seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
    int k;
    for (k = 0; k < def->n_params; ++k) {
        const effect_param *q = &def->param[k];
        double f;
        /* SplitMix64 step */
        x += 0x9E3779B97F4A7C15ull;
        {
            unsigned long long z = x;
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
            z ^= z >> 31;
            f = (double)(z >> 11) / 9007199254740992.0;
        }
        p[k] = (q->log_scale && q->hidden_lo > 0.0) ? q->hidden_lo * pow(q->hidden_hi / q->hidden_lo, f)
                                                    : q->hidden_lo + (q->hidden_hi - q->hidden_lo) * f;
    }
}

/* ------------------------------------------------ post-processing --- */

static void delay_series(double *y, int n, double shift_samples)
{
    /* y_new[i] = y(i − s), linear interpolation, 0 before the start; in
     * place from the end backwards (sources are at lower indices) */
    int i;
    for (i = n - 1; i >= 0; --i) {
        y[i] = series_at(y, n, 1.0, (double)i - shift_samples);
    }
}

void effect_delay_record(sim_record *r, double delay_s)
{
    double s = delay_s / r->dt_s;
    if (!(s > 0.0)) {
        return;
    }
    delay_series(r->fz_n, r->n, s);
    delay_series(r->fy_n, r->n, s);
    delay_series(r->mfz_nm, r->n, s);
}

static void filtfilt(double *y, int n, double fc_hz, double fs_hz, int pad)
{
    static const int max_total = SIMREC_MAX + 2000;
    double buf[SIMREC_MAX + 2000];
    biquad f;
    int total = n + pad;
    int i;
    if (n < 1 || total > max_total || !biquad_butter_lowpass(&f, fc_hz, fs_hz)) {
        return;
    }
    for (i = 0; i < n; ++i) {
        buf[i] = y[i];
    }
    for (i = n; i < total; ++i) {
        buf[i] = y[n - 1];
    }
    /* the record starts at touchdown with the plate unloaded (0), the
     * state a filter running since before touchdown would be in */
    for (i = 0; i < total; ++i) {
        buf[i] = biquad_step(&f, buf[i]);
    }
    /* backward pass, started settled on the padded end value */
    biquad_butter_lowpass(&f, fc_hz, fs_hz);
    for (i = 0; i < 200; ++i) {
        (void)biquad_step(&f, buf[total - 1]);
    }
    for (i = total - 1; i >= 0; --i) {
        buf[i] = biquad_step(&f, buf[i]);
    }
    for (i = 0; i < n; ++i) {
        y[i] = buf[i];
    }
}

static void forward(double *y, int n, double fc_hz, double fs_hz)
{
    biquad f;
    int i;
    if (n < 1 || !biquad_butter_lowpass(&f, fc_hz, fs_hz)) {
        return;
    }
    /* the record starts at touchdown with the plate unloaded (0): the
     * filter, running since before touchdown, is settled at 0 */
    for (i = 0; i < n; ++i) {
        y[i] = biquad_step(&f, y[i]);
    }
}

void effect_lowpass_causal_record(sim_record *r, double fc_hz)
{
    double fs = 1.0 / r->dt_s;
    if (!(fc_hz > 0.0) || fc_hz >= 0.45 * fs) {
        return;
    }
    forward(r->fz_n, r->n, fc_hz, fs);
    forward(r->fy_n, r->n, fc_hz, fs);
    forward(r->mfz_nm, r->n, fc_hz, fs);
}

void effect_lowpass_record(sim_record *r, double fc_hz)
{
    double fs = 1.0 / r->dt_s;
    int pad = (int)(0.05 / r->dt_s + 0.5);
    if (!(fc_hz > 0.0) || fc_hz >= 0.45 * fs) {
        return; /* at or above Nyquist: no filtering (the "off" value) */
    }
    filtfilt(r->fz_n, r->n, fc_hz, fs, pad);
    filtfilt(r->fy_n, r->n, fc_hz, fs, pad);
    filtfilt(r->mfz_nm, r->n, fc_hz, fs, pad);
}
