/*
 * sizes.h — the library's effect sizes against the noise floor
 * (`landing diagnose --effect-sizes`, sizes.c).
 */
#ifndef LM_DIAGNOSE_SIZES_H
#define LM_DIAGNOSE_SIZES_H

#include <stdio.h>

#include "diag.h"

int diag_effect_sizes(FILE *out, double materiality, int threads);
/* the same for the forms of the independent generator (alt_sizes.c); only:
 * the forms whose row name ("drop:mat_mass@foam_split") contains it, or NULL */
int diag_alt_sizes(FILE *out, double materiality, int threads, const char *only);

#endif
