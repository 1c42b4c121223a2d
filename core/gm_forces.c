/*
 * gm_forces.c — the forces of one step: gravity, wobbling masses, the MP
 * spring, the muscles and the foot–mat contact. Each adds its generalised
 * forces to work->force (skeleton) and computes the accelerations of the
 * bodies it alone moves (wobbling masses, mat layers).
 *
 * Each also books the power of what it does that is not elastic or
 * gravitational: work->power_passive_w (dampers, friction, clamps),
 * work->power_active_w (muscles), so that the energy balance of gm_model.h
 * can be checked: the power of an elastic force is minus the rate of the
 * energy gm_outputs.c counts for it, and the rest is booked here. The
 * forces themselves are computed exactly as without the bookkeeping.
 */
#include "gm_forces.h"

#include "gm_body.h"
#include "gm_extra_forces.h"
#include "muscle.h"
#include "vec2.h"

#define DEG_TO_RAD RC(0.017453292519943295)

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

/* ---- wobbling masses: two guarded bodies (issue 14, third pass) -------- *
 *
 * Each wobbling mass i is computed in two parts, each written once with a
 * compile-time-constant chk (real.h, "Guarded bodies"): the geometry of its
 * two attachments (wob_geometry_k) and their forces (wob_forces_k). Each
 * part runs unchecked (chk = 0) when its inputs lie in its box and
 * gm_wobble_box_derive proved, for the mass's constants, that every
 * intermediate is then at most 2^28 in magnitude (m->drv.wob_fast[i]);
 * otherwise checked. Inside the boxes no checked operation could fire, so
 * both forms give the same bits. The accumulators shared with other forces
 * (work.force, work.power_passive_w, desc) stay checked.
 *
 * Geometry box: |pos|, |bone origin| <= GM_WOB_BOX_POS_M, |vel|, |origin
 * velocity| <= GM_WOB_BOX_VEL_MPS, |rate|, |bone rate| <= GM_WOB_BOX_RATE
 * (each coordinate). With A = 2 OFF (OFF the largest |u|, |v| of the
 * mass's wob_off and end): the rotations' unit products <= OFF, their sums
 * (arm_w, arm_b) <= A; p_w, p_b <= BP + A; the perp products <= A BW; v_w,
 * v_b <= BV + A BW; delta <= 2 (BP + A), delta_v <= 2 (BV + A BW).
 * Force box: the geometry box and |delta| <= GM_WOB_BOX_D_M, |delta_v| <=
 * GM_WOB_BOX_DV_MPS (each coordinate, both attachments). With K, C the
 * stiffness and damping, WG the weight: f_damp <= FD = BDV C; k delta <=
 * K BD, k delta delta <= K BD^2, k_r2 <= KR = 2 K BD^2; |delta|^2 <=
 * 2 BD^2; delta k_r2 <= BD KR, f <= F = BD KR + FD; delta.y rate <= BD BW,
 * the relative velocity <= RV = BDV + BD BW, its products with f_damp <=
 * FD RV, the dot <= 2 FD RV; net <= WG + 2F; p_b - pos = arm_w - delta
 * (exactly in fixed point; in double within rounding far below the 1 m of
 * slack) <= PB = A + BD + 1, the cross products <= PB F, the cross <=
 * 2 PB F, torque <= 4 PB F; fb <= 2F; arm_b x f <= 2 A F, tb <= 4 A F;
 * the acceleration <= (WG + 2F) / mass, alpha <= 4 PB F / inertia. */

#if defined(__GNUC__)
#define WOB_INLINE static inline __attribute__((always_inline))
#else
#define WOB_INLINE static inline
#endif

typedef struct wob_end {
    gm_vec arm_b;
    gm_vec p_b;
    gm_vec delta;
    gm_vec delta_v;
} wob_end;

WOB_INLINE void wob_geometry_k(num_status *st, const gm_model *m, const gm_data *d, int32_t i, real_t c, real_t s,
                               gm_vec pos, gm_vec vel, real_t rate, wob_end *end, int chk)
{
    const gm_wobble_params *wp = &m->wob[i];
    const gm_work *w = &d->work;
    int32_t b = wp->bone;
    int32_t e;
    LM_UNROLL
    for (e = 0; e < 2; ++e) {
        gm_vec arm_w = v_rot_k(st, c, s, &m->drv.wob_off[i][e], chk);
        gm_vec arm_b = v_rot_k(st, w->cs[b], w->sn[b], &wp->end[e], chk);
        gm_vec p_w = v_add_k(st, pos, arm_w, chk);
        gm_vec v_w = v_madd_perp_k(st, vel, arm_w, rate, chk);
        gm_vec p_b = v_add_k(st, w->origin[b], arm_b, chk);
        gm_vec v_b = v_madd_perp_k(st, w->origin_vel[b], arm_b, d->qd[2 + b], chk);
        end[e].arm_b = arm_b;
        end[e].p_b = p_b;
        end[e].delta = v_sub_k(st, p_w, p_b, chk);
        end[e].delta_v = v_sub_k(st, v_w, v_b, chk);
    }
}

WOB_INLINE void wob_forces_k(num_status *st, const gm_model *m, gm_data *d, int32_t i, gm_vec pos, real_t rate,
                             const wob_end *end, gm_vec *fb_out, real_t *tb_out, int chk)
{
    const gm_wobble_params *wp = &m->wob[i];
    gm_work *w = &d->work;
    gm_vec net = v2(R_ZERO, R_NEG_K(chk, st, m->drv.wob_weight_n[i]));
    real_t torque = R_ZERO;
    gm_vec fb = v2(R_ZERO, R_ZERO); /* on the bone */
    real_t tb = R_ZERO;             /* its moment about the bone's origin */
    int32_t e;
    LM_UNROLL
    for (e = 0; e < 2; ++e) {
        gm_vec delta = end[e].delta;
        gm_vec delta_v = end[e].delta_v;
        gm_vec f;
        gm_vec f_damp = v_scale_k(st, delta_v, wp->damping_ns_per_m, chk);
        /* F = -k |Δ|² Δ - c Δ̇ (the large k first keeps precision) */
        real_t k_r2 = R_DOT2_K(chk, st, R_MUL_K(chk, st, wp->stiffness_n_per_m3, delta.x), delta.x,
                               R_MUL_K(chk, st, wp->stiffness_n_per_m3, delta.y), delta.y);
        if (d->stage == 0) {
            w->wob_r2[i][e] = v_dot_k(st, delta, delta, chk); /* (for the outputs' elastic energy, a state output) */
        }
        f = v_neg_k(st, v_add_k(st, v_scale_k(st, delta, k_r2, chk), f_damp, chk), chk);
        w->wob_force[i][e] = f;
        /* the pair acts at p_b (below), where the wobbling mass moves at
         * Δ̇ − ω⊥Δ relative to the bone; the elastic pair, along Δ, does
         * −d/dt(k|Δ|⁴/4) there, the damper −c Δ̇·(Δ̇ − ω⊥Δ) (N × m/s) */
        w->power_passive_w =
            r_sub(st, w->power_passive_w, v_dot_k(st, f_damp, v_msub_perp_k(st, delta_v, delta, rate, chk), chk));
        net = v_add_k(st, net, f, chk);
        /* the pair (f on the wobbling mass, -f on the bone) acts at one
         * point, the bone's attachment, so it carries no net moment and
         * the whole body's angular momentum is conserved (applying f at
         * the wobbling mass's own end would leave Δ × f_damping) */
        torque = R_ADD_K(chk, st, torque, v_cross_k(st, v_sub_k(st, end[e].p_b, pos, chk), f, chk));
        fb = v_sub_k(st, fb, f, chk);
        tb = R_SUB_K(chk, st, tb, v_cross_k(st, end[e].arm_b, f, chk));
    }
    w->wob_acc[i] = v_scale_k(st, net, m->drv.inv_wob_mass[i], chk);
    w->wob_alpha[i] = R_MUL_K(chk, st, torque, m->drv.inv_wob_inertia[i]);
    *fb_out = fb;
    *tb_out = tb;
}

static int vec_within(gm_vec v, real_t bound) { return r_within(v.x, bound) && r_within(v.y, bound); }

WOB_INLINE void force_wobble_k(const gm_model *m, gm_data *d, int guarded)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    gm_vec desc[GM_NB]; /* the springs' forces on each bone, then on each bone and those below it */
    int32_t i;
    int32_t k;
    LM_UNROLL
    for (k = 0; k < GM_NB; ++k) {
        desc[k] = v2(R_ZERO, R_ZERO);
    }
    LM_UNROLL
    for (i = 0; i < GM_NW; ++i) {
        const gm_wobble_params *wp = &m->wob[i];
        int32_t b = wp->bone;
        real_t c;
        real_t s;
        gm_vec pos = v2(d->wob_pos[i][0], d->wob_pos[i][1]);
        gm_vec vel = v2(d->wob_vel[i][0], d->wob_vel[i][1]);
        real_t rate = d->wob_vel[i][2];
        gm_vec fb;
        real_t tb;
        wob_end end[2];
        int geo_box;
        r_sincos(st, d->wob_pos[i][2], &s, &c);
        geo_box = guarded && m->drv.wob_fast[i] && vec_within(pos, GM_WOB_BOX_POS_M) && vec_within(vel, GM_WOB_BOX_VEL_MPS) &&
                  r_within(rate, GM_WOB_BOX_RATE) && vec_within(w->origin[b], GM_WOB_BOX_POS_M) &&
                  vec_within(w->origin_vel[b], GM_WOB_BOX_VEL_MPS) && r_within(d->qd[2 + b], GM_WOB_BOX_RATE);
        if (geo_box) {
            wob_geometry_k(st, m, d, i, c, s, pos, vel, rate, end, 0);
        } else {
            wob_geometry_k(st, m, d, i, c, s, pos, vel, rate, end, 1);
        }
        if (geo_box && vec_within(end[0].delta, GM_WOB_BOX_D_M) && vec_within(end[1].delta, GM_WOB_BOX_D_M) &&
            vec_within(end[0].delta_v, GM_WOB_BOX_DV_MPS) && vec_within(end[1].delta_v, GM_WOB_BOX_DV_MPS)) {
            wob_forces_k(st, m, d, i, pos, rate, end, &fb, &tb, 0);
        } else {
            wob_forces_k(st, m, d, i, pos, rate, end, &fb, &tb, 1);
        }
        /* -f on the bone at arm_b: the base and the bone's own angle here,
         * the bones above it below (gm_apply_point_force, summed per bone) */
        w->force[0] = r_add(st, w->force[0], fb.x);
        w->force[1] = r_add(st, w->force[1], fb.y);
        w->force[2 + b] = r_add(st, w->force[2 + b], tb);
        desc[b] = v_add(st, desc[b], fb);
    }
    /* in absolute angles, a force on body j enters phi_p of each ancestor p
     * as D_p x f: children before parents, each passes its subtree's sum up */
    LM_UNROLL
    for (k = GM_NB - 1; k >= 0; --k) {
        int32_t p = m->parent[k];
        if (p >= 0) {
            w->force[2 + p] = r_add(st, w->force[2 + p], v_cross(st, w->to_distal[p], desc[k]));
            desc[p] = v_add(st, desc[p], desc[k]);
        }
    }
}

void gm_force_wobble(const gm_model *m, gm_data *d)
{
    force_wobble_k(m, d, 1);
}

void gm_force_wobble_checked(const gm_model *m, gm_data *d)
{
    force_wobble_k(m, d, 0);
}

/* the range proof of the wobbling masses' unchecked forms (the bounds of
 * the comment above, line for line): 1 if every bound is at most 2^28 */
int32_t gm_wobble_box_derive(const gm_model *m, int32_t i)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    const gm_wobble_params *wp = &m->wob[i];
    real_t worst = R_ZERO;
    real_t off = R_ZERO;
    real_t a;
    real_t kk = r_abs(st, wp->stiffness_n_per_m3);
    real_t cc = r_abs(st, wp->damping_ns_per_m);
    real_t wg = r_abs(st, m->drv.wob_weight_n[i]);
    real_t fd;
    real_t kr;
    real_t f;
    real_t rv;
    real_t pb;
    int32_t e;
    for (e = 0; e < 2; ++e) {
        off = r_max(off, r_max(r_abs(st, m->drv.wob_off[i][e].u_m), r_abs(st, m->drv.wob_off[i][e].v_m)));
        off = r_max(off, r_max(r_abs(st, wp->end[e].u_m), r_abs(st, wp->end[e].v_m)));
    }
    a = r_mul_i(st, off, 2);
#define WB(x) r_proof_keep(&worst, (x))
    WB(a);
    WB(kk);
    WB(cc);
    WB(wg);
    WB(r_add(st, GM_WOB_BOX_POS_M, a));
    WB(r_mul(st, a, GM_WOB_BOX_RATE));
    WB(r_add(st, GM_WOB_BOX_VEL_MPS, r_mul(st, a, GM_WOB_BOX_RATE)));
    WB(r_mul_i(st, r_add(st, GM_WOB_BOX_POS_M, a), 2));
    WB(r_mul_i(st, r_add(st, GM_WOB_BOX_VEL_MPS, r_mul(st, a, GM_WOB_BOX_RATE)), 2));
    fd = WB(r_mul(st, GM_WOB_BOX_DV_MPS, cc));
    WB(r_mul(st, kk, GM_WOB_BOX_D_M));
    WB(r_mul(st, r_mul(st, kk, GM_WOB_BOX_D_M), GM_WOB_BOX_D_M));
    kr = WB(r_mul_i(st, r_mul(st, r_mul(st, kk, GM_WOB_BOX_D_M), GM_WOB_BOX_D_M), 2));
    WB(r_mul_i(st, r_mul(st, GM_WOB_BOX_D_M, GM_WOB_BOX_D_M), 2));
    WB(r_mul(st, GM_WOB_BOX_D_M, kr));
    f = WB(r_add(st, r_mul(st, GM_WOB_BOX_D_M, kr), fd));
    WB(r_mul(st, GM_WOB_BOX_D_M, GM_WOB_BOX_RATE));
    rv = WB(r_add(st, GM_WOB_BOX_DV_MPS, r_mul(st, GM_WOB_BOX_D_M, GM_WOB_BOX_RATE)));
    WB(r_mul_i(st, r_mul(st, fd, rv), 2));
    WB(r_add(st, wg, r_mul_i(st, f, 2)));
    pb = WB(r_add(st, r_add(st, a, GM_WOB_BOX_D_M), R_ONE));
    WB(r_mul_i(st, r_mul(st, pb, f), 4));
    WB(r_mul_i(st, f, 2));
    WB(r_mul_i(st, r_mul(st, a, f), 4));
    WB(r_mul(st, r_add(st, wg, r_mul_i(st, f, 2)), r_abs(st, m->drv.inv_wob_mass[i])));
    WB(r_mul(st, r_mul_i(st, r_mul(st, pb, f), 4), r_abs(st, m->drv.inv_wob_inertia[i])));
#undef WB
    return r_proof_holds(&scratch, worst);
}

/* ---- joint range stops: a guarded body (issue 14, third pass) ---------- *
 *
 * Each stop runs in the chk form of real.h ("Guarded bodies"): unchecked
 * when its joint's angle and rate lie in the box |angle| <=
 * GM_LIMIT_BOX_DEG, |rate| <= GM_LIMIT_BOX_DPS and gm_limits_box_derive
 * proved the bounds for the model's constants (m->drv.limits_fast),
 * otherwise checked; the accumulators shared with other forces
 * (work.power_passive_w, gm_apply_joint_torque) stay checked. With BA, BR
 * the box, LMIN, LMAX, K, C the largest |limit_min|, |limit_max|,
 * stiffness and damper (either side): angle - limit <= BA + LMIN (BA +
 * LMAX), pen <= PEN = 2 BA + LMIN + LMAX; |pen| / 2 and fade in [0, 1]
 * (clamped); c fade <= C (a unit multiply); damp <= C BR; k pen <= K PEN;
 * t <= K PEN + C BR; the power's damp π/180 <= C BR, times the rate <=
 * C BR^2. */
WOB_INLINE void limit_stop_k(const gm_model *m, gm_data *d, int32_t j, int chk)
{
    num_status *st = &d->num;
    const gm_joint_params *jp = (j < GM_NJ) ? &m->joint[j] : &m->mp_joint;
    real_t angle = d->work.joint_deg[j];
    real_t rate = d->work.joint_dps[j];
    /* signed penetration past the nearer limit (0 inside the range);
     * both sides are computed every time, so the cost is constant */
    real_t below = r_min(R_SUB_K(chk, st, angle, m->limit_min_deg[j]), R_ZERO);
    real_t above = r_max(R_SUB_K(chk, st, angle, m->limit_max_deg[j]), R_ZERO);
    real_t pen = R_ADD_K(chk, st, below, above);
    /* the damper fades in over the first 2° past the limit, so meeting
     * the stop at speed is not an impulse the fixed step cannot follow */
    real_t fade = r_min(r_mul_unit(st, (pen < R_ZERO) ? R_NEG_K(chk, st, pen) : pen, RC(0.5)), R_ONE);
    real_t c = (pen > R_ZERO) ? m->limit_c_max_nms_per_deg[j] : m->limit_c_nms_per_deg[j];
    /* fade is clamped to [0, 1]: a unit multiply (no test) */
    real_t damp = R_MUL_K(chk, st, r_mul_unit(st, c, fade), rate);
    real_t t = R_NEG_K(chk, st, R_ADD_K(chk, st, R_MUL_K(chk, st, m->limit_k_nm_per_deg[j], pen), damp));
    d->work.limit_torque[j] = t;
    /* the damper's power −c f ω² (N·m × °/s × π/180 = W) */
    d->work.power_passive_w =
        r_sub(st, d->work.power_passive_w, R_MUL_K(chk, st, r_mul_unit(st, damp, DEG_TO_RAD), rate));
    gm_apply_joint_torque(st, d, jp, t);
}

WOB_INLINE void force_limits_k(const gm_model *m, gm_data *d, int guarded)
{
    int32_t j;
    LM_UNROLL
    for (j = 0; j <= GM_NJ; ++j) {
        if (guarded && m->drv.limits_fast && r_within(d->work.joint_deg[j], GM_LIMIT_BOX_DEG) &&
            r_within(d->work.joint_dps[j], GM_LIMIT_BOX_DPS)) {
            limit_stop_k(m, d, j, 0);
        } else {
            limit_stop_k(m, d, j, 1);
        }
    }
}

void gm_force_limits(const gm_model *m, gm_data *d)
{
    force_limits_k(m, d, 1);
}

void gm_force_limits_checked(const gm_model *m, gm_data *d)
{
    force_limits_k(m, d, 0);
}

/* the range proof of the stops' unchecked form (the bounds above): 1 if
 * every bound is at most 2^28 */
int32_t gm_limits_box_derive(const gm_model *m)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    real_t worst = R_ZERO;
    real_t lmin = R_ZERO;
    real_t lmax = R_ZERO;
    real_t k = R_ZERO;
    real_t c = R_ZERO;
    real_t pen;
    int32_t j;
    for (j = 0; j <= GM_NJ; ++j) {
        lmin = r_max(lmin, r_abs(st, m->limit_min_deg[j]));
        lmax = r_max(lmax, r_abs(st, m->limit_max_deg[j]));
        k = r_max(k, r_abs(st, m->limit_k_nm_per_deg[j]));
        c = r_max(c, r_max(r_abs(st, m->limit_c_nms_per_deg[j]), r_abs(st, m->limit_c_max_nms_per_deg[j])));
    }
    worst = r_max(worst, r_max(r_max(lmin, lmax), r_max(k, c)));
    worst = r_max(worst, r_add(st, GM_LIMIT_BOX_DEG, r_max(lmin, lmax)));
    pen = r_add(st, r_add(st, r_mul_i(st, GM_LIMIT_BOX_DEG, 2), lmin), lmax);
    worst = r_max(worst, pen);
    worst = r_max(worst, r_mul(st, c, GM_LIMIT_BOX_DPS));
    worst = r_max(worst, r_mul(st, k, pen));
    worst = r_max(worst, r_add(st, r_mul(st, k, pen), r_mul(st, c, GM_LIMIT_BOX_DPS)));
    worst = r_max(worst, r_mul(st, r_mul(st, c, GM_LIMIT_BOX_DPS), GM_LIMIT_BOX_DPS));
    return r_proof_holds(&scratch, worst);
}

void gm_force_mp(const gm_model *m, gm_data *d)
{
    num_status *st = &d->num;
    real_t angle = d->work.joint_deg[GM_NJ];
    real_t rate = d->work.joint_dps[GM_NJ];
    real_t rate_rad = r_mul_unit(st, rate, DEG_TO_RAD);
    /* T = -k θ - r ω about the neutral angle, in N·m with θ, ω in rad */
    real_t damp = r_mul(st, m->mp_damping_nms_per_rad, rate_rad);
    real_t t = r_neg(st, r_add(st, r_mul(st, m->mp_stiffness_nm_per_rad, r_mul_unit(st, r_sub(st, angle, m->mp_rest_deg), DEG_TO_RAD)),
                               damp));
    d->work.power_passive_w = r_sub(st, d->work.power_passive_w, r_mul(st, damp, rate_rad));
    if (m->hold_nm_per_rad > R_ZERO) {
        /* test fixture: hold the MP too (gm_model.h) */
        /* the toes are light (0.3 g m^2): a softer hold keeps the step stable */
        real_t hold = r_add(st, r_mul(st, RC(1000.0), r_mul_unit(st, r_sub(st, angle, m->mp_rest_deg), DEG_TO_RAD)),
                            r_mul_unit(st, rate_rad, RC(0.05)));
        t = r_sub(st, t, hold);
        /* a fixture, not part of the body: its power counts as put in */
        d->work.power_active_w = r_sub(st, d->work.power_active_w, r_mul(st, hold, rate_rad));
    }
    d->work.mp_torque = t;
    gm_apply_joint_torque(st, d, &m->mp_joint, t);
}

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
                w_cc = muscle_cc_solve(st, &mp->fn, &in, &d->mus[i], &torque, &residual);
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

/* ---- foot–mat contact: two guarded bodies (issue 14, third pass) ------- *
 *
 * Each contact point c runs its world position and velocity (geometry)
 * and its forces, the column's springs and the layers' accelerations
 * (contact_forces_k) in the chk form of real.h ("Guarded bodies"):
 * unchecked when the inputs lie in the boxes below and
 * gm_contact_box_derive proved the bounds for the model's constants
 * (m->drv.contact_fast[c]; never with a series element, whose solve stays
 * checked), otherwise checked. Inside the boxes no checked operation
 * could fire, so both forms give the same bits. The accumulators shared
 * with other forces (work.force via gm_apply_point_force,
 * work.power_passive_w, work.reanchor_j) and the stage-0 slip ratio's
 * division stay checked.
 *
 * Geometry box: the point's body's origin, origin velocity and rate in
 * the gymnast's boxes (gm_body.h: BP, BV, BW): arm <= A = |at.u| + |at.v|,
 * pos <= BP + A, the perp products <= A BW, vel <= BV + A BW.
 * Force box (each coordinate): |pos.y| <= GM_CONTACT_BOX_Y_M (BY), |vel| <=
 * GM_CONTACT_BOX_V_MPS (BVC), the column's layer displacements <=
 * GM_CONTACT_BOX_U_M (BU) and velocities <= GM_CONTACT_BOX_UV_MPS (BUV),
 * |anchor| <= BP and |pos.x - anchor| <= GM_CONTACT_BOX_X_M (BX). With K,
 * R the largest stiffness and damping of the column's springs, KB the
 * bottom stiffness, H1, H2, H3, HD the horizontal element's coefficients,
 * MU, SH the friction coefficient and the point's share:
 *   z, zd (and -pos.y, -vel.y) <= Z = BY + BU, ZD = BVC + BUV;
 *   spring: k z <= K Z, z zd <= Z ZD, r (z zd or zd) <= R (Z ZD + ZD),
 *   f <= FS = K Z + R (Z ZD + ZD);
 *   -pos.y - onset <= BY + |onset|, fb <= FB = KB (BY + |onset|), fv <=
 *   FV = FS + FB;
 *   pos.x - anchor <= 2BP + A (then boxed to BX); horizontal: |x| <= BX,
 *   v |x| <= BVC BX, damping <= HD BVC BX; poly k3|x| <= H3 BX, + k2 <=
 *   H3 BX + H2, times |x|, + k1 <= P = (H3 BX + H2) BX + H1, p x <= P BX,
 *   elastic <= P BX^2; linear k1 x <= H1 BX; linear-cubic k2 x <= H2 BX,
 *   k2 x x <= H2 BX^2, the dot <= H1 BX + H2 BX^3; all <= EL (the largest),
 *   the force <= FH0 = EL + HD BVC BX, fh <= FH = SH FH0;
 *   limit = mu fv <= MU FV; fh after the friction limit <= max(FH, MU FV);
 *   at stage 0 the slip move x ratio (ratio < 1 when it slides: required
 *   mu >= 0, KB >= 0, so that fv, the limit >= 0) <= BX,
 *   pos.x minus it <= BP + A + BX;
 *   power: fh - fh_el <= 2 max(FH, MU FV), times vx <= that BVC; f_top =
 *   fv - fb <= FV + FB, fv_el = k z+ <= K Z, their difference <= FV + FB +
 *   K Z, times zd <= that ZD; the cross <= the sum; xrel <= BX;
 *   column springs: zd_i <= 2 BUV, disp_i - below <= 2 BU, f_el <= K 2BU,
 *   the spring force <= FC = K 2BU + R (4 BU BUV + 2 BUV), minus f_el <=
 *   FC + 2 K BU, times zd_i <= that 2 BUV; top: fv - fb <= FV + FB;
 *   layer accels: differences <= 2 FL (FL = max(FC, FV + FB)), times
 *   1/mass (IM, the largest) <= 2 FL IM, + g <= 2 FL IM + |g|. */

/* Power of the non-elastic part of a contact point's forces: the
 * horizontal element's damper and the friction limit, (fh − f_elastic(x)) v
 * (f_elastic evaluated whether or not the point touches, as gm_outputs.c
 * counts the element's energy at the x the anchor leaves), and the top
 * spring's damper and compression-only clamp, −(f − k z⁺) ż (f ≤ 2e4 N,
 * speeds ≤ 10 m/s: well inside Q32.32). */
#if defined(__GNUC__)
#define CONTACT_STEP static inline __attribute__((always_inline))
#else
#define CONTACT_STEP static inline
#endif

CONTACT_STEP real_t contact_power_k(num_status *st, const gm_model *m, int32_t c, real_t fh, real_t x, real_t vx,
                                    real_t f_top, real_t z, real_t zd, int chk)
{
    real_t fh_el = R_MUL_K(chk, st, m->contact[c].horiz_share, mat_horiz_force_k(st, &m->mat_h, x, R_ZERO, chk));
    real_t k = m->mat_col[c].spring[m->mat.n_springs - 1].stiffness_n_per_m;
    real_t fv_el = m->on.contact ? R_MUL_K(chk, st, k, r_max(z, R_ZERO)) : R_ZERO;
    return R_CRS2_K(chk, st, R_SUB_K(chk, st, fh, fh_el), vx, R_SUB_K(chk, st, f_top, fv_el), zd);
}

/* Energy of the horizontal element moved by the stage-0 anchor update
 * (x_before → x_after): no force does this work, so it is booked apart. */
static void book_reanchor(num_status *st, const gm_model *m, gm_work *w, int32_t c, real_t x_before, real_t x_after)
{
    real_t de = r_sub(st, mat_horiz_energy(st, &m->mat_h, x_after), mat_horiz_energy(st, &m->mat_h, x_before));
    w->reanchor_j = r_add(st, w->reanchor_j, r_mul(st, m->contact[c].horiz_share, de));
}

/* The vertical force of contact point c at (pos, vel): its column's top
 * spring compressed by z (how far the point is below the top layer's
 * surface, y = -u_top), plus the dense-foam floor past the bottoming onset
 * (a 0.20 m mat cannot compress further than its thickness: the column
 * then pushes back like the floor beneath it). Sets work.bottom_force and
 * d->in_contact; returns fv, and z, zd for the bookkeeping. */
CONTACT_STEP real_t contact_vertical_k(const gm_model *m, gm_data *d, int32_t c, const gm_vec *pos, const gm_vec *vel,
                                       real_t *z_out, real_t *zd_out, int chk)
{
    num_status *st = &d->num;
    int32_t n = m->mat.n_springs;
    real_t u_top = (n > 1) ? d->mat[c].disp_m[n - 2] : R_ZERO;
    real_t ud_top = (n > 1) ? d->mat[c].vel_mps[n - 2] : R_ZERO;
    real_t z = R_SUB_K(chk, st, R_NEG_K(chk, st, pos->y), u_top);
    real_t zd = R_SUB_K(chk, st, R_NEG_K(chk, st, vel->y), ud_top);
    /* (= mat_spring_force unless a series element is modelled, gm_extra.h;
     * the unchecked form never runs with one: gm_contact_box_derive) */
    real_t fv = m->on.contact
                    ? (chk ? gm_series_contact_force(st, &m->extra.series[c], &m->mat_col[c].spring[n - 1], z, zd)
                           : mat_spring_force_k(st, &m->mat_col[c].spring[n - 1], z, zd, 0))
                    : R_ZERO;
    real_t past = r_max(R_SUB_K(chk, st, R_NEG_K(chk, st, pos->y), m->bottom_onset_m), R_ZERO);
    real_t fb = R_MUL_K(chk, st, m->drv.bottom_k[c], past);
    fv = m->on.contact ? R_ADD_K(chk, st, fv, fb) : R_ZERO;
    d->work.bottom_force[c] = m->on.contact ? fb : R_ZERO;
    d->in_contact[c] = (m->on.contact && (z > R_ZERO)) ? 1 : 0;
    *z_out = z;
    *zd_out = zd;
    return fv;
}

/* The horizontal force of contact point c: the mat's horizontal element
 * stretched from the point's anchor, held at the friction limit mu fv (the
 * point then slides: at stage 0 the anchor is pulled in by the same ratio).
 * At stage 0 an unloaded point drags its anchor along, so it touches down
 * with zero horizontal deformation; the anchor then stays fixed through the
 * step's stages, and the energy its move takes from the element is booked
 * (book_reanchor). */
CONTACT_STEP real_t contact_horizontal_k(const gm_model *m, gm_data *d, int32_t c, const gm_vec *pos,
                                         const gm_vec *vel, real_t fv, int chk)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    real_t x_before = R_SUB_K(chk, st, pos->x, d->anchor_x_m[c]);
    real_t fh;
    real_t limit;
    real_t afh;
    int slip;
    if (d->stage == 0 && !d->in_contact[c]) {
        d->anchor_x_m[c] = pos->x;
    }
    /* evaluated whether or not the point touches, so the step's cost
     * does not depend on the contact state */
    fh = R_MUL_K(chk, st, m->contact[c].horiz_share,
                 mat_horiz_force_k(st, &m->mat_h, R_SUB_K(chk, st, pos->x, d->anchor_x_m[c]), vel->x, chk));
    fh = d->in_contact[c] ? fh : R_ZERO;
    limit = R_MUL_K(chk, st, m->friction_coeff, fv);
    afh = (fh < R_ZERO) ? R_NEG_K(chk, st, fh) : fh;
    slip = (afh > limit);
    fh = slip ? ((fh < R_ZERO) ? R_NEG_K(chk, st, limit) : limit) : fh;
    if (d->stage == 0) {
        /* the anchor moves at stage 0 only, so the ratio is needed there only
         * (work.slip_ratio: stage 0's) */
        real_t ratio = r_div(st, limit, r_max(afh, RC(1e-6)));
        real_t xrel = R_SUB_K(chk, st, pos->x, d->anchor_x_m[c]);
        w->slip_ratio[c] = slip ? ratio : R_ONE;
        if (slip) {
            d->anchor_x_m[c] = R_SUB_K(chk, st, pos->x, R_MUL_K(chk, st, xrel, ratio));
            d->flags |= GM_F_SLIP;
        }
        book_reanchor(st, m, w, c, x_before, R_SUB_K(chk, st, pos->x, d->anchor_x_m[c]));
    }
    return fh;
}

/* The column's springs below the top one (each layer on the one below it)
 * and the passive power of their dampers and clamps, -(f - k z+) zd; the top
 * spring carries fv less what the dense foam passes straight to the floor. */
CONTACT_STEP void column_springs_k(const gm_model *m, gm_data *d, int32_t c, real_t fv, int chk)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    const mat_vert *col = &m->mat_col[c];
    int32_t top = m->mat.n_springs - 1;
    real_t below = R_ZERO;
    real_t below_v = R_ZERO;
    int32_t i;
    LM_UNROLL
    for (i = 0; i < MAT_MAX_SPRINGS; ++i) {
        if ((i < top) && (i < MAT_MAX_MASSES)) { /* (top <= MAT_MAX_MASSES; the second test tells the compiler) */
            real_t zd_i = R_SUB_K(chk, st, d->mat[c].vel_mps[i], below_v);
            real_t f_el = R_MUL_K(chk, st, col->spring[i].stiffness_n_per_m,
                                  r_max(R_SUB_K(chk, st, d->mat[c].disp_m[i], below), R_ZERO));
            w->layer_z[c][i] = R_SUB_K(chk, st, d->mat[c].disp_m[i], below);
            w->spring_force[c][i] = mat_spring_force_k(st, &col->spring[i], w->layer_z[c][i], zd_i, chk);
            w->power_passive_w =
                r_sub(st, w->power_passive_w, R_MUL_K(chk, st, R_SUB_K(chk, st, w->spring_force[c][i], f_el), zd_i));
            below = d->mat[c].disp_m[i];
            below_v = d->mat[c].vel_mps[i];
        } else {
            w->layer_z[c][i] = R_ZERO; /* the top spring: contact_z */
            w->spring_force[c][i] = (i == top) ? R_SUB_K(chk, st, fv, w->bottom_force[c]) : R_ZERO;
        }
    }
}

/* the layers: pushed down by the spring above, up by the one below
 * (mat_vert_layer_accel with the masses' reciprocals) */
CONTACT_STEP void layer_accels_k(const gm_model *m, gm_data *d, int32_t c, int chk)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    int32_t n = m->mat.n_springs;
    int32_t i;
    LM_UNROLL
    for (i = 0; i < MAT_MAX_MASSES; ++i) {
        w->layer_acc[c][i] =
            (i < n - 1) ? R_ADD_K(chk, st,
                                  R_MUL_K(chk, st, R_SUB_K(chk, st, w->spring_force[c][i + 1], w->spring_force[c][i]),
                                          m->drv.inv_layer_mass[c][i]),
                                  m->gravity_mps2)
                        : R_ZERO;
    }
}

/* the point's forces, column and layers (after its geometry) */
CONTACT_STEP void contact_forces_k(const gm_model *m, gm_data *d, int32_t c, gm_vec pos, gm_vec vel, gm_vec arm,
                                   int chk)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    const gm_contact_params *cp = &m->contact[c];
    real_t z;
    real_t zd;
    real_t fv;
    real_t fh;
    fv = contact_vertical_k(m, d, c, &pos, &vel, &z, &zd, chk);
    fh = contact_horizontal_k(m, d, c, &pos, &vel, fv, chk);
    w->power_passive_w =
        r_add(st, w->power_passive_w,
              contact_power_k(st, m, c, fh, R_SUB_K(chk, st, pos.x, d->anchor_x_m[c]), vel.x,
                              R_SUB_K(chk, st, fv, w->bottom_force[c]), z, zd, chk));
    w->contact_pos[c] = pos;
    w->contact_vel[c] = vel;
    w->contact_z[c] = z;
    w->contact_xrel[c] = d->in_contact[c] ? R_SUB_K(chk, st, pos.x, d->anchor_x_m[c]) : R_ZERO;
    w->contact_force[c] = v2(fh, fv);
    gm_apply_point_force(st, m, d, cp->body, arm, w->contact_force[c]);
    column_springs_k(m, d, c, fv, chk);
    layer_accels_k(m, d, c, chk);
}

CONTACT_STEP void point_world_k(num_status *st, const gm_data *d, int32_t k, const gm_point *p, gm_vec *pos,
                                gm_vec *vel, gm_vec *arm, int chk)
{
    const gm_work *w = &d->work;
    *arm = v_rot_k(st, w->cs[k], w->sn[k], p, chk);
    *pos = v_add_k(st, w->origin[k], *arm, chk);
    *vel = v_madd_perp_k(st, w->origin_vel[k], *arm, d->qd[2 + k], chk);
}

CONTACT_STEP void force_contact_k(const gm_model *m, gm_data *d, int guarded)
{
    num_status *st = &d->num;
    gm_work *w = &d->work;
    int32_t c;
    if (d->stage == 0) {
        w->reanchor_j = R_ZERO;
    }
    LM_UNROLL
    for (c = 0; c < GM_NC; ++c) {
        const gm_contact_params *cp = &m->contact[c];
        int32_t b = cp->body;
        gm_vec pos;
        gm_vec vel;
        gm_vec arm;
        int fast = guarded && m->drv.contact_fast[c];
        int box = fast && vec_within(w->origin[b], GM_BODY_BOX_POS_M) &&
                  vec_within(w->origin_vel[b], GM_BODY_BOX_VEL_MPS) && r_within(d->qd[2 + b], GM_BODY_BOX_RATE);
        if (box) {
            point_world_k(st, d, b, &cp->at, &pos, &vel, &arm, 0);
        } else {
            point_world_k(st, d, b, &cp->at, &pos, &vel, &arm, 1);
        }
        if (box) {
            int32_t i;
            box = r_within(pos.y, GM_CONTACT_BOX_Y_M) && vec_within(vel, GM_CONTACT_BOX_V_MPS) &&
                  r_within(d->anchor_x_m[c], GM_BODY_BOX_POS_M) &&
                  r_within(r_sub_b(st, pos.x, d->anchor_x_m[c]), GM_CONTACT_BOX_X_M); /* |.| <= 2 BP + A: no wrap */
            LM_UNROLL
            for (i = 0; i < MAT_MAX_MASSES; ++i) {
                box = box && r_within(d->mat[c].disp_m[i], GM_CONTACT_BOX_U_M) &&
                      r_within(d->mat[c].vel_mps[i], GM_CONTACT_BOX_UV_MPS);
            }
        }
        if (box) {
            contact_forces_k(m, d, c, pos, vel, arm, 0);
        } else {
            contact_forces_k(m, d, c, pos, vel, arm, 1);
        }
    }
}

void gm_force_contact(const gm_model *m, gm_data *d)
{
    force_contact_k(m, d, 1);
}

void gm_force_contact_checked(const gm_model *m, gm_data *d)
{
    force_contact_k(m, d, 0);
}

/* the range proof of contact point c's unchecked forms (the bounds of the
 * comment above, line for line): 1 if every bound is at most 2^28 */
int32_t gm_contact_box_derive(const gm_model *m, int32_t c)
{
    num_status scratch = { 0u, 0u };
    num_status *st = &scratch;
    const gm_contact_params *cp = &m->contact[c];
    const mat_vert *col = &m->mat_col[c];
    const mat_horiz *h = &m->mat_h;
    real_t worst = R_ZERO;
    real_t kk = R_ZERO;
    real_t rr = R_ZERO;
    real_t im = R_ZERO;
    real_t a = r_add(st, r_abs(st, cp->at.u_m), r_abs(st, cp->at.v_m));
    real_t h1 = r_abs(st, h->k1);
    real_t h2 = r_abs(st, h->k2);
    real_t h3 = r_abs(st, h->k3);
    real_t hd = r_abs(st, h->damping_ns_per_m2);
    real_t mu = r_abs(st, m->friction_coeff);
    real_t sh = r_abs(st, cp->horiz_share);
    real_t bx = GM_CONTACT_BOX_X_M;
    real_t z;
    real_t zd;
    real_t fs;
    real_t fb;
    real_t fv;
    real_t el;
    real_t fh;
    real_t fhl;
    real_t fc;
    real_t fl;
    real_t p;
    int32_t i;
    /* (mu >= 0 and the bottom stiffness >= 0 keep fv and the friction limit
     * >= 0, so a sliding point's ratio limit / |fh| is below 1) */
    int ok = !m->extra.series[c].on && (m->mat.n_springs >= 1) && (m->mat.n_springs <= MAT_MAX_SPRINGS) &&
             (m->friction_coeff >= R_ZERO) && (m->drv.bottom_k[c] >= R_ZERO);
    for (i = 0; i < MAT_MAX_SPRINGS; ++i) {
        kk = r_max(kk, r_abs(st, col->spring[i].stiffness_n_per_m));
        rr = r_max(rr, r_abs(st, col->spring[i].damping));
    }
    for (i = 0; i < MAT_MAX_MASSES; ++i) {
        im = r_max(im, r_abs(st, m->drv.inv_layer_mass[c][i]));
    }
    r_proof_keep(&worst, a);
    r_proof_keep(&worst, kk);
    r_proof_keep(&worst, rr);
    r_proof_keep(&worst, im);
    r_proof_keep(&worst, h1);
    r_proof_keep(&worst, h2);
    r_proof_keep(&worst, h3);
    r_proof_keep(&worst, hd);
    r_proof_keep(&worst, mu);
    r_proof_keep(&worst, sh);
    r_proof_keep(&worst, r_abs(st, m->drv.bottom_k[c]));
    r_proof_keep(&worst, r_abs(st, m->bottom_onset_m));
    r_proof_keep(&worst, r_abs(st, m->gravity_mps2));
    /* geometry */
    r_proof_keep(&worst, r_add(st, GM_BODY_BOX_POS_M, a));
    r_proof_keep(&worst, r_mul(st, a, GM_BODY_BOX_RATE));
    r_proof_keep(&worst, r_add(st, GM_BODY_BOX_VEL_MPS, r_mul(st, a, GM_BODY_BOX_RATE)));
    r_proof_keep(&worst, r_add(st, r_mul_i(st, GM_BODY_BOX_POS_M, 2), a));
    /* vertical */
    z = r_proof_keep(&worst, r_add(st, GM_CONTACT_BOX_Y_M, GM_CONTACT_BOX_U_M));
    zd = r_proof_keep(&worst, r_add(st, GM_CONTACT_BOX_V_MPS, GM_CONTACT_BOX_UV_MPS));
    r_proof_keep(&worst, r_mul(st, kk, z));
    r_proof_keep(&worst, r_mul(st, z, zd));
    r_proof_keep(&worst, r_mul(st, rr, r_add(st, r_mul(st, z, zd), zd)));
    fs = r_proof_keep(&worst, r_add(st, r_mul(st, kk, z), r_mul(st, rr, r_add(st, r_mul(st, z, zd), zd))));
    r_proof_keep(&worst, r_add(st, GM_CONTACT_BOX_Y_M, r_abs(st, m->bottom_onset_m)));
    fb = r_proof_keep(&worst, r_mul(st, r_abs(st, m->drv.bottom_k[c]), r_add(st, GM_CONTACT_BOX_Y_M, r_abs(st, m->bottom_onset_m))));
    fv = r_proof_keep(&worst, r_add(st, fs, fb));
    /* horizontal */
    r_proof_keep(&worst, r_mul(st, GM_CONTACT_BOX_V_MPS, bx));
    r_proof_keep(&worst, r_mul(st, hd, r_mul(st, GM_CONTACT_BOX_V_MPS, bx)));
    r_proof_keep(&worst, r_mul(st, h3, bx));
    r_proof_keep(&worst, r_add(st, r_mul(st, h3, bx), h2));
    r_proof_keep(&worst, r_mul(st, r_add(st, r_mul(st, h3, bx), h2), bx));
    p = r_proof_keep(&worst, r_add(st, r_mul(st, r_add(st, r_mul(st, h3, bx), h2), bx), h1));
    r_proof_keep(&worst, r_mul(st, p, bx));
    el = r_proof_keep(&worst, r_mul(st, r_mul(st, p, bx), bx));
    el = r_max(el, r_proof_keep(&worst, r_mul(st, h1, bx)));
    r_proof_keep(&worst, r_mul(st, h2, bx));
    r_proof_keep(&worst, r_mul(st, r_mul(st, h2, bx), bx));
    el = r_max(el, r_proof_keep(&worst, r_add(st, r_mul(st, h1, bx), r_mul(st, r_mul(st, r_mul(st, h2, bx), bx), bx))));
    fh = r_proof_keep(&worst, r_mul(st, sh, r_proof_keep(&worst, r_add(st, el, r_mul(st, hd, r_mul(st, GM_CONTACT_BOX_V_MPS, bx))))));
    fhl = r_proof_keep(&worst, r_max(fh, r_proof_keep(&worst, r_mul(st, mu, fv))));
    r_proof_keep(&worst, r_add(st, r_add(st, GM_BODY_BOX_POS_M, a), bx));
    /* power */
    r_proof_keep(&worst, r_mul_i(st, fhl, 2));
    r_proof_keep(&worst, r_mul(st, r_mul_i(st, fhl, 2), GM_CONTACT_BOX_V_MPS));
    r_proof_keep(&worst, r_add(st, fv, fb));
    r_proof_keep(&worst, r_add(st, r_add(st, fv, fb), r_mul(st, kk, z)));
    r_proof_keep(&worst, r_mul(st, r_add(st, r_add(st, fv, fb), r_mul(st, kk, z)), zd));
    r_proof_keep(&worst, r_add(st, r_mul(st, r_mul_i(st, fhl, 2), GM_CONTACT_BOX_V_MPS),
                         r_mul(st, r_add(st, r_add(st, fv, fb), r_mul(st, kk, z)), zd)));
    /* column springs and layers */
    r_proof_keep(&worst, r_mul_i(st, GM_CONTACT_BOX_UV_MPS, 2));
    r_proof_keep(&worst, r_mul_i(st, GM_CONTACT_BOX_U_M, 2));
    r_proof_keep(&worst, r_mul(st, kk, r_mul_i(st, GM_CONTACT_BOX_U_M, 2)));
    r_proof_keep(&worst, r_mul(st, r_mul_i(st, GM_CONTACT_BOX_U_M, 2), r_mul_i(st, GM_CONTACT_BOX_UV_MPS, 2)));
    fc = r_proof_keep(&worst, r_add(st, r_mul(st, kk, r_mul_i(st, GM_CONTACT_BOX_U_M, 2)),
                              r_mul(st, rr, r_add(st, r_mul(st, r_mul_i(st, GM_CONTACT_BOX_U_M, 2),
                                                                r_mul_i(st, GM_CONTACT_BOX_UV_MPS, 2)),
                                                  r_mul_i(st, GM_CONTACT_BOX_UV_MPS, 2)))));
    r_proof_keep(&worst, r_add(st, fc, r_mul(st, kk, r_mul_i(st, GM_CONTACT_BOX_U_M, 2))));
    r_proof_keep(&worst, r_mul(st, r_add(st, fc, r_mul(st, kk, r_mul_i(st, GM_CONTACT_BOX_U_M, 2))),
                         r_mul_i(st, GM_CONTACT_BOX_UV_MPS, 2)));
    fl = r_proof_keep(&worst, r_max(fc, r_add(st, fv, fb)));
    r_proof_keep(&worst, r_mul_i(st, fl, 2));
    r_proof_keep(&worst, r_mul(st, r_mul_i(st, fl, 2), im));
    r_proof_keep(&worst, r_add(st, r_mul(st, r_mul_i(st, fl, 2), im), r_abs(st, m->gravity_mps2)));
    return (ok && r_proof_holds(&scratch, worst)) ? 1 : 0;
}
