/*
 * tools/dev/long_run.c — the measurement behind core/README.md's "limit of that margin":
 * one landing run for 0.3 s in fixed point at a given step, optionally with one
 * range-stop stiffness changed. Build like step_stability.c; run:
 *   build/long_run TRIAL MODEL DT_S [K_NM_PER_DEG JOINT_INDEX]
 */
#include <stdio.h>
#include <stdlib.h>
#include "host/model/gm_load.h"
#include "host/model/gm_run.h"
#include "host/model/touchdown.h"
#include "host/model/gm_summary.h"
static void cb(void *c, const gm_sample *s) { gm_summary_add(c, s); }
int main(int argc, char **argv)
{
    gm_spec s; gm_trial_refs r; gm_summary sm; gm_run_info info;
    gm_load(NULL, argv[1], atoi(argv[2]), &s, &r); gm_touchdown_d(&s);
    s.dt_s = atof(argv[3]);
    if (argc > 5) s.limit_k_nm_per_deg[atoi(argv[5])] = atof(argv[4]);
    gm_summary_init(&sm); gm_run_q(&s, 0.3, cb, &sm, &info);
    printf("%s m%s dt %s: num flags %x events %u, peak VGRF %.0f\n", argv[1], argv[2], argv[3], info.num_flags, info.num_events, sm.v[GQ_PEAK_VGRF]);
    return 0;
}
