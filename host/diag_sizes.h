/*
 * diag_sizes.h — the library's effect sizes against the noise floor
 * (`landing diagnose --effect-sizes`, diag_sizes.c).
 */
#ifndef LM_DIAG_SIZES_H
#define LM_DIAG_SIZES_H

#include <stdio.h>

#include "diag.h"

int diag_effect_sizes(FILE *out, double materiality, int threads);

#endif
