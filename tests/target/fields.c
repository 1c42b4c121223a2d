/*
 * fields.c — FNV-1a 64 over described fields. See fields.h.
 */
#include "fields.h"

uint64_t lm_fnv_u32(uint64_t h, uint32_t v)
{
    uint32_t i;
    for (i = 0u; i < 4u; ++i) {
        h ^= (uint64_t)((v >> (8u * i)) & 0xFFu);
        h *= LM_FNV64_PRIME;
    }
    return h;
}

uint64_t lm_fnv_u64(uint64_t h, uint64_t v)
{
    uint32_t i;
    for (i = 0u; i < 8u; ++i) {
        h ^= (v >> (8u * i)) & 0xFFu;
        h *= LM_FNV64_PRIME;
    }
    return h;
}

uint32_t lm_field_kind_size(uint32_t kind)
{
    switch (kind) {
    case LM_F_I32:
    case LM_F_U32:
        return 4u;
    case LM_F_REAL:
        return 8u;
    default:
        return 0u;
    }
}

uint64_t lm_hash_fields(uint64_t h, const void *obj, const lm_field *fields, uint32_t n)
{
    const unsigned char *base = (const unsigned char *)obj;
    uint32_t i;
    for (i = 0u; i < n; ++i) {
        const lm_field *f = &fields[i];
        uint32_t k;
        for (k = 0u; k < f->count; ++k) {
            const unsigned char *p = base + f->offset + (uintptr_t)k * f->stride;
            switch (f->kind) {
            case LM_F_I32:
                h = lm_fnv_u32(h, (uint32_t)*(const int32_t *)(const void *)p);
                break;
            case LM_F_U32:
                h = lm_fnv_u32(h, *(const uint32_t *)(const void *)p);
                break;
            case LM_F_REAL:
                h = lm_fnv_u64(h, (uint64_t)*(const int64_t *)(const void *)p);
                break;
            default:
                /* an unknown kind changes the hash so it cannot pass silently */
                h = lm_fnv_u32(h, 0xDEADBEEFu);
                break;
            }
        }
    }
    return h;
}
