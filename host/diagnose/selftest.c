/*
 * selftest.c — the hidden-effect self-test (selftest.h): run the cases of
 * the rows (selftest_rows.c, selftest_case.c) in parallel, print the table,
 * the cases, the confusion matrix and the acceptance.
 */
#include "selftest_int.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hal/clock.h"

void diag_selftest_defaults(diag_selftest_options *o)
{
    memset(o, 0, sizeof *o);
    diag_options_defaults(&o->diag);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a;
    double y = *(const double *)b;
    return (x > y) - (x < y);
}

/* the counts the acceptance is judged on */
typedef struct st_tally {
    int single_total, single_ok, single_wrong, single_equiv;
    int none_total, none_alarm;
    int gap_n, gap_ok;
    int thesis_total, thesis_ok;
    int input_total, input_ok, input_any;      /* every input row */
    int input_key_total, input_key_ok;        /* touchdown velocity and plate gain (the criterion) */
    int errors;
    int sized, size_below, size_above;        /* independent forms: selftest_size.c */
    long sims;
    long saturated_runs;
    int saturated_cases;
    double case_seconds;
} st_tally;

static int is_key_input(const st_row *r)
{
    /* the touchdown velocity in any form (td_velocity:vertical, :scale, or
     * "td_velocity": a form that misstates more than one component) */
    return strncmp(r->expect, "td_velocity", 11) == 0 || strncmp(r->expect, "plate_gain", 10) == 0;
}

static int named_some_input(const st_case *c)
{
    int i;
    for (i = 0; i < c->n_named; ++i) {
        const effect_def *d;
        int v;
        if (effect_parse_id(c->named[i], &d, &v) && (d->kinds & EFFECT_INPUT)) {
            return 1;
        }
    }
    return 0;
}

static void tally_case(const st_row *r, const st_case *c, st_tally *t)
{
    t->sims += c->sims;
    t->saturated_runs += c->saturated_runs;
    t->saturated_cases += c->saturated_runs > 0;
    t->case_seconds += c->seconds;
    if (c->verdict == V_ERROR) {
        t->errors++;
        fprintf(stderr, "self-test %s case %d: %s\n", r->name, c->index, c->error);
    }
    if (c->verdict == V_CORRECT && c->n_named > 0 && c->gap_before > 0.0) {
        t->gap_n++;
        t->gap_ok += (100.0 * c->gap_after / c->gap_before) <= 50.0;
    }
    if (r->form != NULL) {
        t->sized++;
        t->size_below += c->size_clipped < 0;
        t->size_above += c->size_clipped > 0;
    }
    if (st_row_is_single(r)) {
        t->single_total++;
        t->single_ok += c->verdict == V_CORRECT;
        t->single_wrong += c->verdict == V_OTHER;
        t->single_equiv += c->equivalent;
    } else if (r->kind == ROW_NONE || r->kind == ROW_NONE_KIN) {
        t->none_total++;
        t->none_alarm += c->verdict == V_OTHER || c->verdict == V_UNDECIDED;
    } else if (r->kind == ROW_THESIS_ANKLE || r->kind == ROW_THESIS_HEEL) {
        t->thesis_total++;
        t->thesis_ok += c->verdict == V_CORRECT;
    } else if (st_row_is_input(r)) {
        t->input_total++;
        t->input_ok += c->verdict == V_CORRECT;
        t->input_any += named_some_input(c);
        if (is_key_input(r)) {
            t->input_key_total++;
            t->input_key_ok += c->verdict == V_CORRECT;
        }
    }
}

/* the CSV table: one line a row; one counted trial = one case */
static void print_table(FILE *out, const st_row *rows, int n_rows, const st_case *cases, int n_cases, st_tally *t)
{
    static double left[ST_MAX_CASES];
    int r;
    int i;
    fprintf(out, "hidden_effect,trials,named_correctly,named_other,nothing_named,median_gap_left_pct,undecided\n");
    for (r = 0; r < n_rows; ++r) {
        int cnt[V_COUNT] = { 0, 0, 0, 0, 0 };
        int n_left = 0;
        int n = 0;
        for (i = 0; i < n_cases; ++i) {
            const st_case *c = &cases[i];
            if (c->row != r) {
                continue;
            }
            n++;
            cnt[c->verdict]++;
            tally_case(&rows[r], c, t);
            if (c->verdict == V_CORRECT && c->n_named > 0 && c->gap_before > 0.0) {
                left[n_left++] = 100.0 * c->gap_after / c->gap_before;
            }
        }
        fprintf(out, "%s,%d,%d,%d,%d,", rows[r].name, n, cnt[V_CORRECT], cnt[V_OTHER],
                cnt[V_NOTHING] + (st_row_expects_nothing(&rows[r]) ? cnt[V_CORRECT] : 0));
        if (n_left > 0) {
            qsort(left, (size_t)n_left, sizeof left[0], cmp_double);
            fprintf(out, "%.1f", n_left % 2 ? left[n_left / 2] : 0.5 * (left[n_left / 2 - 1] + left[n_left / 2]));
        }
        fprintf(out, ",%d\n", cnt[V_UNDECIDED]);
    }
}

static void print_cases(FILE *out, const st_row *rows, const st_case *cases, int n_cases)
{
    int i;
    fprintf(out, "Cases (hidden -> named):\n\n| row | case | hidden parameters | named | undecided between | gap before -> "
                 "after (%%) | floor (%%) | verdict | s |\n|---|---:|---|---|---|---|---:|---|---:|\n");
    for (i = 0; i < n_cases; ++i) {
        const st_case *c = &cases[i];
        const st_row *rw = &rows[c->row];
        int np = rw->form != NULL ? rw->form->n_params : 0;
        int h;
        int k;
        fprintf(out, "| %s | %d | ", rw->name, c->index);
        for (k = 0; k < np; ++k) {
            fprintf(out, "%s%s = %.3g", k ? ", " : "", rw->form->param[k].name, c->p[0][k]);
        }
        for (h = 0; h < rw->n_hidden; ++h) {
            for (k = 0; k < rw->def[h]->n_params; ++k) {
                fprintf(out, "%s%.3g", (h || k) ? ", " : "", c->p[h][k]);
            }
        }
        if (rw->kind == ROW_THESIS_ANKLE) {
            fprintf(out, "T0 %.0f (base %.0f)", THESIS_T0_TRUE, THESIS_T0_BASE);
        }
        if (rw->form != NULL) {
            /* selftest_size.c: the gap / floor aimed at and reached */
            fprintf(out, " (gap/floor %.1f for %.1f%s)", c->size_ratio, c->size_target,
                    c->size_clipped < 0 ? ", below it at the strongest size scanned"
                                        : (c->size_clipped > 0 ? ", above it at the weakest" : ""));
        }
        fprintf(out, " | ");
        for (k = 0; k < c->n_named; ++k) {
            fprintf(out, "%s%s (%.3g)", k ? ", " : "", c->named[k], c->named_p0[k]);
        }
        fprintf(out, "%s | ", c->n_named ? "" : "nothing");
        for (k = 0; k < c->n_undecided; ++k) {
            fprintf(out, "%s%s", k ? " or " : "", c->undecided[k]);
        }
        fprintf(out, " | %.2f -> %.2f | %.2f | %s | %.1f |\n", c->gap_before, c->gap_after, c->floor,
                st_verdict_names[c->verdict], c->seconds);
    }
}

/* what a case's first verdict reads as: the first named, "undecided" or "nothing" */
static const char *first_label(const st_case *c)
{
    return c->n_named ? c->named[0] : (c->n_undecided ? "undecided" : "nothing");
}

static void print_confusion(FILE *out, const st_row *rows, int n_rows, const st_case *cases, int n_cases)
{
    static char cols[64][64];
    int n_cols = 0;
    int r;
    int i;
    int k;
    fprintf(out, "\nConfusion (first named effect per case; \"undecided\": rivals the trials cannot tell apart):\n\n");
    for (i = 0; i < n_cases; ++i) {
        const char *nm = first_label(&cases[i]);
        int found = 0;
        for (k = 0; k < n_cols; ++k) {
            found |= strcmp(cols[k], nm) == 0;
        }
        if (!found && n_cols < 64) {
            snprintf(cols[n_cols++], sizeof cols[0], "%s", nm);
        }
    }
    fprintf(out, "| hidden \\ named |");
    for (k = 0; k < n_cols; ++k) {
        fprintf(out, " %s |", cols[k]);
    }
    fprintf(out, "\n|---|");
    for (k = 0; k < n_cols; ++k) {
        fprintf(out, "---:|");
    }
    fprintf(out, "\n");
    for (r = 0; r < n_rows; ++r) {
        fprintf(out, "| %s |", rows[r].name);
        for (k = 0; k < n_cols; ++k) {
            int cnt = 0;
            for (i = 0; i < n_cases; ++i) {
                cnt += cases[i].row == r && strcmp(first_label(&cases[i]), cols[k]) == 0;
            }
            fprintf(out, cnt ? " %d |" : " |", cnt);
        }
        fprintf(out, "\n");
    }
}

static double pct(int a, int b)
{
    return b > 0 ? 100.0 * a / b : 0.0;
}

/* the criteria of the rows that ran (--only may leave some out) */
static int judge(const diag_selftest_options *o, const st_tally *t)
{
    int ran = t->single_total + t->none_total + t->thesis_total + t->input_total;
    if (t->errors != 0 || ran == 0 || t->gap_ok != t->gap_n) {
        return 0;
    }
    if (o->independent) {
        return t->single_ok * 10 >= t->single_total * 9 && t->single_wrong * 20 <= t->single_total &&
               t->none_alarm * 20 <= t->none_total && t->input_key_ok * 5 >= t->input_key_total * 4;
    }
    /* the regression check: the library's own forms named, where the trials
     * can tell them from a rival at all (a delay through the mat and a clock
     * offset predict the same plate forces: undecided is the right answer) */
    return (t->single_ok + t->single_equiv) * 10 >= t->single_total * 9 && t->none_alarm * 10 <= t->none_total &&
           t->thesis_ok == t->thesis_total;
}

static void print_acceptance(FILE *out, const diag_selftest_options *o, const st_tally *t, int pass)
{
    fprintf(out, "\nAcceptance (%s):\n", o->independent ? "the independent generator's forms" : "the library's own forms");
    fprintf(out, "- hidden single effects named correctly: %d of %d cases (%.0f %%%s)\n", t->single_ok,
            t->single_total, pct(t->single_ok, t->single_total), o->independent ? ", need >= 90 %" : "");
    fprintf(out, "- undecided between the hidden effect and a rival that predicts the same plate forces on every "
                 "trial tried (nothing in these trials can tell them apart): %d more; correct or so: %d of %d "
                 "(%.0f %%%s)\n",
            t->single_equiv, t->single_ok + t->single_equiv, t->single_total,
            pct(t->single_ok + t->single_equiv, t->single_total),
            o->independent ? "; not counted as correct" : ", need >= 90 %: the regression check");
    fprintf(out, "- hidden single effects named wrongly: %d of %d cases (%.0f %%%s)\n", t->single_wrong,
            t->single_total, pct(t->single_wrong, t->single_total), o->independent ? ", need <= 5 %" : "");
    fprintf(out, "- false alarms on effect-free cases (named or undecided): %d of %d (%.0f %%, need <= %d %%)\n",
            t->none_alarm, t->none_total, pct(t->none_alarm, t->none_total), o->independent ? 5 : 10);
    fprintf(out, "- correctly named cases whose gap left is <= 50 %% of the gap before: %d of %d\n", t->gap_ok, t->gap_n);
    fprintf(out, "- misstated inputs named as that input: %d of %d (%.0f %%); named as some input: %d\n", t->input_ok,
            t->input_total, pct(t->input_ok, t->input_total), t->input_any);
    fprintf(out, "- touchdown velocity and plate gain named as that input: %d of %d (%.0f %%%s)\n", t->input_key_ok,
            t->input_key_total, pct(t->input_key_ok, t->input_key_total), o->independent ? ", need >= 80 %" : "");
    if (!o->independent) {
        fprintf(out, "- the thesis's cases (ankle strength found and sized; heel pad negligible): %d of %d\n",
                t->thesis_ok, t->thesis_total);
    }
    if (o->independent) {
        fprintf(out, "- sizes: every form's size solved per case for a base gap of 2-8 x the case's floor "
                     "(selftest_size.c): %d cases; %d stayed below their target at the strongest size scanned, "
                     "%d were above it at the weakest (both counted like the others)\n",
                t->sized, t->size_below, t->size_above);
    }
    fprintf(out, "- errors: %d\n", t->errors);
    fprintf(out, "- %s\n", pass ? "PASS" : "FAIL");
}

static const char *work_dir(const diag_selftest_options *o, char *tmp, size_t n)
{
    if (o->keep_dir != NULL) {
        if (mkdir(o->keep_dir, 0777) != 0 && errno != EEXIST) {
            fprintf(stderr, "landing diagnose: %s: %s\n", o->keep_dir, strerror(errno));
            return NULL;
        }
        return o->keep_dir;
    }
    snprintf(tmp, n, "%s/landing-selftest-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (mkdtemp(tmp) == NULL) {
        fprintf(stderr, "landing diagnose: cannot make a temporary directory: %s\n", strerror(errno));
        return NULL;
    }
    return tmp;
}

/* the order the cases run in: every row's case 0, then every row's case 1, ...
 * (each case is seeded by its row and index, so the order changes no result) */
static void interleave(const st_case *cases, int n_cases, int *order)
{
    int n = 0;
    int round;
    int i;
    for (round = 0; n < n_cases && round < ST_MAX_CASES; ++round) {
        for (i = 0; i < n_cases; ++i) {
            if (cases[i].index == round) {
                order[n++] = i;
            }
        }
    }
}

int diag_selftest_run(const diag_selftest_options *o, FILE *out)
{
    static st_row rows[ST_MAX_ROWS];
    static int order[ST_MAX_CASES];
    st_case *cases = calloc(ST_MAX_CASES, sizeof *cases);
    st_tally t;
    st_job job;
    char tmp[512];
    const char *dir = cases != NULL ? work_dir(o, tmp, sizeof tmp) : NULL;
    int n_rows = st_build_rows(o, rows);
    int n_cases;
    double t0_s;
    double seconds;
    int pass;
    if (dir == NULL) {
        free(cases);
        return -1;
    }
    n_cases = st_build_cases(o, rows, n_rows, cases);
    job.o = o;
    job.dir = dir;
    job.rows = rows;
    job.cases = cases;
    job.order = order;
    job.n_cases = n_cases;
    job.done = 0;
    interleave(cases, n_cases, order);
    if (!o->csv) {
        fprintf(stderr, "diagnose --self-test%s: %d cases of %d trials each, %d rows, in %s\n",
                o->independent ? " --independent" : "", n_cases, ST_TRIALS, n_rows, dir);
    }
    t0_s = clock_mono_s();
    pthread_mutex_init(&job.done_lock, NULL);
    diag_parallel(st_run_case, &job, n_cases, o->threads);
    pthread_mutex_destroy(&job.done_lock);
    seconds = clock_mono_s() - t0_s;
    memset(&t, 0, sizeof t);
    print_table(out, rows, n_rows, cases, n_cases, &t);
    pass = judge(o, &t);
    if (!o->csv) {
        fprintf(out, "\n(each counted trial is one self-test case: %d synthetic recordings of different skills "
                     "with the same hidden effect — landings of different skills, or drops at different velocities — "
                     "diagnosed together)\n\n",
                ST_TRIALS);
        print_cases(out, rows, cases, n_cases);
        print_confusion(out, rows, n_rows, cases, n_cases);
        print_acceptance(out, o, &t, pass);
        if (o->follow_up) {
            st_print_follow_ups(out, rows, cases, n_cases);
        }
        fprintf(out, "\nRun time: %.1f s wall for %d cases (%ld model runs, %.1f s of case time: %.2f s a case).\n",
                seconds, n_cases, t.sims, t.case_seconds, n_cases ? t.case_seconds / n_cases : 0.0);
        fprintf(out, "Candidate runs refused because they saturated: %ld, in %d of %d cases.\n", t.saturated_runs,
                t.saturated_cases, n_cases);
    }
    if (o->keep_dir == NULL) {
        rmdir(dir);
    }
    free(cases);
    return pass ? 0 : 1;
}
