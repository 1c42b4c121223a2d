/*
 * c3d.h — a C3D file reader of our own (the product takes no packages),
 * that trusts no size or offset in the file.
 *
 * The format (c3d.org, "The C3D File Format User Guide"; summarised in
 * docs/IMPORT.md): 512-byte blocks; block 1 the header (16-bit words:
 * parameter block, key 0x50, points, analog values per frame, first and
 * last frame, gap, scale (float), data block, analog samples per frame,
 * frame rate (float)); from the parameter block on the parameter section
 * (4 bytes: two reserved, block count, processor 83 + 1 Intel, 2 DEC,
 * 3 SGI/MIPS; then group and parameter records, each with a signed name
 * length, a group id, the name, a 16-bit offset to the next record, and
 * for a parameter its type (-1 char, 1 byte, 2 int16, 4 float), dims and
 * data); from POINT:DATA_START (or the header's data block) the frames:
 * per frame, 4 words a point (x, y, z, residual) then the analog values,
 * as int16 (POINT:SCALE > 0) or float (POINT:SCALE < 0). Intel: little
 * endian IEEE; SGI/MIPS: big endian IEEE; DEC: little-endian int16 and
 * VAX F floats (the 16-bit halves swapped, then a quarter of the IEEE
 * value).
 *
 * Checked, each failure reported with the byte offset it is at: the file
 * at least one block; the header key; the parameter block inside the
 * file; the processor byte; every record inside the parameter section
 * (by its block count, or up to the data section when a writer
 * understated the count: said in the import's notes) and the file, moving forward, with a valid type, at most 7 dims, a
 * printable name; every parameter the reader uses present with the type
 * and element count it needs; the data section's start and its size
 * (frames x frame bytes) inside the file; analog values per frame a
 * multiple of the channels used; plate channel numbers within the analog
 * channels; every float finite.
 */
#ifndef LM_IO_C3D_H
#define LM_IO_C3D_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "import.h"
#include "recording.h"

#define C3D_MAX_PARAMS 4096
#define C3D_MAX_BYTES (1L << 30)

enum { C3D_INTEL = 84, C3D_DEC = 85, C3D_SGI = 86 };

typedef struct c3d_param {
    char group[64];
    char name[64];
    int type;            /* -1 char, 1 byte, 2 int16, 4 float */
    int n_dims;
    int dims[7];
    long count;          /* elements (product of dims; 1 for a scalar) */
    long offset;         /* byte offset of its data in the file */
    long record;         /* byte offset of its record (for messages) */
    int group_id;        /* the record's group number */
} c3d_param;

typedef struct c3d_file {
    char path[512];
    unsigned char *buf;
    long len;
    int proc;            /* C3D_INTEL / C3D_DEC / C3D_SGI */
    int n_params;
    c3d_param *params;
    /* from the header and the parameters */
    int n_points;
    int n_analog;        /* ANALOG:USED */
    int analog_per_frame;/* analog samples per frame (per channel) */
    long first_frame, last_frame, n_frames;
    double point_scale;  /* < 0: float data */
    double point_rate_hz;
    double analog_rate_hz;
    long data_offset;    /* byte offset of the first frame */
    long frame_bytes;
    int is_float;
    int analog_unsigned; /* ANALOG:FORMAT = UNSIGNED: integer analog values are 0..65535 */
    long param_end;      /* the parameter section's end by its block count */
    long param_limit;    /* the bound records are checked against: that, or the data section's start if later */
    int param_overrun;   /* records ran past param_end (an understated block count) */
} c3d_file;

/* Open and check path (header, parameters, data section size). Returns 0,
 * or -1 with "FILE: byte offset N: what" in err. */
int c3d_open(const char *path, c3d_file *f, char *err, size_t err_size);
/* The same on bytes in memory (copied; name is for the messages). */
int c3d_open_buffer(const unsigned char *data, long len, const char *name, c3d_file *f, char *err, size_t err_size);
void c3d_close(c3d_file *f);

/* the parameter GROUP:NAME (case-insensitive), or NULL */
const c3d_param *c3d_param_find(const c3d_file *f, const char *group, const char *name);
/* element i of a numeric parameter as a double (int16 read signed) */
double c3d_param_num(const c3d_file *f, const c3d_param *p, long i);
/* element i of a char parameter of dims (len, n): the i-th string, blanks trimmed */
void c3d_param_str(const c3d_file *f, const c3d_param *p, long i, char *out, size_t size);

/* Analog channel c (0-based) in physical units: (raw - OFFSET) x SCALE x
 * GEN_SCALE, n_frames x analog_per_frame values into out. Returns 0 or -1
 * with err (a missing or short ANALOG:SCALE/OFFSET, a non-finite value). */
int c3d_analog(const c3d_file *f, int c, double *out, char *err, size_t err_size);
/* The raw value of analog channel c at sample k (before offset and scale). */
double c3d_analog_raw(const c3d_file *f, int c, long k);
/* Points: xyz in the file's POINT:UNITS (x |scale| for integer data), NaN where the residual says invalid. */
int c3d_points(const c3d_file *f, float *xyz, char *err, size_t err_size);

/* The importer (import.h): plates (TYPE 2, 3, 4) into the recording. */
int io_c3d_import(const char *path, const io_import_opts *o, io_recording *r, char *err, size_t err_size);
/* The same from an open file. */
int c3d_read_plates(const c3d_file *f, const io_import_opts *o, io_recording *r, char *err, size_t err_size);

/* Every analog channel in physical units as CSV (t_s, then one column a
 * channel named by ANALOG:LABELS). Returns 0 or -1 with err. */
int c3d_write_analog_csv(const c3d_file *f, const char *path, char *err, size_t err_size);

/* `landing import --info`: the header, parameters and plates, in words. */
int c3d_print_info(const char *path, FILE *out, char *err, size_t err_size);

#endif
