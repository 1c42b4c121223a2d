/*
 * cmd_replay.c — `landing replay LOG`: summarise a recorded trial (a
 * candump -l log) through the same HAL pipeline the rig runs live:
 * samples, gaps, duplicates, peak forces, EMG peaks, touchdown time, and
 * every abnormal condition with its line; --csv writes the decoded samples.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/can_if.h"
#include "hal/recorder.h"
#include "hal/rig_input.h"
#include "host/model/ini.h"
#include "args.h"
#include "cli.h"

typedef struct replay_summary {
    FILE *csv;
    int64_t first_t_us;
    int have_first;
    int64_t first_index;
    int64_t touchdown_index;
    int64_t touchdown_t_us;
    double peak_n[3];           /* max |zeroed force| after zeroing, signed value kept */
    int64_t peak_t_us[3];
    double body_weight_n;       /* --body-weight-n, or the sidecar's [recording] body_weight_n; 0 none */
    char body_weight_from[64];
    double peak_env_uv[RIG_N_EMG];
    double peak_env_pct[RIG_N_EMG];
    int64_t peak_env_t_us[RIG_N_EMG];
    int csv_error;
} replay_summary;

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

static void on_sample(void *ctx, const rig_processed *p)
{
    replay_summary *rs = ctx;
    const rig_sample *s = p->sample;
    int c;
    if (!rs->have_first) {
        rs->have_first = 1;
        rs->first_t_us = s->t_us;
        rs->first_index = s->index;
    }
    if (p->touchdown) {
        rs->touchdown_index = s->index;
        rs->touchdown_t_us = s->t_us;
    }
    if (p->plate_zeroed && (s->parts & 1u)) {
        for (c = 0; c < 3; ++c) {
            if (fabs(p->force_n[c]) > fabs(rs->peak_n[c])) {
                rs->peak_n[c] = p->force_n[c];
                rs->peak_t_us[c] = s->t_us;
            }
        }
    }
    for (c = 0; c < RIG_N_EMG; ++c) {
        if (p->emg_env_uv[c] > rs->peak_env_uv[c]) {
            rs->peak_env_uv[c] = p->emg_env_uv[c];
            rs->peak_env_pct[c] = p->emg_pct_mvc[c];
            rs->peak_env_t_us[c] = s->t_us;
        }
    }
    if (rs->csv != NULL) {
        FILE *f = rs->csv;
        fprintf(f, "%lld,%u,%.6f,%u", (long long)s->index, (unsigned)s->seq, (double)(s->t_us - rs->first_t_us) * 1e-6,
                (unsigned)s->parts);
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
}

static double rel_ms(int64_t t_us, int64_t ref_us)
{
    return (double)(t_us - ref_us) / 1000.0;
}

/* the plate: its offset, the touchdown and the peaks (or why there is none) */
static void print_plate(const rig_input *ri, const replay_summary *rs)
{
    const forceplate *fp = &ri->plate;
    static const char *const axis[3] = { "Fx", "Fy", "Fz" };
    int c;
    if (fp->zero_failed) {
        printf("plate:    not zeroed (the mean of the %d sample(s) before the trigger is no offset: the impact's "
               "onset is in it)\n", fp->zero_used);
    } else {
        printf("plate:    offset Fx %.2f N, Fy %.2f N, Fz %.2f N (mean of %d samples ending %d samples before the "
               "trigger; the window takes %d to %d)\n",
               fp->offset[0], fp->offset[1], fp->offset[2], fp->zero_used, fp->cfg.pretrigger, fp->cfg.zero_min,
               fp->cfg.zero_window);
    }
    if (fp->touched_down) {
        printf("touchdown: sample %lld (seq %lld) at %.3f s from the first sample (Fz >= %.1f N zeroed); "
               "%d pre-trigger samples kept\n",
               (long long)rs->touchdown_index, (long long)(rs->touchdown_index % 256),
               rel_ms(rs->touchdown_t_us, rs->first_t_us) / 1000.0, fp->cfg.threshold_n, fp->n_kept);
        for (c = 0; c < 3; ++c) {
            if (rs->peak_t_us[c] == 0) {
                printf("peak %s:  none (0 N throughout: the recording may not have this channel)\n", axis[c]);
                continue;
            }
            printf("peak %s:  %.1f N", axis[c], rs->peak_n[c]);
            if (c == 2 && rs->body_weight_n > 0.0) {
                printf(" = %.4f BW (body weight %.2f N, %s)", rs->peak_n[c] / rs->body_weight_n, rs->body_weight_n,
                       rs->body_weight_from);
            }
            printf(" at %+.1f ms from touchdown\n", rel_ms(rs->peak_t_us[c], rs->touchdown_t_us));
        }
        return;
    }
    if (fp->zero_failed) {
        printf("touchdown: none: the plate could not be zeroed: its trigger at sample %lld came after only %lld "
               "sample(s); the zero window needs %d ending %d before the trigger\n",
               (long long)fp->fail_index, (long long)fp->fail_available, fp->cfg.zero_min, fp->cfg.pretrigger);
        return; /* zeroed against the impact's own onset: no peak printed is a peak */
    }
    printf("touchdown: none (%s)\n", rig_input_no_touchdown_why(fp));
    for (c = 0; c < 3; ++c) {
        if (rs->peak_t_us[c] != 0 || rs->peak_n[c] != 0.0) {
            printf("peak %s:  %.1f N at %.3f s from the first sample\n", axis[c], rs->peak_n[c],
                   rel_ms(rs->peak_t_us[c], rs->first_t_us) / 1000.0);
        }
    }
}

/* EMG envelope peaks, or that the recording has no EMG */
static void print_emg(const rig_input *ri, const replay_summary *rs)
{
    const sample_asm_stats *a = &ri->assembly.stats;
    const forceplate *fp = &ri->plate;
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
        int64_t ref = fp->touched_down ? rs->touchdown_t_us : rs->first_t_us;
        printf("EMG %-18s envelope peak %7.1f uV", rig_emg_names[c], rs->peak_env_uv[c]);
        if (!isnan(rs->peak_env_pct[c])) {
            printf(" = %6.1f %% MVC", rs->peak_env_pct[c]);
        }
        if (rs->peak_env_t_us[c] != 0) {
            printf(" at %+.1f ms from %s", rel_ms(rs->peak_env_t_us[c], ref), fp->touched_down ? "touchdown" : "start");
        }
        printf("\n");
    }
}

static void print_summary(const char *path, const rig_input *ri, const replay_summary *rs)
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
    print_plate(ri, rs);
    print_emg(ri, rs);
    printf("conditions: %llu\n", (unsigned long long)hal_issues_total(is));
    hal_issues_summary(is, stdout);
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

int cmd_replay(int argc, char **argv)
{
    static const struct option opts[] = {
        { "csv", required_argument, NULL, 'c' },         { "record", required_argument, NULL, 'r' },
        { "timed", no_argument, NULL, 't' },             { "mvc-uv", required_argument, NULL, 'm' },
        { "threshold-n", required_argument, NULL, 'T' }, { "zero-window", required_argument, NULL, 'z' },
        { "pretrigger", required_argument, NULL, 'p' },  { "max-reports", required_argument, NULL, 'n' },
        { "zero-min", required_argument, NULL, 'Z' },      { "body-weight-n", required_argument, NULL, 'B' },
        { "strict", no_argument, NULL, 's' },            { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 } };
    const char *csv_path = NULL;
    const char *record_path = NULL;
    int timed = 0;
    int strict = 0;
    long max_reports = 20;
    rig_input_config cfg;
    static rig_input ri;
    static replay_summary rs;
    hal_can *can = NULL;
    hal_recorder *rec = NULL;
    hal_recorder_stats rst;
    int opt;
    int r;
    int rc = CLI_OK;
    memset(&cfg, 0, sizeof cfg);
    memset(&rs, 0, sizeof rs);
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (opt) {
        case 'c': csv_path = optarg; break;
        case 'r': record_path = optarg; break;
        case 't': timed = 1; break;
        case 's': strict = 1; break;
        case 'm':
            if (cli_arg_reals("replay", "--mvc-uv", optarg, RIG_N_EMG, (cli_range){ 0.0, 1e9, 1, 0, "uV" },
                              cfg.mvc_uv) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'T':
            if (cli_arg_real("replay", "--threshold-n", optarg, (cli_range){ 0.0, 1e5, 1, 1, "N" },
                             &cfg.plate.threshold_n) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'z':
            if (cli_arg_int("replay", "--zero-window", optarg, 1, FP_MAX_WINDOW, &cfg.plate.zero_window) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'B':
            if (cli_arg_real("replay", "--body-weight-n", optarg, (cli_range){ 0.0, 1e5, 1, 0, "N" },
                             &rs.body_weight_n) != CLI_OK) {
                return CLI_USAGE;
            }
            snprintf(rs.body_weight_from, sizeof rs.body_weight_from, "--body-weight-n");
            break;
        case 'Z':
            if (cli_arg_int("replay", "--zero-min", optarg, 1, FP_MAX_WINDOW, &cfg.plate.zero_min) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'p':
            if (cli_arg_int("replay", "--pretrigger", optarg, 1, FP_MAX_PRETRIGGER, &cfg.plate.pretrigger) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'n':
            if (cli_arg_long("replay", "--max-reports", optarg, 0, 1000000, &max_reports) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'h': help(); return CLI_OK;
        default:
            return cli_usage_error("replay", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (optind >= argc) {
        return cli_usage_error("replay", "missing LOG (a candump -l file, or - for stdin)");
    }
    if (optind + 1 < argc) {
        return cli_usage_error("replay", "unexpected argument '%s'", argv[optind + 1]);
    }
    if (rs.body_weight_n <= 0.0 && strcmp(argv[optind], "-") != 0) {
        sidecar_body_weight(argv[optind], &rs);
    }
    r = hal_replay_open(&can, argv[optind], timed ? HAL_REPLAY_TIMED : HAL_REPLAY_FAST);
    if (r < 0) {
        fprintf(stderr, "landing replay: %s: %s\n", argv[optind], strerror(-r));
        return CLI_FAIL;
    }
    if (csv_path != NULL) {
        rs.csv = fopen(csv_path, "w");
        if (rs.csv == NULL) {
            fprintf(stderr, "landing replay: %s: %s\n", csv_path, strerror(errno));
            hal_can_close(can);
            return CLI_FAIL;
        }
        csv_header(rs.csv);
    }
    if (record_path != NULL) {
        r = hal_recorder_open(&rec, record_path, "can0", 0);
        if (r < 0) {
            fprintf(stderr, "landing replay: %s: %s\n", record_path, strerror(-r));
            if (rs.csv != NULL) {
                fclose(rs.csv);
            }
            hal_can_close(can);
            return CLI_FAIL;
        }
    }
    if (rig_input_init(&ri, can, rec, &cfg, argv[optind], (unsigned)max_reports, hal_issue_print_file, stderr,
                       on_sample, &rs) != 0) {
        fprintf(stderr, "landing replay: invalid configuration\n");
        rc = CLI_FAIL;
    }
    while (rc == CLI_OK && !ri.ended) {
        r = rig_input_poll(&ri, 4096);
        if (r < 0) {
            fprintf(stderr, "landing replay: %s: read error: %s\n", argv[optind], strerror(-r));
            rc = CLI_FAIL;
        } else if (r == 0) {
            hal_can_wait(can, 100);
        }
    }
    rig_input_finish(&ri);
    if (rec != NULL) {
        r = hal_recorder_close(rec, &rst);
        if (r < 0) {
            fprintf(stderr, "landing replay: %s: write error: %s\n", record_path, strerror(-r));
            rc = CLI_FAIL;
        }
        if (rst.frames_lost > 0) {
            fprintf(stderr, "landing replay: %s: %llu frame(s) not recorded (queue full; noted in the log)\n",
                    record_path, (unsigned long long)rst.frames_lost);
        }
    }
    if (rs.csv != NULL && (fclose(rs.csv) != 0 || rs.csv_error)) {
        fprintf(stderr, "landing replay: %s: write error\n", csv_path);
        rc = CLI_FAIL;
    }
    hal_can_close(can);
    if (rc == CLI_OK) {
        print_summary(argv[optind], &ri, &rs);
        if (strict && hal_issues_total(&ri.issues) > 0) {
            rc = CLI_FAIL;
        }
        if (ri.plate.zero_failed) {
            /* the trial cannot be read as a landing: an error, not a condition */
            fprintf(stderr, "landing replay: %s: the plate could not be zeroed before its trigger at sample %lld "
                            "(%lld sample(s) before it; the zero window needs %d ending --pretrigger %d before it)\n",
                    argv[optind], (long long)ri.plate.fail_index, (long long)ri.plate.fail_available,
                    ri.plate.cfg.zero_min, ri.plate.cfg.pretrigger);
            rc = CLI_FAIL;
        }
    }
    return rc;
}
