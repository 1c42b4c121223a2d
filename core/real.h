/*
 * real.h — the model's number type, chosen at build time.
 *
 * The model sources are written once against real_t and the r_* operations
 * below. The product builds them in fixed point (Q32.32, core/fx.h); the
 * reference builds the very same sources with LM_REAL_DOUBLE defined, so any
 * difference between the two is quantisation, not algorithm.
 *
 * Every r_* operation takes the caller's num_status (held in the model's
 * mutable data). In fixed point it records saturation, division by zero
 * and sqrt domain errors (sticky bits, see fx.h). In double it records
 * division by zero and sqrt of a negative value, and — so the reference
 * shows where the fixed build would have saturated — any result whose
 * magnitude exceeds the Q32.32 range (FX_F_*_OVF).
 *
 * Public core functions are renamed per number type with LM_NS() so both
 * builds can be linked into one host program (suffix _q or _d).
 */
#ifndef LM_REAL_H
#define LM_REAL_H

#include <stdint.h>
#include "fx.h"

typedef fx_status num_status;

#if defined(LM_REAL_DOUBLE)

#include <math.h>

typedef double real_t;
#define LM_NS(name) name##_d
#define LM_NUMBER_NAME "double"
#define RC(x) ((real_t)(x))
#define R_MAX_VALUE 2147483647.99999999976716935634613037109375
#define R_ZERO 0.0
#define R_ONE 1.0

/* Out of the Q32.32 range (|v| > FX_MAX / 2^32 = 2^31 - 2^-32), or NaN:
 * the test of every checked operation. No double lies strictly between
 * 2^31 - 2^-32 and 2^31 (their spacing there is 2^-22), so the test is
 * !(|v| < 2^31). (The literal R_MAX_VALUE rounds to 2^31 itself, so the
 * former test, |v| <= R_MAX_VALUE, let +-2^31 pass, which the fixed build
 * would have saturated: it now flags them too.) On x86-64 the test is one
 * truncating conversion to int32, which gives INT32_MIN exactly for
 * v <= -2^31, v >= 2^31 and NaN (the "integer indefinite" of an
 * out-of-range conversion, or -2^31 itself), and a compare whose overflow
 * flag says "INT32_MIN": three instructions for the two compares and
 * branches of the C form, which other hosts run. Same answer for every v
 * (tests/test_real_d.c). */
static inline int r_out_of_range(real_t v)
{
#if defined(__GNUC__) && defined(__x86_64__) && (defined(__clang__) || (__GNUC__ >= 6))
    int32_t t;
    int o;
    __asm__("cvttsd2si %[v], %[t]\n\tcmpl $1, %[t]" : [t] "=r"(t), "=@cco"(o) : [v] "x"(v));
    (void)t;
    return o;
#else
    /* written so that NaN (which compares false) is flagged too */
    return !((v < 2147483648.0) && (v > -2147483648.0));
#endif
}

static inline real_t r_check(num_status *st, real_t v, uint32_t bit)
{
    if (r_out_of_range(v)) {
        st->flags |= bit;
        if (st->events != UINT32_MAX) {
            st->events++;
        }
    }
    return v;
}
static inline real_t r_add(num_status *st, real_t a, real_t b) { return r_check(st, a + b, FX_F_ADD_OVF); }
static inline real_t r_sub(num_status *st, real_t a, real_t b) { return r_check(st, a - b, FX_F_ADD_OVF); }
static inline real_t r_neg(num_status *st, real_t a) { (void)st; return -a; }
static inline real_t r_abs(num_status *st, real_t a) { (void)st; return (a < 0.0) ? -a : a; }
static inline real_t r_mul(num_status *st, real_t a, real_t b) { return r_check(st, a * b, FX_F_MUL_OVF); }
static inline real_t r_mul_i(num_status *st, real_t a, int32_t k) { return r_check(st, a * (double)k, FX_F_MUL_OVF); }
/* 2 a, as r_mul_i(st, a, 2) (fixed point: inline) */
static inline real_t r_twice(num_status *st, real_t a) { return r_mul_i(st, a, 2); }
/* a b + c d, a b - c d (each product and the result checked, as the
 * composite of r_mul and r_add / r_sub; with the three-instruction check
 * a once-checked form measured more instructions, issue 14) */
static inline real_t r_dot2(num_status *st, real_t a, real_t b, real_t c, real_t d)
{
    return r_check(st, r_check(st, a * b, FX_F_MUL_OVF) + r_check(st, c * d, FX_F_MUL_OVF), FX_F_ADD_OVF);
}
static inline real_t r_crs2(num_status *st, real_t a, real_t b, real_t c, real_t d)
{
    return r_check(st, r_check(st, a * b, FX_F_MUL_OVF) - r_check(st, c * d, FX_F_MUL_OVF), FX_F_ADD_OVF);
}
/* a u with |u| <= 1: never beyond |a|, so no check */
static inline real_t r_mul_unit(num_status *st, real_t a, real_t u) { (void)st; return a * u; }
/* a + b, a - b where the caller has shown |a|, |b| < 2^30 (as the fixed
 * build, below): no check */
static inline real_t r_add_b(num_status *st, real_t a, real_t b) { (void)st; return a + b; }
static inline real_t r_sub_b(num_status *st, real_t a, real_t b) { (void)st; return a - b; }
/* a b, -a where the caller has shown |a b| < 2^30 (|a| < 2^30): no check */
static inline real_t r_mul_b(num_status *st, real_t a, real_t b) { (void)st; return a * b; }
static inline real_t r_neg_b(num_status *st, real_t a) { (void)st; return -a; }
static inline real_t r_div(num_status *st, real_t a, real_t b)
{
    if (b == 0.0) {
        st->flags |= FX_F_DIV_ZERO;
        if (st->events != UINT32_MAX) {
            st->events++;
        }
        return (a > 0.0) ? R_MAX_VALUE : ((a < 0.0) ? -R_MAX_VALUE : 0.0);
    }
    return r_check(st, a / b, FX_F_DIV_OVF);
}
static inline real_t r_sqrt(num_status *st, real_t a)
{
    if (a < 0.0) {
        st->flags |= FX_F_DOMAIN;
        if (st->events != UINT32_MAX) {
            st->events++;
        }
        return 0.0;
    }
    return sqrt(a);
}
/* sin and cos in double by what was the fixed build's algorithm until issue
 * 14's ninth pass (fx_sincos, fx.c, now starts from a table of sin and cos
 * of j/64 instead; a table was not tried here). Each build's sin and cos
 * are its own type's best (the fixed one correctly rounded but near ties
 * within pi/4, this one within a few units of double's last place), so
 * the model around them is the same algorithm in both. This replaced
 * libm's sin and cos (issue 14, sixth pass), which cost about 170 x86
 * instructions a pair against about 45 here: the nearest quadrant
 * k = round(a 2/pi) (by the 1.5 2^52 shifter: exact for |a 2/pi| < 2^51),
 * r = a - k pi/2 with pi/2 in two parts (fdlibm's PIO2_1, 33 bits, and its
 * tail: k PIO2_1 is exact for |k| < 2^20, i.e. |a| < 1.6e6 rad, beyond
 * which r loses about a bit for each doubling of k; the model's angles are
 * below 10^2), then Taylor polynomials in r^2 for |r| <= pi/4, to r^15 and
 * r^16 (the first terms left out are below 5e-17 and 2e-18), Horner from
 * the smallest term, and the quadrant's swap and signs. Against libm: at
 * most a few units in the last place (tests/test_real_d.c). No FMA
 * contraction: -std=c99 sets -ffp-contract=off. */
static inline void r_sincos(num_status *st, real_t a, real_t *s, real_t *c)
{
    static const double sin_c[7] = { -1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0, 1.0 / 362880.0,
                                      -1.0 / 39916800.0, 1.0 / 6227020800.0, -1.0 / 1307674368000.0 };
    static const double cos_c[8] = { -0.5, 1.0 / 24.0, -1.0 / 720.0, 1.0 / 40320.0, -1.0 / 3628800.0,
                                      1.0 / 479001600.0, -1.0 / 87178291200.0, 1.0 / 20922789888000.0 };
    const double shifter = 6755399441055744.0; /* 1.5 2^52 */
    double kd = (a * 0.63661977236758134308 + shifter) - shifter;
    double r = (a - kd * 1.57079632673412561417e+00) - kd * 6.07710050650619224932e-11;
    double r2 = r * r;
    double ps = sin_c[6];
    double pc = cos_c[7];
    double sn;
    double cs;
    int i;
    (void)st;
    for (i = 5; i >= 0; --i) {
        ps = sin_c[i] + r2 * ps;
    }
    for (i = 6; i >= 0; --i) {
        pc = cos_c[i] + r2 * pc;
    }
    sn = r + r * (r2 * ps);
    cs = 1.0 + r2 * pc;
    switch ((unsigned)((int64_t)kd & 3)) {
    case 0u:
        *s = sn;
        *c = cs;
        break;
    case 1u:
        *s = cs;
        *c = -sn;
        break;
    case 2u:
        *s = -sn;
        *c = -cs;
        break;
    default:
        *s = -cs;
        *c = sn;
        break;
    }
}
static inline real_t r_from_int(int32_t i) { return (real_t)i; }
/* Host-only conversions (the double build is host-only anyway). */
static inline real_t r_from_double(double x) { return x; }
static inline double r_to_double(real_t x) { return x; }

#else /* fixed point */

typedef fx_t real_t;
#define LM_NS(name) name##_q
#define LM_NUMBER_NAME "fixed"
#define RC(x) FX_CONST(x)
#define R_ZERO ((fx_t)0)
#define R_ONE FX_ONE

static inline real_t r_add(num_status *st, real_t a, real_t b) { return fx_add(st, a, b); }
static inline real_t r_sub(num_status *st, real_t a, real_t b) { return fx_sub(st, a, b); }
static inline real_t r_neg(num_status *st, real_t a) { return fx_neg(st, a); }
static inline real_t r_abs(num_status *st, real_t a) { return fx_abs(st, a); }
static inline real_t r_mul(num_status *st, real_t a, real_t b) { return fx_mul(st, a, b); }
static inline real_t r_mul_i(num_status *st, real_t a, int32_t k) { return fx_mul_int(st, a, k); }
static inline real_t r_twice(num_status *st, real_t a) { return fx_twice(st, a); }
static inline real_t r_dot2(num_status *st, real_t a, real_t b, real_t c, real_t d) { return fx_mul_add2(st, a, b, c, d); }
static inline real_t r_crs2(num_status *st, real_t a, real_t b, real_t c, real_t d) { return fx_mul_sub2(st, a, b, c, d); }
static inline real_t r_mul_unit(num_status *st, real_t a, real_t u) { return fx_mul_unit(st, a, u); }
/* a + b, a - b for operands the caller has shown to be below 2^30 in
 * magnitude (say where, with the bound and why, at the use): the result is
 * below 2^31 (raw 2^63), so it can neither overflow nor reach INT64_MIN,
 * and the plain sum is fx_add's result without its test */
static inline real_t r_add_b(num_status *st, real_t a, real_t b)
{
    (void)st;
    return (fx_t)((uint64_t)a + (uint64_t)b);
}
static inline real_t r_sub_b(num_status *st, real_t a, real_t b)
{
    (void)st;
    return (fx_t)((uint64_t)a - (uint64_t)b);
}
/* a b where the caller has shown |a b| < 2^30 - 1 (say where, with the
 * bound, at the use): fx_mul's fast path without its test, which could not
 * fire (its h, the rounded-down integer part, lies in [-2^30, 2^30)), so
 * the value is fx_mul's bit for bit and no flag is lost; -a for |a| < 2^30
 * (never INT64_MIN) */
static inline real_t r_mul_b(num_status *st, real_t a, real_t b)
{
    uint64_t h;
    (void)st;
    return fx_mul_fast_q(a, b, &h);
}
static inline real_t r_neg_b(num_status *st, real_t a)
{
    (void)st;
    return (fx_t)(0u - (uint64_t)a);
}
static inline real_t r_div(num_status *st, real_t a, real_t b) { return fx_div(st, a, b); }
static inline real_t r_sqrt(num_status *st, real_t a) { return fx_sqrt(st, a); }
static inline void r_sincos(num_status *st, real_t a, real_t *s, real_t *c) { fx_sincos(st, a, s, c); }
static inline real_t r_from_int(int32_t i) { return fx_from_int(i); }

#if !defined(LM_FREESTANDING)
/* Host-only conversions, used at the edge (parsing data, printing). The
 * freestanding target never sees a double. */
static inline real_t r_from_double(double x)
{
    double s = x * 4294967296.0;
    if (s >= 9223372036854775807.0) {
        return FX_MAX;
    }
    if (s <= -9223372036854775807.0) {
        return FX_MIN_SAT;
    }
    return (fx_t)((s >= 0.0) ? (s + 0.5) : (s - 0.5));
}
static inline double r_to_double(real_t x) { return (double)x / 4294967296.0; }
#endif

#endif /* LM_REAL_DOUBLE */

/* LM_UNROLL before a loop with a small constant bound: GCC (>= 8) on the
 * host unrolls it fully, which removes its index arithmetic and branches
 * (measured in core/README.md, "Cost of a step"). Not on the Cortex-M,
 * where the copies of the inline 64-bit arithmetic overflow the 256 KiB
 * code budget for a 1 % gain; other compilers ignore it.
 * LM_UNROLL_EVERYWHERE: the same, on the Cortex-M too, for the few loops
 * whose copies pay there for their code (issue 14, eighth pass: two loops
 * of linsolve.c, -2 008 instructions a model-3 step on the M4 for 4 856
 * bytes; core/README.md, "Cost of a step"). */
#if defined(__GNUC__) && !defined(__clang__) && (__GNUC__ >= 8)
#define LM_UNROLL_EVERYWHERE _Pragma("GCC unroll 16")
#else
#define LM_UNROLL_EVERYWHERE
#endif
#if defined(__arm__)
#define LM_UNROLL
#else
#define LM_UNROLL LM_UNROLL_EVERYWHERE
#endif

/* Guarded bodies (issue 14, third pass; core/README.md "Cost of a step"):
 * a function whose every intermediate is bounded once its inputs lie in a
 * stated box is written ONCE as a static inline body taking a
 * compile-time-constant `chk`; the caller tests the inputs against the box
 * and runs the body with chk = 0 (unchecked: the _b forms above) inside
 * it, with chk = 1 (every operation checked, the r_* forms) outside. Inside
 * the box no checked operation could saturate or be flagged (the proof of
 * every intermediate's bound is written at the body), so both forms give
 * the same bits, flags and events there, in either number type; the tests
 * plant inputs at and beyond the box's edges and compare with chk = 1. */
#define R_ADD_K(chk, st, a, b) ((chk) ? r_add((st), (a), (b)) : r_add_b((st), (a), (b)))
#define R_SUB_K(chk, st, a, b) ((chk) ? r_sub((st), (a), (b)) : r_sub_b((st), (a), (b)))
#define R_MUL_K(chk, st, a, b) ((chk) ? r_mul((st), (a), (b)) : r_mul_b((st), (a), (b)))
#define R_NEG_K(chk, st, a) ((chk) ? r_neg((st), (a)) : r_neg_b((st), (a)))
#define R_DOT2_K(chk, st, a, b, c, d) \
    ((chk) ? r_dot2((st), (a), (b), (c), (d)) : r_add_b((st), r_mul_b((st), (a), (b)), r_mul_b((st), (c), (d))))
#define R_CRS2_K(chk, st, a, b, c, d) \
    ((chk) ? r_crs2((st), (a), (b), (c), (d)) : r_sub_b((st), r_mul_b((st), (a), (b)), r_mul_b((st), (c), (d))))
/* |v| <= bound (0 <= bound < 2^30): the box test of a guarded body's
 * input, one compare in each type (issue 14, seventh pass; it was
 * v <= bound && v >= -bound, two compares and two branches, about 1000
 * tests a model-3 step). Double: |v| is v with the sign bit cleared, and
 * NaN fails the compare as it failed both before. Fixed: u = v + bound
 * (mod 2^64) is at most 2 bound exactly when -bound <= v <= bound: for v
 * in that range 0 <= u <= 2 bound < 2^63 with no wrap; for v > bound,
 * bound < v + bound < 2^63 + 2^62 < 2^64, no wrap, and u > 2 bound; for
 * v < -bound, v + bound is negative and at least -2^63, so u = 2^64 +
 * v + bound >= 2^63 > 2 bound. Same answer as the two compares for every
 * v (tests/test_real_d.c, tests/test_fx.c). */
#if defined(LM_REAL_DOUBLE)
static inline int r_within(real_t v, real_t bound) { return fabs(v) <= bound; }
#else
static inline int r_within(real_t v, real_t bound)
{
    return ((uint64_t)v + (uint64_t)bound) <= ((uint64_t)bound << 1);
}
#endif
/* The range proofs (the *_box_derive functions): every bound of a body is
 * at most R_PROOF_LIMIT = 2^28, a quarter of what the unchecked forms
 * need, which covers their rounding. r_proof_keep keeps the running
 * maximum and returns b; r_proof_holds: no bound overflowed while it was
 * computed (checked arithmetic into st) and the largest is within it. */
#define R_PROOF_LIMIT RC(268435456.0)
static inline real_t r_proof_keep(real_t *worst, real_t b)
{
    *worst = (b > *worst) ? b : *worst;
    return b;
}
static inline int32_t r_proof_holds(const num_status *st, real_t worst)
{
    return ((st->flags == 0u) && (worst <= R_PROOF_LIMIT)) ? 1 : 0;
}

/* A vector's box in one test (issue 14, fourth pass; the Runge-Kutta
 * update, gm_step.c): r_vbox_take folds each element v into a summary m
 * (from R_VBOX_EMPTY), r_vbox_2p25(m) says every v taken has |v| <= 2^25.
 * Fixed: m is the OR of the raw (uint64) v + 2^57, which lies in [0, 2^58)
 * exactly when v is in [-2^57, 2^57) raw, i.e. [-2^25, 2^25) (for
 * v >= 2^57 the offset sum has one of bits 58..62 set, for v < -2^57 bit
 * 63: the addition wraps only for v < -2^57); the OR of values has bits
 * 58..63 clear iff each has, so one shift and compare tests them all, and
 * the loop is two operations per element with no branch. Double: m is the
 * sum of |v|; each rounded partial sum of non-negative terms is at least
 * each of its terms (rounding is monotone and the larger term is
 * representable), NaN and infinities stay in it and fail the compare, so
 * m <= 2^25 implies |v| <= 2^25 for every v taken. */
#if defined(LM_REAL_DOUBLE)
typedef double r_vbox;
#define R_VBOX_EMPTY 0.0
/* (fabs: an AND with the sign mask; it was (v < 0) ? -v : v, a compare
 * and a blend, which differs from it only for v = -0, where m + -0 and
 * m + 0 are the same for every m >= +0, and NaN stays NaN in both) */
static inline r_vbox r_vbox_take(r_vbox m, real_t v) { return m + fabs(v); }
static inline int r_vbox_2p25(r_vbox m) { return m <= 33554432.0; }
/* A box of 2^e (0 <= e <= 28, a constant) tested element by element:
 * r_vbox_e is the largest bit pattern of |v| taken (sign cleared; for
 * non-negative doubles the patterns order as the values, and NaN and the
 * infinities lie above every finite one), so |v| <= 2^e for every v taken
 * iff it is at most 2^e's pattern, (1023 + e) 2^52. */
typedef uint64_t r_vbox_e;
#define R_VBOX_E_EMPTY ((r_vbox_e)0)
static inline r_vbox_e r_vbox_take_e(r_vbox_e m, real_t v, int e)
{
    union {
        double d;
        uint64_t u;
    } x;
    (void)e;
    x.d = v;
    x.u &= ~((uint64_t)1 << 63);
    return (x.u > m) ? x.u : m;
}
static inline int r_vbox_within_e(r_vbox_e m, int e) { return m <= ((uint64_t)(1023 + e) << 52); }
/* A small group's box of 2^e (0 <= e <= 28, a constant; issue 14, sixth
 * pass, the floating-base solve, linsolve.c) in the cheapest form of each
 * type. Double: the sum of |v| (an abs and an add per element, as r_vbox);
 * each rounded partial sum of non-negative terms is at least each of its
 * terms, and NaN and the infinities stay in it and fail the compare, so a
 * sum <= 2^e implies |v| <= 2^e for every v taken (stricter than element
 * by element: a group whose sum passes 2^e runs checked, the same bits).
 * Fixed: r_vbox_e's OR, element by element. */
typedef double r_gbox;
#define R_GBOX_EMPTY 0.0
static inline r_gbox r_gbox_take(r_gbox m, real_t v, int e)
{
    (void)e;
    return m + fabs(v); /* (an AND with the sign mask, no branch) */
}
static inline int r_gbox_within(r_gbox m, int e) { return m <= (double)((int32_t)1 << e); }
#else
typedef uint64_t r_vbox;
#define R_VBOX_EMPTY ((r_vbox)0)
static inline r_vbox r_vbox_take(r_vbox m, real_t v) { return m | ((uint64_t)v + ((uint64_t)1 << 57)); }
static inline int r_vbox_2p25(r_vbox m) { return (m >> 58) == 0u; }
/* the same for a box of 2^e (0 <= e <= 28, a constant): v in [-2^e, 2^e)
 * (the double build tests it element by element too, r_vbox_e above) */
typedef uint64_t r_vbox_e;
#define R_VBOX_E_EMPTY ((r_vbox_e)0)
static inline r_vbox_e r_vbox_take_e(r_vbox_e m, real_t v, int e) { return m | ((uint64_t)v + ((uint64_t)1 << (32 + e))); }
static inline int r_vbox_within_e(r_vbox_e m, int e) { return (m >> (33 + e)) == 0u; }
/* the group box (see the double build's): v in [-2^e, 2^e) for every v taken */
typedef r_vbox_e r_gbox;
#define R_GBOX_EMPTY R_VBOX_E_EMPTY
static inline r_gbox r_gbox_take(r_gbox m, real_t v, int e) { return r_vbox_take_e(m, v, e); }
static inline int r_gbox_within(r_gbox m, int e) { return r_vbox_within_e(m, e); }
#endif

/* Shared helpers, written once for both number types. */
static inline real_t r_min(real_t a, real_t b) { return (a < b) ? a : b; }
static inline real_t r_max(real_t a, real_t b) { return (a > b) ? a : b; }
static inline real_t r_clamp(real_t v, real_t lo, real_t hi) { return r_min(r_max(v, lo), hi); }
static inline real_t r_sq(num_status *st, real_t a) { return r_mul(st, a, a); }
/* a*b + c */
static inline real_t r_madd(num_status *st, real_t a, real_t b, real_t c) { return r_add(st, r_mul(st, a, b), c); }

#endif
