/*
 * recording.c — see recording.h.
 */
#include "recording.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int io_recording_alloc(io_recording *r, long n)
{
    int c;
    for (c = 0; c < IO_NCH; ++c) {
        r->ch[c] = NULL;
    }
    if (n <= 0) {
        return -1;
    }
    r->n = n;
    for (c = 0; c < IO_NCH; ++c) {
        r->ch[c] = calloc((size_t)n, sizeof(double));
        if (r->ch[c] == NULL) {
            io_recording_free(r);
            return -1;
        }
    }
    return 0;
}

void io_recording_free(io_recording *r)
{
    int c;
    for (c = 0; c < IO_NCH; ++c) {
        free(r->ch[c]);
        r->ch[c] = NULL;
    }
    free(r->points.labels);
    free(r->points.xyz_m);
    r->points.labels = NULL;
    r->points.xyz_m = NULL;
    r->n = 0;
}

void io_note(char *note, const char *fmt, ...)
{
    size_t used = strlen(note);
    va_list ap;
    if (used + 1 >= IO_NOTE) {
        return;
    }
    va_start(ap, fmt);
    (void)vsnprintf(note + used, IO_NOTE - used, fmt, ap);
    va_end(ap);
}
