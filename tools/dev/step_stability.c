/*
 * tools/dev/step_stability.c — the measurement behind core/README.md's stability table:
 * runs a landing (double build) at steps from dt/2 to 8 dt and compares the
 * peak VGRF with a run at dt/8. Build: cc -std=c99 -O2 -D_DEFAULT_SOURCE -I.
 *   tools/dev/step_stability.c build/libhost.a build/libcore_q.a build/libcore_d.a
 *   build/libfx.a -lm -lpthread -o build/step_stability; run: build/step_stability TRIAL MODEL
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "host/model/gm_load.h"
#include "host/model/gm_run.h"
#include "host/model/touchdown.h"
#include "host/model/gm_summary.h"
static void cb(void *c, const gm_sample *s) { gm_summary_add(c, s); }
int main(int argc, char **argv)
{
    const char *trial = argv[1]; int model = atoi(argv[2]);
    gm_spec s; gm_trial_refs r; gm_summary ref;
    gm_load(NULL, trial, model, &s, &r); gm_touchdown_d(&s);
    double dt0 = s.dt_s;
    s.dt_s = dt0 / 8; gm_summary_init(&ref); gm_run_d(&s, 0.1, cb, &ref, NULL);
    for (double f = 0.5; f <= 8.0; f *= 1.1892) {
        gm_summary sm; gm_run_info info;
        s.dt_s = dt0 * f; gm_summary_init(&sm);
        gm_run_d(&s, 0.1, cb, &sm, &info);
        printf("dt %.3f ms: peak VGRF %.1f (ref %.1f, %+.3f%%) knee %.2f flags %x num %x\n", s.dt_s*1e3, sm.v[GQ_PEAK_VGRF], ref.v[GQ_PEAK_VGRF], 100*(sm.v[GQ_PEAK_VGRF]/ref.v[GQ_PEAK_VGRF]-1), sm.v[GQ_MIN_KNEE], info.model_flags, info.num_flags);
    }
    return 0;
}
