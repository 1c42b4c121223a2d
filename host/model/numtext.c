/*
 * numtext.c — strict decimal numbers (numtext.h).
 */
#include "numtext.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static const char *skip_digits(const char *p, int *n)
{
    *n = 0;
    while (isdigit((unsigned char)*p)) {
        p++;
        (*n)++;
    }
    return p;
}

/* length of the decimal number at s, or 0 if there is none */
static size_t decimal_length(const char *s)
{
    const char *p = s;
    int n_int, n_frac = 0, n_exp;
    if (*p == '+' || *p == '-') {
        p++;
    }
    p = skip_digits(p, &n_int);
    if (*p == '.') {
        p = skip_digits(p + 1, &n_frac);
    }
    if (n_int == 0 && n_frac == 0) {
        return 0;
    }
    if (*p == 'e' || *p == 'E') {
        const char *q = p + 1;
        if (*q == '+' || *q == '-') {
            q++;
        }
        q = skip_digits(q, &n_exp);
        if (n_exp > 0) {
            p = q;
        }
    }
    return (size_t)(p - s);
}

static int is_non_finite_word(const char *s, const char **end)
{
    static const char *const words[] = { "infinity", "inf", "nan" };
    const char *p = s;
    size_t i;
    if (*p == '+' || *p == '-') {
        p++;
    }
    for (i = 0; i < sizeof words / sizeof words[0]; ++i) {
        size_t n = strlen(words[i]);
        if (strncasecmp(p, words[i], n) == 0 && !isalnum((unsigned char)p[n])) {
            *end = p + n;
            return 1;
        }
    }
    return 0;
}

numtext_status numtext_scan(const char *s, const char **end, double *out)
{
    char buf[128];
    const char *dummy;
    size_t n = decimal_length(s);
    double v;
    if (end == NULL) {
        end = &dummy;
    }
    *end = s;
    if (n == 0) {
        return is_non_finite_word(s, end) ? NUMTEXT_NOT_FINITE : NUMTEXT_SYNTAX;
    }
    if (n >= sizeof buf) {
        return NUMTEXT_SYNTAX;
    }
    memcpy(buf, s, n);
    buf[n] = '\0';
    errno = 0;
    v = strtod(buf, NULL);
    *end = s + n;
    if (errno == ERANGE && fabs(v) > 1.0) {
        return NUMTEXT_OVERFLOW;
    }
    if (v != 0.0 && fabs(v) < DBL_MIN) {
        return NUMTEXT_UNDERFLOW;
    }
    if (v == 0.0 && errno == ERANGE) {
        return NUMTEXT_UNDERFLOW; /* a non-zero decimal that rounded to 0 */
    }
    *out = v;
    return NUMTEXT_OK;
}

numtext_status numtext_real(const char *s, double *out)
{
    const char *end;
    double v;
    numtext_status st = numtext_scan(s, &end, &v);
    if (st == NUMTEXT_OK && *end != '\0') {
        return NUMTEXT_SYNTAX;
    }
    if (st == NUMTEXT_NOT_FINITE && *end != '\0') {
        return NUMTEXT_SYNTAX;
    }
    if (st == NUMTEXT_OK) {
        *out = v;
    }
    return st;
}

numtext_status numtext_long(const char *s, long *out)
{
    const char *p = s;
    char *end;
    long v;
    int n;
    if (*p == '+' || *p == '-') {
        p++;
    }
    if (*skip_digits(p, &n) != '\0' || n == 0) {
        return NUMTEXT_SYNTAX;
    }
    errno = 0;
    v = strtol(s, &end, 10);
    if (errno == ERANGE) {
        return NUMTEXT_OVERFLOW;
    }
    *out = v;
    return NUMTEXT_OK;
}

const char *numtext_problem(numtext_status st)
{
    switch (st) {
    case NUMTEXT_OK: return "is a number";
    case NUMTEXT_SYNTAX: return "is not a number";
    case NUMTEXT_NOT_FINITE: return "is not a finite number";
    case NUMTEXT_OVERFLOW: return "is too large";
    case NUMTEXT_UNDERFLOW: return "is too small to represent";
    }
    return "is not a number";
}
