/*
 * gm_step.c — model derivation, initial state and the fixed step.
 */
#include "gm.h"

#include "gm_body.h"
#include "gm_extra_forces.h"
#include "gm_forces.h"
#include "linsolve.h"
#include "muscle.h"
#include "vec2.h"

/* the Runge-Kutta update's range proof (its comment at rk4_stage_k, below):
 * its bounds for h = 1, the largest step gm_step integrates with */
static int32_t rk4_box_derive(const gm_model *m)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    real_t worst = R_ZERO;
    real_t b = RC(33554432.0); /* B = 2^25, the box of x0 and of every k */
    real_t kh = r_proof_keep(&worst, r_mul_unit(st, b, R_ONE));          /* |k h| */
    real_t k2 = r_proof_keep(&worst, r_add(st, b, b));                  /* k + k */
    real_t xs = r_proof_keep(&worst, r_add(st, b, kh));                 /* x0 + k h */
    real_t a1 = r_proof_keep(&worst, r_add(st, b, k2));                 /* acc after stage 1 */
    real_t a2 = r_proof_keep(&worst, r_add(st, a1, k2));                /* stage 2 */
    real_t a3 = r_proof_keep(&worst, r_add(st, a2, b));                 /* stage 3 */
    real_t xe = r_proof_keep(&worst, r_add(st, b, r_mul_unit(st, a3, R_ONE))); /* x0 + acc dt/6 */
    (void)m;
    (void)xs;
    (void)xe;
    /* every operand of an unchecked sum below 2^30 (r_add_b): the largest
     * operand is a3 (the end's acc dt/6), and every bound is below 2^28 */
    return r_proof_holds(st, worst) && (a3 < RC(1073741824.0));
}

/* m->drv: the constants of the step (gm_model.h, gm_derived) */
static void gm_derive_consts(gm_model *m)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    gm_derived *k = &m->drv;
    int32_t j;
    k->inv_skeleton_mass = r_div(st, R_ONE, m->skeleton_mass_kg);
    k->inv_total_mass = r_div(st, R_ONE, m->total_mass_kg);
    for (j = 0; j < GM_NB; ++j) {
        const gm_body_params *b = &m->body[j];
        real_t msub = m->subtree_mass_kg[j];
        /* the first moment in the body frame, m c + m_sub d */
        real_t su = r_add(st, r_mul(st, b->mass_kg, b->com.u_m), r_mul(st, msub, b->distal.u_m));
        real_t sv = r_add(st, r_mul(st, b->mass_kg, b->com.v_m), r_mul(st, msub, b->distal.v_m));
        real_t c2 = r_add(st, r_mul(st, b->com.u_m, b->com.u_m), r_mul(st, b->com.v_m, b->com.v_m));
        real_t d2 = r_add(st, r_mul(st, b->distal.u_m, b->distal.u_m), r_mul(st, b->distal.v_m, b->distal.v_m));
        real_t s2 = r_add(st, r_mul(st, su, su), r_mul(st, sv, sv));
        k->first_moment_body[j].u_m = su;
        k->first_moment_body[j].v_m = sv;
        k->mass_diag[j] = r_add(st, b->inertia_kgm2, r_add(st, r_mul(st, b->mass_kg, c2), r_mul(st, msub, d2)));
        k->schur_diag[j] = r_sub(st, k->mass_diag[j], r_mul(st, s2, k->inv_skeleton_mass));
    }
    for (j = 0; j < GM_NM; ++j) {
        const gm_muscle_params *mp = &m->mus[j];
        muscle_cc_branch_of(st, &mp->fn, 1, &k->cc_branch[j][0]);
        muscle_cc_branch_of(st, &mp->fn, -1, &k->cc_branch[j][1]);
        muscle_cc_point(st, &mp->fn, 1, m->mus_a_zero[j], &k->at_zero[j][0]);
        muscle_cc_point(st, &mp->fn, -1, m->mus_a_zero[j], &k->at_zero[j][1]);
        k->inv_moment_arm[j] = r_div(st, R_ONE, mp->moment_arm_m);
        k->residual_tol_nm[j] = r_mul_unit(st, mp->fn.t0_nm, RC(0.001));
        {
            /* the CC solve's range proof (muscle.c): its constants only */
            muscle_cc_in in;
            in.activation = R_ZERO;
            in.cc_angle_deg = R_ZERO;
            in.sec_angle_deg = R_ZERO;
            in.sec_rate_joint_dps = R_ZERO;
            in.sec_k_nm_per_deg = mp->sec_nm_per_deg;
            in.sec_r_nms_per_deg = mp->sec_nms_per_deg;
            in.floor = m->angle_factor_floor;
            in.a_lo = m->mus_a_lo[j];
            in.a_hi = m->mus_a_hi[j];
            in.a_zero = m->mus_a_zero[j];
            in.at_zero = k->at_zero[j];
            in.branch = k->cc_branch[j];
            in.fast = 0;
            in.bound = &k->cc_bound[j]; /* (not read while fast = 0) */
            k->cc_fast[j] = muscle_cc_box_derive(&mp->fn, &in, &k->cc_bound[j]);
        }
    }
    for (j = 0; j < GM_NW; ++j) {
        const gm_wobble_params *wp = &m->wob[j];
        int32_t e;
        for (e = 0; e < 2; ++e) {
            k->wob_off[j][e].u_m = r_sub(st, wp->end[e].u_m, wp->com.u_m);
            k->wob_off[j][e].v_m = r_sub(st, wp->end[e].v_m, wp->com.v_m);
        }
        k->wob_weight_n[j] = r_mul(st, wp->mass_kg, m->gravity_mps2);
        k->inv_wob_mass[j] = r_div(st, R_ONE, wp->mass_kg);
        k->inv_wob_inertia[j] = r_div(st, R_ONE, wp->inertia_kgm2);
    }
    for (j = 0; j < GM_NC; ++j) {
        int32_t i;
        for (i = 0; i < MAT_MAX_MASSES; ++i) {
            k->inv_layer_mass[j][i] =
                (i < m->mat_col[j].n_springs - 1) ? r_div(st, R_ONE, m->mat_col[j].layer_mass_kg[i]) : R_ZERO;
        }
        k->bottom_k[j] = r_mul(st, m->bottom_n_per_m, m->contact[j].vert_share);
    }
    /* the guarded bodies' range proofs (gm_wobble.c, gm_contact.c,
     * gm_joints.c, gm_body.c), from the constants above */
    for (j = 0; j < GM_NW; ++j) {
        k->wob_fast[j] = gm_wobble_box_derive(m, j);
    }
    k->body_fast = gm_body_box_derive(m);
    for (j = 0; j < GM_NC; ++j) {
        k->contact_fast[j] = gm_contact_box_derive(m, j);
    }
    k->limits_fast = gm_limits_box_derive(m);
    k->rk4_fast = rk4_box_derive(m);
    k->outputs_fast = gm_outputs_box_derive(m);
    k->momenta_fast = gm_momenta_box_derive(m);
    k->solve_fast = linsolve_box_derive(k->inv_skeleton_mass, k->schur_diag);
}

void gm_model_derive(gm_model *m)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    static const int32_t parent[GM_NB] = { -1, -1, GM_FOOT, GM_SHANK, GM_THIGH, GM_TRUNK };
    int32_t i;
    int32_t j;
    m->skeleton_mass_kg = R_ZERO;
    for (i = 0; i < GM_NB; ++i) {
        m->parent[i] = parent[i];
        m->skeleton_mass_kg = r_add(st, m->skeleton_mass_kg, m->body[i].mass_kg);
    }
    for (i = 0; i < GM_NB; ++i) {
        for (j = 0; j < GM_NB; ++j) {
            int32_t p = m->parent[j];
            int32_t hops;
            m->ancestor[i][j] = 0;
            for (hops = 0; (hops < GM_NB) && (p >= 0); ++hops) {
                if (p == i) {
                    m->ancestor[i][j] = 1;
                }
                p = m->parent[p];
            }
        }
    }
    for (i = 0; i < GM_NB; ++i) {
        m->subtree_mass_kg[i] = R_ZERO;
        for (j = 0; j < GM_NB; ++j) {
            if (m->ancestor[i][j]) {
                m->subtree_mass_kg[i] = r_add(st, m->subtree_mass_kg[i], m->body[j].mass_kg);
            }
        }
    }
    m->total_mass_kg = m->skeleton_mass_kg;
    if (m->on.wobble) {
        for (i = 0; i < GM_NW; ++i) {
            m->total_mass_kg = r_add(st, m->total_mass_kg, m->wob[i].mass_kg);
        }
    }
    for (i = 0; i < GM_NM; ++i) {
        gm_ramp *r = &m->mus[i].act;
        muscle_ninep_derive(st, &m->mus[i].fn);
        r->inv_duration_per_s = r_div(st, R_ONE, r->duration_s);
        muscle_a_bounds(st, &m->mus[i].fn, m->cc_speed_limit_dps, &m->mus_a_lo[i], &m->mus_a_hi[i],
                        &m->mus_a_zero[i]);
    }
    for (i = 0; i < GM_NJ; ++i) {
        /* joint angles at touchdown, for the tests' posture-holding springs
         * (the formula of gm_joint_angle_deg, on q0) */
        const gm_joint_params *jp = &m->joint[i];
        real_t rel = r_mul(st, r_sub(st, m->q0[2 + jp->child], m->q0[2 + jp->parent]), RC(57.29577951308232));
        m->hold_angle_deg[i] = (jp->sign < 0) ? r_sub(st, jp->offset_deg, rel) : r_add(st, jp->offset_deg, rel);
    }
    {
        /* one mat column per contact point (see gm_model.h) */
        real_t share_sum = R_ZERO;
        int32_t c;
        for (c = 0; c < GM_NC; ++c) {
            share_sum = r_add(st, share_sum, m->contact[c].vert_share);
        }
        for (c = 0; c < GM_NC; ++c) {
            real_t s = m->contact[c].vert_share;
            real_t mass_frac = r_div(st, s, share_sum);
            mat_vert *col = &m->mat_col[c];
            *col = m->mat;
            for (i = 0; i < m->mat.n_springs; ++i) {
                col->spring[i].stiffness_n_per_m = r_mul(st, m->mat.spring[i].stiffness_n_per_m, s);
                col->spring[i].damping = r_mul(st, m->mat.spring[i].damping, s);
            }
            for (i = 0; i < m->mat.n_springs - 1; ++i) {
                col->layer_mass_kg[i] = r_mul(st, m->mat.layer_mass_kg[i], mass_frac);
            }
        }
    }
    m->rest_plate_force_n = R_ZERO;
    for (i = 0; i < m->mat.n_springs - 1; ++i) {
        m->rest_plate_force_n = r_add(st, m->rest_plate_force_n, r_mul(st, m->mat.layer_mass_kg[i], m->gravity_mps2));
    }
    gm_derive_consts(m);
}

/* CC angle at touchdown: the SEC carries what the CC produces at the joint's
 * velocity (§4.1.2 "the CC angular velocity at time zero was assumed to be
 * the same as the joint angular velocity"); f depends on the CC angle, so
 * iterate the fixed point (a contraction: f varies slowly). */
static void init_muscle(const gm_model *m, gm_data *d, int32_t i, real_t angle, real_t rate)
{
    num_status *st = &d->num;
    const gm_muscle_params *mp = &m->mus[i];
    int32_t flexor = i & 1;
    real_t w_conc = flexor ? r_neg(st, rate) : rate;
    real_t act = muscle_ramp_level(st, &mp->act, R_ZERO);
    real_t slope;
    real_t a = muscle_diff_activation(st, &mp->fn, w_conc, mp->fn.amid);
    real_t tv;
    real_t base = flexor ? angle : r_sub(st, RC(360.0), angle);
    real_t sec_rate = flexor ? rate : r_neg(st, rate);
    int32_t it;
    for (it = 0; it < 30; ++it) {
        a = muscle_diff_activation(st, &mp->fn, w_conc, a);
    }
    d->mus[i].a_prev = a;
    if (m->actuator_model == GM_ACT_TORQUE) {
        d->mus[i].cc_deg = R_ZERO;
        return;
    }
    {
        /* the CC solve's warm start: a in [a_lo, a_hi], its branch and point */
        muscle_cc_in in;
        /* the inputs the start does not read are set too (no libc here: no memset) */
        in.activation = R_ZERO;
        in.cc_angle_deg = R_ZERO;
        in.sec_angle_deg = R_ZERO;
        in.sec_rate_joint_dps = R_ZERO;
        in.sec_k_nm_per_deg = R_ZERO;
        in.sec_r_nms_per_deg = R_ZERO;
        in.floor = R_ZERO;
        in.a_lo = m->mus_a_lo[i];
        in.a_hi = m->mus_a_hi[i];
        in.a_zero = m->mus_a_zero[i];
        in.at_zero = m->drv.at_zero[i];
        in.branch = m->drv.cc_branch[i];
        in.fast = 0;
        in.bound = &m->drv.cc_bound[i]; /* (not read while fast = 0) */
        muscle_cc_start(st, &mp->fn, &in, &d->mus[i]);
    }
    tv = muscle_velocity_torque(st, &mp->fn, w_conc, &slope);
    d->mus[i].cc_deg = base; /* start: slack SEC */
    for (it = 0; it < 30; ++it) {
        real_t f = muscle_angle_factor(st, &mp->fn, d->mus[i].cc_deg, m->angle_factor_floor);
        real_t t_cc = r_mul(st, r_mul(st, act, f), r_mul(st, a, tv));
        /* K θsec + R (ρ + ω) = T  ->  θsec */
        real_t damp = r_mul(st, mp->sec_nms_per_deg, r_add(st, sec_rate, w_conc));
        real_t sec = r_div(st, r_sub(st, t_cc, damp), mp->sec_nm_per_deg);
        d->mus[i].cc_deg = r_sub(st, base, r_max(sec, R_ZERO));
    }
}

void gm_init(const gm_model *m, gm_data *d)
{
    num_status *st;
    int32_t i;
    {
        /* clear everything (a loop, not memset: the core links no libc) */
        unsigned char *p = (unsigned char *)d;
        uint32_t n;
        for (n = 0u; n < (uint32_t)sizeof *d; ++n) {
            p[n] = 0u;
        }
    }
    st = &d->num;
    for (i = 0; i < GM_NQ; ++i) {
        d->q[i] = m->q0[i];
        d->qd[i] = m->qd0[i];
    }
    gm_kinematics(m, d);
    /* wobbling masses start at rest on their bones, moving with them */
    for (i = 0; i < GM_NW; ++i) {
        const gm_wobble_params *wp = &m->wob[i];
        gm_vec pos;
        gm_vec vel;
        gm_vec arm;
        gm_point_world(st, m, d, wp->bone, &wp->com, &pos, &vel, &arm);
        d->wob_pos[i][0] = pos.x;
        d->wob_pos[i][1] = pos.y;
        d->wob_pos[i][2] = d->q[2 + wp->bone];
        d->wob_vel[i][0] = vel.x;
        d->wob_vel[i][1] = vel.y;
        d->wob_vel[i][2] = d->qd[2 + wp->bone];
    }
    for (i = 0; i < GM_NC; ++i) {
        mat_vert_rest_state(st, &m->mat_col[i], m->gravity_mps2, &d->mat[i]);
    }
    for (i = 0; i < GM_NC; ++i) {
        gm_vec pos;
        gm_vec vel;
        gm_vec arm;
        gm_point_world(st, m, d, m->contact[i].body, &m->contact[i].at, &pos, &vel, &arm);
        d->anchor_x_m[i] = pos.x;
    }
    for (i = 0; i < GM_NJ; ++i) {
        real_t angle = gm_joint_angle_deg(st, d, &m->joint[i]);
        real_t rate = gm_joint_rate_dps(st, d, &m->joint[i]);
        init_muscle(m, d, 2 * i, angle, rate);
        init_muscle(m, d, 2 * i + 1, angle, rate);
    }
}

/* The integrated state, as one flat vector:
 *   q, qd, wobbling masses (x, y, angle, then their rates), the mat
 *   layers in use (displacement, velocity; n_springs - 1 per column, the
 *   unused slots of MAT_MAX_MASSES are not integrated: they stay at rest),
 *   contractile-component angles. state_get returns its length (GM_NX,
 *   gm.h, is the most). */

/* mat layers integrated per column */
static int32_t layers_used(const gm_model *m)
{
    int32_t n = m->mat.n_springs - 1;
    return (n < 0) ? 0 : ((n > MAT_MAX_MASSES) ? MAT_MAX_MASSES : n);
}

static int32_t state_get(const gm_model *m, const gm_data *d, real_t x[GM_NX])
{
    int32_t nl = layers_used(m);
    int32_t n = 0;
    int32_t i;
    int32_t k;
    for (i = 0; i < GM_NQ; ++i) {
        x[n++] = d->q[i];
    }
    for (i = 0; i < GM_NQ; ++i) {
        x[n++] = d->qd[i];
    }
    for (i = 0; i < GM_NW; ++i) {
        for (k = 0; k < 3; ++k) {
            x[n++] = d->wob_pos[i][k];
        }
        for (k = 0; k < 3; ++k) {
            x[n++] = d->wob_vel[i][k];
        }
    }
    for (k = 0; k < GM_NC; ++k) {
        for (i = 0; i < nl; ++i) {
            x[n++] = d->mat[k].disp_m[i];
            x[n++] = d->mat[k].vel_mps[i];
        }
    }
    for (i = 0; i < GM_NM; ++i) {
        x[n++] = d->mus[i].cc_deg;
    }
    return n;
}

static void state_set(const gm_model *m, gm_data *d, const real_t x[GM_NX])
{
    int32_t nl = layers_used(m);
    int32_t n = 0;
    int32_t i;
    int32_t k;
    for (i = 0; i < GM_NQ; ++i) {
        d->q[i] = x[n++];
    }
    for (i = 0; i < GM_NQ; ++i) {
        d->qd[i] = x[n++];
    }
    for (i = 0; i < GM_NW; ++i) {
        for (k = 0; k < 3; ++k) {
            d->wob_pos[i][k] = x[n++];
        }
        for (k = 0; k < 3; ++k) {
            d->wob_vel[i][k] = x[n++];
        }
    }
    for (k = 0; k < GM_NC; ++k) {
        for (i = 0; i < nl; ++i) {
            d->mat[k].disp_m[i] = x[n++];
            d->mat[k].vel_mps[i] = x[n++];
        }
    }
    for (i = 0; i < GM_NM; ++i) {
        d->mus[i].cc_deg = x[n++];
    }
}

/* time derivative of the state, from the forces just computed */
static void state_rate(const gm_model *m, const gm_data *d, real_t dx[GM_NX])
{
    const gm_work *w = &d->work;
    int32_t nl = layers_used(m);
    int32_t n = 0;
    int32_t i;
    int32_t c;
    for (i = 0; i < GM_NQ; ++i) {
        dx[n++] = d->qd[i];
    }
    for (i = 0; i < GM_NQ; ++i) {
        dx[n++] = d->qdd[i];
    }
    for (i = 0; i < GM_NW; ++i) {
        int32_t on = m->on.wobble;
        dx[n++] = on ? d->wob_vel[i][0] : R_ZERO;
        dx[n++] = on ? d->wob_vel[i][1] : R_ZERO;
        dx[n++] = on ? d->wob_vel[i][2] : R_ZERO;
        dx[n++] = on ? w->wob_acc[i].x : R_ZERO;
        dx[n++] = on ? w->wob_acc[i].y : R_ZERO;
        dx[n++] = on ? w->wob_alpha[i] : R_ZERO;
    }
    for (c = 0; c < GM_NC; ++c) {
        for (i = 0; i < nl; ++i) {
            dx[n++] = d->mat[c].vel_mps[i];
            dx[n++] = w->layer_acc[c][i];
        }
    }
    for (i = 0; i < GM_NM; ++i) {
        dx[n++] = w->cc_rate_dps[i];
    }
}

/* forces and accelerations at the state now in d (time d->time_s) */
static void evaluate(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    real_t rhs[GM_NQ];
    int32_t i;
    gm_kinematics(m, d);
    for (i = 0; i < GM_NQ; ++i) {
        w->force[i] = R_ZERO;
    }
    w->power_active_w = R_ZERO; /* booked by the force functions */
    w->power_passive_w = R_ZERO;
    gm_force_gravity(m, d);
    if (m->on.wobble) {
        gm_force_wobble(m, d);
    }
    gm_force_mp(m, d);
    gm_force_limits(m, d);
    gm_force_joint_damping(m, d); /* optional (gm_extra.h), off by default */
    gm_force_muscles(m, d);
    gm_force_contact(m, d);
    gm_mass_matrix(m, d);
    for (i = 0; i < GM_NQ; ++i) {
        rhs[i] = r_sub(st, w->force[i], w->bias[i]);
    }
    if (!linsolve_floating_base(st, m->drv.solve_fast, m->drv.inv_skeleton_mass, m->drv.schur_diag, w->mass, rhs, d->qdd)) {
        d->flags |= GM_F_SINGULAR;
    }
}

/* The Runge-Kutta update as a guarded body (issue 14, fourth pass; real.h
 * "Guarded bodies"). Box: every element of x0 (the state at the step's
 * start) and of every stage's rate k_s so far is at most B = 2^25 in
 * magnitude (r_vbox_2p25, one test per vector), and 0 < h <= 1 (gm_step
 * clamps dt into (0, 1]; dt/2 and dt/6 are unit multiples of it). The
 * bounds, line by line, in fixed point (raw) and double alike:
 *   k h (r_mul_unit, |h| <= 1): |k h| <= |k| <= B (the exact product is
 *     at most |k|, which is representable, and rounding is monotone);
 *   stage 0: acc = k0: B;            xs = x0 + k0 h: 2B;
 *   stage 1: k1 + k1: 2B; acc + 2 k1: 3B; xs = x0 + k1 h: 2B;
 *   stage 2: k2 + k2: 2B; acc + 2 k2: 5B; xs: 2B;
 *   stage 3: acc + k3: 6B;
 *   end:     acc dt/6: 6B;            x0 + acc dt/6: 7B < 2^28.
 * Every operand of an unchecked sum is below 6B < 2^30 (r_add_b's
 * contract) and every result at most 7B, below R_PROOF_LIMIT = 2^28 and
 * far inside the Q32.32 range (in double the rounding of a sum below 2^28
 * cannot reach 2^31): no checked
 * operation could saturate or be flagged, so both forms give the same
 * bits, flags and events. acc's bounds need every earlier stage inside the
 * box: once x0 or a stage's k is outside it, that stage and the rest of
 * the step run checked, from the state the checked form has there (the
 * same bits). The stage times t0 + h stay checked. rk4_box_derive
 * evaluates the bounds (rk4_fast); the box is far beyond any landing's
 * state (its largest elements, rates and mat-layer accelerations, are
 * below 10^5 against B = 3.4e7). */
static inline void rk4_stage_k(int chk, num_status *st, int32_t s, int32_t nx, real_t h, const real_t x0[GM_NX],
                               const real_t k[GM_NX], real_t acc[GM_NX], real_t xs[GM_NX])
{
    int32_t i;
    /* weights 1, 2, 2, 1 (2 k as k + k); the next stage point is
     * x0 + dt/2 k (stages 1, 2), x0 + dt k (3). dt/2 and dt are at most
     * 1 (s), so k h cannot leave the range (r_mul_unit) */
    if (s == 0) {
        for (i = 0; i < nx; ++i) {
            acc[i] = k[i];
            xs[i] = R_ADD_K(chk, st, x0[i], r_mul_unit(st, k[i], h));
        }
    } else if (s < 3) {
        for (i = 0; i < nx; ++i) {
            acc[i] = R_ADD_K(chk, st, acc[i], R_ADD_K(chk, st, k[i], k[i]));
            xs[i] = R_ADD_K(chk, st, x0[i], r_mul_unit(st, k[i], h));
        }
    } else {
        for (i = 0; i < nx; ++i) {
            acc[i] = R_ADD_K(chk, st, acc[i], k[i]);
        }
    }
}

static inline void rk4_end_k(int chk, num_status *st, int32_t nx, real_t dt6, const real_t x0[GM_NX],
                             const real_t acc[GM_NX], real_t xs[GM_NX])
{
    int32_t i;
    for (i = 0; i < nx; ++i) {
        xs[i] = R_ADD_K(chk, st, x0[i], r_mul_unit(st, acc[i], dt6));
    }
}

/* 1 if every x[i], i < n, is within the update's box (|x| <= 2^25) */
static int rk4_in_box(const real_t x[GM_NX], int32_t n)
{
    r_vbox b = R_VBOX_EMPTY;
    int32_t i;
    for (i = 0; i < n; ++i) {
        b = r_vbox_take(b, x[i]);
    }
    return r_vbox_2p25(b);
}

/* one stage's update (s = 0..3; s = 4: the step's end, h = dt/6) with its
 * guard: *fast (1 while x0 and every k so far are in the box, 0 once one
 * is not, or for the all-checked form) goes to 0 when this stage's k
 * leaves the box (not read at the end) */
static inline void rk4_stage_guarded(num_status *st, int32_t *fast, int32_t s, int32_t nx, real_t h,
                                     const real_t x0[GM_NX], const real_t k[GM_NX], real_t acc[GM_NX],
                                     real_t xs[GM_NX])
{
    if (s == 4) {
        if (*fast) {
            rk4_end_k(0, st, nx, h, x0, acc, xs);
        } else {
            rk4_end_k(1, st, nx, h, x0, acc, xs);
        }
        return;
    }
    *fast = *fast && rk4_in_box(k, nx);
    if (*fast) {
        rk4_stage_k(0, st, s, nx, h, x0, k, acc, xs);
    } else {
        rk4_stage_k(1, st, s, nx, h, x0, k, acc, xs);
    }
}

void gm_rk4_stage(num_status *st, int32_t *fast, int32_t s, int32_t nx, real_t h, const real_t x0[GM_NX],
                  const real_t k[GM_NX], real_t acc[GM_NX], real_t xs[GM_NX])
{
    nx = (nx < 0) ? 0 : ((nx < GM_NX) ? nx : GM_NX);
    if (!((h > R_ZERO) && (h <= R_ONE))) {
        *fast = 0; /* the proof needs 0 < h <= 1 (gm_step clamps dt to it) */
    }
    rk4_stage_guarded(st, fast, s, nx, h, x0, k, acc, xs);
}

int32_t gm_rk4_box(const real_t x[GM_NX], int32_t nx)
{
    nx = (nx < 0) ? 0 : ((nx < GM_NX) ? nx : GM_NX);
    return rk4_in_box(x, nx);
}

/* guard: 1 runs the update unchecked inside its box (gm_step), 0 always
 * checked (gm_step_checked) */
static void step_guarded(const gm_model *m, gm_data *d, int32_t guard)
{
    /* Classical fourth-order Runge–Kutta at the fixed step. (Semi-implicit
     * Euler was tried first: it is first order in the absolute-angle
     * coordinates, and at 0.2 ms its momentum error over a landing was
     * 3.5 % of the impulse; RK4 at 0.5 ms brings it below 0.1 %, see
     * tests/test_gm_physics.c.) The outputs give the state at the start of
     * the step (stage 0) and, for the forces, the mean of the four stages
     * with the weights the update gives them (issue 17: a force reported
     * from stage 0 alone is not the one that acted, and integrating it
     * does not reproduce the momentum). */
    num_status *st = &d->num;
    real_t x0[GM_NX];
    real_t k[GM_NX];
    real_t acc[GM_NX];
    real_t xs[GM_NX];
    real_t dt = m->dt_s;
    real_t half;
    if (!((dt > R_ZERO) && (dt <= R_ONE))) {
        /* the loader keeps dt in [1e-6, 1e-3] s; r_mul_unit below needs
         * |dt| <= 1: a model outside that is flagged at every step, and
         * integrated with dt clamped to (0, 1] (never a silent wrap) */
        st->flags |= FX_F_DOMAIN;
        if (st->events != UINT32_MAX) {
            st->events++;
        }
        dt = r_clamp(dt, RC(1e-9), R_ONE);
    }
    half = r_mul_unit(st, dt, RC(0.5));
    real_t t0 = d->time_s;
    int32_t s;
    int32_t nx;
    int32_t fast;
    nx = state_get(m, d, x0);
    nx = (nx < GM_NX) ? nx : GM_NX;
    fast = guard && rk4_in_box(x0, nx);
    for (s = 0; s < 4; ++s) {
        d->stage = s;
        evaluate(m, d);
        gm_com_accelerations(m, d);
        if (s == 0) {
            gm_outputs_state(m, d);
        }
        gm_outputs_stage(m, d, ((s == 1) || (s == 2)) ? 2 : 1);
        state_rate(m, d, k);
        rk4_stage_guarded(st, &fast, s, nx, (s == 2) ? dt : half, x0, k, acc, xs);
        if (s < 3) {
            state_set(m, d, xs);
            d->time_s = r_add(st, t0, (s == 2) ? dt : half);
        }
    }
    {
        real_t dt6 = r_mul_unit(st, dt, RC(1.0 / 6.0));
        rk4_stage_guarded(st, &fast, 4, nx, dt6, x0, k, acc, xs);
    }
    state_set(m, d, xs);
    gm_outputs_finish(m, d);
    d->stage = 0;
    d->time_s = r_add(st, t0, dt);
    d->step++;
}

void gm_step(const gm_model *m, gm_data *d)
{
    step_guarded(m, d, m->drv.rk4_fast);
}

void gm_step_checked(const gm_model *m, gm_data *d)
{
    step_guarded(m, d, 0);
}
