/*
 * cmd_reproduce.c — `landing reproduce`: the main job. Chapters 3, 5 and 6
 * of the thesis rerun on the embedded default data; DIR/report.md with
 * every table beside the thesis's, DIR/findings.csv, SVG figures, and a
 * one-screen summary on stdout.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "args.h"
#include "cli.h"
#include "opensim_landing.h"
#include "host/reproduce/repro.h"
#include "host/ch3/report.h"
#include "hal/clock.h"

static void help(void)
{
    printf("usage: landing reproduce [--out DIR] [--threads N] [--evals N] [--quick] [--data DIR] [--opensim]\n\n"
           "Reproduces the thesis's evaluations and optimisations on our model and writes\n"
           "  DIR/report.md     every table of Chapters 3, 5 and 6 (headed 'Table N.M'):\n"
           "                    thesis | ours | difference\n"
           "  DIR/findings.csv  finding,thesis,ours,reproduced (yes/no/partly)\n"
           "  DIR/*.svg         GRF, joint angles, activations, joint reaction forces,\n"
           "                    bone torques, mat optimisation\n"
           "and prints a one-screen summary. Chapter 3: the tables from the thesis's mat\n"
           "parameters, and mat model 1 refitted from scratch by simulated annealing (section\n"
           "3.7.1). Chapter 5: models 1-3 x four skills, activations\n"
           "fitted by Nelder-Mead from Appendix K's values (the touchdown as the data hold it:\n"
           "identified by 'landing identify'). Issue 12: the readings x outcomes table and the\n"
           "identification of the lost touchdown quantities.\n"
           "Chapter 6: landing strategy with S1 and S2, mat with S1 (+-20 %%, then +1000 %%\n"
           "damping), front and back somersault, model 3. Sensitivity: +-10 %% of each mat and\n"
           "gymnast parameter. Slow since issue 12 (model 3 at 0.25 ms, the identification):\n"
           "see docs/STATUS.md for the time measured with the defaults.\n\n"
           "  --out DIR     output directory (default: reproduce-out; created)\n"
           "  --threads N   optimisations run at once (default: online processors)\n"
           "  --evals N     simplex evaluations per evaluation fit (default 4500; strategy\n"
           "                optimisations get 2/3 of it, mat optimisations 1/3, the issue-12\n"
           "                identification 2/3, its readings table's fits 1/15)\n"
           "  --quick       small budgets (for tests): the same pipeline, worse fits\n"
           "  --data DIR    read DIR/data/... instead of the embedded copy of data/\n"
           "  --opensim     also write OUT/opensim/: the four landings with models 1-3 at the thesis's\n"
           "                activations (TRIAL_modelN_*) and as chapter 5 fitted them\n"
           "                (TRIAL_modelN_fitted_*), as OpenSim .mot and CSV (docs/OPENSIM.md)\n");
}

static int make_dir(const char *path)
{
    if (mkdir(path, 0777) == 0 || errno == EEXIST) {
        struct stat sb;
        if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode)) {
            return 0;
        }
    }
    fprintf(stderr, "landing reproduce: cannot create directory %s: %s\n", path, strerror(errno));
    return -1;
}

static void summary(const repro_state *st, const report_ch3_result *r3, const char *report, int plots, double total_s)
{
    int ti, mi, i;
    printf("landing reproduce — Mills (2005) Chapters 3, 5, 6 on our model (fixed point)\n\n");
    report_ch3_print_summary(stdout, r3);
    printf("  model 1 refitted by simulated annealing: ");
    repro_ch3fit_verdict(stdout, &st->ch3fit);
    printf("\n");
    printf("Chapter 5 evaluation score, %% (thesis eq. 5.1 | ours, peak-and-timing; not the same measure):\n");
    printf("  %-17s %-15s %-15s %-15s\n", "", "model 1", "model 2", "model 3");
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        printf("  %-17s", repro_trial_labels[ti]);
        for (mi = 0; mi < REPRO_N_MODELS; ++mi) {
            const repro_fit *f = &st->eval[mi][ti];
            char buf[32];
            snprintf(buf, sizeof buf, "%.1f | %.1f", f->refs.thesis_score_pct[mi + 1], f->best.eval_score);
            printf(" %-15s", buf);
        }
        printf("\n");
    }
    printf("Model 3 peak VGRF, N (measured | ours):");
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        const repro_fit *f = &st->eval[2][ti];
        printf(" %.0f|%.0f", f->refs.measured.v[GQ_PEAK_VGRF], f->best.sum.v[GQ_PEAK_VGRF]);
    }
    printf("\nChapter 6 (model 3; evaluation -> S1 -> S2), peak VGRF N / shank+thigh torque N m:\n");
    for (i = 0; i < REPRO_CH6_SKILLS; ++i) {
        const landing_eval *e = &st->eval[2][repro_ch6_trial[i]].best;
        const landing_eval *a = &st->ch6.s1[i].best;
        const landing_eval *b = &st->ch6.s2[i].best;
        printf("  %-17s %.0f/%.0f -> %.0f/%.0f -> %.0f/%.0f\n", i ? "back somersault" : "front somersault",
               e->sum.v[GQ_PEAK_VGRF], e->sum.v[GQ_PEAK_SHANK_T] + e->sum.v[GQ_PEAK_THIGH_T], a->sum.v[GQ_PEAK_VGRF],
               a->sum.v[GQ_PEAK_SHANK_T] + a->sum.v[GQ_PEAK_THIGH_T], b->sum.v[GQ_PEAK_VGRF],
               b->sum.v[GQ_PEAK_SHANK_T] + b->sum.v[GQ_PEAK_THIGH_T]);
    }
    printf("Findings:\n");
    for (i = 0; i < REPRO_N_FINDINGS; ++i) {
        printf("  (%s) %-72s %s\n", st->findings[i].id, st->findings[i].text, st->findings[i].reproduced);
    }
    printf("\nReport: %s (%d figures). Time: %.0f s (chapter 5 %.0f s, chapter 6 %.0f s, sensitivity %.0f s).\n",
           report, plots, total_s, st->eval_wall_s, st->ch6_wall_s, st->sens_wall_s);
}

/* --opensim: OUT/opensim/TRIAL_modelN_{kinematics,grf}.{mot,csv}, the four landings with models 1-3
 * at the thesis's Appendix K activations (written before the fits, so a failed fit leaves them) */
static int export_opensim(const char *out_dir, const char *data_root)
{
    static const char *const trials[] = { "back-somersault", "front-somersault", "handspring", "tsukahara" };
    char dir[1100];
    char prefix[1300];
    int t;
    int m;
    snprintf(dir, sizeof dir, "%s/opensim", out_dir);
    if (make_dir(dir) != 0) {
        return -1;
    }
    for (t = 0; t < 4; ++t) {
        for (m = 1; m <= 3; ++m) {
            snprintf(prefix, sizeof prefix, "%s/%s_model%d", dir, trials[t], m);
            if (cli_export_landing("reproduce", data_root, trials[t], m, prefix) != 0) {
                return -1;
            }
        }
    }
    printf("OpenSim files: %s (the four landings with models 1-3, the thesis's activations; docs/OPENSIM.md)\n", dir);
    return 0;
}

/* --opensim, after chapter 5: OUT/opensim/TRIAL_modelN_fitted_{kinematics,grf}.{mot,csv}, each
 * landing as its fit left it (the report's Appendix K "ours fitted" column) */
static int export_fitted(const char *out_dir, const repro_state *st)
{
    char prefix[1300];
    char name[200];
    int t;
    int m;
    for (t = 0; t < REPRO_N_TRIALS; ++t) {
        for (m = 0; m < REPRO_N_MODELS; ++m) {
            snprintf(prefix, sizeof prefix, "%s/opensim/%s_model%d_fitted", out_dir, repro_trial_names[t], m + 1);
            snprintf(name, sizeof name, "landing reproduce %s model %d, fitted in chapter 5 (%ld evaluations)",
                     repro_trial_names[t], m + 1, st->eval[m][t].res.evaluations);
            if (cli_export_spec("reproduce", &st->eval[m][t].best_spec, name, prefix) != 0) {
                return -1;
            }
        }
    }
    printf("OpenSim files: %s/opensim/*_fitted_* (the chapter 5 fits)\n", out_dir);
    return 0;
}

typedef struct reproduce_opts {
    const char *out_dir;
    const char *data_root;  /* NULL: the embedded copy of data/ */
    int threads;            /* 0: online processors */
    long evals;             /* simplex evaluations per evaluation fit */
    int quick;
    int opensim;
} reproduce_opts;

/* the command line into o; CLI_OK, CLI_USAGE, or -1 for --help (printed) */
static int parse_opts(int argc, char **argv, reproduce_opts *o)
{
    static const struct option opts[] = {
        { "out", required_argument, NULL, 'o' }, { "threads", required_argument, NULL, 't' },
        { "evals", required_argument, NULL, 'e' }, { "quick", no_argument, NULL, 'q' },
        { "data", required_argument, NULL, 'd' }, { "help", no_argument, NULL, 'h' },
        { "opensim", no_argument, NULL, 'O' }, { NULL, 0, NULL, 0 } };
    int opt;
    memset(o, 0, sizeof *o);
    o->out_dir = "reproduce-out";
    o->evals = 4500;
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (opt) {
        case 'o': o->out_dir = optarg; break;
        case 't':
            if (cli_arg_int("reproduce", "--threads", optarg, 1, 64, &o->threads) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'e':
            if (cli_arg_long("reproduce", "--evals", optarg, 10, 10000000, &o->evals) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'q': o->quick = 1; break;
        case 'O': o->opensim = 1; break;
        case 'd': o->data_root = optarg; break;
        case 'h': help(); return -1;
        default: return cli_usage_error("reproduce", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc) {
        return cli_usage_error("reproduce", "unexpected argument '%s'", argv[optind]);
    }
    return CLI_OK;
}

/* the state with the budgets of o; NULL (said) when out of memory */
static repro_state *new_state(const reproduce_opts *o)
{
    repro_state *st = calloc(1, sizeof *st);
    if (st == NULL) {
        fprintf(stderr, "landing reproduce: out of memory\n");
        return NULL;
    }
    st->o.data_root = o->data_root;
    st->o.out_dir = o->out_dir;
    st->o.threads = o->threads;
    st->o.evals_eval = o->quick ? 60 : o->evals;
    st->o.evals_strategy = o->quick ? 40 : o->evals * 2 / 3;
    st->o.evals_mat = o->quick ? 30 : o->evals / 3;
    st->o.progress = 1;
    return st;
}

/* chapters 3, 5 and 6, the sensitivity and the findings, each wall time kept in st;
 * CLI_OK, CLI_FAIL (a step failed, the rest ran), or -1 (chapter 5's data errors: nothing to write) */
static int run_chapters(repro_state *st, const reproduce_opts *o)
{
    int rc = CLI_OK;
    double t1;
    fprintf(stderr, "landing reproduce: chapter 3, mat model 1 refitted by simulated annealing\n");
    if (repro_ch3fit_run(st) != 0) {
        fprintf(stderr, "landing reproduce: the chapter 3 refit failed (data errors above)\n");
        rc = CLI_FAIL;
    }
    fprintf(stderr, "landing reproduce: chapter 5, 12 evaluation fits (%ld evaluations each)\n", st->o.evals_eval);
    t1 = clock_mono_s();
    if (repro_ch5_run(st) != 0) {
        fprintf(stderr, "landing reproduce: %d data error(s); nothing written\n", st->data_errors);
        return -1;
    }
    st->eval_wall_s = clock_mono_s() - t1;
    if (o->opensim && export_fitted(o->out_dir, st) != 0) {
        rc = CLI_FAIL;
    }
    fprintf(stderr, "landing reproduce: chapter 6, 7 optimisations\n");
    t1 = clock_mono_s();
    if (repro_ch6_run(st) != 0) {
        rc = CLI_FAIL;
    }
    st->ch6_wall_s = clock_mono_s() - t1;
    fprintf(stderr, "landing reproduce: issue 12, the readings table and the identified touchdown\n");
    t1 = clock_mono_s();
    if (repro_readings_run(st) != 0) {
        fprintf(stderr, "landing reproduce: the readings table failed (data errors above)\n");
        rc = CLI_FAIL;
    }
    st->issue12_wall_s = clock_mono_s() - t1;
    fprintf(stderr, "landing reproduce: sensitivity\n");
    t1 = clock_mono_s();
    repro_sens_run(st);
    st->sens_wall_s = clock_mono_s() - t1;
    repro_findings(st);
    return rc;
}

/* report.md's chapter 3 (tables into r3) and its drop-test figure (counted in *plots); CLI_OK or CLI_FAIL */
static int write_ch3(FILE *md, const reproduce_opts *o, report_ch3_result *r3, int *plots)
{
    char svg[1100];
    memset(r3, 0, sizeof *r3);
    if (report_ch3_write(md, o->data_root, r3) != 0) {
        fprintf(stderr, "landing reproduce: chapter 3 not written (data or write errors above)\n");
        return CLI_FAIL;
    }
    snprintf(svg, sizeof svg, "%s/ch3_drop.svg", o->out_dir);
    if (report_ch3_plot_drop(svg, o->data_root, NULL) == 0) {
        fprintf(md, "![Chapter 3 drop test](ch3_drop.svg)\n\n*Drop test: models 1-4 on trial 2151 beside the "
                    "measured peak and the thesis's model peaks.*\n\n");
        (*plots)++;
    }
    return CLI_OK;
}

/* the report at path, its figures counted in *plots; CLI_OK or CLI_FAIL (said) */
static int write_report(const char *path, const repro_state *st, const reproduce_opts *o, report_ch3_result *r3,
                        int *plots)
{
    int rc = CLI_OK;
    FILE *md = fopen(path, "w");
    if (md == NULL) {
        fprintf(stderr, "landing reproduce: cannot write %s: %s\n", path, strerror(errno));
        return CLI_FAIL;
    }
    fprintf(md, "# Reproduction of Mills (2005), Chapters 3, 5 and 6\n\n");
    fprintf(md, "Generated by `landing reproduce`%s from the embedded data (every value cites its thesis "
                "table in data/). All our numbers come from the fixed-point build (the product) unless a column "
                "says double. Differences are (ours − thesis)/|thesis|.\n\n",
            o->quick ? " --quick (small optimisation budgets: the fits are NOT converged)" : "");
    repro_write_findings_md(md, st);
    if (write_ch3(md, o, r3, plots) != CLI_OK) {
        rc = CLI_FAIL;
    }
    repro_write_ch3fit(md, st);
    repro_write_ch5(md, st);
    repro_write_ch6(md, st);
    repro_write_readings(md, st);
    repro_write_sens(md, st);
    *plots += repro_write_plots(st, md);
    if (fclose(md) != 0) {
        fprintf(stderr, "landing reproduce: error writing %s\n", path);
        rc = CLI_FAIL;
    }
    return rc;
}

/* the fits' time histories, then st */
static void free_state(repro_state *st)
{
    int mi, ti;
    for (mi = 0; mi < REPRO_N_MODELS; ++mi) {
        for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
            repro_fit_free(&st->eval[mi][ti]);
        }
    }
    for (mi = 0; mi < REPRO_CH6_SKILLS; ++mi) {
        repro_fit_free(&st->ch6.s1[mi]);
        repro_fit_free(&st->ch6.s2[mi]);
        repro_fit_free(&st->ch6.mat20[mi]);
    }
    repro_fit_free(&st->ch6.mat1000);
    repro_readings_free(st);
    free(st);
}

int cmd_reproduce(int argc, char **argv)
{
    reproduce_opts o;
    repro_state *st;
    int plots = 0;
    double t0 = clock_mono_s();
    char report[1100], csv[1100];
    report_ch3_result r3;
    int rc = parse_opts(argc, argv, &o);
    if (rc != CLI_OK) {
        return rc < 0 ? CLI_OK : rc;
    }
    memset(&r3, 0, sizeof r3);
    if (make_dir(o.out_dir) != 0) {
        return CLI_FAIL;
    }
    if (o.opensim && export_opensim(o.out_dir, o.data_root) != 0) {
        return CLI_FAIL;
    }
    st = new_state(&o);
    if (st == NULL) {
        return CLI_FAIL;
    }
    snprintf(report, sizeof report, "%s/report.md", o.out_dir);
    snprintf(csv, sizeof csv, "%s/findings.csv", o.out_dir);
    rc = run_chapters(st, &o);
    if (rc < 0) {
        free(st);
        return CLI_FAIL;
    }
    if (write_report(report, st, &o, &r3, &plots) != CLI_OK) {
        rc = CLI_FAIL;
    }
    if (repro_write_findings_csv(csv, st) != 0) {
        fprintf(stderr, "landing reproduce: cannot write %s\n", csv);
        rc = CLI_FAIL;
    }
    summary(st, &r3, report, plots, clock_mono_s() - t0);
    free_state(st);
    return rc;
}
