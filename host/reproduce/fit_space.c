/*
 * fit_space.c — parameter spaces of the evaluation, strategy and mat
 * optimisations (see fit_space.h for the bounds and why).
 */
#include "fit_space.h"

#include <stdio.h>
#include <string.h>

#include "host/model/data_src.h"
#include "host/model/touchdown.h"

static const char *const joint_name[4] = { "ankle", "knee", "hip", "shoulder" };
static const char *const layer_name[3] = { "bottom", "middle", "top" }; /* spec spring 0 = bottom */

int fit_act_bounds_load(const char *data_root, fit_act_bounds *b)
{
    ini_doc doc;
    int errors = data_load(&doc, data_root, "data/thesis/ch5-ch6-tables.ini");
    if (errors == 0) {
        ini_get_number(&doc, "table.5.1", "extact1.lower", 1, 0.0, 1.0, &b->ext_start_lo);
        ini_get_number(&doc, "table.5.1", "extact1.upper", 1, 0.0, 1.0, &b->ext_start_hi);
        ini_get_number(&doc, "table.5.1", "extact2.lower", 1, 0.0, 1.0, &b->ext_end_lo);
        ini_get_number(&doc, "table.5.1", "extact2.upper", 1, 0.0, 1.0, &b->ext_end_hi);
        ini_get_number(&doc, "table.5.1", "extact4.lower_model1_s", 1, 0.001, 1.0, &b->ext_time_lo_model1_s);
        ini_get_number(&doc, "table.5.1", "extact4.lower_model23_s", 1, 0.001, 1.0, &b->ext_time_lo_model23_s);
        ini_get_number(&doc, "table.5.1", "extact4.upper_s", 1, 0.001, 1.0, &b->ext_time_hi_s);
        ini_get_number(&doc, "table.5.2", "flexact1.lower", 1, 0.0, 1.0, &b->flex_end_lo);
        ini_get_number(&doc, "table.5.2", "flexact1.upper", 1, 0.0, 1.0, &b->flex_end_hi);
        ini_get_number(&doc, "table.5.2", "flexact2.lower", 1, 0.0, 1.0, &b->flex_start_lo);
        ini_get_number(&doc, "table.5.2", "flexact2.upper", 1, 0.0, 1.0, &b->flex_start_hi);
        ini_get_number(&doc, "table.5.2", "flexact4.lower_s", 1, 0.001, 1.0, &b->flex_time_lo_s);
        ini_get_number(&doc, "table.5.2", "flexact4.upper_s", 1, 0.001, 1.0, &b->flex_time_hi_s);
        errors = doc.errors;
    }
    ini_free(&doc);
    return errors;
}

void fit_space_init(fit_space *s)
{
    memset(s, 0, sizeof *s);
}

static fit_param *add(fit_space *s, const char *name, int kind, double lower, double upper, double x0)
{
    fit_param *p;
    if (s->n >= FIT_MAX_PARAMS) {
        return NULL;
    }
    p = &s->p[s->n++];
    snprintf(p->name, sizeof p->name, "%s", name);
    p->kind = kind;
    p->lower = lower;
    p->upper = upper;
    p->x0 = x0;
    if (x0 < lower) {
        p->lower = x0;
        p->widened = 1;
    }
    if (x0 > upper) {
        p->upper = x0;
        p->widened = 1;
    }
    return p;
}

static double *act_field(gm_spec_muscle *m, int field)
{
    return field == 0 ? &m->act_start : field == 1 ? &m->act_end : &m->act_duration_s;
}

void fit_space_add_activation(fit_space *s, const gm_spec *base, const fit_act_bounds *b)
{
    /* levels doubled onto Appendix K's 0–2 scale */
    const double ext_lo[3] = { 2.0 * b->ext_start_lo, 2.0 * b->ext_end_lo,
                               base->actuator_model == 1 ? b->ext_time_lo_model1_s : b->ext_time_lo_model23_s };
    const double ext_hi[3] = { 2.0 * b->ext_start_hi, 2.0 * b->ext_end_hi, b->ext_time_hi_s };
    /* the flexor levels as the data read Appendix K's Flexion column
     * (model.ini appendix_k_flexion_scale: 1 = the doubled scale) */
    const double fs = base->flexion_scale > 0.0 ? base->flexion_scale : 1.0;
    const double flex_lo[3] = { 2.0 * fs * b->flex_start_lo, 2.0 * fs * b->flex_end_lo, b->flex_time_lo_s };
    const double flex_hi[3] = { 2.0 * fs * b->flex_start_hi, 2.0 * fs * b->flex_end_hi, b->flex_time_hi_s };
    static const char *const field_name[3] = { "start", "end", "duration_s" };
    int j, side, f;
    for (j = 0; j < 4; ++j) {
        for (side = 0; side < 2; ++side) {
            int mi = 2 * j + side;
            for (f = 0; f < 3; ++f) {
                char name[40];
                fit_param *p;
                gm_spec_muscle m = base->mus[mi];
                snprintf(name, sizeof name, "%s.%s.%s", joint_name[j], side ? "flex" : "ext", field_name[f]);
                p = add(s, name, f == 2 ? FIT_ACT_TIME : FIT_ACT_LEVEL, side ? flex_lo[f] : ext_lo[f],
                        side ? flex_hi[f] : ext_hi[f], *act_field(&m, f));
                if (p != NULL) {
                    p->muscle = mi;
                    p->field = f;
                }
            }
        }
    }
}

void fit_space_add_touchdown(fit_space *s, const gm_spec *base)
{
    add(s, "td.com_ahead_of_mp_m", FIT_TD_COM, base->td.com_ahead_of_mp_m - FIT_TD_COM_RANGE_M, base->td.com_ahead_of_mp_m + FIT_TD_COM_RANGE_M,
        base->td.com_ahead_of_mp_m);
    add(s, "td.angular_momentum_kgm2ps", FIT_TD_H, base->td.angular_momentum_kgm2ps - FIT_TD_H_RANGE_KGM2PS,
        base->td.angular_momentum_kgm2ps + FIT_TD_H_RANGE_KGM2PS, base->td.angular_momentum_kgm2ps);
}

void fit_space_add_mat(fit_space *s, const gm_spec *base, double k_pct, double c_lo_pct, double c_hi_pct)
{
    int layer;
    for (layer = 2; layer >= 0; --layer) { /* top first, as Table 6.3 */
        char name[40];
        double k = base->mat.stiffness_n_per_m[layer];
        double c = base->mat.damping[layer];
        fit_param *p;
        snprintf(name, sizeof name, "mat.%s.k_n_per_m", layer_name[layer]);
        p = add(s, name, FIT_MAT_K, k * (1.0 - k_pct / 100.0), k * (1.0 + k_pct / 100.0), k);
        if (p != NULL) {
            p->muscle = layer;
        }
        snprintf(name, sizeof name, "mat.%s.c", layer_name[layer]);
        p = add(s, name, FIT_MAT_C, c * (1.0 - c_lo_pct / 100.0), c * (1.0 + c_hi_pct / 100.0), c);
        if (p != NULL) {
            p->muscle = layer;
        }
    }
}

void fit_space_x0(const fit_space *s, double *x)
{
    int i;
    for (i = 0; i < s->n; ++i) {
        x[i] = s->p[i].x0;
    }
}

void fit_space_bounds(const fit_space *s, double *lower, double *upper)
{
    int i;
    for (i = 0; i < s->n; ++i) {
        lower[i] = s->p[i].lower;
        upper[i] = s->p[i].upper;
    }
}

void fit_space_apply(const fit_space *s, const double *x, const gm_spec *base, gm_spec *spec)
{
    int i;
    int td = 0;
    *spec = *base;
    for (i = 0; i < s->n; ++i) {
        const fit_param *p = &s->p[i];
        switch (p->kind) {
        case FIT_ACT_LEVEL:
        case FIT_ACT_TIME: *act_field(&spec->mus[p->muscle], p->field) = x[i]; break;
        case FIT_TD_COM: spec->td.com_ahead_of_mp_m = x[i]; td = 1; break;
        case FIT_TD_H: spec->td.angular_momentum_kgm2ps = x[i]; td = 1; break;
        case FIT_MAT_K: spec->mat.stiffness_n_per_m[p->muscle] = x[i]; break;
        case FIT_MAT_C: spec->mat.damping[p->muscle] = x[i]; break;
        default: break;
        }
    }
    if (td) {
        gm_touchdown_d(spec);
    }
}

int fit_space_find(const fit_space *s, const char *name)
{
    int i;
    for (i = 0; i < s->n; ++i) {
        if (strcmp(s->p[i].name, name) == 0) {
            return i;
        }
    }
    return -1;
}
