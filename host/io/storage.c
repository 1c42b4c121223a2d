/*
 * storage.c — see storage.h.
 */
#include "storage.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static int check(const char *path, const io_table *t, char *err, size_t err_size)
{
    long k;
    int c;
    if (t->n_cols < 2 || t->n_rows < 1 || strcmp(t->labels[0], "time") != 0) {
        snprintf(err, err_size, "%s: nothing to write (a table needs time and one column)", path);
        return -1;
    }
    for (k = 0; k < t->n_rows; ++k) {
        for (c = 0; c < t->n_cols; ++c) {
            if (!isfinite(t->v[k * t->n_cols + c])) {
                snprintf(err, err_size, "%s: row %ld, column %s is not a number: not written", path, k + 1,
                         t->labels[c]);
                return -1;
            }
        }
        if (k > 0 && !(t->v[k * t->n_cols] > t->v[(k - 1) * t->n_cols])) {
            snprintf(err, err_size, "%s: time does not increase at row %ld: not written", path, k + 1);
            return -1;
        }
    }
    return 0;
}

static void write_rows(FILE *f, const io_table *t, char sep)
{
    long k;
    int c;
    for (c = 0; c < t->n_cols; ++c) {
        if (c > 0) {
            fputc(sep, f);
        }
        fputs(t->labels[c], f);
    }
    fputc('\n', f);
    for (k = 0; k < t->n_rows; ++k) {
        fprintf(f, "%.6f", t->v[k * t->n_cols]);
        for (c = 1; c < t->n_cols; ++c) {
            fprintf(f, "%c%.8g", sep, t->v[k * t->n_cols + c]);
        }
        fputc('\n', f);
    }
}

static int finish(FILE *f, const char *path, char *err, size_t err_size)
{
    int bad = ferror(f);
    if (fclose(f) != 0 || bad) {
        snprintf(err, err_size, "%s: write error", path);
        return -1;
    }
    return 0;
}

int io_write_mot(const char *path, const io_table *t, char *err, size_t err_size)
{
    FILE *f;
    if (check(path, t, err, err_size) != 0) {
        return -1;
    }
    f = fopen(path, "w");
    if (f == NULL) {
        snprintf(err, err_size, "%s: %s", path, strerror(errno));
        return -1;
    }
    fprintf(f, "%s\nversion=1\nnRows=%ld\nnColumns=%d\ninDegrees=%s\nendheader\n", t->name, t->n_rows, t->n_cols,
            t->in_degrees ? "yes" : "no");
    write_rows(f, t, '\t');
    return finish(f, path, err, err_size);
}

int io_write_csv(const char *path, const io_table *t, char *err, size_t err_size)
{
    FILE *f;
    if (check(path, t, err, err_size) != 0) {
        return -1;
    }
    f = fopen(path, "w");
    if (f == NULL) {
        snprintf(err, err_size, "%s: %s", path, strerror(errno));
        return -1;
    }
    write_rows(f, t, ',');
    return finish(f, path, err, err_size);
}
