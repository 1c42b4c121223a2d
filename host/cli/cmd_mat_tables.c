/*
 * cmd_mat_tables.c — `landing mat-tables`: the Chapter 3 landing-mat tables
 * (3.14–3.17), model 5 and the horizontal model on trial 60lb (§3.8–3.9),
 * and the F.I.G. test of §2.1.2, each beside the thesis's numbers and the
 * measured drop-test data.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "host/model/data_src.h"
#include "host/ch3/mat_tables.h"

/* which build's value is "ours": "fixed" (the product) or "double" */
static double ours(const char *number, const mt_row *r)
{
    return (strcmp(number, "double") == 0) ? r->dbl : r->fixed;
}

static void print_markdown(const mt_set *c, const char *number)
{
    int i;
    const char *current = "";
    double worst = 0.0;
    const mt_row *worst_row = NULL;
    printf("# Chapter 3 landing-mat tables: thesis vs ours\n\n");
    printf("'ours' = the %s build of the core (Q32.32 fixed point unless --number double); "
           "'error %%' = (ours - thesis) / thesis; 'gap %%' = (ours - measured) / measured, the "
           "model-vs-experiment gap.\n", number);
    for (i = 0; i < c->n_rows; ++i) {
        const mt_row *r = &c->rows[i];
        char thesis_s[32] = "";
        char err_s[32] = "";
        char meas_s[48] = "";
        char gap_s[32] = "";
        double v = ours(number, r);
        double ag = mt_agreement_pct(r);
        if (strcmp(r->table, "2.1.2") == 0) {
            continue;
        }
        if (ag > worst) {
            worst = ag;
            worst_row = r;
        }
        if (strcmp(current, r->table) != 0) {
            current = r->table;
            printf("\n## %s %s\n\n%s\n\n", (strcmp(current, "3.8") == 0 || strcmp(current, "3.9") == 0) ? "Section" : "Table",
                   current, mt_table_note(current));
            printf("| trial | quantity | thesis | ours | error %% | measured (source) | gap %% |\n");
            printf("|---|---|---:|---:|---:|---|---:|\n");
        }
        if (r->has_thesis) {
            snprintf(thesis_s, sizeof thesis_s, "%.4g", r->thesis);
            snprintf(err_s, sizeof err_s, "%+.2f", mt_pct(v, r->thesis));
        } else {
            snprintf(thesis_s, sizeof thesis_s, "-");
            snprintf(err_s, sizeof err_s, "-");
        }
        if (r->has_measured) {
            snprintf(meas_s, sizeof meas_s, "%.4g (%s)", r->measured, r->measured_src);
            snprintf(gap_s, sizeof gap_s, "%+.1f", mt_pct(v, r->measured));
        } else {
            snprintf(meas_s, sizeof meas_s, "-");
            snprintf(gap_s, sizeof gap_s, "-");
        }
        printf("| %s | %s | %s | %.5g | %s | %s | %s |\n", r->trial, r->label, thesis_s, v, err_s, meas_s, gap_s);
    }
    printf("\n## Section 2.1.2: F.I.G. mat test (20 kg, 3.96 m/s, gravity on)\n\n");
    printf("The thesis quotes the limits but reports no F.I.G. test of its models; this runs the test on "
           "them. As in the F.I.G. procedure, the peak force is the impactor's (mass x peak deceleration: the force between impactor and mat), the deflection is the impactor's deepest travel and the rebound is the apex of its bounce above the undeformed surface. The lumped models have no contact area, so the 10 cm impactor face is not represented.\n\n");
    printf("| mat model | peak force (N) | deflection (m) | rebound (m) | force <= %.0f N | deflection <= %.3f m | rebound <= %.3f m | verdict |\n",
           c->fig_limits[2], c->fig_limits[0], c->fig_limits[1]);
    printf("|---|---:|---:|---:|---|---|---|---|\n");
    for (i = 0; i < 3; ++i) {
        const drop_result *r = (strcmp(number, "double") == 0) ? &c->fig[i].d : &c->fig[i].q;
        int f_ok = r->peak_top_n <= c->fig_limits[2];
        int d_ok = r->max_deformation_m <= c->fig_limits[0];
        int b_ok = r->rebound_height_m <= c->fig_limits[1];
        printf("| %s (%s) | %.0f | %.4f | %.4f | %s | %s | %s | %s |\n", c->fig[i].model, c->fig[i].title, r->peak_top_n,
               r->max_deformation_m, r->rebound_height_m, f_ok ? "pass" : "FAIL", d_ok ? "pass" : "FAIL",
               b_ok ? "pass" : "FAIL", (f_ok && d_ok && b_ok) ? "passes" : "fails");
    }
    printf("\n## Fixed point vs double\n\nWorst relative difference between the fixed-point and double builds "
           "over all rows above: %.2e %%", worst);
    if (worst_row != NULL) {
        printf(" (table %s, trial %s, %s)", worst_row->table, worst_row->trial, worst_row->quantity);
    }
    printf(".\n");
}

static void print_csv(const mt_set *c, const char *number)
{
    int i;
    printf("table,trial,quantity,thesis,ours,error_pct\n");
    for (i = 0; i < c->n_rows; ++i) {
        const mt_row *r = &c->rows[i];
        double v = ours(number, r);
        if (r->has_thesis) {
            printf("%s,%s,%s,%.10g,%.10g,%.4f\n", r->table, r->trial, r->quantity, r->thesis, v, mt_pct(v, r->thesis));
        } else {
            printf("%s,%s,%s,,%.10g,\n", r->table, r->trial, r->quantity, v);
        }
    }
    /* the assumptions cannot go into the CSV without breaking its format */
    fprintf(stderr, "note: %s\nnote: %s\nnote: %s\nnote: %s\n", mt_table_note("3.14"), mt_table_note("3.15"),
            mt_table_note("3.16"), mt_table_note("3.17"));
}

static void print_agreement(const mt_set *c)
{
    int i;
    printf("table,trial,quantity,fixed,double,diff_pct\n");
    for (i = 0; i < c->n_rows; ++i) {
        const mt_row *r = &c->rows[i];
        printf("%s,%s,%s,%.10g,%.10g,%.3e\n", r->table, r->trial, r->quantity, r->fixed, r->dbl, mt_agreement_pct(r));
    }
}

/* The acceptance tolerances of the foundation issue, as a self-check. */
static int check_tolerances(const mt_set *c)
{
    int i;
    int failures = 0;
    for (i = 0; i < c->n_rows; ++i) {
        const mt_row *r = &c->rows[i];
        int is_ch3 = strcmp(r->table, "3.14") == 0 || strcmp(r->table, "3.15") == 0 ||
                     strcmp(r->table, "3.16") == 0 || strcmp(r->table, "3.17") == 0;
        double tol = -1.0;
        if (is_ch3 && r->has_thesis) {
            if (strcmp(r->quantity, "peak_force_n") == 0) {
                tol = 1.0;
            } else if (strcmp(r->quantity, "time_to_peak_s") == 0) {
                tol = 5.0;
            } else if (strcmp(r->table, "3.14") == 0) {
                tol = 3.0;
            }
        }
        if (tol > 0.0 && fabs(mt_pct(r->fixed, r->thesis)) > tol) {
            fprintf(stderr, "check: table %s trial %s %s: ours %.6g vs thesis %.6g (%.2f %% > %.1f %%)\n", r->table,
                    r->trial, r->quantity, r->fixed, r->thesis, mt_pct(r->fixed, r->thesis), tol);
            failures++;
        }
        if (is_ch3 && mt_agreement_pct(r) > 0.01) {
            fprintf(stderr, "check: table %s trial %s %s: fixed %.10g vs double %.10g differ by %.3e %% (> 0.01 %%)\n",
                    r->table, r->trial, r->quantity, r->fixed, r->dbl, mt_agreement_pct(r));
            failures++;
        }
    }
    fprintf(stderr, "check: %d row(s) outside tolerance\n", failures);
    return failures;
}

static void help(void)
{
    printf("usage: landing mat-tables [--format md|csv] [--number fixed|double] [--agreement]\n"
           "                          [--check] [--data DIR]\n\n"
           "Reproduces Tables 3.14-3.17 (mat models 1-4 on the five vertical drop trials), model 5\n"
           "and the horizontal model on oblique trial 60lb (sections 3.8-3.9), and the F.I.G. test\n"
           "of section 2.1.2, beside the thesis's values and the measured drop tests\n"
           "(Tables 3.2, 3.4, 3.10, 3.12).\n\n"
           "  --format md     Markdown tables with notes (default)\n"
           "  --format csv    table,trial,quantity,thesis,ours,error_pct (thesis empty where the\n"
           "                  thesis gives no value); assumptions are printed to stderr\n"
           "  --number T      which build is 'ours': fixed (default, the product) or double\n"
           "  --agreement     print fixed vs double for every row instead\n"
           "  --check         exit 1 unless peak force <= 1.0 %%, time to peak <= 5 %% and\n"
           "                  Table 3.14 deformation <= 3 %% of the thesis, and fixed/double\n"
           "                  agree within 0.01 %%\n"
           "  --data DIR      read DIR/data/... instead of the embedded copy of data/\n");
}

int cmd_mat_tables(int argc, char **argv)
{
    static mt_set set; /* large: not on the stack */
    static const struct option opts[] = {
        { "format", required_argument, NULL, 'f' }, { "number", required_argument, NULL, 'n' },
        { "agreement", no_argument, NULL, 'a' },    { "check", no_argument, NULL, 'c' },
        { "data", required_argument, NULL, 'd' },   { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 } };
    const char *format = "md";
    const char *data_root = NULL;
    int agreement = 0;
    int check = 0;
    int opt;
    ini_doc models;
    ini_doc tables;
    const char *number = "fixed";
    int ok = 1;
    memset(&set, 0, sizeof set);
    set.who = "landing mat-tables";
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (opt) {
        case 'f':
            format = optarg;
            if (strcmp(format, "md") != 0 && strcmp(format, "csv") != 0) {
                return cli_usage_error("mat-tables", "--format must be md or csv, not '%s'", format);
            }
            break;
        case 'n':
            if (strcmp(optarg, "fixed") != 0 && strcmp(optarg, "double") != 0) {
                return cli_usage_error("mat-tables", "--number must be fixed or double, not '%s'", optarg);
            }
            number = (strcmp(optarg, "fixed") == 0) ? "fixed" : "double";
            break;
        case 'a': agreement = 1; break;
        case 'c': check = 1; break;
        case 'd': data_root = optarg; break;
        case 'h': help(); return CLI_OK;
        default:
            return cli_usage_error("mat-tables", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc) {
        return cli_usage_error("mat-tables", "unexpected argument '%s'", argv[optind]);
    }
    data_load(&models, data_root, MT_MODELS_FILE);
    data_load(&tables, data_root, MT_TABLES_FILE);
    if (models.errors == 0 && tables.errors == 0) {
        ok &= mat_tables_compute(&set, &models, &tables);
    }
    if (models.errors || tables.errors || !ok) {
        fprintf(stderr, "landing mat-tables: %d error(s) in the data; nothing printed\n", models.errors + tables.errors);
        ini_free(&models);
        ini_free(&tables);
        return CLI_FAIL;
    }
    ini_free(&models);
    ini_free(&tables);
    if (agreement) {
        print_agreement(&set);
    } else if (strcmp(format, "csv") == 0) {
        print_csv(&set, number);
    } else {
        print_markdown(&set, number);
    }
    if (check && check_tolerances(&set) > 0) {
        return CLI_FAIL;
    }
    return CLI_OK;
}
