/*
 * selftest_case.c — one case of the hidden-effect matrix (selftest_int.h)
 * goes the whole way a user's data would: synth writes candump logs and
 * sidecars (through the effect library, or the independent generator),
 * trial_read decodes them through the HAL, the diagnosis runs on them
 * against the base spec, and the verdict is classified.
 */
#include "selftest_int.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "model_spec.h"
#include "setup.h"
#include "synth.h"
#include "hal/clock.h"

static const char *const skills[4] = { "back-somersault", "front-somersault", "handspring", "tsukahara" };
/* drops at the vertical drop velocities of trials 1031, 1541, 2151 (Table 3.1) */
static const double drop_v_mps[3] = { 4.30, 5.25, 6.50 };

/* the case's truth and base for trial j */
static void case_specs(const st_row *r, const st_case *c, int j, model_spec *truth, model_spec *base)
{
    int h;
    if (r->drop) {
        model_spec_default_drop(truth, ST_DROP_BASE);
        truth->v_down_mps = drop_v_mps[j % 3];
    } else {
        model_spec_default_landing(truth, skills[(c->index + j) % 4], 3);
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
}

static int make_dir(const st_job *job, int index, st_work *w, st_case *c)
{
    const st_row *r = &job->rows[c->row];
    int i;
    snprintf(w->dir, sizeof w->dir, "%s/case-%03d-%s", job->dir, index, r->name);
    for (i = (int)strlen(job->dir) + 1; w->dir[i] != '\0'; ++i) {
        if (w->dir[i] == ':' || w->dir[i] == '+' || w->dir[i] == '@') {
            w->dir[i] = '_';
        }
    }
    if (mkdir(w->dir, 0777) != 0 && errno != EEXIST) {
        snprintf(c->error, sizeof c->error, "%.200s: %.40s", w->dir, strerror(errno));
        return -1;
    }
    return 0;
}

/* trial j's log: the library's form (the truth's effect uses) or a form
 * of the independent generator (the truth without uses, altered) */
int st_write_trial(const st_job *job, st_work *w, st_case *c, int j)
{
    return st_write_trial_as(job, w, c, j, j, NULL);
}

int st_write_trial_as(const st_job *job, st_work *w, st_case *c, int slot, int j, const diag_probe *probe)
{
    const st_row *r = &job->rows[c->row];
    const char *base_name = r->drop ? ST_DROP_BASE : skills[(c->index + j) % 4];
    trial_model tm;
    synth_sensor sens;
    synth_meta meta;
    char err[512];
    int rc;
    case_specs(r, c, j, &w->truth, &w->base);
    if (model_spec_build(&w->truth, &tm) != 0) {
        snprintf(c->error, sizeof c->error, "truth model for %s has errors", base_name);
        return -1;
    }
    tm.use_double = 0; /* the trials come from the product's fixed-point build */
    if (probe != NULL) {
        diag_probe_apply(&tm, probe);
    }
    synth_sensor_defaults(&sens);
    sens.add_kinematic_error = r->kind == ROW_NONE_KIN;
    memset(&meta, 0, sizeof meta);
    meta.seed = c->seed * 16ull + (unsigned long long)slot;
    meta.base_name = base_name;
    meta.base_note = "diagnose --self-test";
    {
        char dir[sizeof w->dir];
        snprintf(dir, sizeof dir, "%s", w->dir); /* not an overlapping source */
        const char *tail = probe != NULL ? "-probe" : "";
        if (r->drop) {
            snprintf(w->logs[slot], sizeof w->logs[slot], "%s/%d-drop-%.2f%s.log", dir, slot + 1,
                     probe != NULL ? tm.drop.v_down_mps : drop_v_mps[j % 3], tail);
        } else {
            snprintf(w->logs[slot], sizeof w->logs[slot], "%s/%d-%s%s.log", dir, slot + 1, base_name, tail);
        }
    }
    if (r->form != NULL) {
        alt_where where = { slot, c->seed };
        if (alt_prepare(&w->alt, r->form, c->p[0], &tm, &where, err, sizeof err) != 0) {
            snprintf(c->error, sizeof c->error, "%.250s", err);
            return -1;
        }
        rc = synth_write_alt(&w->alt.truth, &sens, &meta, &w->alt.alter, w->logs[slot], err, sizeof err);
    } else {
        rc = synth_write(&tm, &sens, &meta, w->logs[slot], err, sizeof err);
    }
    if (rc != 0) {
        snprintf(c->error, sizeof c->error, "synth: %.240s", err);
        return -1;
    }
    return 0;
}

int st_read_trials(st_work *w, st_case *c)
{
    int j;
    for (j = 0; j < ST_TRIALS; ++j) {
        char err[600];
        if (trial_read(w->logs[j], &w->data[j], err, sizeof err) != 0 ||
            diag_setup_trial(&w->trials[j], &w->data[j], &w->base, 0.0, err, sizeof err) != 0) {
            snprintf(c->error, sizeof c->error, "%.250s", err);
            return -1;
        }
    }
    return 0;
}

void st_collect(const diag_result *res, st_case *c)
{
    int i;
    c->gap_before = res->gap_before;
    c->gap_after = res->gap_after;
    c->floor = res->floor;
    c->sims = res->sims;
    c->saturated_runs = res->saturated_runs;
    for (i = 0; i < res->n_final_uses && c->n_named < ST_MAX_NAMED; ++i) {
        const effect_use *u = &res->final_uses[i];
        if (u->def->kinds & EFFECT_KNOB) {
            continue;
        }
        effect_id(c->named[c->n_named], sizeof c->named[0], u->def, u->variant);
        c->named_p0[c->n_named] = u->p[0];
        c->n_named++;
    }
    for (i = 0; i < res->n_undecided && c->n_undecided < ST_MAX_NAMED; ++i) {
        snprintf(c->undecided[c->n_undecided++], sizeof c->undecided[0], "%s", res->undecided[i]);
    }
    c->tell_apart_pct = res->tell_apart_pct;
}

/* indistinguishable: the rivals predict the same plate forces on every
 * trial tried (within a tenth of the floor) and the truth is among them */
#define EQUIVALENT_SHARE_OF_FLOOR 0.1

void st_keep_report(const char *dir, st_work *w, int n_trials, const diag_result *res, const diag_options *o)
{
    char path[800];
    FILE *f;
    diag_report_files files;
    snprintf(path, sizeof path, "%.700s/report.md", dir);
    f = fopen(path, "w");
    if (f == NULL) {
        return;
    }
    memset(&files, 0, sizeof files);
    files.dir = dir;
    diag_report(f, o, w->trials, n_trials, res, &w->base, &files);
    fclose(f);
}

static void remove_case(const st_work *w)
{
    int j;
    for (j = 0; j < ST_SLOTS; ++j) {
        char side[720];
        if (w->logs[j][0] == '\0') {
            continue;
        }
        snprintf(side, sizeof side, "%.700s.ini", w->logs[j]);
        remove(w->logs[j]);
        remove(side);
    }
    rmdir(w->dir);
}

static int is_expected(const st_row *r, const char *id)
{
    int h;
    char want[64];
    if (r->form != NULL || r->kind == ROW_INPUT) {
        /* a form hides "plate_lowpass": any of its variants names it; it
         * hides "strength:ankle": that variant only */
        size_t len = strlen(r->expect);
        return strcmp(r->expect, id) == 0 ||
               (strchr(r->expect, ':') == NULL && strncmp(r->expect, id, len) == 0 && id[len] == ':');
    }
    for (h = 0; h < r->n_hidden; ++h) {
        effect_id(want, sizeof want, r->def[h], r->variant[h]);
        if (strcmp(want, id) == 0) {
            return 1;
        }
    }
    return 0;
}

/* How many namings the row's answer counts: one per effect for a form
 * row that hides an effect without a place (joint damping hidden at the
 * knee and the hip is named by damping at the knee and damping at the
 * hip: one effect, two places); one per name otherwise. */
static int namings(const st_row *r, const st_case *c)
{
    int i;
    int k;
    int n = 0;
    if (r->form == NULL || strchr(r->expect, ':') != NULL) {
        return c->n_named;
    }
    for (i = 0; i < c->n_named; ++i) {
        size_t len = strcspn(c->named[i], ":");
        int seen = 0;
        for (k = 0; k < i && !seen; ++k) {
            seen = strcspn(c->named[k], ":") == len && strncmp(c->named[k], c->named[i], len) == 0;
        }
        n += !seen;
    }
    return n;
}

const char *const st_verdict_names[V_COUNT] = { "correct", "other", "nothing", "undecided", "error" };

void st_classify(const st_row *r, st_case *c)
{
    int i;
    int all_expected = 1;
    int want = (r->form != NULL || r->kind == ROW_INPUT || r->kind == ROW_THESIS_ANKLE) ? 1 : r->n_hidden;
    if (c->error[0] != '\0') {
        c->verdict = V_ERROR;
        return;
    }
    if (st_row_expects_nothing(r)) {
        c->verdict = c->n_named > 0 ? V_OTHER : (c->n_undecided > 0 ? V_UNDECIDED : V_CORRECT);
        return;
    }
    for (i = 0; i < c->n_named; ++i) {
        all_expected &= (r->kind == ROW_THESIS_ANKLE) ? strcmp(c->named[i], "strength:ankle") == 0
                                                      : is_expected(r, c->named[i]);
    }
    if (c->n_named == 0) {
        c->verdict = c->n_undecided > 0 ? V_UNDECIDED : V_NOTHING;
        for (i = 0; i < c->n_undecided && c->verdict == V_UNDECIDED; ++i) {
            c->equivalent |= is_expected(r, c->undecided[i]) &&
                             c->tell_apart_pct < EQUIVALENT_SHARE_OF_FLOOR * c->floor;
        }
    } else if (!all_expected || namings(r, c) != want) {
        c->verdict = V_OTHER; /* a wrong one, or only one of a pair */
    } else if (r->kind == ROW_THESIS_ANKLE) {
        /* found AND sized: the factor that takes 138 to 255 N m, within 10 % */
        double f = THESIS_T0_TRUE / THESIS_T0_BASE;
        c->verdict = (c->n_named == 1 && fabs(c->named_p0[0] / f - 1.0) <= 0.10) ? V_CORRECT : V_OTHER;
    } else {
        c->verdict = V_CORRECT;
    }
}

/* one line as a case ends: enough to tally a matrix that was stopped early */
static void print_progress(st_job *job, const st_row *r, const st_case *c)
{
    char line[512];
    int n = 0;
    int done;
    int k;
    pthread_mutex_lock(&job->done_lock);
    done = ++job->done;
    pthread_mutex_unlock(&job->done_lock);
    n += snprintf(line + n, sizeof line - (size_t)n, "case %d/%d: %s #%d: %s; named", done, job->n_cases, r->name,
                  c->index, st_verdict_names[c->verdict]);
    for (k = 0; k < c->n_named && n < (int)sizeof line - 80; ++k) {
        n += snprintf(line + n, sizeof line - (size_t)n, " %s", c->named[k]);
    }
    n += snprintf(line + n, sizeof line - (size_t)n, "%s; undecided", c->n_named ? "" : " nothing");
    for (k = 0; k < c->n_undecided && n < (int)sizeof line - 80; ++k) {
        n += snprintf(line + n, sizeof line - (size_t)n, "%s%s", k ? " or " : " ", c->undecided[k]);
    }
    snprintf(line + n, sizeof line - (size_t)n, "%s; gap %.2f -> %.2f %%; floor %.2f %%; %.1f s\n",
             c->n_undecided ? "" : " -", c->gap_before, c->gap_after, c->floor, c->seconds);
    fputs(line, stderr);
}

void st_run_case(void *vjob, int task)
{
    st_job *job = vjob;
    int index = job->order[task];
    st_case *c = &job->cases[index];
    const st_row *r = &job->rows[c->row];
    st_work *w = calloc(1, sizeof *w);
    diag_options o = job->o->diag;
    double t0_s = clock_mono_s();
    int j;
    if (w == NULL) {
        snprintf(c->error, sizeof c->error, "out of memory");
    } else if (make_dir(job, index, w, c) == 0) {
        if (r->form != NULL) {
            st_size_case(job, w, c); /* the size for the case's target gap / floor */
        }
        for (j = 0; j < ST_TRIALS && c->error[0] == '\0'; ++j) {
            st_write_trial(job, w, c, j);
        }
        if (c->error[0] == '\0' && st_read_trials(w, c) == 0) {
            o.threads = 1; /* cases run in parallel instead */
            o.progress = NULL;
            if (diag_run(&o, w->trials, ST_TRIALS, &w->res) != 0) {
                /* (the reason cut to the error's room) */
                snprintf(c->error, sizeof c->error, "diagnosis failed: %.200s",
                         w->res.base_error[0] != '\0' ? w->res.base_error : "nothing could be compared");
            } else {
                st_collect(&w->res, c);
                if (job->o->keep_dir != NULL) {
                    st_keep_report(w->dir, w, ST_TRIALS, &w->res, &o);
                }
                st_classify(r, c);
                if (job->o->follow_up && c->verdict == V_UNDECIDED && w->res.probe.kind != DIAG_PROBE_NONE) {
                    st_follow_up(job, w, c, &o);
                }
            }
        }
        if (job->o->keep_dir == NULL) {
            remove_case(w);
        }
    }
    c->seconds = clock_mono_s() - t0_s;
    st_classify(r, c);
    free(w);
    if (job->o->progress) {
        print_progress(job, r, c);
    }
}
