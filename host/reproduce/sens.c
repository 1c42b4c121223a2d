/*
 * sens.c — sensitivity of the evaluated landings (model 3, front and
 * back somersault) to ±10 % of each mat and gymnast parameter: % change
 * of the peak VGRF and of the peak bone torque (the larger of the shank and
 * thigh peaks). The mat part is the landing counterpart of Table 3.19
 * (which varied the mat alone under the drop-test impactor).
 *
 * Each parameter is a double inside gm_spec, named by its offset; the
 * touchdown state is recomputed after each change (segment lengths and
 * masses move the CoM and the angular momentum).
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "host/opt/jobs.h"
#include "repro.h"
#include "host/model/touchdown.h"

typedef struct sens_param {
    const char *name;
    const char *group;
    size_t offset;
} sens_param;

#define SEG(s, label)                                                                                              \
    { label " mass", "gymnast", offsetof(gm_spec, s.mass_kg) },                                                    \
    { label " inertia", "gymnast", offsetof(gm_spec, s.inertia_kgm2) },                                           \
    { label " length", "gymnast", offsetof(gm_spec, s.length_m) }
#define WOB(s, label)                                                                                              \
    { label " soft-tissue mass", "gymnast", offsetof(gm_spec, s.mass_kg) },                                        \
    { label " soft-tissue stiffness", "gymnast", offsetof(gm_spec, s.stiffness_n_per_m3) },                        \
    { label " soft-tissue damping", "gymnast", offsetof(gm_spec, s.damping_ns_per_m) }
#define MUS(i, label)                                                                                              \
    { label " T0", "gymnast", offsetof(gm_spec, mus[i].fn.t0_nm) },                                                \
    { label " SEC stiffness", "gymnast", offsetof(gm_spec, mus[i].sec_lin_n_per_m) }

static const sens_param params[] = {
    { "mat top layer stiffness", "mat", offsetof(gm_spec, mat.stiffness_n_per_m[2]) },
    { "mat top layer damping", "mat", offsetof(gm_spec, mat.damping[2]) },
    { "mat middle layer stiffness", "mat", offsetof(gm_spec, mat.stiffness_n_per_m[1]) },
    { "mat middle layer damping", "mat", offsetof(gm_spec, mat.damping[1]) },
    { "mat bottom layer stiffness", "mat", offsetof(gm_spec, mat.stiffness_n_per_m[0]) },
    { "mat bottom layer damping", "mat", offsetof(gm_spec, mat.damping[0]) },
    { "mat lower layer mass", "mat", offsetof(gm_spec, mat.layer_mass_kg[0]) },
    { "mat upper layer mass", "mat", offsetof(gm_spec, mat.layer_mass_kg[1]) },
    { "mat horizontal stiffness", "mat", offsetof(gm_spec, mat.horiz_k1) },
    { "mat horizontal damping", "mat", offsetof(gm_spec, mat.horiz_damping) },
    SEG(toes, "toes"), SEG(foot, "foot"), SEG(shank, "shank"), SEG(thigh, "thigh"), SEG(trunk, "head+trunk"),
    SEG(upper_arm, "upper arm"), SEG(forearm, "forearm+hand"),
    WOB(wob_shank, "shank"), WOB(wob_thigh, "thigh"), WOB(wob_trunk, "trunk"),
    { "MP joint stiffness", "gymnast", offsetof(gm_spec, mp_stiffness_nm_per_rad) },
    { "MP joint damping", "gymnast", offsetof(gm_spec, mp_damping_nms_per_rad) },
    MUS(0, "ankle extensor"), MUS(1, "ankle flexor"), MUS(2, "knee extensor"), MUS(3, "knee flexor"),
    MUS(4, "hip extensor"), MUS(5, "hip flexor"),
    { "shoulder extensor T0", "gymnast", offsetof(gm_spec, mus[6].fn.t0_nm) },
    { "shoulder flexor T0", "gymnast", offsetof(gm_spec, mus[7].fn.t0_nm) },
    { "ankle moment arm", "gymnast", offsetof(gm_spec, mus[0].moment_arm_m) },
    { "knee extensor moment arm", "gymnast", offsetof(gm_spec, mus[2].moment_arm_m) },
    { "hip extensor moment arm", "gymnast", offsetof(gm_spec, mus[4].moment_arm_m) },
};
#define N_PARAMS ((int)(sizeof params / sizeof params[0]))

typedef struct sens_ctx {
    repro_state *st;
} sens_ctx;

static double peak_bone(const landing_eval *le)
{
    double s = le->sum.v[GQ_PEAK_SHANK_T], t = le->sum.v[GQ_PEAK_THIGH_T];
    return s > t ? s : t;
}

static void sens_job(void *vctx, int job)
{
    sens_ctx *c = vctx;
    repro_sens_row *row = &c->st->sens[job];
    const sens_param *p = &params[job];
    int k, sgn;
    snprintf(row->name, sizeof row->name, "%s", p->name);
    snprintf(row->group, sizeof row->group, "%s", p->group);
    for (k = 0; k < REPRO_CH6_SKILLS; ++k) {
        const repro_fit *ev = &c->st->eval[2][repro_ch6_trial[k]];
        const double base_vgrf = ev->best.sum.v[GQ_PEAK_VGRF];
        const double base_bone = peak_bone(&ev->best);
        for (sgn = 0; sgn < 2; ++sgn) {
            gm_spec s = ev->best_spec;
            unsigned char *field = (unsigned char *)&s + p->offset;
            double v;
            landing_eval le;
            memcpy(&v, field, sizeof v); /* the double at that offset, without a pointer cast */
            if (k == 0 && sgn == 0) {
                row->base_value = v;
            }
            v *= sgn ? 1.1 : 0.9;
            memcpy(field, &v, sizeof v);
            gm_touchdown_d(&s);
            landing_run(&s, 0, &ev->refs, &le, NULL);
            if (le.info.num_flags != 0u) {
                row->failed = 1;
            }
            row->d_vgrf_pct[k][sgn] = repro_pct_diff(le.sum.v[GQ_PEAK_VGRF], base_vgrf);
            row->d_bone_pct[k][sgn] = repro_pct_diff(peak_bone(&le), base_bone);
        }
    }
}

int repro_sens_run(repro_state *st)
{
    sens_ctx c;
    c.st = st;
    st->n_sens = N_PARAMS < REPRO_MAX_SENS ? N_PARAMS : REPRO_MAX_SENS;
    jobs_run(st->n_sens, st->o.threads, sens_job, &c);
    return 0;
}

void repro_write_sens(FILE *md, const repro_state *st)
{
    int i, k;
    double worst_v = 0.0, worst_b = 0.0;
    const char *wv = "", *wb = "";
    fprintf(md, "## Sensitivity — ±10 %% of each mat and gymnast parameter (model 3, evaluated landings)\n\n");
    fprintf(md, "%% change of the peak vertical GRF and of the peak bone torque (larger of shank and thigh) for "
                "−10 %% / +10 %% of one parameter, the rest as evaluated; touchdown recomputed. Table 3.19 of the "
                "thesis did this for the mat alone under the drop-test impactor (peak force +5.4 %% / −5.7 %% for "
                "±10 %% of the spring parameters): see Chapter 3 above for ours of that table. %.1f s.\n\n",
            st->sens_wall_s);
    fprintf(md, "| parameter | group | value | front VGRF −10%% | front VGRF +10%% | front bone −10%% | front bone +10%% | "
                "back VGRF −10%% | back VGRF +10%% | back bone −10%% | back bone +10%% |\n"
                "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (i = 0; i < st->n_sens; ++i) {
        const repro_sens_row *r = &st->sens[i];
        fprintf(md, "| %s%s | %s | %.4g |", r->name, r->failed ? " (saturated)" : "", r->group, r->base_value);
        for (k = 0; k < REPRO_CH6_SKILLS; ++k) {
            fprintf(md, " %+.2f | %+.2f | %+.2f | %+.2f |", r->d_vgrf_pct[k][0], r->d_vgrf_pct[k][1],
                    r->d_bone_pct[k][0], r->d_bone_pct[k][1]);
            if (fabs(r->d_vgrf_pct[k][0]) > worst_v) { worst_v = fabs(r->d_vgrf_pct[k][0]); wv = r->name; }
            if (fabs(r->d_vgrf_pct[k][1]) > worst_v) { worst_v = fabs(r->d_vgrf_pct[k][1]); wv = r->name; }
            if (fabs(r->d_bone_pct[k][0]) > worst_b) { worst_b = fabs(r->d_bone_pct[k][0]); wb = r->name; }
            if (fabs(r->d_bone_pct[k][1]) > worst_b) { worst_b = fabs(r->d_bone_pct[k][1]); wb = r->name; }
        }
        fprintf(md, "\n");
    }
    fprintf(md, "\nLargest effect on the peak VGRF: %s (%.1f %%); on the peak bone torque: %s (%.1f %%).\n\n", wv, worst_v,
            wb, worst_b);
}
