/*
 * cmd_simulate.c — `landing simulate`: one vault landing with model 1, 2
 * or 3, its summary beside the thesis's values, and the full time history.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "gm_load.h"
#include "gm_summary.h"
#include "invariants.h"
#include "sim_gm.h"
#include "sim_touchdown.h"

/* the quantities the summary prints, in order (the first 15 are the
 * issue's required set) */
static const int shown[] = {
    GQ_PEAK_VGRF, GQ_TIME_PEAK_VGRF, GQ_PEAK_HGRF, GQ_MAX_DEF_V, GQ_MAX_DEF_H, GQ_END_VY, GQ_END_VX,
    GQ_MIN_ANKLE, GQ_MIN_KNEE, GQ_MIN_HIP, GQ_PEAK_ANKLE_JRF, GQ_PEAK_KNEE_JRF, GQ_PEAK_HIP_JRF,
    GQ_PEAK_SHANK_T, GQ_PEAK_THIGH_T, GQ_TIME_PEAK_HGRF, GQ_PEAK_FOOT_MAT, GQ_END_VGRF,
    GQ_PEAK_ANKLE_EXT_F, GQ_PEAK_KNEE_EXT_F, GQ_PEAK_HIP_EXT_F, GQ_MEAN_WOBBLE_SHANK, GQ_MEAN_WOBBLE_THIGH,
    GQ_MAX_WOBBLE_TRUNK
};
#define N_SHOWN ((int)(sizeof shown / sizeof shown[0]))

typedef struct sim_ctx {
    gm_summary summary;
    gm_invariants inv;
    FILE *trace;
    int trace_error;
} sim_ctx;

static void trace_header(FILE *f)
{
    fprintf(f, "t_s,grf_vert_n,grf_horiz_n,mat_def_vert_m,mat_def_horiz_m,foot_mat_force_n,"
               "ankle_deg,knee_deg,hip_deg,shoulder_deg,mp_deg,trunk_deg,com_x_m,com_y_m,com_vx_mps,com_vy_mps,"
               "jrf_ankle_n,jrf_knee_n,jrf_hip_n,shank_torque_nm,thigh_torque_nm,"
               "f_ankle_ext_n,f_ankle_flex_n,f_knee_ext_n,f_knee_flex_n,f_hip_ext_n,f_hip_flex_n,f_sh_ext_n,f_sh_flex_n,"
               "tau_ankle_nm,tau_knee_nm,tau_hip_nm,tau_shoulder_nm,"
               "act_ankle_ext,act_ankle_flex,act_knee_ext,act_knee_flex,act_hip_ext,act_hip_flex,act_sh_ext,act_sh_flex,"
               "wobble_shank_m,wobble_thigh_m,wobble_trunk_m,energy_kinetic_j,energy_potential_j,energy_elastic_j,"
               "energy_total_j,contact_bits,model_flags,num_flags,"
               "angular_momentum_kgm2ps,torque_com_ext_nm,power_active_w,power_passive_w,energy_reanchor_j\n");
}

static void on_sample(void *vctx, const gm_sample *s)
{
    sim_ctx *c = vctx;
    int i;
    gm_summary_add(&c->summary, s);
    gm_inv_add(&c->inv, s);
    if (c->trace == NULL) {
        return;
    }
    fprintf(c->trace, "%.5f,%.3f,%.3f,%.6f,%.6f,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.6f,%.6f,%.5f,%.5f,%.2f,%.2f,%.2f,%.3f,%.3f",
            s->t_s, s->grf_vert_n, s->grf_horiz_n, s->mat_def_vert_m, s->mat_def_horiz_m, s->foot_mat_force_n,
            s->joint_deg[0], s->joint_deg[1], s->joint_deg[2], s->joint_deg[3], s->mp_deg, s->trunk_deg, s->com_m[0],
            s->com_m[1], s->com_vel_mps[0], s->com_vel_mps[1], s->jrf_n[0], s->jrf_n[1], s->jrf_n[2],
            s->bone_torque_nm[0], s->bone_torque_nm[1]);
    for (i = 0; i < 8; ++i) {
        fprintf(c->trace, ",%.2f", s->muscle_force_n[i]);
    }
    for (i = 0; i < 4; ++i) {
        fprintf(c->trace, ",%.3f", s->joint_torque_nm[i]);
    }
    for (i = 0; i < 8; ++i) {
        fprintf(c->trace, ",%.4f", s->activation[i]);
    }
    if (fprintf(c->trace, ",%.6f,%.6f,%.6f,%.3f,%.3f,%.3f,%.3f,%d,%u,%u,%.5f,%.4f,%.3f,%.3f,%.6f\n", s->wobble_disp_m[0],
                s->wobble_disp_m[1], s->wobble_disp_m[2], s->energy_kinetic_j, s->energy_potential_j,
                s->energy_elastic_j, s->energy_kinetic_j + s->energy_potential_j + s->energy_elastic_j,
                s->contact_bits, s->flags, s->num_flags, s->angular_momentum_kgm2ps, s->torque_com_ext_nm,
                s->power_active_w, s->power_passive_w, s->energy_reanchor_j) < 0) {
        c->trace_error = 1;
    }
}

static void help(void)
{
    printf("usage: landing simulate --trial NAME|FILE --model 1|2|3 [--format md|csv] [--trace FILE]\n"
           "                        [--number fixed|double] [--duration S] [--data DIR] [--check-invariants]\n\n"
           "Simulates one vault landing (NAME: back-somersault, front-somersault, handspring,\n"
           "tsukahara, or the path of a trial .ini file) with thesis model 1 (torque generators),\n"
           "2 (contractile + rotational series elastic component) or 3 (lumped linear muscles),\n"
           "driven by the thesis's own activation parameters (Appendix K), and prints a summary\n"
           "beside the thesis's values for that skill and model and what was measured.\n\n"
           "  --format md     Markdown (default); csv: quantity,thesis,ours\n"
           "  --trace FILE    write every step's outputs as CSV: the state at t and the forces,\n"
           "                  torques and powers that acted over [t, t + dt] (Runge-Kutta means)\n"
           "  --number T      fixed (default, the product) or double (the reference)\n"
           "  --duration S    simulated time (default: the trial's, 0.1 s)\n"
           "  --data DIR      read DIR/data/... instead of the embedded copy of data/\n"
           "  --check-invariants  instead of the summary, the worst residual of each invariant\n"
           "                  (impulse = change of momentum per axis, angular impulse about the CoM\n"
           "                  = change of H, energy balance with muscle and passive work); exit 1\n"
           "                  if one exceeds its tolerance\n");
}

static void print_value(char *buf, size_t n, int has, double v)
{
    if (has) {
        snprintf(buf, n, "%.4g", v);
    } else {
        snprintf(buf, n, "-");
    }
}

int cmd_simulate(int argc, char **argv)
{
    static const struct option opts[] = {
        { "trial", required_argument, NULL, 't' }, { "model", required_argument, NULL, 'm' },
        { "format", required_argument, NULL, 'f' }, { "trace", required_argument, NULL, 'o' },
        { "number", required_argument, NULL, 'n' }, { "duration", required_argument, NULL, 'u' },
        { "data", required_argument, NULL, 'd' }, { "help", no_argument, NULL, 'h' },
        { "check-invariants", no_argument, NULL, 'i' },
        { NULL, 0, NULL, 0 } };
    const char *trial = NULL;
    const char *format = "md";
    const char *trace_path = NULL;
    const char *data_root = NULL;
    int use_double = 0;
    int check_invariants = 0;
    int model = 0;
    double duration = -1.0;
    int opt;
    gm_spec spec;
    gm_trial_refs refs;
    sim_ctx ctx;
    gm_run_info info;
    int q;
    int i;
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        char *end = NULL;
        switch (opt) {
        case 't': trial = optarg; break;
        case 'm':
            model = (int)strtol(optarg, &end, 10);
            if (end == optarg || *end != '\0' || model < 1 || model > 3) {
                return cli_usage_error("simulate", "--model must be 1, 2 or 3, not '%s'", optarg);
            }
            break;
        case 'f':
            format = optarg;
            if (strcmp(format, "md") != 0 && strcmp(format, "csv") != 0) {
                return cli_usage_error("simulate", "--format must be md or csv, not '%s'", optarg);
            }
            break;
        case 'o': trace_path = optarg; break;
        case 'n':
            if (strcmp(optarg, "fixed") != 0 && strcmp(optarg, "double") != 0) {
                return cli_usage_error("simulate", "--number must be fixed or double, not '%s'", optarg);
            }
            use_double = strcmp(optarg, "double") == 0;
            break;
        case 'u':
            duration = strtod(optarg, &end);
            if (end == optarg || *end != '\0' || !(duration > 0.0) || duration > 10.0) {
                return cli_usage_error("simulate", "--duration must be a number of seconds in (0, 10], not '%s'", optarg);
            }
            break;
        case 'd': data_root = optarg; break;
        case 'i': check_invariants = 1; break;
        case 'h': help(); return CLI_OK;
        default: return cli_usage_error("simulate", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc) {
        return cli_usage_error("simulate", "unexpected argument '%s'", argv[optind]);
    }
    if (trial == NULL || model == 0) {
        return cli_usage_error("simulate", "--trial and --model are required");
    }
    if (gm_load(data_root, trial, model, &spec, &refs) != 0) {
        fprintf(stderr, "landing simulate: errors in the data; nothing simulated\n");
        return CLI_FAIL;
    }
    gm_touchdown_d(&spec);
    if (duration < 0.0) {
        duration = spec.td.duration_s;
    }
    memset(&ctx, 0, sizeof ctx);
    gm_summary_init(&ctx.summary);
    gm_inv_init(&ctx.inv, &spec);
    if (trace_path != NULL) {
        ctx.trace = fopen(trace_path, "w");
        if (ctx.trace == NULL) {
            perror(trace_path);
            return CLI_FAIL;
        }
        trace_header(ctx.trace);
    }
    if (use_double) {
        gm_run_d(&spec, duration, on_sample, &ctx, &info);
    } else {
        gm_run_q(&spec, duration, on_sample, &ctx, &info);
    }
    if (ctx.trace != NULL && (fclose(ctx.trace) != 0 || ctx.trace_error)) {
        fprintf(stderr, "landing simulate: error writing %s\n", trace_path);
        return CLI_FAIL;
    }
    if (check_invariants) {
        printf("# %s, model %d (%s build): invariants\n\n", spec.td.name, model, use_double ? "double" : "fixed-point");
        gm_inv_print(stdout, &ctx.inv);
        return gm_inv_ok(&ctx.inv) ? CLI_OK : CLI_FAIL;
    }
    if (strcmp(format, "csv") == 0) {
        printf("quantity,thesis,ours\n");
        for (i = 0; i < N_SHOWN; ++i) {
            q = shown[i];
            if (refs.thesis[model].has[q]) {
                printf("%s,%.6g,%.6g\n", gm_quantity_names[q], refs.thesis[model].v[q], ctx.summary.v[q]);
            } else {
                printf("%s,,%.6g\n", gm_quantity_names[q], ctx.summary.v[q]);
            }
        }
    } else {
        const double deg = 180.0 / 3.14159265358979323846;
        printf("# %s, model %d (%s build)\n\n", spec.td.name, model, use_double ? "double" : "fixed-point");
        printf("Touchdown (Tables 4.18-4.20): %.2f m/s down, %.2f m/s %s. Estimated (not in the text): trunk "
               "%.1f deg from the vertical (CoM over the MP joint), whole-body angular momentum 0 -> common "
               "rotation %.1f deg/s. Duration %.3f s, dt %.2g s, %ld steps.\n\n",
               spec.td.v_down_mps, spec.td.v_horiz_mps, spec.td.travel_forward ? "forward" : "backward",
               90.0 - spec.q0[6] * deg, spec.qd0[6] * deg, duration, spec.dt_s, info.steps);
        printf("| quantity | thesis (model %d) | measured | ours | ours vs thesis %% |\n|---|---:|---:|---:|---:|\n", model);
        for (i = 0; i < N_SHOWN; ++i) {
            char th[32];
            char me[32];
            char df[32] = "-";
            q = shown[i];
            print_value(th, sizeof th, refs.thesis[model].has[q], refs.thesis[model].v[q]);
            print_value(me, sizeof me, refs.measured.has[q], refs.measured.v[q]);
            if (refs.thesis[model].has[q] && refs.thesis[model].v[q] != 0.0) {
                snprintf(df, sizeof df, "%+.1f", 100.0 * (ctx.summary.v[q] - refs.thesis[model].v[q]) /
                                                     fabs(refs.thesis[model].v[q]));
            }
            printf("| %s | %s | %s | %.4g | %s |\n", gm_quantity_labels[q], th, me, ctx.summary.v[q], df);
        }
        printf("\nFlags: model 0x%x (1 muscle solve residual, 2 foot slip, 8 singular mass matrix), "
               "fixed-point 0x%x (%u saturating events). State hash %016llx.\n",
               info.model_flags, info.num_flags, info.num_events, (unsigned long long)info.state_hash);
    }
    return CLI_OK;
}
