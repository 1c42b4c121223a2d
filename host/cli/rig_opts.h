/*
 * rig_opts.h — what `landing rig` and `landing bench-rig` share: the loop
 * options' defaults, the options both accept (--forecast, --rt-priority,
 * --record, --events), and opening SocketCAN with the profile's receive
 * buffer, so the two commands accept and reject the same spellings with
 * the same messages.
 */
#ifndef LM_CLI_RIG_OPTS_H
#define LM_CLI_RIG_OPTS_H

#include "cli.h"
#include "hal/can_if.h"
#include "host/rig/loop.h"

/* Zero the options and mark forecast mode, memory locking and priority
 * "from the profile" (-1). */
void cli_rig_opts_init(rig_loop_opts *o);

/* Handle getopt result opt (with optarg arg) if it is one of the shared
 * options, whose getopt letters are 'f' --forecast, 'q' --rt-priority
 * (0..max_priority), 'R' --record, 'e' --events. Returns CLI_OK if handled,
 * CLI_USAGE after the usage error, CLI_NOT_MINE for any other option. */
#define CLI_NOT_MINE (-1)
int cli_rig_shared_opt(const char *cmd, int opt, const char *arg, int max_priority, rig_loop_opts *o);

/* Open SocketCAN interface iface with the receive buffer the profile asks
 * for; 0 or -errno (hal_socketcan_open). */
int cli_rig_open_socketcan(const char *iface, const rig_profile *prof, hal_can **can);

#endif
