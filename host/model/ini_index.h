/*
 * ini_index.h — the hash index of a data file's keys and sections (ini.c),
 * so that loading a file of n lines and looking every key up costs O(n),
 * not O(n²): a 80 000-line file took 84 s with the scan it replaces
 * (issue 15, item 7).
 *
 * Open addressing with linear probing over a power-of-two table kept at
 * most half full; each slot holds a 32-bit FNV-1a hash and the caller's id
 * (an index into its own array). Equal hashes are compared by the caller's
 * `same` callback, so a collision never confuses two names.
 */
#ifndef LM_MODEL_INI_INDEX_H
#define LM_MODEL_INI_INDEX_H

#include <stdint.h>

typedef struct ini_slot {
    uint32_t hash;
    int id;          /* -1: empty */
} ini_slot;

typedef struct ini_index {
    ini_slot *slots;
    unsigned cap;    /* 0 or a power of two */
    unsigned used;
} ini_index;

/* FNV-1a of a, a NUL, then b (b may be NULL): "section\0key". */
uint32_t ini_hash2(const char *a, const char *b);

/* The id of the entry with hash h for which same(ctx, id) is 1, or -1. */
int ini_index_find(const ini_index *ix, uint32_t h, int (*same)(const void *ctx, int id), const void *ctx);

/* Add id under hash h (the caller has checked it is not there). 0, or -1
 * out of memory (the index is left as it was). */
int ini_index_add(ini_index *ix, uint32_t h, int id);

void ini_index_free(ini_index *ix);

#endif
