/*
 * args.h — the one parser of option values for every subcommand. Each
 * function reads TEXT (the option's argument) for option OPT of command
 * CMD and returns CLI_OK with the value stored, or prints
 *     landing CMD: OPT must be <what>, not 'TEXT'
 * and returns CLI_USAGE without touching *out. Numbers are read by
 * host/model/numtext.h (decimal only; no hex, inf, nan, overflow or
 * underflow).
 */
#ifndef LM_CLI_ARGS_H
#define LM_CLI_ARGS_H

#include <stdint.h>

#include "cli.h"

/* A closed or half-open interval and its unit for the message: the value
 * must satisfy lo <= v <= hi, with lo < v when lo_open, v < hi when hi_open.
 * unit may be "" (a plain number). */
typedef struct cli_range {
    double lo, hi;
    int lo_open, hi_open;
    const char *unit;
} cli_range;

int cli_arg_real(const char *cmd, const char *opt, const char *text, cli_range r, double *out);
/* a whole number lo..hi */
int cli_arg_int(const char *cmd, const char *opt, const char *text, long lo, long hi, int *out);
int cli_arg_long(const char *cmd, const char *opt, const char *text, long lo, long hi, long *out);
/* a whole number 0..2^64-1 (seeds) */
int cli_arg_u64(const char *cmd, const char *opt, const char *text, uint64_t *out);
/* one of the NULL-terminated words; *index is its position */
int cli_arg_choice(const char *cmd, const char *opt, const char *text, const char *const *words, int *index);
/* N numbers separated by commas, each in r (exactly n of them) */
int cli_arg_reals(const char *cmd, const char *opt, const char *text, int n, cli_range r, double *out);
/* up to max whole numbers lo..hi separated by commas; *n gets the count */
int cli_arg_ints(const char *cmd, const char *opt, const char *text, long lo, long hi, int max, int32_t *out,
                 int *n);

#endif
