/*
 * repro.h — `landing reproduce`: Chapters 3, 5 and 6 of the thesis rerun
 * on our model, with the thesis's numbers beside ours.
 *
 *   repro_ch5_run     the evaluation (§5.3): activations (and the two
 *                     touchdown estimates) fitted for models 1–3 × four
 *                     skills; internal loads (Tables 5.6–5.8) of the fits
 *   repro_ch6_run     landing-strategy optimisation with S1 and S2, mat
 *                     optimisation ±20 % and with +1000 % damping (§6.1–6.3)
 *   repro_sens_run    ±10 % of every mat and gymnast parameter
 *   repro_findings    the five key findings, each reproduced or not
 *   repro_write_*     report.md sections, findings.csv, SVG plots
 */
#ifndef LM_REPRODUCE_REPRO_H
#define LM_REPRODUCE_REPRO_H

#include <stdio.h>

#include "fit.h"

#define REPRO_N_TRIALS 4
#define REPRO_N_MODELS 3
#define REPRO_CH6_SKILLS 2 /* front and back somersault (§6.3: the best evaluated) */

extern const char *const repro_trial_names[REPRO_N_TRIALS];  /* back, front, handspring, tsukahara */
extern const char *const repro_trial_labels[REPRO_N_TRIALS];
extern const char *const repro_trial_keys[REPRO_N_TRIALS];   /* back_somersault, … as in the data */
extern const int repro_ch6_trial[REPRO_CH6_SKILLS];          /* front, back: indices into the above */

typedef struct repro_opts {
    const char *data_root;  /* NULL: embedded data */
    const char *out_dir;
    int threads;
    long evals_eval;        /* simplex evaluations per evaluation fit */
    long evals_strategy;    /* per landing-strategy optimisation */
    long evals_mat;         /* per mat optimisation */
    int sens_on;
    int progress;           /* one line per finished optimisation on stderr */
} repro_opts;

typedef struct repro_ch6 {
    repro_fit s1[REPRO_CH6_SKILLS];
    repro_fit s2[REPRO_CH6_SKILLS];
    repro_fit mat20[REPRO_CH6_SKILLS];
    repro_fit mat1000;               /* front somersault, damping up to +1000 % */
    landing_eval damp20_front;       /* direct check: every damping +20 %, nothing else changed */
    landing_eval damp1000_front;     /* … and ×11 */
} repro_ch6;

#define REPRO_MAX_SENS 96

typedef struct repro_sens_row {
    char name[48];
    char group[16];        /* "mat" or "gymnast" */
    double base_value;
    /* per Chapter 6 skill, for -10 % and +10 %: % change of peak VGRF and of
     * the peak bone torque (the larger of shank and thigh) */
    double d_vgrf_pct[REPRO_CH6_SKILLS][2];
    double d_bone_pct[REPRO_CH6_SKILLS][2];
    int failed;            /* a perturbed run saturated */
} repro_sens_row;

typedef struct repro_finding {
    char id[8];
    char text[160];
    char thesis[160];
    char ours[640];
    const char *reproduced; /* "yes", "no", "partly" */
} repro_finding;

#define REPRO_N_FINDINGS 5

/* Section 3.7.1 redone: model 1 of the mat fitted by simulated annealing
 * (ch3fit.c). Quantities: peak force (N), time to peak (s), maximum
 * deformation (m). */
#define RC3_NQ 3
#define RC3_MAX_TRIALS 8

#define RC3_NFITS 2 /* 0: all three quantities; 1: peak force and time only */

typedef struct repro_ch3sa {
    double weight[RC3_NQ];           /* objective weights */
    double k_n_per_m, r;             /* ours, by SA */
    double f_fit, f_thesis;          /* objective on trial 1541 at ours and at the thesis's k, r */
    long evaluations, calls, temperatures;
    int converged;
    double wall_s;
    double refit[RC3_MAX_TRIALS][RC3_NQ];       /* the fit on every trial, double */
    double refit_fixed[RC3_MAX_TRIALS][RC3_NQ]; /* … fixed point */
} repro_ch3sa;

typedef struct repro_ch3fit {
    int done;
    double thesis_k, thesis_r;       /* section 3.7.1: N/m, N s/m^2 */
    repro_ch3sa fit[RC3_NFITS];
    int n_trials;
    int fit_trial;                   /* index of 1541, the trial fitted */
    char trial[RC3_MAX_TRIALS][16];
    double measured[RC3_MAX_TRIALS][RC3_NQ];    /* Tables 3.2, 3.4 */
    double thesis_fit[RC3_MAX_TRIALS][RC3_NQ];  /* our run of the thesis's k, r (double) */
    unsigned flags;                  /* FX_F_* of the refit runs */
} repro_ch3fit;

/* Weighted sum of the squared relative errors of the RC3_NQ quantities (the fits' objective). */
double repro_ch3fit_objective(const double sim[RC3_NQ], const double measured[RC3_NQ], const double weight[RC3_NQ]);

typedef struct repro_state {
    repro_opts o;
    repro_ch3fit ch3fit;
    repro_fit eval[REPRO_N_MODELS][REPRO_N_TRIALS];
    double eval_wall_s;
    repro_ch6 ch6;
    double ch6_wall_s;
    repro_sens_row sens[REPRO_MAX_SENS];
    int n_sens;
    double sens_wall_s;
    repro_finding findings[REPRO_N_FINDINGS];
    double bone_cm_per_nm;       /* the thesis's torque → deformation ratio (Tables 5.7/5.8) */
    double bone_ratio_spread_pct;
    int data_errors;
    void *issue12;               /* repro_readings.c: the readings table and the identification */
    double issue12_wall_s;
} repro_state;

int repro_ch3fit_run(repro_state *st);
int repro_ch5_run(repro_state *st);
int repro_ch6_run(repro_state *st);
int repro_sens_run(repro_state *st);
void repro_findings(repro_state *st);
/* Issue 12: the readings x outcomes table and the identification of the
 * lost touchdown quantities (landing identify's, at reproduce's budget). */
int repro_readings_run(repro_state *st);
void repro_write_readings(FILE *md, const repro_state *st);
void repro_readings_free(repro_state *st);

void repro_write_ch3fit(FILE *md, const repro_state *st);
/* One paragraph: does the SA refit recover the thesis's k, r? (report and summary) */
void repro_ch3fit_verdict(FILE *out, const repro_ch3fit *f);
void repro_write_ch5(FILE *md, const repro_state *st);
void repro_write_ch6(FILE *md, const repro_state *st);
void repro_write_sens(FILE *md, const repro_state *st);
int repro_write_findings_csv(const char *path, const repro_state *st);
void repro_write_findings_md(FILE *md, const repro_state *st);
/* Returns the number of plots written; names them in *list (md). */
int repro_write_plots(const repro_state *st, FILE *md);

/* helpers shared by the writers */
double repro_pct_diff(double ours, double thesis);   /* (ours − thesis)/|thesis| × 100, NaN if thesis is 0/NaN */
void repro_fmt(char *buf, size_t n, double v);      /* "%.4g" or "-" for NaN */
void repro_progress(const repro_state *st, const char *what, const repro_fit *f);
/* The fitted parameters at a bound ("none", or "knee.ext.end (upper 2)", ...). Not reentrant (a static buffer). */
const char *repro_at_bounds(const repro_fit *f);

#endif
