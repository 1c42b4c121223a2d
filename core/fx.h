/*
 * fx.h — Q32.32 signed fixed-point arithmetic for the landing core.
 *
 * Format: fx_t is int64_t holding value * 2^32.
 *   range       [-(2^63-1), 2^63-1] raw  =  about ±2.147e9 (±2^31)
 *   resolution  2^-32 ≈ 2.33e-10
 * Why Q32.32: the model's largest magnitudes are stiffnesses (2.3e8 N/m^3
 * for the trunk wobbling mass, 1e6 N/m for the mat) and intermediate
 * products such as k*z (1e6 N); its smallest meaningful quantities are the
 * toes' moment of inertia (1.15e-4 kg m^2, kept to 2e-6 relative) and
 * sub-micrometre displacements. Q32.32 holds both with margin; a Q16.16 or
 * Q48.16 split would lose one end. See docs in core/README.md.
 *
 * Overflow: nothing here wraps. Every operation that can leave the range
 * saturates to ±FX_MAX (symmetric, so negation of a saturated value is
 * safe) and sets a bit in the caller's fx_status (sticky; never cleared by
 * these functions) and increments its event counter. There are no globals.
 *
 * Rounding: multiply and divide round to nearest, ties away from zero, so
 * that f(-a, b) == -f(a, b) exactly.
 *
 * Everything in this file is integer-only: it builds freestanding for a
 * Cortex-M without an FPU and without libgcc's 64-bit division.
 */
#ifndef LM_FX_H
#define LM_FX_H

#include <stdint.h>

typedef int64_t fx_t;

#define FX_FRAC_BITS 32
#define FX_ONE ((fx_t)1 << FX_FRAC_BITS)
#define FX_MAX ((fx_t)INT64_MAX)
#define FX_MIN_SAT (-FX_MAX) /* saturation floor: symmetric with FX_MAX */

/* Compile-time conversion of a floating literal (|x| < 2^31), rounded to
 * nearest. Folded by the compiler: no floating-point code is emitted. */
#define FX_CONST(x) ((fx_t)((x) * 4294967296.0 + (((x) >= 0) ? 0.5 : -0.5)))

/* Sticky status bits, held by the caller (in the model's mutable data). */
#define FX_F_ADD_OVF  0x01u /* add/sub/neg left the range */
#define FX_F_MUL_OVF  0x02u /* product left the range */
#define FX_F_DIV_OVF  0x04u /* quotient left the range */
#define FX_F_DIV_ZERO 0x08u /* division by zero */
#define FX_F_DOMAIN   0x10u /* sqrt of a negative number */
#define FX_F_CONV     0x20u /* integer conversion out of range */

typedef struct fx_status {
    uint32_t flags;  /* OR of FX_F_* since the last explicit reset */
    uint32_t events; /* number of saturating events (saturates at UINT32_MAX) */
} fx_status;

/* Unsigned 128-bit value as two 64-bit halves (portable: 32-bit ARM has no
 * __int128). */
typedef struct fx_u128 {
    uint64_t hi;
    uint64_t lo;
} fx_u128;

void fx_status_reset(fx_status *st);

/* a + b, a - b, -a, |a|: saturating (inline, below). */
static inline fx_t fx_add(fx_status *st, fx_t a, fx_t b);
static inline fx_t fx_sub(fx_status *st, fx_t a, fx_t b);
static inline fx_t fx_neg(fx_status *st, fx_t a);
static inline fx_t fx_abs(fx_status *st, fx_t a);

/* a * b in Q32.32, rounded to nearest (ties away from zero), saturating
 * (inline, below). */
static inline fx_t fx_mul(fx_status *st, fx_t a, fx_t b);
/* a * k for an integer k (exact, saturating). */
fx_t fx_mul_int(fx_status *st, fx_t a, int32_t k);
/* a / b in Q32.32, rounded to nearest (ties away from zero). b == 0 sets
 * FX_F_DIV_ZERO and returns +FX_MAX, FX_MIN_SAT or 0 by the sign of a; a
 * quotient beyond the range sets FX_F_DIV_OVF and saturates by sign.
 * Correctly rounded, so every path gives the same bits: x86-64 one divq;
 * 32-bit targets (and FX_PORTABLE_128) a reciprocal of the normalised
 * divisor from three 32-bit hardware divides, two 32-bit quotient digits
 * from 32x32->64 multiplies, each corrected with its exact remainder
 * (191-195 Cortex-M4 instructions; see fx.c and core/README.md). */
fx_t fx_div(fx_status *st, fx_t a, fx_t b);
/* sqrt(a) = round(sqrt(a_raw * 2^32)) in Q32.32, to nearest (never a tie).
 * a < 0 sets FX_F_DOMAIN and returns 0. Table-seeded 1/sqrt, two Newton
 * steps, one Heron step and one exact correction (110 Cortex-M4
 * instructions). */
fx_t fx_sqrt(fx_status *st, fx_t a);
/* sin and cos of an angle in radians (any angle in range); both at once
 * share the range reduction. Max abs error ≤ 3e-10 (tested over a grid and
 * random angles in ±1000 rad; see tests/test_fx.c). */
void fx_sincos(fx_status *st, fx_t angle_rad, fx_t *sin_out, fx_t *cos_out);
fx_t fx_sin(fx_status *st, fx_t angle_rad);
fx_t fx_cos(fx_status *st, fx_t angle_rad);

/* Conversions. fx_from_int never overflows (int32 always fits). */
fx_t fx_from_int(int32_t i);
/* Round to nearest integer (ties away from zero). */
int32_t fx_to_int_round(fx_status *st, fx_t a);
/* Floor to integer. */
int32_t fx_to_int_floor(fx_status *st, fx_t a);

/* 64x64 -> 128-bit unsigned multiply. fx_umul64 is the path the arithmetic
 * uses (native __int128 on hosts that have it, unless FX_PORTABLE_128 is
 * defined); the _portable version is always compiled so tests can check
 * that both give identical results. */
fx_u128 fx_umul64(uint64_t a, uint64_t b);
fx_u128 fx_umul64_portable(uint64_t a, uint64_t b);
/* floor(n / d) for d != 0, with quotient saturated to UINT64_MAX if it does
 * not fit; constant-time shift-subtract. *fits = 0 on saturation. */
uint64_t fx_udiv128_portable(fx_u128 n, uint64_t d, int *fits);

/* Whole-operation variants pinned to the portable paths, i.e. what a
 * 32-bit target runs (used by the equivalence tests; identical results to
 * fx_mul / fx_div by design). */
fx_t fx_mul_portable(fx_status *st, fx_t a, fx_t b);
fx_t fx_div_portable(fx_status *st, fx_t a, fx_t b);
/* The original bit-serial implementations (64-pass shift-subtract
 * division, 48-pass digit-by-digit root), kept as the references that
 * fx_div / fx_sqrt are tested against bit for bit. Same contract, flags and
 * events; ~2200 / ~2375 Cortex-M4 instructions per call. */
fx_t fx_div_ref(fx_status *st, fx_t a, fx_t b);
fx_t fx_sqrt_ref(fx_status *st, fx_t a);

/* Internals of fx_div / fx_sqrt, exported for tests/test_fx_fast.c:
 *   fx_recip_q96(d):       floor((2^96-1)/d) - 2^32 for 2^63 <= d < 2^64
 *   fx_rsqrt_q30(m):       Y with Y <= 2^62/sqrt(m) < Y (1 + 2^-27.5),
 *                          2^62 <= m < 2^64
 *   fx_sqrt_floor_est(a):  floor(sqrt(a 2^32)) or one less, 1 <= a < 2^63 */
uint32_t fx_recip_q96(uint64_t d);
uint32_t fx_rsqrt_q30(uint64_t m);
uint64_t fx_sqrt_floor_est(uint64_t a);

/* ---- inline hot path: add, sub, neg, abs, mul ------------------------ */

#if defined(__SIZEOF_INT128__) && !defined(FX_PORTABLE_128)
#define FX_INLINE_INT128 1
__extension__ typedef unsigned __int128 fx_inline_u128;
#else
#define FX_INLINE_INT128 0
#endif

/* record a saturating event (sticky) */
static inline void fx_flag_inline(fx_status *st, uint32_t bit)
{
    st->flags |= bit;
    if (st->events != UINT32_MAX) {
        st->events++;
    }
}

static inline fx_t fx_add(fx_status *st, fx_t a, fx_t b)
{
    if ((b > 0) && (a > (FX_MAX - b))) {
        fx_flag_inline(st, FX_F_ADD_OVF);
        return FX_MAX;
    }
    if ((b <= 0) && (a < (FX_MIN_SAT - b))) {
        fx_flag_inline(st, FX_F_ADD_OVF);
        return FX_MIN_SAT;
    }
    return a + b;
}

static inline fx_t fx_sub(fx_status *st, fx_t a, fx_t b)
{
    if ((b < 0) && (a > (FX_MAX + b))) {
        fx_flag_inline(st, FX_F_ADD_OVF);
        return FX_MAX;
    }
    if ((b >= 0) && (a < (FX_MIN_SAT + b))) {
        fx_flag_inline(st, FX_F_ADD_OVF);
        return FX_MIN_SAT;
    }
    return a - b;
}

static inline fx_t fx_neg(fx_status *st, fx_t a)
{
    if (a < FX_MIN_SAT) { /* only INT64_MIN */
        fx_flag_inline(st, FX_F_ADD_OVF);
        return FX_MAX;
    }
    return -a;
}

static inline fx_t fx_abs(fx_status *st, fx_t a)
{
    return (a < 0) ? fx_neg(st, a) : a;
}

static inline fx_t fx_mul(fx_status *st, fx_t a, fx_t b)
{
    uint64_t ua = (a < 0) ? (0u - (uint64_t)a) : (uint64_t)a;
    uint64_t ub = (b < 0) ? (0u - (uint64_t)b) : (uint64_t)b;
    int neg = ((a < 0) != (b < 0));
    uint64_t hi;
    uint64_t lo;
    uint64_t r;
#if FX_INLINE_INT128
    fx_inline_u128 p = (fx_inline_u128)ua * ub + ((fx_inline_u128)1 << 31); /* round half away from zero */
    hi = (uint64_t)(p >> 64);
    lo = (uint64_t)p;
#else
    fx_u128 p = fx_umul64_portable(ua, ub);
    lo = p.lo + ((uint64_t)1u << 31);
    hi = p.hi + ((lo < p.lo) ? 1u : 0u);
#endif
    /* result = p >> 32 must be < 2^63, i.e. hi < 2^31 */
    if ((hi >> 31) != 0u) {
        fx_flag_inline(st, FX_F_MUL_OVF);
        return neg ? FX_MIN_SAT : FX_MAX;
    }
    r = (hi << 32) | (lo >> 32);
    return neg ? -(fx_t)r : (fx_t)r;
}

#endif
