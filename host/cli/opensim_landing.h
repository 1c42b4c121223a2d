/*
 * opensim_landing.h — one landing of a data trial (its Appendix K
 * activations, as `landing simulate` runs it) written as OpenSim files
 * (host/io/landing_export.h). `reproduce --opensim` writes the four vault
 * landings with models 1-3 this way.
 */
#ifndef LM_CLI_OPENSIM_LANDING_H
#define LM_CLI_OPENSIM_LANDING_H

/* Returns 0, or -1 after printing the error. */
int cli_export_landing(const char *cmd, const char *data_root, const char *trial, int model, const char *prefix);

#endif
