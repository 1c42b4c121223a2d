/*
 * c3d.c — the C3D file, its header and its parameter section (c3d.h).
 * Every read goes through get_u8/get_i16/get_f32 with the offset checked
 * against the file's length; every record against the section's end.
 */
#include "c3d.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "c3d_internal.h"

#define BLOCK 512L

int c3d_fail(const c3d_file *f, char *err, size_t err_size, long at, const char *fmt, ...)
{
    char what[400];
    va_list ap;
    va_start(ap, fmt);
    (void)vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    snprintf(err, err_size, "%s: byte offset %ld: %s", f->path, at, what);
    return -1;
}

int c3d_in(const c3d_file *f, long at, long n)
{
    return at >= 0 && n >= 0 && at <= f->len && n <= f->len - at;
}

unsigned c3d_u8(const c3d_file *f, long at)
{
    return c3d_in(f, at, 1) ? f->buf[at] : 0u;
}

int c3d_i16(const c3d_file *f, long at)
{
    unsigned lo;
    unsigned hi;
    if (!c3d_in(f, at, 2)) {
        return 0;
    }
    lo = f->proc == C3D_SGI ? f->buf[at + 1] : f->buf[at];
    hi = f->proc == C3D_SGI ? f->buf[at] : f->buf[at + 1];
    return (int)(int16_t)(uint16_t)(lo | (hi << 8));
}

/* IEEE or VAX F float at `at` (NaN outside the file, or a VAX reserved operand) */
double c3d_f32(const c3d_file *f, long at)
{
    unsigned char b[4];
    uint32_t u;
    float v;
    if (!c3d_in(f, at, 4)) {
        return NAN;
    }
    memcpy(b, f->buf + at, 4);
    if (f->proc == C3D_SGI) {
        u = (uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 | (uint32_t)b[2] << 8 | b[3];
    } else if (f->proc == C3D_DEC) {
        /* VAX F: the 16-bit halves in the other order, exponent bias 129 (a quarter of the IEEE reading) */
        u = (uint32_t)b[1] << 24 | (uint32_t)b[0] << 16 | (uint32_t)b[3] << 8 | b[2];
        if ((u & 0x7F800000u) == 0) {
            return (u & 0x80000000u) ? NAN : 0.0; /* exponent 0: zero, or the reserved operand */
        }
    } else {
        u = (uint32_t)b[3] << 24 | (uint32_t)b[2] << 16 | (uint32_t)b[1] << 8 | b[0];
    }
    memcpy(&v, &u, 4);
    return f->proc == C3D_DEC ? (double)v / 4.0 : (double)v;
}

static int read_file(c3d_file *f, char *err, size_t err_size)
{
    FILE *fp = fopen(f->path, "rb");
    long size;
    if (fp == NULL) {
        snprintf(err, err_size, "%s: %s", f->path, strerror(errno));
        return -1;
    }
    if (fseek(fp, 0, SEEK_END) != 0 || (size = ftell(fp)) < 0 || fseek(fp, 0, SEEK_SET) != 0) {
        fclose(fp);
        snprintf(err, err_size, "%s: cannot tell its size", f->path);
        return -1;
    }
    if (size > C3D_MAX_BYTES) {
        fclose(fp);
        snprintf(err, err_size, "%s: %ld bytes, more than the %ld this reader takes", f->path, size, C3D_MAX_BYTES);
        return -1;
    }
    f->buf = malloc(size > 0 ? (size_t)size : 1u);
    if (f->buf == NULL || fread(f->buf, 1, (size_t)size, fp) != (size_t)size) {
        fclose(fp);
        snprintf(err, err_size, "%s: cannot read it", f->path);
        return -1;
    }
    fclose(fp);
    f->len = size;
    return 0;
}

/* the parameter block and the processor byte (needed before any 16-bit word can be read) */
static int open_sections(c3d_file *f, long *pstart, long *pend, char *err, size_t err_size)
{
    long pb;
    unsigned proc;
    if (f->len < BLOCK) {
        return c3d_fail(f, err, err_size, f->len, "the file has %ld bytes, less than the 512-byte header", f->len);
    }
    if (f->buf[1] != 0x50) {
        return c3d_fail(f, err, err_size, 1, "the header key is 0x%02X, not 0x50: not a C3D file", f->buf[1]);
    }
    pb = f->buf[0];
    *pstart = (pb - 1) * BLOCK;
    if (pb < 2 || !c3d_in(f, *pstart, 4)) {
        return c3d_fail(f, err, err_size, 0, "the parameter section starts at block %ld, %s", pb,
                        pb < 2 ? "inside the header" : "beyond the end of the file");
    }
    proc = f->buf[*pstart + 3];
    if (proc != C3D_INTEL && proc != C3D_DEC && proc != C3D_SGI) {
        return c3d_fail(f, err, err_size, *pstart + 3, "processor type %u, not 84 (Intel), 85 (DEC) or 86 (SGI/MIPS)",
                        proc);
    }
    f->proc = (int)proc;
    *pend = *pstart + (long)f->buf[*pstart + 2] * BLOCK;
    f->param_end = *pend;
    if (f->buf[*pstart + 2] == 0) {
        return c3d_fail(f, err, err_size, *pstart + 2, "the parameter section has 0 blocks");
    }
    if (*pend > f->len) {
        return c3d_fail(f, err, err_size, *pstart + 2, "the parameter section's %u blocks end at byte %ld, beyond "
                        "the file's %ld bytes (truncated?)", f->buf[*pstart + 2], *pend, f->len);
    }
    {
        long data_block0 = (long)(c3d_i16(f, 16) & 0xFFFF);
        if (data_block0 > pb && *pend > (data_block0 - 1) * BLOCK) {
            return c3d_fail(f, err, err_size, *pstart + 2, "the parameter section's %u blocks from block %ld run "
                            "into the data section at block %ld", f->buf[*pstart + 2], pb, data_block0);
        }
    }
    {
        /* Some writers understate the block count; the records may then run on up to the data
         * section (header word 9), which is still a bound every record is checked against. */
        long data_block = (long)(c3d_i16(f, 16) & 0xFFFF);
        long data_at = (data_block - 1) * BLOCK;
        if (data_at > *pend && data_at <= f->len) {
            f->param_limit = data_at;
        } else {
            f->param_limit = *pend;
        }
    }
    return 0;
}

static int check_name(const c3d_file *f, long at, int len, char *out, size_t size)
{
    int i;
    if (len <= 0 || (size_t)len >= size) {
        return -1;
    }
    for (i = 0; i < len; ++i) {
        unsigned char ch = f->buf[at + i];
        if (!isprint(ch)) {
            return -1;
        }
        out[i] = (char)ch;
    }
    out[len] = '\0';
    return 0;
}

/* one parameter record's body (after name and next-offset): type, dims, data */
static int read_param_body(c3d_file *f, c3d_param *p, long at, long end, char *err, size_t err_size)
{
    long count = 1;
    int d;
    int size;
    if (!c3d_in(f, at, 2) || at + 2 > end) {
        return c3d_fail(f, err, err_size, at, "parameter %s: its type and dims run past the section's end", p->name);
    }
    p->type = (int)(signed char)f->buf[at];
    p->n_dims = f->buf[at + 1];
    if (p->type != -1 && p->type != 1 && p->type != 2 && p->type != 4) {
        return c3d_fail(f, err, err_size, at, "parameter %s: type %d (not -1, 1, 2 or 4)", p->name, p->type);
    }
    if (p->n_dims > 7) {
        return c3d_fail(f, err, err_size, at + 1, "parameter %s: %d dimensions (at most 7)", p->name, p->n_dims);
    }
    if (at + 2 + p->n_dims > end) {
        return c3d_fail(f, err, err_size, at + 2, "parameter %s: its dims run past the section's end", p->name);
    }
    for (d = 0; d < p->n_dims; ++d) {
        p->dims[d] = f->buf[at + 2 + d];
        count *= p->dims[d];
    }
    size = p->type < 0 ? 1 : p->type;
    p->count = count;
    p->offset = at + 2 + p->n_dims;
    if (p->offset + count * size > end) {
        return c3d_fail(f, err, err_size, p->offset, "parameter %s: %ld bytes of data run past the parameter "
                        "section's end at byte %ld", p->name, count * size, end);
    }
    return 0;
}

/* the records: groups (negative id) and parameters (positive id) */
static int read_params(c3d_file *f, long at, long end, char *err, size_t err_size)
{
    char gnames[128][64];
    int gid;
    memset(gnames, 0, sizeof gnames);
    f->params = calloc(C3D_MAX_PARAMS, sizeof *f->params);
    if (f->params == NULL) {
        return c3d_fail(f, err, err_size, at, "out of memory");
    }
    while (at < end) {
        int nlen;
        if (at + 2 > end) {
            return c3d_fail(f, err, err_size, at, "a record's header runs past the parameter section's end");
        }
        nlen = (int)(signed char)f->buf[at];
        char name[64];
        long next_field;
        int next;
        if (nlen == 0) {
            break; /* the end of the records */
        }
        nlen = nlen < 0 ? -nlen : nlen; /* negative: locked */
        gid = (int)(signed char)f->buf[at + 1];
        next_field = at + 2 + nlen;
        if (next_field + 2 > end || check_name(f, at + 2, nlen, name, sizeof name) != 0) {
            return c3d_fail(f, err, err_size, at, "a record whose name (%d characters) %s", nlen,
                            next_field + 2 > end ? "runs past the parameter section" : "is not printable text");
        }
        next = c3d_i16(f, next_field);
        if (gid < 0) {
            snprintf(gnames[(-gid) & 127], 64, "%s", name);
        } else if (gid > 0) {
            c3d_param *p;
            if (f->n_params >= C3D_MAX_PARAMS) {
                return c3d_fail(f, err, err_size, at, "more than %d parameters", C3D_MAX_PARAMS);
            }
            p = &f->params[f->n_params];
            memset(p, 0, sizeof *p);
            p->record = at;
            snprintf(p->name, sizeof p->name, "%s", name);
            p->group_id = gid;
            snprintf(p->group, sizeof p->group, "#%d", gid); /* named below: a group may follow its parameters */
            if (read_param_body(f, p, next_field + 2, end, err, err_size) != 0) {
                return -1;
            }
            f->n_params++;
        } else {
            return c3d_fail(f, err, err_size, at + 1, "record '%s' with group id 0", name);
        }
        if (next == 0) {
            break; /* the last record */
        }
        if (next < 0 || next_field + next > end) {
            return c3d_fail(f, err, err_size, next_field, "record '%s': offset %d to the next record points %s", name,
                            next, next < 0 ? "backwards" : "past the parameter section's end");
        }
        at = next_field + next;
    }
    if (at > f->param_end && !f->param_overrun) {
        f->param_overrun = 1;
    }
    for (gid = 0; gid < f->n_params; ++gid) {
        c3d_param *p = &f->params[gid];
        int id = p->group_id & 127;
        if (gnames[id][0] == '\0') {
            /* harmless for what is read here, but said: the name stays "#N" and no lookup finds it */
            fprintf(stderr, "%s: byte offset %ld: parameter %s belongs to group %d, which is not defined (kept as "
                            "#%d)\n", f->path, p->record, p->name, id, id);
            continue;
        }
        snprintf(p->group, sizeof p->group, "%s", gnames[id]);
    }
    return 0;
}

const c3d_param *c3d_param_find(const c3d_file *f, const char *group, const char *name)
{
    int i;
    for (i = 0; i < f->n_params; ++i) {
        if (strcasecmp(f->params[i].group, group) == 0 && strcasecmp(f->params[i].name, name) == 0) {
            return &f->params[i];
        }
    }
    return NULL;
}

double c3d_param_num(const c3d_file *f, const c3d_param *p, long i)
{
    if (p == NULL || i < 0 || i >= p->count) {
        return NAN;
    }
    switch (p->type) {
    case 1: return (double)(signed char)c3d_u8(f, p->offset + i);
    case 2: return (double)c3d_i16(f, p->offset + 2 * i);
    case 4: return c3d_f32(f, p->offset + 4 * i);
    default: return NAN;
    }
}

void c3d_param_str(const c3d_file *f, const c3d_param *p, long i, char *out, size_t size)
{
    long len;
    long n;
    long k;
    size_t o = 0;
    out[0] = '\0';
    if (p == NULL || p->type != -1) {
        return;
    }
    len = p->n_dims >= 1 ? p->dims[0] : p->count;
    n = p->n_dims >= 2 ? p->count / (len > 0 ? len : 1) : 1;
    if (i < 0 || i >= n || len <= 0) {
        return;
    }
    for (k = 0; k < len && o + 1 < size; ++k) {
        unsigned char ch = (unsigned char)c3d_u8(f, p->offset + i * len + k);
        out[o++] = isprint(ch) ? (char)ch : ' ';
    }
    while (o > 0 && out[o - 1] == ' ') {
        o--;
    }
    out[o] = '\0';
}

/* the checks after the bytes are in memory */
static int parse(c3d_file *f, char *err, size_t err_size)
{
    long pstart = 0;
    long pend = 0;
    if (open_sections(f, &pstart, &pend, err, err_size) != 0 ||
        read_params(f, pstart + 4, f->param_limit, err, err_size) != 0 || c3d_layout(f, err, err_size) != 0) {
        c3d_close(f);
        return -1;
    }
    return 0;
}

int c3d_open(const char *path, c3d_file *f, char *err, size_t err_size)
{
    memset(f, 0, sizeof *f);
    snprintf(f->path, sizeof f->path, "%s", path);
    if (read_file(f, err, err_size) != 0) {
        c3d_close(f);
        return -1;
    }
    return parse(f, err, err_size);
}

int c3d_open_buffer(const unsigned char *data, long len, const char *name, c3d_file *f, char *err, size_t err_size)
{
    memset(f, 0, sizeof *f);
    snprintf(f->path, sizeof f->path, "%s", name);
    if (len < 0 || len > C3D_MAX_BYTES) {
        snprintf(err, err_size, "%s: %ld bytes: not a size this reader takes", name, len);
        return -1;
    }
    f->buf = malloc(len > 0 ? (size_t)len : 1u);
    if (f->buf == NULL) {
        snprintf(err, err_size, "%s: out of memory", name);
        return -1;
    }
    if (len > 0) {
        memcpy(f->buf, data, (size_t)len);
    }
    f->len = len;
    return parse(f, err, err_size);
}

void c3d_close(c3d_file *f)
{
    free(f->buf);
    free(f->params);
    f->buf = NULL;
    f->params = NULL;
}
