/*
 * gen_drop.c — generates build/gen/target/gen_drop.inc: the drop models and
 * velocities of tests/target/scn_drop.c as Q32.32 initializers (modelgen.h).
 *
 * usage: gen_drop OUT.inc [DATA_ROOT]   (DATA_ROOT holds data/, default ".")
 *
 * The spec -> drop_model conversion is the host runner's own
 * (drop_spec_to_model, host/model/drop_run.c, linked from libcore_q), so a model
 * generated here has exactly the bits the host harness runs with.
 */
#include <stdio.h>
#include <string.h>

#include "core/drop.h"
#include "host/model/data_src.h"
#include "host/model/drop_model_conv.h"
#include "host/model/mat_data.h"
#include "tests/target/drop_fields.h"
#include "modelgen.h"

#define MODELS_INI "data/mat/ch3-models.ini"
#define TABLES_INI "data/thesis/ch3-tables.ini"

typedef struct drop_job {
    const char *id;          /* C identifier stem: gen_<id>_model, GEN_<ID>_V_* */
    const char *model;       /* [model.*] section of MODELS_INI */
    const char *trial;       /* section of TABLES_INI with the velocities */
    const char *v_down_key;
    const char *v_horiz_key; /* NULL: 0 */
} drop_job;

static const drop_job jobs[] = {
    { "drop_m4", "model.4", "trial.1541", "velocity_mps", NULL },
    { "drop_m5_oblique", "model.5", "oblique.60lb", "vertical_velocity_mps", "horizontal_velocity_mps" },
};

static void upper(char *dst, size_t size, const char *src)
{
    size_t i;
    for (i = 0; i + 1 < size && src[i] != '\0'; ++i) {
        dst[i] = (src[i] >= 'a' && src[i] <= 'z') ? (char)(src[i] - 'a' + 'A') : src[i];
    }
    dst[i] = '\0';
}

int main(int argc, char **argv)
{
    const char *root = (argc > 2) ? argv[2] : ".";
    ini_doc models;
    ini_doc tables;
    FILE *out;
    size_t j;
    int errors = 0;
    if (argc < 2) {
        fprintf(stderr, "usage: gen_drop OUT.inc [DATA_ROOT]\n");
        return 2;
    }
    errors += data_load(&models, root, MODELS_INI);
    errors += data_load(&tables, root, TABLES_INI);
    if (errors != 0) {
        return 1;
    }
    out = fopen(argv[1], "w");
    if (out == NULL) {
        perror(argv[1]);
        return 1;
    }
    mg_emit_banner(out, "tests/target/tools/gen_drop.c", MODELS_INI " and " TABLES_INI);
    for (j = 0; j < sizeof jobs / sizeof jobs[0]; ++j) {
        const drop_job *jb = &jobs[j];
        drop_spec spec;
        mat_model_info info;
        drop_model m;
        double v_down = 0.0;
        double v_horiz = 0.0;
        char name[96];
        char id_uc[64];
        if (!mat_data_read_model(&models, jb->model, &spec, &info) ||
            !ini_get_number(&tables, jb->trial, jb->v_down_key, 1, 0.1, 20.0, &v_down) ||
            (jb->v_horiz_key != NULL &&
             !ini_get_number(&tables, jb->trial, jb->v_horiz_key, 1, -20.0, 20.0, &v_horiz))) {
            errors++;
            continue;
        }
        drop_spec_to_model(&spec, &m);
        upper(id_uc, sizeof id_uc, jb->id);
        fprintf(out, "\n/* %s: [%s] \"%s\"; velocities from [%s] */\n", jb->id, jb->model, info.title,
                jb->trial);
        snprintf(name, sizeof name, "gen_%s_model", jb->id);
        if (mg_emit_struct(out, "drop_model", name, &m, sizeof m, drop_model_fields,
                           LM_N_FIELDS(drop_model_fields)) != 0) {
            errors++;
        }
        snprintf(name, sizeof name, "GEN_%s_V_DOWN_MPS", id_uc);
        mg_emit_real_define(out, name, r_from_double(v_down));
        snprintf(name, sizeof name, "GEN_%s_V_HORIZ_MPS", id_uc);
        mg_emit_real_define(out, name, r_from_double(v_horiz));
    }
    ini_free(&models);
    ini_free(&tables);
    if (fclose(out) != 0) {
        errors++;
    }
    if (errors != 0) {
        fprintf(stderr, "gen_drop: %d error(s)\n", errors);
        remove(argv[1]);
        return 1;
    }
    return 0;
}
