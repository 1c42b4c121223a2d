/*
 * selftest.h — the hidden-effect self-test of `landing diagnose`:
 * trials are synthesised with an effect hidden (random parameters in its
 * self-test range, sensor noise on, several seeds), written as recorded
 * trials, and diagnosed against a base model without it; the diagnosis
 * must name it. Rows:
 *   EFFECT        one effect hidden (every effect of the library; strength
 *                 at the ankle and the knee)
 *   none          nothing hidden: nothing may be named
 *   A+B           two effects hidden: both must be named
 *   thesis:ankle_strength_138_vs_255
 *                 the base has the one-leg T0 of Table 4.10 (138 N m), the
 *                 trials the force-plate value of section 5.2.2 (255 N m):
 *                 strength:ankle must be named and sized within 10 %
 *   thesis:heel_pad_negligible
 *                 the heel pad of eq. 4.3 at the thesis's values hidden:
 *                 it must be judged negligible (nothing named), as in
 *                 section 4.2.20
 *   INPUT         (own form) a misstated input hidden through the library's
 *                 input candidate: it must be named as that input
 * With `independent` the rows hide every effect of the library, and the
 * misstated inputs, in the forms of the independent generator (alt.h):
 *   EFFECT@FORM   e.g. plate_lowpass@butter4_causal, drop:mat_mass@foam_split
 *   none, none:kinematic_error, drop:none   as above
 * named_correctly counts the expected verdict (for none and the heel pad:
 * nothing named); named_other any other set of named effects;
 * nothing_named, trials where nothing was named; undecided, trials where
 * the diagnosis named nothing because rivals explained the trials equally
 * well ("A or B"). median_gap_left_pct: the final gap over the base's, for
 * the correctly named trials.
 */
#ifndef LM_DIAGNOSE_SELFTEST_H
#define LM_DIAGNOSE_SELFTEST_H

#include <stdio.h>

#include "diag.h"

typedef struct diag_selftest_options {
    int full;             /* the full matrix (more seeds, every pair) */
    int independent;      /* the rows of the independent generator (alt.h) */
    int csv;              /* CSV table only */
    int cases_per_row;    /* 0: 2 (reduced) / 10 (full) */
    int threads;          /* cases run in parallel (0: online processors) */
    const char *keep_dir; /* keep the synthesised trials and reports here (NULL: temporary, removed) */
    const char *only;     /* run only rows whose name contains this (NULL: all) */
    int progress;         /* 1: a line on stderr as each case ends (a long matrix stopped early
                             still leaves its finished cases) */
    int follow_up;        /* 1: an undecided case records the trial its diagnosis asked for and is
                             diagnosed again with it (reported apart; the matrix counts the three) */
    diag_options diag;    /* the diagnosis's options (threads forced to 1 per case) */
} diag_selftest_options;

void diag_selftest_defaults(diag_selftest_options *o);

/* Run the matrix, print the table (and, unless csv, the confusion matrix
 * and acceptance). Returns 0 when the acceptance criteria are met, 1 when
 * not, -1 on an error. */
int diag_selftest_run(const diag_selftest_options *o, FILE *out);

#endif
