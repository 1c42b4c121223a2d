/*
 * cmd_bench.c — `landing bench`: how fast, and how constant in cost, a step
 * of the gymnast–mat model is on this host, per actuator model and number
 * type, over the four vault landings (each for its trial's default
 * duration, as `landing simulate` runs it).
 *
 * Numbers (one row per model × number):
 *   sim_s_per_wall_s        simulated seconds per wall second: the four
 *                           landings run back to back through gm_run_q/_d
 *                           (model build, init and every step; no per-step
 *                           callback), timed with CLOCK_MONOTONIC; the best
 *                           (fastest) of --repeats runs, since the machine
 *                           is shared and noise only ever adds time
 *   insn_per_step           mean x86-64 instructions (callgrind Ir) of one
 *                           gm_step over all steps of the four landings
 *   insn_step_max_over_min  max/min of those per-step counts
 *
 * The instruction counts come from running this command once more, as a
 * child (--callgrind-child), under callgrind with collection inside
 * gm_step_q / gm_step_d only and one profile part per step
 * (bench_callgrind.h). Without valgrind the columns are NA (stderr says
 * why). Exact Cortex-M4 counts are `make bench-insn` (qemu plugin).
 */
#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench_callgrind.h"
#include "args.h"
#include "cli.h"
#include "host/model/gm_load.h"
#include "host/model/gm_run.h"
#include "host/model/touchdown.h"
#include "hal/clock.h"

#define N_TRIALS 4
#define N_MODELS 3

typedef long (*run_fn)(const gm_spec *, double, gm_sample_fn, void *, gm_run_info *);

typedef struct bench_row {
    int model;
    int use_double;
    double sim_s;          /* simulated seconds of one run of the four landings */
    long steps;            /* steps of one run */
    double best_wall_s;    /* fastest run */
    int have_insn;
    double insn_mean;
    unsigned long long insn_min, insn_max;
    int min_trial, max_trial; /* which landing (index into trial_names) and step */
    long min_step, max_step;
} bench_row;

static const char *const trial_names[N_TRIALS] = GM_TRIAL_NAMES;

static void help(void)
{
    printf("usage: landing bench [--format text|csv] [--repeats N] [--model 1|2|3] [--number fixed|double]\n"
           "                     [--no-callgrind] [--data DIR]\n\n"
           "Speed and per-step cost of the gymnast-mat model on this host, per actuator model and\n"
           "number type, over the four vault landings (back-somersault, front-somersault,\n"
           "handspring, tsukahara), each for its trial's default duration as 'landing simulate'.\n\n"
           "Columns (--format csv: model,number,sim_s_per_wall_s,insn_per_step,insn_step_max_over_min):\n"
           "  sim_s_per_wall_s        simulated s per wall s: the four landings back to back through\n"
           "                          gm_run_q / gm_run_d (build, init, steps; no callback), wall time\n"
           "                          by CLOCK_MONOTONIC, the BEST of --repeats runs (default 10)\n"
           "  insn_per_step           mean x86-64 instructions per gm_step, all steps of the four\n"
           "                          landings: callgrind Ir, this command re-run under\n"
           "                          valgrind --tool=callgrind --toggle-collect=gm_step_q|_d\n"
           "                          --dump-before=gm_step_q|_d (one profile part per step)\n"
           "  insn_step_max_over_min  max / min of those per-step counts (the deterministic-time claim)\n"
           "Without valgrind (or with --no-callgrind) the two insn columns are NA; stderr says why.\n"
           "Exact Cortex-M4/M3 instruction counts per step (qemu TCG plugin) are 'make bench-insn'.\n\n"
           "  --format F      text (default) or csv\n"
           "  --repeats N     timed runs per row, best kept (1..1000, default 10)\n"
           "  --model M       only this model (default 1, 2 and 3)\n"
           "  --number T      only fixed (the product) or double (the reference)\n"
           "  --no-callgrind  skip the instruction counts\n"
           "  --data DIR      read DIR/data/... instead of the embedded copy of data/\n");
}

static int load_specs(const char *data_root, int model, gm_spec specs[N_TRIALS])
{
    int t;
    for (t = 0; t < N_TRIALS; ++t) {
        gm_trial_refs refs;
        if (gm_load(data_root, trial_names[t], model, &specs[t], &refs) != 0) {
            fprintf(stderr, "landing bench: errors in the data for %s, model %d\n", trial_names[t], model);
            return 1;
        }
        gm_touchdown_d(&specs[t]);
    }
    return 0;
}

/* one run of the four landings; returns its steps, the simulated time in
 * *sim_s (steps × dt) and each landing's steps in steps_out (may be NULL) */
static long run_all(run_fn run, const gm_spec specs[N_TRIALS], long steps_out[N_TRIALS], double *sim_s)
{
    long total = 0;
    int t;
    *sim_s = 0.0;
    for (t = 0; t < N_TRIALS; ++t) {
        gm_run_info info;
        run(&specs[t], specs[t].td.duration_s, NULL, NULL, &info);
        if (steps_out != NULL) {
            steps_out[t] = info.steps;
        }
        total += info.steps;
        *sim_s += (double)info.steps * specs[t].dt_s;
    }
    return total;
}

/* the child under callgrind: run the four landings once, print their steps */
static int callgrind_child(const char *data_root, int model, int use_double)
{
    gm_spec specs[N_TRIALS];
    long steps[N_TRIALS];
    double sim_s;
    int t;
    if (load_specs(data_root, model, specs) != 0) {
        return CLI_FAIL;
    }
    run_all(use_double ? gm_run_d : gm_run_q, specs, steps, &sim_s);
    for (t = 0; t < N_TRIALS; ++t) {
        printf("steps %ld\n", steps[t]);
    }
    return CLI_OK;
}

/* Per-step Ir of one row: this program re-run as a callgrind child (see
 * bench_callgrind.h). Returns 1 with the row's insn fields filled, or 0
 * (why on stderr). */
static int measure_insn(const char *valgrind, const char *data_root, bench_row *row)
{
    char self[4096];
    char model_s[8];
    char what[64];
    char *argv[12];
    int n = 0;
    bench_cg_result r;
    ssize_t n_self = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n_self <= 0) {
        fprintf(stderr, "landing bench: cannot find this program (/proc/self/exe): %s\n", strerror(errno));
        return 0;
    }
    self[n_self] = '\0';
    snprintf(model_s, sizeof model_s, "%d", row->model);
    snprintf(what, sizeof what, "landing bench: model %d %s", row->model, row->use_double ? "double" : "fixed");
    argv[n++] = self;
    argv[n++] = "bench";
    argv[n++] = "--callgrind-child";
    argv[n++] = "--model";
    argv[n++] = model_s;
    argv[n++] = "--number";
    argv[n++] = row->use_double ? "double" : "fixed";
    if (data_root != NULL) {
        argv[n++] = "--data";
        argv[n++] = (char *)data_root;
    }
    argv[n] = NULL;
    if (!bench_cg_measure(valgrind, row->use_double ? "gm_step_d" : "gm_step_q", argv, what, &r)) {
        return 0;
    }
    row->have_insn = 1;
    row->insn_mean = r.mean;
    row->insn_min = r.min;
    row->insn_max = r.max;
    row->min_trial = r.min_run;
    row->max_trial = r.max_run;
    row->min_step = r.min_call;
    row->max_step = r.max_call;
    return 1;
}

/* v with `decimals` decimals, or NA */
static void print_na_or(char *buf, size_t n, int have, int decimals, double v)
{
    if (have) {
        snprintf(buf, n, "%.*f", decimals, v);
    } else {
        snprintf(buf, n, "NA");
    }
}

typedef struct bench_opts {
    const char *format;     /* "text" or "csv" */
    const char *data_root;  /* NULL: the embedded copy of data/ */
    int repeats;            /* timed runs per row, best kept */
    int only_model;         /* 0 all */
    int only_number;        /* -1 both, 0 fixed, 1 double */
    int no_callgrind;
    int child;              /* --callgrind-child */
} bench_opts;

/* one option of getopt's; CLI_OK, CLI_USAGE, or -1 for --help */
static int bench_opt(int opt, const char *arg, const char *bad, bench_opts *o)
{
    switch (opt) {
    case 'f':
        o->format = arg;
        if (strcmp(o->format, "text") != 0 && strcmp(o->format, "csv") != 0) {
            return cli_usage_error("bench", "--format must be text or csv, not '%s'", arg);
        }
        return CLI_OK;
    case 'r':
        return cli_arg_int("bench", "--repeats", arg, 1, 1000, &o->repeats) != CLI_OK ? CLI_USAGE : CLI_OK;
    case 'm':
        return cli_arg_int("bench", "--model", arg, 1, 3, &o->only_model) != CLI_OK ? CLI_USAGE : CLI_OK;
    case 'n':
        if (strcmp(arg, "fixed") != 0 && strcmp(arg, "double") != 0) {
            return cli_usage_error("bench", "--number must be fixed or double, not '%s'", arg);
        }
        o->only_number = strcmp(arg, "double") == 0;
        return CLI_OK;
    case 'c': o->no_callgrind = 1; return CLI_OK;
    case 'd': o->data_root = arg; return CLI_OK;
    case 'C': o->child = 1; return CLI_OK;
    case 'h': help(); return -1;
    default: return cli_usage_error("bench", "unknown or incomplete option '%s'", bad);
    }
}

static int parse_opts(int argc, char **argv, bench_opts *o)
{
    static const struct option opts[] = {
        { "format", required_argument, NULL, 'f' }, { "repeats", required_argument, NULL, 'r' },
        { "model", required_argument, NULL, 'm' }, { "number", required_argument, NULL, 'n' },
        { "no-callgrind", no_argument, NULL, 'c' }, { "data", required_argument, NULL, 'd' },
        { "callgrind-child", no_argument, NULL, 'C' }, { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 } };
    int opt;
    memset(o, 0, sizeof *o);
    o->format = "text";
    o->repeats = 10;
    o->only_number = -1;
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        int r = bench_opt(opt, optarg, argv[optind - 1], o);
        if (r != CLI_OK) {
            return r;
        }
    }
    if (optind < argc) {
        return cli_usage_error("bench", "unexpected argument '%s'", argv[optind]);
    }
    return CLI_OK;
}

/* valgrind's path into valgrind[n] unless --no-callgrind; 1 found, 0 not (stderr says why) */
static int find_valgrind(const bench_opts *o, char *valgrind, size_t n)
{
    int have_valgrind = !o->no_callgrind && bench_cg_find_valgrind(valgrind, n);
    if (o->no_callgrind) {
        fprintf(stderr, "landing bench: --no-callgrind: instruction counts not measured (NA)\n");
    } else if (!have_valgrind) {
        fprintf(stderr, "landing bench: valgrind not found on PATH (tools/deps.sh installs it): "
                        "instruction counts NA\n");
    }
    return have_valgrind;
}

/* r's speed: the fastest of `repeats` runs of the four landings */
static void time_row(run_fn run, const gm_spec specs[N_TRIALS], int repeats, bench_row *r)
{
    int k;
    for (k = 0; k < repeats; ++k) {
        double t0 = clock_mono_s();
        long steps = run_all(run, specs, NULL, &r->sim_s);
        double dt = clock_mono_s() - t0;
        if (k == 0 || dt < r->best_wall_s) {
            r->best_wall_s = dt;
        }
        r->steps = steps;
    }
}

/* every row o asks for into rows (*n_rows of them), timed and, with valgrind
 * (non-NULL), counted; CLI_OK or CLI_FAIL (data errors, said) */
static int measure_rows(const bench_opts *o, const char *valgrind, bench_row rows[N_MODELS * 2], int *n_rows)
{
    int i;
    *n_rows = 0;
    for (i = 1; i <= N_MODELS; ++i) {
        gm_spec specs[N_TRIALS];
        int nb;
        if (o->only_model != 0 && i != o->only_model) {
            continue;
        }
        if (load_specs(o->data_root, i, specs) != 0) {
            return CLI_FAIL;
        }
        for (nb = 0; nb <= 1; ++nb) {
            bench_row *r = &rows[*n_rows];
            if (o->only_number >= 0 && nb != o->only_number) {
                continue;
            }
            memset(r, 0, sizeof *r);
            r->model = i;
            r->use_double = nb;
            time_row(nb ? gm_run_d : gm_run_q, specs, o->repeats, r);
            if (valgrind != NULL) {
                measure_insn(valgrind, o->data_root, r);
            }
            (*n_rows)++;
        }
    }
    return CLI_OK;
}

static void print_header(const bench_opts *o)
{
    if (strcmp(o->format, "csv") == 0) {
        printf("model,number,sim_s_per_wall_s,insn_per_step,insn_step_max_over_min\n");
    } else {
        printf("# landing bench: four landings per row, each for its trial's default duration\n"
               "# speed: best of %d runs (CLOCK_MONOTONIC); insn: callgrind Ir per gm_step (x86-64)\n\n",
               o->repeats);
        printf("%-5s %-6s %6s %8s %12s %12s %11s %11s %10s  %s\n", "model", "number", "steps", "sim_s",
               "best_wall_s", "sim_s/wall_s", "insn/step", "insn_min", "max/min", "worst step (max)");
    }
}

static void print_row(const bench_opts *o, const bench_row *r)
{
    char speed[32], mean[32], ratio[32];
    snprintf(speed, sizeof speed, "%.2f", r->sim_s / r->best_wall_s);
    print_na_or(mean, sizeof mean, r->have_insn, 1, r->insn_mean);
    print_na_or(ratio, sizeof ratio, r->have_insn, 4, r->have_insn ? (double)r->insn_max / (double)r->insn_min : 0.0);
    if (strcmp(o->format, "csv") == 0) {
        printf("%d,%s,%s,%s,%s\n", r->model, r->use_double ? "double" : "fixed", speed, mean, ratio);
    } else {
        char mn[32];
        char worst[96] = "NA";
        print_na_or(mn, sizeof mn, r->have_insn, 0, (double)r->insn_min);
        if (r->have_insn) {
            snprintf(worst, sizeof worst, "%s step %ld (%llu); min: %s step %ld", trial_names[r->max_trial],
                     r->max_step, r->insn_max, trial_names[r->min_trial], r->min_step);
        }
        printf("%-5d %-6s %6ld %8.3f %12.6f %12s %11s %11s %10s  %s\n", r->model, r->use_double ? "double" : "fixed",
               r->steps, r->sim_s, r->best_wall_s, speed, mean, mn, ratio, worst);
    }
}

int cmd_bench(int argc, char **argv)
{
    bench_opts o;
    char valgrind[4096];
    bench_row rows[N_MODELS * 2];
    int n_rows = 0;
    int i;
    int rc = parse_opts(argc, argv, &o);
    if (rc != CLI_OK) {
        return rc < 0 ? CLI_OK : rc;
    }
    if (o.child) {
        if (o.only_model == 0 || o.only_number < 0) {
            return cli_usage_error("bench", "--callgrind-child needs --model and --number");
        }
        return callgrind_child(o.data_root, o.only_model, o.only_number);
    }
    if (measure_rows(&o, find_valgrind(&o, valgrind, sizeof valgrind) ? valgrind : NULL, rows, &n_rows) != CLI_OK) {
        return CLI_FAIL;
    }
    print_header(&o);
    for (i = 0; i < n_rows; ++i) {
        print_row(&o, &rows[i]);
    }
    return CLI_OK;
}
