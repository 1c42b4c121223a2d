/*
 * report_rows.c — reading measured tables into grids, and the
 * Markdown row writer that keeps the report's counts. See
 * report_internal.h.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

/* ---------------------------------------------------------------- grid */

int rc3_printed_decimals(const ini_doc *doc, const char *section, const char *key)
{
    const ini_entry *e = ini_find(doc, section, key);
    const char *dot;
    int n = 0;
    if (e == NULL || (dot = strchr(e->value, '.')) == NULL) {
        return 0;
    }
    for (++dot; *dot >= '0' && *dot <= '9'; ++dot) {
        n++;
    }
    return n;
}

int rc3_grid_read(ini_doc *doc, const char *id, const rc3_col *cols, int n_cols, rc3_grid *g)
{
    char prefix[64];
    const char *secs[RC3_GRID_ROWS + 1];
    int n;
    int r;
    int errors_before = doc->errors;
    memset(g, 0, sizeof *g);
    g->cols = cols;
    g->n_cols = n_cols < RC3_GRID_COLS ? n_cols : RC3_GRID_COLS;
    snprintf(prefix, sizeof prefix, "table.%s.", id);
    n = ini_sections_with_prefix(doc, prefix, secs, RC3_GRID_ROWS + 1);
    if (n == 0) {
        ini_error(doc, 0, "no [%s*] sections: Table %s is missing", prefix, id);
        return 0;
    }
    if (n > RC3_GRID_ROWS) {
        ini_error(doc, 0, "Table %s has more than %d rows", id, RC3_GRID_ROWS);
        n = RC3_GRID_ROWS;
    }
    g->n_rows = n;
    for (r = 0; r < n; ++r) {
        int k;
        snprintf(g->row[r], sizeof g->row[r], "%s", secs[r] + strlen(prefix));
        for (k = 0; k < g->n_cols; ++k) {
            g->v[r][k] = NAN;
            ini_get_number(doc, secs[r], cols[k].key, 1, cols[k].min, cols[k].max, &g->v[r][k]);
            g->decimals[r][k] = rc3_printed_decimals(doc, secs[r], cols[k].key);
        }
        ini_report_unused(doc, secs[r]);
    }
    return doc->errors == errors_before;
}

int rc3_grid_find(const rc3_grid *g, const char *row)
{
    int r;
    for (r = 0; r < g->n_rows; ++r) {
        if (strcmp(g->row[r], row) == 0) {
            return r;
        }
    }
    return -1;
}

void rc3_grid_abs_range(const rc3_grid *g, int col, double *lo, double *hi)
{
    int r;
    *lo = INFINITY;
    *hi = -INFINITY;
    for (r = 0; r < g->n_rows; ++r) {
        *lo = fmin(*lo, fabs(g->v[r][col]));
        *hi = fmax(*hi, fabs(g->v[r][col]));
    }
}

const mt_row *rc3_mt_find(const mt_set *mt, const char *table, const char *trial, const char *quantity)
{
    int i;
    for (i = 0; i < mt->n_rows; ++i) {
        const mt_row *r = &mt->rows[i];
        if (strcmp(r->table, table) == 0 && strcmp(r->trial, trial) == 0 && strcmp(r->quantity, quantity) == 0) {
            return r;
        }
    }
    return NULL;
}

/* ---------------------------------------------------------- row writer */

void rc3_val_init(rc3_val *v, rc3_kind kind)
{
    memset(v, 0, sizeof *v);
    v->kind = kind;
    v->has_double = 1;
}

int rc3_val_thesis(rc3_val *v, ini_doc *doc, const char *section, const char *key, double min, double max)
{
    v->has_thesis = ini_get_number(doc, section, key, 1, min, max, &v->thesis);
    v->thesis_decimals = rc3_printed_decimals(doc, section, key);
    return v->has_thesis;
}

const char *rc3_title(rc3_ctx *c, ini_doc *doc, const char *id, char *buf, size_t size)
{
    char sec[32];
    (void)c;
    snprintf(sec, sizeof sec, "table.%s", id);
    if (!ini_get_string(doc, sec, "title", 1, buf, size)) {
        snprintf(buf, size, "(caption missing)");
    }
    ini_report_unused(doc, sec);
    return buf;
}

void rc3_table_begin(rc3_ctx *c, const char *id, const char *title, const char *ours_is)
{
    memset(&c->tab, 0, sizeof c->tab);
    snprintf(c->tab.id, sizeof c->tab.id, "%s", id);
    fprintf(c->out, "\n### Table %s — %s\n\n", id, title);
    fprintf(c->out, "ours: %s\n\n", ours_is);
    fprintf(c->out, "| trial | quantity | thesis | ours | difference | note |\n");
    fprintf(c->out, "|---|---|---:|---:|---:|---|\n");
    c->res->tables++;
}

static void set_worst(double *worst, char *where, double value, const char *table, const char *row,
                      const char *quantity)
{
    if (fabs(value) > fabs(*worst) || where[0] == '\0') {
        *worst = value;
        snprintf(where, REPORT_CH3_WHERE_MAX, "Table %s, %s, %s", table, row, quantity);
    }
}

static void fmt_ours(char *buf, size_t size, const rc3_val *v)
{
    if (!v->has_ours) {
        snprintf(buf, size, "%s", v->ours_text != NULL ? v->ours_text : "—");
    } else if (v->points) {
        snprintf(buf, size, "%+.2f", v->fixed);
    } else if (v->has_thesis) {
        int dec = v->thesis_decimals + (fabs(v->fixed) >= 100.0 ? 1 : 2);
        snprintf(buf, size, "%.*f", dec > 6 ? 6 : dec, v->fixed);
    } else {
        snprintf(buf, size, "%.4g", v->fixed);
    }
}

/* the fixed-vs-double bookkeeping of one value */
static void quantisation(rc3_ctx *c, const char *row, const char *quantity, const rc3_val *v)
{
    double rel;
    char where[128];
    if (!v->has_ours || !v->has_double) {
        return;
    }
    c->tab.n_model_values++;
    snprintf(where, sizeof where, "%s, %s", row, quantity);
    if (v->points) {
        double pp = fabs(v->fixed - v->dbl);
        c->tab.n_pp_values++;
        if (pp > c->tab.worst_pp) {
            c->tab.worst_pp = pp;
        }
        return;
    }
    rel = (fabs(v->dbl) > 1e-12) ? 100.0 * fabs(v->fixed - v->dbl) / fabs(v->dbl) : 0.0;
    if (rel > c->tab.worst_rel_pct || c->tab.worst_where[0] == '\0') {
        c->tab.worst_rel_pct = rel;
        snprintf(c->tab.worst_where, sizeof c->tab.worst_where, "%s", where);
    }
    if (rel > c->res->worst_fixed_double_pct || c->res->worst_fixed_double[0] == '\0') {
        c->res->worst_fixed_double_pct = rel;
        snprintf(c->res->worst_fixed_double, REPORT_CH3_WHERE_MAX, "Table %s, %s", c->tab.id, where);
    }
}

void rc3_row(rc3_ctx *c, const char *row, const char *quantity, const rc3_val *v)
{
    char thesis_s[32] = "—";
    char ours_s[96];
    char diff_s[32] = "";
    char note[256] = "";
    int compared = v->has_thesis && v->has_ours && v->kind != RC3_NONE;
    double diff = 0.0;
    report_ch3_result *res = c->res;
    if (v->has_thesis) {
        snprintf(thesis_s, sizeof thesis_s, "%.*f", v->thesis_decimals, v->thesis);
    }
    fmt_ours(ours_s, sizeof ours_s, v);
    if (compared) {
        diff = v->points ? v->fixed - v->thesis : mt_pct(v->fixed, v->thesis);
        snprintf(diff_s, sizeof diff_s, v->points ? "%+.2f pp" : "%+.2f %%", diff);
    }
    switch (v->kind) {
    case RC3_MODEL:
        if (compared) {
            int ok = fabs(diff) <= v->tol;
            res->model_rows++;
            res->model_within += ok;
            snprintf(note, sizeof note, ok ? "ok (within %.3g %s)" : "**outside** %.3g %s", v->tol, v->points ? "pp" : "%");
            if (v->points) {
                set_worst(&res->worst_sens_pp, res->worst_sens, diff, c->tab.id, row, quantity);
            } else {
                set_worst(&res->worst_model_pct, res->worst_model, diff, c->tab.id, row, quantity);
            }
        }
        break;
    case RC3_ARITH:
        if (compared) {
            double half = 0.5 * pow(10.0, -v->thesis_decimals);
            int ok = fabs(v->fixed - v->thesis) <= half * (1.0 + 1e-9);
            res->arith_rows++;
            res->arith_within += ok;
            snprintf(note, sizeof note, ok ? "ok (rounds to the printed value)" : "**does not round to the printed value**");
        }
        break;
    case RC3_GAP:
        if (compared) {
            res->gap_rows++;
            set_worst(&res->worst_gap_pct, res->worst_gap, diff, c->tab.id, row, quantity);
            snprintf(note, sizeof note, "model vs measurement");
        }
        break;
    case RC3_INFO:
        res->none_rows++;
        snprintf(note, sizeof note, "not counted");
        break;
    case RC3_NONE:
    default:
        res->none_rows++;
        break;
    }
    if (v->note[0] != '\0') {
        size_t len = strlen(note);
        snprintf(note + len, sizeof note - len, "%s%s", len ? "; " : "", v->note);
    }
    quantisation(c, row, quantity, v);
    fprintf(c->out, "| %s | %s | %s | %s | %s | %s |\n", row, quantity, thesis_s, ours_s, diff_s, note);
}

void rc3_note_quantisation(rc3_ctx *c, const char *row, const char *quantity, double fixed, double dbl, int points)
{
    rc3_val v;
    rc3_val_init(&v, RC3_NONE);
    v.has_ours = 1;
    v.fixed = fixed;
    v.dbl = dbl;
    v.points = points;
    quantisation(c, row, quantity, &v);
}

void rc3_table_end(rc3_ctx *c, const char *notes)
{
    fprintf(c->out, "\n");
    if (c->tab.n_model_values > 0) {
        int n_rel = c->tab.n_model_values - c->tab.n_pp_values;
        fprintf(c->out, "Fixed point vs double:");
        if (n_rel > 0) {
            fprintf(c->out, " worst difference %.2e %% (%s) over %d model values", c->tab.worst_rel_pct,
                    c->tab.worst_where, n_rel);
        }
        if (c->tab.n_pp_values > 0) {
            fprintf(c->out, "%s worst %.2e pp over %d %% changes", n_rel > 0 ? ";" : "", c->tab.worst_pp,
                    c->tab.n_pp_values);
        }
        fprintf(c->out, ".\n");
    } else {
        fprintf(c->out, "Fixed point vs double: no model run in this table.\n");
    }
    if (notes != NULL && notes[0] != '\0') {
        fprintf(c->out, "\n%s\n", notes);
    }
}
