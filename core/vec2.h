/*
 * vec2.h — planar vectors over real_t (see real.h for the numeric contract).
 */
#ifndef LM_VEC2_H
#define LM_VEC2_H

#include "gm_model.h"

/* the guarded bodies' vector helpers (the _k forms) always inline on the
 * Cortex-M: GCC -O3 there left several as calls, each returning its gm_vec
 * through memory (issue 14, seventh pass: 1.7 % of an M4 step; measured
 * in core/README.md, "Cost of a step") */
#if defined(__GNUC__) && defined(__arm__)
#define VEC_K_INLINE static inline __attribute__((always_inline))
#else
#define VEC_K_INLINE static inline
#endif

static inline gm_vec v2(real_t x, real_t y)
{
    gm_vec r;
    r.x = x;
    r.y = y;
    return r;
}
static inline gm_vec v_add(num_status *st, gm_vec a, gm_vec b) { return v2(r_add(st, a.x, b.x), r_add(st, a.y, b.y)); }
static inline gm_vec v_sub(num_status *st, gm_vec a, gm_vec b) { return v2(r_sub(st, a.x, b.x), r_sub(st, a.y, b.y)); }
static inline gm_vec v_scale(num_status *st, gm_vec a, real_t k) { return v2(r_mul(st, a.x, k), r_mul(st, a.y, k)); }
/* a k for a constant |k| <= 1 (1/2, 1/4, 1/6...): unit multiplies (fx.h,
 * fx_mul_unit: |a k| <= |a|, no test) */
static inline gm_vec v_scale_unit(num_status *st, gm_vec a, real_t k)
{
    return v2(r_mul_unit(st, a.x, k), r_mul_unit(st, a.y, k));
}
static inline gm_vec v_neg(num_status *st, gm_vec a) { return v2(r_neg(st, a.x), r_neg(st, a.y)); }
/* the left normal, i.e. a rotated by +90° */
static inline gm_vec v_perp(num_status *st, gm_vec a) { return v2(r_neg(st, a.y), a.x); }
/* z component of a × b */
static inline real_t v_cross(num_status *st, gm_vec a, gm_vec b)
{
    return r_crs2(st, a.x, b.y, a.y, b.x);
}
static inline real_t v_dot(num_status *st, gm_vec a, gm_vec b)
{
    return r_dot2(st, a.x, b.x, a.y, b.y);
}
/* body-frame point (u along the axis, v along its normal) rotated to world
 * by c, s = cos, sin of the body's angle, from r_sincos: |c|, |s| <= 1
 * exactly (fx.h, fx_sincos; tested in tests/test_fx.c), so each product
 * is a unit multiply (|c u| <= |u|, no test, no overflow); the sum of the
 * two is checked as any sum (it is at most |u| + |v|). Same value as the
 * checked products. */
static inline gm_vec v_rot(num_status *st, real_t c, real_t s, const gm_point *p)
{
    return v2(r_sub(st, r_mul_unit(st, p->u_m, c), r_mul_unit(st, p->v_m, s)),
              r_add(st, r_mul_unit(st, p->u_m, s), r_mul_unit(st, p->v_m, c)));
}
/* a + w * k (scaled accumulate) */
static inline gm_vec v_madd(num_status *st, gm_vec a, gm_vec w, real_t k) { return v_add(st, a, v_scale(st, w, k)); }
/* a + perp(w) k = (a.x - w.y k, a.y + w.x k) and a - perp(w) k: the values
 * of v_madd(a, v_perp(w), k) and v_sub(a, v_scale(v_perp(w), k)) without
 * the negation (fx_mul is odd in each operand, f(-a, b) = -f(a, b) exactly,
 * and a + (-p) is a - p, saturation included; double likewise) */
static inline gm_vec v_madd_perp(num_status *st, gm_vec a, gm_vec w, real_t k)
{
    return v2(r_sub(st, a.x, r_mul(st, w.y, k)), r_add(st, a.y, r_mul(st, w.x, k)));
}
static inline gm_vec v_msub_perp(num_status *st, gm_vec a, gm_vec w, real_t k)
{
    return v2(r_add(st, a.x, r_mul(st, w.y, k)), r_sub(st, a.y, r_mul(st, w.x, k)));
}
/* the same for a unit vector e (|e.x|, |e.y| <= 1: cos and sin from
 * r_sincos): unit multiplies, the sums checked */
static inline gm_vec v_madd_unit(num_status *st, gm_vec a, gm_vec e, real_t k)
{
    return v_add(st, a, v2(r_mul_unit(st, k, e.x), r_mul_unit(st, k, e.y)));
}

/* The same operations in the chk form of a guarded body (real.h: R_*_K):
 * checked as above for chk = 1, unchecked for chk = 0 (only where the
 * body's range proof holds). */
VEC_K_INLINE gm_vec v_add_k(num_status *st, gm_vec a, gm_vec b, int chk)
{
    return v2(R_ADD_K(chk, st, a.x, b.x), R_ADD_K(chk, st, a.y, b.y));
}
VEC_K_INLINE gm_vec v_sub_k(num_status *st, gm_vec a, gm_vec b, int chk)
{
    return v2(R_SUB_K(chk, st, a.x, b.x), R_SUB_K(chk, st, a.y, b.y));
}
VEC_K_INLINE gm_vec v_scale_k(num_status *st, gm_vec a, real_t k, int chk)
{
    return v2(R_MUL_K(chk, st, a.x, k), R_MUL_K(chk, st, a.y, k));
}
VEC_K_INLINE gm_vec v_neg_k(num_status *st, gm_vec a, int chk) { return v2(R_NEG_K(chk, st, a.x), R_NEG_K(chk, st, a.y)); }
VEC_K_INLINE real_t v_cross_k(num_status *st, gm_vec a, gm_vec b, int chk)
{
    return R_CRS2_K(chk, st, a.x, b.y, a.y, b.x);
}
VEC_K_INLINE real_t v_dot_k(num_status *st, gm_vec a, gm_vec b, int chk)
{
    return R_DOT2_K(chk, st, a.x, b.x, a.y, b.y);
}
VEC_K_INLINE gm_vec v_rot_k(num_status *st, real_t c, real_t s, const gm_point *p, int chk)
{
    return v2(R_SUB_K(chk, st, r_mul_unit(st, p->u_m, c), r_mul_unit(st, p->v_m, s)),
              R_ADD_K(chk, st, r_mul_unit(st, p->u_m, s), r_mul_unit(st, p->v_m, c)));
}
VEC_K_INLINE gm_vec v_madd_perp_k(num_status *st, gm_vec a, gm_vec w, real_t k, int chk)
{
    return v2(R_SUB_K(chk, st, a.x, R_MUL_K(chk, st, w.y, k)), R_ADD_K(chk, st, a.y, R_MUL_K(chk, st, w.x, k)));
}
VEC_K_INLINE gm_vec v_msub_perp_k(num_status *st, gm_vec a, gm_vec w, real_t k, int chk)
{
    return v2(R_ADD_K(chk, st, a.x, R_MUL_K(chk, st, w.y, k)), R_SUB_K(chk, st, a.y, R_MUL_K(chk, st, w.x, k)));
}

/* |v.x|, |v.y| <= bound: a guarded body's box test on a vector (real.h r_within) */
static inline int v_within(gm_vec v, real_t bound) { return r_within(v.x, bound) && r_within(v.y, bound); }

#endif
