/*
 * test_real_d.c — the double build's checked operations (core/real.h with
 * LM_REAL_DOUBLE): the range test r_out_of_range (x86-64: one truncating
 * conversion) against the two compares of its C form, and r_dot2, r_crs2
 * against the checked composites they stand for (value bit for bit,
 * flags, events), on edges, NaN, infinities and random operands, and the
 * box test r_within against the two compares it replaced (issue 14).
 */
#define LM_REAL_DOUBLE 1
#include "core/real.h"
#include "tests/check.h"

#include <math.h>
#include <string.h>

/* the C form: |v| < 2^31 is the Q32.32 range for a double (real.h) */
static int out_of_range_ref(double v)
{
    return !((v < 2147483648.0) && (v > -2147483648.0));
}

static const double edges[] = {
    0.0, -0.0, 1.0, -1.0, 0.5, 1e-300, 2147483647.0, -2147483647.0, 2147483647.5, -2147483647.5,
    2147483648.0, -2147483648.0, 2147483648.5, -2147483648.5, 2147483649.0, -2147483649.0, 4294967296.0,
    -4294967296.0, 1e10, -1e10, 1e300, -1e300, 134217727.0, 134217728.0, -134217728.0, 536870911.9,
    536870912.0, -536870912.0,
};
#define N_EDGES ((int)(sizeof edges / sizeof edges[0]))

static int same(double r1, const num_status *s1, double r2, const num_status *s2)
{
    /* bit for bit (NaN == NaN, -0 != +0) */
    return (memcmp(&r1, &r2, sizeof r1) == 0 || (r1 != r1 && r2 != r2)) && s1->flags == s2->flags &&
           s1->events == s2->events;
}

static void test_range(void)
{
    int i;
    long n;
    int bad = 0;
    TEST_CASE("r_out_of_range == !(|v| < 2^31) at the edges, NaN, inf and random values");
    for (i = 0; i < N_EDGES; ++i) {
        double v = edges[i];
        CHECK_MSG(r_out_of_range(v) == out_of_range_ref(v), "v=%.17g", v);
        CHECK_MSG(r_out_of_range(nextafter(v, 0.0)) == out_of_range_ref(nextafter(v, 0.0)), "v=%.17g-", v);
        CHECK_MSG(r_out_of_range(nextafter(v, 1e308)) == out_of_range_ref(nextafter(v, 1e308)), "v=%.17g+", v);
        CHECK_MSG(r_out_of_range(nextafter(v, -1e308)) == out_of_range_ref(nextafter(v, -1e308)), "v=%.17g+", v);
    }
    /* the largest in-range doubles, and +-2^31 (= the literal R_MAX_VALUE), which saturate in Q32.32 */
    CHECK(r_out_of_range(2147483648.0 - 0x1p-22) == 0 && r_out_of_range(-2147483648.0 + 0x1p-22) == 0);
    CHECK(r_out_of_range(2147483648.0) == 1 && r_out_of_range(-2147483648.0) == 1);
    CHECK(R_MAX_VALUE == 2147483648.0);
    CHECK(r_out_of_range(NAN) == 1 && r_out_of_range(-NAN) == 1);
    CHECK(r_out_of_range(INFINITY) == 1 && r_out_of_range(-INFINITY) == 1);
    for (n = 0; n < 400000; ++n) {
        /* random magnitudes over 2^-40 .. 2^40, either sign */
        double v = ldexp(check_rand_uniform(1.0, 2.0), (int)(check_rand64() % 81u) - 40);
        v = (check_rand64() & 1u) ? -v : v;
        bad += (r_out_of_range(v) != out_of_range_ref(v));
    }
    CHECK_MSG(bad == 0, "%d random values disagree", bad);
}

static double pick(void)
{
    uint64_t r = check_rand64();
    if ((r & 7u) == 0u) {
        return edges[(r >> 3) % (uint64_t)N_EDGES];
    }
    if ((r & 7u) == 1u) {
        return ((r >> 3) & 1u) ? NAN : (((r >> 4) & 1u) ? INFINITY : -INFINITY);
    }
    return ldexp(check_rand_uniform(-2.0, 2.0), (int)((r >> 8) % 41u) - 10);
}

static void test_fused(void)
{
    long n;
    int bad = 0;
    TEST_CASE("r_dot2, r_crs2 == their checked composites (value, flags, events)");
    for (n = 0; n < 200000; ++n) {
        double a[2];
        double b[2];
        num_status s1 = { FX_F_DOMAIN, 5u };
        num_status s2 = { FX_F_DOMAIN, 5u };
        double r1;
        double r2;
        int32_t k;
        for (k = 0; k < 2; ++k) {
            a[k] = pick();
            b[k] = pick();
        }
        r1 = r_dot2(&s1, a[0], b[0], a[1], b[1]);
        r2 = r_add(&s2, r_mul(&s2, a[0], b[0]), r_mul(&s2, a[1], b[1]));
        bad += !same(r1, &s1, r2, &s2);
        r1 = r_crs2(&s1, a[0], b[0], a[1], b[1]);
        r2 = r_sub(&s2, r_mul(&s2, a[0], b[0]), r_mul(&s2, a[1], b[1]));
        bad += !same(r1, &s1, r2, &s2);
    }
    CHECK_MSG(bad == 0, "%d of 400000 fused results differ from their composites", bad);
}

/* r_sincos (the fixed build's algorithm in double) against libm: the
 * error relative to the larger of |value| and 2^-20 (near a zero the
 * reduction's own rounding of r, about 2^-53 |a|, sets the floor), at
 * most 4 units of 2^-53 for |a| <= 100 rad, 2^-40 up to 10^5 rad;
 * quadrant edges k pi/4 planted; s^2 + c^2 = 1 within 4 2^-53 */
static void test_sincos(void)
{
    int n;
    double worst_near = 0.0;
    double worst_far = 0.0;
    double worst_norm = 0.0;
    TEST_CASE("r_sincos == libm's sin and cos within a few units in the last place");
    for (n = 0; n < 1000000; ++n) {
        num_status st = { 0u, 0u };
        double a;
        double s;
        double c;
        double es;
        double ec;
        int far = (n % 10) == 9;
        if ((n % 4) == 1) {
            a = (double)((int)check_rand_uniform(-128.0, 128.0)) * 0.78539816339744830962 *
                (1.0 + check_rand_uniform(-1e-15, 1e-15));
        } else {
            a = check_rand_uniform(-100.0, 100.0);
        }
        if (far) {
            a = check_rand_uniform(-1e5, 1e5);
        }
        r_sincos(&st, a, &s, &c);
        es = fabs(s - sin(a)) / fmax(fabs(sin(a)), 9.5367431640625e-07);
        ec = fabs(c - cos(a)) / fmax(fabs(cos(a)), 9.5367431640625e-07);
        if (far) {
            worst_far = fmax(worst_far, fmax(es, ec));
        } else {
            worst_near = fmax(worst_near, fmax(es, ec));
        }
        worst_norm = fmax(worst_norm, fabs(s * s + c * c - 1.0));
        CHECK(st.flags == 0u);
    }
    printf("  worst relative error: %.3g (|a| <= 100), %.3g (to 1e5); |s^2 + c^2 - 1| <= %.3g\n", worst_near,
           worst_far, worst_norm);
    CHECK(worst_near <= 4.0 * 1.1102230246251565e-16);
    CHECK(worst_far <= 9.094947017729282e-13);
    CHECK(worst_norm <= 4.0 * 1.1102230246251565e-16);
}

/* r_within (double build): |v| <= bound by fabs, against the two compares
 * it replaced, at the edges, NaN, infinities, -0 and random values */
static void test_within(void)
{
    static const double bounds[] = { 0.0, 0.125, 1.0, 1024.0, 65536.0, 1048576.0, 268435456.0, 1073741823.0 };
    int bad = 0;
    int i;
    int k;
    long n;
    TEST_CASE("r_within (double): fabs(v) <= bound == the two compares, edges, NaN, inf, random");
    for (i = 0; i < (int)(sizeof bounds / sizeof bounds[0]); ++i) {
        double b = bounds[i];
        double at[12];
        at[0] = b;
        at[1] = -b;
        at[2] = nextafter(b, 1e308);
        at[3] = nextafter(b, -1e308);
        at[4] = nextafter(-b, 1e308);
        at[5] = nextafter(-b, -1e308);
        at[6] = NAN;
        at[7] = -NAN;
        at[8] = INFINITY;
        at[9] = -INFINITY;
        at[10] = -0.0;
        at[11] = 0.0;
        for (k = 0; k < 12; ++k) {
            double v = at[k];
            CHECK_MSG(r_within(v, b) == ((v <= b) && (v >= -b)), "v=%.17g bound=%.17g", v, b);
        }
        for (n = 0; n < 100000; ++n) {
            double v = pick() * b;
            bad += (r_within(v, b) != ((v <= b) && (v >= -b)));
        }
    }
    CHECK_MSG(bad == 0, "%d random values disagree", bad);
}

int main(void)
{
    test_range();
    test_fused();
    test_sincos();
    test_within();
    return test_summary("test_real_d");
}
