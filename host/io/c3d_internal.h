/*
 * c3d_internal.h — what the C3D reader's files share (c3d.h): bounded
 * reads in the file's byte order, the error message with its byte offset,
 * and the frame layout.
 */
#ifndef LM_IO_C3D_INTERNAL_H
#define LM_IO_C3D_INTERNAL_H

#include <stddef.h>

#include "c3d.h"

/* "FILE: byte offset AT: what" into err; returns -1 */
int c3d_fail(const c3d_file *f, char *err, size_t err_size, long at, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
/* n bytes from at lie inside the file */
int c3d_in(const c3d_file *f, long at, long n);
/* reads that return 0 (NaN for floats) outside the file: callers check c3d_in first where it matters */
unsigned c3d_u8(const c3d_file *f, long at);
int c3d_i16(const c3d_file *f, long at);
double c3d_f32(const c3d_file *f, long at);

/* header + parameters -> counts, rates, the data section; checks its size (c3d_data.c) */
int c3d_layout(c3d_file *f, char *err, size_t err_size);

#endif
