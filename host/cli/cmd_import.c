/*
 * cmd_import.c — `landing import FILE --out LOG`: a lab's force-plate
 * recording (C3D, CSV/text, OpenSim .mot/.sto; host/io/import.h) into the
 * rig's own trial form (host/io/trial_write.h), which `replay`,
 * `rig --offline` and `diagnose` read as they read a rig recording.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "host/io/axes.h"
#include "host/io/c3d.h"
#include "host/io/import.h"
#include "host/io/trial_write.h"
#include "args.h"
#include "cli.h"

static void help(void)
{
    printf("usage: landing import FILE --out LOG [--csv FILE] [--rate HZ] [--plate N|all]\n"
           "                         [--forward AXIS] [--sign auto|keep|flip] [--start S] [--end S]\n"
           "       landing import FILE --info\n\n"
           "Reads a force-plate recording and writes it as a rig trial: LOG (candump -l on the rig\n"
           "bus, plate frames at 1 kHz) and LOG.ini (what the file said, what was done to it, and\n"
           "what diagnose still needs); markers go to LOG.points.csv. Formats, by content:\n"
           "  C3D       Intel, DEC or SGI; integer or float; FORCE_PLATFORM TYPE 2, 3, 4\n"
           "  text      OpenSim .mot/.sto external loads ([P]ground_force_v*, _p*, [P]ground_torque_*),\n"
           "            or plain columns of vertical force in N; tab, comma or blanks; CRLF or LF\n\n"
           "  --out LOG        the trial to write (LOG.ini beside it)\n"
           "  --csv FILE       also the plate data at the file's own rate, full precision, bus frame\n"
           "  --rate HZ        the sample rate of a text file without a time column\n"
           "  --plate N|all    one plate (1-based) or all of them summed (default all)\n"
           "  --forward AXIS   the file's axis the gymnast faces: +x -x +y -y +z -z (default +x)\n"
           "  --sign S         auto (default: the loaded vertical force made positive, the reaction),\n"
           "                   keep, or flip\n"
           "  --start S, --end S  keep only this part (seconds after the file's first sample)\n"
           "  --analog FILE    C3D: every analog channel in physical units (CSV, the file's rate)\n"
           "  --info           C3D: print the header and every parameter, write nothing\n\n"
           "Exit status: 0 written, 1 a bad or unreadable file (file:line or byte offset given),\n"
           "2 usage error.\n");
}

typedef struct import_args {
    const char *in;
    const char *out;
    const char *csv;
    const char *analog;
    int info;
    io_import_opts o;
} import_args;

static int parse_axis(const char *text, int *out)
{
    *out = io_axis_parse(text);
    return *out != 0 ? CLI_OK : cli_usage_error("import", "--forward must be +x, -x, +y, -y, +z or -z, not '%s'", text);
}

static int parse_plate(const char *text, int *out)
{
    if (strcmp(text, "all") == 0) {
        *out = 0;
        return CLI_OK;
    }
    return cli_arg_int("import", "--plate", text, 1, 64, out);
}

static int parse(int argc, char **argv, import_args *a)
{
    static const struct option opts[] = {
        { "out", required_argument, NULL, 'o' },   { "csv", required_argument, NULL, 'c' },
        { "rate", required_argument, NULL, 'r' },  { "plate", required_argument, NULL, 'p' },
        { "forward", required_argument, NULL, 'f' }, { "sign", required_argument, NULL, 's' },
        { "start", required_argument, NULL, 'S' }, { "end", required_argument, NULL, 'E' },
        { "info", no_argument, NULL, 'i' },        { "help", no_argument, NULL, 'h' },
        { "analog", required_argument, NULL, 'a' },
        { NULL, 0, NULL, 0 } };
    static const char *const signs[] = { "auto", "keep", "flip", NULL };
    int opt;
    int r = CLI_OK;
    optind = 1;
    opterr = 0;
    while (r == CLI_OK && (opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (opt) {
        case 'o': a->out = optarg; break;
        case 'c': a->csv = optarg; break;
        case 'a': a->analog = optarg; break;
        case 'i': a->info = 1; break;
        case 'r': r = cli_arg_real("import", "--rate", optarg, (cli_range){ 0.0, 1e6, 1, 0, "Hz" }, &a->o.rate_hz); break;
        case 'p': r = parse_plate(optarg, &a->o.plate); break;
        case 'f': r = parse_axis(optarg, &a->o.forward); break;
        case 's': r = cli_arg_choice("import", "--sign", optarg, signs, &a->o.sign); break;
        case 'S': r = cli_arg_real("import", "--start", optarg, (cli_range){ 0.0, 1e7, 0, 0, "s" }, &a->o.start_s); break;
        case 'E': r = cli_arg_real("import", "--end", optarg, (cli_range){ 0.0, 1e7, 1, 0, "s" }, &a->o.end_s); break;
        case 'h': help(); return -1;
        default: return cli_usage_error("import", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (r != CLI_OK) {
        return r;
    }
    if (optind >= argc) {
        return cli_usage_error("import", "missing FILE (a C3D, CSV/text or OpenSim .mot file)");
    }
    if (optind + 1 < argc) {
        return cli_usage_error("import", "unexpected argument '%s'", argv[optind + 1]);
    }
    a->in = argv[optind];
    if (!a->info && a->out == NULL && a->csv == NULL && a->analog == NULL) {
        return cli_usage_error("import", "give --out LOG (or --csv FILE, --analog FILE, or --info)");
    }
    if (a->o.end_s > 0.0 && a->o.end_s <= a->o.start_s) {
        return cli_usage_error("import", "--end must come after --start");
    }
    return CLI_OK;
}

static int write_csv(const char *path, const io_recording *r)
{
    FILE *f = fopen(path, "w");
    long k;
    if (f == NULL) {
        return -1;
    }
    fprintf(f, "t_s,fx_n,fy_n,fz_n,mx_nm,my_nm,mz_nm\n");
    for (k = 0; k < r->n; ++k) {
        fprintf(f, "%.9f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", r->t0_s + (double)k / r->rate_hz, r->ch[IO_FX][k],
                r->ch[IO_FY][k], r->ch[IO_FZ][k], r->ch[IO_MX][k], r->ch[IO_MY][k], r->ch[IO_MZ][k]);
    }
    return fclose(f) == 0 ? 0 : -1;
}

static int write_analog(const char *in, const char *path)
{
    c3d_file f;
    char err[640];
    int r;
    if (c3d_open(in, &f, err, sizeof err) != 0) {
        fprintf(stderr, "landing import: %s (--analog reads C3D files)\n", err);
        return CLI_FAIL;
    }
    r = c3d_write_analog_csv(&f, path, err, sizeof err);
    c3d_close(&f);
    if (r != 0) {
        fprintf(stderr, "landing import: %s\n", err);
        return CLI_FAIL;
    }
    return CLI_OK;
}

static void command_line(int argc, char **argv, char *out, size_t size)
{
    size_t o = 0;
    int i;
    o += (size_t)snprintf(out, size, "landing");
    for (i = 0; i < argc && o < size; ++i) {
        o += (size_t)snprintf(out + o, size - o, " %s", argv[i]);
    }
}

static int report(const import_args *a, const io_recording *r, const io_trial_result *res)
{
    printf("imported %s: %s\n", a->in, r->format);
    printf("  %ld samples at %.6g Hz from t = %.6f s; plates: %s\n", r->n, r->rate_hz, r->t0_s, r->plates);
    if (a->out != NULL) {
        printf("  -> %s: %ld samples at 1000 Hz, %ld frames, %ld saturated; peak Fz %.1f N at %.3f s", a->out,
               res->samples, res->frames, res->saturated, res->peak_fz_n,
               (double)(res->peak_t_us - IO_T0_US) / 1e6);
        if (res->trigger_t_us >= 0) {
            printf("; Fz first >= 25 N at %.3f s", (double)(res->trigger_t_us - IO_T0_US) / 1e6);
        }
        printf("\n");
        if (res->bw.found) {
            printf("  body weight %.1f N (quiet standing %.3f-%.3f s): peak Fz %.3f BW\n", res->bw.weight_n,
                   res->bw.from_s, res->bw.to_s, res->peak_fz_n / res->bw.weight_n);
        }
        printf("  sidecar %s.ini: what the file said and what diagnose still needs\n", a->out);
    }
    return CLI_OK;
}

int cmd_import(int argc, char **argv)
{
    import_args a;
    io_recording r;
    io_trial_result res;
    char err[640];
    char cmdline[1024];
    int rc;
    memset(&a, 0, sizeof a);
    memset(&res, 0, sizeof res);
    err[0] = '\0';
    rc = parse(argc, argv, &a);
    if (rc != CLI_OK) {
        return rc < 0 ? CLI_OK : rc;
    }
    if (a.info) {
        if (c3d_print_info(a.in, stdout, err, sizeof err) != 0) {
            fprintf(stderr, "landing import: %s\n", err);
            return CLI_FAIL;
        }
        return CLI_OK;
    }
    if (a.analog != NULL && write_analog(a.in, a.analog) != CLI_OK) {
        return CLI_FAIL;
    }
    if (a.out == NULL && a.csv == NULL) {
        return CLI_OK;
    }
    if (io_import_file(a.in, &a.o, &r, err, sizeof err) != 0) {
        fprintf(stderr, "landing import: %s\n", err);
        io_recording_free(&r);
        return CLI_FAIL;
    }
    command_line(argc, argv, cmdline, sizeof cmdline);
    rc = CLI_OK;
    if (a.csv != NULL && write_csv(a.csv, &r) != 0) {
        fprintf(stderr, "landing import: %s: write error\n", a.csv);
        rc = CLI_FAIL;
    }
    if (rc == CLI_OK && a.out != NULL && io_trial_write(&r, a.out, cmdline, &res, err, sizeof err) != 0) {
        fprintf(stderr, "landing import: %s\n", err);
        rc = CLI_FAIL;
    }
    if (rc == CLI_OK) {
        report(&a, &r, &res);
    }
    io_recording_free(&r);
    return rc;
}
