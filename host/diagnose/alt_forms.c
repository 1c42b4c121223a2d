/*
 * alt_forms.c — the independent generator's table, draws and the trial
 * it builds (alt.h). The forms themselves are in alt_mat.c (the mat),
 * alt_body.c (the gymnast), alt_plate.c (the plate and the inputs).
 */
#include "alt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "host/model/touchdown.h"

/* the mat */
extern const alt_form alt_mat_mass_lower_layer, alt_mat_mass_foam_split, alt_mat_mass_foam_third;
extern const alt_form alt_mat_layer_kelvin_voigt, alt_mat_layer_split_top;
extern const alt_form alt_shock_dispersive, alt_shock_load_dependent, alt_shock_shear_slower;
extern const alt_form alt_horiz_thesis_poly, alt_horiz_soft_then_stiff;
/* the gymnast */
extern const alt_form alt_wobble_per_segment, alt_wobble_damped;
extern const alt_form alt_tendon_extensors, alt_tendon_per_joint;
extern const alt_form alt_ankle_angle_curve, alt_ankle_biarticular, alt_knee_angle_curve, alt_knee_biarticular;
extern const alt_form alt_heel_linear, alt_heel_cubic;
extern const alt_form alt_damping_knee_hip, alt_damping_muscle;
extern const alt_form alt_bone_forefoot, alt_bone_stiffening;
extern const alt_form alt_emd_slow, alt_emd_latency;
/* the plate */
extern const alt_form alt_lowpass_butter4, alt_lowpass_rc2, alt_lowpass_average;
/* misstated inputs */
extern const alt_form alt_velocity_scale, alt_velocity_per_trial, alt_velocity_frame_rate;
extern const alt_form alt_gain_cell, alt_gain_load, alt_gain_two_cells;
extern const alt_form alt_offset_bad_zero, alt_offset_creep;
extern const alt_form alt_clock_jitter, alt_clock_drift, alt_clock_rate, alt_clock_latency;

const alt_form *const alt_forms[] = {
    &alt_mat_mass_lower_layer, &alt_mat_mass_foam_split, &alt_mat_mass_foam_third,
    &alt_mat_layer_kelvin_voigt, &alt_mat_layer_split_top,
    &alt_shock_dispersive, &alt_shock_load_dependent, &alt_shock_shear_slower,
    &alt_horiz_thesis_poly, &alt_horiz_soft_then_stiff,
    &alt_wobble_per_segment, &alt_wobble_damped,
    &alt_tendon_extensors, &alt_tendon_per_joint,
    &alt_ankle_angle_curve, &alt_ankle_biarticular, &alt_knee_angle_curve, &alt_knee_biarticular,
    &alt_heel_linear, &alt_heel_cubic,
    &alt_damping_knee_hip, &alt_damping_muscle,
    &alt_bone_forefoot, &alt_bone_stiffening,
    &alt_emd_slow, &alt_emd_latency,
    &alt_lowpass_butter4, &alt_lowpass_rc2, &alt_lowpass_average,
    &alt_velocity_scale, &alt_velocity_per_trial,
    &alt_gain_cell, &alt_gain_load,
    &alt_offset_bad_zero, &alt_offset_creep,
    &alt_clock_jitter, &alt_clock_drift,
    /* added in the sixth session (issue 13), when the library gained the
     * scale and one-cell input candidates: each input keeps two forms that
     * differ from every candidate of its own */
    &alt_velocity_frame_rate, &alt_gain_two_cells,
    /* added in the ninth session, when the library gained the per-trial
     * clock offset (which the jitter and drift forms above are) */
    &alt_clock_rate, &alt_clock_latency,
};
const int alt_form_count = (int)(sizeof alt_forms / sizeof alt_forms[0]);
const int alt_form_added_from = 37;

void alt_form_id(char *buf, size_t n, const alt_form *f)
{
    snprintf(buf, n, "%s@%s", f->hides, f->name);
}

const alt_form *alt_find(const char *id)
{
    int i;
    for (i = 0; i < alt_form_count; ++i) {
        char have[96];
        alt_form_id(have, sizeof have, alt_forms[i]);
        if (strcmp(have, id) == 0) {
            return alt_forms[i];
        }
    }
    return NULL;
}

/* SplitMix64: the generator's own stream (not the library's draw) */
double alt_unit_draw(unsigned long long *x)
{
    unsigned long long z = (*x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return ((double)(z >> 11) + 0.5) / 9007199254740992.0;
}

void alt_draw(const alt_form *f, unsigned long long seed, int index, int n, double *p)
{
    unsigned long long x = seed * 0xD1B54A32D192ED03ull + 0x8CB92BA72F3D8DD7ull;
    int k;
    if (n < 1) {
        n = 1;
    }
    for (k = 0; k < f->n_params; ++k) {
        const alt_param *q = &f->param[k];
        /* the index-th of n strata, a random point inside it; a second
         * parameter runs through its strata in another order */
        int stratum = (k == 0) ? index % n : (index * 7 + 3) % n;
        double u = ((double)stratum + alt_unit_draw(&x)) / (double)n;
        double v = (q->log_scale && q->lo > 0.0) ? q->lo * pow(q->hi / q->lo, u) : q->lo + (q->hi - q->lo) * u;
        if (q->either_sign && alt_unit_draw(&x) < 0.5) {
            v = -v;
        }
        p[k] = v;
    }
}

static void describe(alt_trial *at)
{
    size_t used;
    int k;
    alt_form_id(at->id, sizeof at->id, at->form);
    snprintf(at->note, sizeof at->note, "%s: %s (", at->id, at->form->what);
    used = strlen(at->note);
    for (k = 0; k < at->form->n_params && used < sizeof at->note; ++k) {
        snprintf(at->note + used, sizeof at->note - used, "%s%s = %.4g", k ? ", " : "", at->form->param[k].name,
                 at->p[k]);
        used = strlen(at->note);
    }
    if (used < sizeof at->note) {
        snprintf(at->note + used, sizeof at->note - used, ")");
    }
}

/* the truth's description and its plate series */
static int run_truth(alt_trial *at, char *err, size_t err_size)
{
    const alt_form *f = at->form;
    if (at->truth.kind == EFFECT_LANDING) {
        at->neural = at->truth.gm;
        if (f->gm != NULL) {
            f->gm(&at->truth.gm, &at->neural, at->p);
        }
        gm_touchdown_d(&at->neural);
        {
            gm_spec s = at->truth.gm;
            gm_touchdown_d(&s);
            if (at->truth.use_double) {
                gm_record_d(&s, at->truth.duration_s, &at->rec);
            } else {
                gm_record_q(&s, at->truth.duration_s, &at->rec);
            }
        }
    } else {
        drop_spec d = at->truth.drop;
        if (f->drop != NULL) {
            f->drop(&d, at->p);
        }
        at->truth.drop = d;
        if (at->truth.use_double) {
            drop_record_d(&d, at->truth.duration_s, &at->rec);
        } else {
            drop_record_q(&d, at->truth.duration_s, &at->rec);
        }
    }
    if (!at->rec.finite) {
        snprintf(err, err_size, "%s: the truth's run failed (non-finite output)", at->id);
        return -1;
    }
    if (f->through_mat != NULL) {
        f->through_mat(&at->rec, at->p);
    }
    return 0;
}

static void chain_hook(void *ctx, synth_raw *raw)
{
    const alt_trial *at = ctx;
    at->form->chain(raw, at->p);
}

int alt_prepare(alt_trial *at, const alt_form *f, const double *p, const trial_model *base, const alt_where *w,
                char *err, size_t err_size)
{
    unsigned want = base->kind;
    int k;
    memset(at, 0, sizeof *at);
    at->form = f;
    for (k = 0; k < f->n_params; ++k) {
        at->p[k] = p[k];
    }
    describe(at);
    if (!(f->kinds & want) || base->n_uses != 0) {
        snprintf(err, err_size, "%s: not a form for a %s base without effects", at->id,
                 want == EFFECT_LANDING ? "landing" : "drop");
        return -1;
    }
    at->truth = *base;
    if (run_truth(at, err, err_size) != 0) {
        return -1;
    }
    /* the sidecar states the base's touchdown (the truth), unless misstated */
    at->stated = *base;
    at->alter.stated_td_offset_s = 0.0;
    if (f->misstate != NULL) {
        f->misstate(&at->stated, &at->alter.stated_td_offset_s, at->p, w);
    }
    at->alter.rec = &at->rec;
    at->alter.neural = (base->kind == EFFECT_LANDING) ? &at->neural : NULL;
    at->alter.chain = (f->chain != NULL) ? chain_hook : NULL;
    at->alter.chain_ctx = at;
    at->alter.stated = &at->stated;
    at->alter.hidden_id = at->id;
    at->alter.hidden_note = at->note;
    return 0;
}
