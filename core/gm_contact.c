/*
 * gm_contact.c — the foot–mat contact: the points' vertical columns and
 * horizontal element, the mat layers' chain and accelerations, the anchors;
 * a guarded body.
 *
 * Each adds its generalised forces to work->force (skeleton) and books the
 * power of what it does that is not elastic or gravitational (gm_forces.h).
 */
#include "gm_forces.h"

#include "gm_body.h"
#include "gm_extra_forces.h"
#include "mat.h"
#include "vec2.h"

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
        int box = fast && v_within(w->origin[b], GM_BODY_BOX_POS_M) &&
                  v_within(w->origin_vel[b], GM_BODY_BOX_VEL_MPS) && r_within(d->qd[2 + b], GM_BODY_BOX_RATE);
        if (box) {
            point_world_k(st, d, b, &cp->at, &pos, &vel, &arm, 0);
        } else {
            point_world_k(st, d, b, &cp->at, &pos, &vel, &arm, 1);
        }
        if (box) {
            int32_t i;
            box = r_within(pos.y, GM_CONTACT_BOX_Y_M) && v_within(vel, GM_CONTACT_BOX_V_MPS) &&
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
