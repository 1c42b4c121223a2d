/*
 * selftest_follow.c — does the trial the diagnosis asks for tell the
 * rivals apart? (`diagnose --self-test --follow-up`)
 *
 * An undecided diagnosis ("A or B, these trials cannot tell them apart")
 * names the trial that would: one of the diagnosed trials at another
 * touchdown velocity or on a softer mat, where the two fitted rivals
 * predict plate forces at least the noise floor apart (rivals.c,
 * tell_apart). That is a prediction of the library's fitted models. Here
 * it is tested against the case's generator: the trial is recorded by the
 * same generator with the same hidden effect (the independent one in the
 * independent matrix), read back through the HAL like the others, and the
 * four are diagnosed together, as a lab would after recording it. What
 * the four name is classified like the case and reported beside it; the
 * matrix's counts stay those of the three trials (the acceptance).
 */
#include "selftest_int.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "setup.h"

static void describe(char *buf, size_t n, const st_case *t)
{
    size_t used = 0;
    int k;
    buf[0] = '\0';
    if (t->n_named == 0) {
        used += (size_t)snprintf(buf, n, "%s", t->n_undecided ? "undecided: " : "nothing");
        for (k = 0; k < t->n_undecided && used < n; ++k) {
            used += (size_t)snprintf(buf + used, n - used, "%s%s", k ? " or " : "", t->undecided[k]);
        }
        return;
    }
    for (k = 0; k < t->n_named && used < n; ++k) {
        used += (size_t)snprintf(buf + used, n - used, "%s%s (%.3g)", k ? ", " : "", t->named[k], t->named_p0[k]);
    }
}

/* --keep: the four trials' report in the case's directory's follow-up/ */
static void keep_report(st_work *w, const diag_options *o)
{
    char sub[700];
    snprintf(sub, sizeof sub, "%.600s/follow-up", w->dir);
    if (mkdir(sub, 0777) != 0 && errno != EEXIST) {
        return;
    }
    st_keep_report(sub, w, ST_SLOTS, &w->res_follow, o);
}

void st_follow_up(const st_job *job, st_work *w, st_case *c, const diag_options *o)
{
    const st_row *r = &job->rows[c->row];
    const diag_probe p = w->res.probe;
    st_case t;
    char err[600];
    c->fu_probe = p;
    c->fu_predicted_pct = w->res.tell_apart_pct;
    if (st_write_trial_as(job, w, c, ST_TRIALS, p.trial, &p) != 0) {
        snprintf(c->fu_error, sizeof c->fu_error, "%.150s", c->error);
        c->error[0] = '\0'; /* the case's own verdict stands */
        return;
    }
    if (trial_read(w->logs[ST_TRIALS], &w->data[ST_TRIALS], err, sizeof err) != 0 ||
        diag_setup_trial(&w->trials[ST_TRIALS], &w->data[ST_TRIALS], &w->base, 0.0, err, sizeof err) != 0) {
        snprintf(c->fu_error, sizeof c->fu_error, "%.150s", err);
        return;
    }
    if (p.kind == DIAG_PROBE_SOFTER_MAT) {
        /* the lab knows which mat it used: the base model gets it too (a
         * velocity is stated by the trial's own kinematics) */
        diag_probe_apply(&w->trials[ST_TRIALS].base, &p);
    }
    if (diag_run(o, w->trials, ST_SLOTS, &w->res_follow) != 0) {
        snprintf(c->fu_error, sizeof c->fu_error, "diagnosis failed: %.120s", w->res_follow.base_error);
        return;
    }
    t = *c;
    t.n_named = 0;
    t.n_undecided = 0;
    t.equivalent = 0;
    st_collect(&w->res_follow, &t);
    st_classify(r, &t);
    c->sims += w->res_follow.sims; /* the case's cost includes its follow-up */
    c->followed = 1;
    c->fu_verdict = t.verdict;
    describe(c->fu_named, sizeof c->fu_named, &t);
    c->fu_gap_before = t.gap_before;
    c->fu_gap_after = t.gap_after;
    c->fu_floor = t.floor;
    if (job->o->keep_dir != NULL) {
        keep_report(w, o);
    }
}

static void probe_words(char *buf, size_t n, const st_case *c)
{
    const diag_probe *p = &c->fu_probe;
    if (p->kind == DIAG_PROBE_SOFTER_MAT) {
        snprintf(buf, n, "trial %d on a mat %.0f %% softer", p->trial + 1, 100.0 * (1.0 - p->value));
    } else {
        snprintf(buf, n, "trial %d at %.2f m/s (%s)", p->trial + 1, p->value,
                 p->kind == DIAG_PROBE_SLOWER ? "slower" : "faster");
    }
}

void st_print_follow_ups(FILE *out, const st_row *rows, const st_case *cases, int n_cases)
{
    int cnt[V_COUNT] = { 0, 0, 0, 0, 0 };
    int single_cnt[V_COUNT] = { 0, 0, 0, 0, 0 };
    int undecided = 0, asked = 0, failed = 0, single_ok = 0, single_total = 0;
    int i;
    for (i = 0; i < n_cases; ++i) {
        const st_case *c = &cases[i];
        int single = st_row_is_single(&rows[c->row]);
        single_total += single;
        single_ok += single && c->verdict == V_CORRECT;
        undecided += c->verdict == V_UNDECIDED;
        asked += c->fu_probe.kind != DIAG_PROBE_NONE;
        failed += c->fu_error[0] != '\0';
        if (c->followed) {
            cnt[c->fu_verdict]++;
            if (single) {
                single_cnt[c->fu_verdict]++;
            }
        }
    }
    fprintf(out, "\nFollow-ups (--follow-up): each undecided case whose rivals predict plate forces at least the "
                 "noise floor apart on some trial recorded that trial (same generator, same hidden effect) and was "
                 "diagnosed again with its three. The matrix above counts the three trials only.\n\n");
    fprintf(out, "| row | case | undecided between | trial asked for | predicted apart (%%) | named with it | "
                 "gap before -> after (%%) | floor (%%) | verdict |\n|---|---:|---|---|---:|---|---|---:|---|\n");
    for (i = 0; i < n_cases; ++i) {
        const st_case *c = &cases[i];
        char words[96];
        int k;
        if (c->verdict != V_UNDECIDED) {
            continue;
        }
        fprintf(out, "| %s | %d | ", rows[c->row].name, c->index);
        for (k = 0; k < c->n_undecided; ++k) {
            fprintf(out, "%s%s", k ? " or " : "", c->undecided[k]);
        }
        if (c->fu_probe.kind == DIAG_PROBE_NONE) {
            fprintf(out, " | none tells them apart | | | | | |\n");
            continue;
        }
        probe_words(words, sizeof words, c);
        if (!c->followed) {
            fprintf(out, " | %s | %.1f | not run: %s | | | |\n", words, c->fu_predicted_pct, c->fu_error);
            continue;
        }
        fprintf(out, " | %s | %.1f | %s | %.2f -> %.2f | %.2f | %s |\n", words, c->fu_predicted_pct, c->fu_named,
                c->fu_gap_before, c->fu_gap_after, c->fu_floor, st_verdict_names[c->fu_verdict]);
    }
    fprintf(out, "\nOf %d undecided cases, %d asked for a trial (%d could not be run). With it: %d correct, %d "
                 "other, %d nothing, %d still undecided. Single effects: named correctly %d of %d in three trials; "
                 "%d more with the trial asked for (%d of %d), %d named wrongly with it.\n",
            undecided, asked, failed, cnt[V_CORRECT], cnt[V_OTHER], cnt[V_NOTHING], cnt[V_UNDECIDED], single_ok,
            single_total, single_cnt[V_CORRECT], single_ok + single_cnt[V_CORRECT], single_total,
            single_cnt[V_OTHER]);
}
