/*
 * fuzz_c3d.c — libFuzzer target: the C3D reader (host/io/c3d.h) on any
 * bytes: open (header, parameters, layout), then every analog channel,
 * the points and the plates as the importer reads them. Whatever the
 * bytes, it must return an error or a result, never read outside them.
 * The reader's warnings (a parameter of an undefined group) go to stderr,
 * which is muted while it runs (fuzz_quiet.h): printed for every input they
 * slowed the run to about 150 inputs/s.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "host/io/c3d.h"
#include "fuzz_quiet.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    c3d_file f;
    io_recording r;
    io_import_opts o;
    char err[640];
    long n;
    if (size > (1u << 22)) {
        return 0;
    }
    fuzz_quiet_begin();
    if (c3d_open_buffer(data, (long)size, "fuzz", &f, err, sizeof err) != 0) {
        fuzz_quiet_end();
        return 0;
    }
    n = f.n_frames * f.analog_per_frame;
    if (n > 0 && n < (1L << 20) && f.n_analog > 0) {
        double *v = malloc((size_t)n * sizeof(double));
        int c;
        for (c = 0; v != NULL && c < f.n_analog && c < 64; ++c) {
            (void)c3d_analog(&f, c, v, err, sizeof err);
        }
        free(v);
    }
    if (f.n_points > 0 && f.n_frames > 0 && (size_t)f.n_points * (size_t)f.n_frames < (1u << 20)) {
        float *xyz = malloc((size_t)f.n_points * (size_t)f.n_frames * 3u * sizeof(float));
        if (xyz != NULL) {
            (void)c3d_points(&f, xyz, err, sizeof err);
        }
        free(xyz);
    }
    memset(&o, 0, sizeof o);
    memset(&r, 0, sizeof r);
    if (n < (1L << 20) && c3d_read_plates(&f, &o, &r, err, sizeof err) == 0) {
        (void)io_import_finish(&r, &o, err, sizeof err);
    }
    io_recording_free(&r);
    c3d_close(&f);
    fuzz_quiet_end();
    return 0;
}
