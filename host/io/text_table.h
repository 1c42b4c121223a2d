/*
 * text_table.h — a text file of numbers as a table: column names (if the
 * file has them), rows of strictly read numbers, and where each row came
 * from (text_import.h gives the layout). Used by text_import.c only.
 */
#ifndef LM_IO_TEXT_TABLE_H
#define LM_IO_TEXT_TABLE_H

#include <stddef.h>

#define TT_MAX_COLS 256
#define TT_NAME 64
#define TT_MAX_BYTES (512L << 20) /* a larger file is refused, not read in part */

typedef struct text_table {
    int n_cols;
    int have_names;
    char names[TT_MAX_COLS][TT_NAME];
    int opensim;         /* an OpenSim header (to endheader) was read */
    long hdr_rows;       /* its nRows= (or datarows), -1 if it has none */
    long hdr_cols;       /* its nColumns= (or datacolumns), -1 if it has none */
    long hdr_rows_line;  /* the file lines those keys are on (messages) */
    long hdr_cols_line;
    char delim;          /* '\t', ',' or ' ' (blank runs) */
    long n_rows;
    double *v;           /* n_rows x n_cols */
    long *line;          /* file line of each row */
} text_table;

/* Read path. Returns 0, or -1 with err; bad fields are printed to stderr
 * (the first 20) and counted in err's message. An OpenSim header's row and
 * column counts, when it states them, must be the file's (a file cut short
 * or a row lost is refused, not read in part). */
int text_table_read(const char *path, text_table *t, char *err, size_t err_size);
void text_table_free(text_table *t);

/* column by name (case-insensitive), -1 if none */
int text_table_col(const text_table *t, const char *name);

#endif
