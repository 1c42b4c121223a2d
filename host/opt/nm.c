/*
 * nm.c — Nelder–Mead simplex with MatLab fminsearch's rules
 * (Lagarias, Reeds, Wright & Wright 1998), in the bounded transform of
 * opt.h.
 *
 * The simplex is kept in z (the unbounded coordinates) and sorted by f
 * after every iteration with a stable sort, as fminsearch does. Each
 * candidate of an iteration — reflection xr, expansion xe, outside
 * contraction xc, inside contraction xcc — depends only on the simplex,
 * so with spare threads they are evaluated together with xr before the
 * decisions are taken; which one the sequential algorithm then uses is
 * unchanged. With fewer than four threads the spare ones go first to the
 * kind of step the previous iteration took (the likeliest next one), a
 * choice that depends only on the history and so never on timing.
 */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "opt.h"
#include "internal.h"
#include "pool.h"
#include "progress.h"

enum { CAND_R = 0, CAND_E, CAND_C, CAND_CC, N_CAND };

typedef struct nm_state {
    const opt_bounds *b;
    int n;
    opt_objective f;
    void *ctx;
    opt_pool *pool;
    double *z;      /* (n+1) × n vertices, best first */
    double *fv;     /* n+1 */
    double *xbuf;   /* up to max(n+1, N_CAND) points in x */
    double *fbuf;
    double *tmp;    /* one vertex */
    int last;       /* candidate the previous iteration used (prefetch hint) */
    long evals;
    long calls;
    opt_progress pg;
} nm_state;

static double width(const nm_state *s, int i)
{
    return s->b->upper[i] - s->b->lower[i];
}

static double x_of_z(const nm_state *s, int i, double z)
{
    double lo = s->b->lower[i];
    double hi = s->b->upper[i];
    return opt_clamp(lo + (hi - lo) * 0.5 * (1.0 + sin(z)), lo, hi);
}

static double z_of_x(const nm_state *s, int i, double x)
{
    double w = width(s, i);
    double u;
    if (w <= 0.0) {
        return 0.0;
    }
    u = opt_clamp(2.0 * (x - s->b->lower[i]) / w - 1.0, -1.0, 1.0);
    return asin(u);
}

static void to_x(const nm_state *s, const double *z, double *x)
{
    int i;
    for (i = 0; i < s->n; ++i) {
        x[i] = x_of_z(s, i, z[i]);
    }
}

/* Evaluate m points given in z (each n long, at zs[j]) into fs[j]. */
static void eval_z(nm_state *s, const double *const *zs, int m, double *fs)
{
    int j;
    for (j = 0; j < m; ++j) {
        to_x(s, zs[j], s->xbuf + (size_t)j * (size_t)s->n);
    }
    opt_pool_eval(s->pool, s->f, s->ctx, s->xbuf, s->n, m, s->fbuf);
    for (j = 0; j < m; ++j) {
        fs[j] = s->fbuf[j];
    }
    s->calls += m;
}

static double *vertex(nm_state *s, int j)
{
    return s->z + (size_t)j * (size_t)s->n;
}

/* Stable insertion sort of the vertices by f (MatLab's sort is stable). */
static void sort_simplex(nm_state *s)
{
    int j;
    for (j = 1; j <= s->n; ++j) {
        double fj = s->fv[j];
        int i = j - 1;
        if (!(s->fv[i] > fj)) {
            continue;
        }
        memcpy(s->tmp, vertex(s, j), (size_t)s->n * sizeof *s->tmp);
        while (i >= 0 && s->fv[i] > fj) {
            memcpy(vertex(s, i + 1), vertex(s, i), (size_t)s->n * sizeof *s->tmp);
            s->fv[i + 1] = s->fv[i];
            --i;
        }
        memcpy(vertex(s, i + 1), s->tmp, (size_t)s->n * sizeof *s->tmp);
        s->fv[i + 1] = fj;
    }
}

/* spacing of doubles at |v|, MatLab's eps(v) */
static double ulp(double v)
{
    double a = fabs(v);
    if (!isfinite(a)) {
        return 0.0;
    }
    return nextafter(a, HUGE_VAL) - a;
}

/* max(tol, 10·eps(v)), fminsearch's floor under a tolerance */
static double tol_floor(double tol, double v)
{
    double floor_v = 10.0 * ulp(v);
    return (tol > floor_v) ? tol : floor_v;
}

/* fminsearch's test, with the x spread measured in the caller's units. */
static int converged(const nm_state *s, double tol_x, double tol_f)
{
    double f_spread = 0.0;
    double x_spread = 0.0;
    double x_best_max = -HUGE_VAL;
    int i;
    int j;
    for (j = 1; j <= s->n; ++j) {
        double d = fabs(s->fv[0] - s->fv[j]);
        if (!(d <= f_spread)) {
            f_spread = d; /* NaN (inf − inf) leaves it unconverged */
        }
    }
    for (i = 0; i < s->n; ++i) {
        double x0 = x_of_z(s, i, s->z[i]);
        if (x0 > x_best_max) {
            x_best_max = x0;
        }
        for (j = 1; j <= s->n; ++j) {
            double d = fabs(x_of_z(s, i, s->z[(size_t)j * (size_t)s->n + (size_t)i]) - x0);
            if (d > x_spread) {
                x_spread = d;
            }
        }
    }
    return f_spread <= tol_floor(tol_f, s->fv[0]) && x_spread <= tol_floor(tol_x, x_best_max);
}

/* The candidates of one iteration and which of them are already known. */
typedef struct nm_cands {
    double z[N_CAND][OPT_MAX_DIM];
    double f[N_CAND];
    int have[N_CAND];
} nm_cands;

static void make_cands(nm_state *s, nm_cands *cd)
{
    const double *worst = vertex(s, s->n);
    int i;
    int j;
    for (i = 0; i < s->n; ++i) {
        double xbar = 0.0;
        for (j = 0; j < s->n; ++j) {
            xbar += s->z[(size_t)j * (size_t)s->n + (size_t)i];
        }
        xbar /= s->n;
        /* fminsearch: rho = 1, chi = 2, psi = 0.5 */
        cd->z[CAND_R][i] = 2.0 * xbar - worst[i];
        cd->z[CAND_E][i] = 3.0 * xbar - 2.0 * worst[i];
        cd->z[CAND_C][i] = 1.5 * xbar - 0.5 * worst[i];
        cd->z[CAND_CC][i] = 0.5 * xbar + 0.5 * worst[i];
    }
    for (j = 0; j < N_CAND; ++j) {
        cd->have[j] = 0;
    }
}

/* Evaluate the reflection and, with spare threads, the likeliest others
 * in one batch. `last` is the candidate the previous iteration used. */
static void prefetch(nm_state *s, nm_cands *cd, int last)
{
    int order[N_CAND] = { CAND_R, CAND_E, CAND_CC, CAND_C };
    const double *zs[N_CAND] = { NULL, NULL, NULL, NULL };
    double fs[N_CAND];
    int m = opt_pool_threads(s->pool);
    int k = 0;
    int j;
    static const int rest[] = { CAND_E, CAND_CC, CAND_C };
    order[k++] = CAND_R;
    if (last != CAND_R) {
        order[k++] = last;
    }
    for (j = 0; j < 3; ++j) {
        if (rest[j] != last) {
            order[k++] = rest[j];
        }
    }
    if (m > N_CAND) {
        m = N_CAND;
    }
    for (j = 0; j < m; ++j) {
        zs[j] = cd->z[order[j]];
    }
    eval_z(s, zs, m, fs);
    for (j = 0; j < m; ++j) {
        cd->f[order[j]] = fs[j];
        cd->have[order[j]] = 1;
    }
}

/* f of candidate c as the sequential algorithm asks for it: evaluated now
 * unless prefetched; counted once either way. */
static double cand_f(nm_state *s, nm_cands *cd, int c)
{
    if (!cd->have[c]) {
        const double *zs[1];
        zs[0] = cd->z[c];
        eval_z(s, zs, 1, &cd->f[c]);
        cd->have[c] = 1;
    }
    s->evals++;
    return cd->f[c];
}

static void take(nm_state *s, const nm_cands *cd, int c)
{
    memcpy(vertex(s, s->n), cd->z[c], (size_t)s->n * sizeof s->z[0]);
    s->fv[s->n] = cd->f[c];
}

static void shrink(nm_state *s)
{
    const double *zs[OPT_MAX_DIM];
    int i;
    int j;
    for (j = 1; j <= s->n; ++j) {
        double *v = vertex(s, j);
        for (i = 0; i < s->n; ++i) {
            v[i] = s->z[i] + 0.5 * (v[i] - s->z[i]);
        }
        zs[j - 1] = v;
    }
    eval_z(s, zs, s->n, s->fv + 1);
    s->evals += s->n;
}

/* One fminsearch iteration; returns the candidate it tried last (the
 * contraction before a shrink). */
static int iterate(nm_state *s)
{
    nm_cands cd;
    double fr;
    int used;
    make_cands(s, &cd);
    prefetch(s, &cd, s->last);
    fr = cand_f(s, &cd, CAND_R);
    if (fr < s->fv[0]) {
        used = (cand_f(s, &cd, CAND_E) < fr) ? CAND_E : CAND_R;
        take(s, &cd, used);
    } else if (fr < s->fv[s->n - 1]) {
        used = CAND_R;
        take(s, &cd, used);
    } else if (fr < s->fv[s->n]) {
        used = CAND_C;
        if (cand_f(s, &cd, CAND_C) <= fr) {
            take(s, &cd, used);
        } else {
            shrink(s);
        }
    } else {
        used = CAND_CC;
        if (cand_f(s, &cd, CAND_CC) < s->fv[s->n]) {
            take(s, &cd, used);
        } else {
            shrink(s);
        }
    }
    sort_simplex(s);
    return used;
}

/* x0 and x0 + step_i e_i (or − step_i when that leaves the bounds). */
static void initial_simplex(nm_state *s, const double *x0, const double *step0)
{
    const double *zs[OPT_MAX_DIM + 1];
    int i;
    int j;
    for (j = 0; j <= s->n; ++j) {
        double *v = vertex(s, j);
        for (i = 0; i < s->n; ++i) {
            v[i] = z_of_x(s, i, x0[i]);
        }
        zs[j] = v;
    }
    for (j = 1; j <= s->n; ++j) {
        int c = j - 1;
        double lo = s->b->lower[c];
        double hi = s->b->upper[c];
        double step = (step0 != NULL) ? step0[c] : 0.05 * width(s, c);
        double x = x0[c] + step;
        if (x > hi) {
            x = x0[c] - step;
            if (x < lo) {
                x = (hi - x0[c] > x0[c] - lo) ? hi : lo; /* step wider than the box */
            }
        }
        vertex(s, j)[c] = z_of_x(s, c, x);
    }
    eval_z(s, zs, s->n + 1, s->fv);
    s->evals += s->n + 1;
    sort_simplex(s);
}

static int check_options(const opt_nm_options *o, const opt_bounds *b)
{
    int i;
    if (!(o->tol_x >= 0.0) || !(o->tol_f >= 0.0) || o->max_evals < 0 || o->max_iters < 0 || o->threads < 0) {
        return 0;
    }
    if (o->step0 != NULL) {
        for (i = 0; i < b->n; ++i) {
            if (!(o->step0[i] >= 0.0) || !isfinite(o->step0[i])) {
                return 0;
            }
        }
    }
    return 1;
}

static opt_stop run(nm_state *s, const opt_nm_options *o, long *iterations)
{
    long max_evals = (o->max_evals > 0) ? o->max_evals : 200L * s->n;
    long max_iters = (o->max_iters > 0) ? o->max_iters : 200L * s->n;
    *iterations = 0;
    for (;;) {
        if (converged(s, o->tol_x, o->tol_f)) {
            return OPT_STOP_CONVERGED;
        }
        if (s->evals >= max_evals) {
            return OPT_STOP_MAX_EVALS;
        }
        if (*iterations >= max_iters) {
            return OPT_STOP_MAX_ITERS;
        }
        s->last = iterate(s);
        ++*iterations;
        opt_progress_update(&s->pg, s->evals, s->fv[0]);
    }
}

int opt_nm_minimize(opt_objective f, void *ctx, const opt_bounds *b, const double *x0,
                    const opt_nm_options *o, opt_result *r)
{
    nm_state s;
    int m;
    int rc = -ENOMEM;
    if (r == NULL) {
        return -EINVAL;
    }
    opt_result_clear(r);
    if (f == NULL || o == NULL || x0 == NULL || !opt_check_problem(b, x0) || !check_options(o, b)) {
        return -EINVAL;
    }
    memset(&s, 0, sizeof s);
    s.b = b;
    s.n = b->n;
    s.f = f;
    s.ctx = ctx;
    s.last = CAND_E;
    s.pool = opt_pool_create(o->threads);
    if (s.pool == NULL) {
        return -ENOMEM;
    }
    m = (s.n + 1 > N_CAND) ? s.n + 1 : N_CAND;
    s.z = malloc((size_t)(s.n + 1) * (size_t)s.n * sizeof *s.z);
    s.fv = malloc((size_t)(s.n + 1) * sizeof *s.fv);
    s.xbuf = malloc((size_t)m * (size_t)s.n * sizeof *s.xbuf);
    s.fbuf = malloc((size_t)m * sizeof *s.fbuf);
    s.tmp = malloc((size_t)s.n * sizeof *s.tmp);
    if (s.z != NULL && s.fv != NULL && s.xbuf != NULL && s.fbuf != NULL && s.tmp != NULL) {
        long max_evals = (o->max_evals > 0) ? o->max_evals : 200L * s.n;
        opt_progress_begin(&s.pg, o->progress, (o->label != NULL) ? o->label : "NM", max_evals);
        initial_simplex(&s, x0, o->step0);
        r->stop = run(&s, o, &r->iterations);
        to_x(&s, s.z, r->x);
        r->f = s.fv[0];
        r->evaluations = s.evals;
        r->calls = s.calls;
        r->threads = opt_pool_threads(s.pool);
        opt_progress_end(&s.pg, s.evals, s.fv[0]);
        rc = 0;
    }
    free(s.z);
    free(s.fv);
    free(s.xbuf);
    free(s.fbuf);
    free(s.tmp);
    opt_pool_destroy(s.pool);
    return rc;
}
