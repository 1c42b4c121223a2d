/*
 * ini_index.c — see ini_index.h.
 */
#include "ini_index.h"

#include <stdlib.h>

uint32_t ini_hash2(const char *a, const char *b)
{
    uint32_t h = 2166136261u; /* FNV-1a, 32 bit */
    const unsigned char *p;
    for (p = (const unsigned char *)a; *p != '\0'; ++p) {
        h = (h ^ *p) * 16777619u;
    }
    h = (h ^ 0u) * 16777619u; /* the separator: "ab"+"c" and "a"+"bc" differ */
    if (b != NULL) {
        for (p = (const unsigned char *)b; *p != '\0'; ++p) {
            h = (h ^ *p) * 16777619u;
        }
    }
    return h;
}

int ini_index_find(const ini_index *ix, uint32_t h, int (*same)(const void *ctx, int id), const void *ctx)
{
    unsigned mask;
    unsigned i;
    if (ix->cap == 0) {
        return -1;
    }
    mask = ix->cap - 1u;
    for (i = h & mask; ix->slots[i].id >= 0; i = (i + 1u) & mask) {
        if (ix->slots[i].hash == h && same(ctx, ix->slots[i].id)) {
            return ix->slots[i].id;
        }
    }
    return -1;
}

static void put(ini_slot *slots, unsigned cap, uint32_t h, int id)
{
    unsigned mask = cap - 1u;
    unsigned i = h & mask;
    while (slots[i].id >= 0) {
        i = (i + 1u) & mask;
    }
    slots[i].hash = h;
    slots[i].id = id;
}

/* double the table (or make the first one) and re-insert every slot */
static int grow(ini_index *ix)
{
    unsigned cap = ix->cap ? 2u * ix->cap : 64u;
    ini_slot *s;
    unsigned i;
    if (cap < ix->cap || cap > (unsigned)(-1) / (unsigned)sizeof *s) {
        return -1;
    }
    s = malloc((size_t)cap * sizeof *s);
    if (s == NULL) {
        return -1;
    }
    for (i = 0; i < cap; ++i) {
        s[i].id = -1;
        s[i].hash = 0;
    }
    for (i = 0; i < ix->cap; ++i) {
        if (ix->slots[i].id >= 0) {
            put(s, cap, ix->slots[i].hash, ix->slots[i].id);
        }
    }
    free(ix->slots);
    ix->slots = s;
    ix->cap = cap;
    return 0;
}

int ini_index_add(ini_index *ix, uint32_t h, int id)
{
    /* at most half full: probes stay short */
    if (2u * (ix->used + 1u) > ix->cap && grow(ix) != 0) {
        return -1;
    }
    put(ix->slots, ix->cap, h, id);
    ix->used++;
    return 0;
}

void ini_index_free(ini_index *ix)
{
    free(ix->slots);
    ix->slots = NULL;
    ix->cap = 0;
    ix->used = 0;
}
