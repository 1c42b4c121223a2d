/*
 * numtext.h — the one reader of decimal numbers written by people: data
 * files (ini.c), command-line options (host/cli/args.c), list-valued
 * settings (model specs, rig profiles). Strict on purpose, so that a typo
 * is an error and not a different number:
 *
 *   [+|-] digits [. digits] [(e|E) [+|-] digits]    or   [+|-] . digits ...
 *
 * No leading blanks, no hexadecimal ("0xA9" is not 169 here), no "inf" or
 * "nan" (reported as not finite), no value beyond the range of double
 * (overflow), no non-zero value that rounds to a denormal or zero
 * (underflow: "1e-400" is reported, not read as 0).
 */
#ifndef LM_MODEL_NUMTEXT_H
#define LM_MODEL_NUMTEXT_H

typedef enum {
    NUMTEXT_OK = 0,
    NUMTEXT_SYNTAX,     /* not a decimal number */
    NUMTEXT_NOT_FINITE, /* inf, infinity or nan (any case, any sign) */
    NUMTEXT_OVERFLOW,   /* magnitude above DBL_MAX */
    NUMTEXT_UNDERFLOW   /* non-zero, but below DBL_MIN in magnitude */
} numtext_status;

/* Read the number at the start of s; *end (may be NULL) is set past it (to
 * s on NUMTEXT_SYNTAX). For lists: the caller checks what follows. */
numtext_status numtext_scan(const char *s, const char **end, double *out);

/* The whole of s must be the number. */
numtext_status numtext_real(const char *s, double *out);

/* The whole of s must be a whole number (decimal digits with an optional
 * sign; no exponent, no point) that fits a long. */
numtext_status numtext_long(const char *s, long *out);

/* What is wrong, for messages: "is not a number", "is not a finite
 * number", "is too large", "is too small to represent". */
const char *numtext_problem(numtext_status st);

#endif
