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
#include "data_src.h"
#include "drop_run.h"
#include "mat_data.h"

#define MODELS_FILE "data/mat/ch3-models.ini"
#define TABLES_FILE "data/thesis/ch3-tables.ini"
#define MAX_ROWS 256

typedef struct mt_row {
    char table[16];
    char trial[32];
    const char *quantity;   /* peak_force_n | time_to_peak_s | max_deformation_m */
    const char *label;      /* human wording for Markdown */
    int has_thesis;
    double thesis;
    double fixed;
    double dbl;
    int has_measured;
    double measured;
    const char *measured_src;
} mt_row;

typedef struct mt_ctx {
    mt_row rows[MAX_ROWS];
    int n_rows;
    const char *number; /* "fixed" or "double": which value is "ours" */
} mt_ctx;

static double ours(const mt_ctx *c, const mt_row *r)
{
    return (strcmp(c->number, "double") == 0) ? r->dbl : r->fixed;
}

static mt_row *add_row(mt_ctx *c, const char *table, const char *trial, const char *quantity, const char *label)
{
    mt_row *r;
    if (c->n_rows >= MAX_ROWS) {
        fprintf(stderr, "landing mat-tables: internal row limit reached\n");
        exit(CLI_FAIL);
    }
    r = &c->rows[c->n_rows++];
    memset(r, 0, sizeof *r);
    snprintf(r->table, sizeof r->table, "%s", table);
    snprintf(r->trial, sizeof r->trial, "%s", trial);
    r->quantity = quantity;
    r->label = label;
    return r;
}

static void set_thesis(ini_doc *doc, mt_row *r, const char *section, const char *key)
{
    if (ini_find(doc, section, key) != NULL) {
        r->has_thesis = ini_get_number(doc, section, key, 1, -1e9, 1e9, &r->thesis);
    }
}

static void set_measured(ini_doc *doc, mt_row *r, const char *section, const char *key, const char *src)
{
    if (ini_find(doc, section, key) != NULL) {
        r->has_measured = ini_get_number(doc, section, key, 1, -1e9, 1e9, &r->measured);
        r->measured_src = src;
    }
}

static void run_both(const drop_spec *s, drop_result *q, drop_result *d)
{
    drop_run_q(s, q, NULL, NULL);
    drop_run_d(s, d, NULL, NULL);
    if (q->num_flags != 0u) {
        fprintf(stderr, "landing mat-tables: %s: fixed-point overflow flags 0x%x (%u events)\n", s->name,
                q->num_flags, q->num_events);
    }
}

/* Tables 3.14–3.17: models 1–4 on the five vertical trials. */
static int vertical_tables(mt_ctx *c, ini_doc *models, ini_doc *tables)
{
    static const char *const model_sections[] = { "model.1", "model.2", "model.3", "model.4" };
    const char *trials[16];
    int n_trials = ini_sections_with_prefix(tables, "trial.", trials, 16);
    int m;
    int ok = 1;
    for (m = 0; m < 4; ++m) {
        drop_spec spec;
        mat_model_info info;
        int t;
        if (!mat_data_read_model(models, model_sections[m], &spec, &info)) {
            ok = 0;
            continue;
        }
        for (t = 0; t < n_trials && t < 16; ++t) {
            const char *trial = trials[t] + strlen("trial.");
            char tsec[64];
            drop_result q;
            drop_result d;
            mt_row *r;
            if (!ini_get_number(tables, trials[t], "velocity_mps", 1, 0.1, 20.0, &spec.v_down_mps)) {
                ok = 0;
                continue;
            }
            spec.v_horiz_mps = 0.0;
            run_both(&spec, &q, &d);
            snprintf(tsec, sizeof tsec, "table.%s.%s", info.table, trial);
            r = add_row(c, info.table, trial, "peak_force_n", "peak force (N)");
            r->fixed = q.peak_vert_n;
            r->dbl = d.peak_vert_n;
            set_thesis(tables, r, tsec, "peak_force_n");
            set_measured(tables, r, trials[t], "measured.peak_force_n", "Table 3.2");
            r = add_row(c, info.table, trial, "time_to_peak_s", "time to peak (s)");
            r->fixed = q.time_to_peak_vert_s;
            r->dbl = d.time_to_peak_vert_s;
            set_thesis(tables, r, tsec, "time_to_peak_s");
            set_measured(tables, r, trials[t], "measured.time_to_peak_s", "Table 3.2");
            r = add_row(c, info.table, trial, "max_deformation_m", "max deformation (m)");
            r->fixed = q.max_deformation_m;
            r->dbl = d.max_deformation_m;
            set_thesis(tables, r, tsec, "max_deformation_m");
            set_measured(tables, r, trials[t], "measured.max_deformation_m", "Table 3.4");
            ini_report_unused(tables, tsec);
        }
    }
    for (m = 0; m < n_trials && m < 16; ++m) {
        ini_report_unused(tables, trials[m]);
    }
    return ok;
}

/* §3.8–3.9: model 5 (vertical) with the polynomial horizontal model on the
 * oblique trial 60lb. */
static int oblique_60lb(mt_ctx *c, ini_doc *models, ini_doc *tables)
{
    const char *sec = "oblique.60lb";
    drop_spec spec;
    mat_model_info info;
    drop_result q;
    drop_result d;
    mt_row *r;
    double dummy;
    if (!mat_data_read_model(models, "model.5", &spec, &info)) {
        return 0;
    }
    if (!ini_get_number(tables, sec, "vertical_velocity_mps", 1, 0.1, 20.0, &spec.v_down_mps) ||
        !ini_get_number(tables, sec, "horizontal_velocity_mps", 1, -20.0, 20.0, &spec.v_horiz_mps)) {
        return 0;
    }
    run_both(&spec, &q, &d);
    r = add_row(c, "3.9", "60lb", "peak_force_n", "model 5: peak vertical force (N)");
    r->fixed = q.peak_vert_n;
    r->dbl = d.peak_vert_n;
    set_measured(tables, r, sec, "measured.peak_vertical_force_n", "Table 3.10");
    r = add_row(c, "3.9", "60lb", "time_to_peak_s", "model 5: time to vertical peak (s)");
    r->fixed = q.time_to_peak_vert_s;
    r->dbl = d.time_to_peak_vert_s;
    set_measured(tables, r, sec, "measured.time_to_peak_vertical_s", "Table 3.10");
    r = add_row(c, "3.9", "60lb", "max_deformation_m", "model 5: max vertical deformation (m)");
    r->fixed = q.max_deformation_m;
    r->dbl = d.max_deformation_m;
    set_thesis(tables, r, sec, "thesis.model5_max_vertical_deformation_m");
    set_measured(tables, r, sec, "measured.max_vertical_deformation_m", "Table 3.12");
    r = add_row(c, "3.8", "60lb", "peak_force_n", "horizontal model: peak horizontal force (N)");
    r->fixed = q.peak_horiz_n;
    r->dbl = d.peak_horiz_n;
    set_measured(tables, r, sec, "measured.peak_horizontal_force_n", "Table 3.10");
    r = add_row(c, "3.8", "60lb", "time_to_peak_s", "horizontal model: time to horizontal peak (s)");
    r->fixed = q.time_to_peak_horiz_s;
    r->dbl = d.time_to_peak_horiz_s;
    set_measured(tables, r, sec, "measured.time_to_peak_horizontal_s", "Table 3.10");
    r = add_row(c, "3.8", "60lb", "max_deformation_m", "horizontal model: max horizontal deformation (m)");
    r->fixed = q.max_horiz_deformation_m;
    r->dbl = d.max_horiz_deformation_m;
    set_thesis(tables, r, sec, "thesis.horizontal_max_deformation_m");
    set_measured(tables, r, sec, "measured.max_horizontal_deformation_m", "Table 3.12");
    /* read (and so mark as known) the value quoted only in Markdown */
    ini_get_number(tables, sec, "recalculated_peak_horizontal_force_n", 1, 0.0, 1e5, &dummy);
    ini_report_unused(tables, sec);
    return 1;
}

typedef struct fig_result {
    const char *model;
    char title[128];
    drop_result q;
    drop_result d;
} fig_result;

static int fig_tests(mt_ctx *c, ini_doc *models, ini_doc *tables, fig_result out[3], double limits[3])
{
    static const char *const secs[3] = { "model.evaluation", "model.4", "model.5" };
    double mass;
    double v;
    int i;
    if (!ini_get_number(tables, "fig_test", "mass_kg", 1, 1.0, 100.0, &mass) ||
        !ini_get_number(tables, "fig_test", "velocity_mps", 1, 0.1, 20.0, &v) ||
        !ini_get_number(tables, "fig_test", "limit.deflection_m", 1, 0.0, 1.0, &limits[0]) ||
        !ini_get_number(tables, "fig_test", "limit.rebound_m", 1, 0.0, 1.0, &limits[1]) ||
        !ini_get_number(tables, "fig_test", "limit.peak_force_n", 1, 0.0, 1e6, &limits[2])) {
        return 0;
    }
    ini_report_unused(tables, "fig_test");
    for (i = 0; i < 3; ++i) {
        drop_spec spec;
        mat_model_info info;
        char trial[32];
        mt_row *r;
        if (!mat_data_read_model(models, secs[i], &spec, &info)) {
            return 0;
        }
        spec.impactor_mass_kg = mass;
        spec.horiz_law = 0;
        spec.reported_offset_n = 0.0;
        spec.gravity_mps2 = 9.81; /* a physical drop */
        spec.v_down_mps = v;
        spec.v_horiz_mps = 0.0;
        out[i].model = secs[i];
        snprintf(out[i].title, sizeof out[i].title, "%s", info.title);
        run_both(&spec, &out[i].q, &out[i].d);
        snprintf(trial, sizeof trial, "FIG-%s", secs[i] + strlen("model."));
        r = add_row(c, "2.1.2", trial, "peak_force_n", "FIG test: peak force (N)");
        r->fixed = out[i].q.peak_top_n;
        r->dbl = out[i].d.peak_top_n;
        r = add_row(c, "2.1.2", trial, "max_deformation_m", "FIG test: deflection (m)");
        r->fixed = out[i].q.max_deformation_m;
        r->dbl = out[i].d.max_deformation_m;
    }
    return 1;
}

static double pct(double ours_v, double ref)
{
    return (ref != 0.0) ? 100.0 * (ours_v - ref) / fabs(ref) : 0.0;
}

static double agreement_pct(const mt_row *r)
{
    double scale = fabs(r->dbl);
    if (scale < 1e-12) {
        return 0.0;
    }
    return 100.0 * fabs(r->fixed - r->dbl) / scale;
}

static const char *table_note(const char *table)
{
    if (strcmp(table, "3.14") == 0) {
        return "Model 1 (one spring-damper, 24 kg). Reproduced WITHOUT gravity: the thesis computed Table 3.14 gravity-free (MODEL-NOTES 1.1).";
    }
    if (strcmp(table, "3.15") == 0) {
        return "Model 2. Reproduced WITHOUT gravity and with the reported force = spring force - 769 N, the thesis's 'inertia term' (section 3.7.3; MODEL-NOTES 1.1).";
    }
    if (strcmp(table, "3.16") == 0) {
        return "Model 3 (3.7 kg + 26.4 kg). Reproduced WITHOUT gravity. The thesis prints no time to peak; its deformations are smaller than the top mass's travel (ours), so their definition is unclear (MODEL-NOTES 1.1).";
    }
    if (strcmp(table, "3.17") == 0) {
        return "Model 4 (3.7 + 2.4 + 24 kg). Reproduced WITH gravity (9.81 m/s^2): the only one of the four tables computed with gravity (MODEL-NOTES 1.1). No time to peak printed. The force includes the resting mat's own weight (about 60 N), as the thesis's numbers appear to: with the plate zeroed, trial 2151 would be -1.05 % instead of -0.3 %.";
    }
    if (strcmp(table, "3.9") == 0) {
        return "Model 5 with gravity on the oblique trial 60lb (5.6 m/s down, 2.6 m/s across). The thesis's force curves survive only in lost Figures 3.33/3.35; section 3.9 quotes a 0.11 m vertical deformation.";
    }
    if (strcmp(table, "3.8") == 0) {
        return "Polynomial horizontal model (section 3.8.1, 12 kg horizontal mass) on 60lb, acting while the impactor is in vertical contact. The thesis quotes a 0.06 m simulated horizontal deformation (section 3.8.2); its force curve is the lost Figure 3.34.";
    }
    return "";
}

static void print_markdown(const mt_ctx *c, const fig_result fig[3], const double limits[3])
{
    int i;
    const char *current = "";
    double worst = 0.0;
    const mt_row *worst_row = NULL;
    printf("# Chapter 3 landing-mat tables: thesis vs ours\n\n");
    printf("'ours' = the %s build of the core (Q32.32 fixed point unless --number double); "
           "'error %%' = (ours - thesis) / thesis; 'gap %%' = (ours - measured) / measured, the "
           "model-vs-experiment gap.\n", c->number);
    for (i = 0; i < c->n_rows; ++i) {
        const mt_row *r = &c->rows[i];
        char thesis_s[32] = "";
        char err_s[32] = "";
        char meas_s[48] = "";
        char gap_s[32] = "";
        double v = ours(c, r);
        double ag = agreement_pct(r);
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
                   current, table_note(current));
            printf("| trial | quantity | thesis | ours | error %% | measured (source) | gap %% |\n");
            printf("|---|---|---:|---:|---:|---|---:|\n");
        }
        if (r->has_thesis) {
            snprintf(thesis_s, sizeof thesis_s, "%.4g", r->thesis);
            snprintf(err_s, sizeof err_s, "%+.2f", pct(v, r->thesis));
        } else {
            snprintf(thesis_s, sizeof thesis_s, "-");
            snprintf(err_s, sizeof err_s, "-");
        }
        if (r->has_measured) {
            snprintf(meas_s, sizeof meas_s, "%.4g (%s)", r->measured, r->measured_src);
            snprintf(gap_s, sizeof gap_s, "%+.1f", pct(v, r->measured));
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
           limits[2], limits[0], limits[1]);
    printf("|---|---:|---:|---:|---|---|---|---|\n");
    for (i = 0; i < 3; ++i) {
        const drop_result *r = (strcmp(c->number, "double") == 0) ? &fig[i].d : &fig[i].q;
        int f_ok = r->peak_top_n <= limits[2];
        int d_ok = r->max_deformation_m <= limits[0];
        int b_ok = r->rebound_height_m <= limits[1];
        printf("| %s (%s) | %.0f | %.4f | %.4f | %s | %s | %s | %s |\n", fig[i].model, fig[i].title, r->peak_top_n,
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

static void print_csv(const mt_ctx *c)
{
    int i;
    printf("table,trial,quantity,thesis,ours,error_pct\n");
    for (i = 0; i < c->n_rows; ++i) {
        const mt_row *r = &c->rows[i];
        double v = ours(c, r);
        if (r->has_thesis) {
            printf("%s,%s,%s,%.10g,%.10g,%.4f\n", r->table, r->trial, r->quantity, r->thesis, v, pct(v, r->thesis));
        } else {
            printf("%s,%s,%s,,%.10g,\n", r->table, r->trial, r->quantity, v);
        }
    }
    /* the assumptions cannot go into the CSV without breaking its format */
    fprintf(stderr, "note: %s\nnote: %s\nnote: %s\nnote: %s\n", table_note("3.14"), table_note("3.15"),
            table_note("3.16"), table_note("3.17"));
}

static void print_agreement(const mt_ctx *c)
{
    int i;
    printf("table,trial,quantity,fixed,double,diff_pct\n");
    for (i = 0; i < c->n_rows; ++i) {
        const mt_row *r = &c->rows[i];
        printf("%s,%s,%s,%.10g,%.10g,%.3e\n", r->table, r->trial, r->quantity, r->fixed, r->dbl, agreement_pct(r));
    }
}

/* The acceptance tolerances of the foundation issue, as a self-check. */
static int check_tolerances(const mt_ctx *c)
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
        if (tol > 0.0 && fabs(pct(r->fixed, r->thesis)) > tol) {
            fprintf(stderr, "check: table %s trial %s %s: ours %.6g vs thesis %.6g (%.2f %% > %.1f %%)\n", r->table,
                    r->trial, r->quantity, r->fixed, r->thesis, pct(r->fixed, r->thesis), tol);
            failures++;
        }
        if (is_ch3 && agreement_pct(r) > 0.01) {
            fprintf(stderr, "check: table %s trial %s %s: fixed %.10g vs double %.10g differ by %.3e %% (> 0.01 %%)\n",
                    r->table, r->trial, r->quantity, r->fixed, r->dbl, agreement_pct(r));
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
    static mt_ctx ctx;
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
    fig_result fig[3];
    double limits[3] = { 0.0, 0.0, 0.0 };
    int ok = 1;
    memset(&ctx, 0, sizeof ctx);
    ctx.number = "fixed";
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
            ctx.number = (strcmp(optarg, "fixed") == 0) ? "fixed" : "double";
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
    data_load(&models, data_root, MODELS_FILE);
    data_load(&tables, data_root, TABLES_FILE);
    if (models.errors == 0 && tables.errors == 0) {
        ok &= vertical_tables(&ctx, &models, &tables);
        ok &= oblique_60lb(&ctx, &models, &tables);
        ok &= fig_tests(&ctx, &models, &tables, fig, limits);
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
        print_agreement(&ctx);
    } else if (strcmp(format, "csv") == 0) {
        print_csv(&ctx);
    } else {
        print_markdown(&ctx, fig, limits);
    }
    if (check && check_tolerances(&ctx) > 0) {
        return CLI_FAIL;
    }
    return CLI_OK;
}
