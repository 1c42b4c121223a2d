/*
 * recording.h — a force-plate recording as an importer hands it over:
 * the plate's force and moment at the file's own rate, already in the
 * rig bus's frame and units (docs/RIG-BUS.md: z vertical up = positive
 * reaction, y antero-posterior = the gymnast's facing direction, x
 * medio-lateral; N and N·m), with what the file said and what the
 * importer did to it, in words, for the sidecar.
 *
 * Channels are stored one array per channel (ch[IO_FX..IO_MZ][k]) so a
 * resampler can read each as a uniform series (host/model/series.h). A
 * channel the file does not have (plain columns of Fz) is all zero and
 * `have[c]` is 0: the trial writer sends 0 there and the sidecar says the
 * channel was absent.
 */
#ifndef LM_IO_RECORDING_H
#define LM_IO_RECORDING_H

#include <stddef.h>

enum { IO_FX = 0, IO_FY, IO_FZ, IO_MX, IO_MY, IO_MZ, IO_NCH };

#define IO_NOTE 512

typedef struct io_points {
    int n_points;              /* markers (C3D POINT:USED), 0 = none */
    long n_frames;
    double rate_hz;
    char (*labels)[32];        /* n_points labels */
    float *xyz_m;              /* n_frames x n_points x 3, lab frame, m; NaN = not seen */
} io_points;

typedef struct io_recording {
    char source[512];          /* the file read */
    char format[192];           /* what it was: "C3D, Intel, 16-bit integer", "OpenSim .mot", ... */
    double rate_hz;            /* the file's sample rate */
    double t0_s;               /* the file's time of the first sample */
    long n;                    /* samples */
    double *ch[IO_NCH];        /* n values each, bus frame, N / N·m */
    int have[IO_NCH];          /* the file gave this channel */
    char plates[IO_NOTE];      /* which plate(s), their type, and how they were combined */
    char axes[IO_NOTE];        /* how the file's axes became the bus's, and the force's sign */
    char moment_ref[IO_NOTE];  /* the point the moments are about */
    char units[IO_NOTE];       /* the file's units and the scaling applied */
    char notes[IO_NOTE];       /* anything else the user should know (zeroing, warnings) */
    io_points points;          /* markers carried along (C3D) */
} io_recording;

/* Allocate n samples of every channel (zeroed). Returns 0 or -1 (memory). */
int io_recording_alloc(io_recording *r, long n);
void io_recording_free(io_recording *r);

/* Append to one of the note strings (bounded; a long note is cut, never overrun). */
void io_note(char *note, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
