/*
 * gen_gm.c — generates build/gen/target/gen_gm.inc: the const gm_model of
 * each vault landing (four trials × actuator models 1, 2, 3) as Q32.32
 * initializers for tests/target/scn_gm.c, and each landing's step count.
 *
 * usage: gen_gm OUT.inc [DATA_ROOT]   (DATA_ROOT holds data/, default ".")
 *
 * The model is built exactly as `landing simulate` builds it: gm_load (the
 * data), gm_touchdown_d (the touchdown state), gm_build_q (the bridge,
 * host/model/gm_build.c, which runs gm_model_derive). The step count is the one
 * gm_run_q takes for the trial's default duration. As a self-check the
 * generator then runs each landing twice on the host — through gm_run_q,
 * as the harness does, and step by step on the generated model — and
 * fails unless both give the same final state hash, and unless the
 * target's hash function (tests/target/gm_fields.h lm_gm_state_hash) agrees with
 * host/model/gm_build.c's gm_state_hash on it.
 */
#include <stdio.h>
#include <string.h>

#include "core/gm.h"
#include "host/model/gm_load.h"
#include "host/model/gm_run.h"
#include "host/model/gm_build.h"
#include "host/model/touchdown.h"
#include "tests/target/gm_fields.h"
#include "modelgen.h"

/* the scenario id (a C identifier) of each trial, and its data name */
static const char *const trial_names[] = GM_TRIAL_NAMES;
static const char *const trial_ids[] = { "back_somersault", "front_somersault", "handspring", "tsukahara" };
#define N_TRIALS ((int)(sizeof trial_names / sizeof trial_names[0]))

static gm_model model;
static gm_data data;

static void upper(char *dst, size_t size, const char *src)
{
    size_t i;
    for (i = 0; i + 1 < size && src[i] != '\0'; ++i) {
        dst[i] = (src[i] >= 'a' && src[i] <= 'z') ? (char)(src[i] - 'a' + 'A') : src[i];
    }
    dst[i] = '\0';
}

/* one landing: emit its model and step count; 0 on success */
static int one(FILE *out, const char *root, int t, int m)
{
    gm_spec spec;
    gm_trial_refs refs;
    gm_run_info info;
    char id[64];
    char id_uc[64];
    char name[96];
    long k;
    uint64_t h_table;
    uint64_t h_host;
    if (gm_load(root, trial_names[t], m, &spec, &refs) != 0) {
        fprintf(stderr, "gen_gm: %s model %d: errors in the data\n", trial_names[t], m);
        return 1;
    }
    gm_touchdown_d(&spec);
    memset(&info, 0, sizeof info);
    /* the harness's run: steps and final hash as `landing simulate` has them */
    gm_run_q(&spec, spec.td.duration_s, NULL, NULL, &info);
    gm_build_q(&spec, &model);
    gm_init(&model, &data);
    for (k = 0; k < info.steps; ++k) {
        gm_step(&model, &data);
    }
    h_table = lm_gm_state_hash(&data);
    h_host = gm_state_hash(&data);
    if (h_table != h_host || h_host != info.state_hash) {
        fprintf(stderr,
                "gen_gm: %s model %d: final state hashes disagree: gm_run_q %016llx, step by step %016llx, "
                "lm_gm_state_hash %016llx (tests/target/gm_fields.h out of step with host/model/gm_build.c?)\n",
                trial_names[t], m, (unsigned long long)info.state_hash, (unsigned long long)h_host,
                (unsigned long long)h_table);
        return 1;
    }
    snprintf(id, sizeof id, "%s_m%d", trial_ids[t], m);
    upper(id_uc, sizeof id_uc, id);
    fprintf(out, "\n/* %s, model %d: %ld steps of %.6g s (%.6g s); host final state hash %016llx */\n",
            trial_names[t], m, info.steps, spec.dt_s, spec.td.duration_s, (unsigned long long)info.state_hash);
    snprintf(name, sizeof name, "gen_gm_%s_model", id);
    if (mg_emit_struct(out, "gm_model", name, &model, sizeof model, gm_model_fields,
                       LM_N_FIELDS(gm_model_fields)) != 0) {
        return 1;
    }
    fprintf(out, "#define GEN_GM_%s_STEPS %ldu\n", id_uc, info.steps);
    return 0;
}

int main(int argc, char **argv)
{
    const char *root = (argc > 2) ? argv[2] : ".";
    FILE *out;
    int errors = 0;
    int t;
    int m;
    if (argc < 2) {
        fprintf(stderr, "usage: gen_gm OUT.inc [DATA_ROOT]\n");
        return 2;
    }
    out = fopen(argv[1], "w");
    if (out == NULL) {
        perror(argv[1]);
        return 1;
    }
    mg_emit_banner(out, "tests/target/tools/gen_gm.c", "data/gymnast/{body,muscles,model}.ini and data/trials/NAME.ini");
    for (t = 0; t < N_TRIALS; ++t) {
        for (m = 1; m <= 3; ++m) {
            errors += one(out, root, t, m);
        }
    }
    if (fclose(out) != 0) {
        errors++;
    }
    if (errors != 0) {
        fprintf(stderr, "gen_gm: %d error(s)\n", errors);
        remove(argv[1]);
        return 1;
    }
    return 0;
}
