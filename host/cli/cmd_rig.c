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

int cmd_rig(int argc, char **argv)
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
    static rig_profile prof;
    static rig_models models;
    static rig_loop_stats stats;
    const char *profile = NULL;
    const char *iface = NULL;
    const char *replay = NULL;
    const char *offline = NULL;
    const char *data_root = NULL;
    int timed = 0;
    int32_t bases[RIG_EVAL_BASES];
    int n_bases = 0;
    rig_loop_opts o;
    hal_can *can = NULL;
    struct sigaction sa;
    int opt;
    int r;
    cli_rig_opts_init(&o);
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        r = cli_rig_shared_opt("rig", opt, optarg, 99, &o);
        if (r != CLI_NOT_MINE) {
            if (r != CLI_OK) {
                return r;
            }
            continue;
        }
        switch (opt) {
        case 'p': profile = optarg; break;
        case 'c': iface = optarg; break;
        case 'r': replay = optarg; break;
        case 't': timed = 1; break;
        case 'o': offline = optarg; break;
        case 'P': o.pred_out = optarg; break;
        case 'n': o.lock_memory = RIG_LOCK_NO; break;
        case 's':
            if (cli_arg_real("rig", "--seconds", optarg, (cli_range){ 0.0, 1e9, 1, 0, "s" }, &o.max_seconds) !=
                CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'E':
            if (cli_arg_ints("rig", "--forecast-eval", optarg, 0, 10000, RIG_EVAL_BASES, bases, &n_bases) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'd': data_root = optarg; break;
        case 'h': help(); return CLI_OK;
        default: return cli_usage_error("rig", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc) {
        return cli_usage_error("rig", "unexpected argument '%s'", argv[optind]);
    }
    if (profile == NULL) {
        return cli_usage_error("rig", "--profile is required");
    }
    if ((iface != NULL) + (replay != NULL) + (offline != NULL) != 1) {
        return cli_usage_error("rig", "give exactly one of --can IFACE, --replay LOG, --offline LOG");
    }
    if (timed && replay == NULL) {
        return cli_usage_error("rig", "--timed goes with --replay");
    }
    if (n_bases > 0 && offline == NULL) {
        return cli_usage_error("rig", "--forecast-eval goes with --offline");
    }
    if (rig_profile_load(profile, data_root, &prof, &models) != 0) {
        fprintf(stderr, "landing rig: errors in the profile %s; not started\n", profile);
        return CLI_FAIL;
    }
    if (iface != NULL) {
        r = cli_rig_open_socketcan(iface, &prof, &can);
        if (r != 0) {
            fprintf(stderr, "landing rig: cannot open %s: %s%s\n", iface, strerror(-r),
                    r == -EAFNOSUPPORT ? " (this kernel has no CAN; tools/rig/vm.sh runs the rig in a qemu guest)"
                                       : "");
            return CLI_FAIL;
        }
        o.source = iface;
        o.record_iface = iface;
        o.live = 1;
    } else {
        const char *path = replay != NULL ? replay : offline;
        r = hal_replay_open(&can, path, timed ? HAL_REPLAY_TIMED : HAL_REPLAY_FAST);
        if (r != 0) {
            fprintf(stderr, "landing rig: cannot open %s: %s\n", path, strerror(-r));
            return CLI_FAIL;
        }
        o.source = path;
        o.live = replay != NULL;
        o.arrival_now = 1;
        if (offline != NULL) {
            o.forecast_mode = RIG_FC_SYNC;
        }
    }
    o.can = can;
    o.eval_bases = bases;
    o.n_eval = n_bases;
    o.stop = &stop_flag;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0; /* no SA_RESTART: poll() returns EINTR and the loop sees the flag */
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    r = rig_loop_run(&prof, &models, &o, &stats);
    hal_can_close(can);
    if (r != 0) {
        return CLI_FAIL;
    }
    if (n_bases > 0) {
        print_eval(&stats);
    }
    if (stats.backend_error != 0 || stats.io_error) {
        return CLI_FAIL;
    }
    if (offline != NULL && stats.hal_issues[HAL_ISSUE_ZERO_WINDOW] > 0) {
        fprintf(stderr, "landing rig: %s: the plate could not be zeroed before %llu trigger(s) (too few quiet samples "
                        "before them; the event log names each sample and the window)\n",
                offline, (unsigned long long)stats.hal_issues[HAL_ISSUE_ZERO_WINDOW]);
        return CLI_FAIL;
    }
    return CLI_OK;
}
