/*
 * selftest_int.h — what the self-test's files share (selftest.h is the
 * interface): its rows (selftest_rows.c), one case (selftest_case.c), the
 * tables and the acceptance (selftest.c).
 */
#ifndef LM_DIAGNOSE_SELFTEST_INT_H
#define LM_DIAGNOSE_SELFTEST_INT_H

#include <pthread.h>

#include "alt.h"
#include "model_spec.h"
#include "selftest.h"

enum {
    ROW_EFFECT = 0,   /* the library's form */
    ROW_NONE,
    ROW_NONE_KIN,
    ROW_PAIR,
    ROW_THESIS_ANKLE,
    ROW_THESIS_HEEL,
    ROW_INPUT,        /* the library's input candidate hidden (own form) */
    ROW_ALT,          /* an effect in a form of the independent generator */
    ROW_ALT_INPUT     /* a misstated input in a form of the independent generator */
};
enum { V_CORRECT = 0, V_OTHER, V_NOTHING, V_UNDECIDED, V_ERROR, V_COUNT };

#define ST_TRIALS 3
#define ST_SLOTS (ST_TRIALS + 1) /* the case's trials, and the one a follow-up records (selftest_follow.c) */
#define ST_MAX_ROWS 96
#define ST_MAX_CASES 1200
#define ST_MAX_NAMED 4
#define THESIS_T0_BASE 138.0 /* Table 4.10 (one leg) */
#define THESIS_T0_TRUE 255.0 /* section 5.2.2 (force plate) */
/* drops: the single spring-damper of section 3.7.1 as the base */
#define ST_DROP_BASE "model.1"

typedef struct st_row {
    char name[96];
    int kind;
    int drop;             /* 1: drop tests on ST_DROP_BASE instead of landings */
    int n_hidden;
    const effect_def *def[2];
    int variant[2];
    const alt_form *form; /* ROW_ALT, ROW_ALT_INPUT */
    char expect[64];      /* the id that must be named (ROW_ALT*: the form's hides) */
    int n_cases;
    int seed_index;       /* the row's place in the whole matrix: its cases' seeds, so that
                             --only reruns exactly the cases the whole matrix ran */
} st_row;

typedef struct st_case {
    int row;
    int index;
    unsigned long long seed;
    double p[2][EFFECT_MAX_PARAMS];
    int verdict;
    int n_named;
    char named[ST_MAX_NAMED][64];
    double named_p0[ST_MAX_NAMED];
    int n_undecided;      /* rivals left undecided (the diagnosis's "A or B") */
    char undecided[ST_MAX_NAMED][64];
    int equivalent;       /* undecided, the hidden effect among them, and no trial tried tells them apart:
                             they predict the same plate forces (a delay in the mat, a clock offset) */
    double tell_apart_pct;
    double gap_before, gap_after, floor;
    /* the independent matrix's size (selftest_size.c): the base gap / floor
     * aimed at, the one reached, and -1 / +1 when even the strongest
     * scanned size stays below it / the weakest is above it (0: solved) */
    double size_target, size_ratio;
    int size_clipped;
    double seconds;
    long sims;
    long saturated_runs; /* candidate runs refused as saturated (diag_result) */
    /* --follow-up (selftest_follow.c): an undecided case's diagnosis named a
     * trial that would tell its rivals apart (fu_probe); that trial,
     * recorded by the same generator with the same hidden effect, and the
     * case's three diagnosed together: what they then named. The case's
     * verdict above stays the three trials'. */
    int followed;             /* 1: it asked for a trial and the follow-up ran */
    diag_probe fu_probe;
    double fu_predicted_pct;  /* how far apart its rivals predicted that trial's plate forces (%) */
    int fu_verdict;           /* V_*, classified as the case itself */
    char fu_named[200];       /* what the four named, or the undecided list, or "nothing" */
    double fu_gap_before, fu_gap_after, fu_floor;
    char fu_error[160];       /* why the follow-up did not run ("" if it did, or was not asked for) */
    char error[256];
} st_case;

typedef struct st_job {
    const diag_selftest_options *o;
    const char *dir;
    const st_row *rows;
    st_case *cases;
    const int *order;     /* task k runs case order[k]: every row's first case, then every
                             row's second, ... (a matrix stopped early covers every row) */
    int n_cases;
    int done;             /* cases finished (under done_lock) */
    pthread_mutex_t done_lock;
} st_job;

/* selftest_rows.c: the rows of the matrix; returns their number */
int st_build_rows(const diag_selftest_options *o, st_row *rows);
/* the cases of the rows, with their seeds and hidden parameters */
int st_build_cases(const diag_selftest_options *o, const st_row *rows, int n_rows, st_case *cases);
/* a row without anything hidden, or the heel pad the thesis found negligible */
int st_row_expects_nothing(const st_row *r);
/* a row that hides a single effect (own form or independent, not an input) */
int st_row_is_single(const st_row *r);
int st_row_is_input(const st_row *r);
/* selftest_case.c: the case's verdict (V_*) from what it named and left
 * undecided: correct, other (a wrong effect, or only one of a pair),
 * nothing, undecided */
void st_classify(const st_row *r, st_case *c);
/* a verdict's word (V_*) */
extern const char *const st_verdict_names[V_COUNT];

/* everything one case holds */
typedef struct st_work {
    char dir[600];
    char logs[ST_SLOTS][700];
    trial_data data[ST_SLOTS];
    diag_trial trials[ST_SLOTS];
    diag_result res;
    diag_result res_follow;   /* the follow-up's diagnosis (selftest_follow.c) */
    alt_trial alt;
    model_spec truth, base;
} st_work;

/* selftest_case.c: diag_parallel task: synthesise, read back, diagnose, classify */
void st_run_case(void *vjob, int index);
/* trial j's log and sidecar with the case's hidden parameters (c->p) */
int st_write_trial(const st_job *job, st_work *w, st_case *c, int j);
/* the same into log slot `slot` with trial j's conditions moved to the
 * probe's (NULL: none; a probe trial's log is named "...-probe.log") */
int st_write_trial_as(const st_job *job, st_work *w, st_case *c, int slot, int j, const diag_probe *probe);
/* --keep: a diagnosis of w's first n_trials trials reported into dir
 * (report.md, its figures, the extended spec) */
void st_keep_report(const char *dir, st_work *w, int n_trials, const diag_result *res, const diag_options *o);
/* what a diagnosis named (effects and inputs, not knobs) and left undecided, into c */
void st_collect(const diag_result *res, st_case *c);

/* selftest_follow.c: the follow-up of an undecided case whose diagnosis
 * (w->res) named a trial that tells its rivals apart */
void st_follow_up(const st_job *job, st_work *w, st_case *c, const diag_options *o);
/* the follow-ups' table and their tally (nothing when none ran) */
void st_print_follow_ups(FILE *out, const st_row *rows, const st_case *cases, int n_cases);
/* the case's logs read back and set up against its base */
int st_read_trials(st_work *w, st_case *c);

/* selftest_size.c: an independent form's size for the case: c->p moved
 * along the form's range until the base model's gap to the case's own
 * trials is the drawn multiple of their floor (the gap and floor the
 * diagnosis computes) */
void st_size_case(const st_job *job, st_work *w, st_case *c);

#endif
