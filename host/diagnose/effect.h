/*
 * effect.h — the missing-effect library: physical effects the thesis model
 * leaves out (or gets wrong), each a named, bounded change of a model
 * (docs/MODEL.md §6, the thesis's own record of effects found by hand).
 *
 * An effect is one file, host/diagnose/effects/NAME.c, defining one `effect_def`,
 * plus one line in the table of host/diagnose/effects.c. It changes a model in one
 * or both of two ways:
 *   apply_gm / apply_drop  change the model's description (gm_spec for a
 *                          landing, drop_spec for a drop test) before it
 *                          runs — mat layers, muscles, optional core physics
 *                          (core/gm_extra.h) …
 *   post                   change what the plate reports (a delay through
 *                          the mat, the plate's low-pass), run on the
 *                          simulated plate series in post_order.
 * Parameters are few (1–2), bounded, with their unit in the name; every
 * effect has an "off" value at which it changes nothing (or is absent).
 * Effects with variants (strength: which joint) are one definition whose
 * candidates are (effect, variant) pairs.
 *
 * Base knobs use the same struct (kind flag EFFECT_KNOB): parameters of
 * the base model the diagnosis may re-fit alongside a candidate (e.g. an
 * overall activation level), never named as "missing".
 */
#ifndef LM_DIAGNOSE_EFFECT_H
#define LM_DIAGNOSE_EFFECT_H

#include <stddef.h>

#include "host/model/drop_run.h"
#include "host/model/gm_spec.h"
#include "host/model/plate_record.h"

#define EFFECT_MAX_PARAMS 3
#define EFFECT_MAX_VARIANTS 4

enum effect_kind_bits {
    EFFECT_LANDING = 1u, /* applies to the gymnast–mat landing */
    EFFECT_DROP = 2u,    /* applies to an impactor drop test */
    EFFECT_KNOB = 4u,    /* a base-model knob, not a candidate */
    EFFECT_INPUT = 8u    /* a misstated input (touchdown state, plate calibration, clock), fitted
                            like an effect and reported as "the input looks wrong" */
};

typedef struct effect_param {
    const char *name;       /* with its unit: "added_mass_kg" */
    const char *label;      /* for reports: "mass added to the top layer" */
    double lo, hi;          /* fit bounds */
    double hidden_lo;       /* range drawn for hidden-effect self-tests (its */
    double hidden_hi;       /*   physically plausible AND noticeable part) */
    double off;             /* the value at which the effect vanishes; outside [lo, hi] when
                               no value inside does (a pad of any stiffness is a pad: only
                               leaving the effect out removes it) */
    double start;           /* where a fit starts (usually a mid-range value) */
    int log_scale;          /* 1: grids and draws uniform in log */
} effect_param;

struct effect_def;

/* A parameter that holds per trial: in the variants it names, the
 * effect's first parameter is the session's value, and each trial's own
 * value lies within +-halfwidth of it. The diagnosis does not fit one
 * value per trial through the optimiser: it profiles each trial's own
 * value out (host/diagnose/compare.c, diag_eval_uses), which needs the
 * effect to act through its post hook alone (the model runs once per
 * trial, the hook is re-run per trial value). Its cost in the BIC is one
 * parameter per trial in place of the first. */
typedef struct effect_per_trial {
    unsigned variants;     /* bit v: variant v's first parameter is per trial */
    double halfwidth;      /* each trial's value within +-this of the first parameter */
    double step;           /* the profile's coarse grid (it then refines to 1/100 of it) */
} effect_per_trial;

/* the base a "not applicable" check sees: one of the two is non-NULL */
typedef struct effect_base {
    const gm_spec *gm;
    const drop_spec *drop;
} effect_base;

typedef struct effect_def {
    const char *name;       /* identifier in files, the CSV and the CLI */
    const char *title;      /* for the report: "mat effective mass" */
    const char *physics;    /* what it is, physically (one or two sentences) */
    const char *evidence;   /* the signature to expect in the plate data */
    const char *thesis_ref; /* where the thesis found / discussed it */
    unsigned kinds;         /* EFFECT_LANDING | EFFECT_DROP | EFFECT_KNOB */
    int n_params;
    effect_param param[EFFECT_MAX_PARAMS];
    int n_variants;         /* 0: no variants */
    const char *variant[EFFECT_MAX_VARIANTS];
    /* NULL when it can be added to this base, else why not ("already in
     * the base"); may be NULL (always applicable). */
    const char *(*not_applicable)(const effect_base *base, int variant);
    void (*apply_gm)(gm_spec *s, int variant, const double *p);
    void (*apply_drop)(drop_spec *s, int variant, const double *p);
    void (*post)(sim_record *r, int variant, const double *p);
    int post_order;         /* 10: through the mat (delay), 20: the plate's own chain */
    /* "ankle plantar-flexor T0 ×1.85 (138 → 255 N·m)"; may be NULL */
    void (*describe)(char *buf, size_t n, const effect_base *base, int variant, const double *p);
    /* evidence outside the fitted plate channels (run.c's discrimination):
     * the model must run this much past the compared window (a post that
     * moves the record earlier needs it) */
    double run_extra_s;
    /* the lag (ms, + = the recorded EMG later than the model's activation)
     * the effect predicts for the EMG, which rides on the plate's clock;
     * NULL: none */
    double (*emg_lag_ms)(const double *p);
    /* 1: the effect acts in the plate's own chain (what the plate reports),
     * so it filters the plate's noise too; 0: in the mat or the body */
    int in_plate_chain;
    /* 1: the variants are alternative forms of one effect (a filter zero
     * phase or causal): a model holds one of them at most; 0: they are
     * places (strength at the ankle and at the knee can both be off) */
    int variants_exclusive;
    /* bit v: variant v excludes every other variant, though the others are
     * places (td_velocity's scale: one factor on every velocity is a form
     * of the same misstatement as an error of one component, while the
     * vertical and the horizontal component can both be off) */
    unsigned alone_variants;
    /* NULL: every parameter is common to the trials; else which variants
     * hold their first parameter per trial (effect_per_trial) */
    const effect_per_trial *per_trial;
} effect_def;

/* One effect in use: which, which variant, its parameter values. */
typedef struct effect_use {
    const effect_def *def;
    int variant;
    double p[EFFECT_MAX_PARAMS];
} effect_use;

/* --- the library (host/diagnose/effects.c) --- */
extern const effect_def *const effect_table[];
extern const int effect_count;
extern const effect_def *const knob_table[];
extern const int knob_count;

/* 1 when a model holds at most one of variants va and vb of d (va != vb):
 * they are alternative forms of one effect, not two places of it */
int effect_variants_exclude(const effect_def *d, int va, int vb);
/* by name ("strength"), or NULL */
const effect_def *effect_find(const char *name);
/* "strength:ankle" / "wobble" -> def and variant; 0 if unknown */
int effect_parse_id(const char *id, const effect_def **def, int *variant);
/* why effect_parse_id refused id ("unknown effect ...", "needs a variant: write one of ...") */
void effect_id_problem(char *buf, size_t n, const char *id);
/* "strength:ankle" / "wobble" */
void effect_id(char *buf, size_t n, const effect_def *def, int variant);
/* the use's description: describe() or "name: p1 = v1, ..." */
void effect_describe_use(char *buf, size_t n, const effect_use *u, const effect_base *base);
/* is it a candidate for a base of this kind, and applicable? (reason in *why) */
int effect_usable(const effect_def *def, int variant, const effect_base *base, const char **why);

/* Parameters drawn from the effect's self-test (hidden) ranges, uniform
 * (in log for log-scale parameters), reproducibly from seed. */
void effect_draw_hidden(const effect_def *def, unsigned long long seed, double *p);

/* 1 when variant of d holds its first parameter per trial */
int effect_is_per_trial(const effect_def *d, int variant);
/* the parameters a use of (d, variant) costs in a fit of n_trials trials */
int effect_fit_params(const effect_def *d, int variant, int n_trials);

/* --- helpers for effect files --- */
/* Delay every plate channel of r by delay_s (linear interpolation; the
 * plate reads 0 before the shifted onset). */
void effect_delay_record(sim_record *r, double delay_s);
/* Zero-phase (forward then backward) 2nd-order Butterworth low-pass of
 * every plate channel at fc_hz; the end is padded by holding the last
 * value for 50 ms so the backward pass starts settled. */
void effect_lowpass_record(sim_record *r, double fc_hz);
/* The same filter run forward only (causal, as an amplifier's), from the
 * plate's unloaded state at touchdown. */
void effect_lowpass_causal_record(sim_record *r, double fc_hz);

#endif
