/*
 * gm_outputs.c — what one step reports (gm_outputs in gm_model.h): the
 * state at the step's time t (angles, mat deformation, CoM, energies,
 * angular momentum) from stage 0, and the forces that acted over the step
 * (ground reaction, joint reaction forces, mid-bone bending torques, muscle
 * forces, the moment of the contact forces, the muscles' and dampers'
 * powers) as the Runge–Kutta-weighted mean of the four stages, so that
 * they are the impulse (work) the integrator applied, divided by dt.
 */
#include "gm.h"

#include "gm_body.h"
#include "vec2.h"

#define RAD_TO_DEG RC(57.29577951308232)
#define DEG_TO_RAD RC(0.017453292519943295)

#if defined(__GNUC__)
#define OUT_INLINE static inline __attribute__((always_inline))
#else
#define OUT_INLINE static inline
#endif

static real_t magnitude(num_status *st, gm_vec v)
{
    return r_sqrt(st, v_dot(st, v, v));
}

/* ---- the stage's joint forces and mid-bone moments: a guarded body ----- *
 *
 * (issue 14, fourth pass; real.h "Guarded bodies") forces_from_below_k and
 * the two mid_bone_moment_k run unchecked when their inputs lie in the box
 * below and gm_outputs_box_derive proved the bounds for the model's
 * constants (m->drv.outputs_fast); otherwise checked. The sums into the
 * outputs (acc, acc_vec) and the lumped muscles' compression stay checked.
 *
 * Box (stage_forces_in_box, one r_vbox_e test per group, every element
 * within): A = 2^17 for the
 * CoM accelerations of trunk, arm, thigh and shank and the wobbling
 * masses' (m/s^2), the shank's and thigh's angular accelerations
 * (rad/s^2), the wobbling springs' end-0 forces on shank and thigh (N)
 * and the ankle's and knee's joint torques (N m); LB = 2^2 for the shank's
 * and thigh's to_distal (m); the two rates |φ̇| <= BW = GM_BODY_BOX_RATE.
 * (A landing's: accelerations below 10^3, angular ones below 10^4,
 * forces and torques below 10^4: far inside.) With g = |gravity|, MF
 * the sum of the seven masses forces_from_below reads, mb the bone's
 * mass, I its inertia, hf |half_bone_inertia_frac|:
 *   inertial_force: a.y + g <= A + g; times m <= m (A + g);
 *   f_hip, f_knee, f_ankle (each partial sum) <= MF (A + g) =: F;
 *   mid_bone_moment: mb/2, -D/2, -D/4 unit multiplies (<= mb, LB/2,
 *   LB/4); rate^2 <= BW^2; perp(D/4) alpha <= LB/4 A; D/4 rate^2 <=
 *   LB/4 BW^2; their difference <= LB/4 (A + BW^2); acc <= A + LB/4 (A +
 *   BW^2) =: AC; end_force = F + A (the spring's end force subtracted)
 *   =: EF; cross(D/2, end_force): products <= LB/2 EF, result <= LB EF;
 *   mb/2 g <= mb g (and its negation); cross(D/4, (0, -mb g/2)) <= LB/4
 *   mb g; plus the joint torque <= LB/4 mb g + A; ext <= LB EF + LB/4 mb
 *   g + A =: EX; I hf alpha <= I hf A; acc mb/2 <= AC mb; cross(D/4, .)
 *   <= LB/2 AC mb; inertia_term <= I hf A + LB/2 AC mb =: IT; the moment
 *   <= IT + EX. */
#define GM_OUT_BOX_E 17 /* A = 2^17 */
#define GM_OUT_BOX_L_E 2 /* LB = 2^2 */

/* m (a - g) of a body: the net non-gravity force that accelerates it */
OUT_INLINE gm_vec inertial_force_k(num_status *st, real_t mass, gm_vec acc, real_t g, int chk)
{
    return v_scale_k(st, v2(acc.x, R_ADD_K(chk, st, acc.y, g)), mass, chk);
}

/* Net force the segment below a joint exerts on everything above it: the
 * sum of m (a - g) over the bodies and wobbling masses above; for the hip,
 * knee and ankle at once (each adds the segment below the last: the
 * chain above the shank is trunk, arm, thigh). |f| ≤ 1e5 N. */
OUT_INLINE void forces_from_below_k(const gm_model *m, gm_data *d, gm_vec *f_hip, gm_vec *f_knee, gm_vec *f_ankle,
                                    int chk)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    int32_t on = m->on.wobble;
    real_t g = m->gravity_mps2;
    gm_vec f = v_add_k(st, inertial_force_k(st, m->body[GM_TRUNK].mass_kg, w->com_acc[GM_TRUNK], g, chk),
                       inertial_force_k(st, m->body[GM_ARM].mass_kg, w->com_acc[GM_ARM], g, chk), chk);
    f = on ? v_add_k(st, f, inertial_force_k(st, m->wob[GM_W_TRUNK].mass_kg, w->wob_acc[GM_W_TRUNK], g, chk), chk) : f;
    *f_hip = f;
    f = v_add_k(st, f, inertial_force_k(st, m->body[GM_THIGH].mass_kg, w->com_acc[GM_THIGH], g, chk), chk);
    f = on ? v_add_k(st, f, inertial_force_k(st, m->wob[GM_W_THIGH].mass_kg, w->wob_acc[GM_W_THIGH], g, chk), chk) : f;
    *f_knee = f;
    f = v_add_k(st, f, inertial_force_k(st, m->body[GM_SHANK].mass_kg, w->com_acc[GM_SHANK], g, chk), chk);
    f = on ? v_add_k(st, f, inertial_force_k(st, m->wob[GM_W_SHANK].mass_kg, w->wob_acc[GM_W_SHANK], g, chk), chk) : f;
    *f_ankle = f;
}

/* Internal bending moment at the middle of a bone, from the free body of
 * its half next to the joint at the bone's origin (ankle for the shank,
 * knee for the thigh). Loads on that half: the joint force from below
 * (joint_force), the wobbling mass's spring at that end, gravity, and the
 * torque of the muscles across that joint, which — as a torque generator
 * acting on the body next to the joint — acts on this half. */
OUT_INLINE real_t mid_bone_moment_k(const gm_model *m, gm_data *d, int32_t bone, int32_t wobble, gm_vec joint_force,
                                    real_t joint_torque_on_bone, int chk)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    real_t half_mass = r_mul_unit(st, m->body[bone].mass_kg, RC(0.5));
    real_t half_inertia = R_MUL_K(chk, st, m->body[bone].inertia_kgm2, m->half_bone_inertia_frac);
    gm_vec to_end = v_scale_unit(st, w->to_distal[bone], RC(-0.5));    /* mid -> joint */
    gm_vec to_half_com = v_scale_unit(st, w->to_distal[bone], RC(-0.25)); /* mid -> half's CoM */
    real_t rate = d->qd[2 + bone];
    real_t alpha = d->qdd[2 + bone];
    /* acceleration of the half's CoM: the bone's CoM (its middle) moved by
     * -D/4 on the rigid body */
    gm_vec quarter = v_scale_unit(st, w->to_distal[bone], RC(-0.25));
    gm_vec acc = v_add_k(st, w->com_acc[bone],
                         v_sub_k(st, v_scale_k(st, v2(R_NEG_K(chk, st, quarter.y), quarter.x), alpha, chk),
                                 v_scale_k(st, quarter, R_MUL_K(chk, st, rate, rate), chk), chk),
                         chk);
    gm_vec end_force = joint_force;
    real_t ext;
    real_t inertia_term;
    if (m->on.wobble) {
        end_force = v_sub_k(st, end_force, w->wob_force[wobble][0], chk);
    }
    ext = R_ADD_K(chk, st, v_cross_k(st, to_end, end_force, chk),
                  R_ADD_K(chk, st,
                          v_cross_k(st, to_half_com,
                                    v2(R_ZERO, R_NEG_K(chk, st, R_MUL_K(chk, st, half_mass, m->gravity_mps2))), chk),
                          joint_torque_on_bone));
    inertia_term = R_ADD_K(chk, st, R_MUL_K(chk, st, half_inertia, alpha),
                           v_cross_k(st, to_half_com, v_scale_k(st, acc, half_mass, chk), chk));
    return R_SUB_K(chk, st, inertia_term, ext);
}

/* the guarded body's box (above): 1 if its inputs lie in it */
static int stage_forces_in_box(const gm_model *m, const gm_data *d)
{
    const gm_work *w = &d->work;
    r_vbox_e a = R_VBOX_E_EMPTY;
    r_vbox_e l = R_VBOX_E_EMPTY;
    int32_t i;
    static const int32_t bodies[4] = { GM_TRUNK, GM_ARM, GM_THIGH, GM_SHANK };
    for (i = 0; i < 4; ++i) {
        a = r_vbox_take_e(a, w->com_acc[bodies[i]].x, GM_OUT_BOX_E);
        a = r_vbox_take_e(a, w->com_acc[bodies[i]].y, GM_OUT_BOX_E);
    }
    for (i = 0; i < GM_NW; ++i) {
        a = r_vbox_take_e(a, w->wob_acc[i].x, GM_OUT_BOX_E);
        a = r_vbox_take_e(a, w->wob_acc[i].y, GM_OUT_BOX_E);
    }
    a = r_vbox_take_e(a, d->qdd[2 + GM_SHANK], GM_OUT_BOX_E);
    a = r_vbox_take_e(a, d->qdd[2 + GM_THIGH], GM_OUT_BOX_E);
    a = r_vbox_take_e(a, w->wob_force[GM_W_SHANK][0].x, GM_OUT_BOX_E);
    a = r_vbox_take_e(a, w->wob_force[GM_W_SHANK][0].y, GM_OUT_BOX_E);
    a = r_vbox_take_e(a, w->wob_force[GM_W_THIGH][0].x, GM_OUT_BOX_E);
    a = r_vbox_take_e(a, w->wob_force[GM_W_THIGH][0].y, GM_OUT_BOX_E);
    a = r_vbox_take_e(a, w->joint_torque[GM_J_ANKLE], GM_OUT_BOX_E);
    a = r_vbox_take_e(a, w->joint_torque[GM_J_KNEE], GM_OUT_BOX_E);
    l = r_vbox_take_e(l, w->to_distal[GM_SHANK].x, GM_OUT_BOX_L_E);
    l = r_vbox_take_e(l, w->to_distal[GM_SHANK].y, GM_OUT_BOX_L_E);
    l = r_vbox_take_e(l, w->to_distal[GM_THIGH].x, GM_OUT_BOX_L_E);
    l = r_vbox_take_e(l, w->to_distal[GM_THIGH].y, GM_OUT_BOX_L_E);
    return m->drv.outputs_fast && r_vbox_within_e(a, GM_OUT_BOX_E) && r_vbox_within_e(l, GM_OUT_BOX_L_E) &&
           r_within(d->qd[2 + GM_SHANK], GM_BODY_BOX_RATE) && r_within(d->qd[2 + GM_THIGH], GM_BODY_BOX_RATE);
}

/* the range proof of the stage forces' unchecked form (the bounds above):
 * 1 if it holds for the model's constants */
int32_t gm_outputs_box_derive(const gm_model *m)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    real_t worst = R_ZERO;
    real_t a = RC(131072.0);
    real_t lb = RC(4.0);
    real_t bw = GM_BODY_BOX_RATE;
    real_t g = r_abs(st, m->gravity_mps2);
    real_t mf = R_ZERO;
    real_t ag;
    real_t f;
    real_t bw2;
    int32_t k;
    static const int32_t bodies[4] = { GM_TRUNK, GM_ARM, GM_THIGH, GM_SHANK };
    for (k = 0; k < 4; ++k) {
        mf = r_add(st, mf, r_abs(st, m->body[bodies[k]].mass_kg));
    }
    for (k = 0; k < GM_NW; ++k) {
        mf = r_add(st, mf, r_abs(st, m->wob[k].mass_kg));
    }
#define OB(x) r_proof_keep(&worst, (x))
    ag = OB(r_add(st, a, g));
    f = OB(r_mul(st, mf, ag));
    bw2 = OB(r_mul(st, bw, bw));
    for (k = 0; k < 2; ++k) {
        int32_t b = (k == 0) ? GM_SHANK : GM_THIGH;
        real_t mb = r_abs(st, m->body[b].mass_kg);
        real_t in = r_abs(st, m->body[b].inertia_kgm2);
        real_t hf = r_abs(st, m->half_bone_inertia_frac);
        real_t ac;
        real_t ef;
        real_t ex;
        real_t it;
        OB(mb);
        OB(r_mul(st, in, hf));
        OB(r_mul(st, r_mul_unit(st, lb, RC(0.25)), a));
        OB(r_mul(st, r_mul_unit(st, lb, RC(0.25)), bw2));
        OB(r_mul(st, r_mul_unit(st, lb, RC(0.25)), r_add(st, a, bw2)));
        ac = OB(r_add(st, a, r_mul(st, r_mul_unit(st, lb, RC(0.25)), r_add(st, a, bw2))));
        ef = OB(r_add(st, f, a));
        OB(r_mul(st, lb, ef));
        OB(r_mul(st, mb, g));
        OB(r_add(st, r_mul(st, r_mul_unit(st, lb, RC(0.25)), r_mul(st, mb, g)), a));
        ex = OB(r_add(st, r_add(st, r_mul(st, lb, ef), r_mul(st, r_mul_unit(st, lb, RC(0.25)), r_mul(st, mb, g))), a));
        OB(r_mul(st, r_mul(st, in, hf), a));
        OB(r_mul(st, ac, mb));
        OB(r_mul(st, r_mul_unit(st, lb, RC(0.5)), r_mul(st, ac, mb)));
        it = OB(r_add(st, r_mul(st, r_mul(st, in, hf), a), r_mul(st, r_mul_unit(st, lb, RC(0.5)), r_mul(st, ac, mb))));
        OB(r_add(st, it, ex));
    }
#undef OB
    return r_proof_holds(&scratch, worst);
}

/* Elastic energy of the skeleton's springs: wobbling masses, MP, SECs and
 * the joint range stops. */
static real_t elastic_body(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    real_t e = R_ZERO;
    int32_t i;
    if (m->on.wobble) {
        for (i = 0; i < GM_NW; ++i) {
            /* ∫ k r^3 dr = k r^4 / 4 for each end */
            e = r_add(st, e, r_mul_unit(st, r_mul(st, r_mul(st, m->wob[i].stiffness_n_per_m3, w->wob_r2[i][0]), w->wob_r2[i][0]), RC(0.25)));
            e = r_add(st, e, r_mul_unit(st, r_mul(st, r_mul(st, m->wob[i].stiffness_n_per_m3, w->wob_r2[i][1]), w->wob_r2[i][1]), RC(0.25)));
        }
    }
    {
        real_t th = r_mul_unit(st, r_sub(st, gm_joint_angle_deg(st, d, &m->mp_joint), m->mp_rest_deg), DEG_TO_RAD);
        e = r_add(st, e, r_mul_unit(st, r_mul(st, m->mp_stiffness_nm_per_rad, r_mul(st, th, th)), RC(0.5)));
    }
    if (m->actuator_model != GM_ACT_TORQUE) {
        for (i = 0; i < GM_NM; ++i) {
            real_t s = r_max(w->sec_deg[i], R_ZERO);
            /* ½ K θ² with K in N·m/°, θ in °: × π/180 for joules */
            e = r_add(st, e, r_mul_unit(st, r_mul_unit(st, r_mul(st, m->mus[i].sec_nm_per_deg, r_mul(st, s, s)), RC(0.5)), DEG_TO_RAD));
        }
    }
    for (i = 0; i <= GM_NJ; ++i) {
        /* range stops: ½ k Δ² (k in N·m/°, Δ in °: × π/180 for joules);
         * Δ ≤ a few tens of degrees, k Δ² ≤ 1e6 */
        const gm_joint_params *jp = (i < GM_NJ) ? &m->joint[i] : &m->mp_joint;
        real_t angle = gm_joint_angle_deg(st, d, jp);
        real_t pen = r_add(st, r_min(r_sub(st, angle, m->limit_min_deg[i]), R_ZERO),
                           r_max(r_sub(st, angle, m->limit_max_deg[i]), R_ZERO));
        e = r_add(st, e, r_mul_unit(st, r_mul_unit(st, r_mul(st, m->limit_k_nm_per_deg[i], r_mul(st, pen, pen)), RC(0.5)), DEG_TO_RAD));
    }
    return e;
}

/* Elastic energy of the mat: the columns' springs ½ k z², the bottomed-out
 * foam, the horizontal element at each contact point. */
static real_t elastic_mat(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    real_t e = R_ZERO;
    int32_t i;
    int32_t c;
    int32_t top = m->mat.n_springs - 1;
    for (c = 0; c < GM_NC; ++c) {
        const mat_vert *col = &m->mat_col[c];
        for (i = 0; i < top; ++i) {
            real_t z = r_max(w->layer_z[c][i], R_ZERO);
            e = r_add(st, e, r_mul_unit(st, r_mul(st, col->spring[i].stiffness_n_per_m, r_mul(st, z, z)), RC(0.5)));
        }
        {
            real_t z = m->on.contact ? r_max(w->contact_z[c], R_ZERO) : R_ZERO;
            /* the bottoming-out spring F = k_b s past: ½ F past */
            real_t past = r_max(r_sub(st, r_neg(st, w->contact_pos[c].y), m->bottom_onset_m), R_ZERO);
            e = r_add(st, e, r_mul_unit(st, r_mul(st, col->spring[top].stiffness_n_per_m, r_mul(st, z, z)), RC(0.5)));
            e = r_add(st, e, r_mul_unit(st, r_mul(st, w->bottom_force[c], past), RC(0.5)));
        }
        /* contact_xrel is 0 for a point out of contact (its anchor follows it) */
        e = r_add(st, e, r_mul(st, m->contact[c].horiz_share, mat_horiz_energy(st, &m->mat_h, w->contact_xrel[c])));
    }
    return e;
}

/* The mat's deformation under the sole and the wobbling masses'
 * displacements, at t. */
static void state_deformations(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_outputs *o = &d->out;
    int32_t i;
    o->mat_def_vert_m = R_ZERO;
    o->mat_def_horiz_m = R_ZERO;
    for (i = 0; i < GM_NC; ++i) {
        /* the mat's deformation is read under the sole (heel and MP), as
         * the thesis estimated it from the MP's displacement (Table 5.4);
         * the toe tip's soft 2 % column would overstate it */
        if (d->in_contact[i] && (i != GM_C_TOE)) {
            o->mat_def_vert_m = r_max(o->mat_def_vert_m, r_neg(st, w->contact_pos[i].y));
            o->mat_def_horiz_m = r_max(o->mat_def_horiz_m, r_abs(st, w->contact_xrel[i]));
        }
    }
    for (i = 0; i < GM_NW; ++i) {
        const gm_wobble_params *wp = &m->wob[i];
        gm_vec rest;
        gm_vec rest_vel;
        gm_vec arm;
        gm_point_world(st, m, d, wp->bone, &wp->com, &rest, &rest_vel, &arm);
        o->wobble_disp_m[i] = m->on.wobble ? magnitude(st, v_sub(st, v2(d->wob_pos[i][0], d->wob_pos[i][1]), rest))
                                           : R_ZERO;
    }
}

/* ---- momenta and energies at t: a guarded body (issue 14, fourth pass) - *
 *
 * momenta_k (the CoM, its velocity, the angular momentum about it, the
 * kinetic and potential energies) runs unchecked when its inputs lie in
 * the box below and gm_momenta_box_derive proved the bounds for the
 * model's constants (m->drv.momenta_fast); otherwise checked. The elastic
 * energies and the travel-sign product stay checked.
 *
 * Box (momenta_in_box, one r_vbox_e test per group, every element
 * within): P = 2^6 for the bodies' origins, the wobbling masses'
 * positions and the mat layers' displacements (m); C = 2^1 for the
 * bodies' to_com (m); V = 2^6 for the origins' velocities, the wobbling
 * masses' and the mat layers' (three groups, m/s); W = 2^7 for the rates
 * of the bodies and the wobbling masses (rad/s). (A landing's: within a
 * few metres, below 10 m/s and 30 rad/s.) With M, I the largest mass and
 * inertia of the nine mass points, MT the sum of their masses, NP = 9,
 * LM the largest layer mass, NL = GM_NC MAT_MAX_MASSES, g = |gravity|,
 * IM = |1 / total mass|:
 *   pos = origin + to_com <= P + C =: PC; to_com rate <= C W, vel <= V +
 *   C W =: VC; spin I ω <= I W;
 *   m pos <= M PC, mp_sum (each partial sum) <= MT PC; m vel <= M VC,
 *   mv_sum <= MT VC; vel.vel: products <= VC^2, sum <= 2 VC^2; m of it
 *   <= 2 M VC^2; spin ω <= I W^2; their sum <= 2 M VC^2 + I W^2 =: KE1
 *   (halved: a unit multiply); ke <= NP KE1 + NL LM V^2; m g <= M g,
 *   times pos.y <= M g PC, pe <= NP M g PC + NL LM g P; layer v^2 <= V^2,
 *   lm v^2 <= LM V^2, lm g <= LM g, lm g disp <= LM g P;
 *   com <= MT PC IM =: CM, com_vel <= MT VC IM =: CV; pos - com <= PC +
 *   CM, vel - com_vel <= VC + CV; the cross's products <= (PC + CM)(VC +
 *   CV), it <= 2 (PC + CM)(VC + CV) =: X; m X <= M X; spin + m X <= I W +
 *   M X; h <= NP (I W + M X). */
#define GM_MOM_P_E 6
#define GM_MOM_C_E 1
#define GM_MOM_V_E 6
#define GM_MOM_W_E 7

/* Position, velocity, mass and spin I ω of the skeleton's bodies and the
 * wobbling masses (the mat layers are not part of the gymnast). */
OUT_INLINE void mass_points_k(const gm_model *m, gm_data *d, gm_vec pos[GM_NB + GM_NW], gm_vec vel[GM_NB + GM_NW],
                              real_t mass[GM_NB + GM_NW], real_t spin[GM_NB + GM_NW], int chk)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    int32_t i;
    for (i = 0; i < GM_NB; ++i) {
        real_t rate = d->qd[2 + i];
        pos[i] = v_add_k(st, w->origin[i], w->to_com[i], chk);
        vel[i] = v_madd_perp_k(st, w->origin_vel[i], w->to_com[i], rate, chk);
        mass[i] = m->body[i].mass_kg;
        spin[i] = R_MUL_K(chk, st, m->body[i].inertia_kgm2, rate);
    }
    for (i = 0; i < GM_NW; ++i) {
        int32_t on = m->on.wobble;
        pos[GM_NB + i] = on ? v2(d->wob_pos[i][0], d->wob_pos[i][1]) : v2(R_ZERO, R_ZERO);
        vel[GM_NB + i] = on ? v2(d->wob_vel[i][0], d->wob_vel[i][1]) : v2(R_ZERO, R_ZERO);
        mass[GM_NB + i] = on ? m->wob[i].mass_kg : R_ZERO;
        spin[GM_NB + i] = on ? R_MUL_K(chk, st, m->wob[i].inertia_kgm2, d->wob_vel[i][2]) : R_ZERO;
    }
}

/* CoM, its velocity, the angular momentum about it, the kinetic and
 * potential energies, at t */
OUT_INLINE void momenta_k(const gm_model *m, gm_data *d, real_t *ke_out, real_t *pe_out, real_t *h_out, gm_vec *com_out,
                          gm_vec *com_vel_out, int chk)
{
    num_status *st = &d->num;
    int32_t i;
    int32_t k;
    real_t ke = R_ZERO;
    real_t pe = R_ZERO;
    real_t h = R_ZERO;
    gm_vec mp_sum = v2(R_ZERO, R_ZERO);
    gm_vec mv_sum = v2(R_ZERO, R_ZERO);
    gm_vec com;
    gm_vec com_vel;
    real_t inv_mass = m->drv.inv_total_mass;
    gm_vec pos[GM_NB + GM_NW];
    gm_vec vel[GM_NB + GM_NW];
    real_t mass[GM_NB + GM_NW];
    real_t spin[GM_NB + GM_NW]; /* I ω of each body */
    mass_points_k(m, d, pos, vel, mass, spin, chk);
    for (i = 0; i < GM_NB + GM_NW; ++i) {
        real_t om = (i < GM_NB) ? d->qd[2 + i] : d->wob_vel[i - GM_NB][2];
        mp_sum = v_add_k(st, mp_sum, v_scale_k(st, pos[i], mass[i], chk), chk);
        mv_sum = v_add_k(st, mv_sum, v_scale_k(st, vel[i], mass[i], chk), chk);
        ke = R_ADD_K(chk, st, ke,
                     r_mul_unit(st, R_DOT2_K(chk, st, mass[i], v_dot_k(st, vel[i], vel[i], chk), spin[i], om), RC(0.5)));
        pe = R_ADD_K(chk, st, pe, R_MUL_K(chk, st, R_MUL_K(chk, st, mass[i], m->gravity_mps2), pos[i].y));
    }
    for (k = 0; k < GM_NC; ++k) {
        for (i = 0; i < m->mat.n_springs - 1; ++i) {
            real_t v = d->mat[k].vel_mps[i];
            real_t lm = m->mat_col[k].layer_mass_kg[i];
            ke = R_ADD_K(chk, st, ke, r_mul_unit(st, R_MUL_K(chk, st, lm, R_MUL_K(chk, st, v, v)), RC(0.5)));
            pe = R_SUB_K(chk, st, pe, R_MUL_K(chk, st, R_MUL_K(chk, st, lm, m->gravity_mps2), d->mat[k].disp_m[i]));
        }
    }
    com = v_scale_k(st, mp_sum, inv_mass, chk);
    com_vel = v_scale_k(st, mv_sum, inv_mass, chk);
    for (i = 0; i < GM_NB + GM_NW; ++i) {
        h = R_ADD_K(chk, st, h,
                    R_ADD_K(chk, st, spin[i],
                            R_MUL_K(chk, st, mass[i],
                                    v_cross_k(st, v_sub_k(st, pos[i], com, chk), v_sub_k(st, vel[i], com_vel, chk), chk))));
    }
    *ke_out = ke;
    *pe_out = pe;
    *h_out = h;
    *com_out = com;
    *com_vel_out = com_vel;
}

/* the guarded body's box (above): 1 if its inputs lie in it */
static int momenta_in_box(const gm_model *m, const gm_data *d)
{
    const gm_work *w = &d->work;
    r_vbox_e p = R_VBOX_E_EMPTY;
    r_vbox_e c = R_VBOX_E_EMPTY;
    r_vbox_e v1 = R_VBOX_E_EMPTY;
    r_vbox_e v2b = R_VBOX_E_EMPTY;
    r_vbox_e v3 = R_VBOX_E_EMPTY;
    r_vbox_e r = R_VBOX_E_EMPTY;
    int32_t i;
    int32_t k;
    int32_t nl = m->mat.n_springs - 1;
    if (!m->drv.momenta_fast || (nl > MAT_MAX_MASSES)) {
        return 0;
    }
    for (i = 0; i < GM_NB; ++i) {
        p = r_vbox_take_e(p, w->origin[i].x, GM_MOM_P_E);
        p = r_vbox_take_e(p, w->origin[i].y, GM_MOM_P_E);
        c = r_vbox_take_e(c, w->to_com[i].x, GM_MOM_C_E);
        c = r_vbox_take_e(c, w->to_com[i].y, GM_MOM_C_E);
        v1 = r_vbox_take_e(v1, w->origin_vel[i].x, GM_MOM_V_E);
        v1 = r_vbox_take_e(v1, w->origin_vel[i].y, GM_MOM_V_E);
        r = r_vbox_take_e(r, d->qd[2 + i], GM_MOM_W_E);
    }
    for (i = 0; i < GM_NW; ++i) {
        p = r_vbox_take_e(p, d->wob_pos[i][0], GM_MOM_P_E);
        p = r_vbox_take_e(p, d->wob_pos[i][1], GM_MOM_P_E);
        v2b = r_vbox_take_e(v2b, d->wob_vel[i][0], GM_MOM_V_E);
        v2b = r_vbox_take_e(v2b, d->wob_vel[i][1], GM_MOM_V_E);
        r = r_vbox_take_e(r, d->wob_vel[i][2], GM_MOM_W_E);
    }
    for (k = 0; k < GM_NC; ++k) {
        for (i = 0; i < nl; ++i) {
            p = r_vbox_take_e(p, d->mat[k].disp_m[i], GM_MOM_P_E);
            v3 = r_vbox_take_e(v3, d->mat[k].vel_mps[i], GM_MOM_V_E);
        }
    }
    return r_vbox_within_e(p, GM_MOM_P_E) && r_vbox_within_e(c, GM_MOM_C_E) && r_vbox_within_e(v1, GM_MOM_V_E) &&
           r_vbox_within_e(v2b, GM_MOM_V_E) && r_vbox_within_e(v3, GM_MOM_V_E) && r_vbox_within_e(r, GM_MOM_W_E);
}

/* the range proof of momenta_k's unchecked form (the bounds above): 1 if
 * it holds for the model's constants */
int32_t gm_momenta_box_derive(const gm_model *m)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    real_t worst = R_ZERO;
    real_t bp = RC(64.0);
    real_t bc = RC(2.0);
    real_t bv = RC(64.0);
    real_t bw = RC(128.0);
    real_t g = r_abs(st, m->gravity_mps2);
    real_t im = r_abs(st, m->drv.inv_total_mass);
    real_t mx = R_ZERO;
    real_t ix = R_ZERO;
    real_t mt = R_ZERO;
    real_t lmx = R_ZERO;
    real_t np = r_from_int(GM_NB + GM_NW);
    real_t nl = r_from_int(GM_NC * MAT_MAX_MASSES);
    real_t pc;
    real_t vc;
    real_t ke1;
    real_t cm;
    real_t cv;
    real_t x;
    int32_t i;
    int32_t k;
    for (i = 0; i < GM_NB; ++i) {
        mx = r_max(mx, r_abs(st, m->body[i].mass_kg));
        ix = r_max(ix, r_abs(st, m->body[i].inertia_kgm2));
        mt = r_add(st, mt, r_abs(st, m->body[i].mass_kg));
    }
    for (i = 0; i < GM_NW; ++i) {
        mx = r_max(mx, r_abs(st, m->wob[i].mass_kg));
        ix = r_max(ix, r_abs(st, m->wob[i].inertia_kgm2));
        mt = r_add(st, mt, r_abs(st, m->wob[i].mass_kg));
    }
    for (k = 0; k < GM_NC; ++k) {
        for (i = 0; i < MAT_MAX_MASSES; ++i) {
            lmx = r_max(lmx, r_abs(st, m->mat_col[k].layer_mass_kg[i]));
        }
    }
#define MB(e) r_proof_keep(&worst, (e))
    MB(mx);
    MB(ix);
    MB(mt);
    MB(lmx);
    MB(g);
    pc = MB(r_add(st, bp, bc));
    MB(r_mul(st, bc, bw));
    vc = MB(r_add(st, bv, r_mul(st, bc, bw)));
    MB(r_mul(st, ix, bw));
    MB(r_mul(st, mx, pc));
    MB(r_mul(st, mt, pc));
    MB(r_mul(st, mx, vc));
    MB(r_mul(st, mt, vc));
    MB(r_mul_i(st, r_mul(st, vc, vc), 2));
    MB(r_mul(st, mx, r_mul_i(st, r_mul(st, vc, vc), 2)));
    MB(r_mul(st, ix, r_mul(st, bw, bw)));
    ke1 = MB(r_add(st, r_mul(st, mx, r_mul_i(st, r_mul(st, vc, vc), 2)), r_mul(st, ix, r_mul(st, bw, bw))));
    MB(r_mul(st, bv, bv));
    MB(r_mul(st, lmx, r_mul(st, bv, bv)));
    MB(r_add(st, r_mul(st, np, ke1), r_mul(st, nl, r_mul(st, lmx, r_mul(st, bv, bv)))));
    MB(r_mul(st, mx, g));
    MB(r_mul(st, r_mul(st, mx, g), pc));
    MB(r_mul(st, lmx, g));
    MB(r_mul(st, r_mul(st, lmx, g), bp));
    MB(r_add(st, r_mul(st, np, r_mul(st, r_mul(st, mx, g), pc)), r_mul(st, nl, r_mul(st, r_mul(st, lmx, g), bp))));
    cm = MB(r_mul(st, r_mul(st, mt, pc), im));
    cv = MB(r_mul(st, r_mul(st, mt, vc), im));
    MB(r_add(st, pc, cm));
    MB(r_add(st, vc, cv));
    MB(r_mul(st, r_add(st, pc, cm), r_add(st, vc, cv)));
    x = MB(r_mul_i(st, r_mul(st, r_add(st, pc, cm), r_add(st, vc, cv)), 2));
    MB(r_mul(st, mx, x));
    MB(r_add(st, r_mul(st, ix, bw), r_mul(st, mx, x)));
    MB(r_mul(st, np, r_add(st, r_mul(st, ix, bw), r_mul(st, mx, x))));
#undef MB
    return r_proof_holds(&scratch, worst);
}

/* CoM, its velocity, the angular momentum about it, and the energies, at t
 * (guarded: 1 the body above runs unchecked inside its box) */
static void state_momenta_energies(const gm_model *m, gm_data *d, int guarded)
{
    num_status *st = &d->num;
    gm_outputs *o = &d->out;
    real_t ke;
    real_t pe;
    real_t h;
    gm_vec com;
    gm_vec com_vel;
    if (guarded && momenta_in_box(m, d)) {
        momenta_k(m, d, &ke, &pe, &h, &com, &com_vel, 0);
    } else {
        momenta_k(m, d, &ke, &pe, &h, &com, &com_vel, 1);
    }
    o->angular_momentum_kgm2ps = h;
    o->com_m[0] = com.x;
    o->com_m[1] = com.y;
    o->com_vel_mps[0] = r_mul(st, com_vel.x, m->travel_sign);
    o->com_vel_mps[1] = com_vel.y;
    o->energy_kinetic_j = ke;
    o->energy_potential_j = pe;
    o->energy_elastic_j = r_add(st, elastic_body(m, d), elastic_mat(m, d));
}

/* guarded: 1 (gm_outputs_state) or 0 (every operation checked,
 * gm_outputs_state_checked) */
static void outputs_state(const gm_model *m, gm_data *d, int guarded)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_outputs *o = &d->out;
    int32_t i;
    o->time_s = d->time_s;
    for (i = 0; i < GM_NJ; ++i) {
        o->joint_deg[i] = gm_joint_angle_deg(st, d, &m->joint[i]);
    }
    o->mp_deg = gm_joint_angle_deg(st, d, &m->mp_joint);
    o->trunk_deg = r_sub(st, RC(90.0), r_mul(st, d->q[2 + GM_TRUNK], RAD_TO_DEG));
    state_deformations(m, d);
    state_momenta_energies(m, d, guarded);
    o->energy_reanchor_j = w->reanchor_j;
    /* the [mean] and [any] outputs accumulate from here */
    o->grf_vert_n = R_ZERO;
    o->grf_horiz_n = R_ZERO;
    o->foot_mat_force_n = R_ZERO;
    o->torque_com_ext_nm = R_ZERO;
    o->power_active_w = R_ZERO;
    o->power_passive_w = R_ZERO;
    o->bone_torque_nm[0] = R_ZERO;
    o->bone_torque_nm[1] = R_ZERO;
    for (i = 0; i < GM_NJ; ++i) {
        o->joint_torque_nm[i] = R_ZERO;
    }
    for (i = 0; i < GM_NM; ++i) {
        o->muscle_force_n[i] = R_ZERO;
    }
    for (i = 0; i < 3; ++i) {
        w->jrf_sum[i] = v2(R_ZERO, R_ZERO);
    }
    w->contact_any = 0;
    w->bottomed_any = 0;
}

void gm_outputs_state(const gm_model *m, gm_data *d)
{
    outputs_state(m, d, 1);
}

void gm_outputs_state_checked(const gm_model *m, gm_data *d)
{
    outputs_state(m, d, 0);
}

/* the stage sums: inline (issue 14: on the host since the fifth pass; on
 * the Cortex-M since the seventh pass, with the target at -O3, where the
 * calls cost 0.9k instructions a step more) */
#define ACC_INLINE OUT_INLINE

/* sum += weight × v (weight 1 or 2: exact in Q32.32). A sum reaches 6×
 * a stage value: forces ≤ 1e5 N, moments ≤ 1e5 N m, powers ≤ 1e6 W stay
 * far inside ±2^31; an overflow would saturate and set the sticky flag. */
ACC_INLINE void acc(num_status *st, real_t *sum, real_t v, int32_t weight)
{
    *sum = r_add(st, *sum, (weight == 2) ? r_twice(st, v) : v);
}

ACC_INLINE gm_vec acc_vec(num_status *st, gm_vec sum, gm_vec v, int32_t weight)
{
    return (weight == 2) ? v_add(st, sum, v_add(st, v, v)) : v_add(st, sum, v);
}

/* The stage's contact forces: their sums, their moment about the CoM (the
 * only external moment there: gravity acts at each body's CoM), the
 * contact bits. */
static void stage_contact(const gm_model *m, gm_data *d, int32_t weight)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_outputs *o = &d->out;
    gm_vec mp_sum = v2(R_ZERO, R_ZERO);
    gm_vec com;
    real_t plate = R_ZERO;
    real_t horiz = R_ZERO;
    real_t vert = R_ZERO;
    real_t torque = R_ZERO;
    int32_t i;
    /* sum m_k (origin_k + R_k C_k) over the bodies = M base + sum of the
     * first moments R_k (m_k C_k + m_sub,k D_k) (each D_p is in the origin
     * of every body below p): the first moments are the step's already */
    mp_sum = v_scale(st, v2(d->q[0], d->q[1]), m->skeleton_mass_kg);
    for (i = 0; i < GM_NB; ++i) {
        mp_sum = v_add(st, mp_sum, w->first_moment[i]);
    }
    for (i = 0; m->on.wobble && (i < GM_NW); ++i) {
        mp_sum = v_add(st, mp_sum, v_scale(st, v2(d->wob_pos[i][0], d->wob_pos[i][1]), m->wob[i].mass_kg));
    }
    com = v_scale(st, mp_sum, m->drv.inv_total_mass);
    for (i = 0; i < GM_NC; ++i) {
        /* the plate: the bottom springs, and a bottomed-out column, which
         * presses straight on it */
        plate = r_add(st, plate, r_add(st, w->spring_force[i][0], w->bottom_force[i]));
        horiz = r_add(st, horiz, w->contact_force[i].x);
        vert = r_add(st, vert, w->contact_force[i].y);
        torque = r_add(st, torque, v_cross(st, v_sub(st, w->contact_pos[i], com), w->contact_force[i]));
        if (d->in_contact[i]) {
            w->contact_any |= (int32_t)1 << i;
            w->bottomed_any |= (w->bottom_force[i] > R_ZERO) ? 1 : 0;
        }
    }
    if (m->plate_zeroed) {
        plate = r_sub(st, plate, m->rest_plate_force_n);
    }
    acc(st, &o->grf_vert_n, plate, weight);
    acc(st, &o->grf_horiz_n, r_mul(st, horiz, m->travel_sign), weight);
    acc(st, &o->foot_mat_force_n, vert, weight);
    acc(st, &o->torque_com_ext_nm, torque, weight);
}

/* guarded: 1 runs the stage forces unchecked inside their box
 * (gm_outputs_stage), 0 always checked (gm_outputs_stage_checked) */
static void outputs_stage(const gm_model *m, gm_data *d, int32_t weight, int guarded)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_outputs *o = &d->out;
    int32_t i;
    gm_vec f_ankle;
    gm_vec f_knee;
    gm_vec f_hip;
    stage_contact(m, d, weight);
    acc(st, &o->power_active_w, w->power_active_w, weight);
    acc(st, &o->power_passive_w, w->power_passive_w, weight);
    for (i = 0; i < GM_NJ; ++i) {
        acc(st, &o->joint_torque_nm[i], w->joint_torque[i], weight);
    }
    for (i = 0; i < GM_NM; ++i) {
        acc(st, &o->muscle_force_n[i], w->muscle_force[i], weight);
    }
    /* joint reaction forces: the net force from below, plus (model 3) the
     * compression of the lumped muscles that cross the joint, which run
     * along the bone above it (ankle muscles along the shank, knee and hip
     * muscles along the thigh) */
    {
        /* the guarded body (above): the joint forces and mid-bone moments */
        real_t t_ankle = w->joint_torque[GM_J_ANKLE];
        real_t t_knee = w->joint_torque[GM_J_KNEE];
        real_t mb_shank;
        real_t mb_thigh;
        if (guarded && stage_forces_in_box(m, d)) {
            forces_from_below_k(m, d, &f_hip, &f_knee, &f_ankle, 0);
            mb_shank = mid_bone_moment_k(m, d, GM_SHANK, GM_W_SHANK, f_ankle,
                                         (m->joint[GM_J_ANKLE].sign < 0) ? r_neg_b(st, t_ankle) : t_ankle, 0);
            mb_thigh = mid_bone_moment_k(m, d, GM_THIGH, GM_W_THIGH, f_knee,
                                         (m->joint[GM_J_KNEE].sign < 0) ? r_neg_b(st, t_knee) : t_knee, 0);
        } else {
            forces_from_below_k(m, d, &f_hip, &f_knee, &f_ankle, 1);
            mb_shank = mid_bone_moment_k(m, d, GM_SHANK, GM_W_SHANK, f_ankle,
                                         (m->joint[GM_J_ANKLE].sign < 0) ? r_neg(st, t_ankle) : t_ankle, 1);
            mb_thigh = mid_bone_moment_k(m, d, GM_THIGH, GM_W_THIGH, f_knee,
                                         (m->joint[GM_J_KNEE].sign < 0) ? r_neg(st, t_knee) : t_knee, 1);
        }
        acc(st, &o->bone_torque_nm[0], mb_shank, weight);
        acc(st, &o->bone_torque_nm[1], mb_thigh, weight);
    }
    if (m->actuator_model == GM_ACT_LUMPED) {
        /* along the bone: its unit axis (cos, sin: |.| <= 1, unit multiplies, vec2.h) */
        gm_vec e_shank = v2(w->cs[GM_SHANK], w->sn[GM_SHANK]);
        gm_vec e_thigh = v2(w->cs[GM_THIGH], w->sn[GM_THIGH]);
        f_ankle = v_madd_unit(st, f_ankle, e_shank, r_add(st, w->muscle_force[0], w->muscle_force[1]));
        f_knee = v_madd_unit(st, f_knee, e_thigh, r_add(st, w->muscle_force[2], w->muscle_force[3]));
        f_hip = v_madd_unit(st, f_hip, e_thigh, r_add(st, w->muscle_force[4], w->muscle_force[5]));
    }
    w->jrf_sum[0] = acc_vec(st, w->jrf_sum[0], f_ankle, weight);
    w->jrf_sum[1] = acc_vec(st, w->jrf_sum[1], f_knee, weight);
    w->jrf_sum[2] = acc_vec(st, w->jrf_sum[2], f_hip, weight);
}

void gm_outputs_stage(const gm_model *m, gm_data *d, int32_t weight)
{
    outputs_stage(m, d, weight, 1);
}

void gm_outputs_stage_checked(const gm_model *m, gm_data *d, int32_t weight)
{
    outputs_stage(m, d, weight, 0);
}

void gm_outputs_finish(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_outputs *o = &d->out;
    const real_t sixth = RC(1.0 / 6.0); /* the weights 1, 2, 2, 1 sum to 6 */
    int32_t i;
    (void)m;
    o->grf_vert_n = r_mul_unit(st, o->grf_vert_n, sixth);
    o->grf_horiz_n = r_mul_unit(st, o->grf_horiz_n, sixth);
    o->foot_mat_force_n = r_mul_unit(st, o->foot_mat_force_n, sixth);
    o->foot_mat_force_step_n = o->foot_mat_force_n;
    o->torque_com_ext_nm = r_mul_unit(st, o->torque_com_ext_nm, sixth);
    o->power_active_w = r_mul_unit(st, o->power_active_w, sixth);
    o->power_passive_w = r_mul_unit(st, o->power_passive_w, sixth);
    o->bone_torque_nm[0] = r_mul_unit(st, o->bone_torque_nm[0], sixth);
    o->bone_torque_nm[1] = r_mul_unit(st, o->bone_torque_nm[1], sixth);
    for (i = 0; i < GM_NJ; ++i) {
        o->joint_torque_nm[i] = r_mul_unit(st, o->joint_torque_nm[i], sixth);
    }
    for (i = 0; i < GM_NM; ++i) {
        o->muscle_force_n[i] = r_mul_unit(st, o->muscle_force_n[i], sixth);
    }
    for (i = 0; i < 3; ++i) {
        o->jrf_n[i] = magnitude(st, v_scale_unit(st, w->jrf_sum[i], sixth));
    }
    o->contact_flags = r_from_int(w->contact_any);
    o->bottomed_out = w->bottomed_any ? R_ONE : R_ZERO;
    o->flags = d->flags;
}
