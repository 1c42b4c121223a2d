/*
 * fields.h — field descriptors: a table that names, in a fixed order, every
 * value of a model or state struct, with its offset and integer kind.
 *
 * One table serves two purposes:
 *   - the state hash (lm_hash_fields): each described value is fed to
 *     FNV-1a 64 as its little-endian two's-complement bytes, in table order,
 *     so the hash depends on the values only — not on struct layout,
 *     padding, endianness or the compiler (tests/target/README.md, "Hash protocol");
 *   - the host model generator (tests/target/tools/modelgen.c), which prints a
 *     struct's values as a C99 designated initializer.
 *
 * A descriptor covers `count` elements starting at `offset`, `stride` bytes
 * apart: a scalar member (LM_FIELD), a whole array member (LM_FIELD_ARRAY),
 * or one member repeated through an array of structs (LM_FIELD_REPEAT,
 * whose name holds the first element's index as "[0]").
 *
 * Freestanding: no libc, no floating point.
 */
#ifndef LM_FIELDS_H
#define LM_FIELDS_H

#include <stddef.h>
#include <stdint.h>

enum lm_field_kind {
    LM_F_I32 = 1,  /* int32_t: 4 bytes */
    LM_F_U32 = 2,  /* uint32_t: 4 bytes */
    LM_F_REAL = 3  /* real_t of the fixed build (fx_t, Q32.32 int64_t): 8 bytes */
};

typedef struct lm_field {
    const char *name;  /* member designator, e.g. "vert.spring[0].damping" */
    uint32_t offset;   /* offsetof the first element */
    uint32_t stride;   /* bytes between elements */
    uint16_t count;    /* number of elements (1 for a scalar) */
    uint8_t kind;      /* enum lm_field_kind */
    uint8_t size;      /* sizeof one element as declared (checked against kind on the host) */
} lm_field;

#define LM_MEMBER_SIZE(T, m) sizeof(((T *)0)->m)

/* a scalar member */
#define LM_FIELD(T, m, kind)                                                    \
    { #m, (uint32_t)offsetof(T, m), (uint32_t)LM_MEMBER_SIZE(T, m), 1u,          \
      (uint8_t)(kind), (uint8_t)LM_MEMBER_SIZE(T, m) }
/* every element of an array member m */
#define LM_FIELD_ARRAY(T, m, kind)                                              \
    { #m, (uint32_t)offsetof(T, m), (uint32_t)LM_MEMBER_SIZE(T, m[0]),          \
      (uint16_t)(LM_MEMBER_SIZE(T, m) / LM_MEMBER_SIZE(T, m[0])), (uint8_t)(kind), \
      (uint8_t)LM_MEMBER_SIZE(T, m[0]) }
/* member path `first` (containing "[0]") repeated n times, stride bytes apart */
#define LM_FIELD_REPEAT(T, first, kind, n, stride)                              \
    { #first, (uint32_t)offsetof(T, first), (uint32_t)(stride), (uint16_t)(n),   \
      (uint8_t)(kind), (uint8_t)LM_MEMBER_SIZE(T, first) }

#define LM_N_FIELDS(table) ((uint32_t)(sizeof(table) / sizeof((table)[0])))

/* FNV-1a 64 */
#define LM_FNV64_OFFSET 0xcbf29ce484222325u
#define LM_FNV64_PRIME 0x00000100000001b3u

uint64_t lm_fnv_u32(uint64_t h, uint32_t v); /* 4 bytes, least significant first */
uint64_t lm_fnv_u64(uint64_t h, uint64_t v); /* 8 bytes, least significant first */
/* Fold every value described by fields[0..n) of obj into h, in order. */
uint64_t lm_hash_fields(uint64_t h, const void *obj, const lm_field *fields, uint32_t n);
/* Size in bytes of one element of a kind (0 for an unknown kind). */
uint32_t lm_field_kind_size(uint32_t kind);

#endif
