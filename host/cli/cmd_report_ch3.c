/*
 * cmd_report_ch3.c — `landing report-ch3`: the Chapter 3 part of the
 * reproduction report on its own (host/ch3/report.h), until `landing reproduce`
 * calls it.
 */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "host/ch3/report.h"

static void help(void)
{
    printf("usage: landing report-ch3 [--out FILE] [--svg FILE] [--trial T] [--data DIR]\n\n"
           "Writes every thesis table of Chapter 3 (3.1-3.19) as Markdown, each under\n"
           "'### Table 3.N', with thesis | ours | difference, and prints a short summary.\n\n"
           "  --out FILE   write the Markdown to FILE (default: standard output; the summary\n"
           "               then goes to standard error)\n"
           "  --svg FILE   also draw the drop-test figure (models 1-4, measured peak) to FILE\n"
           "  --trial T    the vertical trial of the figure (default " REPORT_CH3_PLOT_TRIAL ")\n"
           "  --data DIR   read DIR/data/... instead of the embedded copy of data/\n");
}

int cmd_report_ch3(int argc, char **argv)
{
    static const struct option opts[] = { { "out", required_argument, NULL, 'o' },
                                          { "svg", required_argument, NULL, 's' },
                                          { "trial", required_argument, NULL, 't' },
                                          { "data", required_argument, NULL, 'd' },
                                          { "help", no_argument, NULL, 'h' },
                                          { NULL, 0, NULL, 0 } };
    const char *out_path = NULL;
    const char *svg_path = NULL;
    const char *trial = NULL;
    const char *data_root = NULL;
    report_ch3_result res;
    FILE *md = stdout;
    int opt;
    int rc;
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (opt) {
        case 'o': out_path = optarg; break;
        case 's': svg_path = optarg; break;
        case 't': trial = optarg; break;
        case 'd': data_root = optarg; break;
        case 'h': help(); return CLI_OK;
        default:
            return cli_usage_error("report-ch3", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc) {
        return cli_usage_error("report-ch3", "unexpected argument '%s'", argv[optind]);
    }
    if (out_path != NULL && (md = fopen(out_path, "w")) == NULL) {
        perror(out_path);
        return CLI_FAIL;
    }
    rc = report_ch3_write(md, data_root, &res);
    if (md != stdout && fclose(md) != 0) {
        perror(out_path);
        rc = 2;
    }
    if (rc != 0 && out_path != NULL) {
        remove(out_path); /* no empty or half-written report */
    }
    if (rc == 0) {
        report_ch3_print_summary(out_path != NULL ? stdout : stderr, &res);
    }
    if (rc == 0 && svg_path != NULL) {
        rc = report_ch3_plot_drop(svg_path, data_root, trial);
    }
    return rc == 0 ? CLI_OK : CLI_FAIL;
}
