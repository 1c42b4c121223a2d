/*
 * drop.h — an impactor dropped onto the mat: the drop tests of Chapter 3
 * (vertical and oblique) and the F.I.G. test of §2.1.2.
 *
 * The impactor is a point mass that rides on the top spring of the
 * vertical chain; horizontally it drives the horizontal element while it
 * is in vertical contact. As in the thesis (§3.9, "the model treats the two
 * components of force separately") the horizontal direction may use its
 * own effective mass (the fitted 12 kg of §3.8.1).
 *
 * Integration: semi-implicit (symplectic) Euler at the model's fixed dt:
 * forces from the state at t, then velocities, then positions with the new
 * velocities.
 */
#ifndef LM_DROP_H
#define LM_DROP_H

#include <stdint.h>
#include "mat.h"

typedef struct drop_model {
    mat_vert vert;
    mat_horiz horiz;               /* law MAT_HLAW_NONE: vertical only */
    real_t impactor_mass_kg;       /* vertical (and horizontal unless set below) */
    real_t horiz_mass_kg;          /* effective mass for the horizontal direction */
    real_t effective_mat_mass_kg;  /* mat mass moving with the impactor (optional, 0 = none) */
    real_t reported_offset_n;      /* subtracted from the plate force (thesis model 2: 769 N) */
    int32_t zero_plate;            /* 1: plate zeroed with the mat resting on it (reads 0 at rest) */
    real_t gravity_mps2;           /* 0 = the thesis's gravity-free tables */
    real_t dt_s;
} drop_model;

typedef struct drop_data {
    num_status num;            /* sticky numeric flags */
    int32_t step;
    real_t time_s;             /* since first contact */
    mat_vert_state mat;
    real_t imp_disp_m;         /* impactor, downward from the undeformed surface */
    real_t imp_vel_mps;        /* downward */
    real_t imp_x_m;            /* horizontal travel since contact (= horizontal deformation) */
    real_t imp_vx_mps;
    real_t rest_plate_force_n; /* plate force of the mat at rest (zeroed plate) */
    /* outputs of the last step */
    real_t spring_force_n[MAT_MAX_SPRINGS];
    real_t plate_vert_n;       /* force on the plate under the mat, zeroed, minus offset */
    real_t plate_horiz_n;      /* horizontal force on the plate (the horizontal element) */
    real_t top_force_n;        /* force between impactor and the mat's top */
    int32_t in_contact;        /* top spring compressed */
} drop_data;

#define drop_init LM_NS(drop_init)
#define drop_step LM_NS(drop_step)

/* Impactor at the undeformed surface with the given downward and
 * horizontal velocity; the mat at rest under its own weight. */
void drop_init(const drop_model *m, drop_data *d, real_t v_down_mps, real_t v_horiz_mps);
/* Advance one dt. The step starts from the forces drop_init or the
 * previous step left in d (its outputs are always those of its state), so
 * a caller must not change d's state between steps: to start again from
 * another state, call drop_init. */
void drop_step(const drop_model *m, drop_data *d);

#endif
