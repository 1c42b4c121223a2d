/*
 * rig_opts.c — the option handling `landing rig` and `landing bench-rig`
 * share (rig_opts.h).
 */
#include "rig_opts.h"

#include <string.h>

#include "args.h"

void cli_rig_opts_init(rig_loop_opts *o)
{
    memset(o, 0, sizeof *o);
    o->forecast_mode = -1;
    o->lock_memory = -1;
    o->fifo_priority = -1;
}

int cli_rig_shared_opt(const char *cmd, int opt, const char *arg, int max_priority, rig_loop_opts *o)
{
    static const char *const modes[] = { "inline", "thread", NULL };
    int i = 0;
    switch (opt) {
    case 'f':
        if (cli_arg_choice(cmd, "--forecast", arg, modes, &i) != CLI_OK) {
            return CLI_USAGE;
        }
        o->forecast_mode = i == 0 ? RIG_FC_INLINE : RIG_FC_THREAD;
        return CLI_OK;
    case 'q': return cli_arg_int(cmd, "--rt-priority", arg, 0, max_priority, &o->fifo_priority);
    case 'R': o->record_path = arg; return CLI_OK;
    case 'e': o->events_path = arg; return CLI_OK;
    default: return CLI_NOT_MINE;
    }
}

int cli_rig_open_socketcan(const char *iface, const rig_profile *prof, hal_can **can)
{
    hal_socketcan_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.rcvbuf_bytes = prof->rcvbuf_bytes;
    return hal_socketcan_open(can, iface, &cfg);
}
