/*
 * mat_tables.c — the model runs of `landing mat-tables`. See mat_tables.h.
 */
#include "mat_tables.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host/model/mat_data.h"

static mt_row *add_row(mt_set *c, const char *table, const char *trial, const char *quantity, const char *label)
{
    mt_row *r;
    if (c->n_rows >= MT_MAX_ROWS) {
        /* a programming error (the row count is fixed by the code, not the data) */
        fprintf(stderr, "%s: internal row limit reached\n", c->who);
        abort();
    }
    r = &c->rows[c->n_rows++];
    memset(r, 0, sizeof *r);
    snprintf(r->table, sizeof r->table, "%s", table);
    snprintf(r->trial, sizeof r->trial, "%s", trial);
    r->quantity = quantity;
    r->label = label;
    return r;
}

static void set_thesis(ini_doc *doc, mt_row *r, const char *section, const char *key)
{
    if (ini_find(doc, section, key) != NULL) {
        r->has_thesis = ini_get_number(doc, section, key, 1, -1e9, 1e9, &r->thesis);
    }
}

static void set_measured(ini_doc *doc, mt_row *r, const char *section, const char *key, const char *src)
{
    if (ini_find(doc, section, key) != NULL) {
        r->has_measured = ini_get_number(doc, section, key, 1, -1e9, 1e9, &r->measured);
        r->measured_src = src;
    }
}

void mt_run_both(const char *who, const drop_spec *s, drop_result *q, drop_result *d, uint32_t *flags)
{
    drop_run_q(s, q, NULL, NULL);
    drop_run_d(s, d, NULL, NULL);
    if (q->num_flags != 0u) {
        fprintf(stderr, "%s: %s: fixed-point overflow flags 0x%x (%u events)\n", who, s->name, q->num_flags,
                q->num_events);
    }
    if (flags != NULL) {
        *flags |= q->num_flags;
    }
}

/* Tables 3.14–3.17: models 1–4 on the five vertical trials. */
static int vertical_tables(mt_set *c, ini_doc *models, ini_doc *tables)
{
    static const char *const model_sections[] = { "model.1", "model.2", "model.3", "model.4" };
    const char *trials[16];
    int n_trials = ini_sections_with_prefix(tables, "trial.", trials, 16);
    int m;
    int ok = 1;
    for (m = 0; m < 4; ++m) {
        drop_spec spec;
        mat_model_info info;
        int t;
        if (!mat_data_read_model(models, model_sections[m], &spec, &info)) {
            ok = 0;
            continue;
        }
        for (t = 0; t < n_trials && t < 16; ++t) {
            const char *trial = trials[t] + strlen("trial.");
            char tsec[64];
            drop_result q;
            drop_result d;
            mt_row *r;
            if (!ini_get_number(tables, trials[t], "velocity_mps", 1, 0.1, 20.0, &spec.v_down_mps)) {
                ok = 0;
                continue;
            }
            spec.v_horiz_mps = 0.0;
            mt_run_both(c->who, &spec, &q, &d, &c->fixed_flags);
            c->n_runs++;
            snprintf(tsec, sizeof tsec, "table.%s.%s", info.table, trial);
            r = add_row(c, info.table, trial, "peak_force_n", "peak force (N)");
            r->fixed = q.peak_vert_n;
            r->dbl = d.peak_vert_n;
            set_thesis(tables, r, tsec, "peak_force_n");
            set_measured(tables, r, trials[t], "measured.peak_force_n", "Table 3.2");
            r = add_row(c, info.table, trial, "time_to_peak_s", "time to peak (s)");
            r->fixed = q.time_to_peak_vert_s;
            r->dbl = d.time_to_peak_vert_s;
            set_thesis(tables, r, tsec, "time_to_peak_s");
            set_measured(tables, r, trials[t], "measured.time_to_peak_s", "Table 3.2");
            r = add_row(c, info.table, trial, "max_deformation_m", "max deformation (m)");
            r->fixed = q.max_deformation_m;
            r->dbl = d.max_deformation_m;
            set_thesis(tables, r, tsec, "max_deformation_m");
            set_measured(tables, r, trials[t], "measured.max_deformation_m", "Table 3.4");
            ini_report_unused(tables, tsec);
        }
    }
    for (m = 0; m < n_trials && m < 16; ++m) {
        ini_report_unused(tables, trials[m]);
    }
    return ok;
}

/* §3.8–3.9: model 5 (vertical) with the polynomial horizontal model on the
 * oblique trial 60lb. */
static int oblique_60lb(mt_set *c, ini_doc *models, ini_doc *tables)
{
    const char *sec = "oblique.60lb";
    drop_spec spec;
    mat_model_info info;
    drop_result q;
    drop_result d;
    mt_row *r;
    double dummy;
    if (!mat_data_read_model(models, "model.5", &spec, &info)) {
        return 0;
    }
    if (!ini_get_number(tables, sec, "vertical_velocity_mps", 1, 0.1, 20.0, &spec.v_down_mps) ||
        !ini_get_number(tables, sec, "horizontal_velocity_mps", 1, -20.0, 20.0, &spec.v_horiz_mps)) {
        return 0;
    }
    mt_run_both(c->who, &spec, &q, &d, &c->fixed_flags);
    c->n_runs++;
    r = add_row(c, "3.9", "60lb", "peak_force_n", "model 5: peak vertical force (N)");
    r->fixed = q.peak_vert_n;
    r->dbl = d.peak_vert_n;
    set_measured(tables, r, sec, "measured.peak_vertical_force_n", "Table 3.10");
    r = add_row(c, "3.9", "60lb", "time_to_peak_s", "model 5: time to vertical peak (s)");
    r->fixed = q.time_to_peak_vert_s;
    r->dbl = d.time_to_peak_vert_s;
    set_measured(tables, r, sec, "measured.time_to_peak_vertical_s", "Table 3.10");
    r = add_row(c, "3.9", "60lb", "max_deformation_m", "model 5: max vertical deformation (m)");
    r->fixed = q.max_deformation_m;
    r->dbl = d.max_deformation_m;
    set_thesis(tables, r, sec, "thesis.model5_max_vertical_deformation_m");
    set_measured(tables, r, sec, "measured.max_vertical_deformation_m", "Table 3.12");
    r = add_row(c, "3.8", "60lb", "peak_force_n", "horizontal model: peak horizontal force (N)");
    r->fixed = q.peak_horiz_n;
    r->dbl = d.peak_horiz_n;
    set_measured(tables, r, sec, "measured.peak_horizontal_force_n", "Table 3.10");
    r = add_row(c, "3.8", "60lb", "time_to_peak_s", "horizontal model: time to horizontal peak (s)");
    r->fixed = q.time_to_peak_horiz_s;
    r->dbl = d.time_to_peak_horiz_s;
    set_measured(tables, r, sec, "measured.time_to_peak_horizontal_s", "Table 3.10");
    r = add_row(c, "3.8", "60lb", "max_deformation_m", "horizontal model: max horizontal deformation (m)");
    r->fixed = q.max_horiz_deformation_m;
    r->dbl = d.max_horiz_deformation_m;
    set_thesis(tables, r, sec, "thesis.horizontal_max_deformation_m");
    set_measured(tables, r, sec, "measured.max_horizontal_deformation_m", "Table 3.12");
    /* read (and so mark as known) the value quoted only in Markdown */
    ini_get_number(tables, sec, "recalculated_peak_horizontal_force_n", 1, 0.0, 1e5, &dummy);
    ini_report_unused(tables, sec);
    return 1;
}

static int fig_tests(mt_set *c, ini_doc *models, ini_doc *tables, mt_fig out[MT_N_FIG], double limits[3])
{
    static const char *const secs[3] = { "model.evaluation", "model.4", "model.5" };
    double mass;
    double v;
    int i;
    if (!ini_get_number(tables, "fig_test", "mass_kg", 1, 1.0, 100.0, &mass) ||
        !ini_get_number(tables, "fig_test", "velocity_mps", 1, 0.1, 20.0, &v) ||
        !ini_get_number(tables, "fig_test", "limit.deflection_m", 1, 0.0, 1.0, &limits[0]) ||
        !ini_get_number(tables, "fig_test", "limit.rebound_m", 1, 0.0, 1.0, &limits[1]) ||
        !ini_get_number(tables, "fig_test", "limit.peak_force_n", 1, 0.0, 1e6, &limits[2])) {
        return 0;
    }
    ini_report_unused(tables, "fig_test");
    for (i = 0; i < 3; ++i) {
        drop_spec spec;
        mat_model_info info;
        char trial[32];
        mt_row *r;
        if (!mat_data_read_model(models, secs[i], &spec, &info)) {
            return 0;
        }
        spec.impactor_mass_kg = mass;
        spec.horiz_law = 0;
        spec.reported_offset_n = 0.0;
        spec.gravity_mps2 = 9.81; /* a physical drop */
        spec.v_down_mps = v;
        spec.v_horiz_mps = 0.0;
        out[i].model = secs[i];
        snprintf(out[i].title, sizeof out[i].title, "%s", info.title);
        mt_run_both(c->who, &spec, &out[i].q, &out[i].d, &c->fixed_flags);
        c->n_runs++;
        snprintf(trial, sizeof trial, "FIG-%s", secs[i] + strlen("model."));
        r = add_row(c, "2.1.2", trial, "peak_force_n", "FIG test: peak force (N)");
        r->fixed = out[i].q.peak_top_n;
        r->dbl = out[i].d.peak_top_n;
        r = add_row(c, "2.1.2", trial, "max_deformation_m", "FIG test: deflection (m)");
        r->fixed = out[i].q.max_deformation_m;
        r->dbl = out[i].d.max_deformation_m;
    }
    return 1;
}

double mt_pct(double ours_v, double ref)
{
    return (ref != 0.0) ? 100.0 * (ours_v - ref) / fabs(ref) : 0.0;
}

double mt_agreement_pct(const mt_row *r)
{
    double scale = fabs(r->dbl);
    if (scale < 1e-12) {
        return 0.0;
    }
    return 100.0 * fabs(r->fixed - r->dbl) / scale;
}

const char *mt_table_note(const char *table)
{
    if (strcmp(table, "3.14") == 0) {
        return "Model 1 (one spring-damper, 24 kg). Reproduced WITHOUT gravity: the thesis computed Table 3.14 gravity-free (docs/MODEL.md §1.1).";
    }
    if (strcmp(table, "3.15") == 0) {
        return "Model 2. Reproduced WITHOUT gravity and with the reported force = spring force - 769 N, the thesis's 'inertia term' (section 3.7.3; docs/MODEL.md §1.1).";
    }
    if (strcmp(table, "3.16") == 0) {
        return "Model 3 (3.7 kg + 26.4 kg). Reproduced WITHOUT gravity. The thesis prints no time to peak; its deformations are smaller than the top mass's travel (ours), so their definition is unclear (docs/MODEL.md §1.1).";
    }
    if (strcmp(table, "3.17") == 0) {
        return "Model 4 (3.7 + 2.4 + 24 kg). Reproduced WITH gravity (9.81 m/s^2): the only one of the four tables computed with gravity (docs/MODEL.md §1.1). No time to peak printed. The force includes the resting mat's own weight (about 60 N), as the thesis's numbers appear to: with the plate zeroed, trial 2151 would be -1.05 % instead of -0.3 %.";
    }
    if (strcmp(table, "3.9") == 0) {
        return "Model 5 with gravity on the oblique trial 60lb (5.6 m/s down, 2.6 m/s across). The thesis's force curves survive only in lost Figures 3.33/3.35; section 3.9 quotes a 0.11 m vertical deformation.";
    }
    if (strcmp(table, "3.8") == 0) {
        return "Polynomial horizontal model (section 3.8.1, 12 kg horizontal mass) on 60lb, acting while the impactor is in vertical contact. The thesis quotes a 0.06 m simulated horizontal deformation (section 3.8.2); its force curve is the lost Figure 3.34.";
    }
    return "";
}

int mat_tables_compute(mt_set *set, ini_doc *models, ini_doc *tables)
{
    int ok = 1;
    ok &= vertical_tables(set, models, tables);
    ok &= oblique_60lb(set, models, tables);
    ok &= fig_tests(set, models, tables, set->fig, set->fig_limits);
    return ok && models->errors == 0 && tables->errors == 0;
}
