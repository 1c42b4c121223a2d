/*
 * storage.h — tables out, in OpenSim's storage format (.mot / .sto) and
 * as CSV (docs/OPENSIM.md says how to load them).
 *
 * .mot: a header of "name", "version=1", "nRows=N", "nColumns=M" (time
 * included), "inDegrees=yes|no", "endheader"; a tab-separated line of
 * column labels starting with "time"; then N rows, tab-separated, time
 * increasing. CSV: the labels, then the rows, comma-separated.
 */
#ifndef LM_IO_STORAGE_H
#define LM_IO_STORAGE_H

#include <stddef.h>

typedef struct io_table {
    const char *name;            /* the storage's name (first header line) */
    int n_cols;                  /* columns, time (column 0) included */
    const char *const *labels;   /* n_cols labels; labels[0] = "time" */
    long n_rows;
    const double *v;             /* n_rows x n_cols, row after row */
    int in_degrees;              /* the angles are in degrees */
} io_table;

/* Returns 0, or -1 with err (write error, or time not increasing at a row). */
int io_write_mot(const char *path, const io_table *t, char *err, size_t err_size);
int io_write_csv(const char *path, const io_table *t, char *err, size_t err_size);

#endif
