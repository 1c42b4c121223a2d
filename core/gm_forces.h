/*
 * gm_forces.h — the force stages of one step (gm_step.c calls them in
 * order after gm_kinematics; each adds to work->force), one file each:
 * gm_gravity.c, gm_wobble.c (wobbling masses), gm_joints.c (joint range
 * stops, MP spring), gm_muscles.c, gm_contact.c (foot–mat contact, mat
 * layers).
 *
 * Each adds its generalised forces to work->force (skeleton) and computes
 * the accelerations of the bodies it alone moves (wobbling masses, mat
 * layers). Each also books the power of what it does that is not elastic
 * or gravitational: work->power_passive_w (dampers, friction, clamps),
 * work->power_active_w (muscles), so that the energy balance of gm_model.h
 * can be checked: the power of an elastic force is minus the rate of the
 * energy gm_outputs.c counts for it, and the rest is booked here. The
 * forces themselves are computed exactly as without the bookkeeping.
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
#define gm_wobble_box_derive LM_NS(gm_wobble_box_derive)
#define gm_force_wobble_checked LM_NS(gm_force_wobble_checked)
#define gm_force_contact_checked LM_NS(gm_force_contact_checked)
#define gm_contact_box_derive LM_NS(gm_contact_box_derive)
#define gm_force_limits_checked LM_NS(gm_force_limits_checked)
#define gm_limits_box_derive LM_NS(gm_limits_box_derive)

/* The boxes of the wobbling masses' guarded bodies (gm_wobble.c), per
 * coordinate: positions (m), velocities (m/s), rates (rad/s) of the mass
 * and its bone; each attachment's stretch (m) and its rate (m/s). Far
 * beyond a landing's values (stretches of millimetres to centimetres), so
 * the cost does not depend on the state. */
#define GM_WOB_BOX_POS_M RC(1024.0)
#define GM_WOB_BOX_VEL_MPS RC(256.0)
#define GM_WOB_BOX_RATE RC(1024.0)
#define GM_WOB_BOX_D_M RC(0.125)
#define GM_WOB_BOX_DV_MPS RC(32.0)
/* The contact's force box (gm_contact.c), per coordinate: the point's
 * height (m) and velocity (m/s), its column's layer displacements (m) and
 * velocities (m/s), its horizontal stretch from the anchor (m); the
 * geometry box is the gymnast's (gm_body.h). A landing's values: heights
 * within ±0.2 m of the surface, speeds below 8 m/s, layers within the mat's
 * 0.2 m, stretches of centimetres. */
#define GM_CONTACT_BOX_Y_M RC(1.0)
#define GM_CONTACT_BOX_V_MPS RC(16.0)
#define GM_CONTACT_BOX_U_M RC(0.5)
#define GM_CONTACT_BOX_UV_MPS RC(32.0)
#define GM_CONTACT_BOX_X_M RC(1.0)
/* The joint range stops' box (gm_joints.c): a joint's angle (°) and rate
 * (°/s); a landing's: angles within 0..360°, rates below 3000 °/s. */
#define GM_LIMIT_BOX_DEG RC(4096.0)
#define GM_LIMIT_BOX_DPS RC(16384.0)

void gm_force_gravity(const gm_model *m, gm_data *d);
/* wobbling masses: springs on bones; fills work->wob_acc/wob_alpha */
void gm_force_wobble(const gm_model *m, gm_data *d);
/* the same with every operation checked (the guarded form's reference,
 * tests/test_guarded.c) */
void gm_force_wobble_checked(const gm_model *m, gm_data *d);
void gm_force_contact_checked(const gm_model *m, gm_data *d);
void gm_force_limits_checked(const gm_model *m, gm_data *d);
/* model set-up: 1 if the range proof of the joint stops' unchecked form
 * holds (gm_joints.c), for m->drv.limits_fast */
int32_t gm_limits_box_derive(const gm_model *m);
/* model set-up: 1 if the range proof of contact point c's unchecked forms
 * holds for the model's constants (gm_contact.c), for m->drv.contact_fast */
int32_t gm_contact_box_derive(const gm_model *m, int32_t c);
/* model set-up: 1 if the range proof of wobbling mass i's unchecked
 * forms holds for its constants (gm_wobble.c), for m->drv.wob_fast */
int32_t gm_wobble_box_derive(const gm_model *m, int32_t i);
/* passive range-of-motion stops at the five joints */
void gm_force_limits(const gm_model *m, gm_data *d);
/* the MP joint's torsional spring-damper */
void gm_force_mp(const gm_model *m, gm_data *d);
/* activations, torque generators / CC+SEC, joint torques; fills out.activation */
void gm_force_muscles(const gm_model *m, gm_data *d);
/* foot–mat contact and the mat's layer chain; fills work->layer_acc */
void gm_force_contact(const gm_model *m, gm_data *d);

#endif
