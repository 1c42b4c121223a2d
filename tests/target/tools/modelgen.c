/*
 * modelgen.c — see modelgen.h.
 */
#include "modelgen.h"

#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

int mg_check_layout(FILE *err, const char *what, size_t obj_size, const lm_field *fields, uint32_t n)
{
    unsigned char *owner; /* 1 = claimed by a field */
    int problems = 0;
    uint32_t i;
    size_t a;
    owner = calloc(obj_size ? obj_size : 1u, 1u);
    if (owner == NULL) {
        fprintf(err, "%s: out of memory\n", what);
        return 1;
    }
    for (i = 0; i < n; ++i) {
        const lm_field *f = &fields[i];
        uint32_t ks = lm_field_kind_size(f->kind);
        uint32_t k;
        if (ks == 0u) {
            fprintf(err, "%s: field %s: unknown kind %u\n", what, f->name, (unsigned)f->kind);
            problems++;
            continue;
        }
        if (ks != f->size) {
            fprintf(err, "%s: field %s: kind is %u bytes but the member is %u bytes\n", what, f->name,
                    (unsigned)ks, (unsigned)f->size);
            problems++;
            continue;
        }
        if (f->count == 0u || (f->count > 1u && f->stride < ks)) {
            fprintf(err, "%s: field %s: bad count %u / stride %u\n", what, f->name, (unsigned)f->count,
                    (unsigned)f->stride);
            problems++;
            continue;
        }
        for (k = 0; k < f->count; ++k) {
            size_t off = (size_t)f->offset + (size_t)k * f->stride;
            size_t b;
            if (off + ks > obj_size) {
                fprintf(err, "%s: field %s[%u] lies outside the struct (%zu bytes)\n", what, f->name,
                        (unsigned)k, obj_size);
                problems++;
                break;
            }
            for (b = off; b < off + ks; ++b) {
                if (owner[b] != 0u) {
                    fprintf(err, "%s: field %s[%u] overlaps another field at byte %zu\n", what, f->name,
                            (unsigned)k, b);
                    problems++;
                    break;
                }
                owner[b] = 1u;
            }
        }
    }
    /* unclaimed runs must look like padding */
    a = 0;
    while (a < obj_size) {
        size_t b = a;
        if (owner[a] != 0u) {
            a++;
            continue;
        }
        while (b < obj_size && owner[b] == 0u) {
            b++;
        }
        /* values are 4 or 8 bytes at multiples of 4, so alignment padding is
         * exactly 4 bytes before an 8-aligned offset (or the struct's end) */
        if ((b - a) >= 8u || ((b % 8u) != 0u && b != obj_size)) {
            fprintf(err, "%s: bytes %zu..%zu are not described by any field\n", what, a, b - 1u);
            problems++;
        }
        a = b;
    }
    free(owner);
    return problems;
}

/* designator of element k: "[0]" -> "[k]" at its first occurrence, or
 * "[k]" appended for a plain array */
static void designator(char *buf, size_t size, const lm_field *f, uint32_t k)
{
    const char *z = strstr(f->name, "[0]");
    if (f->count == 1u) {
        snprintf(buf, size, "%s", f->name);
    } else if (z != NULL) {
        snprintf(buf, size, "%.*s[%u]%s", (int)(z - f->name), f->name, (unsigned)k, z + 3);
    } else {
        snprintf(buf, size, "%s[%u]", f->name, (unsigned)k);
    }
}

static void print_raw_q32(FILE *out, int64_t raw)
{
    if (raw == INT64_MIN) {
        fprintf(out, "LM_Q32(INT64_MIN)");
    } else {
        fprintf(out, "LM_Q32(INT64_C(%" PRId64 "))", raw);
    }
}

int mg_emit_struct(FILE *out, const char *type, const char *name, const void *obj, size_t obj_size,
                   const lm_field *fields, uint32_t n)
{
    const unsigned char *base = (const unsigned char *)obj;
    uint32_t i;
    if (mg_check_layout(stderr, type, obj_size, fields, n) != 0) {
        return 1;
    }
    fprintf(out, "static const %s %s = {\n", type, name);
    for (i = 0; i < n; ++i) {
        const lm_field *f = &fields[i];
        uint32_t k;
        for (k = 0; k < f->count; ++k) {
            const unsigned char *p = base + f->offset + (size_t)k * f->stride;
            char d[160];
            designator(d, sizeof d, f, k);
            fprintf(out, "    .%s = ", d);
            switch (f->kind) {
            case LM_F_I32: {
                int32_t v;
                memcpy(&v, p, sizeof v);
                fprintf(out, "%" PRId32 ",\n", v);
                break;
            }
            case LM_F_U32: {
                uint32_t v;
                memcpy(&v, p, sizeof v);
                fprintf(out, "%" PRIu32 "u,\n", v);
                break;
            }
            default: { /* LM_F_REAL (layout check rejected anything else) */
                int64_t v;
                memcpy(&v, p, sizeof v);
                print_raw_q32(out, v);
                fprintf(out, ", /* %.17g */\n", r_to_double(v));
                break;
            }
            }
        }
    }
    fprintf(out, "};\n");
    return ferror(out) ? 1 : 0;
}

void mg_emit_real_define(FILE *out, const char *macro, real_t v)
{
    fprintf(out, "#define %s ", macro);
    print_raw_q32(out, v);
    fprintf(out, " /* %.17g */\n", r_to_double(v));
}

void mg_emit_banner(FILE *out, const char *generator, const char *inputs)
{
    fprintf(out, "/* generated by %s from %s -- do not edit.\n"
                 " * Q32.32 values are raw integers (value * 2^32, rounded by r_from_double);\n"
                 " * the comments show the value they stand for. */\n",
            generator, inputs);
}
