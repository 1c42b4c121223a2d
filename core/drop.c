/*
 * drop.c — impactor drop test on the mat. See drop.h.
 */
#include "drop.h"

static void drop_forces(const drop_model *m, drop_data *d)
{
    num_status *st = &d->num;
    int32_t top = m->vert.n_springs - 1;
    mat_vert_spring_forces(st, &m->vert, &d->mat, d->imp_disp_m, d->imp_vel_mps, d->spring_force_n);
    d->top_force_n = d->spring_force_n[top];
    d->in_contact = (r_sub(st, d->imp_disp_m, mat_vert_surface_disp(&m->vert, &d->mat)) > R_ZERO) ? 1 : 0;
    d->plate_vert_n = r_sub(st, d->spring_force_n[0], m->reported_offset_n);
    if (m->zero_plate) {
        d->plate_vert_n = r_sub(st, d->plate_vert_n, d->rest_plate_force_n);
    }
    if ((m->horiz.law != MAT_HLAW_NONE) && d->in_contact) {
        d->plate_horiz_n = mat_horiz_force(st, &m->horiz, d->imp_x_m, d->imp_vx_mps);
    } else {
        d->plate_horiz_n = R_ZERO;
    }
}

void drop_init(const drop_model *m, drop_data *d, real_t v_down_mps, real_t v_horiz_mps)
{
    fx_status_reset(&d->num);
    d->step = 0;
    d->time_s = R_ZERO;
    mat_vert_rest_state(&d->num, &m->vert, m->gravity_mps2, &d->mat);
    /* the impactor touches the (sagged) surface: its spring is unloaded */
    d->imp_disp_m = mat_vert_surface_disp(&m->vert, &d->mat);
    d->imp_vel_mps = v_down_mps;
    d->imp_x_m = R_ZERO;
    d->imp_vx_mps = v_horiz_mps;
    d->rest_plate_force_n = R_ZERO;
    {
        real_t f[MAT_MAX_SPRINGS];
        mat_vert_spring_forces(&d->num, &m->vert, &d->mat, d->imp_disp_m, R_ZERO, f);
        d->rest_plate_force_n = f[0];
    }
    drop_forces(m, d);
}

void drop_step(const drop_model *m, drop_data *d)
{
    num_status *st = &d->num;
    real_t layer_acc[MAT_MAX_MASSES];
    real_t moving_mass;
    real_t imp_acc;
    int32_t i;
    /* d's forces are its state's: drop_init and the end of every step leave
     * them so (nothing else writes a drop_data), so they are not recomputed
     * here (issue 14: the same bits, half the force evaluations) */
    mat_vert_layer_accel(st, &m->vert, d->spring_force_n, m->gravity_mps2, layer_acc);
    /* impactor (plus any effective mat mass riding with it) */
    moving_mass = r_add(st, m->impactor_mass_kg, m->effective_mat_mass_kg);
    imp_acc = r_add(st, r_div(st, r_neg(st, d->top_force_n), moving_mass), m->gravity_mps2);
    /* semi-implicit Euler: velocities first, then positions */
    for (i = 0; i < m->vert.n_springs - 1; ++i) {
        d->mat.vel_mps[i] = r_add(st, d->mat.vel_mps[i], r_mul(st, layer_acc[i], m->dt_s));
        d->mat.disp_m[i] = r_add(st, d->mat.disp_m[i], r_mul(st, d->mat.vel_mps[i], m->dt_s));
    }
    d->imp_vel_mps = r_add(st, d->imp_vel_mps, r_mul(st, imp_acc, m->dt_s));
    d->imp_disp_m = r_add(st, d->imp_disp_m, r_mul(st, d->imp_vel_mps, m->dt_s));
    {
        real_t hacc = r_div(st, d->plate_horiz_n, m->horiz_mass_kg);
        d->imp_vx_mps = r_add(st, d->imp_vx_mps, r_mul(st, hacc, m->dt_s));
        d->imp_x_m = r_add(st, d->imp_x_m, r_mul(st, d->imp_vx_mps, m->dt_s));
    }
    d->step++;
    d->time_s = r_add(st, d->time_s, m->dt_s);
    drop_forces(m, d);
}
