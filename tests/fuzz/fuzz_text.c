/*
 * fuzz_text.c — libFuzzer target: the text importer (host/io/text_import.h:
 * OpenSim .mot/.sto headers and columns, plain columns, the strict number
 * reader, the time column's rate) on any bytes, as `landing import` reads a
 * file: written to a temporary file (the reader takes a path), imported once
 * with a stated rate and once without, the recording finished as the
 * importer finishes it. Whatever the bytes: an error or a recording, never a
 * read outside the buffers. The reader's file:line messages go to stderr,
 * muted while it runs (fuzz_quiet.h).
 */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "host/io/text_import.h"
#include "fuzz_quiet.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char path[256];
    char err[640];
    int pass;
    if (fuzz_write_file(data, size, ".txt", path, sizeof path) == NULL) {
        return 0;
    }
    fuzz_quiet_begin();
    for (pass = 0; pass < 2; ++pass) {
        io_import_opts o;
        io_recording r;
        memset(&o, 0, sizeof o);
        memset(&r, 0, sizeof r);
        o.rate_hz = pass == 0 ? 0.0 : 1000.0;
        o.plate = pass;  /* every plate summed, then plate 1 alone */
        err[0] = '\0';
        if (io_text_import(path, &o, &r, err, sizeof err) == 0) {
            (void)io_import_finish(&r, &o, err, sizeof err);
        }
        io_recording_free(&r);
    }
    fuzz_quiet_end();
    remove(path);
    return 0;
}
