/*
 * diag_export.h — `landing diagnose --opensim DIR`: per trial, the
 * measured ground reaction and the base and extended models' landings as
 * OpenSim files (host/io/landing_export.h; docs/OPENSIM.md).
 */
#ifndef LM_CLI_DIAG_EXPORT_H
#define LM_CLI_DIAG_EXPORT_H

#include "host/diagnose/diag.h"

/* Returns 0, or -1 after printing the error. */
int diag_export_opensim(const char *dir, const diag_trial *trials, int n, const diag_result *res);

#endif
