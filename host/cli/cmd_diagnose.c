/*
 * cmd_diagnose.c — `landing diagnose`: find what the model is missing from
 * recorded trials (diag.h), or run the hidden-effect self-test
 * (host/diagnose/selftest.c).
 */
#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "args.h"
#include "cli.h"
#include "host/diagnose/diag.h"
#include "host/diagnose/selftest.h"
#include "host/diagnose/sizes.h"
#include "host/diagnose/setup.h"
#include "diag_export.h"

static void help(void)
{
    printf("usage: landing diagnose --trial LOG [--trial LOG]... [--base SPEC] [--out DIR]\n"
           "                        [--window S] [--fit-base KNOB,...] [--materiality K]\n"
           "                        [--rounds N] [--threads N] [--no-heldout]\n"
           "       landing diagnose --self-test [--full] [--format md|csv] [--cases N] [--threads N]\n"
           "       landing diagnose --list | --effect-sizes\n\n"
           "Compares the base model with recorded trials (candump -l logs with their LOG.ini\n"
           "sidecars), says where and how they disagree, fits every candidate effect of the\n"
           "library to all trials together, and adds the one that pays for itself (BIC, more\n"
           "than K x the noise floor, and a held-out check when there are several trials);\n"
           "then repeats. Writes a report (stdout) and, with --out DIR, the extended model\n"
           "spec (DIR/extended.ini) and SVG overlays of each trial.\n\n"
           "  --base SPEC       the base model (model spec file); default: the data trial the\n"
           "                    sidecar names, actuator model 3\n"
           "  --window S        compared time after touchdown (default: the spec's, 0.1 s)\n"
           "  --fit-base LIST   base knobs refitted with every candidate (activation_scale,\n"
           "                    mat_stiffness_scale; default none)\n"
           "  --materiality K   an effect must close K x the noise floor (default 1.5)\n"
           "  --rounds N        add at most N effects (default 3)\n"
           "  --self-test       the hidden-effect matrix (reduced; --full for every seed)\n"
           "  --format csv      self-test: the CSV table only\n"
           "  --list            the effect library\n"
           "  --effect-sizes    each effect's size against the noise floor over its self-test range\n"
           "  --keep DIR        self-test: keep the synthesised trials and each case's report in DIR\n"
           "  --only TEXT       self-test: only the rows whose name contains TEXT\n"
           "  --opensim DIR     also write, per trial, the measured ground reaction and the base and\n"
           "                    extended models' landings as OpenSim .mot files and CSV (docs/OPENSIM.md)\n\n"
           "A trial without EMG frames (force plate only) is read as complete; the EMG comparison\n"
           "is then skipped and the report says so.\n");
}

static void list_effects(void)
{
    int i;
    int k;
    printf("| effect | what | parameters (fit range; self-test range) | thesis |\n|---|---|---|---|\n");
    for (i = 0; i < effect_count; ++i) {
        const effect_def *d = effect_table[i];
        printf("| %s", d->name);
        if (d->n_variants > 0) {
            printf(" (");
            for (k = 0; k < d->n_variants; ++k) {
                printf("%s%s", k ? ", " : ":", d->variant[k]);
            }
            printf(")");
        }
        printf(" | %s: %s | ", d->title, d->physics);
        for (k = 0; k < d->n_params; ++k) {
            const effect_param *p = &d->param[k];
            printf("%s%s %g..%g; %g..%g", k ? "; " : "", p->name, p->lo, p->hi, p->hidden_lo, p->hidden_hi);
        }
        printf(" | %s |\n", d->thesis_ref);
    }
    printf("\nBase knobs (--fit-base):\n");
    for (i = 0; i < knob_count; ++i) {
        printf("- %s: %s (%g..%g)\n", knob_table[i]->name, knob_table[i]->physics, knob_table[i]->param[0].lo,
               knob_table[i]->param[0].hi);
    }
}

static int parse_knobs(const char *arg, diag_options *o)
{
    char buf[256];
    char *tok;
    char *save = NULL;
    snprintf(buf, sizeof buf, "%s", arg);
    o->n_knobs = 0;
    if (strcmp(arg, "none") == 0) {
        return 1;
    }
    for (tok = strtok_r(buf, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save)) {
        const effect_def *d = effect_find(tok);
        if (d == NULL || !(d->kinds & EFFECT_KNOB) || o->n_knobs >= DIAG_MAX_KNOBS) {
            return 0;
        }
        o->knobs[o->n_knobs++] = d;
    }
    return 1;
}

int cmd_diagnose(int argc, char **argv)
{
    static const struct option opts[] = {
        { "trial", required_argument, NULL, 't' },     { "base", required_argument, NULL, 'b' },
        { "out", required_argument, NULL, 'o' },       { "window", required_argument, NULL, 'w' },
        { "opensim", required_argument, NULL, 'X' },
        { "fit-base", required_argument, NULL, 'k' },  { "materiality", required_argument, NULL, 'm' },
        { "rounds", required_argument, NULL, 'r' },    { "threads", required_argument, NULL, 'j' },
        { "no-heldout", no_argument, NULL, 'H' },      { "self-test", no_argument, NULL, 'S' },
        { "full", no_argument, NULL, 'F' },            { "format", required_argument, NULL, 'f' },
        { "cases", required_argument, NULL, 'c' },     { "list", no_argument, NULL, 'l' },
        { "keep", required_argument, NULL, 'K' },      { "only", required_argument, NULL, 'O' },
        { "effect-sizes", no_argument, NULL, 'Z' },
        { "help", no_argument, NULL, 'h' },            { NULL, 0, NULL, 0 } };
    const char *logs[DIAG_MAX_TRIALS];
    int n_logs = 0;
    const char *base_path = NULL;
    const char *out_dir = NULL;
    const char *opensim_dir = NULL;
    const char *format = "md";
    const char *keep_dir = NULL;
    const char *only = NULL;
    double window = 0.0;
    int self_test = 0;
    int sizes = 0;
    int full = 0;
    int cases = 0;
    diag_options o;
    model_spec spec;
    static trial_data data[DIAG_MAX_TRIALS];
    static diag_trial trials[DIAG_MAX_TRIALS];
    diag_result *res;
    diag_report_files files;
    char err[600];
    int opt;
    int i;
    int rc;
    diag_options_defaults(&o);
    o.progress = NULL;
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (opt) {
        case 't':
            if (n_logs >= DIAG_MAX_TRIALS) {
                return cli_usage_error("diagnose", "at most %d trials", DIAG_MAX_TRIALS);
            }
            logs[n_logs++] = optarg;
            break;
        case 'b': base_path = optarg; break;
        case 'o': out_dir = optarg; break;
        case 'X': opensim_dir = optarg; break;
        case 'w':
            if (cli_arg_real("diagnose", "--window", optarg, (cli_range){ 0.01, 0.5, 0, 0, "s" }, &window) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'k':
            if (!parse_knobs(optarg, &o)) {
                return cli_usage_error("diagnose", "--fit-base: unknown knob in '%s' (see --list)", optarg);
            }
            break;
        case 'm':
            if (cli_arg_real("diagnose", "--materiality", optarg, (cli_range){ 0.0, 100.0, 0, 0, "" },
                             &o.materiality) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'r':
            if (cli_arg_int("diagnose", "--rounds", optarg, 0, DIAG_MAX_ROUNDS, &o.max_rounds) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'j':
            if (cli_arg_int("diagnose", "--threads", optarg, 1, 16, &o.threads) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'H': o.heldout = 0; break;
        case 'S': self_test = 1; break;
        case 'F': full = 1; break;
        case 'f':
            if (strcmp(optarg, "md") != 0 && strcmp(optarg, "csv") != 0) {
                return cli_usage_error("diagnose", "--format must be md or csv, not '%s'", optarg);
            }
            format = optarg;
            break;
        case 'c':
            if (cli_arg_int("diagnose", "--cases", optarg, 1, 1000, &cases) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'K': keep_dir = optarg; break;
        case 'O': only = optarg; break;
        case 'l': list_effects(); return CLI_OK;
        case 'Z': sizes = 1; break;
        case 'h': help(); return CLI_OK;
        default: return cli_usage_error("diagnose", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc) {
        return cli_usage_error("diagnose", "unexpected argument '%s'", argv[optind]);
    }
    if (sizes) {
        return diag_effect_sizes(stdout, o.materiality, o.threads) == 0 ? CLI_OK : CLI_FAIL;
    }
    if (self_test) {
        diag_selftest_options so;
        diag_selftest_defaults(&so);
        so.full = full;
        so.csv = strcmp(format, "csv") == 0;
        so.cases_per_row = cases;
        so.threads = o.threads;
        so.keep_dir = keep_dir;
        so.only = only;
        so.diag = o;
        return diag_selftest_run(&so, stdout) == 0 ? CLI_OK : CLI_FAIL;
    }
    if (n_logs == 0) {
        return cli_usage_error("diagnose", "give at least one --trial LOG (or --self-test)");
    }
    for (i = 0; i < n_logs; ++i) {
        if (trial_read(logs[i], &data[i], err, sizeof err) != 0) {
            fprintf(stderr, "landing diagnose: %s\n", err);
            return CLI_FAIL;
        }
    }
    if (base_path != NULL) {
        if (model_spec_read(base_path, &spec) != 0) {
            fprintf(stderr, "landing diagnose: errors in %s\n", base_path);
            return CLI_FAIL;
        }
    } else if (diag_default_spec(&data[0], &spec, err, sizeof err) != 0) {
        fprintf(stderr, "landing diagnose: %s\n", err);
        return CLI_FAIL;
    }
    for (i = 0; i < n_logs; ++i) {
        if (diag_setup_trial(&trials[i], &data[i], &spec, window, err, sizeof err) != 0) {
            fprintf(stderr, "landing diagnose: %s\n", err);
            return CLI_FAIL;
        }
    }
    if (out_dir != NULL && mkdir(out_dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "landing diagnose: %s: %s\n", out_dir, strerror(errno));
        return CLI_FAIL;
    }
    res = malloc(sizeof *res);
    if (res == NULL) {
        fprintf(stderr, "landing diagnose: out of memory\n");
        return CLI_FAIL;
    }
    o.progress = stderr;
    if (diag_run(&o, trials, n_logs, res) != 0) {
        fprintf(stderr, "landing diagnose: nothing could be compared\n");
        free(res);
        return CLI_FAIL;
    }
    memset(&files, 0, sizeof files);
    files.dir = out_dir;
    rc = diag_report(stdout, &o, trials, n_logs, res, &spec, &files);
    if (rc == 0 && opensim_dir != NULL && diag_export_opensim(opensim_dir, trials, n_logs, res) != 0) {
        rc = -1;
    }
    free(res);
    return rc == 0 ? CLI_OK : CLI_FAIL;
}
