/*
 * c3d_info.c — `landing import FILE --info` for a C3D file: the header's
 * and the parameters' story in words (c3d.h).
 */
#include <stdio.h>
#include <stdlib.h>

#include "c3d.h"

static void print_param(const c3d_file *f, const c3d_param *p, FILE *out)
{
    long i;
    int d;
    fprintf(out, "  %s:%s type %d dims [", p->group, p->name, p->type);
    for (d = 0; d < p->n_dims; ++d) {
        fprintf(out, "%s%d", d ? "," : "", p->dims[d]);
    }
    fprintf(out, "] at byte %ld:", p->offset);
    if (p->type == -1) {
        long n = p->n_dims >= 2 ? p->count / (p->dims[0] > 0 ? p->dims[0] : 1) : 1;
        for (i = 0; i < n && i < 64; ++i) {
            char s[256];
            c3d_param_str(f, p, i, s, sizeof s);
            fprintf(out, " '%s'", s);
        }
        if (n > 64) {
            fprintf(out, " ... (%ld strings)", n);
        }
    } else {
        for (i = 0; i < p->count && i < 48; ++i) {
            fprintf(out, " %.9g", c3d_param_num(f, p, i));
        }
        if (p->count > 48) {
            fprintf(out, " ... (%ld values)", p->count);
        }
    }
    fprintf(out, "\n");
}

int c3d_print_info(const char *path, FILE *out, char *err, size_t err_size)
{
    c3d_file f;
    int i;
    if (c3d_open(path, &f, err, err_size) != 0) {
        return -1;
    }
    fprintf(out, "C3D %s\n", path);
    fprintf(out, "processor: %s; data: %s (POINT:SCALE %.9g)\n",
            f.proc == C3D_INTEL ? "Intel" : f.proc == C3D_DEC ? "DEC" : "SGI/MIPS",
            f.is_float ? "float" : "16-bit integer", f.point_scale);
    fprintf(out, "frames: %ld..%ld (%ld) at %.9g Hz; points: %d; analog: %d channels x %d samples a frame = %.9g Hz\n",
            f.first_frame, f.last_frame, f.n_frames, f.point_rate_hz, f.n_points, f.n_analog, f.analog_per_frame,
            f.analog_rate_hz);
    fprintf(out, "data: from byte %ld, %ld bytes a frame, %ld bytes in all (file %ld bytes)\n", f.data_offset,
            f.frame_bytes, f.frame_bytes * f.n_frames, f.len);
    fprintf(out, "parameters: %d\n", f.n_params);
    for (i = 0; i < f.n_params; ++i) {
        print_param(&f, &f.params[i], out);
    }
    c3d_close(&f);
    return 0;
}

int c3d_write_analog_csv(const c3d_file *f, const char *path, char *err, size_t err_size)
{
    const c3d_param *pl = c3d_param_find(f, "ANALOG", "LABELS");
    long n = f->n_frames * f->analog_per_frame;
    double *v;
    FILE *out;
    long k;
    int c;
    if (f->n_analog <= 0 || n <= 0) {
        snprintf(err, err_size, "%s: no analog data", f->path);
        return -1;
    }
    v = malloc((size_t)n * (size_t)f->n_analog * sizeof(double));
    if (v == NULL) {
        snprintf(err, err_size, "%s: out of memory", f->path);
        return -1;
    }
    for (c = 0; c < f->n_analog; ++c) {
        if (c3d_analog(f, c, v + (size_t)c * (size_t)n, err, err_size) != 0) {
            free(v);
            return -1;
        }
    }
    out = fopen(path, "w");
    if (out == NULL) {
        free(v);
        snprintf(err, err_size, "%s: cannot write it", path);
        return -1;
    }
    fprintf(out, "t_s");
    for (c = 0; c < f->n_analog; ++c) {
        char s[64];
        c3d_param_str(f, pl, c, s, sizeof s);
        for (char *q = s; *q; ++q) {
            if (*q == ',' || *q == '"') {
                *q = '_';
            }
        }
        fprintf(out, ",%s", s[0] ? s : "channel");
    }
    fprintf(out, "\n");
    for (k = 0; k < n; ++k) {
        fprintf(out, "%.9f", (double)(f->first_frame - 1) / f->point_rate_hz + (double)k / f->analog_rate_hz);
        for (c = 0; c < f->n_analog; ++c) {
            fprintf(out, ",%.9g", v[(size_t)c * (size_t)n + (size_t)k]);
        }
        fprintf(out, "\n");
    }
    free(v);
    if (fclose(out) != 0) {
        snprintf(err, err_size, "%s: write error", path);
        return -1;
    }
    return 0;
}
