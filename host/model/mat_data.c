/*
 * mat_data.c — [model.*] sections → drop_spec. See mat_data.h.
 */
#include "mat_data.h"
#include "mat_step.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const spring_laws[] = { "hunt_crossley", "kelvin_voigt", NULL };
static const char *const horiz_laws[] = { "none", "linear", "poly", NULL };

int mat_data_read_model(ini_doc *doc, const char *section, drop_spec *spec, mat_model_info *info)
{
    int errors_before = doc->errors;
    double n_springs = 0.0;
    int i;
    char key[INI_NAME_MAX];
    memset(spec, 0, sizeof *spec);
    memset(info, 0, sizeof *info);
    snprintf(spec->name, sizeof spec->name, "%s", section);
    ini_get_string(doc, section, "title", 1, info->title, sizeof info->title);
    ini_get_string(doc, section, "table", 1, info->table, sizeof info->table);
    ini_get_number(doc, section, "impactor_mass_kg", 1, 0.1, 1000.0, &spec->impactor_mass_kg);
    ini_get_number(doc, section, "gravity_mps2", 1, 0.0, 20.0, &spec->gravity_mps2);
    ini_get_number(doc, section, "dt_s", 1, 1e-7, 1e-3, &spec->dt_s);
    ini_get_number(doc, section, "reported_offset_n", 0, 0.0, 1e5, &spec->reported_offset_n);
    ini_get_number(doc, section, "effective_mat_mass_kg", 0, 0.0, 100.0, &spec->effective_mat_mass_kg);
    {
        static const char *const yes_no[] = { "no", "yes", NULL };
        spec->plate_zeroed = 1;
        ini_get_enum(doc, section, "plate_zeroed", 0, yes_no, &spec->plate_zeroed);
    }
    if (ini_get_number(doc, section, "springs", 1, 1.0, (double)DROP_MAX_SPRINGS, &n_springs)) {
        if (n_springs != floor(n_springs)) {
            const ini_entry *e = ini_find(doc, section, "springs");
            ini_error(doc, e ? e->line : 0, "'springs' must be a whole number, got %g", n_springs);
            n_springs = 0.0;
        }
    }
    spec->n_springs = (int)n_springs;
    for (i = 0; i < spec->n_springs; ++i) {
        snprintf(key, sizeof key, "spring.%d.law", i);
        ini_get_enum(doc, section, key, 1, spring_laws, &spec->law[i]);
        snprintf(key, sizeof key, "spring.%d.stiffness_n_per_m", i);
        ini_get_number(doc, section, key, 1, 1.0, 1e9, &spec->stiffness_n_per_m[i]);
        snprintf(key, sizeof key, "spring.%d.damping", i);
        ini_get_number(doc, section, key, 1, 0.0, 1e7, &spec->damping[i]);
        if (i < spec->n_springs - 1) {
            snprintf(key, sizeof key, "layer.%d.mass_kg", i);
            ini_get_number(doc, section, key, 1, 0.01, 1000.0, &spec->layer_mass_kg[i]);
        }
    }
    spec->horiz_law = 0;
    if (ini_find(doc, section, "horizontal.law") != NULL) {
        ini_get_enum(doc, section, "horizontal.law", 1, horiz_laws, &spec->horiz_law);
        if (spec->horiz_law != 0) {
            ini_get_number(doc, section, "horizontal.k1", 1, 0.0, 1e9, &spec->horiz_k1);
            ini_get_number(doc, section, "horizontal.k2", spec->horiz_law == 2, 0.0, 2e9, &spec->horiz_k2);
            ini_get_number(doc, section, "horizontal.k3", spec->horiz_law == 2, 0.0, 2e9, &spec->horiz_k3);
            ini_get_number(doc, section, "horizontal.damping", 1, 0.0, 1e7, &spec->horiz_damping);
            ini_get_number(doc, section, "horizontal.mass_kg", 0, 0.1, 1000.0, &spec->horiz_mass_kg);
        }
    }
    spec->t_max_s = 0.15;
    if (doc->errors == errors_before) {
        mat_step_ini_check(doc, section, spec->n_springs, spec->law, spec->stiffness_n_per_m, spec->damping,
                           spec->layer_mass_kg, spec->dt_s, MAT_STEP_EULER);
    }
    ini_report_unused(doc, section);
    return doc->errors == errors_before;
}
