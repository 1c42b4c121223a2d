/*
 * landing_export.h — a simulated landing (host/model gm_sample, step by
 * step) written for OpenSim and spreadsheets (storage.h; docs/OPENSIM.md):
 *
 *   PREFIX_kinematics.mot / .csv  time, com_tx, com_ty (m), trunk_tilt,
 *       shoulder_angle, hip_angle, knee_angle, ankle_angle, mp_angle (deg,
 *       the thesis's conventions: included joint angles, 180 = straight;
 *       trunk to the vertical, + forward); inDegrees=yes
 *   PREFIX_grf.mot / .csv  the ground reaction on the gymnast as OpenSim
 *       external loads: ground_force_vx (the facing direction), _vy (up),
 *       _vz (0: the model is planar), ground_force_px/py/pz and
 *       ground_torque_x/y/z (0: the model does not output a centre of
 *       pressure, see docs/OPENSIM.md); N
 *
 * OpenSim's ground frame: x forward (the gymnast's facing direction, the
 * plate's y of docs/RIG-BUS.md), y up, z to the right.
 */
#ifndef LM_IO_LANDING_EXPORT_H
#define LM_IO_LANDING_EXPORT_H

#include <stddef.h>

#include "host/model/gm_spec.h"

#define IO_KIN_COLS 9
#define IO_GRF_COLS 10

typedef struct io_landing {
    long n, cap;
    double *kin;   /* n x IO_KIN_COLS */
    double *grf;   /* n x IO_GRF_COLS */
    int failed;    /* out of memory: nothing is written */
    double horiz_sign; /* io_landing_add: +1 the model's travel direction is the facing one, -1 not (0 = +1) */
} io_landing;

void io_landing_init(io_landing *l);
void io_landing_add(io_landing *l, const gm_sample *s);
/* one row of external loads (time, vertical and horizontal force) — for recorded trials */
void io_landing_add_grf(io_landing *l, double t_s, double vert_n, double horiz_n);
/* Write PREFIX_kinematics.{mot,csv} (if it has kinematics) and PREFIX_grf.{mot,csv}. */
int io_landing_write(const io_landing *l, const char *prefix, const char *name, char *err, size_t err_size);
void io_landing_free(io_landing *l);

#endif
