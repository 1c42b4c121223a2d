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
           "       landing diagnose --self-test [--independent] [--full] [--format md|csv] [--cases N]\n"
           "                        [--threads N] [--only TEXT] [--keep DIR] [--progress] [--follow-up]\n"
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
           "  --independent     self-test: hide every effect and misstated input in the forms of the\n"
           "                    independent generator (host/diagnose/alt.h), not the library's own\n"
           "  --format csv      self-test: the CSV table only\n"
           "  --list            the effect library\n"
           "  --effect-sizes    each effect's size against the noise floor over its self-test range\n"
           "                    (with --independent: the independent generator's forms)\n"
           "  --keep DIR        self-test: keep the synthesised trials and each case's report in DIR\n"
           "  --only TEXT       self-test and --effect-sizes --independent: only the rows whose name\n"
           "                    contains TEXT\n"
           "  --progress        self-test: a line on stderr as each case ends (its verdict, what was\n"
           "                    named, the gaps), every row's first case first\n"
           "  --follow-up       self-test: an undecided case records the trial its diagnosis asked for\n"
           "                    (same generator, same hidden effect) and is diagnosed again with it;\n"
           "                    reported in a table of its own (the matrix counts the three trials)\n"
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

typedef struct diag_cli {
    const char *logs[DIAG_MAX_TRIALS];
    int n_logs;
    const char *base_path, *out_dir, *keep_dir, *only, *opensim_dir;
    int csv, self_test, independent, sizes, full, cases, progress, follow_up;
    double window;
    diag_options o;
} diag_cli;

/* one option; CLI_OK, CLI_USAGE, or -1 for --help / --list (done) */
static int parse_one(int opt, const char *arg, diag_cli *c)
{
    static const char *const formats[] = { "md", "csv", NULL };
    switch (opt) {
    case 't':
        if (c->n_logs >= DIAG_MAX_TRIALS) {
            return cli_usage_error("diagnose", "at most %d trials", DIAG_MAX_TRIALS);
        }
        c->logs[c->n_logs++] = arg;
        return CLI_OK;
    case 'b': c->base_path = arg; return CLI_OK;
    case 'o': c->out_dir = arg; return CLI_OK;
    case 'X': c->opensim_dir = arg; return CLI_OK;
    case 'w': return cli_arg_real("diagnose", "--window", arg, (cli_range){ 0.01, 0.5, 0, 0, "s" }, &c->window);
    case 'k':
        return parse_knobs(arg, &c->o) ? CLI_OK
                                       : cli_usage_error("diagnose", "--fit-base: unknown knob in '%s' (see --list)", arg);
    case 'm':
        return cli_arg_real("diagnose", "--materiality", arg, (cli_range){ 0.0, 100.0, 0, 0, "" }, &c->o.materiality);
    case 'r': return cli_arg_int("diagnose", "--rounds", arg, 0, DIAG_MAX_ROUNDS, &c->o.max_rounds);
    case 'j': return cli_arg_int("diagnose", "--threads", arg, 1, 16, &c->o.threads);
    case 'H': c->o.heldout = 0; return CLI_OK;
    case 'S': c->self_test = 1; return CLI_OK;
    case 'I': c->independent = 1; return CLI_OK;
    case 'F': c->full = 1; return CLI_OK;
    case 'f': return cli_arg_choice("diagnose", "--format", arg, formats, &c->csv);
    case 'c': return cli_arg_int("diagnose", "--cases", arg, 1, 1000, &c->cases);
    case 'K': c->keep_dir = arg; return CLI_OK;
    case 'O': c->only = arg; return CLI_OK;
    case 'P': c->progress = 1; return CLI_OK;
    case 'U': c->follow_up = 1; return CLI_OK;
    case 'l': list_effects(); return -1;
    case 'Z': c->sizes = 1; return CLI_OK;
    case 'h': help(); return -1;
    default: return cli_usage_error("diagnose", "unknown or incomplete option '%s'", arg ? arg : "?");
    }
}

static int parse_args(int argc, char **argv, diag_cli *c)
{
    static const struct option opts[] = {
        { "trial", required_argument, NULL, 't' },     { "base", required_argument, NULL, 'b' },
        { "out", required_argument, NULL, 'o' },       { "window", required_argument, NULL, 'w' },
        { "opensim", required_argument, NULL, 'X' },
        { "fit-base", required_argument, NULL, 'k' },  { "materiality", required_argument, NULL, 'm' },
        { "rounds", required_argument, NULL, 'r' },    { "threads", required_argument, NULL, 'j' },
        { "no-heldout", no_argument, NULL, 'H' },      { "self-test", no_argument, NULL, 'S' },
        { "independent", no_argument, NULL, 'I' },     { "full", no_argument, NULL, 'F' },
        { "format", required_argument, NULL, 'f' },    { "cases", required_argument, NULL, 'c' },
        { "list", no_argument, NULL, 'l' },            { "keep", required_argument, NULL, 'K' },
        { "only", required_argument, NULL, 'O' },      { "effect-sizes", no_argument, NULL, 'Z' },
        { "progress", no_argument, NULL, 'P' },        { "follow-up", no_argument, NULL, 'U' },
        { "help", no_argument, NULL, 'h' },            { NULL, 0, NULL, 0 } };
    int opt;
    memset(c, 0, sizeof *c);
    diag_options_defaults(&c->o);
    c->o.progress = NULL;
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        int rc = parse_one(opt, opt == '?' ? argv[optind - 1] : optarg, c);
        if (rc != CLI_OK) {
            return rc;
        }
    }
    if (optind < argc) {
        return cli_usage_error("diagnose", "unexpected argument '%s'", argv[optind]);
    }
    if (c->follow_up && !c->self_test) {
        return cli_usage_error("diagnose", "--follow-up is an option of --self-test");
    }
    if (c->independent && !c->self_test && !c->sizes) {
        return cli_usage_error("diagnose", "--independent is an option of --self-test and --effect-sizes");
    }
    return CLI_OK;
}

static int run_self_test(const diag_cli *c)
{
    diag_selftest_options so;
    diag_selftest_defaults(&so);
    so.full = c->full;
    so.independent = c->independent;
    so.csv = c->csv;
    so.cases_per_row = c->cases;
    so.threads = c->o.threads;
    so.keep_dir = c->keep_dir;
    so.only = c->only;
    so.progress = c->progress;
    so.follow_up = c->follow_up;
    so.diag = c->o;
    return diag_selftest_run(&so, stdout) == 0 ? CLI_OK : CLI_FAIL;
}

/* the recordings, the base spec, the comparison's trials */
static int prepare(const diag_cli *c, trial_data *data, diag_trial *trials, model_spec *spec)
{
    char err[600];
    int i;
    for (i = 0; i < c->n_logs; ++i) {
        if (trial_read(c->logs[i], &data[i], err, sizeof err) != 0) {
            fprintf(stderr, "landing diagnose: %s\n", err);
            return CLI_FAIL;
        }
    }
    if (c->base_path != NULL) {
        if (model_spec_read(c->base_path, spec) != 0) {
            fprintf(stderr, "landing diagnose: errors in %s\n", c->base_path);
            return CLI_FAIL;
        }
    } else if (diag_default_spec(&data[0], spec, err, sizeof err) != 0) {
        fprintf(stderr, "landing diagnose: %s\n", err);
        return CLI_FAIL;
    }
    for (i = 0; i < c->n_logs; ++i) {
        if (diag_setup_trial(&trials[i], &data[i], spec, c->window, err, sizeof err) != 0) {
            fprintf(stderr, "landing diagnose: %s\n", err);
            return CLI_FAIL;
        }
    }
    if (c->out_dir != NULL && mkdir(c->out_dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "landing diagnose: %s: %s\n", c->out_dir, strerror(errno));
        return CLI_FAIL;
    }
    return CLI_OK;
}

int cmd_diagnose(int argc, char **argv)
{
    static trial_data data[DIAG_MAX_TRIALS];
    static diag_trial trials[DIAG_MAX_TRIALS];
    diag_cli c;
    model_spec spec;
    diag_result *res;
    diag_report_files files;
    int rc = parse_args(argc, argv, &c);
    if (rc != CLI_OK) {
        return rc < 0 ? CLI_OK : rc;
    }
    if (c.sizes) {
        rc = c.independent ? diag_alt_sizes(stdout, c.o.materiality, c.o.threads, c.only)
                           : diag_effect_sizes(stdout, c.o.materiality, c.o.threads);
        return rc == 0 ? CLI_OK : CLI_FAIL;
    }
    if (c.self_test) {
        return run_self_test(&c);
    }
    if (c.n_logs == 0) {
        return cli_usage_error("diagnose", "give at least one --trial LOG (or --self-test)");
    }
    rc = prepare(&c, data, trials, &spec);
    if (rc != CLI_OK) {
        return rc;
    }
    res = malloc(sizeof *res);
    if (res == NULL) {
        fprintf(stderr, "landing diagnose: out of memory\n");
        return CLI_FAIL;
    }
    c.o.progress = stderr;
    if (diag_run(&c.o, trials, c.n_logs, res) != 0) {
        fprintf(stderr, "landing diagnose: %s\n", res->base_error[0] != '\0' ? res->base_error : "nothing could be compared");
        free(res);
        return CLI_FAIL;
    }
    memset(&files, 0, sizeof files);
    files.dir = c.out_dir;
    rc = diag_report(stdout, &c.o, trials, c.n_logs, res, &spec, &files);
    if (rc == 0 && c.opensim_dir != NULL && diag_export_opensim(c.opensim_dir, trials, c.n_logs, res) != 0) {
        rc = -1;
    }
    free(res);
    return rc == 0 ? CLI_OK : CLI_FAIL;
}
