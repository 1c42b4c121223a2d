/*
 * cmd_replay.c — `landing replay LOG`: summarise a recorded trial (a
 * candump -l log) through the same HAL pipeline the rig runs live:
 * samples, gaps, duplicates, peak forces, EMG peaks, touchdown time, and
 * every abnormal condition with its line; --csv writes the decoded samples.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/can_if.h"
#include "hal/recorder.h"
#include "hal/rig_input.h"
#include "host/model/ini.h"
#include "args.h"
#include "cli.h"

/* Times in the summary and the CSV are on the sample clock (index × period
 * from the first sample): the seq counter is exact where a log's timestamps
 * may be wrong (a clock step, a bad stamp; hal/seq_timeline.h), and they
 * were what made "touchdown at -9.499 s" (issue 15 item 9). */
typedef struct replay_summary {
    FILE *csv;
    double period_ms;
    int have_first;
    int64_t first_index;
    int64_t touchdown_index;
    int have_peak[3];           /* a zeroed sample with the force frame came */
    double peak_n[3];           /* max |zeroed force| after zeroing, signed value kept */
    int64_t peak_index[3];
    int peak_saturated[3];      /* the peak sample had that channel at full scale */
    double body_weight_n;       /* --body-weight-n, or the sidecar's [recording] body_weight_n; 0 none */
    char body_weight_from[64];
    int have_env[RIG_N_EMG];
    double peak_env_uv[RIG_N_EMG];
    double peak_env_pct[RIG_N_EMG];  /* NaN without an MVC */
    int64_t peak_env_index[RIG_N_EMG];
    int csv_error;
} replay_summary;

static volatile sig_atomic_t replay_stop;

static void on_stop_signal(int sig)
{
    (void)sig;
    replay_stop = 1;
}

static void csv_header(FILE *f)
{
    int c;
    fprintf(f, "index,seq,t_s,parts,fx_n,fy_n,fz_n,mx_nm,my_nm,mz_nm,fz_measured_n");
    for (c = 0; c < RIG_N_EMG; ++c) {
        fprintf(f, ",%s_uv", rig_emg_names[c]);
    }
    for (c = 0; c < RIG_N_EMG; ++c) {
        fprintf(f, ",%s_env_uv", rig_emg_names[c]);
    }
    for (c = 0; c < RIG_N_EMG; ++c) {
        fprintf(f, ",%s_env_pct_mvc", rig_emg_names[c]);
    }
    fprintf(f, ",saturated,lead_off,plate_zeroed,touchdown\n");
}

static void track_peaks(replay_summary *rs, const rig_processed *p)
{
    const rig_sample *s = p->sample;
    int c;
    if (p->plate_zeroed && (s->parts & (1u << PART_FP_FORCE))) {
        for (c = 0; c < 3; ++c) {
            if (!rs->have_peak[c] || fabs(p->force_n[c]) > fabs(rs->peak_n[c])) {
                rs->have_peak[c] = 1;
                rs->peak_n[c] = p->force_n[c];
                rs->peak_index[c] = s->index;
                rs->peak_saturated[c] = (s->saturated >> c) & 1u;
            }
        }
    }
    for (c = 0; c < RIG_N_EMG; ++c) {
        if (!rs->have_env[c] || p->emg_env_uv[c] > rs->peak_env_uv[c]) {
            rs->have_env[c] = 1;
            rs->peak_env_uv[c] = p->emg_env_uv[c];
            rs->peak_env_pct[c] = p->emg_pct_mvc[c];
            rs->peak_env_index[c] = s->index;
        }
    }
}

static void csv_row(replay_summary *rs, const rig_processed *p)
{
    const rig_sample *s = p->sample;
    FILE *f = rs->csv;
    int c;
    fprintf(f, "%lld,%u,%.6f,%u", (long long)s->index, (unsigned)s->seq,
            (double)(s->index - rs->first_index) * rs->period_ms * 1e-3, (unsigned)s->parts);
    fprintf(f, ",%.1f,%.1f,%.1f,%.2f,%.2f,%.2f,%.1f", p->force_n[0], p->force_n[1], p->force_n[2], p->moment_nm[0],
            p->moment_nm[1], p->moment_nm[2], s->force_n[2]);
    for (c = 0; c < RIG_N_EMG; ++c) {
        fprintf(f, ",%.0f", s->emg_uv[c]);
    }
    for (c = 0; c < RIG_N_EMG; ++c) {
        fprintf(f, ",%.3f", p->emg_env_uv[c]);
    }
    for (c = 0; c < RIG_N_EMG; ++c) {
        if (isnan(p->emg_pct_mvc[c])) {
            fprintf(f, ",");
        } else {
            fprintf(f, ",%.3f", p->emg_pct_mvc[c]);
        }
    }
    if (fprintf(f, ",0x%03X,0x%02X,%d,%d\n", (unsigned)s->saturated, (unsigned)s->lead_off, p->plate_zeroed,
                p->touchdown) < 0) {
        rs->csv_error = 1;
    }
}

static void on_sample(void *ctx, const rig_processed *p)
{
    replay_summary *rs = ctx;
    const rig_sample *s = p->sample;
    if (!rs->have_first) {
        rs->have_first = 1;
        rs->first_index = s->index;
    }
    if (p->touchdown) {
        rs->touchdown_index = s->index;
    }
    track_peaks(rs, p);
    if (rs->csv != NULL) {
        csv_row(rs, p);
    }
}

/* ms between two samples on the sample clock */
static double rel_ms(const replay_summary *rs, int64_t index, int64_t ref)
{
    return (double)(index - ref) * rs->period_ms;
}

static void print_counts(const char *path, const rig_input *ri)
{
    const sample_asm_stats *a = &ri->assembly.stats;
    const hal_issues *is = &ri->issues;
    printf("trial %s\n", path);
    printf("frames:   %llu received, %llu decoded (%llu sensor, %llu touchdown-state, %llu command, %llu controller output)\n",
           (unsigned long long)ri->stats.frames, (unsigned long long)ri->stats.decoded,
           (unsigned long long)ri->stats.sensor_frames, (unsigned long long)ri->stats.touchdown_frames,
           (unsigned long long)ri->stats.command_frames, (unsigned long long)ri->stats.output_frames);
    printf("samples:  %llu (%llu complete, %llu incomplete); %llu missing in %llu gap(s); "
           "%llu duplicate, %llu late, %llu out-of-order frame(s)\n",
           (unsigned long long)a->samples, (unsigned long long)a->complete, (unsigned long long)a->incomplete,
           (unsigned long long)a->missing, (unsigned long long)a->gap_events, (unsigned long long)a->duplicates,
           (unsigned long long)a->late, (unsigned long long)a->out_of_order);
    printf("flags:    %llu sample(s) with a saturated channel, %llu with EMG lead-off\n",
           (unsigned long long)a->saturated, (unsigned long long)a->lead_off);
    printf("losses:   %llu frame(s) dropped before reading (log notes), %llu not logged (recorder overflow notes)\n",
           (unsigned long long)is->amount[HAL_ISSUE_KERNEL_DROPS],
           (unsigned long long)is->amount[HAL_ISSUE_RECORDER_OVERFLOW]);
    if (a->time_jumps + a->time_backwards + a->seq_restarts + a->discarded > 0) {
        printf("timing:   %llu timestamp jump(s), %llu step(s) back, %llu seq restart(s), %llu frame(s) discarded "
               "(seq far ahead of its time); sample times are by seq\n",
               (unsigned long long)a->time_jumps, (unsigned long long)a->time_backwards,
               (unsigned long long)a->seq_restarts, (unsigned long long)a->discarded);
    }
}

static void print_peak(const replay_summary *rs, int c, int64_t ref, const char *from)
{
    static const char *const axis[3] = { "Fx", "Fy", "Fz" };
    if (!rs->have_peak[c]) {
        printf("peak %s:  none (no zeroed sample with the force frame)\n", axis[c]);
    } else if (rs->peak_n[c] == 0.0) {
        printf("peak %s:  0.0 N (the channel stayed at 0 after zeroing)\n", axis[c]);
    } else {
        printf("peak %s:  %.1f N", axis[c], rs->peak_n[c]);
        if (c == 2 && rs->body_weight_n > 0.0) {
            printf(" = %.4f BW (body weight %.2f N, %s)", rs->peak_n[c] / rs->body_weight_n, rs->body_weight_n,
                   rs->body_weight_from);
        }
        printf(" at %+.1f ms from %s%s\n", rel_ms(rs, rs->peak_index[c], ref), from,
               rs->peak_saturated[c] ? " (saturated: the channel was at full scale, the true peak may be higher)" : "");
    }
}

static void print_emg(const rig_input *ri, const replay_summary *rs, const rig_input_config *cfg, int64_t ref,
                      const char *from)
{
    const sample_asm_stats *a = &ri->assembly.stats;
    int c;
    if (a->emg_first_index < 0) {
        printf("EMG:      none in this recording (plate only, %llu samples): no envelopes\n",
               (unsigned long long)a->samples);
        return;
    }
    if (a->without_emg > 0) {
        printf("EMG:      from sample %lld on; %llu earlier sample(s) had none\n", (long long)a->emg_first_index,
               (unsigned long long)a->without_emg);
    }
    for (c = 0; c < RIG_N_EMG; ++c) {
        if (!rs->have_env[c]) {
            printf("EMG %-18s none\n", rig_emg_names[c]);
            continue;
        }
        printf("EMG %-18s envelope peak %7.1f uV", rig_emg_names[c], rs->peak_env_uv[c]);
        /* % MVC only with an MVC to divide by (--mvc-uv) */
        if (cfg->mvc_uv[c] > 0.0 && !isnan(rs->peak_env_pct[c])) {
            printf(" = %6.1f %% MVC", rs->peak_env_pct[c]);
        }
        printf(" at %+.1f ms from %s\n", rel_ms(rs, rs->peak_env_index[c], ref), from);
    }
}

/* the plate's offset: the quiet samples before the trigger it averaged, or that it could not be zeroed */
static void print_offset(const forceplate *fp)
{
    if (fp->zero_failed) {
        printf("plate:    not zeroed (the mean of the %d sample(s) before the trigger is no offset: the impact's "
               "onset is in it)\n", fp->zero_used);
        return;
    }
    printf("plate:    offset Fx %.2f N, Fy %.2f N, Fz %.2f N (mean of %d samples ending %d samples before the "
           "trigger; the window takes %d to %d)\n",
           fp->offset[0], fp->offset[1], fp->offset[2], fp->zero_used, fp->cfg.pretrigger, fp->cfg.zero_min,
           fp->cfg.zero_window);
}

/* the plate: its offset, the touchdown and the peaks (or why there is none) */
static void print_plate(const rig_input *ri, const replay_summary *rs)
{
    const forceplate *fp = &ri->plate;
    int c;
    print_offset(fp);
    if (fp->touched_down) {
        printf("touchdown: sample %lld (seq %lld) at %.3f s from the first sample (Fz >= %.1f N zeroed); "
               "%d pre-trigger samples kept\n",
               (long long)rs->touchdown_index, (long long)(rs->touchdown_index % 256),
               rel_ms(rs, rs->touchdown_index, rs->first_index) / 1000.0, fp->cfg.threshold_n, fp->n_kept);
    } else if (fp->zero_failed) {
        printf("touchdown: none: the plate could not be zeroed: its trigger at sample %lld came after only %lld "
               "sample(s); the zero window needs %d ending %d before the trigger\n",
               (long long)fp->fail_index, (long long)fp->fail_available, fp->cfg.zero_min, fp->cfg.pretrigger);
        return; /* zeroed against the impact's own onset: no peak printed would be a peak */
    } else {
        printf("touchdown: none (%s)\n", rig_input_no_touchdown_why(fp));
    }
    for (c = 0; c < 3; ++c) {
        print_peak(rs, c, fp->touched_down ? rs->touchdown_index : rs->first_index,
                   fp->touched_down ? "touchdown" : "the first sample");
    }
}

static void print_summary(const char *path, const rig_input *ri, const rig_input_config *cfg,
                          const replay_summary *rs)
{
    const hal_issues *is = &ri->issues;
    const forceplate *fp = &ri->plate;
    print_counts(path, ri);
    print_plate(ri, rs);
    print_emg(ri, rs, cfg, fp->touched_down ? rs->touchdown_index : rs->first_index,
              fp->touched_down ? "touchdown" : "start");
    printf("conditions: %llu\n", (unsigned long long)hal_issues_total(is));
    hal_issues_summary(is, stdout);
}

static void help(void)
{
    printf("usage: landing replay LOG [--csv FILE] [--record FILE] [--timed] [--mvc-uv A,B,C,D,E,F]\n"
           "                      [--threshold-n N] [--zero-window N] [--zero-min N] [--pretrigger N]\n"
           "                      [--max-reports N] [--strict] [--body-weight-n N]\n\n"
           "Reads a recorded trial (a candump -l log, '-' = stdin) through the HAL's receive\n"
           "pipeline and summarises it: frames, samples, seq gaps, duplicates, late and\n"
           "out-of-order frames, saturation and lead-off, drops noted in the log, plate offset,\n"
           "touchdown, peak forces and EMG envelope peaks. Every abnormal condition is printed\n"
           "to stderr as LOG:LINE: what: frame/seq/sample (the first N of each kind) and counted\n"
           "in the summary.\n\n"
           "  --csv FILE        write the decoded samples (zeroed forces, EMG, envelopes, flags)\n"
           "  --record FILE     log every frame read to FILE in candump -l format (via the recorder)\n"
           "  --timed           replay at the log's pace instead of as fast as possible\n"
           "  --mvc-uv LIST     MVC envelope amplitude of the six EMG channels in uV (gastrocnemius,\n"
           "                    tibialis anterior, biceps femoris, vastus lateralis, rectus femoris,\n"
           "                    gluteus maximus); without it envelopes are in uV only\n"
           "  --threshold-n N   touchdown threshold on zeroed Fz (default 25)\n"
           "  --zero-window N   most samples averaged for the plate offset (default 200)\n"
           "  --zero-min N      fewest samples the offset may average when the recording has less quiet\n"
           "                    data before the trigger (default 20); with fewer the command stops\n"
           "  --pretrigger N    samples kept before touchdown and kept out of the offset (default 100)\n"
           "  --max-reports N   print at most N conditions of each kind (default 20)\n"
           "  --strict          exit 1 if any condition was found\n"
           "  --body-weight-n N state the vertical peak in body weights too (default: the sidecar's\n"
           "                    [recording] body_weight_n, as `landing import` writes it)\n\n"
           "A recording without EMG frames (force plate only) is complete; its EMG is reported as\n"
           "absent. The plate offset is the mean of the quiet samples before the trigger (the\n"
           "window adapts to what the recording has and the summary says how many it used).\n\n"
           "Exit status: 0 read (conditions are reported, not failures, unless --strict),\n"
           "1 unreadable log, write error or a plate that could not be zeroed, 2 usage error.\n");
}

typedef struct replay_opts {
    const char *log;
    const char *csv_path;
    const char *record_path;
    int timed;
    int strict;
    long max_reports;
    double body_weight_n;  /* --body-weight-n; 0 = the sidecar's, if any */
    rig_input_config cfg;
} replay_opts;

/* one option of getopt's; CLI_OK, CLI_USAGE, or -1 for --help */
static int replay_opt(int opt, const char *arg, const char *bad, replay_opts *o)
{
    switch (opt) {
    case 'c': o->csv_path = arg; return CLI_OK;
    case 'r': o->record_path = arg; return CLI_OK;
    case 't': o->timed = 1; return CLI_OK;
    case 's': o->strict = 1; return CLI_OK;
    case 'm':
        return cli_arg_reals("replay", "--mvc-uv", arg, RIG_N_EMG, (cli_range){ 0.0, 1e9, 1, 0, "uV" },
                             o->cfg.mvc_uv);
    case 'T':
        return cli_arg_real("replay", "--threshold-n", arg, (cli_range){ 0.0, 1e5, 1, 1, "N" },
                            &o->cfg.plate.threshold_n);
    case 'z': return cli_arg_int("replay", "--zero-window", arg, 1, FP_MAX_WINDOW, &o->cfg.plate.zero_window);
    case 'Z': return cli_arg_int("replay", "--zero-min", arg, 1, FP_MAX_WINDOW, &o->cfg.plate.zero_min);
    case 'B':
        return cli_arg_real("replay", "--body-weight-n", arg, (cli_range){ 0.0, 1e5, 1, 0, "N" }, &o->body_weight_n);
    case 'p': return cli_arg_int("replay", "--pretrigger", arg, 1, FP_MAX_PRETRIGGER, &o->cfg.plate.pretrigger);
    case 'n': return cli_arg_long("replay", "--max-reports", arg, 0, 1000000, &o->max_reports);
    case 'h': help(); return -1;
    default: return cli_usage_error("replay", "unknown or incomplete option '%s'", bad);
    }
}

static int parse_opts(int argc, char **argv, replay_opts *o)
{
    static const struct option opts[] = {
        { "csv", required_argument, NULL, 'c' },         { "record", required_argument, NULL, 'r' },
        { "timed", no_argument, NULL, 't' },             { "mvc-uv", required_argument, NULL, 'm' },
        { "threshold-n", required_argument, NULL, 'T' }, { "zero-window", required_argument, NULL, 'z' },
        { "pretrigger", required_argument, NULL, 'p' },  { "max-reports", required_argument, NULL, 'n' },
        { "zero-min", required_argument, NULL, 'Z' },    { "body-weight-n", required_argument, NULL, 'B' },
        { "strict", no_argument, NULL, 's' },            { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 } };
    int opt;
    memset(o, 0, sizeof *o);
    o->max_reports = 20;
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        int r = replay_opt(opt, optarg, argv[optind - 1], o);
        if (r != CLI_OK) {
            return r;
        }
    }
    if (optind >= argc) {
        return cli_usage_error("replay", "missing LOG (a candump -l file, or - for stdin)");
    }
    if (optind + 1 < argc) {
        return cli_usage_error("replay", "unexpected argument '%s'", argv[optind + 1]);
    }
    o->log = argv[optind];
    return CLI_OK;
}

/* the sidecar's body weight (an imported trial's [recording] body_weight_n), if there is one */
static void sidecar_body_weight(const char *log_path, replay_summary *rs)
{
    char side[600];
    FILE *f;
    ini_doc d;
    double bw = 0.0;
    snprintf(side, sizeof side, "%s.ini", log_path);
    f = fopen(side, "r");
    if (f == NULL) {
        return;
    }
    fclose(f);
    if (ini_load_file(&d, side) == 0 && ini_get_number(&d, "recording", "body_weight_n", 0, 1.0, 1e5, &bw)) {
        rs->body_weight_n = bw;
        snprintf(rs->body_weight_from, sizeof rs->body_weight_from, "the sidecar");
    }
    ini_free(&d);
}

/* where the summary's body weight comes from: the option, else the sidecar */
static void body_weight(const replay_opts *o, replay_summary *rs)
{
    if (o->body_weight_n > 0.0) {
        rs->body_weight_n = o->body_weight_n;
        snprintf(rs->body_weight_from, sizeof rs->body_weight_from, "--body-weight-n");
    } else if (strcmp(o->log, "-") != 0) {
        sidecar_body_weight(o->log, rs);
    }
}

/* the log, the CSV (with its header) and the recorder; CLI_OK or CLI_FAIL (all closed) */
static int open_io(const replay_opts *o, hal_can **can, replay_summary *rs, hal_recorder **rec)
{
    int r = hal_replay_open(can, o->log, o->timed ? HAL_REPLAY_TIMED : HAL_REPLAY_FAST);
    if (r < 0) {
        fprintf(stderr, "landing replay: %s: %s\n", o->log, strerror(-r));
        return CLI_FAIL;
    }
    if (o->csv_path != NULL) {
        rs->csv = fopen(o->csv_path, "w");
        if (rs->csv == NULL) {
            fprintf(stderr, "landing replay: %s: %s\n", o->csv_path, strerror(errno));
            hal_can_close(*can);
            return CLI_FAIL;
        }
        csv_header(rs->csv);
    }
    if (o->record_path != NULL) {
        r = hal_recorder_open(rec, o->record_path, "can0", 0);
        if (r < 0) {
            fprintf(stderr, "landing replay: %s: %s\n", o->record_path, strerror(-r));
            if (rs->csv != NULL) {
                fclose(rs->csv);
            }
            hal_can_close(*can);
            return CLI_FAIL;
        }
    }
    return CLI_OK;
}

/* read the log to its end or a signal; CLI_OK or CLI_FAIL (a read error) */
static int read_log(const replay_opts *o, hal_can *can, rig_input *ri)
{
    while (!ri->ended) {
        int r;
        if (replay_stop) {
            fprintf(stderr, "landing replay: %s: stopped by a signal after %llu frames; the summary covers the "
                            "log up to there\n", o->log, (unsigned long long)ri->stats.frames);
            return CLI_OK;
        }
        r = rig_input_poll(ri, 4096);
        if (r < 0) {
            fprintf(stderr, "landing replay: %s: read error: %s\n", o->log, strerror(-r));
            return CLI_FAIL;
        }
        if (r == 0) {
            hal_can_wait(can, 100);
        }
    }
    return CLI_OK;
}

/* close the outputs; CLI_FAIL on any write error (each named) */
static int close_io(const replay_opts *o, hal_recorder *rec, replay_summary *rs)
{
    int rc = CLI_OK;
    if (rec != NULL) {
        hal_recorder_stats rst;
        int r = hal_recorder_close(rec, &rst);
        if (r < 0) {
            fprintf(stderr, "landing replay: %s: write error: %s\n", o->record_path, strerror(-r));
            rc = CLI_FAIL;
        }
        if (rst.frames_lost > 0) {
            fprintf(stderr, "landing replay: %s: %llu frame(s) not recorded (queue full; noted in the log)\n",
                    o->record_path, (unsigned long long)rst.frames_lost);
        }
    }
    if (rs->csv != NULL && (fclose(rs->csv) != 0 || rs->csv_error)) {
        fprintf(stderr, "landing replay: %s: write error\n", o->csv_path);
        rc = CLI_FAIL;
    }
    rs->csv = NULL;
    return rc;
}

/* SIGINT/SIGTERM end the reading; the rows written stay whole, the summary is printed */
static void catch_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int cmd_replay(int argc, char **argv)
{
    static rig_input ri;
    static replay_summary rs;
    replay_opts o;
    hal_can *can = NULL;
    hal_recorder *rec = NULL;
    int rc = parse_opts(argc, argv, &o);
    if (rc != CLI_OK) {
        return rc < 0 ? CLI_OK : rc;
    }
    memset(&rs, 0, sizeof rs);
    replay_stop = 0;
    body_weight(&o, &rs);
    if (open_io(&o, &can, &rs, &rec) != CLI_OK) {
        return CLI_FAIL;
    }
    catch_signals();
    if (rig_input_init(&ri, can, rec, &o.cfg, o.log, (unsigned)o.max_reports, hal_issue_print_file, stderr,
                       on_sample, &rs) != 0) {
        fprintf(stderr, "landing replay: invalid configuration\n");
        rc = CLI_FAIL;
    } else {
        rs.period_ms = (double)ri.assembly.cfg.period_us / 1000.0;
        rc = read_log(&o, can, &ri);
        rig_input_finish(&ri);
    }
    if (close_io(&o, rec, &rs) != CLI_OK) {
        rc = CLI_FAIL;
    }
    if (rc == CLI_OK) {
        print_summary(o.log, &ri, &o.cfg, &rs);
        if (replay_stop) {
            printf("stopped:  by a signal after %llu frames: this summary covers the log up to there\n",
                   (unsigned long long)ri.stats.frames);
        }
        if (o.timed && can->stats.time_jumps > 0) {
            printf("pacing:   %llu step(s) of the log's time back or forward by more than %d s, not waited for\n",
                   (unsigned long long)can->stats.time_jumps, HAL_REPLAY_MAX_PAUSE_US / 1000000);
        }
        if (o.strict && hal_issues_total(&ri.issues) > 0) {
            rc = CLI_FAIL;
        }
        if (ri.plate.zero_failed) {
            /* the trial cannot be read as a landing: an error, not a condition */
            fprintf(stderr, "landing replay: %s: the plate could not be zeroed before its trigger at sample %lld "
                            "(%lld sample(s) before it; the zero window needs %d ending --pretrigger %d before it)\n",
                    o.log, (long long)ri.plate.fail_index, (long long)ri.plate.fail_available,
                    ri.plate.cfg.zero_min, ri.plate.cfg.pretrigger);
            rc = CLI_FAIL;
        }
        /* a full disk or a closed pipe must not pass for a summary written */
        if (fflush(stdout) != 0 || ferror(stdout)) {
            fprintf(stderr, "landing replay: the summary could not be written: %s\n", strerror(errno));
            rc = CLI_FAIL;
        }
    }
    hal_can_close(can);
    return rc;
}
