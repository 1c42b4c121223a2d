/*
 * data_src.h — where the harness reads its data from: the copy of data/
 * embedded at build time (default), or a directory given with --data.
 */
#ifndef LM_MODEL_DATA_SRC_H
#define LM_MODEL_DATA_SRC_H

#include "ini.h"

typedef struct embedded_file {
    const char *path;
    const char *text;
} embedded_file;

extern const embedded_file embedded_files[];

/* Load rel_path (e.g. "data/mat/ch3-models.ini") from data_root (the
 * directory that holds data/, or NULL for the embedded copy). Returns the
 * number of errors; messages name the file. */
int data_load(ini_doc *doc, const char *data_root, const char *rel_path);
/* The embedded text of rel_path, or NULL. */
const char *data_embedded_text(const char *rel_path);

#endif
