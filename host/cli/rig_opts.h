/*
 * rig_opts.h — option parsers shared by `landing rig` and `landing
 * bench-rig`. Each returns CLI_OK, or CLI_USAGE after printing the usage
 * error for command `cmd`.
 */
#ifndef LM_CLI_RIG_OPTS_H
#define LM_CLI_RIG_OPTS_H

#include "cli.h"

/* --forecast inline|thread -> RIG_FC_INLINE / RIG_FC_THREAD */
int cli_rig_forecast_mode(const char *cmd, const char *arg, int *mode);
/* --rt-priority N, 0..max (0 = normal scheduling) */
int cli_rig_priority(const char *cmd, const char *arg, int max, int *priority);

#endif
