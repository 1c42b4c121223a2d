/*
 * cmd_rig.c — `landing rig`: the live rig mode (host/rig/README.md). Streams
 * the model's predictions onto the bus from touchdown on, one per sample;
 * or, with --offline, computes the same frames from a recorded trial.
 */
#include <errno.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/can_if.h"
#include "host/rig/loop.h"
#include "host/rig/profile.h"
#include "args.h"
#include "cli.h"
#include "rig_opts.h"

static volatile sig_atomic_t stop_flag;

static void on_signal(int sig)
{
    (void)sig;
    stop_flag = 1;
}

static void help(void)
{
    printf("usage: landing rig --profile FILE (--can IFACE | --replay LOG [--timed] | --offline LOG)\n"
           "                   [--record FILE] [--events FILE] [--pred-out FILE] [--forecast inline|thread]\n"
           "                   [--rt-priority N] [--no-mlock] [--seconds S] [--forecast-eval MS,...] [--data DIR]\n\n"
           "Live rig mode: armed -> touchdown on the force plate -> the fixed-point model from the TD_*\n"
           "frames (or the profile's trial) stepped with every sample -> PRED_GRF each sample, PRED_INTERNAL\n"
           "and PRED_FORECAST at the profile's rates, RIG_STATUS at 10 Hz -> armed again; RIG_CMD obeyed.\n\n"
           "  --profile FILE   rig profile (ini; data/rig/*.ini, or the name of an embedded one)\n"
           "  --can IFACE      SocketCAN interface (real time)\n"
           "  --replay LOG     a candump -l log as the bus, in real time: as fast as it reads, or with\n"
           "                   --timed at the log's pace (sends go nowhere; --record keeps them)\n"
           "  --offline LOG    the offline computation of the same frames (no clock, forecast at once);\n"
           "                   with --pred-out the frames a live run must match bit for bit\n"
           "  --record FILE    candump -l log of every frame in and out (sent frames marked T)\n"
           "  --events FILE    the event log (faults with their location, landings, summary; default stderr)\n"
           "  --pred-out FILE  the PRED_* frames only, candump -l\n"
           "  --forecast MODE  inline (steps spread over the samples) or thread (a worker); default: profile\n"
           "  --rt-priority N  SCHED_FIFO priority 1..99 (default: profile; 0 = normal scheduling)\n"
           "  --no-mlock       do not lock memory\n"
           "  --seconds S      stop after S seconds (live)\n"
           "  --forecast-eval  (offline) also forecast from these ms after touchdown and print the error\n"
           "                   against the model's own final peak, per landing\n"
           "  --data DIR       read DIR/data/... instead of the embedded data\n\n"
           "SIGINT/SIGTERM stop it cleanly: open samples finished, logs flushed and closed, summary written.\n"
           "Exit status: 0 ok, 1 a profile, backend or write error, 2 usage error.\n");
}

static void print_eval(const rig_loop_stats *s)
{
    int l;
    int b;
    printf("landing,base_ms,forecast_peak_fz_n,forecast_peak_ms,final_peak_fz_n,final_peak_ms,error_pct,"
           "forecast_shank_torque_nm,final_shank_torque_nm\n");
    for (l = 0; l < s->n_eval_landings && l < RIG_EVAL_LANDINGS; ++l) {
        const rig_fc_result *fin = &s->eval_final[l];
        if (!fin->valid) {
            continue;
        }
        for (b = 0; b < s->n_eval; ++b) {
            const rig_fc_result *r = &s->eval[l][b];
            double f = r_to_double(r->peak_fz_n);
            double g = r_to_double(fin->peak_fz_n);
            if (!r->valid) {
                continue;
            }
            printf("%d,%d,%.1f,%d,%.1f,%d,%.2f,%.1f,%.1f\n", l + 1, (int)s->eval_base[b], f, (int)r->peak_sample, g,
                   (int)fin->peak_sample, g != 0.0 ? 100.0 * (f - g) / g : 0.0, r_to_double(r->peak_torque_nm),
                   r_to_double(fin->peak_torque_nm));
        }
    }
}

typedef struct rig_cmd_opts {
    const char *profile;
    const char *iface;
    const char *replay;
    const char *offline;
    const char *data_root;
    int timed;
    int32_t bases[RIG_EVAL_BASES];
    int n_bases;
} rig_cmd_opts;

/* one of rig's own options; CLI_OK, CLI_USAGE, or -1 for --help */
static int rig_opt(int opt, const char *arg, const char *bad, rig_cmd_opts *c, rig_loop_opts *o)
{
    switch (opt) {
    case 'p': c->profile = arg; return CLI_OK;
    case 'c': c->iface = arg; return CLI_OK;
    case 'r': c->replay = arg; return CLI_OK;
    case 't': c->timed = 1; return CLI_OK;
    case 'o': c->offline = arg; return CLI_OK;
    case 'P': o->pred_out = arg; return CLI_OK;
    case 'n': o->lock_memory = RIG_LOCK_NO; return CLI_OK;
    case 's': return cli_arg_real("rig", "--seconds", arg, (cli_range){ 0.0, 1e9, 1, 0, "s" }, &o->max_seconds);
    case 'E': return cli_arg_ints("rig", "--forecast-eval", arg, 0, 10000, RIG_EVAL_BASES, c->bases, &c->n_bases);
    case 'd': c->data_root = arg; return CLI_OK;
    case 'h': help(); return -1;
    default: return cli_usage_error("rig", "unknown or incomplete option '%s'", bad);
    }
}

/* the options and their combinations; CLI_OK, CLI_USAGE, or -1 for --help */
static int parse_opts(int argc, char **argv, rig_cmd_opts *c, rig_loop_opts *o)
{
    static const struct option opts[] = {
        { "profile", required_argument, NULL, 'p' }, { "can", required_argument, NULL, 'c' },
        { "replay", required_argument, NULL, 'r' },  { "timed", no_argument, NULL, 't' },
        { "offline", required_argument, NULL, 'o' }, { "record", required_argument, NULL, 'R' },
        { "events", required_argument, NULL, 'e' },  { "pred-out", required_argument, NULL, 'P' },
        { "forecast", required_argument, NULL, 'f' }, { "rt-priority", required_argument, NULL, 'q' },
        { "no-mlock", no_argument, NULL, 'n' },      { "seconds", required_argument, NULL, 's' },
        { "forecast-eval", required_argument, NULL, 'E' }, { "data", required_argument, NULL, 'd' },
        { "help", no_argument, NULL, 'h' },          { NULL, 0, NULL, 0 } };
    int opt;
    memset(c, 0, sizeof *c);
    cli_rig_opts_init(o);
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        int r = cli_rig_shared_opt("rig", opt, optarg, 99, o);
        if (r == CLI_NOT_MINE) {
            r = rig_opt(opt, optarg, argv[optind - 1], c, o);
        }
        if (r != CLI_OK) {
            return r;
        }
    }
    if (optind < argc) {
        return cli_usage_error("rig", "unexpected argument '%s'", argv[optind]);
    }
    if (c->profile == NULL) {
        return cli_usage_error("rig", "--profile is required");
    }
    if ((c->iface != NULL) + (c->replay != NULL) + (c->offline != NULL) != 1) {
        return cli_usage_error("rig", "give exactly one of --can IFACE, --replay LOG, --offline LOG");
    }
    if (c->timed && c->replay == NULL) {
        return cli_usage_error("rig", "--timed goes with --replay");
    }
    if (c->n_bases > 0 && c->offline == NULL) {
        return cli_usage_error("rig", "--forecast-eval goes with --offline");
    }
    return CLI_OK;
}

/* the interface or the log; 0 or CLI_FAIL (said why) */
static int open_backend(const rig_cmd_opts *c, const rig_profile *prof, rig_loop_opts *o, hal_can **can)
{
    int r;
    if (c->iface != NULL) {
        r = cli_rig_open_socketcan(c->iface, prof, can);
        if (r != 0) {
            fprintf(stderr, "landing rig: cannot open %s: %s%s\n", c->iface, strerror(-r),
                    r == -EAFNOSUPPORT ? " (this kernel has no CAN; tools/rig/vm.sh runs the rig in a qemu guest)"
                                       : "");
            return CLI_FAIL;
        }
        o->source = c->iface;
        o->record_iface = c->iface;
        o->live = 1;
        return 0;
    }
    r = hal_replay_open(can, c->replay != NULL ? c->replay : c->offline,
                        c->timed ? HAL_REPLAY_TIMED : HAL_REPLAY_FAST);
    if (r != 0) {
        fprintf(stderr, "landing rig: cannot open %s: %s\n", c->replay != NULL ? c->replay : c->offline,
                strerror(-r));
        return CLI_FAIL;
    }
    o->source = c->replay != NULL ? c->replay : c->offline;
    o->live = c->replay != NULL;
    o->arrival_now = 1;
    if (c->offline != NULL) {
        o->forecast_mode = RIG_FC_SYNC;
    }
    return 0;
}

static void catch_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0; /* no SA_RESTART: poll() returns EINTR and the loop sees the flag */
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int cmd_rig(int argc, char **argv)
{
    static rig_profile prof;
    static rig_models models;
    static rig_loop_stats stats;
    rig_cmd_opts c;
    rig_loop_opts o;
    hal_can *can = NULL;
    int r = parse_opts(argc, argv, &c, &o);
    if (r != CLI_OK) {
        return r < 0 ? CLI_OK : r;
    }
    if (rig_profile_load(c.profile, c.data_root, &prof, &models) != 0) {
        fprintf(stderr, "landing rig: errors in the profile %s; not started\n", c.profile);
        return CLI_FAIL;
    }
    if (open_backend(&c, &prof, &o, &can) != 0) {
        return CLI_FAIL;
    }
    o.can = can;
    o.eval_bases = c.bases;
    o.n_eval = c.n_bases;
    o.stop = &stop_flag;
    catch_signals();
    r = rig_loop_run(&prof, &models, &o, &stats);
    hal_can_close(can);
    if (r != 0) {
        return CLI_FAIL;
    }
    if (c.n_bases > 0) {
        print_eval(&stats);
    }
    if (stats.backend_error != 0 || stats.io_error) {
        return CLI_FAIL;
    }
    if (c.offline != NULL && stats.hal_issues[HAL_ISSUE_ZERO_WINDOW] > 0) {
        fprintf(stderr, "landing rig: %s: the plate could not be zeroed before %llu trigger(s) (too few quiet samples "
                        "before them; the event log names each sample and the window)\n",
                c.offline, (unsigned long long)stats.hal_issues[HAL_ISSUE_ZERO_WINDOW]);
        return CLI_FAIL;
    }
    return CLI_OK;
}
