/*
 * cli.h — the `landing` harness's subcommands. Exit status: 0 success,
 * 1 failure (bad data, a check that did not pass, I/O error), 2 usage error.
 */
#ifndef LM_CLI_CLI_H
#define LM_CLI_CLI_H

#define CLI_OK 0
#define CLI_FAIL 1
#define CLI_USAGE 2

typedef struct cli_command {
    const char *name;
    int (*run)(int argc, char **argv); /* argv[0] is the subcommand name */
    const char *summary;
} cli_command;

/* Print "landing CMD: message" and a hint to stderr; returns CLI_USAGE. */
int cli_usage_error(const char *cmd, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

int cmd_mat_tables(int argc, char **argv);
int cmd_simulate(int argc, char **argv);
int cmd_replay(int argc, char **argv);
int cmd_report_ch3(int argc, char **argv);
int cmd_reproduce(int argc, char **argv);
int cmd_bench(int argc, char **argv);
int cmd_rig(int argc, char **argv);
int cmd_bench_rig(int argc, char **argv);
int cmd_synth(int argc, char **argv);
int cmd_diagnose(int argc, char **argv);
int cmd_import(int argc, char **argv);
int cmd_identify(int argc, char **argv);

#endif
