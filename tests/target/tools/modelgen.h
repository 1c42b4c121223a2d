/*
 * modelgen.h — host-side serialiser: prints a model struct built on the
 * host (parsed from data/, converted with r_from_double) as a C99
 * designated initializer of raw Q32.32 integers, so target code gets the
 * exact same bits without any floating point:
 *
 *     static const drop_model gen_drop_m4_model = {
 *         .vert.n_springs = 3,
 *         .vert.spring[0].stiffness_n_per_m = LM_Q32(INT64_C(309560647680)), // 72075
 *         ...
 *     };
 *
 * Driven by the same lm_field tables as the state hash (tests/target/fields.h),
 * so any struct with a table can be generated: write a tests/target/tools/gen_X.c
 * that builds the struct and calls mg_emit_struct (see gen_drop.c); the
 * Makefile builds and runs every tests/target/tools/gen_*.c into
 * build/gen/target/gen_X.inc.
 *
 * Built for the fixed-point number type only.
 */
#ifndef LM_MODELGEN_H
#define LM_MODELGEN_H

#include <stddef.h>
#include <stdio.h>

#include "core/real.h"
#include "tests/target/fields.h"

/* Check that fields[0..n) describe every value of a struct of obj_size
 * bytes: elements inside the struct, no overlaps, each kind matching the
 * declared element size, and every byte left over explainable as alignment
 * padding: a gap shorter than 8 bytes that ends at a multiple of 8 or at the
 * end of the struct. (Heuristic: a forgotten int32_t just before an
 * 8-aligned offset looks like padding and is not caught; a forgotten
 * real_t always is.) Prints problems to err, prefixed by what; returns the
 * number of problems. */
int mg_check_layout(FILE *err, const char *what, size_t obj_size, const lm_field *fields, uint32_t n);

/* Print "static const TYPE NAME = { ... };" with one designator per
 * element, in table order (after checking the layout). Returns 0 on
 * success. */
int mg_emit_struct(FILE *out, const char *type, const char *name, const void *obj, size_t obj_size,
                   const lm_field *fields, uint32_t n);

/* Print "#define MACRO LM_Q32(INT64_C(raw)) / * value * /". */
void mg_emit_real_define(FILE *out, const char *macro, real_t v);

/* Print the generated-file banner (generator name and its inputs). */
void mg_emit_banner(FILE *out, const char *generator, const char *inputs);

#endif
