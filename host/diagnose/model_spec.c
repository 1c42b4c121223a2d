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
        ini_error(d, e ? e->line : 0, "unknown effect '%s' (see 'landing diagnose --list')", id);
        return 0;
    }
    if (s->n_uses >= TM_MAX_USES) {
        ini_error(d, 0, "more than %d effects", TM_MAX_USES);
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
    for (i = 0; i < d.n_entries; ++i) {
        ini_entry *e = &d.entries[i];
        if (strcmp(e->section, "override") != 0) {
            continue;
        }
        if (s->n_overrides >= MS_MAX_OVERRIDES) {
            ini_error(&d, e->line, "more than %d overrides", MS_MAX_OVERRIDES);
            break;
        }
        snprintf(s->ov_key[s->n_overrides], sizeof s->ov_key[0], "%s", e->key);
        snprintf(s->ov_source[s->n_overrides], sizeof s->ov_source[0], "%s", e->source);
        if (ini_get_number(&d, "override", e->key, 1, -1e9, 1e9, &s->ov_value[s->n_overrides])) {
            s->n_overrides++;
        }
    }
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

/* overrides: muscle.NAME.t0_nm, mat.spring.N.stiffness_n_per_m,
 * mat.spring.N.damping, mat.layer.N.mass_kg */
static int apply_override(const char *key, double v, trial_model *tm)
{
    int idx;
    char name[64];
    int i;
    if (tm->kind == EFFECT_LANDING) {
        gm_spec *g = &tm->gm;
        if (sscanf(key, "muscle.%63[a-z_].t0_nm", name) == 1) {
            for (i = 0; i < GM_SPEC_NM; ++i) {
                if (strcmp(g->mus[i].name, name) == 0) {
                    g->mus[i].fn.t0_nm = v;
                    return 1;
                }
            }
            return 0;
        }
        if (sscanf(key, "mat.spring.%d.stiffness_n_per_m", &idx) == 1 && idx >= 0 && idx < g->mat.n_springs) {
            g->mat.stiffness_n_per_m[idx] = v;
            return 1;
        }
        if (sscanf(key, "mat.spring.%d.damping", &idx) == 1 && idx >= 0 && idx < g->mat.n_springs) {
            g->mat.damping[idx] = v;
            return 1;
        }
        if (sscanf(key, "mat.layer.%d.mass_kg", &idx) == 1 && idx >= 0 && idx < g->mat.n_springs - 1) {
            g->mat.layer_mass_kg[idx] = v;
            return 1;
        }
    } else {
        drop_spec *d = &tm->drop;
        if (sscanf(key, "mat.spring.%d.stiffness_n_per_m", &idx) == 1 && idx >= 0 && idx < d->n_springs) {
            d->stiffness_n_per_m[idx] = v;
            return 1;
        }
        if (sscanf(key, "mat.spring.%d.damping", &idx) == 1 && idx >= 0 && idx < d->n_springs) {
            d->damping[idx] = v;
            return 1;
        }
        if (sscanf(key, "mat.layer.%d.mass_kg", &idx) == 1 && idx >= 0 && idx < d->n_springs - 1) {
            d->layer_mass_kg[idx] = v;
            return 1;
        }
    }
    return 0;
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
        if (!apply_override(s->ov_key[i], s->ov_value[i], tm)) {
            fprintf(stderr, "model spec: unknown override '%s'\n", s->ov_key[i]);
            errors++;
        }
    }
    for (i = 0; i < s->n_uses; ++i) {
        if (trial_model_add(tm, s->use[i].def, s->use[i].variant, s->use[i].p) != 0) {
            errors++;
        }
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
        snprintf(err, err_size, "unknown effect '%s' (see 'landing diagnose --list')", id);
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
            if (numtext_scan(p, &end, &v) != NUMTEXT_OK) {
                snprintf(err, err_size, "'%s': parameter %d (%s) is not a number", arg, k + 1, def->param[k].name);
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
