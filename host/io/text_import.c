/*
 * text_import.c — see text_import.h.
 */
#include "text_import.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "axes.h"
#include "text_table.h"

#define MAX_PLATES 16

/* one plate's columns: forces, centre of pressure, torque (-1 absent) */
typedef struct plate_cols {
    char prefix[TT_NAME];
    int v[3];
    int p[3];
    int tq[3];
    int fz;                /* plain columns: the vertical force */
} plate_cols;

static double cell(const text_table *t, long k, int c)
{
    return t->v[k * t->n_cols + c];
}

/* the rate: from the time column (uniform within 0.1 %) and/or --rate */
static int find_rate(const text_table *t, int tcol, const io_import_opts *o, io_recording *r, char *err,
                     size_t err_size)
{
    long k;
    double dt;
    if (tcol < 0) {
        if (!(o->rate_hz > 0.0)) {
            snprintf(err, err_size, "%s: no time column: give the sample rate with --rate HZ", r->source);
            return -1;
        }
        r->rate_hz = o->rate_hz;
        r->t0_s = 0.0;
        return 0;
    }
    dt = cell(t, 1, tcol) - cell(t, 0, tcol); /* the first step; every other must be the same */
    if (!(dt > 0.0)) {
        snprintf(err, err_size, "%s:%ld: the time column does not increase", r->source, t->line[1]);
        return -1;
    }
    for (k = 1; k < t->n_rows; ++k) {
        double d = cell(t, k, tcol) - cell(t, k - 1, tcol);
        if (fabs(d - dt) > 1e-3 * dt) {
            snprintf(err, err_size, "%s:%ld: time step %.9g s, the first was %.9g s: not a uniform series (a gap, "
                     "or a repeated or missing row)", r->source, t->line[k], d, dt);
            return -1;
        }
    }
    dt = (cell(t, t->n_rows - 1, tcol) - cell(t, 0, tcol)) / (double)(t->n_rows - 1);
    r->rate_hz = 1.0 / dt;
    if (o->rate_hz > 0.0 && fabs(o->rate_hz - r->rate_hz) > 1e-3 * o->rate_hz) {
        snprintf(err, err_size, "%s: --rate %.6g Hz, but its time column says %.6g Hz", r->source, o->rate_hz,
                 r->rate_hz);
        return -1;
    }
    r->t0_s = cell(t, 0, tcol);
    return 0;
}

static int col_of(const text_table *t, const char *prefix, const char *what)
{
    char name[2 * TT_NAME];
    snprintf(name, sizeof name, "%s%s", prefix, what);
    return text_table_col(t, name);
}

/* OpenSim plates: every [prefix]ground_force_vx with its vy, vz (p and torque optional) */
static int opensim_plates(const text_table *t, plate_cols *pl)
{
    static const char *const vn[3] = { "ground_force_vx", "ground_force_vy", "ground_force_vz" };
    static const char *const pn[3] = { "ground_force_px", "ground_force_py", "ground_force_pz" };
    static const char *const tn[3] = { "ground_torque_x", "ground_torque_y", "ground_torque_z" };
    const size_t sl = strlen(vn[0]);
    int n = 0;
    int c;
    int i;
    for (c = 0; c < t->n_cols && n < MAX_PLATES; ++c) {
        size_t len = strlen(t->names[c]);
        plate_cols *p = &pl[n];
        if (len < sl || strcasecmp(t->names[c] + len - sl, vn[0]) != 0) {
            continue;
        }
        snprintf(p->prefix, sizeof p->prefix, "%.*s", (int)(len - sl), t->names[c]);
        for (i = 0; i < 3; ++i) {
            p->v[i] = col_of(t, p->prefix, vn[i]);
            p->p[i] = col_of(t, p->prefix, pn[i]);
            p->tq[i] = col_of(t, p->prefix, tn[i]);
        }
        if (p->v[1] >= 0 && p->v[2] >= 0) {
            n++;
        }
    }
    return n;
}

/* one OpenSim plate's sample k: force, and its moment about the file's origin (p x F + T) */
static void opensim_sample(const text_table *t, const plate_cols *p, long k, double f[3], double m[3], int *have_m)
{
    double pos[3] = { 0.0, 0.0, 0.0 };
    double tq[3] = { 0.0, 0.0, 0.0 };
    int i;
    *have_m = p->p[0] >= 0 && p->p[1] >= 0 && p->p[2] >= 0;
    for (i = 0; i < 3; ++i) {
        f[i] = cell(t, k, p->v[i]);
        if (*have_m) {
            pos[i] = cell(t, k, p->p[i]);
        }
        if (p->tq[i] >= 0) {
            tq[i] = cell(t, k, p->tq[i]);
        }
    }
    m[0] = pos[1] * f[2] - pos[2] * f[1] + tq[0];
    m[1] = pos[2] * f[0] - pos[0] * f[2] + tq[1];
    m[2] = pos[0] * f[1] - pos[1] * f[0] + tq[2];
}

static int build_opensim(const text_table *t, const plate_cols *pl, int n_pl, const io_import_opts *o,
                         io_recording *r)
{
    io_axes ax = { o->forward != 0 ? o->forward : 1, 2 }; /* OpenSim ground: y up; x forward by default */
    long k;
    int i;
    int have_m = 1;
    for (k = 0; k < t->n_rows; ++k) {
        double fs[3] = { 0.0, 0.0, 0.0 };
        double ms[3] = { 0.0, 0.0, 0.0 };
        double fb[3];
        double mb[3];
        for (i = 0; i < n_pl; ++i) {
            double f[3];
            double m[3];
            int hm;
            int c;
            if (o->plate != 0 && o->plate != i + 1) {
                continue;
            }
            opensim_sample(t, &pl[i], k, f, m, &hm);
            have_m = have_m && hm;
            for (c = 0; c < 3; ++c) {
                fs[c] += f[c];
                ms[c] += m[c];
            }
        }
        io_axes_apply(&ax, fs, fb);
        io_axes_apply(&ax, ms, mb);
        for (i = 0; i < 3; ++i) {
            r->ch[IO_FX + i][k] = fb[i];
            r->ch[IO_MX + i][k] = have_m ? mb[i] : 0.0;
        }
    }
    for (i = 0; i < 3; ++i) {
        r->have[IO_FX + i] = 1;
        r->have[IO_MX + i] = have_m;
    }
    snprintf(r->format, sizeof r->format, "OpenSim external loads (%s)", t->opensim ? ".mot/.sto header" : "no header");
    io_note(r->axes, "the file's %s forward and +y up (OpenSim's ground) made the bus's y and z; x = forward x up",
            io_axis_name(ax.forward));
    io_note(r->units, "forces N, centre of pressure m, torque N m (OpenSim's)");
    io_note(r->moment_ref, have_m ? "the file's ground origin: moment = centre of pressure x force + torque, in "
                                    "the bus frame"
                                  : "none (the file has no centre of pressure): moments sent as 0");
    return io_axes_check(&ax);
}

static void build_plain(const text_table *t, const plate_cols *pl, int n_pl, const io_import_opts *o, io_recording *r)
{
    long k;
    int i;
    for (k = 0; k < t->n_rows; ++k) {
        double fz = 0.0;
        for (i = 0; i < n_pl; ++i) {
            if (o->plate == 0 || o->plate == i + 1) {
                fz += cell(t, k, pl[i].fz);
            }
        }
        r->ch[IO_FZ][k] = fz;
    }
    r->have[IO_FZ] = 1;
    snprintf(r->format, sizeof r->format, "text columns of vertical force (%s-separated%s)",
             t->delim == '\t' ? "tab" : t->delim == ',' ? "comma" : "blank", t->have_names ? ", header line" : "");
    io_note(r->axes, "vertical force only (the file's columns), as the bus's z");
    io_note(r->units, "N (plain columns are taken as newtons)");
    io_note(r->moment_ref, "none: the file has no moments (sent as 0)");
}

/* which plates there are: OpenSim groups, or every column but time */
static int find_plates(const text_table *t, int tcol, plate_cols *pl, int *opensim)
{
    int n = t->have_names ? opensim_plates(t, pl) : 0;
    int c;
    *opensim = n > 0;
    if (n > 0) {
        return n;
    }
    for (c = 0; c < t->n_cols && n < MAX_PLATES; ++c) {
        if (c != tcol) {
            memset(&pl[n], 0, sizeof pl[n]);
            snprintf(pl[n].prefix, sizeof pl[n].prefix, "%s", t->have_names ? t->names[c] : "");
            pl[n++].fz = c;
        }
    }
    return n;
}

static void describe_plates(const plate_cols *pl, int n_pl, const io_import_opts *o, io_recording *r)
{
    int i;
    if (o->plate != 0) {
        io_note(r->plates, "plate %d of %d ('%s'), chosen with --plate", o->plate, n_pl, pl[o->plate - 1].prefix);
        return;
    }
    io_note(r->plates, "%d plate(s)%s:", n_pl, n_pl > 1 ? ", summed" : "");
    for (i = 0; i < n_pl; ++i) {
        io_note(r->plates, " '%s'", pl[i].prefix);
    }
}

int io_text_import(const char *path, const io_import_opts *o, io_recording *r, char *err, size_t err_size)
{
    static text_table t; /* large (column names); one import at a time */
    plate_cols pl[MAX_PLATES];
    int tcol;
    int n_pl;
    int opensim;
    int rc = -1;
    if (text_table_read(path, &t, err, err_size) != 0) {
        text_table_free(&t);
        return -1;
    }
    tcol = text_table_col(&t, "time");
    tcol = tcol >= 0 ? tcol : text_table_col(&t, "time_s");
    tcol = tcol >= 0 ? tcol : text_table_col(&t, "t");
    n_pl = find_plates(&t, tcol, pl, &opensim);
    if (n_pl == 0) {
        snprintf(err, err_size, "%s: no force column (only a time column?)", path);
    } else if (o->plate > n_pl) {
        snprintf(err, err_size, "%s: --plate %d, but the file has %d plate(s)", path, o->plate, n_pl);
    } else if (find_rate(&t, tcol, o, r, err, err_size) == 0 && io_recording_alloc(r, t.n_rows) == 0) {
        rc = 0;
        if (opensim) {
            if (build_opensim(&t, pl, n_pl, o, r) != 0) {
                snprintf(err, err_size, "%s: --forward must be x or z (y is OpenSim's vertical)", path);
                rc = -1;
            }
        } else {
            build_plain(&t, pl, n_pl, o, r);
        }
        describe_plates(pl, n_pl, o, r);
    } else if (err[0] == '\0') {
        snprintf(err, err_size, "%s: out of memory", path);
    }
    text_table_free(&t);
    return rc;
}
