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
#include "vec2.h"

/* The small per-stage helpers below (a point's world position and
 * velocity, a joint torque's generalised forces, joint angle and rate) are
 * inline here, not in gm_body.c: called from the force and output files,
 * the calls cost more than their arithmetic (issue 14: -1.9k x86
 * instructions per model-3 step, -0.7k on the Cortex-M4; same bits). */
#define GM_BODY_RAD_TO_DEG RC(57.29577951308232)

#define gm_kinematics LM_NS(gm_kinematics)
#define gm_point_world LM_NS(gm_point_world)
#define gm_mass_matrix LM_NS(gm_mass_matrix)
#define gm_apply_point_force LM_NS(gm_apply_point_force)
#define gm_apply_joint_torque LM_NS(gm_apply_joint_torque)
#define gm_com_accelerations LM_NS(gm_com_accelerations)
#define gm_joint_angle_deg LM_NS(gm_joint_angle_deg)
#define gm_joint_rate_dps LM_NS(gm_joint_rate_dps)
#define gm_kinematics_checked LM_NS(gm_kinematics_checked)
#define gm_mass_matrix_checked LM_NS(gm_mass_matrix_checked)
#define gm_com_accelerations_checked LM_NS(gm_com_accelerations_checked)
#define gm_body_box_derive LM_NS(gm_body_box_derive)

/* The box of the state inside which gm_kinematics and gm_mass_matrix run
 * unchecked (gm_body.c), per coordinate: base position (m) and velocity
 * (m/s), body angles (rad) and rates (rad/s). Far beyond a landing's values
 * (rates below 50 rad/s), so the cost does not depend on the state. */
#define GM_BODY_BOX_POS_M RC(1024.0)
#define GM_BODY_BOX_VEL_MPS RC(256.0)
#define GM_BODY_BOX_ANGLE RC(1024.0)
#define GM_BODY_BOX_RATE RC(512.0)
/* and for gm_com_accelerations: the base's acceleration (m/s²) and the
 * bodies' angular accelerations (rad/s²) */
#define GM_BODY_BOX_ACC_MPS2 RC(262144.0)
#define GM_BODY_BOX_ALPHA RC(1048576.0)

/* Fill work->cs/sn/origin/origin_vel/to_distal/to_com/first_moment and
 * the joint angles and rates (work->joint_deg/joint_dps) from d->q, d->qd. */
void gm_kinematics(const gm_model *m, gm_data *d);

/* The same with every operation checked (the guarded forms' references,
 * tests/test_guarded.c), and the range proof (model set-up: 1 if it holds,
 * for m->drv.body_fast). */
void gm_kinematics_checked(const gm_model *m, gm_data *d);
void gm_mass_matrix_checked(const gm_model *m, gm_data *d);
void gm_com_accelerations_checked(const gm_model *m, gm_data *d);
int32_t gm_body_box_derive(const gm_model *m);

/* World position, velocity and the body-frame-to-world vector (origin ->
 * point) of a point fixed in body k. Needs gm_kinematics first. */
static inline void gm_point_world(num_status *st, const gm_model *m, const gm_data *d, int32_t k, const gm_point *p,
                                  gm_vec *pos, gm_vec *vel, gm_vec *arm)
{
    const gm_work *w = &d->work;
    (void)m;
    *arm = v_rot(st, w->cs[k], w->sn[k], p);
    *pos = v_add(st, w->origin[k], *arm);
    *vel = v_madd_perp(st, w->origin_vel[k], *arm, d->qd[2 + k]);
}

/* Mass matrix (work->mass) and velocity-product forces (work->bias). */
void gm_mass_matrix(const gm_model *m, gm_data *d);

/* Add the generalised forces of a world force f acting at a point of body
 * k whose origin->point world vector is arm. (inline on the host: called
 * per contact point and stage from gm_contact.c, the call cost about a
 * quarter of its arithmetic, issue 14, fifth pass; a call on the
 * Cortex-M as before, gm_body.c) */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void gm_apply_point_force_in(num_status *st, const gm_model *m, gm_data *d, int32_t k, gm_vec arm,
                                           gm_vec f)
{
    gm_work *w = &d->work;
    int32_t p = m->parent[k];
    int32_t hops;
    w->force[0] = r_add(st, w->force[0], f.x);
    w->force[1] = r_add(st, w->force[1], f.y);
    w->force[2 + k] = r_add(st, w->force[2 + k], v_cross(st, arm, f));
    for (hops = 0; (hops < GM_NB) && (p >= 0); ++hops) {
        w->force[2 + p] = r_add(st, w->force[2 + p], v_cross(st, w->to_distal[p], f));
        p = m->parent[p];
    }
}
#if defined(__arm__)
void gm_apply_point_force(num_status *st, const gm_model *m, gm_data *d, int32_t k, gm_vec arm, gm_vec f);
#else
static inline void gm_apply_point_force(num_status *st, const gm_model *m, gm_data *d, int32_t k, gm_vec arm, gm_vec f)
{
    gm_apply_point_force_in(st, m, d, k, arm, f);
}
#endif

/* Add the generalised forces of a torque acting across a joint, positive in
 * the direction that increases the joint angle. */
static inline void gm_apply_joint_torque(num_status *st, gm_data *d, const gm_joint_params *j, real_t torque_nm)
{
    gm_work *w = &d->work;
    real_t t_abs = (j->sign < 0) ? r_neg(st, torque_nm) : torque_nm;
    w->force[2 + j->child] = r_add(st, w->force[2 + j->child], t_abs);
    w->force[2 + j->parent] = r_sub(st, w->force[2 + j->parent], t_abs);
}

/* World CoM accelerations (work->com_acc, with their velocity-product
 * parts work->origin_bias, com_bias) from d->qdd, of the bodies the
 * outputs need: the shank and above (the toes' and foot's are set to 0). */
void gm_com_accelerations(const gm_model *m, gm_data *d);

/* Joint angle (deg) and rate (deg/s) in the thesis's conventions. */
/* (chk as a guarded body's, real.h: 1 checked, 0 only inside gm_body.c's box) */
static inline real_t gm_joint_angle_deg_k(num_status *st, const gm_data *d, const gm_joint_params *j, int chk)
{
    real_t rel = R_MUL_K(chk, st, R_SUB_K(chk, st, d->q[2 + j->child], d->q[2 + j->parent]), GM_BODY_RAD_TO_DEG);
    return (j->sign < 0) ? R_SUB_K(chk, st, j->offset_deg, rel) : R_ADD_K(chk, st, j->offset_deg, rel);
}
static inline real_t gm_joint_rate_dps_k(num_status *st, const gm_data *d, const gm_joint_params *j, int chk)
{
    real_t rel = R_MUL_K(chk, st, R_SUB_K(chk, st, d->qd[2 + j->child], d->qd[2 + j->parent]), GM_BODY_RAD_TO_DEG);
    return (j->sign < 0) ? R_NEG_K(chk, st, rel) : rel;
}
static inline real_t gm_joint_angle_deg(num_status *st, const gm_data *d, const gm_joint_params *j)
{
    return gm_joint_angle_deg_k(st, d, j, 1);
}
static inline real_t gm_joint_rate_dps(num_status *st, const gm_data *d, const gm_joint_params *j)
{
    return gm_joint_rate_dps_k(st, d, j, 1);
}

#endif
