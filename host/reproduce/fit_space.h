/*
 * fit_space.h — the parameters an evaluation or a landing-strategy
 * optimisation may change, their bounds, and how a point of that space is
 * written into a gm_spec.
 *
 * Activation (§5.3, Tables 5.1/5.2): per joint (ankle, knee, hip,
 * shoulder) the extensor ramp (extact1 start level, extact2 end level,
 * extact4 ramp time; extact3 = 0) and the flexor ramp (flexact2 start,
 * flexact1 end, flexact4 time; flexact3 = 0) — 24 parameters. Levels are on
 * the 0–2 scale of Appendix K (docs/MODEL.md §3), so the bounds are twice
 * the printed 0–1 bounds. Where Appendix K's own fitted value lies outside
 * those bounds (12 of its 288 values, all flexor levels) the bound is
 * widened to contain it, so the fit can start from the thesis's solution;
 * fit_space records which.
 *
 * Touchdown (optional, "if needed" in issue 5): the two estimated
 * quantities — how far the CoM is ahead of the MP joint (sets the trunk
 * angle) and the whole-body angular momentum — within ±FIT_TD_COM_RANGE_M
 * and ±FIT_TD_H_RANGE_KGM2PS of the trial's estimate: the range a lost
 * Figure 4.28 could plausibly have shown. 0.15 m of CoM offset is about
 * 10° of whole-body lean (the back somersault's trunk then ranges from
 * about 25° to 50° from the vertical; a flat foot at touchdown would give
 * 7°); 50 kg m²/s is about 4 rad/s of residual somersault rotation of the
 * extended body (whole-body inertia about the CoM ≈ 12 kg m²), the most a
 * standing somersault or a vault could plausibly carry into the landing.
 *
 * Mat (Chapter 6, §6.2): stiffness and damping of the three layers of the
 * evaluation mat, bounds ± pct of their values (the thesis: ±20 %, then
 * damping +1000 %).
 */
#ifndef LM_REPRODUCE_FIT_SPACE_H
#define LM_REPRODUCE_FIT_SPACE_H

#include "host/model/gm_spec.h"

#define FIT_MAX_PARAMS 32
#define FIT_TD_COM_RANGE_M 0.15
#define FIT_TD_H_RANGE_KGM2PS 50.0

enum fit_kind { FIT_ACT_LEVEL = 0, FIT_ACT_TIME, FIT_TD_COM, FIT_TD_H, FIT_MAT_K, FIT_MAT_C };

typedef struct fit_param {
    char name[40];      /* "knee.ext.start", "td.com_ahead_of_mp_m", "mat.top.k" */
    int kind;           /* enum fit_kind */
    int muscle;         /* spec->mus index (activation), mat spring index (mat) */
    int field;          /* 0 start, 1 end, 2 duration (activation) */
    double lower, upper;
    double x0;          /* the starting value (Appendix K, the estimate, the mat) */
    int widened;        /* the printed bound was widened to contain x0 */
} fit_param;

typedef struct fit_space {
    int n;
    fit_param p[FIT_MAX_PARAMS];
} fit_space;

/* The printed bounds of Tables 5.1 and 5.2 (0–1 scale, seconds). */
typedef struct fit_act_bounds {
    double ext_start_lo, ext_start_hi;     /* extact1 */
    double ext_end_lo, ext_end_hi;         /* extact2 */
    double ext_time_lo_model1_s, ext_time_lo_model23_s, ext_time_hi_s; /* extact4 */
    double flex_end_lo, flex_end_hi;       /* flexact1 (the level it ramps down to) */
    double flex_start_lo, flex_start_hi;   /* flexact2 (the level it starts at) */
    double flex_time_lo_s, flex_time_hi_s; /* flexact4 */
} fit_act_bounds;

/* Read [table.5.1] and [table.5.2] of data/thesis/ch5-ch6-tables.ini.
 * Returns the number of errors (reported file:line). */
int fit_act_bounds_load(const char *data_root, fit_act_bounds *b);

/* Start an empty space. */
void fit_space_init(fit_space *s);
/* Add the 24 activation parameters, starting from base's ramps. */
void fit_space_add_activation(fit_space *s, const gm_spec *base, const fit_act_bounds *b);
/* Add the two touchdown estimates, starting from base's. */
void fit_space_add_touchdown(fit_space *s, const gm_spec *base);
/* Add the six mat parameters (layers top, middle, bottom: k then c):
 * stiffness within ±k_pct %, damping within [−c_lo_pct, +c_hi_pct] %. */
void fit_space_add_mat(fit_space *s, const gm_spec *base, double k_pct, double c_lo_pct, double c_hi_pct);

/* Starting point, bounds as arrays (n values each). */
void fit_space_x0(const fit_space *s, double *x);
void fit_space_bounds(const fit_space *s, double *lower, double *upper);

/* spec = base with the parameters set to x, touchdown recomputed when a
 * touchdown parameter is in the space (or always when recompute_td). */
void fit_space_apply(const fit_space *s, const double *x, const gm_spec *base, gm_spec *spec);

/* Index of a parameter by name, -1 if absent. */
int fit_space_find(const fit_space *s, const char *name);

#endif
