/*
 * landing_export.c — see landing_export.h.
 */
#include "landing_export.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "storage.h"

static const char *const kin_labels[IO_KIN_COLS] = {
    "time", "com_tx", "com_ty", "trunk_tilt", "shoulder_angle", "hip_angle", "knee_angle", "ankle_angle", "mp_angle",
};
static const char *const grf_labels[IO_GRF_COLS] = {
    "time", "ground_force_vx", "ground_force_vy", "ground_force_vz", "ground_force_px", "ground_force_py",
    "ground_force_pz", "ground_torque_x", "ground_torque_y", "ground_torque_z",
};

void io_landing_init(io_landing *l)
{
    memset(l, 0, sizeof *l);
}

static double *row(io_landing *l, int kin)
{
    if (l->failed) {
        return NULL;
    }
    if (l->n >= l->cap) {
        long cap = l->cap ? 2 * l->cap : 1024;
        double *k = realloc(l->kin, (size_t)cap * IO_KIN_COLS * sizeof(double));
        double *g;
        if (k == NULL) {
            l->failed = 1;
            return NULL;
        }
        l->kin = k;
        g = realloc(l->grf, (size_t)cap * IO_GRF_COLS * sizeof(double));
        if (g == NULL) {
            l->failed = 1;
            return NULL;
        }
        l->grf = g;
        l->cap = cap;
    }
    memset(l->kin + l->n * IO_KIN_COLS, 0, IO_KIN_COLS * sizeof(double));
    memset(l->grf + l->n * IO_GRF_COLS, 0, IO_GRF_COLS * sizeof(double));
    (void)kin;
    return l->grf + (l->n++) * IO_GRF_COLS;
}

void io_landing_add(io_landing *l, const gm_sample *s)
{
    double *g;
    double *k;
    if (l->n > 0 && !(s->time_s > l->kin[(l->n - 1) * IO_KIN_COLS])) {
        return; /* a repeated time (the first step's output at t = 0 twice): one row a time */
    }
    g = row(l, 1);
    if (g == NULL) {
        return;
    }
    k = l->kin + (l->n - 1) * IO_KIN_COLS;
    k[0] = s->time_s;
    k[1] = s->com_m[0];
    k[2] = s->com_m[1];
    k[3] = s->trunk_deg;
    k[4] = s->joint_deg[3];
    k[5] = s->joint_deg[2];
    k[6] = s->joint_deg[1];
    k[7] = s->joint_deg[0];
    k[8] = s->mp_deg;
    g[0] = s->time_s;
    g[1] = (l->horiz_sign < 0.0 ? -1.0 : 1.0) * s->grf_horiz_n; /* + in the travel direction -> + facing */
    g[2] = s->grf_vert_n;
}

void io_landing_add_grf(io_landing *l, double t_s, double vert_n, double horiz_n)
{
    double *g;
    if (l->n > 0 && !(t_s > l->grf[(l->n - 1) * IO_GRF_COLS])) {
        return;
    }
    g = row(l, 0);
    if (g == NULL) {
        return;
    }
    l->kin[(l->n - 1) * IO_KIN_COLS] = t_s;
    g[0] = t_s;
    g[1] = horiz_n;
    g[2] = vert_n;
}

int io_landing_write(const io_landing *l, const char *prefix, const char *name, char *err, size_t err_size)
{
    char path[700];
    char title[256];
    io_table kin = { title, IO_KIN_COLS, kin_labels, l->n, l->kin, 1 };
    io_table grf = { title, IO_GRF_COLS, grf_labels, l->n, l->grf, 0 };
    int has_kin = 0;
    long k;
    if (l->failed) {
        snprintf(err, err_size, "%s: out of memory: nothing written", prefix);
        return -1;
    }
    for (k = 0; k < l->n && !has_kin; ++k) {
        has_kin = l->kin[k * IO_KIN_COLS + 5] != 0.0; /* a hip angle: a simulated landing */
    }
    if (has_kin) {
        snprintf(title, sizeof title, "%s kinematics", name);
        snprintf(path, sizeof path, "%s_kinematics.mot", prefix);
        if (io_write_mot(path, &kin, err, err_size) != 0) {
            return -1;
        }
        snprintf(path, sizeof path, "%s_kinematics.csv", prefix);
        if (io_write_csv(path, &kin, err, err_size) != 0) {
            return -1;
        }
    }
    snprintf(title, sizeof title, "%s ground reaction", name);
    snprintf(path, sizeof path, "%s_grf.mot", prefix);
    if (io_write_mot(path, &grf, err, err_size) != 0) {
        return -1;
    }
    snprintf(path, sizeof path, "%s_grf.csv", prefix);
    return io_write_csv(path, &grf, err, err_size);
}

void io_landing_free(io_landing *l)
{
    free(l->kin);
    free(l->grf);
    memset(l, 0, sizeof *l);
}
