/*
 * test_opt.c — the optimisers on standard test functions: known minima
 * reached within stated tolerances, no evaluation outside the bounds
 * (checked inside the objective), reproducible with a seed, different
 * with another, identical with 1 and 4 threads.
 *
 * Set OPT_TEST_VERBOSE=1 to print evaluation counts and accuracy.
 */
#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "host/opt/opt.h"
#include "check.h"
#include "hal/clock.h"

#define PI 3.14159265358979323846

/* objective context: the function, a centre shift, and the bound watch */
typedef struct tf_ctx {
    double (*fn)(const double *x, int n, const double *centre);
    int n;
    double centre[OPT_MAX_DIM];
    const double *lower;
    const double *upper;
    pthread_mutex_t lock;
    long calls;
    long outside;      /* evaluations outside the bounds: must stay 0 */
    double nan_radius; /* > 0: return NaN within this distance of nan_at */
    double nan_at[OPT_MAX_DIM];
} tf_ctx;

static double sphere(const double *x, int n, const double *c)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        s += (x[i] - c[i]) * (x[i] - c[i]);
    }
    return s;
}

static double rosenbrock(const double *x, int n, const double *c)
{
    double s = 0.0;
    int i;
    (void)c;
    for (i = 0; i + 1 < n; ++i) {
        double a = x[i + 1] - x[i] * x[i];
        double b = 1.0 - x[i];
        s += 100.0 * a * a + b * b;
    }
    return s;
}

/* global minimum 0 at 0; local minima near every integer point */
static double rastrigin(const double *x, int n, const double *c)
{
    double s = 10.0 * n;
    int i;
    (void)c;
    for (i = 0; i < n; ++i) {
        s += x[i] * x[i] - 10.0 * cos(2.0 * PI * x[i]);
    }
    return s;
}

/* global minimum 0 at 0 */
static double ackley(const double *x, int n, const double *c)
{
    double s1 = 0.0;
    double s2 = 0.0;
    int i;
    (void)c;
    for (i = 0; i < n; ++i) {
        s1 += x[i] * x[i];
        s2 += cos(2.0 * PI * x[i]);
    }
    return -20.0 * exp(-0.2 * sqrt(s1 / n)) - exp(s2 / n) + 20.0 + exp(1.0);
}

static double tf_eval(const double *x, void *vctx)
{
    tf_ctx *c = vctx;
    int out = 0;
    int i;
    double d2 = 0.0;
    for (i = 0; i < c->n; ++i) {
        if (!(x[i] >= c->lower[i] && x[i] <= c->upper[i])) {
            out = 1;
        }
        d2 += (x[i] - c->nan_at[i]) * (x[i] - c->nan_at[i]);
    }
    pthread_mutex_lock(&c->lock);
    c->calls++;
    c->outside += out;
    pthread_mutex_unlock(&c->lock);
    if (c->nan_radius > 0.0 && d2 < c->nan_radius * c->nan_radius) {
        return NAN;
    }
    return c->fn(x, c->n, c->centre);
}

static void tf_init(tf_ctx *c, double (*fn)(const double *, int, const double *), int n, const double *lower,
                    const double *upper)
{
    memset(c, 0, sizeof *c);
    c->fn = fn;
    c->n = n;
    c->lower = lower;
    c->upper = upper;
    pthread_mutex_init(&c->lock, NULL);
}

static void tf_done(tf_ctx *c)
{
    pthread_mutex_destroy(&c->lock);
}

static int verbose;

static void report(const char *what, const opt_result *r, int n, double t_s)
{
    int i;
    if (!verbose) {
        return;
    }
    printf("  %-34s f=%.3e evals=%ld calls=%ld iters=%ld threads=%d stop=%s %.3f s  x=", what, r->f,
           r->evaluations, r->calls, r->iterations, r->threads, opt_stop_name(r->stop), t_s);
    for (i = 0; i < n; ++i) {
        printf("%s%.6g", i ? "," : "", r->x[i]);
    }
    printf("\n");
}

static double max_abs_diff(const double *x, const double *target, int n)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        double d = fabs(x[i] - target[i]);
        if (d > m) {
            m = d;
        }
    }
    return m;
}

/* two results are the same run: every field the algorithm decides */
static int same_run(const opt_result *a, const opt_result *b, int n)
{
    return memcmp(a->x, b->x, (size_t)n * sizeof a->x[0]) == 0 && memcmp(&a->f, &b->f, sizeof a->f) == 0 &&
           a->evaluations == b->evaluations && a->iterations == b->iterations && a->stop == b->stop &&
           a->accepted == b->accepted && a->redrawn == b->redrawn;
}

/* ------------------------------------------------------------------ SA */

static int run_sa(double (*fn)(const double *, int, const double *), int n, const double *lo, const double *hi,
                  const double *x0, const double *centre, opt_sa_options *o, opt_result *r, tf_ctx *c,
                  const char *what)
{
    double t;
    int rc;
    tf_init(c, fn, n, lo, hi);
    if (centre != NULL) {
        memcpy(c->centre, centre, (size_t)n * sizeof *centre);
    }
    {
        opt_bounds b;
        b.n = n;
        b.lower = lo;
        b.upper = hi;
        t = clock_mono_s();
        rc = opt_sa_minimize(tf_eval, c, &b, x0, o, r);
        t = clock_mono_s() - t;
    }
    report(what, r, n, t);
    return rc;
}

static void sa_sphere(void)
{
    static const double lo[4] = { -5, -5, -5, -5 };
    static const double hi[4] = { 5, 5, 5, 5 };
    static const double x0[4] = { 3, -2, 4, 1 };
    static const double zero[4] = { 0, 0, 0, 0 };
    opt_sa_options o;
    opt_result r;
    tf_ctx c;
    TEST_CASE("sa: sphere 4-D reaches 0 (|x| < 2e-3, f < 1e-5)");
    opt_sa_defaults(&o);
    o.threads = 1;
    CHECK(run_sa(sphere, 4, lo, hi, x0, NULL, &o, &r, &c, "sa sphere 4-D") == 0);
    CHECK(r.stop == OPT_STOP_CONVERGED);
    CHECK_NEAR(max_abs_diff(r.x, zero, 4), 0.0, 2e-3);
    CHECK_NEAR(r.f, 0.0, 1e-5);
    CHECK(c.outside == 0);
    CHECK(c.calls == r.calls && r.calls == r.evaluations); /* one thread: no speculation */
    CHECK(r.temperature > 0.0);
    tf_done(&c);
}

static void sa_rastrigin(void)
{
    static const double lo[2] = { -5.12, -5.12 };
    static const double hi[2] = { 5.12, 5.12 };
    static const double x0[2] = { 4.5, -4.5 }; /* next to the local minimum at (4.97, -4.97) */
    static const double zero[2] = { 0, 0 };
    opt_sa_options o;
    opt_result r;
    tf_ctx c;
    TEST_CASE("sa: Rastrigin 2-D escapes local minima to the global one (|x| < 1e-3)");
    opt_sa_defaults(&o);
    o.threads = 1;
    o.seed = 5;
    CHECK(run_sa(rastrigin, 2, lo, hi, x0, NULL, &o, &r, &c, "sa rastrigin 2-D") == 0);
    CHECK(r.stop == OPT_STOP_CONVERGED);
    CHECK_NEAR(max_abs_diff(r.x, zero, 2), 0.0, 1e-3);
    CHECK_NEAR(r.f, 0.0, 1e-4);
    CHECK(c.outside == 0);
    tf_done(&c);
}

static void sa_ackley(void)
{
    static const double lo[3] = { -32.768, -32.768, -32.768 };
    static const double hi[3] = { 32.768, 32.768, 32.768 };
    static const double x0[3] = { 20, -25, 12 };
    static const double zero[3] = { 0, 0, 0 };
    opt_sa_options o;
    opt_result r;
    tf_ctx c;
    TEST_CASE("sa: Ackley 3-D reaches the global minimum (|x| < 1e-3)");
    opt_sa_defaults(&o);
    o.threads = 1;
    o.seed = 11;
    CHECK(run_sa(ackley, 3, lo, hi, x0, NULL, &o, &r, &c, "sa ackley 3-D") == 0);
    CHECK(r.stop == OPT_STOP_CONVERGED);
    CHECK_NEAR(max_abs_diff(r.x, zero, 3), 0.0, 1e-3);
    CHECK_NEAR(r.f, 0.0, 5e-3);
    CHECK(c.outside == 0);
    tf_done(&c);
}

static void sa_bounds(void)
{
    static const double lo[2] = { -1, -1 };
    static const double hi[2] = { 1, 1 };
    static const double x0[2] = { 0, 0 };
    static const double centre[2] = { 3, -3 }; /* minimum outside the box: corner (1, -1) */
    static const double corner[2] = { 1, -1 };
    opt_sa_options o;
    opt_result r;
    tf_ctx c;
    TEST_CASE("sa: minimum outside the box → the corner, never an evaluation outside; 2 threads = 1");
    opt_sa_defaults(&o);
    o.threads = 2;
    CHECK(run_sa(sphere, 2, lo, hi, x0, centre, &o, &r, &c, "sa sphere, optimum at corner") == 0);
    CHECK(r.stop == OPT_STOP_CONVERGED);
    CHECK_NEAR(max_abs_diff(r.x, corner, 2), 0.0, 1e-3);
    CHECK(c.outside == 0);
    CHECK(r.redrawn > 0); /* the redraw rule was exercised */
    CHECK(c.calls == r.calls);
    tf_done(&c);
    {
        /* the whole converged run again on one thread: the same run */
        opt_result one;
        o.threads = 1;
        CHECK(run_sa(sphere, 2, lo, hi, x0, centre, &o, &one, &c, "sa sphere, corner, 1 thread") == 0);
        CHECK(same_run(&r, &one, 2));
        CHECK(one.calls == one.evaluations && r.calls > r.evaluations);
        tf_done(&c);
    }
}

static void sa_reproducible(void)
{
    static const double lo[2] = { -5.12, -5.12 };
    static const double hi[2] = { 5.12, 5.12 };
    static const double x0[2] = { 2.2, 3.1 };
    opt_sa_options o;
    opt_result a;
    opt_result b;
    opt_result d;
    tf_ctx c;
    TEST_CASE("sa: same seed → identical run; another seed → a different run");
    opt_sa_defaults(&o);
    o.threads = 1;
    o.seed = 42;
    o.max_evals = 20000;
    CHECK(run_sa(rastrigin, 2, lo, hi, x0, NULL, &o, &a, &c, "sa seed 42") == 0);
    tf_done(&c);
    CHECK(run_sa(rastrigin, 2, lo, hi, x0, NULL, &o, &b, &c, "sa seed 42 again") == 0);
    tf_done(&c);
    o.seed = 43;
    CHECK(run_sa(rastrigin, 2, lo, hi, x0, NULL, &o, &d, &c, "sa seed 43") == 0);
    tf_done(&c);
    CHECK(same_run(&a, &b, 2));
    CHECK(!same_run(&a, &d, 2));
    CHECK(a.accepted != d.accepted || memcmp(a.x, d.x, sizeof a.x) != 0);
}

static void sa_threads(void)
{
    static const double lo[3] = { -5.12, -5.12, -5.12 };
    static const double hi[3] = { 5.12, 5.12, 5.12 };
    static const double x0[3] = { 3.3, -1.7, 4.4 };
    opt_sa_options o;
    opt_result one;
    opt_result four;
    tf_ctx c;
    TEST_CASE("sa: 1 and 4 threads give the identical run");
    opt_sa_defaults(&o);
    o.seed = 9;
    o.max_evals = 30000;
    o.threads = 1;
    CHECK(run_sa(rastrigin, 3, lo, hi, x0, NULL, &o, &one, &c, "sa 1 thread") == 0);
    tf_done(&c);
    o.threads = 4;
    CHECK(run_sa(rastrigin, 3, lo, hi, x0, NULL, &o, &four, &c, "sa 4 threads") == 0);
    CHECK(c.outside == 0);
    tf_done(&c);
    CHECK(same_run(&one, &four, 3));
    CHECK(one.threads == 1 && four.threads == 4);
    CHECK(four.calls > four.evaluations); /* speculation happened */
    CHECK(one.calls == one.evaluations);
}

static void sa_limits(void)
{
    static const double lo[2] = { -5, -5 };
    static const double hi[2] = { 5, 5 };
    static const double x0[2] = { 1, 1 };
    static const double bad_x0[2] = { 1, 6 };
    static const double bad_hi[2] = { 5, -6 };
    opt_sa_options o;
    opt_result r;
    tf_ctx c;
    opt_bounds b;
    TEST_CASE("sa: max_evals, max_iters and argument errors");
    opt_sa_defaults(&o);
    o.threads = 3;
    o.max_evals = 777;
    CHECK(run_sa(sphere, 2, lo, hi, x0, NULL, &o, &r, &c, "sa max_evals 777") == 0);
    CHECK(r.stop == OPT_STOP_MAX_EVALS);
    CHECK(r.evaluations == 777);
    CHECK(c.calls == r.calls && r.calls >= 777);
    tf_done(&c);
    o.max_evals = 0;
    o.max_iters = 2;
    CHECK(run_sa(sphere, 2, lo, hi, x0, NULL, &o, &r, &c, "sa max_iters 2") == 0);
    CHECK(r.stop == OPT_STOP_MAX_ITERS);
    CHECK(r.iterations == 2);
    /* 1 start + 20 T0 samples + 2 temperatures × nt 100 × ns 20 × n 2 */
    CHECK(r.evaluations == 1 + 20 + 2 * 100 * 20 * 2);
    tf_done(&c);
    tf_init(&c, sphere, 2, lo, hi);
    b.n = 2;
    b.lower = lo;
    b.upper = hi;
    CHECK(opt_sa_minimize(tf_eval, &c, &b, bad_x0, &o, &r) == -EINVAL);
    CHECK(r.stop == OPT_STOP_NONE);
    b.upper = bad_hi;
    CHECK(opt_sa_minimize(tf_eval, &c, &b, x0, &o, &r) == -EINVAL);
    b.upper = hi;
    b.n = 0;
    CHECK(opt_sa_minimize(tf_eval, &c, &b, x0, &o, &r) == -EINVAL);
    b.n = 2;
    o.rt = 1.5;
    CHECK(opt_sa_minimize(tf_eval, &c, &b, x0, &o, &r) == -EINVAL);
    CHECK(c.calls == 0);
    tf_done(&c);
}

/* ------------------------------------------------------------------ NM */

static int run_nm(double (*fn)(const double *, int, const double *), int n, const double *lo, const double *hi,
                  const double *x0, const double *centre, opt_nm_options *o, opt_result *r, tf_ctx *c,
                  const char *what)
{
    opt_bounds b;
    double t;
    int rc;
    tf_init(c, fn, n, lo, hi);
    if (centre != NULL) {
        memcpy(c->centre, centre, (size_t)n * sizeof *centre);
    }
    b.n = n;
    b.lower = lo;
    b.upper = hi;
    t = clock_mono_s();
    rc = opt_nm_minimize(tf_eval, c, &b, x0, o, r);
    t = clock_mono_s() - t;
    report(what, r, n, t);
    return rc;
}

static void nm_rosenbrock(void)
{
    static const double lo[2] = { -5, -5 };
    static const double hi[2] = { 5, 5 };
    static const double x0[2] = { -1.2, 1 };
    static const double one[2] = { 1, 1 };
    opt_nm_options o;
    opt_result r;
    tf_ctx c;
    TEST_CASE("nm: Rosenbrock from (-1.2, 1) reaches (1, 1) within 1e-3");
    opt_nm_defaults(&o);
    o.threads = 1;
    CHECK(run_nm(rosenbrock, 2, lo, hi, x0, NULL, &o, &r, &c, "nm rosenbrock 2-D") == 0);
    CHECK(r.stop == OPT_STOP_CONVERGED);
    CHECK_NEAR(max_abs_diff(r.x, one, 2), 0.0, 1e-3);
    CHECK_NEAR(r.f, 0.0, 1e-6);
    CHECK(c.outside == 0);
    CHECK(r.calls == r.evaluations && c.calls == r.calls);
    CHECK(r.evaluations < 400); /* fminsearch's default limit */
    tf_done(&c);
}

static void nm_sphere(void)
{
    static const double lo[5] = { -10, -10, -10, -10, -10 };
    static const double hi[5] = { 10, 10, 10, 10, 10 };
    static const double x0[5] = { 3, -4, 5, 1, -2 };
    static const double centre[5] = { 0.5, -1.5, 2.5, 0, 1 };
    opt_nm_options o;
    opt_result r;
    tf_ctx c;
    TEST_CASE("nm: shifted sphere 5-D within 1e-3 of its centre");
    opt_nm_defaults(&o);
    o.tol_x = 1e-6;
    o.tol_f = 1e-10;
    o.max_evals = 5000;
    o.max_iters = 5000;
    o.threads = 1;
    CHECK(run_nm(sphere, 5, lo, hi, x0, centre, &o, &r, &c, "nm sphere 5-D") == 0);
    CHECK(r.stop == OPT_STOP_CONVERGED);
    CHECK_NEAR(max_abs_diff(r.x, centre, 5), 0.0, 1e-3);
    CHECK_NEAR(r.f, 0.0, 1e-8);
    CHECK(c.outside == 0);
    tf_done(&c);
}

static void nm_random_starts(void)
{
    static const double lo[3] = { -2, -1, 0 };
    static const double hi[3] = { 2, 3, 10 };
    static const double centre[3] = { -0.7, 2.2, 7.5 };
    opt_nm_options o;
    opt_result r;
    tf_ctx c;
    int k;
    TEST_CASE("nm: shifted sphere 3-D from 8 random starts, each within 1e-3");
    opt_nm_defaults(&o);
    o.threads = 1;
    o.tol_x = 1e-6;
    o.tol_f = 1e-10;
    o.max_evals = 2000;
    o.max_iters = 2000;
    for (k = 0; k < 8; ++k) {
        double x0[3];
        int i;
        for (i = 0; i < 3; ++i) {
            x0[i] = check_rand_uniform(lo[i], hi[i]);
        }
        CHECK(run_nm(sphere, 3, lo, hi, x0, centre, &o, &r, &c, "nm sphere 3-D, random start") == 0);
        CHECK(r.stop == OPT_STOP_CONVERGED);
        CHECK_NEAR(max_abs_diff(r.x, centre, 3), 0.0, 1e-3);
        CHECK(c.outside == 0);
        tf_done(&c);
    }
}

static void nm_bounds(void)
{
    static const double lo[3] = { -1, -1, 0.25 };
    static const double hi[3] = { 1, 1, 0.25 }; /* third parameter fixed */
    static const double x0[3] = { 0.9, -0.95, 0.25 };
    static const double centre[3] = { 4, -0.3, 2 };
    static const double expect[3] = { 1, -0.3, 0.25 };
    opt_nm_options o;
    opt_result r;
    tf_ctx c;
    TEST_CASE("nm: optimum on a bound and a fixed parameter, never an evaluation outside");
    opt_nm_defaults(&o);
    o.threads = 1;
    CHECK(run_nm(sphere, 3, lo, hi, x0, centre, &o, &r, &c, "nm sphere, optimum on x1 = 1") == 0);
    CHECK(r.stop == OPT_STOP_CONVERGED);
    CHECK_NEAR(max_abs_diff(r.x, expect, 3), 0.0, 1e-3);
    CHECK(r.x[2] == 0.25);
    CHECK(c.outside == 0);
    tf_done(&c);
}

static void nm_threads(void)
{
    static const double lo[4] = { -3, -3, -3, -3 };
    static const double hi[4] = { 3, 3, 3, 3 };
    static const double x0[4] = { -1.2, 1, -1.2, 1 };
    opt_nm_options o;
    opt_result one;
    opt_result again;
    opt_result four;
    opt_result two;
    tf_ctx c;
    TEST_CASE("nm: deterministic, and 1, 2 and 4 threads give the identical run");
    opt_nm_defaults(&o);
    o.threads = 1;
    CHECK(run_nm(rosenbrock, 4, lo, hi, x0, NULL, &o, &one, &c, "nm rosenbrock 4-D, 1 thread") == 0);
    tf_done(&c);
    CHECK(run_nm(rosenbrock, 4, lo, hi, x0, NULL, &o, &again, &c, "nm rosenbrock 4-D, again") == 0);
    tf_done(&c);
    o.threads = 2;
    CHECK(run_nm(rosenbrock, 4, lo, hi, x0, NULL, &o, &two, &c, "nm rosenbrock 4-D, 2 threads") == 0);
    tf_done(&c);
    o.threads = 4;
    CHECK(run_nm(rosenbrock, 4, lo, hi, x0, NULL, &o, &four, &c, "nm rosenbrock 4-D, 4 threads") == 0);
    CHECK(c.outside == 0);
    CHECK(c.calls == four.calls);
    tf_done(&c);
    CHECK(same_run(&one, &again, 4));
    CHECK(same_run(&one, &two, 4));
    CHECK(same_run(&one, &four, 4));
    CHECK(four.calls > four.evaluations);
}

static void nm_limits_and_nan(void)
{
    static const double lo[2] = { -5, -5 };
    static const double hi[2] = { 5, 5 };
    static const double x0[2] = { -1.2, 1 };
    static const double x0b[2] = { 3, 3 };
    static const double centre[2] = { -2, -2 };
    opt_nm_options o;
    opt_result r;
    tf_ctx c;
    TEST_CASE("nm: max_evals stops it; NaN is read as +inf");
    opt_nm_defaults(&o);
    o.threads = 1;
    o.max_evals = 50;
    CHECK(run_nm(rosenbrock, 2, lo, hi, x0, NULL, &o, &r, &c, "nm max_evals 50") == 0);
    CHECK(r.stop == OPT_STOP_MAX_EVALS);
    CHECK(r.evaluations >= 50 && r.evaluations <= 52); /* a shrink may overrun by n */
    tf_done(&c);
    opt_nm_defaults(&o);
    o.threads = 1;
    o.max_iters = 10;
    CHECK(run_nm(rosenbrock, 2, lo, hi, x0, NULL, &o, &r, &c, "nm max_iters 10") == 0);
    CHECK(r.stop == OPT_STOP_MAX_ITERS && r.iterations == 10);
    tf_done(&c);
    /* NaN ("simulation failed") on a disc between the start and the minimum */
    opt_nm_defaults(&o);
    o.threads = 1;
    tf_init(&c, sphere, 2, lo, hi);
    {
        opt_bounds b;
        b.n = 2;
        b.lower = lo;
        b.upper = hi;
        memcpy(c.centre, centre, sizeof centre);
        c.nan_radius = 1.0;
        c.nan_at[0] = 0.5;
        c.nan_at[1] = 0.5;
        CHECK(opt_nm_minimize(tf_eval, &c, &b, x0b, &o, &r) == 0);
        report("nm sphere with a NaN disc", &r, 2, 0.0);
    }
    CHECK(isfinite(r.f));
    CHECK_NEAR(max_abs_diff(r.x, centre, 2), 0.0, 1e-3);
    tf_done(&c);
}

/* Run NM with stderr sent to a temporary file; returns what was written. */
static size_t progress_capture(opt_progress_mode mode, char *buf, size_t cap)
{
    static const double lo[2] = { -5, -5 };
    static const double hi[2] = { 5, 5 };
    static const double x0[2] = { -1.2, 1 };
    opt_nm_options o;
    opt_result r;
    tf_ctx c;
    FILE *tmp = tmpfile();
    int saved = dup(fileno(stderr));
    size_t len = 0;
    if (tmp == NULL || saved < 0) {
        return (size_t)-1;
    }
    fflush(stderr);
    dup2(fileno(tmp), fileno(stderr));
    opt_nm_defaults(&o);
    o.threads = 1;
    o.progress = mode;
    o.label = "banana";
    run_nm(rosenbrock, 2, lo, hi, x0, NULL, &o, &r, &c, "nm with progress");
    tf_done(&c);
    fflush(stderr);
    dup2(saved, fileno(stderr));
    close(saved);
    rewind(tmp);
    len = fread(buf, 1, cap - 1, tmp);
    buf[len] = '\0';
    fclose(tmp);
    return len;
}

static void progress_bar(void)
{
    char buf[4096];
    size_t len;
    TEST_CASE("progress bar: drawn when ON, silent when OFF or AUTO off a terminal");
    len = progress_capture(OPT_PROGRESS_ON, buf, sizeof buf);
    CHECK(len > 0 && len != (size_t)-1);
    CHECK(buf[0] == '\r');
    CHECK(strstr(buf, "banana [") != NULL);
    CHECK(strstr(buf, "/400 evals, best ") != NULL); /* 200n evaluations for n = 2 */
    CHECK(len > 0 && buf[len - 1] == '\n');
    CHECK(progress_capture(OPT_PROGRESS_OFF, buf, sizeof buf) == 0);
    CHECK(progress_capture(OPT_PROGRESS_AUTO, buf, sizeof buf) == 0); /* stderr is a file here */
}

int main(void)
{
    const char *v = getenv("OPT_TEST_VERBOSE");
    verbose = (v != NULL && v[0] == '1');
    sa_sphere();
    sa_rastrigin();
    sa_ackley();
    sa_bounds();
    sa_reproducible();
    sa_threads();
    sa_limits();
    nm_rosenbrock();
    nm_sphere();
    nm_random_starts();
    nm_bounds();
    nm_threads();
    nm_limits_and_nan();
    progress_bar();
    return test_summary("test_opt");
}
