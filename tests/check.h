/*
 * check.h — a minimal test harness for the project's C tests.
 *
 * A test program is a sequence of named cases. TEST_CASE("name") opens a
 * case; CHECK()/CHECK_NEAR() inside it record failures with file:line. A case
 * passes when none of its checks failed. test_summary() prints the line
 * "<program>: N passed, N failed" (counted in cases) that tests/run.sh adds
 * up, and returns the process exit status.
 */
#ifndef LM_CHECK_H
#define LM_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_cases_passed;
static int check_cases_failed;
static int check_current_failed = -1; /* -1: no open case */
static const char *check_current_name = "";
static long check_count;

static void check_close_case(void)
{
    if (check_current_failed < 0) {
        return;
    }
    if (check_current_failed) {
        check_cases_failed++;
        printf("FAIL %s\n", check_current_name);
    } else {
        check_cases_passed++;
        printf("ok   %s\n", check_current_name);
    }
    check_current_failed = -1;
}

static void TEST_CASE(const char *name)
{
    check_close_case();
    check_current_name = name;
    check_current_failed = 0;
}

static void check_fail_report(const char *file, int line, const char *what)
{
    /* keep the log readable: report only the first few failures of a case */
    if (check_current_failed < 5) {
        fprintf(stdout, "  %s:%d: %s\n", file, line, what);
    }
    check_current_failed++;
}

#define CHECK(cond)                                                        \
    do {                                                                   \
        check_count++;                                                     \
        if (!(cond)) {                                                     \
            check_fail_report(__FILE__, __LINE__, "check failed: " #cond); \
        }                                                                  \
    } while (0)

#define CHECK_MSG(cond, ...)                                               \
    do {                                                                   \
        check_count++;                                                     \
        if (!(cond)) {                                                     \
            char check_buf_[512];                                          \
            snprintf(check_buf_, sizeof check_buf_, __VA_ARGS__);          \
            check_fail_report(__FILE__, __LINE__, check_buf_);             \
        }                                                                  \
    } while (0)

#define CHECK_NEAR(actual, expected, tol)                                   \
    do {                                                                    \
        double check_a_ = (double)(actual);                                 \
        double check_e_ = (double)(expected);                               \
        check_count++;                                                      \
        if (!(fabs(check_a_ - check_e_) <= (tol))) {                        \
            char check_buf_[512];                                           \
            snprintf(check_buf_, sizeof check_buf_,                         \
                     "%s = %.12g, expected %.12g (tol %.3g)", #actual,      \
                     check_a_, check_e_, (double)(tol));                    \
            check_fail_report(__FILE__, __LINE__, check_buf_);              \
        }                                                                   \
    } while (0)

static int test_summary(const char *program)
{
    check_close_case();
    printf("%s: %d passed, %d failed (%ld checks)\n", program,
           check_cases_passed, check_cases_failed, check_count);
    return check_cases_failed ? 1 : 0;
}

/* deterministic pseudo-random numbers for tests (xorshift64*) */
static unsigned long long check_rng_state = 0x9E3779B97F4A7C15ull;
#if defined(__GNUC__)
__attribute__((unused))
#endif
static unsigned long long check_rand64(void)
{
    check_rng_state ^= check_rng_state >> 12;
    check_rng_state ^= check_rng_state << 25;
    check_rng_state ^= check_rng_state >> 27;
    return check_rng_state * 2685821657736338717ull;
}
#if defined(__GNUC__)
__attribute__((unused))
#endif
static double check_rand_uniform(double lo, double hi)
{
    return lo + (hi - lo) * ((double)(check_rand64() >> 11) / 9007199254740992.0);
}

#endif
