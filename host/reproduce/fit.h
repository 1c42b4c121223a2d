/*
 * fit.h — one optimisation of `reproduce`: a landing, a parameter
 * space (fit_space.h), a score (landing_eval.h), Nelder–Mead from the
 * thesis's starting point (§5.3.4: the thesis used the simplex for the
 * activation timings; so do we, for the mat too, as §6.2 did), and what it
 * found: the best point, its landing scored in fixed point (the product)
 * and in double (the quantisation check), and its time history.
 */
#ifndef LM_REPRODUCE_FIT_H
#define LM_REPRODUCE_FIT_H

#include "fit_space.h"
#include "host/model/gm_load.h"
#include "landing_eval.h"
#include "host/opt/opt.h"

typedef enum repro_score {
    REPRO_SCORE_EVAL = 0, /* Chapter 5 evaluation score (percent) */
    REPRO_SCORE_S1,       /* §6.1 score one: peak VGRF + peak HGRF + pen1–6 (N) */
    REPRO_SCORE_S2,       /* §6.1 score two: peak shank + thigh bone torque + pen1–6 (N m) */
    REPRO_SCORE_S1_MAT    /* §6.2: score one with pen1–pen8 (N) */
} repro_score;

#define REPRO_TRACE_CAP 2048
#define REPRO_NM_ROUNDS 3 /* simplex restarts from the best point (fit.c) */

typedef struct repro_fit {
    /* inputs */
    char label[64];
    int model;                 /* 1..3 */
    const char *trial;         /* trial name */
    repro_score score;
    long max_evals;
    gm_spec base;              /* touchdown computed */
    gm_trial_refs refs;
    fit_space space;
    /* outputs */
    double x[FIT_MAX_PARAMS];
    gm_spec best_spec;
    landing_eval start;        /* the starting point, fixed point */
    landing_eval best;         /* the optimum, fixed point */
    landing_eval best_double;  /* the optimum, double: quantisation check */
    landing_eval start_double;
    landing_trace start_trace; /* time histories (fixed point) */
    landing_trace best_trace;
    opt_result res;
    double wall_s;
    int rounds;                /* simplex runs made */
    int status;                /* 0 ok, else the optimiser's error */
} repro_fit;

/* The value the optimiser minimises for this landing. */
double repro_score_of(repro_score s, const landing_eval *le);
const char *repro_score_name(repro_score s);

/* Load trial × model into f->base / f->refs (touchdown computed) and
 * clear the outputs. Returns the number of data errors. */
int repro_fit_load(repro_fit *f, const char *data_root, const char *trial, int model);

/* Run the optimisation (single-threaded: `reproduce` runs several at
 * once), then score the best point in both number types and keep the
 * time histories. Allocates the trace buffers (repro_fit_free). */
int repro_fit_run(repro_fit *f);
void repro_fit_free(repro_fit *f);

#endif
