/*
 * rig_opts.c — the options `landing rig` and `landing bench-rig` share
 * (--forecast, --rt-priority), parsed once so the two commands accept and
 * reject the same spellings with the same messages.
 */
#include <stdlib.h>
#include <string.h>

#include "host/rig/profile.h"
#include "rig_opts.h"

int cli_rig_forecast_mode(const char *cmd, const char *arg, int *mode)
{
    if (strcmp(arg, "inline") == 0) {
        *mode = RIG_FC_INLINE;
    } else if (strcmp(arg, "thread") == 0) {
        *mode = RIG_FC_THREAD;
    } else {
        return cli_usage_error(cmd, "--forecast must be inline or thread, not '%s'", arg);
    }
    return CLI_OK;
}

int cli_rig_priority(const char *cmd, const char *arg, int max, int *priority)
{
    char *end = NULL;
    long v = strtol(arg, &end, 10);
    if (end == arg || *end != '\0' || v < 0 || v > max) {
        return cli_usage_error(cmd, "--rt-priority must be 0..%d, not '%s'", max, arg);
    }
    *priority = (int)v;
    return CLI_OK;
}
