/*
 * args.c — option values (args.h).
 */
#include "args.h"

#include <stdarg.h>

#include <stdio.h>
#include <string.h>

#include "host/model/numtext.h"
#include "cli.h"

static int in_range(double v, cli_range r)
{
    return (r.lo_open ? v > r.lo : v >= r.lo) && (r.hi_open ? v < r.hi : v <= r.hi);
}

/* "a number in [0, 20] m/s" */
static void describe(cli_range r, char *buf, size_t n)
{
    snprintf(buf, n, "a number in %c%g, %g%c%s%s", r.lo_open ? '(' : '[', r.lo, r.hi, r.hi_open ? ')' : ']',
             r.unit[0] != '\0' ? " " : "", r.unit);
}

int cli_arg_real(const char *cmd, const char *opt, const char *text, cli_range r, double *out)
{
    double v = 0.0;
    char what[96];
    numtext_status st = numtext_real(text, &v);
    if (st == NUMTEXT_OK && in_range(v, r)) {
        *out = v;
        return CLI_OK;
    }
    describe(r, what, sizeof what);
    if (st != NUMTEXT_OK && st != NUMTEXT_SYNTAX) {
        /* say why a number-looking text is not one: "1e-400 is too small to represent" */
        return cli_usage_error(cmd, "%s must be %s: '%s' %s", opt, what, text, numtext_problem(st));
    }
    return cli_usage_error(cmd, "%s must be %s, not '%s'", opt, what, text);
}

int cli_arg_long(const char *cmd, const char *opt, const char *text, long lo, long hi, long *out)
{
    long v = 0;
    if (numtext_long(text, &v) == NUMTEXT_OK && v >= lo && v <= hi) {
        *out = v;
        return CLI_OK;
    }
    return cli_usage_error(cmd, "%s must be a whole number %ld..%ld, not '%s'", opt, lo, hi, text);
}

int cli_arg_int(const char *cmd, const char *opt, const char *text, long lo, long hi, int *out)
{
    long v = 0;
    int r = cli_arg_long(cmd, opt, text, lo, hi, &v);
    if (r == CLI_OK) {
        *out = (int)v;
    }
    return r;
}

int cli_arg_u64(const char *cmd, const char *opt, const char *text, uint64_t *out)
{
    uint64_t v = 0;
    const char *p = text;
    if (*p == '\0') {
        return cli_usage_error(cmd, "%s must be a whole number 0..18446744073709551615, not ''", opt);
    }
    for (; *p >= '0' && *p <= '9'; ++p) {
        uint64_t d = (uint64_t)(*p - '0');
        if (v > (UINT64_MAX - d) / 10u) {
            break;
        }
        v = v * 10u + d;
    }
    if (*p != '\0') {
        return cli_usage_error(cmd, "%s must be a whole number 0..18446744073709551615, not '%s'", opt, text);
    }
    *out = v;
    return CLI_OK;
}

int cli_arg_choice(const char *cmd, const char *opt, const char *text, const char *const *words, int *index)
{
    char list[160] = "";
    size_t used = 0;
    int i;
    for (i = 0; words[i] != NULL; ++i) {
        if (strcmp(text, words[i]) == 0) {
            *index = i;
            return CLI_OK;
        }
    }
    for (i = 0; words[i] != NULL && used < sizeof list; ++i) {
        int w = snprintf(list + used, sizeof list - used, "%s%s", i == 0 ? "" : (words[i + 1] == NULL ? " or " : ", "),
                         words[i]);
        used += w > 0 ? (size_t)w : 0;
    }
    return cli_usage_error(cmd, "%s must be %s, not '%s'", opt, list, text);
}

int cli_arg_reals(const char *cmd, const char *opt, const char *text, int n, cli_range r, double *out)
{
    double v[16];
    const char *p = text;
    char what[96];
    numtext_status st = NUMTEXT_OK;
    int k;
    for (k = 0; k < n && k < 16; ++k) {
        const char *end;
        st = numtext_scan(p, &end, &v[k]);
        if (st != NUMTEXT_OK || !in_range(v[k], r)) {
            break;
        }
        p = end;
        if (k < n - 1) {
            if (*p != ',') {
                break;
            }
            p++;
        }
    }
    if (k == n && *p == '\0') {
        memcpy(out, v, (size_t)n * sizeof v[0]);
        return CLI_OK;
    }
    describe(r, what, sizeof what);
    if (st != NUMTEXT_OK && st != NUMTEXT_SYNTAX) {
        return cli_usage_error(cmd, "%s must be %d values separated by commas, each %s: value %d of '%s' %s", opt, n,
                               what, k + 1, text, numtext_problem(st));
    }
    return cli_usage_error(cmd, "%s must be %d values separated by commas, each %s, not '%s'", opt, n, what, text);
}

int cli_arg_ints(const char *cmd, const char *opt, const char *text, long lo, long hi, int max, int32_t *out,
                 int *n)
{
    const char *p = text;
    int k = 0;
    while (k < max) {
        const char *end;
        double v;
        if (numtext_scan(p, &end, &v) != NUMTEXT_OK || v != (double)(long)v || v < (double)lo || v > (double)hi) {
            break;
        }
        out[k++] = (int32_t)v;
        p = end;
        if (*p != ',') {
            break;
        }
        p++;
    }
    if (k > 0 && *p == '\0') {
        *n = k;
        return CLI_OK;
    }
    return cli_usage_error(cmd, "%s must be 1..%d whole numbers %ld..%ld separated by commas, not '%s'", opt, max,
                           lo, hi, text);
}

/* cli.h; here, beside the parsers that report through it, so that libcli
 * needs nothing from main.c */
int cli_usage_error(const char *cmd, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "landing %s: ", cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n(see 'landing %s --help')\n", cmd);
    return CLI_USAGE;
}
