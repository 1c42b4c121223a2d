/*
 * c3d_plate.c — C3D force plates into a recording (c3d.h, import.h).
 *
 * Per plate and analog sample, in the plate's own frame:
 *   TYPE 2  channels Fx Fy Fz Mx My Mz (ANALOG:SCALE/OFFSET/GEN_SCALE
 *           applied), moments about the transducer origin;
 *   TYPE 4  the same channels through the full 6 x 6 FORCE_PLATFORM:
 *           CAL_MATRIX: out_i = sum_j CAL(i, j) ch_j, CAL(i, j) the
 *           element i + 6 j of the stored array (first index fastest) —
 *           the order the c3d.org sample10 spreadsheet computes with;
 *   TYPE 3  Kistler's eight channels fx12 fx34 fy14 fy23 fz1..fz4 with
 *           ORIGIN = (a, b, az0): Fx = fx12 + fx34, Fy = fy14 + fy23,
 *           Fz = sum fz, Mx = b (fz1 + fz2 - fz3 - fz4),
 *           My = a (-fz1 + fz2 + fz3 - fz4),
 *           Mz = b (-fx12 + fx34) + a (fy14 - fy23), about the sensor plane.
 * The moment is moved to the centre of the working surface, r being the
 * vector from the moment's origin to it (TYPE 2/4: ORIGIN; TYPE 3:
 * (0, 0, az0)): M_c = M_o - r x F. The plates' z points down (AMTI,
 * Kistler), so r_z is negative; a file with r_z > 0 stored the vector the
 * other way (the Vicon form the c3d.org errata warns of) and it is negated
 * (the sidecar says so). FORCE_PLATFORM:ZERO frames (if not 0, 0) are a
 * baseline subtracted from the plate's channels. Then the plate frame is
 * turned into the lab's by its CORNERS (corner 1 in the +x +y quadrant, 2
 * in -x +y, 4 in +x -y: x = c1 - c2, y = c1 - c4, z = x × y), the plates
 * chosen are summed with their moments about the mean of their surface
 * centres, and the lab frame becomes the bus's (axes.h: --forward, up =
 * POINT:Y_SCREEN or +z).
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "axes.h"
#include "c3d.h"
#include "c3d_internal.h"

#define MAX_PLATES 16

typedef struct plate {
    int index;            /* 0-based plate number in the file */
    int type;
    int n_ch;
    int ch[8];            /* 0-based analog channels */
    double r_m[3];        /* moment origin -> surface centre, plate frame, m */
    double a_m, b_m;      /* TYPE 3 sensor offsets */
    double rot[3][3];     /* plate -> lab (columns: the plate's axes in the lab) */
    double centre_m[3];   /* surface centre in the lab, m */
    double cal[36];       /* TYPE 4 */
    double moment_scale;  /* the moment channels' unit to N m */
    double *v[8];         /* channel values over the trial */
} plate;

static double length_scale(const c3d_file *f)
{
    char u[16];
    c3d_param_str(f, c3d_param_find(f, "POINT", "UNITS"), 0, u, sizeof u);
    if (u[0] == 'm' && u[1] == 'm') {
        return 1e-3;
    }
    if (u[0] == 'c' && u[1] == 'm') {
        return 1e-2;
    }
    if (u[0] == 'm') {
        return 1.0; /* "m", "meters", "mete" */
    }
    return 1e-3; /* none stated: C3D's usual mm */
}

/* N·mm or N·m from the unit label of the plate's Mx channel */
static double moment_scale(const c3d_file *f, int ch, double len_scale)
{
    const c3d_param *pu = c3d_param_find(f, "ANALOG", "UNITS");
    char u[32];
    c3d_param_str(f, pu, ch, u, sizeof u);
    for (char *p = u; *p; ++p) {
        *p = (char)tolower((unsigned char)*p);
    }
    if (strstr(u, "mm") != NULL) {
        return 1e-3;
    }
    if (strchr(u, 'm') != NULL) {
        return 1.0;
    }
    return len_scale; /* no unit: the file's length unit */
}

static void plate_rotation(const c3d_file *f, plate *p, double ls, char *notes)
{
    const c3d_param *pc = c3d_param_find(f, "FORCE_PLATFORM", "CORNERS");
    double c[4][3];
    double x[3];
    double y[3];
    double z[3];
    double nx;
    double nz;
    int i;
    int d;
    memset(p->rot, 0, sizeof p->rot);
    p->rot[0][0] = p->rot[1][1] = p->rot[2][2] = 1.0;
    memset(p->centre_m, 0, sizeof p->centre_m);
    if (pc == NULL || pc->type != 4 || pc->count < 12L * (p->index + 1)) {
        io_note(notes, "%splate %d: no CORNERS, its axes taken as the lab's", notes[0] ? "; " : "", p->index + 1);
        return;
    }
    for (i = 0; i < 4; ++i) {
        for (d = 0; d < 3; ++d) {
            c[i][d] = c3d_param_num(f, pc, 12L * p->index + 3L * i + d) * ls;
            p->centre_m[d] += c[i][d] / 4.0;
        }
    }
    for (d = 0; d < 3; ++d) {
        x[d] = c[0][d] - c[1][d];
        y[d] = c[0][d] - c[3][d];
    }
    z[0] = x[1] * y[2] - x[2] * y[1];
    z[1] = x[2] * y[0] - x[0] * y[2];
    z[2] = x[0] * y[1] - x[1] * y[0];
    nx = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    nz = sqrt(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
    if (!(nx > 0.0) || !(nz > 0.0) || !isfinite(nx) || !isfinite(nz)) {
        io_note(notes, "%splate %d: degenerate CORNERS, its axes taken as the lab's", notes[0] ? "; " : "",
                p->index + 1);
        return;
    }
    for (d = 0; d < 3; ++d) {
        x[d] /= nx;
        z[d] /= nz;
    }
    y[0] = z[1] * x[2] - z[2] * x[1]; /* y = z × x: orthonormal even if the corners are not square */
    y[1] = z[2] * x[0] - z[0] * x[2];
    y[2] = z[0] * x[1] - z[1] * x[0];
    for (d = 0; d < 3; ++d) {
        p->rot[d][0] = x[d];
        p->rot[d][1] = y[d];
        p->rot[d][2] = z[d];
    }
}

/* ORIGIN (TYPE 2/4: the vector to the surface centre; TYPE 3: a, b, az0) */
static void plate_origin(const c3d_file *f, plate *p, double ls, char *notes)
{
    const c3d_param *po = c3d_param_find(f, "FORCE_PLATFORM", "ORIGIN");
    double o[3] = { 0.0, 0.0, 0.0 };
    int d;
    if (po != NULL && po->type == 4 && po->count >= 3L * (p->index + 1)) {
        for (d = 0; d < 3; ++d) {
            o[d] = c3d_param_num(f, po, 3L * p->index + d) * ls;
        }
    } else {
        io_note(notes, "%splate %d: no ORIGIN (taken as 0)", notes[0] ? "; " : "", p->index + 1);
    }
    if (p->type == 3) {
        p->a_m = o[0];
        p->b_m = o[1];
        o[0] = o[1] = 0.0;
        if (p->a_m == 0.0 && p->b_m == 0.0) {
            io_note(notes, "%splate %d: ORIGIN gives the sensors' offsets a = b = 0, so its moments are 0",
                    notes[0] ? "; " : "", p->index + 1);
        }
    }
    if (o[2] > 0.0) {
        for (d = 0; d < 3; ++d) {
            o[d] = -o[d];
        }
        io_note(notes, "%splate %d: ORIGIN z > 0 (the vector stored from the surface to the transducer, the "
                "c3d.org errata's Vicon form): negated", notes[0] ? "; " : "", p->index + 1);
    }
    memcpy(p->r_m, o, sizeof o);
}

static int plate_params(const c3d_file *f, plate *p, char *notes, char *err, size_t err_size)
{
    const c3d_param *pt = c3d_param_find(f, "FORCE_PLATFORM", "TYPE");
    const c3d_param *pc = c3d_param_find(f, "FORCE_PLATFORM", "CHANNEL");
    const c3d_param *pm = c3d_param_find(f, "FORCE_PLATFORM", "CAL_MATRIX");
    double ls = length_scale(f);
    int rows;
    int i;
    if (pt == NULL || pt->count <= p->index || pc == NULL || pc->n_dims < 1) {
        return c3d_fail(f, err, err_size, pt != NULL ? pt->record : 0, "FORCE_PLATFORM:TYPE/CHANNEL missing or "
                        "short for plate %d", p->index + 1);
    }
    p->type = (int)c3d_param_num(f, pt, p->index);
    if (p->type != 2 && p->type != 3 && p->type != 4) {
        return c3d_fail(f, err, err_size, pt->offset, "plate %d is of TYPE %d: this reader computes TYPE 2, 3 and 4",
                        p->index + 1, p->type);
    }
    p->n_ch = p->type == 3 ? 8 : 6;
    rows = pc->dims[0];
    if (rows < p->n_ch || pc->count < (long)rows * (p->index + 1)) {
        return c3d_fail(f, err, err_size, pc->record, "FORCE_PLATFORM:CHANNEL has %d rows for plate %d, TYPE %d "
                        "needs %d", rows, p->index + 1, p->type, p->n_ch);
    }
    for (i = 0; i < p->n_ch; ++i) {
        int c = (int)c3d_param_num(f, pc, (long)rows * p->index + i);
        if (c < 1 || c > f->n_analog) {
            return c3d_fail(f, err, err_size, pc->offset, "plate %d: FORCE_PLATFORM:CHANNEL %d names analog channel "
                            "%d, the file has %d", p->index + 1, i + 1, c, f->n_analog);
        }
        p->ch[i] = c - 1;
    }
    if (p->type == 4) {
        if (pm == NULL || pm->type != 4 || pm->count < 36L * (p->index + 1)) {
            return c3d_fail(f, err, err_size, pm != NULL ? pm->record : 0, "plate %d is TYPE 4 but "
                            "FORCE_PLATFORM:CAL_MATRIX has no 6 x 6 matrix for it", p->index + 1);
        }
        for (i = 0; i < 36; ++i) {
            p->cal[i] = c3d_param_num(f, pm, 36L * p->index + i);
        }
    }
    p->moment_scale = p->type == 3 ? ls : moment_scale(f, p->ch[3], ls);
    plate_origin(f, p, ls, notes);
    plate_rotation(f, p, ls, notes);
    return 0;
}

/* FORCE_PLATFORM:ZERO: the frames whose mean is the plates' baseline (0, 0 = none) */
static void plate_baseline(const c3d_file *f, plate *p, long n, char *notes)
{
    const c3d_param *pz = c3d_param_find(f, "FORCE_PLATFORM", "ZERO");
    long z0 = pz != NULL && pz->count >= 2 ? (long)c3d_param_num(f, pz, 0) : 0;
    long z1 = pz != NULL && pz->count >= 2 ? (long)c3d_param_num(f, pz, 1) : 0;
    long k0 = (z0 - 1) * f->analog_per_frame;
    long k1 = z1 * f->analog_per_frame;
    int i;
    if (z0 < 1 || z1 < z0 || k1 > n) {
        if (z0 != 0 || z1 != 0) {
            io_note(notes, "%sFORCE_PLATFORM:ZERO %ld..%ld outside the frames: no baseline", notes[0] ? "; " : "",
                    z0, z1);
        }
        return;
    }
    for (i = 0; i < p->n_ch; ++i) {
        double m = 0.0;
        long k;
        for (k = k0; k < k1; ++k) {
            m += p->v[i][k];
        }
        m /= (double)(k1 - k0);
        for (k = 0; k < n; ++k) {
            p->v[i][k] -= m;
        }
    }
    io_note(notes, "%splate %d: baseline = the mean of frames %ld..%ld (FORCE_PLATFORM:ZERO) subtracted",
            notes[0] ? "; " : "", p->index + 1, z0, z1);
}

/* the plate's force (N) and moment about its surface centre (N m), plate frame, sample k */
static void plate_wrench(const plate *p, long k, double f3[3], double m3[3])
{
    double w[6];
    double rxf[3];
    int i;
    int j;
    if (p->type == 3) {
        const double fx12 = p->v[0][k], fx34 = p->v[1][k], fy14 = p->v[2][k], fy23 = p->v[3][k];
        const double z1 = p->v[4][k], z2 = p->v[5][k], z3 = p->v[6][k], z4 = p->v[7][k];
        w[0] = fx12 + fx34;
        w[1] = fy14 + fy23;
        w[2] = z1 + z2 + z3 + z4;
        w[3] = p->b_m * (z1 + z2 - z3 - z4);
        w[4] = p->a_m * (-z1 + z2 + z3 - z4);
        w[5] = p->b_m * (-fx12 + fx34) + p->a_m * (fy14 - fy23);
    } else {
        for (i = 0; i < 6; ++i) {
            w[i] = 0.0;
            if (p->type == 2) {
                w[i] = p->v[i][k];
            } else {
                for (j = 0; j < 6; ++j) {
                    w[i] += p->cal[i + 6 * j] * p->v[j][k];
                }
            }
        }
        for (i = 3; i < 6; ++i) {
            w[i] *= p->moment_scale;
        }
    }
    rxf[0] = p->r_m[1] * w[2] - p->r_m[2] * w[1];
    rxf[1] = p->r_m[2] * w[0] - p->r_m[0] * w[2];
    rxf[2] = p->r_m[0] * w[1] - p->r_m[1] * w[0];
    for (i = 0; i < 3; ++i) {
        f3[i] = w[i];
        m3[i] = w[3 + i] - rxf[i];
    }
}

static void rotate(const plate *p, const double in[3], double out[3])
{
    int i;
    for (i = 0; i < 3; ++i) {
        out[i] = p->rot[i][0] * in[0] + p->rot[i][1] * in[1] + p->rot[i][2] * in[2];
    }
}

/* sum the plates at sample k in the lab frame, moments about q */
static void lab_wrench(plate *pl, int n_pl, const double q[3], long k, double fl[3], double ml[3])
{
    int i;
    int d;
    for (d = 0; d < 3; ++d) {
        fl[d] = ml[d] = 0.0;
    }
    for (i = 0; i < n_pl; ++i) {
        double f3[3];
        double m3[3];
        double fr[3];
        double mr[3];
        double c[3];
        plate_wrench(&pl[i], k, f3, m3);
        rotate(&pl[i], f3, fr);
        rotate(&pl[i], m3, mr);
        for (d = 0; d < 3; ++d) {
            c[d] = pl[i].centre_m[d] - q[d];
        }
        fl[0] += fr[0];
        fl[1] += fr[1];
        fl[2] += fr[2];
        ml[0] += mr[0] + c[1] * fr[2] - c[2] * fr[1];
        ml[1] += mr[1] + c[2] * fr[0] - c[0] * fr[2];
        ml[2] += mr[2] + c[0] * fr[1] - c[1] * fr[0];
    }
}

/* the lab's up axis: POINT:Y_SCREEN (+Z, -Y, ...) or +z */
static int lab_up(const c3d_file *f)
{
    char s[8];
    int code;
    c3d_param_str(f, c3d_param_find(f, "POINT", "Y_SCREEN"), 0, s, sizeof s);
    code = s[0] ? io_axis_parse(s) : 0;
    return code != 0 ? code : 3;
}

int io_c3d_import(const char *path, const io_import_opts *o, io_recording *r, char *err, size_t err_size)
{
    c3d_file f;
    int rc;
    if (c3d_open(path, &f, err, err_size) != 0) {
        return -1;
    }
    rc = c3d_read_plates(&f, o, r, err, err_size);
    c3d_close(&f);
    return rc;
}

static int load_channels(const c3d_file *f, plate *p, long n, char *err, size_t err_size)
{
    int i;
    for (i = 0; i < p->n_ch; ++i) {
        p->v[i] = malloc((size_t)n * sizeof(double));
        if (p->v[i] == NULL) {
            return c3d_fail(f, err, err_size, 0, "out of memory");
        }
        if (c3d_analog(f, p->ch[i], p->v[i], err, err_size) != 0) {
            return -1;
        }
    }
    return 0;
}

static void free_plates(plate *pl, int n)
{
    int i;
    int c;
    for (i = 0; i < n; ++i) {
        for (c = 0; c < 8; ++c) {
            free(pl[i].v[c]);
        }
    }
}

static void fill(const c3d_file *f, plate *pl, int n_pl, const io_import_opts *o, io_recording *r)
{
    io_axes ax = { o->forward != 0 ? o->forward : 1, lab_up(f) };
    double q[3] = { 0.0, 0.0, 0.0 };
    long k;
    int i;
    int d;
    for (i = 0; i < n_pl; ++i) {
        for (d = 0; d < 3; ++d) {
            q[d] += pl[i].centre_m[d] / (double)n_pl;
        }
    }
    for (k = 0; k < r->n; ++k) {
        double fl[3];
        double ml[3];
        double fb[3];
        double mb[3];
        lab_wrench(pl, n_pl, q, k, fl, ml);
        io_axes_apply(&ax, fl, fb);
        io_axes_apply(&ax, ml, mb);
        for (d = 0; d < 3; ++d) {
            r->ch[IO_FX + d][k] = fb[d];
            r->ch[IO_MX + d][k] = mb[d];
        }
    }
    for (d = 0; d < IO_NCH; ++d) {
        r->have[d] = 1;
    }
    io_note(r->axes, "plates turned to the lab by CORNERS; lab %s forward, %s up (%s) = bus y, z", io_axis_name(ax.forward), io_axis_name(ax.up),
            c3d_param_find(f, "POINT", "Y_SCREEN") != NULL ? "POINT:Y_SCREEN" : "default");
    io_note(r->moment_ref, "the mean of the chosen plates' surface centres, lab (%.4f, %.4f, %.4f) m", q[0], q[1],
            q[2]);
}

static const char *proc_name(int proc)
{
    return proc == C3D_INTEL ? "Intel" : proc == C3D_DEC ? "DEC" : "SGI/MIPS";
}

/* markers carried along: labels and xyz in m */
static int carry_points(const c3d_file *f, io_recording *r, char *err, size_t err_size)
{
    const c3d_param *pl = c3d_param_find(f, "POINT", "LABELS");
    io_points *p = &r->points;
    double ls = length_scale(f);
    size_t n;
    size_t k;
    int i;
    if (f->n_points <= 0 || f->n_frames <= 0) {
        return 0;
    }
    n = (size_t)f->n_frames * (size_t)f->n_points * 3u;
    p->labels = calloc((size_t)f->n_points, sizeof *p->labels);
    p->xyz_m = malloc(n * sizeof(float));
    if (p->labels == NULL || p->xyz_m == NULL) {
        return c3d_fail(f, err, err_size, 0, "out of memory (markers)");
    }
    for (i = 0; i < f->n_points; ++i) {
        char *s = p->labels[i];
        c3d_param_str(f, pl, i, s, sizeof p->labels[i]);
        for (char *c = s; *c; ++c) {
            if (!isalnum((unsigned char)*c) && *c != '_' && *c != '-' && *c != '.') {
                *c = '_'; /* a CSV column name: no commas, blanks or quotes */
            }
        }
        if (s[0] == '\0') {
            snprintf(s, sizeof p->labels[i], "point%d", i + 1);
        }
    }
    c3d_points(f, p->xyz_m, err, err_size);
    for (k = 0; k < n; ++k) {
        p->xyz_m[k] = (float)((double)p->xyz_m[k] * ls);
    }
    p->n_points = f->n_points;
    p->n_frames = f->n_frames;
    p->rate_hz = f->point_rate_hz;
    return 0;
}

static int choose_plates(const c3d_file *f, const io_import_opts *o, plate *pl, int *n_pl, char *err, size_t err_size)
{
    const c3d_param *pu = c3d_param_find(f, "FORCE_PLATFORM", "USED");
    int used = pu != NULL && pu->count >= 1 ? (int)c3d_param_num(f, pu, 0) : 0;
    int i;
    if (used <= 0) {
        return c3d_fail(f, err, err_size, pu != NULL ? pu->record : 0, "no force plate (FORCE_PLATFORM:USED is %d)",
                        used);
    }
    if (used > MAX_PLATES || o->plate > used) {
        return c3d_fail(f, err, err_size, pu->offset, o->plate > used ? "--plate %d, but the file has %d plate(s)"
                                                                      : "%d plates (at most %d here)",
                        o->plate > used ? o->plate : used, o->plate > used ? used : MAX_PLATES);
    }
    *n_pl = 0;
    for (i = 0; i < used; ++i) {
        if (o->plate == 0 || o->plate == i + 1) {
            memset(&pl[*n_pl], 0, sizeof pl[*n_pl]);
            pl[*n_pl].index = i;
            (*n_pl)++;
        }
    }
    return used;
}

int c3d_read_plates(const c3d_file *f, const io_import_opts *o, io_recording *r, char *err, size_t err_size)
{
    plate pl[MAX_PLATES];
    long n = f->n_frames * f->analog_per_frame;
    int n_pl = 0;
    int used;
    int i;
    int rc = -1;
    memset(pl, 0, sizeof pl);
    if (n < 2) {
        return c3d_fail(f, err, err_size, 4, "%ld analog samples: no plate data", n);
    }
    if (f->param_overrun) {
        io_note(r->notes, "%sthe parameter records run past the section's stated %ld bytes (up to the data "
                "section): read", r->notes[0] ? "; " : "", f->param_end);
    }
    used = choose_plates(f, o, pl, &n_pl, err, err_size);
    if (used < 0) {
        return -1;
    }
    for (i = 0; i < n_pl; ++i) {
        if (plate_params(f, &pl[i], r->notes, err, err_size) != 0 || load_channels(f, &pl[i], n, err, err_size) != 0) {
            free_plates(pl, n_pl);
            return -1;
        }
        plate_baseline(f, &pl[i], n, r->notes);
        io_note(r->plates, "%splate %d of %d, TYPE %d (analog channels", i ? "; " : "", pl[i].index + 1, used,
                pl[i].type);
        for (int c = 0; c < pl[i].n_ch; ++c) {
            io_note(r->plates, " %d", pl[i].ch[c] + 1);
        }
        io_note(r->plates, ")");
    }
    if (n_pl > 1) {
        io_note(r->plates, ": summed");
    }
    if (io_recording_alloc(r, n) == 0 && carry_points(f, r, err, err_size) == 0) {
        r->rate_hz = f->analog_rate_hz;
        r->t0_s = (double)(f->first_frame - 1) / f->point_rate_hz;
        snprintf(r->format, sizeof r->format, "C3D, %s, %s data, %d points at %.6g Hz, %d analog channels at %.6g Hz",
                 proc_name(f->proc), f->is_float ? "float" : "16-bit integer", f->n_points, f->point_rate_hz,
                 f->n_analog, f->analog_rate_hz);
        io_note(r->units, "ANALOG:SCALE x GEN_SCALE after ANALOG:OFFSET; forces N, moments %s, lengths %s (POINT:UNITS)",
                pl[0].moment_scale == 1.0 ? "N m" : "N mm", length_scale(f) == 1.0 ? "m" : "mm");
        fill(f, pl, n_pl, o, r);
        rc = 0;
    } else if (err[0] == '\0') {
        c3d_fail(f, err, err_size, 0, "out of memory");
    }
    free_plates(pl, n_pl);
    return rc;
}
