/*
 * gm_muscles.c — the joint torques of the muscles: activations, torque
 * generators (model 1) or CC + SEC (models 2, 3), and their power.
 *
 * Each adds its generalised forces to work->force (skeleton) and books the
 * power of what it does that is not elastic or gravitational (gm_forces.h).
 */
#include "gm_forces.h"

#include "gm_body.h"
#include "muscle.h"
#include "muscle_cc.h"
#include "vec2.h"

#define DEG_TO_RAD RC(0.017453292519943295)

/* The CC solve: in place on the host (muscle_cc.h; the call and its
 * muscle_cc_in cost ~1.8k instructions a step, issue 14, fifth pass), a
 * call on the Cortex-M as before (the inline form was not found to help
 * there: core/README.md, "Cost of a step", fifth pass) */
#if defined(__arm__)
#define GM_CC_SOLVE muscle_cc_solve
#else
#define GM_CC_SOLVE muscle_cc_solve_inline
#endif

/* SEC geometry of muscle i: extensors 360 = θ + θcc + θsec, flexors
 * θ = θcc + θsec (§4.1.2); returns θsec and its joint-driven rate. */
static real_t sec_angle(num_status *st, int32_t is_flexor, real_t joint_deg, real_t joint_dps, real_t cc_deg,
                        real_t *joint_rate)
{
    if (is_flexor) {
        *joint_rate = joint_dps;
        return r_sub(st, joint_deg, cc_deg);
    }
    *joint_rate = r_neg(st, joint_dps);
    return r_sub(st, r_sub(st, RC(360.0), joint_deg), cc_deg);
}

/* Power of a CC + SEC muscle (models 2, 3) carrying torque t_nm: the CC
 * shortening at w_cc puts in t ω_cc; the SEC's damper and its slack clamp
 * take −(t − K θsec⁺) θ̇sec (the elastic rest is −d/dt ½ K θsec⁺², counted
 * by gm_outputs.c); so that, with the joint's power, energy balances
 * exactly whatever the solve's residual. °/s × π/180: W. */
static void cc_sec_power(num_status *st, gm_work *w, const gm_muscle_params *mp, real_t t_nm, real_t sec_deg,
                         real_t sec_rate_dps, real_t w_cc_dps)
{
    real_t elastic = r_mul(st, mp->sec_nm_per_deg, r_max(sec_deg, R_ZERO));
    w->power_active_w = r_add(st, w->power_active_w, r_mul(st, r_mul_unit(st, t_nm, DEG_TO_RAD), w_cc_dps));
    w->power_passive_w = r_sub(st, w->power_passive_w,
                               r_mul(st, r_mul_unit(st, r_sub(st, t_nm, elastic), DEG_TO_RAD), sec_rate_dps));
}

void gm_force_muscles(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    int32_t j;
    LM_UNROLL
    for (j = 0; j < GM_NJ; ++j) {
        real_t angle = w->joint_deg[j];
        real_t rate = w->joint_dps[j];
        real_t net = R_ZERO;
        int32_t side;
        LM_UNROLL
        for (side = 0; side < 2; ++side) {
            int32_t i = 2 * j + side;
            const gm_muscle_params *mp = &m->mus[i];
            real_t act;
            real_t torque;
            real_t w_cc = R_ZERO;
            real_t sec_rate = R_ZERO; /* θ̇sec: the joint's part, then + ω_cc */
            /* the ramps depend on time only: stage 2 is at stage 1's time */
            if (d->act_ext_on) {
                act = d->act_ext[i];
            } else if (d->stage == 2) {
                act = w->act[i];
            } else {
                act = muscle_ramp_level(st, &mp->act, d->time_s);
            }
            w->act[i] = act;
            if (d->stage == 0) {
                d->out.activation[i] = act; /* a state output: at t */
            }
            if (m->actuator_model == GM_ACT_TORQUE) {
                /* ω > 0 concentric: extending for extensors, flexing for flexors */
                real_t w_conc = side ? r_neg(st, rate) : rate;
                torque = muscle_torque_direct(st, &mp->fn, act, angle, w_conc, m->angle_factor_floor, &d->mus[i].a_prev);
                w->cc_rate_dps[i] = R_ZERO;
            } else {
                muscle_cc_in in;
                real_t residual;
                in.activation = act;
                in.cc_angle_deg = d->mus[i].cc_deg;
                in.sec_angle_deg = sec_angle(st, side, angle, rate, d->mus[i].cc_deg, &in.sec_rate_joint_dps);
                in.sec_k_nm_per_deg = mp->sec_nm_per_deg;
                in.sec_r_nms_per_deg = mp->sec_nms_per_deg;
                in.floor = m->angle_factor_floor;
                in.a_lo = m->mus_a_lo[i];
                in.a_hi = m->mus_a_hi[i];
                in.a_zero = m->mus_a_zero[i];
                in.at_zero = m->drv.at_zero[i];
                in.branch = m->drv.cc_branch[i];
                in.fast = m->drv.cc_fast[i];
                in.bound = &m->drv.cc_bound[i];
                w->sec_deg[i] = in.sec_angle_deg;
                w_cc = GM_CC_SOLVE(st, &mp->fn, &in, &d->mus[i], &torque, &residual);
                sec_rate = r_add(st, in.sec_rate_joint_dps, w_cc);
                /* concentric (shortening) velocity reduces the CC angle */
                w->cc_rate_dps[i] = r_neg(st, w_cc);
                if (residual > m->drv.residual_tol_nm[i]) {
                    d->flags |= GM_F_MUSCLE_SOLVE;
                }
            }
            if (!m->on.muscles) {
                torque = R_ZERO;
            }
            if (m->actuator_model != GM_ACT_TORQUE) {
                cc_sec_power(st, w, mp, torque, w->sec_deg[i], sec_rate, w_cc);
            }
            w->muscle_force[i] = r_mul(st, torque, m->drv.inv_moment_arm[i]);
            net = side ? r_sub(st, net, torque) : r_add(st, net, torque);
        }
        if (m->actuator_model == GM_ACT_TORQUE) {
            /* a torque generator is all active: its power is the joint's */
            w->power_active_w = r_add(st, w->power_active_w, r_mul(st, r_mul_unit(st, net, DEG_TO_RAD), rate));
        }
        if (m->hold_nm_per_rad > R_ZERO) {
            /* test fixture: a stiff posture-holding spring (deg -> rad) */
            real_t err = r_mul_unit(st, r_sub(st, angle, m->hold_angle_deg[j]), RC(0.017453292519943295));
            real_t hold = r_add(st, r_mul(st, m->hold_nm_per_rad, err),
                                r_mul(st, m->hold_nms_per_rad, r_mul_unit(st, rate, RC(0.017453292519943295))));
            net = r_sub(st, net, hold);
            /* a fixture, not part of the body: its power counts as put in */
            w->power_active_w = r_sub(st, w->power_active_w, r_mul(st, r_mul_unit(st, hold, DEG_TO_RAD), rate));
        }
        w->joint_torque[j] = net;
        gm_apply_joint_torque(st, d, &m->joint[j], net);
    }
}
