/*
 * gm_wobble.c — the wobbling masses: two springs each on its bone (§4.2.9),
 * the masses' accelerations; a guarded body.
 *
 * Each adds its generalised forces to work->force (skeleton) and books the
 * power of what it does that is not elastic or gravitational (gm_forces.h).
 */
#include "gm_forces.h"

#include "gm_body.h"
#include "vec2.h"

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
        geo_box = guarded && m->drv.wob_fast[i] && v_within(pos, GM_WOB_BOX_POS_M) && v_within(vel, GM_WOB_BOX_VEL_MPS) &&
                  r_within(rate, GM_WOB_BOX_RATE) && v_within(w->origin[b], GM_WOB_BOX_POS_M) &&
                  v_within(w->origin_vel[b], GM_WOB_BOX_VEL_MPS) && r_within(d->qd[2 + b], GM_WOB_BOX_RATE);
        if (geo_box) {
            wob_geometry_k(st, m, d, i, c, s, pos, vel, rate, end, 0);
        } else {
            wob_geometry_k(st, m, d, i, c, s, pos, vel, rate, end, 1);
        }
        if (geo_box && v_within(end[0].delta, GM_WOB_BOX_D_M) && v_within(end[1].delta, GM_WOB_BOX_D_M) &&
            v_within(end[0].delta_v, GM_WOB_BOX_DV_MPS) && v_within(end[1].delta_v, GM_WOB_BOX_DV_MPS)) {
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
