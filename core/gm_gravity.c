/*
 * gm_gravity.c — the weights of the skeleton's bodies (from their first
 * moments).
 *
 * Each adds its generalised forces to work->force (skeleton) and books the
 * power of what it does that is not elastic or gravitational (gm_forces.h).
 */
#include "gm_forces.h"

void gm_force_gravity(const gm_model *m, gm_data *d)
{
    /* the weights -m_k g at the bodies' CoMs: generalised forces -M g on y
     * and -g s_k.x on phi_k, s_k = m_k C_k + m_sub_k D_k (work->first_moment:
     * in absolute angles, turning body k moves the bodies below it along) */
    num_status *st = &d->num;
    gm_work *w = &d->work;
    int32_t k;
    w->force[1] = r_sub(st, w->force[1], r_mul(st, m->skeleton_mass_kg, m->gravity_mps2));
    LM_UNROLL
    for (k = 0; k < GM_NB; ++k) {
        w->force[2 + k] = r_sub(st, w->force[2 + k], r_mul(st, m->gravity_mps2, w->first_moment[k].x));
    }
}
