/*
 * text_table.c — see text_table.h.
 */
#include "text_table.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "host/model/numtext.h"

#define MAX_PRINTED 20

typedef struct reader {
    const char *path;
    char *buf;
    size_t len;
    size_t pos;
    long line;
    long bad;            /* bad fields / rows, all counted */
} reader;

static int read_all(reader *rd, char *err, size_t err_size)
{
    FILE *f = fopen(rd->path, "rb");
    long size;
    if (f == NULL) {
        snprintf(err, err_size, "%s: %s", rd->path, strerror(errno));
        return -1;
    }
    if (fseek(f, 0, SEEK_END) != 0 || (size = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        snprintf(err, err_size, "%s: cannot tell its size", rd->path);
        return -1;
    }
    if (size > TT_MAX_BYTES) {
        fclose(f);
        snprintf(err, err_size, "%s: %ld bytes, more than the %ld this reader takes", rd->path, size, TT_MAX_BYTES);
        return -1;
    }
    rd->buf = malloc((size_t)size + 1);
    if (rd->buf == NULL || fread(rd->buf, 1, (size_t)size, f) != (size_t)size) {
        fclose(f);
        snprintf(err, err_size, "%s: cannot read it", rd->path);
        return -1;
    }
    fclose(f);
    rd->len = (size_t)size;
    rd->buf[rd->len] = '\0';
    if (memchr(rd->buf, '\0', rd->len) != NULL) {
        snprintf(err, err_size, "%s: byte offset %ld: a NUL byte: not a text file",
                 rd->path, (long)((char *)memchr(rd->buf, '\0', rd->len) - rd->buf));
        return -1;
    }
    return 0;
}

/* the next line, its end (CR LF or LF) cut off in place; NULL at the end */
static char *next_line(reader *rd)
{
    char *s;
    char *e;
    if (rd->pos >= rd->len) {
        return NULL;
    }
    s = rd->buf + rd->pos;
    e = memchr(s, '\n', rd->len - rd->pos);
    if (e == NULL) {
        e = rd->buf + rd->len;
        rd->pos = rd->len;
    } else {
        rd->pos = (size_t)(e - rd->buf) + 1;
    }
    *e = '\0';
    if (e > s && e[-1] == '\r') {
        e[-1] = '\0';
    }
    rd->line++;
    return s;
}

static int blank(const char *s)
{
    while (*s == ' ' || *s == '\t') {
        s++;
    }
    return *s == '\0';
}

/* split s in place into fields; returns their count (at most max, -1 if more) */
static int split(char *s, char delim, char **field, int max)
{
    int n = 0;
    while (1) {
        char *end;
        char *e;
        if (delim == ' ') {
            while (*s == ' ' || *s == '\t') {
                s++;
            }
            if (*s == '\0') {
                return n;
            }
        }
        if (n >= max) {
            return -1;
        }
        end = delim == ' ' ? s + strcspn(s, " \t") : s + strcspn(s, delim == '\t' ? "\t" : ",");
        e = end;
        while (e > s && (e[-1] == ' ' || (delim == ',' && e[-1] == '\t'))) {
            e--;
        }
        while (*s == ' ' && s < e) {
            s++;
        }
        field[n++] = s;
        if (*end == '\0') {
            *e = '\0';
            return n;
        }
        *e = '\0';
        s = end + 1;
    }
}

static void bad(reader *rd, int col, const char *what, const char *text)
{
    rd->bad++;
    if (rd->bad <= MAX_PRINTED) {
        if (col > 0) {
            fprintf(stderr, "%s:%ld: column %d: '%.40s' %s\n", rd->path, rd->line, col, text, what);
        } else {
            fprintf(stderr, "%s:%ld: %s\n", rd->path, rd->line, what);
        }
    }
}

/* the row and column counts an OpenSim header states (-1: not stated), and where */
typedef struct header_counts {
    long rows, cols;
    long rows_line, cols_line;
    long bad_line;       /* a count that is not a whole number, or 0 */
} header_counts;

/* a header line "KEY=N" (s, n characters, trimmed): kept when KEY is a row or column count */
static void header_count(header_counts *hc, const char *s, size_t n, long line)
{
    static const char *const keys[4] = { "nRows", "datarows", "nColumns", "datacolumns" };
    char val[32];
    const char *eq = memchr(s, '=', n);
    size_t kl;
    int k;
    int which = -1;
    long v;
    if (eq == NULL) {
        return;
    }
    kl = (size_t)(eq - s);
    while (kl > 0 && (s[kl - 1] == ' ' || s[kl - 1] == '\t')) {
        kl--;
    }
    for (k = 0; k < 4; ++k) {
        if (strlen(keys[k]) == kl && strncasecmp(s, keys[k], kl) == 0) {
            which = k / 2; /* 0 rows, 1 columns */
        }
    }
    if (which < 0) {
        return;
    }
    n -= (size_t)(eq + 1 - s);
    s = eq + 1;
    while (n > 0 && (*s == ' ' || *s == '\t')) {
        s++;
        n--;
    }
    snprintf(val, sizeof val, "%.*s", (int)(n < sizeof val ? n : sizeof val - 1), s);
    if (n >= sizeof val || numtext_long(val, &v) != NUMTEXT_OK || v < 0) {
        hc->bad_line = line;
    } else if (which == 0) {
        hc->rows = v;
        hc->rows_line = line;
    } else {
        hc->cols = v;
        hc->cols_line = line;
    }
}

/* skip an OpenSim header: the lines up to `endheader`, if the first 100
 * lines have one (looked for without touching the buffer); its counts are
 * kept only when it has one */
static void skip_opensim_header(reader *rd, text_table *t)
{
    size_t pos = rd->pos;
    int k;
    header_counts hc = { -1, -1, 0, 0, 0 };
    for (k = 1; k <= 100 && pos < rd->len; ++k) {
        const char *s = rd->buf + pos;
        const char *e = memchr(s, '\n', rd->len - pos);
        size_t n = e != NULL ? (size_t)(e - s) : rd->len - pos;
        while (n > 0 && (s[n - 1] == '\r' || s[n - 1] == ' ' || s[n - 1] == '\t')) {
            n--;
        }
        while (n > 0 && (*s == ' ' || *s == '\t')) {
            s++;
            n--;
        }
        pos = e != NULL ? (size_t)(e - rd->buf) + 1 : rd->len;
        if (n == 9 && strncmp(s, "endheader", 9) == 0) {
            t->opensim = 1;
            t->hdr_rows = hc.rows;
            t->hdr_cols = hc.cols;
            t->hdr_rows_line = hc.rows_line;
            t->hdr_cols_line = hc.cols_line;
            if (hc.bad_line > 0) {
                long keep = rd->line;
                rd->line = hc.bad_line;
                bad(rd, 0, "the header's row or column count is not a whole number", "");
                rd->line = keep;
            }
            rd->pos = pos;
            rd->line += k;
            return;
        }
        header_count(&hc, s, n, rd->line + k);
    }
}

/* the counts an OpenSim header states against what the file has */
static int check_header_counts(const text_table *t, const char *path, char *err, size_t err_size)
{
    if (t->hdr_cols >= 0 && t->hdr_cols != t->n_cols) {
        snprintf(err, err_size, "%s:%ld: the header says %ld column(s), the file has %d: nothing imported", path,
                 t->hdr_cols_line, t->hdr_cols, t->n_cols);
        return -1;
    }
    if (t->hdr_rows >= 0 && t->hdr_rows != t->n_rows) {
        snprintf(err, err_size, "%s:%ld: the header says %ld row(s), the file has %ld%s: nothing imported", path,
                 t->hdr_rows_line, t->hdr_rows, t->n_rows,
                 t->hdr_rows > t->n_rows ? " (cut short, or rows lost)" : "");
        return -1;
    }
    return 0;
}

static int grow(text_table *t, long *cap)
{
    long nc = *cap ? *cap * 2 : 4096;
    double *v = realloc(t->v, (size_t)nc * (size_t)t->n_cols * sizeof(double));
    long *l;
    if (v == NULL) {
        return -1;
    }
    t->v = v;
    l = realloc(t->line, (size_t)nc * sizeof(long));
    if (l == NULL) {
        return -1;
    }
    t->line = l;
    *cap = nc;
    return 0;
}

/* one data row into t (or counted as bad) */
static int add_row(reader *rd, text_table *t, char *s, long *cap)
{
    char *field[TT_MAX_COLS];
    int n = split(s, t->delim, field, TT_MAX_COLS);
    int c;
    if (n != t->n_cols) {
        char msg[96];
        snprintf(msg, sizeof msg, "%d field(s), the first line has %d", n < 0 ? TT_MAX_COLS + 1 : n, t->n_cols);
        bad(rd, 0, msg, "");
        return 0;
    }
    if (t->n_rows >= *cap && grow(t, cap) != 0) {
        return -1;
    }
    for (c = 0; c < n; ++c) {
        numtext_status st = numtext_real(field[c], &t->v[t->n_rows * t->n_cols + c]);
        if (st != NUMTEXT_OK) {
            bad(rd, c + 1, numtext_problem(st), field[c]);
            return 0;
        }
    }
    t->line[t->n_rows++] = rd->line;
    return 0;
}

/* the first line: names, or already data; it sets the delimiter and the column count */
static int first_line(reader *rd, text_table *t, char *s, long *cap, char *err, size_t err_size)
{
    char copy[8192];
    char *field[TT_MAX_COLS];
    double x;
    int n;
    int c;
    int numbers = 1;
    t->delim = strchr(s, '\t') != NULL ? '\t' : strchr(s, ',') != NULL ? ',' : ' ';
    if (strlen(s) >= sizeof copy) {
        snprintf(err, err_size, "%s:%ld: the first line is longer than %zu characters", rd->path, rd->line,
                 sizeof copy - 1);
        return -1;
    }
    snprintf(copy, sizeof copy, "%s", s);
    n = split(copy, t->delim, field, TT_MAX_COLS);
    if (n <= 0) {
        snprintf(err, err_size, "%s:%ld: %s", rd->path, rd->line, n < 0 ? "more than 256 columns" : "no columns");
        return -1;
    }
    t->n_cols = n;
    for (c = 0; c < n; ++c) {
        numbers = numbers && numtext_real(field[c], &x) == NUMTEXT_OK;
    }
    if (numbers) {
        return add_row(rd, t, s, cap);
    }
    t->have_names = 1;
    for (c = 0; c < n; ++c) {
        snprintf(t->names[c], TT_NAME, "%s", field[c]);
    }
    return 0;
}

int text_table_read(const char *path, text_table *t, char *err, size_t err_size)
{
    reader rd;
    long cap = 0;
    char *s;
    int started = 0;
    memset(t, 0, sizeof *t);
    t->hdr_rows = t->hdr_cols = -1;
    memset(&rd, 0, sizeof rd);
    rd.path = path;
    if (read_all(&rd, err, err_size) != 0) {
        free(rd.buf);
        return -1;
    }
    skip_opensim_header(&rd, t);
    while ((s = next_line(&rd)) != NULL) {
        int r;
        if (blank(s)) {
            continue;
        }
        r = started ? add_row(&rd, t, s, &cap) : first_line(&rd, t, s, &cap, err, err_size);
        started = 1;
        if (r != 0) {
            if (err[0] == '\0') {
                snprintf(err, err_size, "%s: out of memory", path);
            }
            free(rd.buf);
            return -1;
        }
    }
    free(rd.buf);
    if (rd.bad > 0) {
        snprintf(err, err_size, "%s: %ld bad row(s) or field(s) (the first %d printed above): nothing imported", path,
                 rd.bad, MAX_PRINTED);
        return -1;
    }
    if (t->opensim && check_header_counts(t, path, err, err_size) != 0) {
        return -1;
    }
    if (t->n_rows < 2) {
        snprintf(err, err_size, "%s: %ld row(s) of data: not a recording", path, t->n_rows);
        return -1;
    }
    return 0;
}

void text_table_free(text_table *t)
{
    free(t->v);
    free(t->line);
    t->v = NULL;
    t->line = NULL;
}

int text_table_col(const text_table *t, const char *name)
{
    int c;
    for (c = 0; t->have_names && c < t->n_cols; ++c) {
        if (strcasecmp(t->names[c], name) == 0) {
            return c;
        }
    }
    return -1;
}
