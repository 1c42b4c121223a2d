/*
 * alt_sizes.c — `landing diagnose --effect-sizes --independent`: how big
 * each form of the independent generator (alt.h) is against the noise
 * floor, at the bottom, middle and top of its range, on the four vault
 * landings (or the three drops). Each trial goes the way a recording does
 * — synth (with the plate's noise off), the HAL, the comparison — so a
 * sensor-chain form is measured as the diagnosis will see it. This is how
 * the forms' ranges were chosen: from where the base model's gap is about
 * twice the floor (above the 1.5 x materiality) up.
 */
#include "sizes.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "alt.h"
#include "model_spec.h"
#include "setup.h"

static const char *const skills[4] = { "back-somersault", "front-somersault", "handspring", "tsukahara" };
static const double drop_v_mps[3] = { 4.30, 5.25, 6.50 };

typedef struct size_cell {
    double gap, floor;
    int ok;
} size_cell;

typedef struct size_job {
    const char *dir;
    int n_rows;           /* forms x kinds (landing, drop) x 3 levels */
    const alt_form *form[256];
    int drop[256];
    int level[256];
    size_cell cell[256][4];
} size_job;

static void size_params(const alt_form *f, int level, double *p)
{
    int k;
    for (k = 0; k < f->n_params; ++k) {
        const alt_param *q = &f->param[k];
        double u = level / 2.0;
        p[k] = (q->log_scale && q->lo > 0.0) ? q->lo * pow(q->hi / q->lo, u) : q->lo + (q->hi - q->lo) * u;
    }
}

/* one trial: synthesised without plate noise, read back, its base gap */
static void size_trial(size_job *j, int row, int s, alt_trial *at, trial_data *data, diag_trial *dt)
{
    const alt_form *f = j->form[row];
    model_spec spec;
    trial_model tm;
    synth_sensor sens;
    synth_meta meta;
    alt_where w = { s, 99 };
    double p[ALT_MAX_PARAMS] = { 0.0, 0.0 };
    char log[700];
    char side[720];
    char err[600];
    diag_gap g;
    size_cell *c = &j->cell[row][s];
    c->ok = 0;
    if (j->drop[row]) {
        model_spec_default_drop(&spec, "model.1");
        spec.v_down_mps = drop_v_mps[s % 3];
    } else {
        model_spec_default_landing(&spec, skills[s], 3);
        spec.wobble = 0;
    }
    if (model_spec_build(&spec, &tm) != 0) {
        return;
    }
    tm.use_double = 0;
    size_params(f, j->level[row], p);
    synth_sensor_defaults(&sens);
    sens.noise_force_n = 0.0;
    sens.noise_moment_nm = 0.0;
    memset(&meta, 0, sizeof meta);
    meta.seed = 5;
    meta.base_name = j->drop[row] ? "model.1" : skills[s];
    snprintf(log, sizeof log, "%s/size-%d-%d.log", j->dir, row, s);
    snprintf(side, sizeof side, "%s.ini", log);
    if (alt_prepare(at, f, p, &tm, &w, err, sizeof err) == 0 &&
        synth_write_alt(&at->truth, &sens, &meta, &at->alter, log, err, sizeof err) == 0 &&
        trial_read(log, data, err, sizeof err) == 0 && diag_setup_trial(dt, data, &spec, 0.0, err, sizeof err) == 0) {
        sim_record *rec = malloc(sizeof *rec);
        if (rec != NULL) {
            diag_floors(dt, 1, 1);
            diag_eval_uses(dt, NULL, 0, &g, rec);
            c->gap = g.combined;
            c->floor = dt->floor;
            c->ok = 1;
            free(rec);
        }
    }
    remove(log);
    remove(side);
}

static void size_one(void *vjob, int row)
{
    size_job *j = vjob;
    alt_trial *at = malloc(sizeof *at);
    trial_data *data = malloc(sizeof *data);
    diag_trial *dt = malloc(sizeof *dt);
    int n = j->drop[row] ? 3 : 4;
    int s;
    for (s = 0; s < n && at != NULL && data != NULL && dt != NULL; ++s) {
        size_trial(j, row, s, at, data, dt);
    }
    free(at);
    free(data);
    free(dt);
}

static void print_sizes(FILE *out, const size_job *j, double materiality)
{
    int r;
    fprintf(out, "| form | kind | parameters | trial 1 | trial 2 | trial 3 | trial 4 |\n|---|---|---|---:|---:|---:|---:|\n");
    for (r = 0; r < j->n_rows; ++r) {
        const alt_form *f = j->form[r];
        char id[96];
        double p[ALT_MAX_PARAMS] = { 0.0, 0.0 };
        int n = j->drop[r] ? 3 : 4;
        int k;
        int s;
        alt_form_id(id, sizeof id, f);
        size_params(f, j->level[r], p);
        fprintf(out, "| %s | %s | ", id, j->drop[r] ? "drop" : "landing");
        for (k = 0; k < f->n_params; ++k) {
            fprintf(out, "%s%s%.3g", k ? ", " : "", f->param[k].either_sign ? "+-" : "", p[k]);
        }
        fprintf(out, " |");
        for (s = 0; s < 4; ++s) {
            const size_cell *c = &j->cell[r][s];
            if (s >= n || !c->ok) {
                fprintf(out, " - |");
            } else {
                fprintf(out, " %.1f / %.1f%s |", c->gap, c->floor, c->gap < materiality * c->floor ? " *" : "");
            }
        }
        fprintf(out, "\n");
    }
}

int diag_alt_sizes(FILE *out, double materiality, int threads, const char *only)
{
    size_job *j = calloc(1, sizeof *j);
    char dir[512];
    int i;
    int kind;
    if (j == NULL) {
        return -1;
    }
    snprintf(dir, sizeof dir, "%s/landing-sizes-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (mkdtemp(dir) == NULL) {
        free(j);
        return -1;
    }
    j->dir = dir;
    for (kind = 0; kind < 2; ++kind) {
        for (i = 0; i < alt_form_count && j->n_rows + 3 <= 256; ++i) {
            int lvl;
            char name[112];
            char id[96];
            alt_form_id(id, sizeof id, alt_forms[i]);
            snprintf(name, sizeof name, "%s%s", kind ? "drop:" : "", id);
            if (!(alt_forms[i]->kinds & (kind ? EFFECT_DROP : EFFECT_LANDING)) ||
                (only != NULL && strstr(name, only) == NULL)) {
                continue;
            }
            for (lvl = 0; lvl < 3; ++lvl) {
                j->form[j->n_rows] = alt_forms[i];
                j->drop[j->n_rows] = kind;
                j->level[j->n_rows++] = lvl;
            }
        }
    }
    fprintf(out, "Sizes of the independent generator's forms against the noise floor (landings: model 3, wobbling\n"
                 "masses locked, the four vaults; drops: model.1 at 4.30 / 5.25 / 6.50 m/s; the plate's noise off).\n"
                 "Each cell: the base model's gap to the recording / the floor, %%; '*': below %.1f x the floor.\n"
                 "A sign (+-) means the form is drawn with either sign; the table shows the positive one.\n\n",
            materiality);
    diag_parallel(size_one, j, j->n_rows, threads);
    print_sizes(out, j, materiality);
    rmdir(dir);
    free(j);
    return 0;
}
