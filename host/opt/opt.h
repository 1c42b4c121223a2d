/*
 * opt.h — bounded, reproducible minimisers for the thesis-reproduction
 * harness: simulated annealing after Corana et al. (1987), the thesis's
 * choice for parameter fits, and Nelder–Mead simplex (MatLab fminsearch),
 * its choice for activation timings (Mills 2005, §3.7, §7.3.8).
 *
 * Usage, in four lines:
 *
 *     opt_sa_options o;  opt_result r;
 *     opt_sa_defaults(&o);  o.seed = 7;
 *     opt_bounds b = { n, lower, upper };
 *     if (opt_sa_minimize(f, ctx, &b, x0, &o, &r) == 0) use(r.x, r.f);
 *
 * The objective. f(x, ctx) returns the value to minimise at x (n values,
 * always inside the bounds). It is called CONCURRENTLY from several
 * threads with the same ctx, so it must not modify shared state without
 * its own locking, and it must be deterministic: the same x must give the
 * same value bit for bit, whatever else runs at the time. Both optimisers
 * evaluate batches of candidates in parallel and consume the results in a
 * fixed order, so given a seed the result is identical for any thread
 * count — as long as f is deterministic. A NaN from f is read as +infinity
 * (worse than any number), so a failed simulation can return NAN.
 *
 * Counting. `evaluations` is what the sequential algorithm evaluates; it
 * decides max_evals and does not depend on the thread count. `calls` is
 * how often f was actually called: with more than one thread both
 * optimisers evaluate speculatively (candidates the sequential algorithm
 * might need next), so calls >= evaluations.
 *
 * Return values: 0 on success (see result.stop for why it stopped),
 * -EINVAL for bad arguments (n out of range, lower > upper, x0 outside the
 * bounds, bad options), -ENOMEM when workspace or threads cannot be had.
 */
#ifndef LM_OPT_OPT_H
#define LM_OPT_OPT_H

#define OPT_MAX_DIM 64
#define OPT_SA_MAX_NEPS 64

/* Must be safe to call concurrently; see above. */
typedef double (*opt_objective)(const double *x, void *ctx);

typedef struct opt_bounds {
    int n;               /* number of parameters, 1..OPT_MAX_DIM */
    const double *lower; /* n values, lower[i] <= upper[i] */
    const double *upper; /* n values */
} opt_bounds;

typedef enum opt_stop {
    OPT_STOP_NONE = 0,    /* not run (an argument error was returned) */
    OPT_STOP_CONVERGED,   /* the algorithm's own tolerance test passed */
    OPT_STOP_MAX_EVALS,   /* evaluations reached max_evals */
    OPT_STOP_MAX_ITERS    /* iterations reached max_iters */
} opt_stop;

typedef struct opt_result {
    double x[OPT_MAX_DIM]; /* best point found (inside the bounds) */
    double f;              /* f(x) */
    long evaluations;      /* evaluations of the sequential algorithm */
    long calls;            /* calls of f actually made (>= evaluations) */
    long iterations;       /* SA: temperature reductions; NM: simplex iterations */
    opt_stop stop;
    int threads;           /* evaluating threads used */
    /* simulated annealing only (0 for Nelder–Mead) */
    long accepted;         /* accepted trial points */
    long redrawn;          /* trial coordinates that fell outside the bounds */
    double temperature;    /* final temperature */
} opt_result;

/* Progress bar on stderr: AUTO draws it only when stderr is a terminal. */
typedef enum opt_progress_mode {
    OPT_PROGRESS_AUTO = 0,
    OPT_PROGRESS_OFF,
    OPT_PROGRESS_ON
} opt_progress_mode;

/* --- simulated annealing (Corana, Marchesi, Martini & Ridella 1987) ---
 *
 * The algorithm as implemented by Goffe, Ferrier & Rogers (1994, netlib
 * opt/simann.f), for minimisation. From the current point one coordinate
 * at a time is perturbed uniformly within ±vm[i]; downhill (or equal)
 * trials are accepted, uphill ones with probability exp(-Δf/T). After
 * ns sweeps over the coordinates each step vm[i] is adjusted from its
 * acceptance ratio ρ so that about half of the trials are accepted:
 * ρ > 0.6 → vm·(1 + c(ρ−0.6)/0.4); ρ < 0.4 → vm/(1 + c(0.4−ρ)/0.4);
 * vm is capped at the bound width. After nt adjustments T ← rt·T and the
 * search restarts from the best point. It stops when the final value of
 * each of the last neps temperatures is within eps of the current one and
 * of the best.
 *
 * Bounds: a trial coordinate outside [lower, upper] is REDRAWN uniformly
 * inside the bounds (Corana's and Goffe's rule; result.redrawn counts
 * them), so f never sees a point outside the bounds.
 *
 * Random numbers: trial k uses counter-based numbers u(seed, k, stream)
 * (SplitMix64 of seed and index), not a stream, which is what makes the
 * parallel evaluation reproducible. Results therefore differ from
 * simann.f's RANMAR sequence, not in the algorithm.
 *
 * Parallelism: with W threads, W consecutive trials are generated on the
 * assumption that the ones before them are rejected, evaluated at once,
 * and consumed in index order; at the first acceptance the rest are
 * discarded and regenerated from the new point. This is exactly the
 * sequential algorithm. Because about half of all trials are accepted,
 * the speed-up is at most about 2 whatever W is.
 */
typedef struct opt_sa_options {
    unsigned long long seed;
    double t0;          /* initial temperature; <= 0: estimated (see below) */
    double rt;          /* temperature reduction factor r_T (0.85) */
    int ns;             /* sweeps between step adjustments N_S (20) */
    int nt;             /* step adjustments per temperature N_T; 0: max(100, 5n) */
    int neps;           /* temperatures compared for termination N_eps (4), <= OPT_SA_MAX_NEPS */
    double eps;         /* termination tolerance on f (1e-6) */
    double c;           /* step-adjustment factor c_i (2.0) */
    const double *vm0;  /* initial steps; NULL: half the bound width */
    long max_evals;     /* 0: no limit */
    long max_iters;     /* temperature reductions; 0: no limit */
    int threads;        /* evaluating threads; 0: online processors */
    opt_progress_mode progress;
    const char *label;  /* progress-bar label; NULL: "SA" */
} opt_sa_options;

/* Corana's recommended settings; seed 1, t0 estimated, no eval limit. */
void opt_sa_defaults(opt_sa_options *o);

/* t0 <= 0 is estimated as the standard deviation of f over
 * max(20, 10n) points drawn uniformly inside the bounds (a common rule,
 * e.g. White 1984: the initial T should be of the order of the spread of
 * f so that most uphill moves are accepted at first). Those evaluations
 * count in result.evaluations. */
int opt_sa_minimize(opt_objective f, void *ctx, const opt_bounds *b, const double *x0,
                    const opt_sa_options *o, opt_result *r);

/* --- Nelder–Mead simplex, as MatLab's fminsearch (Lagarias et al. 1998) ---
 *
 * Coefficients reflection 1, expansion 2, contraction 0.5, shrink 0.5;
 * the same order of tests and the same stopping rule as fminsearch: stop
 * when max|f_i − f_best| <= tol_f AND max|x_i − x_best| <= tol_x over the
 * vertices (x in the caller's units), or at max_evals / max_iters.
 *
 * Bounds: the simplex lives in an unbounded space z with
 * x = lower + (upper − lower)(1 + sin z)/2 (the transform of D'Errico's
 * fminsearchbnd). Every point f sees is therefore inside the bounds — as
 * the thesis's simplex: "calculated trials outside the bounds are not
 * made" — and a simplex can reach a bound without collapsing onto it,
 * which clamping would do. A parameter with lower == upper stays fixed.
 *
 * Initial simplex: x0 and x0 + step_i·e_i, step_i = step0[i] or, when
 * step0 is NULL, 5 % of the bound width (fminsearch uses 5 % of x0, which
 * makes the simplex depend on where a unit's zero is); a vertex that
 * would leave the bounds is put at x0 − step_i instead.
 *
 * Parallelism: the n+1 initial vertices and the n points of a shrink are
 * evaluated at once; with two or more threads each iteration also
 * evaluates the reflection, expansion and both contractions at once and
 * then takes fminsearch's decisions in order, so one iteration costs one
 * evaluation time instead of two. No random numbers are used.
 */
typedef struct opt_nm_options {
    double tol_x;        /* 1e-4, in x units */
    double tol_f;        /* 1e-4 */
    long max_evals;      /* 0: 200n (fminsearch) */
    long max_iters;      /* 0: 200n (fminsearch) */
    const double *step0; /* initial simplex steps in x units; NULL: 5 % of width */
    int threads;         /* evaluating threads; 0: online processors */
    opt_progress_mode progress;
    const char *label;   /* progress-bar label; NULL: "NM" */
} opt_nm_options;

void opt_nm_defaults(opt_nm_options *o);

int opt_nm_minimize(opt_objective f, void *ctx, const opt_bounds *b, const double *x0,
                    const opt_nm_options *o, opt_result *r);

/* "converged", "max_evals", ... for reports. */
const char *opt_stop_name(opt_stop s);

/* Number of online processors (>= 1): the default thread count. */
int opt_default_threads(void);

#endif
