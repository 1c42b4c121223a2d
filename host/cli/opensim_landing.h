/*
 * opensim_landing.h — one landing of a data trial (its Appendix K
 * activations, as `landing simulate` runs it) written as OpenSim files
 * (host/io/landing_export.h). `reproduce --opensim` writes the four vault
 * landings with models 1-3 this way, and each of its Chapter 5 fits
 * (cli_export_spec on the fitted spec).
 */
#ifndef LM_CLI_OPENSIM_LANDING_H
#define LM_CLI_OPENSIM_LANDING_H

#include "host/model/gm_spec.h"

/* Returns 0, or -1 after printing the error. */
int cli_export_landing(const char *cmd, const char *data_root, const char *trial, int model, const char *prefix);
/* spec (touchdown computed) run in fixed point for its duration and written
 * under prefix; name goes into the files' headers. Returns 0 or -1 (printed). */
int cli_export_spec(const char *cmd, const gm_spec *spec, const char *name, const char *prefix);

#endif
