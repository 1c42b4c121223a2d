/*
 * cmd_simulate.c — `landing simulate`: one vault landing with model 1, 2
 * or 3, its summary beside the thesis's values, and the full time history.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "host/model/gm_load.h"
#include "host/model/gm_summary.h"
#include "host/model/invariants.h"
#include "host/model/gm_run.h"
#include "host/model/touchdown.h"
#include "host/io/landing_export.h"
#include "host/reproduce/landing_eval.h"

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
    io_landing *opensim;  /* --opensim: the landing kept for OpenSim files, else NULL */
} sim_ctx;

/* the trace: every output of core/gm_output_list.h, then the total energy
 * and the flags */
#define COLUMN(name, column, format) fputs(first ? column : "," column, f), first = 0;
#define COLUMNS(name, count, columns, format) fputs(first ? columns : "," columns, f), first = 0;

static void trace_header(FILE *f)
{
    int first = 1; /* no comma before the first column */
    GM_OUTPUT_LIST(COLUMN, COLUMNS)
    fputs(",energy_total_j,model_flags,num_flags\n", f);
}

#define VALUE(name, column, format) n += (first ? 0 : fputc(',', f) == EOF) + (fprintf(f, format, s->name) < 0), first = 0;
#define VALUES(name, count, columns, format)                                                                   \
    for (i = 0; i < (count); ++i) {                                                                          \
        n += (first ? 0 : fputc(',', f) == EOF) + (fprintf(f, format, s->name[i]) < 0), first = 0;          \
    }

static int trace_row(FILE *f, const gm_sample *s)
{
    int first = 1;
    int n = 0;
    int i;
    GM_OUTPUT_LIST(VALUE, VALUES)
    n += fprintf(f, ",%.3f,%u,%u\n", s->energy_kinetic_j + s->energy_potential_j + s->energy_elastic_j, s->flags,
                 s->num_flags) < 0;
    return n == 0 ? 0 : -1;
}

static void on_sample(void *vctx, const gm_sample *s)
{
    sim_ctx *c = vctx;
    gm_summary_add(&c->summary, s);
    gm_inv_add(&c->inv, s);
    if (c->opensim != NULL) {
        io_landing_add(c->opensim, s);
    }
    if (c->trace != NULL && trace_row(c->trace, s) != 0) {
        c->trace_error = 1;
    }
}

/* The thesis column: the model's printed value (Appendix K, Tables 5.3,
 * 5.6-5.8, 6.1, 6.2 via the trial data), and for the times of the peaks,
 * which the thesis prints only for the measurement its fits matched, Table
 * 4.21's. */
static int thesis_has(const gm_trial_refs *r, int model, int q)
{
    if (r->thesis[model].has[q]) {
        return 1;
    }
    return (q == GQ_TIME_PEAK_VGRF || q == GQ_TIME_PEAK_HGRF) && r->measured.has[q];
}

static double thesis_value(const gm_trial_refs *r, int model, int q)
{
    return r->thesis[model].has[q] ? r->thesis[model].v[q] : r->measured.v[q];
}

/* rows beyond the summary: the score (Table 5.3) and the bone
 * deformations (Table 5.8) */
#define N_EXTRA 3
static const char *const extra_names[N_EXTRA] = { "score_pct", "max_shank_deformation_cm", "max_thigh_deformation_cm" };

typedef struct extra_rows {
    int has_thesis[N_EXTRA];
    double thesis[N_EXTRA];
    double ours[N_EXTRA];
} extra_rows;

static void extra_rows_compute(const gm_spec *spec, const gm_trial_refs *refs, int model, int use_double,
                               const gm_summary *sum, extra_rows *x)
{
    landing_eval le;
    double sxy = 0.0, sxx = 0.0, cm_per_nm;
    int m, b;
    memset(x, 0, sizeof *x);
    /* ours: the peak-and-timing evaluation score of landing_eval.h (eq. 5.1
     * needs the measured time histories, lost with the figures) */
    landing_run(spec, use_double, refs, &le, NULL);
    x->ours[0] = le.eval_score;
    x->has_thesis[0] = refs->thesis_score_pct[model] >= 0.0;
    x->thesis[0] = refs->thesis_score_pct[model];
    /* Table 5.8 from Table 5.7 by the thesis's linear load-strain relation:
     * its cm per N m, least squares over this skill's Table 5.7/5.8 rows */
    for (m = 1; m <= 3; ++m) {
        for (b = 0; b < 2; ++b) {
            int q = GQ_PEAK_SHANK_T + b;
            double d = refs->thesis_bone_def_cm[m][b];
            if (refs->thesis[m].has[q] && isfinite(d)) {
                sxy += refs->thesis[m].v[q] * d;
                sxx += refs->thesis[m].v[q] * refs->thesis[m].v[q];
            }
        }
    }
    cm_per_nm = sxx > 0.0 ? sxy / sxx : NAN;
    for (b = 0; b < 2; ++b) {
        double d = refs->thesis_bone_def_cm[model][b];
        x->ours[1 + b] = sum->v[GQ_PEAK_SHANK_T + b] * cm_per_nm;
        x->has_thesis[1 + b] = isfinite(d);
        x->thesis[1 + b] = d;
    }
}


static void help(void)
{
    printf("usage: landing simulate --trial NAME|FILE --model 1|2|3 [--format md|csv] [--trace FILE]\n"
           "                        [--number fixed|double] [--duration S] [--data DIR] [--check-invariants]\n"
           "                        [--opensim PREFIX]\n\n"
           "Simulates one vault landing (NAME: back-somersault, front-somersault, handspring,\n"
           "tsukahara, or the path of a trial .ini file) with thesis model 1 (torque generators),\n"
           "2 (contractile + rotational series elastic component) or 3 (lumped linear muscles),\n"
           "driven by the thesis's own activation parameters (Appendix K), and prints a summary\n"
           "beside the thesis's values for that skill and model and what was measured.\n\n"
           "  --format md     Markdown (default); csv: quantity,thesis,ours (thesis: the value the\n"
           "                  thesis prints for its model; for the times of the peaks, Table 4.21's\n"
           "                  measured ones; score_pct ours is the peak-and-timing score; the bone\n"
           "                  deformations are our torques times Table 5.8/5.7's cm per N m)\n"
           "  --trace FILE    write every step's outputs as CSV: the state at t and the forces,\n"
           "                  torques and powers that acted over [t, t + dt] (Runge-Kutta means)\n"
           "  --opensim PREFIX  also write OpenSim files: PREFIX_kinematics.mot (joint angles in\n"
           "                  degrees), PREFIX_grf.mot (external loads), and the same as .csv\n"
           "                  (docs/OPENSIM.md: how to load them, the coordinate names)\n"
           "  --number T      fixed (default, the product) or double (the reference)\n"
           "  --duration S    simulated time (default: the trial's, 0.1 s)\n"
           "  --data DIR      read DIR/data/... instead of the embedded copy of data/\n"
           "  --check-invariants  instead of the summary, the worst residual of each invariant\n"
           "                  (impulse = change of momentum per axis, angular impulse about the CoM\n"
           "                  = change of H, energy balance with muscle and passive work); exit 1\n"
           "                  if one exceeds its tolerance\n");
}

static int write_opensim(io_landing *l, const char *prefix, const char *trial, int model)
{
    char name[160];
    char err[700];
    int r;
    snprintf(name, sizeof name, "landing simulate %s model %d", trial, model);
    r = io_landing_write(l, prefix, name, err, sizeof err);
    io_landing_free(l);
    if (r != 0) {
        fprintf(stderr, "landing simulate: %s\n", err);
    }
    return r;
}

static void print_value(char *buf, size_t n, int has, double v)
{
    if (has) {
        snprintf(buf, n, "%.4g", v);
    } else {
        snprintf(buf, n, "-");
    }
}

typedef struct sim_args {
    const char *trial;
    const char *format;
    const char *trace_path;
    const char *data_root;
    const char *opensim_prefix;
    int use_double;
    int check_invariants;
    int model;
    double duration;
} sim_args;

/* the options; returns CLI_OK, CLI_USAGE, or -1 after --help */
static int parse_args(int argc, char **argv, sim_args *a)
{
    static const struct option opts[] = {
        { "trial", required_argument, NULL, 't' }, { "model", required_argument, NULL, 'm' },
        { "format", required_argument, NULL, 'f' }, { "trace", required_argument, NULL, 'o' },
        { "number", required_argument, NULL, 'n' }, { "duration", required_argument, NULL, 'u' },
        { "data", required_argument, NULL, 'd' }, { "help", no_argument, NULL, 'h' },
        { "opensim", required_argument, NULL, 'O' }, { "check-invariants", no_argument, NULL, 'i' },
        { NULL, 0, NULL, 0 } };
    int opt;
    memset(a, 0, sizeof *a);
    a->format = "md";
    a->duration = -1.0;
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (opt) {
        case 't': a->trial = optarg; break;
        case 'm':
            if (cli_arg_int("simulate", "--model", optarg, 1, 3, &a->model) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'f':
            a->format = optarg;
            if (strcmp(a->format, "md") != 0 && strcmp(a->format, "csv") != 0) {
                return cli_usage_error("simulate", "--format must be md or csv, not '%s'", optarg);
            }
            break;
        case 'o': a->trace_path = optarg; break;
        case 'n':
            if (strcmp(optarg, "fixed") != 0 && strcmp(optarg, "double") != 0) {
                return cli_usage_error("simulate", "--number must be fixed or double, not '%s'", optarg);
            }
            a->use_double = strcmp(optarg, "double") == 0;
            break;
        case 'u':
            if (cli_arg_real("simulate", "--duration", optarg, (cli_range){ 0.0, 10.0, 1, 0, "s" }, &a->duration) !=
                CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'd': a->data_root = optarg; break;
        case 'O': a->opensim_prefix = optarg; break;
        case 'i': a->check_invariants = 1; break;
        case 'h': help(); return -1;
        default: return cli_usage_error("simulate", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc) {
        return cli_usage_error("simulate", "unexpected argument '%s'", argv[optind]);
    }
    if (a->trial == NULL || a->model == 0) {
        return cli_usage_error("simulate", "--trial and --model are required");
    }
    return CLI_OK;
}

static void print_csv(const gm_spec *spec, const gm_trial_refs *refs, const sim_args *a, const sim_ctx *ctx)
{
    extra_rows x;
    int model = a->model;
    int i;
    extra_rows_compute(spec, refs, model, a->use_double, &ctx->summary, &x);
    printf("quantity,thesis,ours\n");
    for (i = 0; i < N_SHOWN; ++i) {
        int q = shown[i];
        if (thesis_has(refs, model, q)) {
            printf("%s,%.6g,%.6g\n", gm_quantity_names[q], thesis_value(refs, model, q), ctx->summary.v[q]);
        } else {
            printf("%s,,%.6g\n", gm_quantity_names[q], ctx->summary.v[q]);
        }
    }
    for (i = 0; i < N_EXTRA; ++i) {
        if (x.has_thesis[i]) {
            printf("%s,%.6g,%.6g\n", extra_names[i], x.thesis[i], x.ours[i]);
        } else {
            printf("%s,,%.6g\n", extra_names[i], x.ours[i]);
        }
    }
}

static void print_md(const gm_spec *spec, const gm_trial_refs *refs, const sim_args *a, double duration,
                     const sim_ctx *ctx, const gm_run_info *info)
{
    const double deg = 180.0 / 3.14159265358979323846;
    int model = a->model;
    int i;
    printf("# %s, model %d (%s build)\n\n", spec->td.name, model, a->use_double ? "double" : "fixed-point");
    printf("Touchdown (Tables 4.18-4.20): %.2f m/s down, %.2f m/s %s. Lost with Figure 4.28 (the data's "
           "values, identified by `landing identify` or estimated, see the trial file): CoM %.3f m ahead of the "
           "MP joint -> trunk %.1f deg from the vertical, sole pitched %.1f deg; whole-body angular momentum "
           "%.1f kg m^2/s -> common rotation %.1f deg/s; MP rate %.0f deg/s. Duration %.3f s, dt %.2g s, %ld "
           "steps.\n\n",
           spec->td.v_down_mps, spec->td.v_horiz_mps, spec->td.travel_forward ? "forward" : "backward",
           spec->td.com_ahead_of_mp_m, 90.0 - spec->q0[6] * deg, -spec->q0[3] * deg, spec->td.angular_momentum_kgm2ps,
           spec->qd0[6] * deg, spec->td.mp_dps, duration, spec->dt_s, info->steps);
    printf("| quantity | thesis (model %d) | measured | ours | ours vs thesis %% |\n|---|---:|---:|---:|---:|\n", model);
    for (i = 0; i < N_SHOWN; ++i) {
        char th[32];
        char me[32];
        char df[32] = "-";
        int q = shown[i];
        print_value(th, sizeof th, refs->thesis[model].has[q], refs->thesis[model].v[q]);
        print_value(me, sizeof me, refs->measured.has[q], refs->measured.v[q]);
        if (refs->thesis[model].has[q] && refs->thesis[model].v[q] != 0.0) {
            snprintf(df, sizeof df, "%+.1f", 100.0 * (ctx->summary.v[q] - refs->thesis[model].v[q]) /
                                                 fabs(refs->thesis[model].v[q]));
        }
        printf("| %s | %s | %s | %.4g | %s |\n", gm_quantity_labels[q], th, me, ctx->summary.v[q], df);
    }
    printf("\nFlags: model 0x%x (1 muscle solve residual, 2 foot slip, 8 singular mass matrix), "
           "fixed-point 0x%x (%u saturating events). State hash %016llx.\n",
           info->model_flags, info->num_flags, info->num_events, (unsigned long long)info->state_hash);
}

/* The model has contact only under the foot: a knee, hip, shoulder or
 * elbow below the mat's undeformed surface is a fall through the mat, not a
 * landing, and the summary's numbers are of that (a touchdown posture
 * outside what the trial data can give, for instance). Said in words; the
 * numbers are still printed, since they are what the model did. */
static void body_below_surface_note(FILE *f, const char *prefix, const gm_summary *s)
{
    if (!gm_summary_body_below_surface(s)) {
        return;
    }
    fprintf(f,
            "%sthe %s went %.3f m below the mat's undeformed surface (at t = %.4f s). The model has contact only "
            "under the foot, so this is a fall through the mat, not a landing it models: read the numbers as "
            "those of a failed landing, and check the touchdown posture.\n",
            prefix, gm_body_point_names[s->lowest_body_point], -s->lowest_body_y_m, s->lowest_body_t_s);
}

int cmd_simulate(int argc, char **argv)
{
    static io_landing exported;
    static gm_spec spec;
    sim_args a;
    gm_trial_refs refs;
    sim_ctx ctx;
    gm_run_info info;
    double duration;
    int rc = parse_args(argc, argv, &a);
    if (rc != CLI_OK) {
        return rc < 0 ? CLI_OK : rc;
    }
    if (gm_load(a.data_root, a.trial, a.model, &spec, &refs) != 0) {
        fprintf(stderr, "landing simulate: errors in the data; nothing simulated\n");
        return CLI_FAIL;
    }
    gm_touchdown_d(&spec);
    duration = a.duration < 0.0 ? spec.td.duration_s : a.duration;
    memset(&ctx, 0, sizeof ctx);
    gm_summary_init(&ctx.summary);
    gm_inv_init(&ctx.inv, &spec);
    if (a.trace_path != NULL) {
        ctx.trace = fopen(a.trace_path, "w");
        if (ctx.trace == NULL) {
            perror(a.trace_path);
            return CLI_FAIL;
        }
        trace_header(ctx.trace);
    }
    if (a.opensim_prefix != NULL) {
        io_landing_init(&exported);
        exported.horiz_sign = spec.td.travel_forward ? 1.0 : -1.0;
        ctx.opensim = &exported;
    }
    if (a.use_double) {
        gm_run_heights_d(&spec, duration, on_sample, &ctx, &info);
    } else {
        gm_run_heights_q(&spec, duration, on_sample, &ctx, &info);
    }
    if (a.opensim_prefix != NULL && write_opensim(&exported, a.opensim_prefix, spec.td.name, a.model) != 0) {
        return CLI_FAIL;
    }
    if (ctx.trace != NULL && (fclose(ctx.trace) != 0 || ctx.trace_error)) {
        fprintf(stderr, "landing simulate: error writing %s\n", a.trace_path);
        return CLI_FAIL;
    }
    if (a.check_invariants) {
        printf("# %s, model %d (%s build): invariants\n\n", spec.td.name, a.model,
               a.use_double ? "double" : "fixed-point");
        gm_inv_print(stdout, &ctx.inv);
        return gm_inv_ok(&ctx.inv) ? CLI_OK : CLI_FAIL;
    }
    body_below_surface_note(stderr, "landing simulate: warning: ", &ctx.summary);
    if (strcmp(a.format, "csv") == 0) {
        print_csv(&spec, &refs, &a, &ctx);
    } else {
        print_md(&spec, &refs, &a, duration, &ctx, &info);
        body_below_surface_note(stdout, "\n**Not a landing:** ", &ctx.summary);
    }
    return CLI_OK;
}
