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
#include "host/reproduce/repro.h"
#include "host/ch3/report.h"
#include "hal/clock.h"

static void help(void)
{
    printf("usage: landing reproduce [--out DIR] [--threads N] [--evals N] [--quick] [--data DIR]\n\n"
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
           "3003 s measured with the defaults on 2 cores shared with other work.\n\n"
           "  --out DIR     output directory (default: reproduce-out; created)\n"
           "  --threads N   optimisations run at once (default: online processors)\n"
           "  --evals N     simplex evaluations per evaluation fit (default 4500; strategy\n"
           "                optimisations get 2/3 of it, mat optimisations 1/3, the issue-12\n"
           "                identification 2/3, its readings table's fits 1/15)\n"
           "  --quick       small budgets (for tests): the same pipeline, worse fits\n"
           "  --data DIR    read DIR/data/... instead of the embedded copy of data/\n");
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

int cmd_reproduce(int argc, char **argv)
{
    static const struct option opts[] = {
        { "out", required_argument, NULL, 'o' }, { "threads", required_argument, NULL, 't' },
        { "evals", required_argument, NULL, 'e' }, { "quick", no_argument, NULL, 'q' },
        { "data", required_argument, NULL, 'd' }, { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 } };
    repro_state *st;
    const char *out_dir = "reproduce-out";
    const char *data_root = NULL;
    int threads = 0;
    long evals = 4500;
    int quick = 0;
    int opt;
    int plots = 0;
    int rc = CLI_OK;
    double t0 = clock_mono_s(), t1;
    char report[1100], csv[1100];
    FILE *md;
    report_ch3_result r3;
    memset(&r3, 0, sizeof r3);
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (opt) {
        case 'o': out_dir = optarg; break;
        case 't':
            if (cli_arg_int("reproduce", "--threads", optarg, 1, 64, &threads) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'e':
            if (cli_arg_long("reproduce", "--evals", optarg, 10, 10000000, &evals) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'q': quick = 1; break;
        case 'd': data_root = optarg; break;
        case 'h': help(); return CLI_OK;
        default: return cli_usage_error("reproduce", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc) {
        return cli_usage_error("reproduce", "unexpected argument '%s'", argv[optind]);
    }
    if (make_dir(out_dir) != 0) {
        return CLI_FAIL;
    }
    st = calloc(1, sizeof *st);
    if (st == NULL) {
        fprintf(stderr, "landing reproduce: out of memory\n");
        return CLI_FAIL;
    }
    st->o.data_root = data_root;
    st->o.out_dir = out_dir;
    st->o.threads = threads;
    st->o.evals_eval = quick ? 60 : evals;
    st->o.evals_strategy = quick ? 40 : evals * 2 / 3;
    st->o.evals_mat = quick ? 30 : evals / 3;
    st->o.progress = 1;
    snprintf(report, sizeof report, "%s/report.md", out_dir);
    snprintf(csv, sizeof csv, "%s/findings.csv", out_dir);

    fprintf(stderr, "landing reproduce: chapter 3, mat model 1 refitted by simulated annealing\n");
    if (repro_ch3fit_run(st) != 0) {
        fprintf(stderr, "landing reproduce: the chapter 3 refit failed (data errors above)\n");
        rc = CLI_FAIL;
    }
    fprintf(stderr, "landing reproduce: chapter 5, 12 evaluation fits (%ld evaluations each)\n", st->o.evals_eval);
    t1 = clock_mono_s();
    if (repro_ch5_run(st) != 0) {
        fprintf(stderr, "landing reproduce: %d data error(s); nothing written\n", st->data_errors);
        free(st);
        return CLI_FAIL;
    }
    st->eval_wall_s = clock_mono_s() - t1;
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

    md = fopen(report, "w");
    if (md == NULL) {
        fprintf(stderr, "landing reproduce: cannot write %s: %s\n", report, strerror(errno));
        rc = CLI_FAIL;
    } else {
        fprintf(md, "# Reproduction of Mills (2005), Chapters 3, 5 and 6\n\n");
        fprintf(md, "Generated by `landing reproduce`%s from the embedded data (every value cites its thesis "
                    "table in data/). All our numbers come from the fixed-point build (the product) unless a column "
                    "says double. Differences are (ours − thesis)/|thesis|.\n\n",
                quick ? " --quick (small optimisation budgets: the fits are NOT converged)" : "");
        repro_write_findings_md(md, st);
        memset(&r3, 0, sizeof r3);
        if (report_ch3_write(md, data_root, &r3) != 0) {
            fprintf(stderr, "landing reproduce: chapter 3 not written (data or write errors above)\n");
            rc = CLI_FAIL;
        } else {
            char svg[1100];
            snprintf(svg, sizeof svg, "%s/ch3_drop.svg", out_dir);
            if (report_ch3_plot_drop(svg, data_root, NULL) == 0) {
                fprintf(md, "![Chapter 3 drop test](ch3_drop.svg)\n\n*Drop test: models 1-4 on trial 2151 beside the "
                            "measured peak and the thesis's model peaks.*\n\n");
                plots++;
            }
        }
        repro_write_ch3fit(md, st);
        repro_write_ch5(md, st);
        repro_write_ch6(md, st);
        repro_write_readings(md, st);
        repro_write_sens(md, st);
        plots += repro_write_plots(st, md);
        if (fclose(md) != 0) {
            fprintf(stderr, "landing reproduce: error writing %s\n", report);
            rc = CLI_FAIL;
        }
    }
    if (repro_write_findings_csv(csv, st) != 0) {
        fprintf(stderr, "landing reproduce: cannot write %s\n", csv);
        rc = CLI_FAIL;
    }
    summary(st, &r3, report, plots, clock_mono_s() - t0);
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
    }
    repro_readings_free(st);
    free(st);
    return rc;
}
