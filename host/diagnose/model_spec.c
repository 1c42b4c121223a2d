/*
 * model_spec.c — model description files (model_spec.h).
 */
#include "model_spec.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host/model/data_src.h"
#include "host/model/gm_load.h"
#include "host/model/ini.h"
#include "host/model/mat_data.h"
#include "host/model/numtext.h"

void model_spec_default_landing(model_spec *s, const char *trial, int model)
{
    memset(s, 0, sizeof *s);
    s->kind = EFFECT_LANDING;
    snprintf(s->trial, sizeof s->trial, "%s", trial);
    s->model = model;
    s->wobble = -1;
    s->duration_s = 0.1;
}

void model_spec_default_drop(model_spec *s, const char *mat_model)
{
    memset(s, 0, sizeof *s);
    s->kind = EFFECT_DROP;
    snprintf(s->mat_model, sizeof s->mat_model, "%s", mat_model);
    s->wobble = -1;
    s->duration_s = 0.06;
}

/* ---- overrides ------------------------------------------------------------ */

typedef enum { OV_T0, OV_STIFFNESS, OV_DAMPING, OV_LAYER_MASS } ov_kind;

/* each key's form and the range its data file allows (host/model/gm_load.c,
 * host/model/mat_data.c): an override must not run a model no data file could */
static const struct {
    const char *prefix;
    const char *suffix;
    int by_name;        /* NAME (a muscle) rather than an index */
    double lo, hi;
} ov_table[] = {
    [OV_T0] = { "muscle.", ".t0_nm", 1, 0.1, 5000.0 },
    [OV_STIFFNESS] = { "mat.spring.", ".stiffness_n_per_m", 0, 1.0, 1e9 },
    [OV_DAMPING] = { "mat.spring.", ".damping", 0, 0.0, 1e7 },
    [OV_LAYER_MASS] = { "mat.layer.", ".mass_kg", 0, 0.01, 1000.0 },
};
#define OV_KINDS ((int)(sizeof ov_table / sizeof ov_table[0]))

/* Split key into one of the forms above: PREFIX middle SUFFIX with the
 * whole key matched (a suffix that only starts like one is not one). The
 * middle is a muscle name ([a-z_]+) or an index (decimal digits). Returns
 * the kind, or -1. */
static int ov_parse(const char *key, char *name, size_t name_size, int *idx)
{
    int k;
    for (k = 0; k < OV_KINDS; ++k) {
        size_t lp = strlen(ov_table[k].prefix);
        size_t ls = strlen(ov_table[k].suffix);
        size_t lk = strlen(key);
        size_t lm;
        size_t i;
        int ok = 1;
        if (lk <= lp + ls || strncmp(key, ov_table[k].prefix, lp) != 0 ||
            strcmp(key + lk - ls, ov_table[k].suffix) != 0) {
            continue;
        }
        lm = lk - lp - ls;
        for (i = 0; i < lm; ++i) {
            char c = key[lp + i];
            ok &= ov_table[k].by_name ? ((c >= 'a' && c <= 'z') || c == '_') : (c >= '0' && c <= '9');
        }
        if (!ok || lm >= name_size || (!ov_table[k].by_name && lm > 3)) {
            continue;
        }
        memcpy(name, key + lp, lm);
        name[lm] = '\0';
        *idx = -1;
        if (!ov_table[k].by_name) {
            long v = -1;
            if (numtext_long(name, &v) != NUMTEXT_OK) {
                continue;
            }
            *idx = (int)v;
        }
        return k;
    }
    return -1;
}

static void read_overrides(ini_doc *d, model_spec *s)
{
    int i;
    for (i = 0; i < d->n_entries; ++i) {
        ini_entry *e = &d->entries[i];
        char name[64];
        int idx;
        int k;
        if (strcmp(e->section, "override") != 0) {
            continue;
        }
        if (s->n_overrides >= MS_MAX_OVERRIDES) {
            ini_error(d, e->line, "more than %d overrides", MS_MAX_OVERRIDES);
            break;
        }
        k = ov_parse(e->key, name, sizeof name, &idx);
        if (k < 0) {
            e->used = 1;
            ini_error(d, e->line, "unknown override '%s' (muscle.NAME.t0_nm, mat.spring.N.stiffness_n_per_m, "
                      "mat.spring.N.damping, mat.layer.N.mass_kg)", e->key);
            continue;
        }
        snprintf(s->ov_key[s->n_overrides], sizeof s->ov_key[0], "%s", e->key);
        snprintf(s->ov_source[s->n_overrides], sizeof s->ov_source[0], "%s", e->source);
        s->ov_line[s->n_overrides] = e->line;
        if (ini_get_number(d, "override", e->key, 1, ov_table[k].lo, ov_table[k].hi, &s->ov_value[s->n_overrides])) {
            s->n_overrides++;
        }
    }
}

static int read_use(ini_doc *d, const char *sec, model_spec *s)
{
    char id[96];
    const effect_def *def;
    int variant;
    int k;
    effect_use *u;
    if (!ini_get_string(d, sec, "id", 1, id, sizeof id)) {
        return 0;
    }
    if (!effect_parse_id(id, &def, &variant)) {
        const ini_entry *e = ini_find(d, sec, "id");
        char why[300];
        effect_id_problem(why, sizeof why, id);
        ini_error(d, e ? e->line : 0, "%s", why);
        return 0;
    }
    if (s->n_uses >= TM_MAX_USES) {
        ini_error(d, ini_section_line(d, sec), "[%s]: more than %d effects and knobs in one model", sec,
                  TM_MAX_USES);
        return 0;
    }
    u = &s->use[s->n_uses++];
    memset(u, 0, sizeof *u);
    u->def = def;
    u->variant = variant;
    for (k = 0; k < def->n_params; ++k) {
        const effect_param *p = &def->param[k];
        u->p[k] = p->start;
        ini_get_number(d, sec, p->name, 1, p->lo, p->hi, &u->p[k]);
    }
    ini_get_string(d, sec, "described", 0, id, sizeof id); /* written for readers, ignored */
    return 1;
}

int model_spec_read(const char *path, model_spec *s)
{
    static const char *const kinds[] = { "landing", "drop", NULL };
    static const char *const yes_no[] = { "no", "yes", NULL };
    ini_doc d;
    const char *names[64];
    int errors = ini_load_file(&d, path);
    int kind = 0;
    int n;
    int i;
    double v;
    memset(s, 0, sizeof *s);
    s->wobble = -1;
    s->model = 3;
    s->duration_s = 0.1;
    snprintf(s->path, sizeof s->path, "%s", path);
    if (errors != 0) {
        ini_free(&d);
        return errors;
    }
    ini_get_enum(&d, "spec", "kind", 1, kinds, &kind);
    s->kind = kind == 0 ? EFFECT_LANDING : EFFECT_DROP;
    if (s->kind == EFFECT_LANDING) {
        ini_get_string(&d, "spec", "trial", 1, s->trial, sizeof s->trial);
        if (ini_get_number(&d, "spec", "model", 0, 1.0, 3.0, &v)) {
            s->model = (int)v;
        }
        ini_get_enum(&d, "spec", "wobble", 0, yes_no, &s->wobble);
    } else {
        s->duration_s = 0.06;
        ini_get_string(&d, "spec", "mat_model", 1, s->mat_model, sizeof s->mat_model);
        ini_get_number(&d, "spec", "dt_s", 0, 1e-7, 1e-3, &s->dt_s);
        ini_get_number(&d, "drop", "v_down_mps", 0, 0.0, 20.0, &s->v_down_mps);
        ini_get_number(&d, "drop", "v_horiz_mps", 0, -20.0, 20.0, &s->v_horiz_mps);
    }
    ini_get_number(&d, "spec", "duration_s", 0, 0.005, 0.5, &s->duration_s);
    read_overrides(&d, s);
    n = ini_sections_with_prefix(&d, "effect.", names, 64);
    for (i = 0; i < n; ++i) {
        read_use(&d, names[i], s);
    }
    n = ini_sections_with_prefix(&d, "knob.", names, 64);
    for (i = 0; i < n; ++i) {
        read_use(&d, names[i], s);
    }
    ini_report_unused(&d, NULL);
    errors = d.errors;
    ini_free(&d);
    return errors;
}

int model_spec_write(const char *path, const model_spec *s, const char *header)
{
    FILE *f = fopen(path, "w");
    int i;
    int k;
    int ne = 0;
    int nk = 0;
    if (f == NULL) {
        return -1;
    }
    if (header != NULL) {
        fputs(header, f);
    }
    fprintf(f, "[spec]\n");
    if (s->kind == EFFECT_LANDING) {
        fprintf(f, "kind = landing ; landing model\n");
        fprintf(f, "trial = %s ; data/trials (gymnast, activations)\n", s->trial);
        fprintf(f, "model = %d ; actuator model (section 4.1)\n", s->model);
        if (s->wobble >= 0) {
            fprintf(f, "wobble = %s ; wobbling masses (section 4.2.9)\n", s->wobble ? "yes" : "no");
        }
    } else {
        fprintf(f, "kind = drop ; drop test\n");
        fprintf(f, "mat_model = %s ; data/mat/ch3-models.ini\n", s->mat_model);
        if (s->dt_s > 0.0) {
            fprintf(f, "dt_s = %.9g ; step of the drop model\n", s->dt_s);
        }
    }
    fprintf(f, "duration_s = %.4g ; simulated time after touchdown\n", s->duration_s);
    if (s->kind == EFFECT_DROP && (s->v_down_mps > 0.0 || s->v_horiz_mps != 0.0)) {
        fprintf(f, "\n[drop]\nv_down_mps = %.6g ; impact velocity\nv_horiz_mps = %.6g ; impact velocity\n",
                s->v_down_mps, s->v_horiz_mps);
    }
    if (s->n_overrides > 0) {
        fprintf(f, "\n[override]\n");
        for (i = 0; i < s->n_overrides; ++i) {
            fprintf(f, "%s = %.9g ; %s\n", s->ov_key[i], s->ov_value[i], s->ov_source[i]);
        }
    }
    for (i = 0; i < s->n_uses; ++i) {
        const effect_use *u = &s->use[i];
        char id[64];
        int knob = (u->def->kinds & EFFECT_KNOB) != 0;
        effect_id(id, sizeof id, u->def, u->variant);
        fprintf(f, "\n[%s.%d]\n", knob ? "knob" : "effect", knob ? ++nk : ++ne);
        fprintf(f, "id = %s ; %s (%s)\n", id, u->def->title, u->def->thesis_ref);
        for (k = 0; k < u->def->n_params; ++k) {
            fprintf(f, "%s = %.9g ; %s\n", u->def->param[k].name, u->p[k], u->def->param[k].label);
        }
    }
    return fclose(f) == 0 ? 0 : -1;
}

/* Apply one override; NULL, or why it cannot apply to this model. */
static const char *apply_override(const char *key, double v, trial_model *tm)
{
    char name[64];
    int idx = -1;
    int k = ov_parse(key, name, sizeof name, &idx);
    int n_springs = tm->kind == EFFECT_LANDING ? tm->gm.mat.n_springs : tm->drop.n_springs;
    int i;
    if (k < 0) {
        return "unknown override";
    }
    if (!(v >= ov_table[k].lo && v <= ov_table[k].hi)) {
        return "value outside the range its data file allows";
    }
    if (k == OV_T0) {
        if (tm->kind != EFFECT_LANDING) {
            return "a drop test has no muscles";
        }
        for (i = 0; i < GM_SPEC_NM; ++i) {
            if (strcmp(tm->gm.mus[i].name, name) == 0) {
                tm->gm.mus[i].fn.t0_nm = v;
                return NULL;
            }
        }
        return "no muscle of that name in data/gymnast/muscles.ini";
    }
    if (idx >= (k == OV_LAYER_MASS ? n_springs - 1 : n_springs)) {
        return k == OV_LAYER_MASS ? "the mat has no layer of that number" : "the mat has no spring of that number";
    }
    if (tm->kind == EFFECT_LANDING) {
        double *field = k == OV_STIFFNESS ? tm->gm.mat.stiffness_n_per_m
                                          : (k == OV_DAMPING ? tm->gm.mat.damping : tm->gm.mat.layer_mass_kg);
        field[idx] = v;
    } else {
        double *field = k == OV_STIFFNESS ? tm->drop.stiffness_n_per_m
                                          : (k == OV_DAMPING ? tm->drop.damping : tm->drop.layer_mass_kg);
        field[idx] = v;
    }
    return NULL;
}

/* A mat layer the model's integrator cannot follow at its step gives
 * numbers that are not the model's (host/model/mat_step.h: a drop's peak
 * 2-3 x the converged one, or a divergence): refused with the layer. The
 * effective mat, with the spec's effects applied, is what is checked. */
static int mat_step_refused(const model_spec *s, const trial_model *tm)
{
    char why[300];
    trial_model_mat_step(tm, why, sizeof why);
    if (why[0] == '\0') {
        return 0;
    }
    fprintf(stderr, "%s: error: %s; at this step the model's numbers would not be its own (see host/model/mat_step.h)\n",
            s->path[0] != '\0' ? s->path : "model spec", why);
    return 1;
}

int model_spec_build(const model_spec *s, trial_model *tm)
{
    int errors = 0;
    int i;
    memset(tm, 0, sizeof *tm);
    tm->kind = s->kind;
    tm->use_double = 1;
    tm->duration_s = s->duration_s;
    if (s->kind == EFFECT_LANDING) {
        gm_trial_refs refs;
        errors += gm_load(NULL, s->trial, s->model, &tm->gm, &refs);
        if (s->wobble >= 0) {
            tm->gm.wobble_on = s->wobble;
        }
    } else {
        ini_doc doc;
        mat_model_info info;
        errors += data_load(&doc, NULL, "data/mat/ch3-models.ini");
        if (errors == 0 && !mat_data_read_model(&doc, s->mat_model, &tm->drop, &info)) {
            errors++;
        }
        ini_free(&doc);
        if (s->dt_s > 0.0) {
            tm->drop.dt_s = s->dt_s;
        }
        tm->drop.v_down_mps = s->v_down_mps;
        tm->drop.v_horiz_mps = s->v_horiz_mps;
    }
    for (i = 0; i < s->n_overrides; ++i) {
        const char *why = apply_override(s->ov_key[i], s->ov_value[i], tm);
        if (why != NULL) {
            if (s->ov_line[i] > 0) {
                fprintf(stderr, "%s:%d: error: override '%s' = %g: %s\n", s->path, s->ov_line[i], s->ov_key[i],
                        s->ov_value[i], why);
            } else {
                fprintf(stderr, "model spec: override '%s' = %g: %s\n", s->ov_key[i], s->ov_value[i], why);
            }
            errors++;
        }
    }
    for (i = 0; i < s->n_uses; ++i) {
        if (trial_model_add(tm, s->use[i].def, s->use[i].variant, s->use[i].p) != 0) {
            errors++;
        }
    }
    if (errors == 0) {
        errors += mat_step_refused(s, tm);
    }
    return errors;
}

int model_spec_add_arg(model_spec *s, const char *arg, char *err, size_t err_size)
{
    char id[96];
    const char *eq = strchr(arg, '=');
    const effect_def *def;
    int variant;
    effect_use *u;
    int k;
    size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
    if (len >= sizeof id) {
        snprintf(err, err_size, "effect name too long: '%s'", arg);
        return 0;
    }
    memcpy(id, arg, len);
    id[len] = '\0';
    if (!effect_parse_id(id, &def, &variant)) {
        effect_id_problem(err, err_size, id);
        return 0;
    }
    if (s->n_uses >= TM_MAX_USES) {
        snprintf(err, err_size, "too many effects");
        return 0;
    }
    u = &s->use[s->n_uses];
    memset(u, 0, sizeof *u);
    u->def = def;
    u->variant = variant;
    for (k = 0; k < def->n_params; ++k) {
        u->p[k] = def->param[k].start;
    }
    if (eq != NULL) {
        const char *p = eq + 1;
        for (k = 0; k < def->n_params; ++k) {
            const char *end;
            double v = 0.0;
            numtext_status st = numtext_scan(p, &end, &v);
            if (st != NUMTEXT_OK) {
                snprintf(err, err_size, "'%s': parameter %d (%s) %s", arg, k + 1, def->param[k].name,
                         numtext_problem(st));
                return 0;
            }
            if (v < def->param[k].lo || v > def->param[k].hi) {
                snprintf(err, err_size, "'%s': %s = %g is outside [%g, %g]", arg, def->param[k].name, v,
                         def->param[k].lo, def->param[k].hi);
                return 0;
            }
            u->p[k] = v;
            p = end;
            if (k + 1 < def->n_params) {
                if (*p != ',') {
                    snprintf(err, err_size, "'%s': expected %d values separated by commas", arg, def->n_params);
                    return 0;
                }
                p++;
            }
        }
        if (*p != '\0') {
            snprintf(err, err_size, "'%s': trailing '%s'", arg, p);
            return 0;
        }
    }
    s->n_uses++;
    return 1;
}
