/*
 * gm_body.h — kinematics and dynamics of the skeleton: a tree of planar
 * rigid bodies on a floating base, in absolute-angle coordinates
 * q = (x_mp, y_mp, φ0 … φ5).
 *
 * A point p fixed in body k moves with
 *   v = (ẋ, ẏ) + Σ_j φ̇j ⊥(w_j),   a = (ẍ, ÿ) + Σ_j (φ̈j ⊥(w_j) - φ̇j² w_j)
 * summed over body k and its chain ancestors j, with w_j the world vector
 * from body j's origin to the next joint on the way to p (or to p itself
 * for j = k), ⊥(x, y) = (-y, x). The mass matrix and the velocity-product
 * forces follow in closed form from these sums (gm_body.c).
 */
#ifndef LM_GM_BODY_H
#define LM_GM_BODY_H

#include "gm_model.h"

#define gm_kinematics LM_NS(gm_kinematics)
#define gm_stage_sincos LM_NS(gm_stage_sincos)
#define gm_point_world LM_NS(gm_point_world)
#define gm_mass_matrix LM_NS(gm_mass_matrix)
#define gm_apply_point_force LM_NS(gm_apply_point_force)
#define gm_apply_joint_torque LM_NS(gm_apply_joint_torque)
#define gm_com_accelerations LM_NS(gm_com_accelerations)
#define gm_joint_angle_deg LM_NS(gm_joint_angle_deg)
#define gm_joint_rate_dps LM_NS(gm_joint_rate_dps)

/* sin and cos of an angle at Runge-Kutta stage `stage` of a step: at
 * stage 0 by r_sincos, kept in *a0, *s0, *c0; at the later stages, whose
 * angles differ from stage 0's by at most dt times a rate, by angle
 * addition, sin(a0 + x) = s0 cos x + c0 sin x, cos(a0 + x) = c0 cos x - s0 sin x,
 * with sin x = x (1 - x^2 (1/6 - x^2/120)) and
 * cos x = 1 - x^2 (1/2 - x^2 (1/24 - x^2/720)): 11 multiplications. For
 * |x| <= 1/8 the series' truncation is below 1e-10 (x^7/7!, x^8/8!); a
 * larger x (a rate beyond 250 rad/s at the 0.5 ms step: a diverging run)
 * takes r_sincos again. */
void gm_stage_sincos(num_status *st, int32_t stage, real_t angle, real_t *a0, real_t *s0, real_t *c0, real_t *s,
                     real_t *c);

/* Fill work->cs/sn/origin/origin_vel/to_distal/to_com/first_moment and
 * the joint angles and rates (work->joint_deg/joint_dps) from d->q, d->qd. */
void gm_kinematics(const gm_model *m, gm_data *d);

/* World position, velocity and the body-frame-to-world vector (origin ->
 * point) of a point fixed in body k. Needs gm_kinematics first. */
void gm_point_world(num_status *st, const gm_model *m, const gm_data *d, int32_t k, const gm_point *p,
                    gm_vec *pos, gm_vec *vel, gm_vec *arm);

/* Mass matrix (work->mass) and velocity-product forces (work->bias). */
void gm_mass_matrix(const gm_model *m, gm_data *d);

/* Add the generalised forces of a world force f acting at a point of body
 * k whose origin->point world vector is arm. */
void gm_apply_point_force(num_status *st, const gm_model *m, gm_data *d, int32_t k, gm_vec arm, gm_vec f);

/* Add the generalised forces of a torque acting across a joint, positive in
 * the direction that increases the joint angle. */
void gm_apply_joint_torque(num_status *st, gm_data *d, const gm_joint_params *j, real_t torque_nm);

/* World CoM accelerations of every body (work->com_acc, with their
 * velocity-product parts work->origin_bias, com_bias) from d->qdd. */
void gm_com_accelerations(const gm_model *m, gm_data *d);

/* Joint angle (deg) and rate (deg/s) in the thesis's conventions. */
real_t gm_joint_angle_deg(num_status *st, const gm_data *d, const gm_joint_params *j);
real_t gm_joint_rate_dps(num_status *st, const gm_data *d, const gm_joint_params *j);

#endif
