/*
 * opensim_landing.c — see opensim_landing.h.
 */
#include "opensim_landing.h"

#include <stdio.h>

#include "host/io/landing_export.h"
#include "host/model/gm_load.h"
#include "host/model/gm_run.h"
#include "host/model/touchdown.h"

static void on_sample(void *ctx, const gm_sample *s)
{
    io_landing_add(ctx, s);
}

int cli_export_spec(const char *cmd, const gm_spec *spec, const char *name, const char *prefix)
{
    io_landing l;
    char err[800];
    int r;
    io_landing_init(&l);
    l.horiz_sign = spec->td.travel_forward ? 1.0 : -1.0;
    gm_run_q(spec, spec->td.duration_s, on_sample, &l, NULL);
    r = io_landing_write(&l, prefix, name, err, sizeof err);
    io_landing_free(&l);
    if (r != 0) {
        fprintf(stderr, "landing %s: %s\n", cmd, err);
    }
    return r;
}

int cli_export_landing(const char *cmd, const char *data_root, const char *trial, int model, const char *prefix)
{
    static gm_spec spec;
    gm_trial_refs refs;
    char name[160];
    if (gm_load(data_root, trial, model, &spec, &refs) != 0) {
        fprintf(stderr, "landing %s: %s: errors in the data; not exported\n", cmd, trial);
        return -1;
    }
    gm_touchdown_d(&spec);
    snprintf(name, sizeof name, "landing %s %s model %d", cmd, trial, model);
    return cli_export_spec(cmd, &spec, name, prefix);
}
