/*
 * gm_forces.h — the force stages of one step (gm_step.c calls them in
 * order after gm_kinematics; each adds to work->force).
 */
#ifndef LM_GM_FORCES_H
#define LM_GM_FORCES_H

#include "gm_model.h"

#define gm_force_gravity LM_NS(gm_force_gravity)
#define gm_force_wobble LM_NS(gm_force_wobble)
#define gm_force_mp LM_NS(gm_force_mp)
#define gm_force_limits LM_NS(gm_force_limits)
#define gm_force_muscles LM_NS(gm_force_muscles)
#define gm_force_contact LM_NS(gm_force_contact)

void gm_force_gravity(const gm_model *m, gm_data *d);
/* wobbling masses: springs on bones; fills work->wob_acc/wob_alpha */
void gm_force_wobble(const gm_model *m, gm_data *d);
/* passive range-of-motion stops at the five joints */
void gm_force_limits(const gm_model *m, gm_data *d);
/* the MP joint's torsional spring-damper */
void gm_force_mp(const gm_model *m, gm_data *d);
/* activations, torque generators / CC+SEC, joint torques; fills out.activation */
void gm_force_muscles(const gm_model *m, gm_data *d);
/* foot–mat contact and the mat's layer chain; fills work->layer_acc */
void gm_force_contact(const gm_model *m, gm_data *d);

#endif
