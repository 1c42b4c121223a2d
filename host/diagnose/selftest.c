/*
 * selftest.c — the hidden-effect self-test (selftest.h). Every
 * case goes the whole way a user's data would: synth writes candump logs
 * and sidecars, trial_read decodes them through the HAL, the diagnosis
 * runs on them against the base spec.
 */
#include "selftest.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "setup.h"
#include "model_spec.h"
#include "synth.h"
#include "hal/clock.h"

enum { ROW_EFFECT = 0, ROW_NONE, ROW_NONE_KIN, ROW_PAIR, ROW_THESIS_ANKLE, ROW_THESIS_HEEL };
enum { V_CORRECT = 0, V_OTHER, V_NOTHING, V_ERROR };

#define ST_TRIALS 3
#define ST_MAX_ROWS 40
#define ST_MAX_CASES 600
#define THESIS_T0_BASE 138.0  /* Table 4.10 (one leg) */
#define THESIS_T0_TRUE 255.0  /* section 5.2.2 (force plate) */

static const char *const skills[4] = { "back-somersault", "front-somersault", "handspring", "tsukahara" };
/* drops: the single spring-damper of section 3.7.1 as the base, at the
 * vertical drop velocities of trials 1031, 1541, 2151 (Table 3.1) */
#define DROP_BASE "model.1"
static const double drop_v_mps[3] = { 4.30, 5.25, 6.50 };

typedef struct st_row {
    char name[96];
    int kind;
    int drop;             /* 1: drop tests on DROP_BASE instead of landings */
    int n_hidden;
    const effect_def *def[2];
    int variant[2];
    int n_cases;
} st_row;

typedef struct st_case {
    int row;
    int index;
    unsigned long long seed;
    double p[2][EFFECT_MAX_PARAMS];
    int verdict;
    int n_named;
    char named[4][64];
    double named_p0[4];
    double gap_before, gap_after, floor;
    double seconds;
    long sims;
    char error[256];
} st_case;

typedef struct st_job {
    const diag_selftest_options *o;
    const char *dir;
    st_row *rows;
    st_case *cases;
} st_job;

void diag_selftest_defaults(diag_selftest_options *o)
{
    memset(o, 0, sizeof *o);
    diag_options_defaults(&o->diag);
}

static int add_row(st_row *rows, int *n, int kind, const char *a, const char *b, int cases)
{
    st_row *r;
    if (*n >= ST_MAX_ROWS) {
        return 0;
    }
    r = &rows[*n];
    memset(r, 0, sizeof *r);
    r->kind = kind;
    r->n_cases = cases;
    if (a != NULL) {
        if (!effect_parse_id(a, &r->def[0], &r->variant[0])) {
            return 0;
        }
        r->n_hidden = 1;
    }
    if (b != NULL) {
        if (!effect_parse_id(b, &r->def[1], &r->variant[1])) {
            return 0;
        }
        r->n_hidden = 2;
    }
    switch (kind) {
    case ROW_NONE: snprintf(r->name, sizeof r->name, "none"); break;
    case ROW_NONE_KIN: snprintf(r->name, sizeof r->name, "none:kinematic_error"); break;
    case ROW_PAIR: snprintf(r->name, sizeof r->name, "%s+%s", a, b); break;
    case ROW_THESIS_ANKLE: snprintf(r->name, sizeof r->name, "thesis:ankle_strength_138_vs_255"); break;
    case ROW_THESIS_HEEL: snprintf(r->name, sizeof r->name, "thesis:heel_pad_negligible"); break;
    default: snprintf(r->name, sizeof r->name, "%s", a); break;
    }
    (*n)++;
    return 1;
}

static int build_rows(const diag_selftest_options *o, st_row *rows)
{
    static const char *const pairs[5][2] = { { "strength:ankle", "shock_delay" }, { "tendon", "horiz_nonlin" },
                                             { "mat_mass", "emd" },               { "bone", "strength:knee" },
                                             { "wobble", "plate_lowpass" } };
    int per = o->cases_per_row > 0 ? o->cases_per_row : (o->full ? 10 : 2);
    int n = 0;
    int e;
    int v;
    int i;
    for (e = 0; e < effect_count; ++e) {
        const effect_def *d = effect_table[e];
        int nv = d->n_variants > 0 ? d->n_variants : 1;
        if (!(d->kinds & EFFECT_LANDING)) {
            continue;
        }
        for (v = 0; v < nv; ++v) {
            char id[64];
            /* hip strength: below the noise floor over the 0.1 s window
             * (see diagnose --effect-sizes): a candidate, not a row */
            if (d->n_variants > 0 && strcmp(d->variant[v], "hip") == 0) {
                continue;
            }
            effect_id(id, sizeof id, d, v);
            add_row(rows, &n, ROW_EFFECT, id, NULL, per);
        }
    }
    add_row(rows, &n, ROW_NONE, NULL, NULL, 2 * per);
    /* nothing hidden, but the touchdown state each sidecar states carries
     * the kinematics' stated error: the realistic no-effect case */
    add_row(rows, &n, ROW_NONE_KIN, NULL, NULL, per);
    for (i = 0; i < (o->full ? 5 : 2); ++i) {
        add_row(rows, &n, ROW_PAIR, pairs[i][0], pairs[i][1], o->full ? (per + 1) / 2 : 1);
    }
    /* drop tests: the mat effects on the single-spring mat of model 1 */
    {
        model_spec ds;
        trial_model dm;
        effect_base eb;
        model_spec_default_drop(&ds, DROP_BASE);
        if (model_spec_build(&ds, &dm) == 0) {
            eb = trial_model_base(&dm);
            for (e = 0; e < effect_count; ++e) {
                const effect_def *d = effect_table[e];
                const char *why;
                if ((d->kinds & EFFECT_DROP) && effect_usable(d, 0, &eb, &why)) {
                    if (add_row(rows, &n, ROW_EFFECT, d->name, NULL, per)) {
                        rows[n - 1].drop = 1;
                        snprintf(rows[n - 1].name, sizeof rows[n - 1].name, "drop:%s", d->name);
                    }
                }
            }
            if (add_row(rows, &n, ROW_NONE, NULL, NULL, per)) {
                rows[n - 1].drop = 1;
                snprintf(rows[n - 1].name, sizeof rows[n - 1].name, "drop:none");
            }
        }
    }
    add_row(rows, &n, ROW_THESIS_ANKLE, NULL, NULL, o->full ? 3 : 1);
    add_row(rows, &n, ROW_THESIS_HEEL, "heel_pad", NULL, o->full ? 3 : 1);
    if (o->only != NULL) {
        int m = 0;
        for (i = 0; i < n; ++i) {
            if (strstr(rows[i].name, o->only) != NULL) {
                rows[m++] = rows[i];
            }
        }
        n = m;
    }
    return n;
}

/* the case's truth and base for one skill */
static int case_specs(const st_row *r, const st_case *c, const char *skill, int j, model_spec *truth,
                      model_spec *base)
{
    int h;
    if (r->drop) {
        model_spec_default_drop(truth, DROP_BASE);
        truth->v_down_mps = drop_v_mps[j % 3];
    } else {
        model_spec_default_landing(truth, skill, 3);
        truth->wobble = 0;
    }
    *base = *truth;
    for (h = 0; h < r->n_hidden; ++h) {
        effect_use *u = &truth->use[truth->n_uses++];
        memset(u, 0, sizeof *u);
        u->def = r->def[h];
        u->variant = r->variant[h];
        memcpy(u->p, c->p[h], sizeof u->p);
    }
    if (r->kind == ROW_THESIS_ANKLE) {
        /* the model's ankle is the one-leg measurement; the trials' the force plate's */
        base->n_overrides = 1;
        snprintf(base->ov_key[0], sizeof base->ov_key[0], "muscle.ankle_ext.t0_nm");
        base->ov_value[0] = THESIS_T0_BASE;
        snprintf(base->ov_source[0], sizeof base->ov_source[0], "Table 4.10 (one-leg isokinetic value)");
        truth->n_overrides = 1;
        snprintf(truth->ov_key[0], sizeof truth->ov_key[0], "muscle.ankle_ext.t0_nm");
        truth->ov_value[0] = THESIS_T0_TRUE;
        snprintf(truth->ov_source[0], sizeof truth->ov_source[0], "section 5.2.2 (force-plate value)");
    }
    return 0;
}

static int expected(const st_row *r, const st_case *c, const char *id)
{
    int h;
    char want[64];
    (void)c;
    for (h = 0; h < r->n_hidden; ++h) {
        effect_id(want, sizeof want, r->def[h], r->variant[h]);
        if (strcmp(want, id) == 0) {
            return 1;
        }
    }
    return 0;
}

static void classify(const st_row *r, st_case *c)
{
    int i;
    int all_expected = 1;
    if (c->error[0] != '\0') {
        c->verdict = V_ERROR;
        return;
    }
    if (c->n_named == 0) {
        c->verdict = (r->kind == ROW_NONE || r->kind == ROW_NONE_KIN || r->kind == ROW_THESIS_HEEL) ? V_CORRECT : V_NOTHING;
        return;
    }
    if (r->kind == ROW_NONE || r->kind == ROW_NONE_KIN || r->kind == ROW_THESIS_HEEL) {
        c->verdict = V_OTHER;
        return;
    }
    for (i = 0; i < c->n_named; ++i) {
        if (r->kind == ROW_THESIS_ANKLE) {
            all_expected &= strcmp(c->named[i], "strength:ankle") == 0;
        } else {
            all_expected &= expected(r, c, c->named[i]);
        }
    }
    if (r->kind == ROW_THESIS_ANKLE) {
        /* found AND sized: the factor that takes 138 to 255 N m, within 10 % */
        double want = THESIS_T0_TRUE / THESIS_T0_BASE;
        c->verdict = (all_expected && c->n_named == 1 && fabs(c->named_p0[0] / want - 1.0) <= 0.10) ? V_CORRECT : V_OTHER;
        return;
    }
    c->verdict = (all_expected && c->n_named == r->n_hidden) ? V_CORRECT : V_OTHER;
}

static void run_case(void *vjob, int index)
{
    st_job *job = vjob;
    st_case *c = &job->cases[index];
    const st_row *r = &job->rows[c->row];
    char dir[600];
    char logs[ST_TRIALS][700];
    memset(logs, 0, sizeof logs);
    trial_data *data = calloc(ST_TRIALS, sizeof *data);
    diag_trial *trials = calloc(ST_TRIALS, sizeof *trials);
    diag_result *res = calloc(1, sizeof *res);
    model_spec truth;
    model_spec base;
    diag_options o = job->o->diag;
    double t0_s;
    int j;
    int i;
    t0_s = clock_mono_s();
    if (data == NULL || trials == NULL || res == NULL) {
        snprintf(c->error, sizeof c->error, "out of memory");
        goto done;
    }
    snprintf(dir, sizeof dir, "%s/case-%03d-%s", job->dir, index, r->name);
    for (i = (int)strlen(job->dir) + 1; dir[i] != '\0'; ++i) {
        if (dir[i] == ':' || dir[i] == '+') {
            dir[i] = '_';
        }
    }
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        snprintf(c->error, sizeof c->error, "%.200s: %.40s", dir, strerror(errno));
        goto done;
    }
    for (j = 0; j < ST_TRIALS; ++j) {
        const char *skill = r->drop ? DROP_BASE : skills[(c->index + j) % 4];
        trial_model tm;
        synth_sensor sens;
        synth_meta meta;
        char err[512];
        case_specs(r, c, skill, j, &truth, &base);
        if (model_spec_build(&truth, &tm) != 0) {
            snprintf(c->error, sizeof c->error, "truth model for %s has errors", skill);
            goto done;
        }
        tm.use_double = 0; /* the trials come from the product's fixed-point build */
        synth_sensor_defaults(&sens);
        sens.add_kinematic_error = r->kind == ROW_NONE_KIN;
        memset(&meta, 0, sizeof meta);
        meta.seed = c->seed * 16ull + (unsigned long long)j;
        meta.base_name = skill;
        meta.base_note = "diagnose --self-test";
        if (r->drop) {
            snprintf(logs[j], sizeof logs[j], "%s/%d-drop-%.2f.log", dir, j + 1, drop_v_mps[j % 3]);
        } else {
            snprintf(logs[j], sizeof logs[j], "%s/%d-%s.log", dir, j + 1, skill);
        }
        if (synth_write(&tm, &sens, &meta, logs[j], err, sizeof err) != 0) {
            snprintf(c->error, sizeof c->error, "synth: %.240s", err);
            goto done;
        }
    }
    for (j = 0; j < ST_TRIALS; ++j) {
        char err[600];
        if (trial_read(logs[j], &data[j], err, sizeof err) != 0 ||
            diag_setup_trial(&trials[j], &data[j], &base, 0.0, err, sizeof err) != 0) {
            snprintf(c->error, sizeof c->error, "%.250s", err);
            goto done;
        }
    }
    o.threads = 1; /* cases run in parallel instead */
    o.progress = NULL;
    if (diag_run(&o, trials, ST_TRIALS, res) != 0) {
        snprintf(c->error, sizeof c->error, "diagnosis failed");
        goto done;
    }
    c->gap_before = res->gap_before;
    c->gap_after = res->gap_after;
    c->floor = res->floor;
    c->sims = res->sims;
    for (i = 0; i < res->n_final_uses && c->n_named < 4; ++i) {
        const effect_use *u = &res->final_uses[i];
        if (u->def->kinds & EFFECT_KNOB) {
            continue;
        }
        effect_id(c->named[c->n_named], sizeof c->named[0], u->def, u->variant);
        c->named_p0[c->n_named] = u->p[0];
        c->n_named++;
    }
    if (job->o->keep_dir != NULL) {
        char path[800];
        FILE *f;
        diag_report_files files;
        snprintf(path, sizeof path, "%s/report.md", dir);
        f = fopen(path, "w");
        if (f != NULL) {
            memset(&files, 0, sizeof files);
            files.dir = dir;
            diag_report(f, &o, trials, ST_TRIALS, res, &base, &files);
            fclose(f);
        }
    }
done:
    c->seconds = clock_mono_s() - t0_s;
    classify(r, c);
    if (job->o->keep_dir == NULL) {
        for (j = 0; j < ST_TRIALS; ++j) {
            char side[720];
            snprintf(side, sizeof side, "%.700s.ini", logs[j]);
            remove(logs[j]);
            remove(side);
        }
        rmdir(dir);
    }
    free(data);
    free(trials);
    free(res);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a;
    double y = *(const double *)b;
    return (x > y) - (x < y);
}

static int remove_tree_dir(const char *dir)
{
    return rmdir(dir);
}

int diag_selftest_run(const diag_selftest_options *o, FILE *out)
{
    static st_row rows[ST_MAX_ROWS];
    st_case *cases = calloc(ST_MAX_CASES, sizeof *cases);
    st_job job;
    char tmp[512];
    const char *dir;
    int n_rows = build_rows(o, rows);
    int n_cases = 0;
    int r;
    int i;
    int single_total = 0, single_ok = 0, none_total = 0, none_alarm = 0, gap_ok = 0, gap_n = 0;
    int thesis_total = 0, thesis_ok = 0;
    int errors = 0;
    double seconds = 0.0;
    long sims = 0;
    double t0_s;
    int pass;
    if (cases == NULL) {
        return -1;
    }
    if (o->keep_dir != NULL) {
        if (mkdir(o->keep_dir, 0777) != 0 && errno != EEXIST) {
            fprintf(stderr, "landing diagnose: %s: %s\n", o->keep_dir, strerror(errno));
            free(cases);
            return -1;
        }
        dir = o->keep_dir;
    } else {
        snprintf(tmp, sizeof tmp, "%s/landing-selftest-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
        if (mkdtemp(tmp) == NULL) {
            fprintf(stderr, "landing diagnose: cannot make a temporary directory: %s\n", strerror(errno));
            free(cases);
            return -1;
        }
        dir = tmp;
    }
    for (r = 0; r < n_rows; ++r) {
        for (i = 0; i < rows[r].n_cases && n_cases < ST_MAX_CASES; ++i) {
            st_case *c = &cases[n_cases++];
            int h;
            c->row = r;
            c->index = i;
            c->seed = 1000ull * (unsigned long long)(r + 1) + (unsigned long long)i + 1ull;
            for (h = 0; h < rows[r].n_hidden; ++h) {
                if (rows[r].kind == ROW_THESIS_HEEL) {
                    c->p[h][0] = 1.0; /* eq. 4.3 as printed (section 4.2.19) */
                } else {
                    effect_draw_hidden(rows[r].def[h], c->seed * 7ull + (unsigned long long)h, c->p[h]);
                }
            }
        }
    }
    job.o = o;
    job.dir = dir;
    job.rows = rows;
    job.cases = cases;
    if (!o->csv) {
        fprintf(stderr, "diagnose --self-test: %d cases of %d trials each, %d rows, in %s\n", n_cases, ST_TRIALS,
                n_rows, dir);
    }
    t0_s = clock_mono_s();
    diag_parallel(run_case, &job, n_cases, o->threads);
    seconds = clock_mono_s() - t0_s;
    fprintf(out, "hidden_effect,trials,named_correctly,named_other,nothing_named,median_gap_left_pct\n");
    for (r = 0; r < n_rows; ++r) {
        int cnt[4] = { 0, 0, 0, 0 };
        double left[ST_MAX_CASES];
        int n_left = 0;
        int n = 0;
        for (i = 0; i < n_cases; ++i) {
            const st_case *c = &cases[i];
            if (c->row != r) {
                continue;
            }
            n++;
            cnt[c->verdict]++;
            sims += c->sims;
            if (c->verdict == V_ERROR) {
                errors++;
                fprintf(stderr, "self-test %s case %d: %s\n", rows[r].name, c->index, c->error);
            }
            if (c->verdict == V_CORRECT && c->n_named > 0 && c->gap_before > 0.0) {
                left[n_left++] = 100.0 * c->gap_after / c->gap_before;
                gap_n++;
                gap_ok += (100.0 * c->gap_after / c->gap_before) <= 50.0;
            }
            if (rows[r].kind == ROW_EFFECT) {
                single_total++;
                single_ok += c->verdict == V_CORRECT;
            } else if (rows[r].kind == ROW_NONE || rows[r].kind == ROW_NONE_KIN) {
                none_total++;
                none_alarm += c->verdict == V_OTHER;
            } else if (rows[r].kind == ROW_THESIS_ANKLE || rows[r].kind == ROW_THESIS_HEEL) {
                thesis_total++;
                thesis_ok += c->verdict == V_CORRECT;
            }
        }
        /* one "trial" of the table = one case: a diagnosis of ST_TRIALS
         * recordings (different skills) with the same hidden effect(s) */
        fprintf(out, "%s,%d,%d,%d,%d,", rows[r].name, n, cnt[V_CORRECT], cnt[V_OTHER],
                cnt[V_NOTHING] +
                    ((rows[r].kind == ROW_NONE || rows[r].kind == ROW_NONE_KIN || rows[r].kind == ROW_THESIS_HEEL)
                         ? cnt[V_CORRECT]
                         : 0));
        if (n_left > 0) {
            qsort(left, (size_t)n_left, sizeof left[0], cmp_double);
            fprintf(out, "%.1f\n", n_left % 2 ? left[n_left / 2] : 0.5 * (left[n_left / 2 - 1] + left[n_left / 2]));
        } else {
            fprintf(out, "\n");
        }
    }
    /* the criteria of the rows that ran (--only may leave some out) */
    pass = errors == 0 && (single_total + none_total + thesis_total) > 0 &&
           single_ok * 10 >= single_total * 9 && none_alarm * 10 <= none_total && gap_ok == gap_n &&
           thesis_ok == thesis_total;
    if (!o->csv) {
        fprintf(out, "\n(each counted trial is one self-test case: %d synthetic recordings of different skills "
                     "with the same hidden effect — landings of different skills, or drops at different velocities — diagnosed together)\n\n",
                ST_TRIALS);
        fprintf(out, "Cases (hidden -> named):\n\n| row | case | hidden parameters | named | gap before -> after "
                     "(%%) | floor (%%) | verdict | s |\n|---|---:|---|---|---|---:|---|---:|\n");
        for (i = 0; i < n_cases; ++i) {
            const st_case *c = &cases[i];
            const st_row *rw = &rows[c->row];
            static const char *const vname[4] = { "correct", "other", "nothing", "error" };
            int h;
            int k;
            fprintf(out, "| %s | %d | ", rw->name, c->index);
            for (h = 0; h < rw->n_hidden; ++h) {
                for (k = 0; k < rw->def[h]->n_params; ++k) {
                    fprintf(out, "%s%.3g", (h || k) ? ", " : "", c->p[h][k]);
                }
            }
            if (rw->kind == ROW_THESIS_ANKLE) {
                fprintf(out, "T0 %.0f (base %.0f)", THESIS_T0_TRUE, THESIS_T0_BASE);
            }
            fprintf(out, " | ");
            for (k = 0; k < c->n_named; ++k) {
                fprintf(out, "%s%s (%.3g)", k ? ", " : "", c->named[k], c->named_p0[k]);
            }
            fprintf(out, "%s | %.2f -> %.2f | %.2f | %s | %.1f |\n", c->n_named ? "" : "nothing", c->gap_before,
                    c->gap_after, c->floor, vname[c->verdict], c->seconds);
        }
        fprintf(out, "\nConfusion (first named effect per case):\n\n");
        {
            /* columns: every name that occurs, and "nothing" */
            char cols[48][64];
            int n_cols = 0;
            for (i = 0; i < n_cases; ++i) {
                const char *nm = cases[i].n_named ? cases[i].named[0] : "nothing";
                int k;
                int found = 0;
                for (k = 0; k < n_cols; ++k) {
                    found |= strcmp(cols[k], nm) == 0;
                }
                if (!found && n_cols < 48) {
                    snprintf(cols[n_cols++], sizeof cols[0], "%s", nm);
                }
            }
            fprintf(out, "| hidden \\ named |");
            for (i = 0; i < n_cols; ++i) {
                fprintf(out, " %s |", cols[i]);
            }
            fprintf(out, "\n|---|");
            for (i = 0; i < n_cols; ++i) {
                fprintf(out, "---:|");
            }
            fprintf(out, "\n");
            for (r = 0; r < n_rows; ++r) {
                int k;
                fprintf(out, "| %s |", rows[r].name);
                for (k = 0; k < n_cols; ++k) {
                    int cnt = 0;
                    for (i = 0; i < n_cases; ++i) {
                        const char *nm = cases[i].n_named ? cases[i].named[0] : "nothing";
                        cnt += cases[i].row == r && strcmp(nm, cols[k]) == 0;
                    }
                    if (cnt) {
                        fprintf(out, " %d |", cnt);
                    } else {
                        fprintf(out, " |");
                    }
                }
                fprintf(out, "\n");
            }
        }
        fprintf(out, "\nAcceptance:\n");
        fprintf(out, "- hidden single effects named correctly: %d of %d cases (%.0f %%, need >= 90 %%)\n", single_ok,
                single_total, single_total ? 100.0 * single_ok / single_total : 0.0);
        fprintf(out, "- false alarms on no-effect cases: %d of %d (%.0f %%, need <= 10 %%)\n", none_alarm, none_total,
                none_total ? 100.0 * none_alarm / none_total : 0.0);
        fprintf(out, "- correctly named cases whose gap left is <= 50 %% of the gap before: %d of %d\n", gap_ok, gap_n);
        fprintf(out, "- the thesis's cases (ankle strength found and sized; heel pad negligible): %d of %d\n",
                thesis_ok, thesis_total);
        fprintf(out, "- errors: %d\n", errors);
        fprintf(out, "- %s\n", pass ? "PASS" : "FAIL");
        fprintf(out, "\nRun time: %.1f s wall for %d cases (%ld model runs).\n", seconds, n_cases, sims);
    }
    if (o->keep_dir == NULL) {
        remove_tree_dir(dir);
    }
    free(cases);
    return pass ? 0 : 1;
}
