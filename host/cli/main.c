/*
 * main.c — `landing`, the host harness: dispatches to subcommands.
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const cli_command commands[] = {
    { "mat-tables", cmd_mat_tables, "reproduce the Chapter 3 mat tables (3.14-3.17, model 5, FIG test)" },
    { "simulate", cmd_simulate, "simulate one vault landing with model 1, 2 or 3" },
    { "report-ch3", cmd_report_ch3, "write every Chapter 3 table (3.1-3.19), thesis | ours | difference" },
    { "reproduce", cmd_reproduce, "the main job: Chapters 3, 5 and 6 of the thesis rerun, report.md beside the thesis's tables" },
    { "bench", cmd_bench, "speed and per-step instruction counts of the landing model (fixed, double)" },
    { "replay", cmd_replay, "summarise a recorded CAN trial (candump -l log); --csv writes its samples" },
    { "rig", cmd_rig, "live rig mode: stream GRF predictions over CAN from touchdown on (or --offline)" },
    { "bench-rig", cmd_bench_rig, "latency of the rig loop at 1 kHz (loopback or vcan), CPU time per sample" },
    { "diagnose", cmd_diagnose, "find the effect the model is missing from recorded trials; --self-test" },
    { "import", cmd_import, "a lab's recording (C3D, CSV/text, OpenSim .mot) into the rig's trial form (log + sidecar)" },
    { "synth", cmd_synth, "write a SYNTHETIC recorded trial from the model with chosen effects hidden" },
    { "identify", cmd_identify, "identify the touchdown quantities lost with Figure 4.28 (model 3); the readings table" },
};
#define N_COMMANDS ((int)(sizeof commands / sizeof commands[0]))

static void usage(FILE *out)
{
    int i;
    fprintf(out, "usage: landing COMMAND [OPTIONS]\n\n"
                 "Simulation harness for the Mills (2005) gymnast-landing-mat model.\n\ncommands:\n");
    for (i = 0; i < N_COMMANDS; ++i) {
        fprintf(out, "  %-14s %s\n", commands[i].name, commands[i].summary);
    }
    fprintf(out, "\n'landing COMMAND --help' describes a command's options.\n"
                 "Exit status: 0 success, 1 failure, 2 usage error.\n");
}

int main(int argc, char **argv)
{
    int i;
    if (argc < 2) {
        usage(stderr);
        return CLI_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
        usage(stdout);
        return CLI_OK;
    }
    for (i = 0; i < N_COMMANDS; ++i) {
        if (strcmp(argv[1], commands[i].name) == 0) {
            return commands[i].run(argc - 1, argv + 1);
        }
    }
    fprintf(stderr, "landing: unknown command '%s'\n\n", argv[1]);
    usage(stderr);
    return CLI_USAGE;
}
