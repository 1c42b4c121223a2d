/*
 * gm.h — the gymnast–mat model's public API.
 *
 *   gm_model_derive(&model)   once, after the harness filled a gm_model
 *   gm_init(&model, &data)    touchdown state (model.q0/qd0) -> data
 *   gm_step(&model, &data)    one fixed step dt: the state advanced to
 *                             t + dt (classical Runge–Kutta 4, see
 *                             core/README.md); data.out: the state at t and
 *                             the forces that acted over [t, t + dt] (their
 *                             Runge–Kutta means, gm_model.h)
 *
 * The model is const after gm_model_derive; all mutable state is in the
 * data. No allocation, no I/O; every loop has a fixed bound.
 */
#ifndef LM_GM_H
#define LM_GM_H

#include "gm_model.h"

#define gm_model_derive LM_NS(gm_model_derive)
#define gm_init LM_NS(gm_init)
#define gm_step LM_NS(gm_step)
#define gm_step_checked LM_NS(gm_step_checked)
#define gm_rk4_stage LM_NS(gm_rk4_stage)
#define gm_rk4_box LM_NS(gm_rk4_box)
#define gm_outputs_state LM_NS(gm_outputs_state)
#define gm_outputs_state_checked LM_NS(gm_outputs_state_checked)
#define gm_momenta_box_derive LM_NS(gm_momenta_box_derive)
#define gm_outputs_stage LM_NS(gm_outputs_stage)
#define gm_outputs_stage_checked LM_NS(gm_outputs_stage_checked)
#define gm_outputs_box_derive LM_NS(gm_outputs_box_derive)
#define gm_outputs_finish LM_NS(gm_outputs_finish)

void gm_model_derive(gm_model *m);
void gm_init(const gm_model *m, gm_data *d);
void gm_step(const gm_model *m, gm_data *d);
/* the same with the Runge-Kutta update's every operation checked (the
 * guarded form's reference, tests/test_guarded.c; gm_step.c) */
void gm_step_checked(const gm_model *m, gm_data *d);
/* gm_step's Runge-Kutta update of one stage (s = 0..3, h = dt/2, dt/2, dt,
 * -; s = 4 the step's end, h = dt/6) over the first n of GM_NX state
 * elements, guarded while *fast (start it at gm_rk4_box(x0, n), or 0 for the
 * all-checked form; an h outside (0, 1] runs it checked); exposed for
 * tests/test_guarded.c */
#define GM_NX (2 * GM_NQ + 6 * GM_NW + 2 * GM_NC * MAT_MAX_MASSES + GM_NM)
void gm_rk4_stage(num_status *st, int32_t *fast, int32_t s, int32_t n, real_t h, const real_t x0[GM_NX],
                  const real_t k[GM_NX], real_t acc[GM_NX], real_t xs[GM_NX]);
int32_t gm_rk4_box(const real_t x[GM_NX], int32_t n);
/* called by gm_step (gm_outputs.c): the state outputs at stage 0, then at
 * every stage, after its accelerations, the stage's forces with its
 * Runge–Kutta weight (1, 2, 2, 1), then the means */
void gm_outputs_state(const gm_model *m, gm_data *d);
void gm_outputs_stage(const gm_model *m, gm_data *d, int32_t weight);
/* the same with its guarded body's every operation checked (the guarded
 * form's reference, tests/test_guarded.c); model set-up: 1 if that body's
 * range proof holds (gm_outputs.c), for m->drv.outputs_fast */
void gm_outputs_stage_checked(const gm_model *m, gm_data *d, int32_t weight);
/* gm_outputs_state with its guarded body (the momenta and energies)
 * checked, and that body's range proof (m->drv.momenta_fast) */
void gm_outputs_state_checked(const gm_model *m, gm_data *d);
int32_t gm_momenta_box_derive(const gm_model *m);
int32_t gm_outputs_box_derive(const gm_model *m);
void gm_outputs_finish(const gm_model *m, gm_data *d);

#endif
