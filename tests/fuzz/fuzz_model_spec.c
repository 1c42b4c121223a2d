/*
 * fuzz_model_spec.c — libFuzzer target: model-spec files
 * (host/diagnose/model_spec.c) and the effect arguments of the command line.
 * Invariants: a spec read without errors holds at most MS_MAX_OVERRIDES
 * overrides and TM_MAX_USES effects, each with its line; one that builds
 * without errors has every override inside the range its data file allows
 * and finite model values; an effect argument accepted has every parameter
 * inside its bounds.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "host/diagnose/model_spec.h"
#include "fuzz_quiet.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_uses(const model_spec *s)
{
    int i;
    int k;
    if (s->n_uses < 0 || s->n_uses > TM_MAX_USES || s->n_overrides < 0 || s->n_overrides > MS_MAX_OVERRIDES) {
        abort();
    }
    for (i = 0; i < s->n_uses; ++i) {
        for (k = 0; k < s->use[i].def->n_params; ++k) {
            const effect_param *p = &s->use[i].def->param[k];
            if (!(s->use[i].p[k] >= p->lo && s->use[i].p[k] <= p->hi)) {
                abort();
            }
        }
    }
}

static void check_built(const trial_model *tm)
{
    int i;
    if (tm->kind == EFFECT_LANDING) {
        for (i = 0; i < tm->gm.mat.n_springs; ++i) {
            if (!(tm->gm.mat.stiffness_n_per_m[i] >= 1.0 && tm->gm.mat.stiffness_n_per_m[i] <= 1e9) ||
                !(tm->gm.mat.damping[i] >= 0.0 && tm->gm.mat.damping[i] <= 1e7)) {
                abort();
            }
        }
        for (i = 0; i < GM_SPEC_NM; ++i) {
            if (!(tm->gm.mus[i].fn.t0_nm >= 0.1 && tm->gm.mus[i].fn.t0_nm <= 5000.0)) {
                abort();
            }
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static model_spec s;
    static trial_model tm;
    char path[96];
    char arg[256];
    char err[256];
    fuzz_quiet_begin();
    if (fuzz_write_file(data, size, ".spec.ini", path, sizeof path) != NULL && model_spec_read(path, &s) == 0) {
        check_uses(&s);
        /* effects may change the model on purpose (a t0 factor): the ranges hold for overrides alone */
        if (model_spec_build(&s, &tm) == 0 && s.n_uses == 0) {
            check_built(&tm);
        }
    }
    /* the same bytes as a command-line effect argument ("id=p1,p2") */
    memcpy(arg, data, size < sizeof arg - 1 ? size : sizeof arg - 1);
    arg[size < sizeof arg - 1 ? size : sizeof arg - 1] = '\0';
    model_spec_default_landing(&s, "handspring", 3);
    if (model_spec_add_arg(&s, arg, err, sizeof err)) {
        check_uses(&s);
    }
    fuzz_quiet_end();
    return 0;
}
