/*
 * mat_data.h — reading mat parameter sets ([model.*] sections) from data
 * files into drop-test specifications, with range checks.
 */
#ifndef LM_MODEL_MAT_DATA_H
#define LM_MODEL_MAT_DATA_H

#include "drop_run.h"
#include "ini.h"

typedef struct mat_model_info {
    char title[128];
    char table[32];
} mat_model_info;

/* Fill spec (mat, impactor, gravity, dt; velocities left 0) from
 * [section]. Returns 1 if the section was read without errors. Unknown
 * keys in the section are reported. */
int mat_data_read_model(ini_doc *doc, const char *section, drop_spec *spec, mat_model_info *info);

#endif
