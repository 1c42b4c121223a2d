/*
 * fx.c — Q32.32 arithmetic. See fx.h for the format, rounding and overflow
 * contract. Integer-only; no libc calls; every loop has a constant bound.
 */
#include "fx.h"

#if defined(__SIZEOF_INT128__) && !defined(FX_PORTABLE_128)
#define FX_HAVE_INT128 1
__extension__ typedef unsigned __int128 fx_native_u128;
#else
#define FX_HAVE_INT128 0
#endif

static void fx_flag(fx_status *st, uint32_t bit)
{
    st->flags |= bit;
    if (st->events != UINT32_MAX) {
        st->events++;
    }
}

void fx_status_reset(fx_status *st)
{
    st->flags = 0u;
    st->events = 0u;
}

/* Magnitude of a signed value as unsigned; correct for INT64_MIN. */
static uint64_t fx_mag(int64_t a)
{
    return (a < 0) ? (0u - (uint64_t)a) : (uint64_t)a;
}

/* ---- 128-bit helpers ------------------------------------------------- */

fx_u128 fx_umul64_portable(uint64_t a, uint64_t b)
{
    /* Schoolbook on 32-bit halves; every partial product fits in 64 bits. */
    uint64_t a_lo = a & 0xFFFFFFFFu;
    uint64_t a_hi = a >> 32;
    uint64_t b_lo = b & 0xFFFFFFFFu;
    uint64_t b_hi = b >> 32;
    uint64_t p0 = a_lo * b_lo;
    uint64_t p1 = a_lo * b_hi;
    uint64_t p2 = a_hi * b_lo;
    uint64_t p3 = a_hi * b_hi;
    uint64_t mid = (p0 >> 32) + (p1 & 0xFFFFFFFFu) + (p2 & 0xFFFFFFFFu);
    fx_u128 r;
    r.lo = (mid << 32) | (p0 & 0xFFFFFFFFu);
    r.hi = p3 + (p1 >> 32) + (p2 >> 32) + (mid >> 32);
    return r;
}

fx_u128 fx_umul64(uint64_t a, uint64_t b)
{
#if FX_HAVE_INT128
    fx_native_u128 p = (fx_native_u128)a * b;
    fx_u128 r;
    r.lo = (uint64_t)p;
    r.hi = (uint64_t)(p >> 64);
    return r;
#else
    return fx_umul64_portable(a, b);
#endif
}

static fx_u128 fx_u128_add64(fx_u128 x, uint64_t y)
{
    fx_u128 r;
    r.lo = x.lo + y;
    r.hi = x.hi + ((r.lo < x.lo) ? 1u : 0u);
    return r;
}

uint64_t fx_udiv128_portable(fx_u128 n, uint64_t d, int *fits)
{
    uint64_t rem;
    uint64_t q = 0u;
    int i;
    if (n.hi >= d) { /* quotient >= 2^64, or d == 0 */
        *fits = 0;
        return UINT64_MAX;
    }
    rem = n.hi;
    /* Restoring division, one quotient bit per pass, branch-free body so
     * the instruction count does not depend on the data. Invariant:
     * rem < d at the top of each pass. */
    for (i = 63; i >= 0; --i) {
        uint64_t carry = rem >> 63;
        uint64_t ge;
        rem = (rem << 1) | ((n.lo >> (unsigned)i) & 1u);
        ge = carry | (uint64_t)(rem >= d);
        rem -= d & (0u - ge);
        q |= ge << (unsigned)i;
    }
    *fits = 1;
    return q;
}

/* ---- multiply -------------------------------------------------------- */

static fx_t fx_mul_impl(fx_status *st, fx_t a, fx_t b, int portable)
{
    uint64_t ua = fx_mag(a);
    uint64_t ub = fx_mag(b);
    int neg = ((a < 0) != (b < 0));
    fx_u128 p = portable ? fx_umul64_portable(ua, ub) : fx_umul64(ua, ub);
    uint64_t r;
    p = fx_u128_add64(p, (uint64_t)1u << 31); /* round half away from zero */
    /* result = p >> 32 must be < 2^63, i.e. p.hi < 2^31 */
    if ((p.hi >> 31) != 0u) {
        fx_flag(st, FX_F_MUL_OVF);
        return neg ? FX_MIN_SAT : FX_MAX;
    }
    r = (p.hi << 32) | (p.lo >> 32);
    return neg ? -(fx_t)r : (fx_t)r;
}

fx_t fx_mul_portable(fx_status *st, fx_t a, fx_t b)
{
    return fx_mul_impl(st, a, b, 1);
}

fx_t fx_mul_int(fx_status *st, fx_t a, int32_t k)
{
    uint64_t ua = fx_mag(a);
    uint64_t uk = fx_mag((int64_t)k);
    int neg = ((a < 0) != (k < 0));
    fx_u128 p = fx_umul64(ua, uk);
    if ((p.hi != 0u) || (p.lo > (uint64_t)FX_MAX)) {
        fx_flag(st, FX_F_MUL_OVF);
        return neg ? FX_MIN_SAT : FX_MAX;
    }
    return neg ? -(fx_t)p.lo : (fx_t)p.lo;
}

/* ---- divide ---------------------------------------------------------- */

static fx_t fx_div_impl(fx_status *st, fx_t a, fx_t b, int portable)
{
    uint64_t ua;
    uint64_t ub;
    uint64_t q;
    int neg;
    int fits = 1;
    if (b == 0) {
        fx_flag(st, FX_F_DIV_ZERO);
        return (a > 0) ? FX_MAX : ((a < 0) ? FX_MIN_SAT : 0);
    }
    ua = fx_mag(a);
    ub = fx_mag(b);
    neg = ((a < 0) != (b < 0));
#if FX_HAVE_INT128
    if (!portable) {
        fx_native_u128 n = ((fx_native_u128)ua << 32) + (ub >> 1);
        uint64_t n_hi = (uint64_t)(n >> 64);
        if (n_hi >= ub) { /* quotient >= 2^64 */
            fits = 0;
            q = 0u;
        } else {
#if defined(__x86_64__) && defined(__GNUC__)
            /* one 128/64 hardware divide (exact, so the same result as the
             * portable path); safe because n_hi < ub, so it cannot trap */
            uint64_t rem;
            __asm__("divq %4" : "=a"(q), "=d"(rem) : "a"((uint64_t)n), "d"(n_hi), "rm"(ub) : "cc");
            (void)rem;
#else
            q = (uint64_t)(n / ub);
#endif
        }
        if (fits && (q > (uint64_t)FX_MAX)) {
            fits = 0;
        }
    } else
#endif
    {
        fx_u128 n;
        (void)portable;
        n.hi = ua >> 32;
        n.lo = ua << 32;
        n = fx_u128_add64(n, ub >> 1); /* round half away from zero */
        q = fx_udiv128_portable(n, ub, &fits);
        if (q > (uint64_t)FX_MAX) {
            fits = 0;
        }
    }
    if (!fits) {
        fx_flag(st, FX_F_DIV_OVF);
        return neg ? FX_MIN_SAT : FX_MAX;
    }
    return neg ? -(fx_t)q : (fx_t)q;
}

fx_t fx_div(fx_status *st, fx_t a, fx_t b)
{
    return fx_div_impl(st, a, b, 0);
}

fx_t fx_div_portable(fx_status *st, fx_t a, fx_t b)
{
    return fx_div_impl(st, a, b, 1);
}

/* ---- square root ----------------------------------------------------- */

fx_t fx_sqrt(fx_status *st, fx_t a)
{
    /* result_raw = round(sqrt(a_raw * 2^32)); the radicand is < 2^95, so
     * the root has at most 48 bits: 48 digit-by-digit passes. */
    uint64_t n_hi;
    uint64_t n_lo;
    uint64_t rem_hi = 0u;
    uint64_t rem_lo = 0u;
    uint64_t res = 0u;
    int i;
    if (a < 0) {
        fx_flag(st, FX_F_DOMAIN);
        return 0;
    }
    n_hi = (uint64_t)a >> 32;
    n_lo = (uint64_t)a << 32;
    for (i = 47; i >= 0; --i) {
        /* bring down the next two bits of n (bits 2i+1, 2i) */
        unsigned sh = (unsigned)(2 * i);
        uint64_t two;
        uint64_t t_hi;
        uint64_t t_lo;
        uint64_t ge;
        uint64_t borrow;
        if (sh >= 64u) {
            two = (n_hi >> (sh - 64u)) & 3u;
        } else {
            two = (n_lo >> sh) & 3u;
        }
        rem_hi = (rem_hi << 2) | (rem_lo >> 62);
        rem_lo = (rem_lo << 2) | two;
        /* trial = 4*res + 1 (res < 2^48, so it fits in 64 bits) */
        t_hi = 0u;
        t_lo = (res << 2) | 1u;
        ge = (uint64_t)((rem_hi > t_hi) || ((rem_hi == t_hi) && (rem_lo >= t_lo)));
        /* rem -= trial if ge (branch-free) */
        t_lo &= (0u - ge);
        borrow = (uint64_t)(rem_lo < t_lo);
        rem_lo -= t_lo;
        rem_hi -= borrow;
        res = (res << 1) | ge;
    }
    /* round to nearest: up if rem > res */
    if ((rem_hi != 0u) || (rem_lo > res)) {
        res += 1u;
    }
    return (fx_t)res;
}

/* ---- sine and cosine ------------------------------------------------- */

/* Q2.62 constants (value * 2^62), rounded; generated with 60-digit decimal
 * arithmetic. */
#define FX_PI_2_Q62 ((uint64_t)7244019458077122842u)
#define FX_TWO_OVER_PI ((fx_t)2734261102) /* Q32.32 */

/* Signed Q2.62 multiply, round to nearest; |a|,|b| < 2 so no overflow. */
static int64_t fx_mul62(int64_t a, int64_t b)
{
    uint64_t ua = fx_mag(a);
    uint64_t ub = fx_mag(b);
    int neg = ((a < 0) != (b < 0));
    fx_u128 p = fx_umul64(ua, ub);
    uint64_t r;
    p = fx_u128_add64(p, (uint64_t)1u << 61);
    r = (p.hi << 2) | (p.lo >> 62);
    return neg ? -(int64_t)r : (int64_t)r;
}

/* Round a Q2.62 value to Q32.32. */
static fx_t fx_q62_to_q32(int64_t v)
{
    uint64_t m = fx_mag(v);
    uint64_t r = (m + ((uint64_t)1u << 29)) >> 30;
    return (v < 0) ? -(fx_t)r : (fx_t)r;
}

/* floor(v / 2^32) without right-shifting a negative number */
static int64_t fx_floor_shift32(int64_t v)
{
    if (v >= 0) {
        return v >> 32;
    }
    return -(int64_t)((fx_mag(v) + 0xFFFFFFFFu) >> 32);
}

void fx_sincos(fx_status *st, fx_t angle_rad, fx_t *sin_out, fx_t *cos_out)
{
    static const int64_t sin_c[6] = { /* 1/3!, 1/5!, ... 1/13!, signs applied */
        -768614336404564651, 38430716820228233, -915017067148291,
        12708570377060, -115532457973, 740592679 };
    static const int64_t cos_c[7] = { /* 1/2!, ... 1/14!, signs applied */
        -2305843009213693952, 192153584101141163, -6405119470038039,
        114377133393536, -1270857037706, 9627704831, -52899477 };
    fx_t p = fx_mul(st, angle_rad, FX_TWO_OVER_PI);
    int64_t k = fx_floor_shift32(p + ((fx_t)1 << 31)); /* nearest quadrant */
    uint64_t uk = fx_mag(k);
    fx_u128 kp = fx_umul64(uk, FX_PI_2_Q62);
    uint64_t kp32;
    fx_t r;
    int64_t r62;
    int64_t r2;
    int64_t s;
    int64_t c;
    int i;
    unsigned quadrant;
    fx_t sn;
    fx_t cs;
    /* k * pi/2 in Q32.32 = round(kp / 2^30); |k| < 2^31 so it fits. */
    kp = fx_u128_add64(kp, (uint64_t)1u << 29);
    kp32 = (kp.hi << 34) | (kp.lo >> 30);
    r = (k < 0) ? (angle_rad + (fx_t)kp32) : (angle_rad - (fx_t)kp32);
    r62 = r * ((int64_t)1 << 30); /* |r| <= ~0.79: exact, no overflow */
    r2 = fx_mul62(r62, r62);
    /* Horner in r^2 */
    s = sin_c[5];
    for (i = 4; i >= 0; --i) {
        s = sin_c[i] + fx_mul62(r2, s);
    }
    s = r62 + fx_mul62(r62, fx_mul62(r2, s));
    c = cos_c[6];
    for (i = 5; i >= 0; --i) {
        c = cos_c[i] + fx_mul62(r2, c);
    }
    c = ((int64_t)1 << 62) + fx_mul62(r2, c);
    sn = fx_q62_to_q32(s);
    cs = fx_q62_to_q32(c);
    quadrant = (unsigned)(k & 3);
    switch (quadrant) {
    case 0u:
        *sin_out = sn;
        *cos_out = cs;
        break;
    case 1u:
        *sin_out = cs;
        *cos_out = -sn;
        break;
    case 2u:
        *sin_out = -sn;
        *cos_out = -cs;
        break;
    default:
        *sin_out = -cs;
        *cos_out = sn;
        break;
    }
}

fx_t fx_sin(fx_status *st, fx_t angle_rad)
{
    fx_t s;
    fx_t c;
    fx_sincos(st, angle_rad, &s, &c);
    return s;
}

fx_t fx_cos(fx_status *st, fx_t angle_rad)
{
    fx_t s;
    fx_t c;
    fx_sincos(st, angle_rad, &s, &c);
    return c;
}

/* ---- conversions ----------------------------------------------------- */

fx_t fx_from_int(int32_t i)
{
    return (fx_t)i * FX_ONE;
}

int32_t fx_to_int_floor(fx_status *st, fx_t a)
{
    int64_t f = fx_floor_shift32(a);
    if (f > INT32_MAX) {
        fx_flag(st, FX_F_CONV);
        return INT32_MAX;
    }
    if (f < INT32_MIN) {
        fx_flag(st, FX_F_CONV);
        return INT32_MIN;
    }
    return (int32_t)f;
}

int32_t fx_to_int_round(fx_status *st, fx_t a)
{
    uint64_t m = fx_mag(a);
    uint64_t r = (m + ((uint64_t)1u << 31)) >> 32;
    int64_t v = (a < 0) ? -(int64_t)r : (int64_t)r;
    if (v > INT32_MAX) {
        fx_flag(st, FX_F_CONV);
        return INT32_MAX;
    }
    if (v < INT32_MIN) {
        fx_flag(st, FX_F_CONV);
        return INT32_MIN;
    }
    return (int32_t)v;
}
