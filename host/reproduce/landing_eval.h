/*
 * landing_eval.h — one simulated landing scored every way the thesis
 * scores it: the evaluation score of Chapter 5 (here the peak-and-timing
 * score, because the measured time histories are lost with the figures),
 * and S1 / S2 with pen1–pen8 of Chapter 6.
 *
 * Evaluation score (lower is better, percent):
 *   score_peak_timing() of score.h against the trial's [measured] values
 *   (Table 4.21 peaks and times, Table 5.4 deformations, Appendix K end
 *   velocities)
 * + the §5.3.3 penalties (vertical mat deformation beyond the mat's depth,
 *   horizontal beyond 0.12 m; a force beyond 115 % of the measured peak
 *   stops the thesis's simulation with "a high score": here
 *   SCORE_EVAL_ABORT_SCORE plus the excess in percent, so that the simplex
 *   still sees which way is downhill)
 * + an anatomical term we add: LE_ANGLE_PEN_PER_DEG points per degree that
 *   the ankle, knee or hip goes below the §6.1 limits (60°, 80°, 80°). The
 *   thesis's eq. 5.1 matched the measured joint-angle histories, which kept
 *   its fits anatomical; those histories are lost, and without some angle
 *   term a fit can match the peaks with a collapsing body.
 */
#ifndef LM_REPRODUCE_LANDING_EVAL_H
#define LM_REPRODUCE_LANDING_EVAL_H

#include "host/model/gm_load.h"
#include "host/model/gm_spec.h"
#include "host/model/gm_summary.h"
#include "score.h"

#define LE_ANGLE_PEN_PER_DEG 0.5
#define LE_INITIAL_WINDOW_S 0.010 /* "initial" foot–mat force: its peak over the first 10 ms */

typedef struct landing_eval {
    gm_summary sum;
    gm_run_info info;
    double initial_foot_mat_n;   /* peak foot–mat force over the first LE_INITIAL_WINDOW_S */
    score_landing sl;            /* what pen1–pen8 look at */
    double pen[8];               /* pen1..pen8 */
    double s1_n, s2_nm;          /* with the strategy penalties pen1–pen6 */
    double s1_mat_n;             /* S1 with pen1–pen8 (mat optimisation) */
    score_pt pt;                 /* the peak-and-timing items */
    double eval_pen;             /* §5.3.3 penalties */
    double angle_pen;            /* the anatomical term */
    int aborted;                 /* a force went beyond 115 % of the measured peak */
    double eval_score;           /* pt.score + eval_pen + angle_pen (or the abort score) */
} landing_eval;

/* A buffer for the time history (may be NULL in landing_run). */
typedef struct landing_trace {
    gm_sample *s;
    int n;
    int cap;
} landing_trace;

/* Run spec (touchdown computed) for spec->td.duration_s in fixed point
 * (use_double 0, the product) or double, and score it against refs.
 * Returns the number of steps. Thread-safe. */
long landing_run(const gm_spec *spec, int use_double, const gm_trial_refs *refs, landing_eval *out,
                 landing_trace *trace);

/* The measured summary of a trial as score.h wants it. */
void landing_measured_summary(const gm_trial_refs *refs, score_summary *m);

#endif
