/*
 * c3d_data.c — the C3D data section (c3d.h): the frame layout from the
 * header and the parameters, analog channels in physical units, points.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "c3d.h"
#include "c3d_internal.h"

#define BLOCK 512L

/* a parameter's first element, or the header's value if it has none */
static double param_or(const c3d_file *f, const char *g, const char *n, double header_value)
{
    const c3d_param *p = c3d_param_find(f, g, n);
    return (p != NULL && p->count >= 1 && p->type != -1) ? c3d_param_num(f, p, 0) : header_value;
}

/* first and last frame: the header's 16-bit words, or TRIAL:ACTUAL_START/END_FIELD (two words each) */
static void frame_range(c3d_file *f)
{
    const c3d_param *ps = c3d_param_find(f, "TRIAL", "ACTUAL_START_FIELD");
    const c3d_param *pe = c3d_param_find(f, "TRIAL", "ACTUAL_END_FIELD");
    f->first_frame = (long)(c3d_i16(f, 6) & 0xFFFF);
    f->last_frame = (long)(c3d_i16(f, 8) & 0xFFFF);
    if (ps != NULL && pe != NULL && ps->type == 2 && pe->type == 2 && ps->count >= 2 && pe->count >= 2) {
        long s = ((long)c3d_param_num(f, ps, 0) & 0xFFFF) + 65536L * ((long)c3d_param_num(f, ps, 1) & 0xFFFF);
        long e = ((long)c3d_param_num(f, pe, 0) & 0xFFFF) + 65536L * ((long)c3d_param_num(f, pe, 1) & 0xFFFF);
        if (e >= s && s >= 1) {
            f->first_frame = s;
            f->last_frame = e;
        }
    }
}

static int counts(c3d_file *f, long *analog_values, char *err, size_t err_size)
{
    double used_a = param_or(f, "ANALOG", "USED", -1.0);
    f->n_points = (int)param_or(f, "POINT", "USED", (double)(c3d_i16(f, 2) & 0xFFFF));
    *analog_values = (long)(c3d_i16(f, 4) & 0xFFFF);
    if (f->n_points < 0) {
        return c3d_fail(f, err, err_size, 2, "%d points", f->n_points);
    }
    f->n_analog = used_a >= 0.0 ? (int)used_a : 0;
    if (f->n_analog < 0 || (f->n_analog == 0 && *analog_values != 0)) {
        return c3d_fail(f, err, err_size, 4, "%ld analog values a frame but ANALOG:USED is %d", *analog_values,
                        f->n_analog);
    }
    if (f->n_analog > 0 && *analog_values % f->n_analog != 0) {
        return c3d_fail(f, err, err_size, 4, "%ld analog values a frame is not a multiple of ANALOG:USED = %d",
                        *analog_values, f->n_analog);
    }
    f->analog_per_frame = f->n_analog > 0 ? (int)(*analog_values / f->n_analog) : 0;
    return 0;
}

int c3d_layout(c3d_file *f, char *err, size_t err_size)
{
    long analog_values;
    long start_block;
    long need;
    if (counts(f, &analog_values, err, err_size) != 0) {
        return -1;
    }
    f->point_scale = param_or(f, "POINT", "SCALE", c3d_f32(f, 12));
    f->point_rate_hz = param_or(f, "POINT", "RATE", c3d_f32(f, 20));
    f->is_float = f->point_scale < 0.0;
    if (!isfinite(f->point_scale) || f->point_scale == 0.0) {
        return c3d_fail(f, err, err_size, 12, "POINT:SCALE is %g: neither integer (> 0) nor float (< 0) data",
                        f->point_scale);
    }
    if (!(f->point_rate_hz > 0.0) || !isfinite(f->point_rate_hz)) {
        return c3d_fail(f, err, err_size, 20, "the frame rate is %g Hz", f->point_rate_hz);
    }
    f->analog_rate_hz = f->point_rate_hz * (double)f->analog_per_frame;
    {
        char fmt[16];
        c3d_param_str(f, c3d_param_find(f, "ANALOG", "FORMAT"), 0, fmt, sizeof fmt);
        f->analog_unsigned = strncmp(fmt, "UNSIGNED", 8) == 0;
    }
    frame_range(f);
    if (f->last_frame < f->first_frame) {
        return c3d_fail(f, err, err_size, 6, "frames %ld to %ld", f->first_frame, f->last_frame);
    }
    f->n_frames = f->last_frame - f->first_frame + 1;
    /* POINT:DATA_START (16-bit unsigned) unless it is 0 or 1 (some writers leave it 0): then the header's */
    start_block = (long)param_or(f, "POINT", "DATA_START", 0.0) & 0xFFFF;
    if (start_block < 2) {
        start_block = (long)(c3d_i16(f, 16) & 0xFFFF);
    }
    f->data_offset = (start_block - 1) * BLOCK;
    f->frame_bytes = (4L * f->n_points + analog_values) * (f->is_float ? 4L : 2L);
    if (start_block < 2 || f->data_offset > f->len) {
        return c3d_fail(f, err, err_size, 16, "the data section starts at block %ld, %s", start_block,
                        start_block < 2 ? "inside the header" : "beyond the end of the file");
    }
    need = f->n_frames * f->frame_bytes;
    if (f->frame_bytes > 0 && (f->n_frames > (f->len / f->frame_bytes) + 1 || !c3d_in(f, f->data_offset, need))) {
        return c3d_fail(f, err, err_size, f->len, "truncated: %ld frames of %ld bytes need %ld bytes from byte "
                        "offset %ld, the file ends at %ld", f->n_frames, f->frame_bytes, need, f->data_offset, f->len);
    }
    return 0;
}

double c3d_analog_raw(const c3d_file *f, int c, long k)
{
    long fr = k / (f->analog_per_frame > 0 ? f->analog_per_frame : 1);
    long s = k % (f->analog_per_frame > 0 ? f->analog_per_frame : 1);
    long word = 4L * f->n_points + s * f->n_analog + c;
    long at = f->data_offset + fr * f->frame_bytes + word * (f->is_float ? 4L : 2L);
    if (f->is_float) {
        return c3d_f32(f, at);
    }
    return f->analog_unsigned ? (double)(c3d_i16(f, at) & 0xFFFF) : (double)c3d_i16(f, at);
}

/* ANALOG:SCALE, OFFSET and GEN_SCALE of channel c, checked */
static int channel_scale(const c3d_file *f, int c, double *scale, double *offset, char *err, size_t err_size)
{
    const c3d_param *ps = c3d_param_find(f, "ANALOG", "SCALE");
    const c3d_param *po = c3d_param_find(f, "ANALOG", "OFFSET");
    double gen = param_or(f, "ANALOG", "GEN_SCALE", 1.0);
    if (ps == NULL || ps->count <= c || po == NULL || po->count <= c) {
        const c3d_param *bad = ps == NULL || ps->count <= c ? ps : po;
        return c3d_fail(f, err, err_size, bad != NULL ? bad->record : 0,
                        "ANALOG:%s has no value for channel %d (of %d used)", bad == po ? "OFFSET" : "SCALE", c + 1,
                        f->n_analog);
    }
    *scale = c3d_param_num(f, ps, c) * gen;
    *offset = c3d_param_num(f, po, c);
    if (f->analog_unsigned && po->type == 2) {
        *offset = (double)((long)*offset & 0xFFFF);
    }
    if (!isfinite(*scale) || !isfinite(*offset)) {
        return c3d_fail(f, err, err_size, ps->offset, "ANALOG:SCALE/OFFSET of channel %d is not a finite number",
                        c + 1);
    }
    return 0;
}

int c3d_analog(const c3d_file *f, int c, double *out, char *err, size_t err_size)
{
    double scale = 0.0;
    double offset = 0.0;
    long n = f->n_frames * f->analog_per_frame;
    long k;
    if (c < 0 || c >= f->n_analog) {
        return c3d_fail(f, err, err_size, 0, "analog channel %d: the file has %d", c + 1, f->n_analog);
    }
    if (channel_scale(f, c, &scale, &offset, err, err_size) != 0) {
        return -1;
    }
    for (k = 0; k < n; ++k) {
        double raw = c3d_analog_raw(f, c, k);
        if (!isfinite(raw)) {
            long fr = k / f->analog_per_frame;
            long word = 4L * f->n_points + (k % f->analog_per_frame) * f->n_analog + c;
            return c3d_fail(f, err, err_size, f->data_offset + fr * f->frame_bytes + word * 4L,
                            "analog channel %d, sample %ld: not a finite number", c + 1, k);
        }
        out[k] = (raw - offset) * scale;
    }
    return 0;
}

int c3d_points(const c3d_file *f, float *xyz, char *err, size_t err_size)
{
    long fr;
    int i;
    int d;
    long w = f->is_float ? 4L : 2L;
    (void)err;
    (void)err_size;
    for (fr = 0; fr < f->n_frames; ++fr) {
        for (i = 0; i < f->n_points; ++i) {
            long at = f->data_offset + fr * f->frame_bytes + 4L * i * w;
            double res = f->is_float ? c3d_f32(f, at + 3 * w) : (double)c3d_i16(f, at + 3 * w);
            int valid = isfinite(res) && res >= 0.0;
            for (d = 0; d < 3; ++d) {
                double v = f->is_float ? c3d_f32(f, at + d * w) : (double)c3d_i16(f, at + d * w) * f->point_scale;
                xyz[((size_t)fr * (size_t)f->n_points + (size_t)i) * 3 + (size_t)d] =
                    (valid && isfinite(v)) ? (float)v : NAN;
            }
        }
    }
    return 0;
}
