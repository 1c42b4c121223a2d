/*
 * gm_outputs.c — what one step reports (gm_outputs in gm_model.h): ground
 * reaction, mat deformation, angles, CoM, joint reaction forces, mid-bone
 * bending torques, muscle forces and energies, all at the step's time t.
 */
#include "gm.h"

#include "gm_body.h"
#include "vec2.h"

#define RAD_TO_DEG RC(57.29577951308232)
#define DEG_TO_RAD RC(0.017453292519943295)

/* m (a - g) of a body: the net non-gravity force that accelerates it */
static gm_vec inertial_force(num_status *st, real_t mass, gm_vec acc, real_t g)
{
    return v_scale(st, v2(acc.x, r_add(st, acc.y, g)), mass);
}

static real_t magnitude(num_status *st, gm_vec v)
{
    return r_sqrt(st, v_dot(st, v, v));
}

/* Net force the segment below a joint exerts on everything above it: the
 * sum of m (a - g) over the bodies and wobbling masses above. */
static gm_vec force_from_below(const gm_model *m, gm_data *d, int32_t first_body, int32_t first_wobble)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_vec f = v2(R_ZERO, R_ZERO);
    int32_t k;
    for (k = first_body; k < GM_NB; ++k) {
        f = v_add(st, f, inertial_force(st, m->body[k].mass_kg, w->com_acc[k], m->gravity_mps2));
    }
    if (m->on.wobble) {
        for (k = first_wobble; k < GM_NW; ++k) {
            f = v_add(st, f, inertial_force(st, m->wob[k].mass_kg, w->wob_acc[k], m->gravity_mps2));
        }
    }
    return f;
}

/* Internal bending moment at the middle of a bone, from the free body of
 * its half next to the joint at the bone's origin (ankle for the shank,
 * knee for the thigh). Loads on that half: the joint force from below
 * (joint_force), the wobbling mass's spring at that end, gravity, and the
 * torque of the muscles across that joint, which — as a torque generator
 * acting on the body next to the joint — acts on this half. */
static real_t mid_bone_moment(const gm_model *m, gm_data *d, int32_t bone, int32_t wobble, gm_vec joint_force,
                              real_t joint_torque_on_bone)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    real_t half_mass = r_mul(st, m->body[bone].mass_kg, RC(0.5));
    real_t half_inertia = r_mul(st, m->body[bone].inertia_kgm2, m->half_bone_inertia_frac);
    gm_vec to_end = v_scale(st, w->to_distal[bone], RC(-0.5));    /* mid -> joint */
    gm_vec to_half_com = v_scale(st, w->to_distal[bone], RC(-0.25)); /* mid -> half's CoM */
    real_t rate = d->qd[2 + bone];
    real_t alpha = d->qdd[2 + bone];
    /* acceleration of the half's CoM: the bone's CoM (its middle) moved by
     * -D/4 on the rigid body */
    gm_vec quarter = v_scale(st, w->to_distal[bone], RC(-0.25));
    gm_vec acc = v_add(st, w->com_acc[bone],
                       v_sub(st, v_scale(st, v_perp(st, quarter), alpha), v_scale(st, quarter, r_mul(st, rate, rate))));
    gm_vec end_force = joint_force;
    real_t ext;
    real_t inertia_term;
    if (m->on.wobble) {
        end_force = v_sub(st, end_force, w->wob_force[wobble][0]);
    }
    ext = r_add(st, v_cross(st, to_end, end_force),
                r_add(st, v_cross(st, to_half_com, v2(R_ZERO, r_neg(st, r_mul(st, half_mass, m->gravity_mps2)))),
                      joint_torque_on_bone));
    inertia_term = r_add(st, r_mul(st, half_inertia, alpha), v_cross(st, to_half_com, v_scale(st, acc, half_mass)));
    return r_sub(st, inertia_term, ext);
}

static real_t energies_elastic(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    real_t e = R_ZERO;
    int32_t i;
    int32_t c;
    int32_t top = m->mat.n_springs - 1;
    if (m->on.wobble) {
        for (i = 0; i < GM_NW; ++i) {
            /* ∫ k r^3 dr = k r^4 / 4 for each end */
            e = r_add(st, e, r_mul(st, r_mul(st, r_mul(st, m->wob[i].stiffness_n_per_m3, w->wob_r2[i][0]), w->wob_r2[i][0]), RC(0.25)));
            e = r_add(st, e, r_mul(st, r_mul(st, r_mul(st, m->wob[i].stiffness_n_per_m3, w->wob_r2[i][1]), w->wob_r2[i][1]), RC(0.25)));
        }
    }
    {
        real_t th = r_mul(st, r_sub(st, gm_joint_angle_deg(st, d, &m->mp_joint), m->mp_rest_deg), DEG_TO_RAD);
        e = r_add(st, e, r_mul(st, r_mul(st, m->mp_stiffness_nm_per_rad, r_mul(st, th, th)), RC(0.5)));
    }
    if (m->actuator_model != GM_ACT_TORQUE) {
        for (i = 0; i < GM_NM; ++i) {
            real_t s = r_max(w->sec_deg[i], R_ZERO);
            /* ½ K θ² with K in N·m/°, θ in °: × π/180 for joules */
            e = r_add(st, e, r_mul(st, r_mul(st, r_mul(st, m->mus[i].sec_nm_per_deg, r_mul(st, s, s)), RC(0.5)), DEG_TO_RAD));
        }
    }
    /* mat: the elastic part ½ k z² of each column's springs */
    for (c = 0; c < GM_NC; ++c) {
        const mat_vert *col = &m->mat_col[c];
        for (i = 0; i < top; ++i) {
            real_t z = r_max(w->layer_z[c][i], R_ZERO);
            e = r_add(st, e, r_mul(st, r_mul(st, col->spring[i].stiffness_n_per_m, r_mul(st, z, z)), RC(0.5)));
        }
        {
            real_t z = m->on.contact ? r_max(w->contact_z[c], R_ZERO) : R_ZERO;
            e = r_add(st, e, r_mul(st, r_mul(st, col->spring[top].stiffness_n_per_m, r_mul(st, z, z)), RC(0.5)));
        }
        if (m->mat_h.law == MAT_HLAW_LINEAR) {
            real_t x = w->contact_xrel[c];
            real_t kh = r_mul(st, m->mat_h.k1, m->contact[c].horiz_share);
            e = r_add(st, e, r_mul(st, r_mul(st, kh, r_mul(st, x, x)), RC(0.5)));
        }
    }
    return e;
}

void gm_outputs_compute(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_outputs *o = &d->out;
    int32_t i;
    int32_t k;
    int32_t lumped = (m->actuator_model == GM_ACT_LUMPED);
    real_t ke = R_ZERO;
    real_t pe = R_ZERO;
    gm_vec mp_sum = v2(R_ZERO, R_ZERO);
    gm_vec mv_sum = v2(R_ZERO, R_ZERO);
    gm_vec f_ankle;
    gm_vec f_knee;
    gm_vec f_hip;
    real_t inv_mass = r_div(st, R_ONE, m->total_mass_kg);
    gm_vec pos_all[GM_NB + GM_NW];
    gm_vec vel_all[GM_NB + GM_NW];
    real_t mass_all[GM_NB + GM_NW];
    real_t spin_all[GM_NB + GM_NW]; /* I ω of each body */

    o->time_s = d->time_s;
    o->grf_vert_n = r_add(st, r_add(st, w->spring_force[0][0], w->spring_force[1][0]), w->spring_force[2][0]);
    for (i = 0; i < GM_NC; ++i) {
        /* a bottomed-out column presses straight on the plate */
        o->grf_vert_n = r_add(st, o->grf_vert_n, w->bottom_force[i]);
    }
    if (m->plate_zeroed) {
        o->grf_vert_n = r_sub(st, o->grf_vert_n, m->rest_plate_force_n);
    }
    o->grf_horiz_n = R_ZERO;
    o->foot_mat_force_n = R_ZERO;
    o->bottomed_out = R_ZERO;
    o->mat_def_vert_m = R_ZERO;
    o->mat_def_horiz_m = R_ZERO;
    o->contact_flags = R_ZERO;
    for (i = 0; i < GM_NC; ++i) {
        real_t depth = r_neg(st, w->contact_pos[i].y);
        o->grf_horiz_n = r_add(st, o->grf_horiz_n, w->contact_force[i].x);
        o->foot_mat_force_n = r_add(st, o->foot_mat_force_n, w->contact_force[i].y);
        if (d->in_contact[i]) {
            /* the mat's deformation is read under the sole (heel and MP),
             * as the thesis estimated it from the MP's displacement (Table
             * 5.4); the toe tip's soft 2 % column would overstate it */
            if (i != GM_C_TOE) {
                o->mat_def_vert_m = r_max(o->mat_def_vert_m, depth);
                o->mat_def_horiz_m = r_max(o->mat_def_horiz_m, r_abs(st, w->contact_xrel[i]));
            }
            o->contact_flags = r_add(st, o->contact_flags, r_from_int((int32_t)1 << i));
            o->bottomed_out = (w->bottom_force[i] > R_ZERO) ? R_ONE : o->bottomed_out;
        }
    }
    o->grf_horiz_n = r_mul(st, o->grf_horiz_n, m->travel_sign);

    for (i = 0; i < GM_NJ; ++i) {
        o->joint_deg[i] = gm_joint_angle_deg(st, d, &m->joint[i]);
        o->joint_torque_nm[i] = w->joint_torque[i];
    }
    o->mp_deg = gm_joint_angle_deg(st, d, &m->mp_joint);
    o->trunk_deg = r_sub(st, RC(90.0), r_mul(st, d->q[2 + GM_TRUNK], RAD_TO_DEG));
    for (i = 0; i < GM_NM; ++i) {
        o->muscle_force_n[i] = w->muscle_force[i];
    }

    /* CoM, energies and angular momentum over the skeleton and the
     * wobbling masses (the mat layers count in the energies only) */
    for (i = 0; i < GM_NB + GM_NW; ++i) {
        mass_all[i] = R_ZERO;
        spin_all[i] = R_ZERO;
        pos_all[i] = v2(R_ZERO, R_ZERO);
        vel_all[i] = v2(R_ZERO, R_ZERO);
    }
    for (i = 0; i < GM_NB; ++i) {
        const gm_body_params *b = &m->body[i];
        real_t rate = d->qd[2 + i];
        pos_all[i] = v_add(st, w->origin[i], w->to_com[i]);
        vel_all[i] = v_madd(st, w->origin_vel[i], v_perp(st, w->to_com[i]), rate);
        mass_all[i] = b->mass_kg;
        spin_all[i] = r_mul(st, b->inertia_kgm2, rate);
    }
    for (i = 0; i < GM_NW; ++i) {
        const gm_wobble_params *wp = &m->wob[i];
        gm_vec rest;
        gm_vec rest_vel;
        gm_vec arm;
        gm_point_world(st, m, d, wp->bone, &wp->com, &rest, &rest_vel, &arm);
        if (!m->on.wobble) {
            o->wobble_disp_m[i] = R_ZERO;
            continue;
        }
        pos_all[GM_NB + i] = v2(d->wob_pos[i][0], d->wob_pos[i][1]);
        vel_all[GM_NB + i] = v2(d->wob_vel[i][0], d->wob_vel[i][1]);
        mass_all[GM_NB + i] = wp->mass_kg;
        spin_all[GM_NB + i] = r_mul(st, wp->inertia_kgm2, d->wob_vel[i][2]);
        o->wobble_disp_m[i] = magnitude(st, v_sub(st, pos_all[GM_NB + i], rest));
    }
    for (i = 0; i < GM_NB + GM_NW; ++i) {
        gm_vec v = vel_all[i];
        real_t om = (i < GM_NB) ? d->qd[2 + i] : d->wob_vel[i - GM_NB][2];
        mp_sum = v_add(st, mp_sum, v_scale(st, pos_all[i], mass_all[i]));
        mv_sum = v_add(st, mv_sum, v_scale(st, v, mass_all[i]));
        ke = r_add(st, ke, r_mul(st, RC(0.5), r_add(st, r_mul(st, mass_all[i], v_dot(st, v, v)), r_mul(st, spin_all[i], om))));
        pe = r_add(st, pe, r_mul(st, r_mul(st, mass_all[i], m->gravity_mps2), pos_all[i].y));
    }
    for (k = 0; k < GM_NC; ++k) {
        for (i = 0; i < m->mat.n_springs - 1; ++i) {
            real_t v = d->mat[k].vel_mps[i];
            real_t lm = m->mat_col[k].layer_mass_kg[i];
            ke = r_add(st, ke, r_mul(st, RC(0.5), r_mul(st, lm, r_mul(st, v, v))));
            pe = r_sub(st, pe, r_mul(st, r_mul(st, lm, m->gravity_mps2), d->mat[k].disp_m[i]));
        }
    }
    {
        gm_vec com = v_scale(st, mp_sum, inv_mass);
        gm_vec com_vel = v_scale(st, mv_sum, inv_mass);
        real_t h = R_ZERO;
        for (i = 0; i < GM_NB + GM_NW; ++i) {
            gm_vec rel = v_sub(st, pos_all[i], com);
            gm_vec relv = v_sub(st, vel_all[i], com_vel);
            h = r_add(st, h, r_add(st, spin_all[i], r_mul(st, mass_all[i], v_cross(st, rel, relv))));
        }
        o->angular_momentum_kgm2ps = h;
        o->com_m[0] = com.x;
        o->com_m[1] = com.y;
        o->com_vel_mps[0] = r_mul(st, com_vel.x, m->travel_sign);
        o->com_vel_mps[1] = com_vel.y;
    }
    o->energy_kinetic_j = ke;
    o->energy_potential_j = pe;
    o->energy_elastic_j = energies_elastic(m, d);

    /* joint reaction forces: the net force from below, plus (model 3) the
     * compression of the lumped muscles that cross the joint, which run
     * along the bone above it (ankle muscles along the shank, knee and hip
     * muscles along the thigh) */
    f_ankle = force_from_below(m, d, GM_SHANK, GM_W_SHANK);
    f_knee = force_from_below(m, d, GM_THIGH, GM_W_THIGH);
    f_hip = force_from_below(m, d, GM_TRUNK, GM_W_TRUNK);
    o->bone_torque_nm[0] = mid_bone_moment(m, d, GM_SHANK, GM_W_SHANK, f_ankle,
                                           (m->joint[GM_J_ANKLE].sign < 0) ? r_neg(st, w->joint_torque[GM_J_ANKLE]) : w->joint_torque[GM_J_ANKLE]);
    o->bone_torque_nm[1] = mid_bone_moment(m, d, GM_THIGH, GM_W_THIGH, f_knee,
                                           (m->joint[GM_J_KNEE].sign < 0) ? r_neg(st, w->joint_torque[GM_J_KNEE]) : w->joint_torque[GM_J_KNEE]);
    if (lumped) {
        gm_vec e_shank = v2(w->cs[GM_SHANK], w->sn[GM_SHANK]);
        gm_vec e_thigh = v2(w->cs[GM_THIGH], w->sn[GM_THIGH]);
        f_ankle = v_madd(st, f_ankle, e_shank, r_add(st, w->muscle_force[0], w->muscle_force[1]));
        f_knee = v_madd(st, f_knee, e_thigh, r_add(st, w->muscle_force[2], w->muscle_force[3]));
        f_hip = v_madd(st, f_hip, e_thigh, r_add(st, w->muscle_force[4], w->muscle_force[5]));
    }
    o->jrf_n[0] = magnitude(st, f_ankle);
    o->jrf_n[1] = magnitude(st, f_knee);
    o->jrf_n[2] = magnitude(st, f_hip);
    o->flags = d->flags;
}
