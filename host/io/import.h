/*
 * import.h — lab recordings in: a file of force-plate data (C3D, or CSV /
 * text / OpenSim .mot/.sto) read into a recording (recording.h) in the rig
 * bus's frame, ready for trial_write.h.
 *
 *   C3D (c3d.h): recognised by its header (byte 1 = 0x50); every processor
 *   (Intel, DEC, SGI/MIPS) and data format (16-bit integer, float);
 *   FORCE_PLATFORM TYPE 1, 2, 3, 4; markers carried along.
 *   Text (text_import.h): anything else; tab-, comma- or blank-separated,
 *   CRLF or LF, OpenSim .mot/.sto (header to `endheader`, columns
 *   [prefix]ground_force_v{x,y,z}, ..._p{x,y,z}, [prefix]ground_torque_{x,y,z}),
 *   or plain columns of vertical force in N (with a header line or none,
 *   a `time` column or a stated --rate).
 *
 * What the importer cannot know is an option and is written in the
 * sidecar: which plate (or the sum), the file axis pointing forward, the
 * force's sign convention, the rate of a file without a time column.
 */
#ifndef LM_IO_IMPORT_H
#define LM_IO_IMPORT_H

#include <stddef.h>

#include "recording.h"

enum { IO_SIGN_AUTO = 0, IO_SIGN_KEEP = 1, IO_SIGN_FLIP = 2 };

typedef struct io_import_opts {
    double rate_hz;    /* the sample rate of a file without a time column (0: from the file) */
    int plate;         /* 0: every plate, summed; N: plate N only (1-based) */
    int forward;       /* the file axis (axes.h code) pointing forward; 0: the format's default (+x) */
    int sign;          /* IO_SIGN_*: auto = make the loaded vertical force positive (the reaction) */
    double start_s;    /* keep from this time after the file's first sample */
    double end_s;      /* ... up to this one (0: to the end) */
} io_import_opts;

/* Read path. Returns 0, or -1 with the reason in err (file:line or byte
 * offset where it applies). r is to be freed with io_recording_free. */
int io_import_file(const char *path, const io_import_opts *o, io_recording *r, char *err, size_t err_size);

/* The steps every importer ends with: the sign (auto/keep/flip) and the
 * crop. Returns 0, or -1 with err (nothing left after the crop). */
int io_import_finish(io_recording *r, const io_import_opts *o, char *err, size_t err_size);

#endif
