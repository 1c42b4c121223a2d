/*
 * import.c — see import.h: the format by content, then the common steps.
 */
#include "import.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "c3d.h"
#include "text_import.h"

/* a C3D file: header key 0x50 in byte 1, and binary (a NUL in the first
 * block) or the processor byte of the parameter block it names is 84..86
 * (text such as "FP1" has 'P' there too) */
static int is_c3d(const char *path)
{
    unsigned char h[2];
    unsigned char proc[4];
    FILE *f = fopen(path, "rb");
    int yes = 0;
    if (f == NULL) {
        return 0;
    }
    if (fread(h, 1, 2, f) == 2 && h[1] == 0x50) {
        unsigned char head[510];
        size_t n = fread(head, 1, sizeof head, f);
        /* a binary file with the C3D key: the C3D reader says what is wrong with it (text has no NUL) */
        yes = memchr(head, 0, n) != NULL;
        if (!yes && h[0] >= 2 && fseek(f, ((long)h[0] - 1) * 512L, SEEK_SET) == 0 && fread(proc, 1, 4, f) == 4) {
            yes = proc[3] >= 84 && proc[3] <= 86;
        }
    }
    fclose(f);
    return yes;
}

int io_import_file(const char *path, const io_import_opts *o, io_recording *r, char *err, size_t err_size)
{
    FILE *f = fopen(path, "rb");
    memset(r, 0, sizeof *r);
    if (f == NULL) {
        snprintf(err, err_size, "%s: %s", path, strerror(errno));
        return -1;
    }
    fclose(f);
    snprintf(r->source, sizeof r->source, "%s", path);
    if (is_c3d(path)) {
        if (io_c3d_import(path, o, r, err, err_size) != 0) {
            return -1;
        }
    } else if (io_text_import(path, o, r, err, err_size) != 0) {
        return -1;
    }
    return io_import_finish(r, o, err, err_size);
}

static void apply_sign(io_recording *r, const io_import_opts *o)
{
    double most = 0.0;
    long k;
    int c;
    int flip;
    for (k = 0; k < r->n; ++k) {
        if (fabs(r->ch[IO_FZ][k]) > fabs(most)) {
            most = r->ch[IO_FZ][k];
        }
    }
    flip = o->sign == IO_SIGN_FLIP || (o->sign == IO_SIGN_AUTO && most < 0.0);
    if (flip) {
        for (c = 0; c < IO_NCH; ++c) {
            for (k = 0; k < r->n; ++k) {
                r->ch[c][k] = -r->ch[c][k];
            }
        }
    }
    io_note(r->axes, "%s%s (--sign %s, largest Fz %.1f N)", r->axes[0] ? "; " : "",
            flip ? "negated" : "sign kept", o->sign == IO_SIGN_AUTO ? "auto" : o->sign == IO_SIGN_FLIP ? "flip" : "keep",
            most);
}

static int crop(io_recording *r, const io_import_opts *o, char *err, size_t err_size)
{
    long first = (long)ceil(o->start_s * r->rate_hz - 1e-9);
    long last = o->end_s > 0.0 ? (long)floor(o->end_s * r->rate_hz + 1e-9) : r->n - 1;
    int c;
    if (first < 0) {
        first = 0;
    }
    if (last > r->n - 1) {
        last = r->n - 1;
    }
    if (last - first + 1 < 2) {
        snprintf(err, err_size, "%s: --start %.6g s / --end %.6g s leave fewer than 2 of its %ld samples", r->source,
                 o->start_s, o->end_s, r->n);
        return -1;
    }
    if (first == 0 && last == r->n - 1) {
        return 0;
    }
    for (c = 0; c < IO_NCH; ++c) {
        memmove(r->ch[c], r->ch[c] + first, (size_t)(last - first + 1) * sizeof(double));
    }
    io_note(r->notes, "%scropped to samples %ld..%ld of %ld (%.6g s to %.6g s after the file's first)",
            r->notes[0] ? "; " : "", first, last, r->n, (double)first / r->rate_hz, (double)last / r->rate_hz);
    r->t0_s += (double)first / r->rate_hz;
    r->n = last - first + 1;
    return 0;
}

int io_import_finish(io_recording *r, const io_import_opts *o, char *err, size_t err_size)
{
    apply_sign(r, o);
    return crop(r, o, err, err_size);
}
