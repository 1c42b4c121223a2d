/*
 * neg_heap.c — negative test object for tests/sh/target.sh: defines a
 * malloc. Linking it into the target ELF (kept with -Wl,--undefined=malloc)
 * must fail on the heap assertion of linker/cortex-m4.ld.
 */
#include <stddef.h>

void *malloc(size_t n);

void *malloc(size_t n)
{
    static unsigned char pool[64];
    return (n <= sizeof pool) ? pool : NULL;
}
