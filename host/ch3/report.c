/*
 * report.c — the Chapter 3 report: load the data, run the models,
 * write every table (see report.h). The Markdown goes to a temporary
 * file first and is copied out only when the data had no errors, so a
 * broken data file never yields a half-written report.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host/model/data_src.h"
#include "report_internal.h"

static void intro(rc3_ctx *c)
{
    fprintf(c->out,
            "## Chapter 3 — the landing mat (Tables 3.1–3.19)\n\n"
            "Every table of Chapter 3, as transcribed in data/thesis/ch3-measured.ini and ch3-tables.ini. "
            "'ours' is the fixed-point (Q32.32) build of the core, the product; every model value is also run "
            "in double and the worst fixed-vs-double difference is given under each table. 'difference' is "
            "(ours − thesis) / thesis, or ours − thesis in percentage points (pp) where the values are "
            "themselves percentages. The note column says what a row compares: a thesis model result against "
            "our run of the model (with its tolerance: 'ok' or '**outside**'); a number the thesis computed "
            "from other printed numbers against our recomputation ('rounds to the printed value' or not); or a "
            "measurement against our model's prediction ('model vs measurement': the model-vs-experiment gap, "
            "which the thesis's own models have too, not a reproduction error).\n");
}

static void write_tables(rc3_ctx *c)
{
    intro(c);
    rc3_write_vertical_measured(c);  /* 3.1–3.8 */
    rc3_write_oblique_measured(c);   /* 3.9–3.13 */
    rc3_write_model_tables(c);       /* 3.14–3.17 */
    rc3_write_horizontal_fit(c);     /* 3.18 */
    rc3_write_sensitivity(c);        /* 3.19 */
}

static int copy_out(FILE *from, FILE *to)
{
    char buf[8192];
    size_t n;
    rewind(from);
    while ((n = fread(buf, 1, sizeof buf, from)) > 0) {
        if (fwrite(buf, 1, n, to) != n) {
            return 0;
        }
    }
    return !ferror(from) && fflush(to) == 0 && !ferror(to);
}

static int total_errors(const rc3_ctx *c)
{
    return c->models.errors + c->tables.errors + c->measured.errors;
}

int report_ch3_write(FILE *md, const char *data_root, report_ch3_result *res_out)
{
    report_ch3_result local;
    report_ch3_result *res;
    rc3_ctx *c = calloc(1, sizeof *c);
    FILE *tmp = NULL;
    int rc = 0;
    int ok = 0;
    memset(&local, 0, sizeof local);
    res = res_out != NULL ? res_out : &local;
    memset(res, 0, sizeof *res);
    if (c == NULL || (c->mt = calloc(1, sizeof *c->mt)) == NULL) {
        fprintf(stderr, "landing report-ch3: out of memory\n");
        free(c);
        return 2;
    }
    c->res = res;
    c->mt->who = "landing report-ch3";
    data_load(&c->models, data_root, MT_MODELS_FILE);
    data_load(&c->tables, data_root, MT_TABLES_FILE);
    data_load(&c->measured, data_root, REPORT_CH3_MEASURED_FILE);
    if (total_errors(c) == 0) {
        ok = mat_tables_compute(c->mt, &c->models, &c->tables);
        ok &= rc3_read_measured(c);
        if (ok && total_errors(c) == 0) {
            ok &= rc3_run_models(c);
        }
        if (ok && total_errors(c) == 0) {
            tmp = tmpfile();
            if (tmp == NULL) {
                perror("landing report-ch3: temporary file");
                rc = 2;
            } else {
                c->out = tmp;
                write_tables(c);
                /* anything in the data nobody read is a misspelling or a stray value */
                ini_report_unused(&c->models, NULL);
                ini_report_unused(&c->tables, NULL);
                ini_report_unused(&c->measured, NULL);
            }
        }
    }
    res->drop_runs += c->mt->n_runs;
    res->fixed_flags |= c->mt->fixed_flags;
    res->data_errors = total_errors(c);
    if (rc == 0 && (res->data_errors > 0 || !ok || tmp == NULL)) {
        fprintf(stderr, "landing report-ch3: %d error(s) in the data; no report written\n", res->data_errors);
        rc = 1;
    }
    if (rc == 0 && !copy_out(tmp, md)) {
        perror("landing report-ch3: writing the report");
        rc = 2;
    }
    if (tmp != NULL) {
        fclose(tmp);
    }
    ini_free(&c->models);
    ini_free(&c->tables);
    ini_free(&c->measured);
    free(c->mt);
    free(c);
    return rc;
}

void report_ch3_print_summary(FILE *out, const report_ch3_result *r)
{
    fprintf(out, "Chapter 3: %d tables (3.1-3.19)\n", r->tables);
    fprintf(out, "  thesis model results vs ours: %d/%d rows within tolerance; worst %+.2f %% (%s)\n",
            r->model_within, r->model_rows, r->worst_model_pct, r->worst_model);
    fprintf(out, "  Table 3.19 sensitivity: worst %+.2f pp (%s)\n", r->worst_sens_pp, r->worst_sens);
    fprintf(out, "  thesis arithmetic recomputed: %d/%d rows round to the printed value\n", r->arith_within,
            r->arith_rows);
    fprintf(out, "  measurement vs our model: %d rows; largest gap %+.1f %% (%s)\n", r->gap_rows, r->worst_gap_pct,
            r->worst_gap);
    fprintf(out, "  fixed vs double: worst %.2e %% (%s); overflow flags %s; %d drop set-ups run\n",
            r->worst_fixed_double_pct, r->worst_fixed_double, r->fixed_flags ? "SET" : "none", r->drop_runs);
}
