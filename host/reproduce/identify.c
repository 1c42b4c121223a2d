/*
 * identify.c — readings and the identification of the lost touchdown
 * quantities (see identify.h).
 *
 * Why the bounds are what they are:
 *   - Orientation. The joint angles of Table 4.19 fix the posture; what
 *     Figure 4.28 took with it is how that posture is turned about the MP
 *     joint, i.e. where the CoM is relative to the feet. We search the CoM
 *     offset over the range in which the sole is pitched between 0° (a
 *     flat-footed touchdown: heel and MP together; a heel-first touchdown
 *     does not happen in these landings, §5.3.5 describes the toes touching
 *     first) and ID_PITCH_MAX_DEG = 60° toes-down (with Table 4.19's MP
 *     angles of 156–164° the toe segment then points 36–44° down: steeper
 *     would be a landing on the tips of the toes).
 *   - Angular momentum. It is conserved in flight, so at touchdown it has
 *     the sense of the skill's somersault: forward for the front somersault
 *     and the handspring, backward for the back somersault and the
 *     Tsukahara (§4.2.22 names them forward- and backward-rotating). Its
 *     size is at most ID_H_MAX_KGM2PS = 80 kg m²/s: about 6.5 rad/s in the
 *     landing posture (≈ 12 kg m² about the CoM), the rate of a fast layout
 *     somersault and twice what a single somersault completed in the
 *     ≈ 0.8 s flight from the 1.35 m vault (§4.2.22) needs in the tuck.
 *   - MP rate. Not measured (Table 4.20 lists four joints), but not free
 *     either: the MP joint is passive (§4.2.16: a 12 N m/rad spring and a
 *     0.5 N m s/rad damper, no muscle) and the toes' inertia about it is
 *     0.29 g m², so any motion of the toes relative to the foot decays in
 *     I/c ≈ 0.6 ms of flight, and the spring's rest angle is the touchdown
 *     angle: at touchdown the relative rate is 0. It stays in x (so the
 *     report shows every touchdown quantity the text does not print) with
 *     the bounds [0, 0]. (Freed to ±250 °/s, Table 4.20's largest joint rate,
 *     the fit used it — the handspring's went to the bound — and the back
 *     somersault's identified state then split the fixed-point and double
 *     builds by 0.14° through the toes' stop: a rate the physics excludes
 *     was buying a numerically fragile landing.)
 *   - Feet not moving toward the vault (§5.3.5: "Analysis of the
 *     displacement data from Vicon does not show any movement in the
 *     direction of the vault horse prior to landing"; the thesis's model
 *     does not reproduce the initial positive HGRF peak of the backward
 *     vaults, and the forward skills show none): the MP joint's horizontal
 *     velocity at touchdown, in the travel direction, is not negative.
 *   - Heel contact (§5.3.5, backward-rotating vaults: "as the toes
 *     initially contacts the mat's surface ... A few milliseconds later the
 *     heel contacts"): within ID_HEEL_LAG_MAX_S = 10 ms of the first
 *     contact for the back somersault and the Tsukahara.
 * The two constraints enter as penalties that grow by (violation / scale)²
 * with scales of 0.01 m/s and 1 ms: a violation of 0.05 m/s or 5 ms costs
 * 25, as much as five tolerances of one outcome.
 */
#include "identify.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/clock.h"
#include "host/opt/opt.h"
#include "host/model/gm_run.h"
#include "host/model/touchdown.h"

#define CONSTRAINT_V_SCALE_MPS 0.01
#define CONSTRAINT_T_SCALE_S 0.001
#define MP_STOP_MIN_DEG 150.0 /* data/gymnast/model.ini's estimate (issue 3) */
#define MP_STOP_MAX_DEG 220.0
#define MP_FREE_MIN_DEG 0.0   /* no stop within any landing */
#define MP_FREE_MAX_DEG 360.0

const char *const id_mat_names[ID_N_MAT] = { "hunt-crossley", "kelvin-voigt" };
const char *const id_flex_names[ID_N_FLEX] = { "doubled", "printed", "off" };
const char *const id_contact_names[ID_N_CONTACT] = { "columns", "chain" };
const char *const id_mp_names[ID_N_MP] = { "stop", "free" };
const char *const id_trial_names[ID_N_TRIALS] = { "front-somersault", "back-somersault", "handspring", "tsukahara" };
/* §4.2.22: the standing front somersault and the handspring rotate forward,
 * the standing back somersault and the Tsukahara backward */
static const int forward_rotation[ID_N_TRIALS] = { 1, 0, 1, 0 };

const char *const id_q_names[ID_NQ] = {
    "peak_vgrf_n", "peak_hgrf_n", "end_com_vy_mps", "end_com_vx_mps", "peak_ankle_jrf_n", "peak_knee_jrf_n",
    "peak_hip_jrf_n", "peak_ankle_ext_force_n", "peak_knee_ext_force_n", "peak_hip_ext_force_n",
    "peak_shank_torque_nm", "peak_thigh_torque_nm"
};
static const int q_of[ID_NQ] = {
    GQ_PEAK_VGRF, GQ_PEAK_HGRF, GQ_END_VY, GQ_END_VX, GQ_PEAK_ANKLE_JRF, GQ_PEAK_KNEE_JRF, GQ_PEAK_HIP_JRF,
    GQ_PEAK_ANKLE_EXT_F, GQ_PEAK_KNEE_EXT_F, GQ_PEAK_HIP_EXT_F, GQ_PEAK_SHANK_T, GQ_PEAK_THIGH_T
};
/* issue 12's tolerances */
static const double q_tol[ID_NQ] = { 0.15, 0.40, 0.5, 0.5, 0.30, 0.30, 0.30, 0.30, 0.30, 0.30, 0.50, 0.50 };
static const int q_rel[ID_NQ] = { 1, 1, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1 };
static const int q_acc[ID_NQ] = { 1, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 1 };

int id_trial_load(id_trial *tr, const char *data_root, int t)
{
    int errors;
    int i;
    memset(tr, 0, sizeof *tr);
    tr->name = id_trial_names[t];
    errors = gm_load(data_root, tr->name, 3, &tr->data, &tr->refs);
    if (errors != 0) {
        return errors;
    }
    tr->forward_rotation = forward_rotation[t];
    for (i = 0; i < ID_NQ; ++i) {
        const gm_ref *r = &tr->refs.thesis[3];
        tr->tgt.has[i] = r->has[q_of[i]];
        tr->tgt.v[i] = r->v[q_of[i]];
        tr->tgt.tol[i] = q_tol[i];
        tr->tgt.relative[i] = q_rel[i];
        tr->tgt.accepted[i] = q_acc[i];
    }
    {
        /* issue 3's estimate: the CoM travels (v0 + v1)/2 · T in the passive
         * phase and arrives over the MP joint (v0 Table 4.18, v1 Appendix K) */
        double v0 = tr->data.td.v_horiz_mps;
        double v1 = tr->refs.measured.has[GQ_END_VX] ? tr->refs.measured.v[GQ_END_VX] : v0;
        double d = 0.5 * (v0 + v1) * tr->data.td.duration_s;
        tr->est_com_m = tr->data.td.travel_forward ? -d : d;
    }
    return 0;
}

void id_readings_of_data(const id_trial *tr, id_readings *r)
{
    const gm_spec *s = &tr->data;
    r->mat = s->mat.law[0] == 1 ? ID_MAT_KV : ID_MAT_HC;
    r->flex = s->flexion_scale <= 0.0 ? ID_FLEX_OFF : s->flexion_scale < 0.75 ? ID_FLEX_PRINTED : ID_FLEX_DOUBLED;
    r->contact = s->contact_vert_share[1] < 0.5 ? ID_CONTACT_CHAIN : ID_CONTACT_COLUMNS;
    r->mp = s->limit_min_deg[4] < 90.0 ? ID_MP_FREE : ID_MP_STOP;
}

void id_apply_readings(const id_trial *tr, const id_readings *r, gm_spec *spec)
{
    static const double flex_scale[ID_N_FLEX] = { 1.0, 0.5, 0.0 };
    int i;
    *spec = tr->data;
    for (i = 0; i < spec->mat.n_springs; ++i) {
        spec->mat.law[i] = r->mat == ID_MAT_KV ? 1 : 0;
    }
    if (tr->data.flexion_scale > 0.0) {
        /* the data's flexor levels are Appendix K's × its flexion_scale */
        double k = flex_scale[r->flex] / tr->data.flexion_scale;
        for (i = 1; i < GM_SPEC_NM; i += 2) {
            spec->mus[i].act_start *= k;
            spec->mus[i].act_end *= k;
        }
        spec->flexion_scale = flex_scale[r->flex];
    }
    for (i = 0; i < 3; ++i) {
        spec->contact_vert_share[i] = r->contact == ID_CONTACT_CHAIN ? 1.0 / 3.0 : 1.0;
    }
    spec->limit_min_deg[4] = r->mp == ID_MP_FREE ? MP_FREE_MIN_DEG : MP_STOP_MIN_DEG;
    spec->limit_max_deg[4] = r->mp == ID_MP_FREE ? MP_FREE_MAX_DEG : MP_STOP_MAX_DEG;
}

void id_set_touchdown(gm_spec *spec, const double x[ID_NX])
{
    spec->td.have_trunk_angle = 0;
    spec->td.have_shank_angle = 0;
    spec->td.have_foot_pitch = 0;
    spec->td.com_ahead_of_mp_m = x[0];
    spec->td.angular_momentum_kgm2ps = x[1];
    spec->td.mp_dps = x[2];
    gm_touchdown_d(spec);
}

void id_x_estimate(const id_trial *tr, double x[ID_NX])
{
    x[0] = tr->est_com_m;
    x[1] = 0.0;
    x[2] = 0.0;
}

void id_x_data(const id_trial *tr, double x[ID_NX])
{
    x[0] = tr->data.td.com_ahead_of_mp_m;
    x[1] = tr->data.td.angular_momentum_kgm2ps;
    x[2] = tr->data.td.mp_dps;
}

typedef struct first_sample {
    gm_sample s;
    int have;
} first_sample;

static void keep_first(void *ctx, const gm_sample *s)
{
    first_sample *f = ctx;
    if (!f->have) {
        f->s = *s;
        f->have = 1;
    }
}

/* CoM ahead of the MP joint (facing direction) of spec's touchdown state */
static double com_ahead(const gm_spec *spec)
{
    first_sample f;
    memset(&f, 0, sizeof f);
    gm_run_d(spec, spec->dt_s, keep_first, &f, NULL);
    return f.have ? f.s.com_m[0] - spec->q0[0] : NAN;
}

void id_bounds(const id_trial *tr, const gm_spec *spec, double lo[ID_NX], double hi[ID_NX])
{
    gm_spec s = *spec;
    double c_flat, c_steep;
    s.td.have_trunk_angle = 0;
    s.td.have_shank_angle = 0;
    s.td.have_foot_pitch = 1;
    s.td.foot_pitch_deg = 0.0;
    gm_touchdown_d(&s);
    c_flat = com_ahead(&s);
    s.td.foot_pitch_deg = ID_PITCH_MAX_DEG;
    gm_touchdown_d(&s);
    c_steep = com_ahead(&s);
    lo[0] = c_flat < c_steep ? c_flat : c_steep;
    hi[0] = c_flat < c_steep ? c_steep : c_flat;
    lo[1] = tr->forward_rotation && !tr->relax ? 0.0 : -ID_H_MAX_KGM2PS;
    hi[1] = tr->forward_rotation || tr->relax ? ID_H_MAX_KGM2PS : 0.0;
    lo[2] = -ID_MP_RATE_MAX_DPS;
    hi[2] = ID_MP_RATE_MAX_DPS;
}

#define ID_TRACE_CAP 4096

void id_evaluate(const id_trial *tr, const gm_spec *spec, int use_double, id_outcome *out)
{
    landing_trace trace;
    int i;
    const double rad = 180.0 / M_PI;
    memset(out, 0, sizeof *out);
    trace.s = malloc(ID_TRACE_CAP * sizeof *trace.s);
    trace.cap = trace.s != NULL ? ID_TRACE_CAP : 0;
    trace.n = 0;
    landing_run(spec, use_double, &tr->refs, &out->le, trace.s != NULL ? &trace : NULL);
    out->x[0] = spec->td.com_ahead_of_mp_m;
    out->x[1] = spec->td.angular_momentum_kgm2ps;
    out->x[2] = spec->td.mp_dps;
    out->trunk_deg = 90.0 - spec->q0[6] * rad;
    out->foot_pitch_deg = -spec->q0[3] * rad;
    out->omega_dps = spec->qd0[6] * rad;
    out->mp_vx_travel_mps = spec->qd0[0] * (spec->td.travel_forward ? 1.0 : -1.0);
    {
        double first = -1.0, heel = -1.0;
        for (i = 0; i < trace.n; ++i) {
            if (first < 0.0 && trace.s[i].contact_bits != 0) first = trace.s[i].time_s;
            if (heel < 0.0 && (trace.s[i].contact_bits & 1)) heel = trace.s[i].time_s;
        }
        out->heel_lag_s = (first < 0.0 || heel < 0.0) ? INFINITY : heel - first;
    }
    free(trace.s);
    out->worst = 0.0;
    out->worst_q = -1;
    for (i = 0; i < ID_NQ; ++i) {
        double q = out->le.sum.v[q_of[i]];
        out->q[i] = q;
        if (!tr->tgt.has[i]) {
            continue;
        }
        {
            double t = tr->tgt.v[i];
            double e = tr->tgt.relative[i] ? fabs(q - t) / (tr->tgt.tol[i] * fabs(t)) : fabs(q - t) / tr->tgt.tol[i];
            out->e[i] = e;
            out->pass[i] = e <= 1.0;
            out->sum_e2 += e * e;
            if (tr->tgt.accepted[i]) {
                out->n_accepted++;
                out->n_pass += out->pass[i];
                if (e > out->worst) {
                    out->worst = e;
                    out->worst_q = i;
                }
            }
        }
    }
    {
        double v = out->mp_vx_travel_mps < 0.0 ? out->mp_vx_travel_mps / CONSTRAINT_V_SCALE_MPS : 0.0;
        double lag = tr->forward_rotation ? 0.0
                     : (out->heel_lag_s > ID_HEEL_LAG_MAX_S
                            ? (fmin(out->heel_lag_s, spec->td.duration_s) - ID_HEEL_LAG_MAX_S) / CONSTRAINT_T_SCALE_S
                            : 0.0);
        out->penalty = tr->relax ? 0.0 : v * v + lag * lag;
    }
    out->objective = out->sum_e2 + out->penalty;
    if (out->le.info.num_flags != 0u || !isfinite(out->objective)) {
        out->objective = NAN; /* a saturated fixed-point run is not a landing */
    }
}

typedef struct fit_ctx {
    const id_trial *tr;
    const gm_spec *spec;
    int use_double;
    int only_q; /* -1: the whole objective; else e[only_q]² + penalty */
} fit_ctx;

static double objective(const double *x, void *vctx)
{
    const fit_ctx *c = vctx;
    gm_spec s = *c->spec;
    id_outcome o;
    id_set_touchdown(&s, x);
    id_evaluate(c->tr, &s, c->use_double, &o);
    if (!isfinite(o.objective)) {
        return NAN;
    }
    return c->only_q < 0 ? o.objective : o.e[c->only_q] * o.e[c->only_q] + o.penalty;
}

/* A landing's outcomes are not smooth in the touchdown state (contacts
 * begin, stops engage), so one local search is not enough: a grid over
 * the two quantities that matter (CoM offset × angular momentum, MP rate
 * 0), Nelder–Mead from the ID_STARTS best grid points in all three, and
 * simulated annealing from the best of those with what is left of the
 * budget. Deterministic for a given seed, whatever the thread count. */
#define ID_GRID 9
#define ID_STARTS 3

static int fmin_index(const double *f, int n, const int *skip)
{
    int i, best = -1;
    for (i = 0; i < n; ++i) {
        if (skip[i] || !isfinite(f[i])) continue;
        if (best < 0 || f[i] < f[best]) best = i;
    }
    return best;
}

static void minimise(fit_ctx *c, const double lo[ID_NX], const double hi[ID_NX], const double x0[ID_NX], long evals,
                     int threads, unsigned long long seed, double x_out[ID_NX], long *n_evals)
{
    opt_bounds b;
    opt_sa_options so;
    opt_nm_options no;
    opt_result r;
    double gx[ID_GRID * ID_GRID][ID_NX];
    double gf[ID_GRID * ID_GRID];
    int skip[ID_GRID * ID_GRID];
    double best_f;
    int i, j, s;
    long left;
    b.n = ID_NX;
    b.lower = lo;
    b.upper = hi;
    *n_evals = 0;
    for (i = 0; i < ID_NX; ++i) {
        x_out[i] = fmin(fmax(x0[i], lo[i]), hi[i]);
    }
    best_f = objective(x_out, c);
    *n_evals += 1;
    for (i = 0; i < ID_GRID; ++i) {
        for (j = 0; j < ID_GRID; ++j) {
            int k = i * ID_GRID + j;
            gx[k][0] = lo[0] + (hi[0] - lo[0]) * (double)i / (ID_GRID - 1);
            gx[k][1] = lo[1] + (hi[1] - lo[1]) * (double)j / (ID_GRID - 1);
            gx[k][2] = fmin(fmax(0.0, lo[2]), hi[2]);
            gf[k] = objective(gx[k], c);
            skip[k] = 0;
        }
    }
    *n_evals += ID_GRID * ID_GRID;
    if (!isfinite(best_f)) best_f = INFINITY;
    left = evals - *n_evals;
    opt_nm_defaults(&no);
    no.threads = threads;
    no.tol_x = 1e-5;
    no.tol_f = 1e-4;
    no.progress = OPT_PROGRESS_OFF;
    for (s = 0; s < ID_STARTS; ++s) {
        int k = fmin_index(gf, ID_GRID * ID_GRID, skip);
        if (k < 0) break;
        skip[k] = 1;
        no.max_evals = left / (ID_STARTS + 1) > 20 ? left / (ID_STARTS + 1) : 20;
        if (opt_nm_minimize(objective, c, &b, gx[k], &no, &r) == 0) {
            *n_evals += r.evaluations;
            if (r.f < best_f) {
                best_f = r.f;
                memcpy(x_out, r.x, sizeof(double) * ID_NX);
            }
        }
    }
    left = evals - *n_evals;
    if (left > 20) {
        opt_sa_defaults(&so);
        so.seed = seed;
        so.threads = threads;
        so.max_evals = left;
        so.ns = 5;
        so.nt = 5;
        so.progress = OPT_PROGRESS_OFF;
        if (opt_sa_minimize(objective, c, &b, x_out, &so, &r) == 0) {
            *n_evals += r.evaluations;
            if (r.f < best_f) {
                best_f = r.f;
                memcpy(x_out, r.x, sizeof(double) * ID_NX);
            }
        }
    }
}

int id_x_decimals(int i)
{
    return i == 0 ? 6 : 4;
}

void id_x_round_written(double x[ID_NX])
{
    int i;
    for (i = 0; i < ID_NX; ++i) {
        double scale = pow(10.0, id_x_decimals(i));
        x[i] = round(x[i] * scale) / scale;
    }
}

/* The fit can end on the edge of a discrete event — a contact that starts in
 * one step or the next — where the fixed-point product and the double
 * reference part ways (the back somersault's heel contact, measured: 0.22 deg
 * apart; 0.01 kg m^2/s of H either side, 0.002 deg). The product must agree
 * with the reference (tests/test_gm_landings.c), so the result moves off
 * such an edge by the smallest step of the angular momentum, alternately
 * up and down, after which the fixed and double objectives agree. */
static void off_edge(const id_trial *tr, const gm_spec *spec, double x[ID_NX], id_fit_result *res)
{
    double h0 = x[1];
    int k;
    for (k = 0; k <= (int)(2.0 * ID_EDGE_MAX_H / ID_EDGE_STEP_H + 0.5); ++k) {
        double step = (k + 1) / 2 * ID_EDGE_STEP_H * (k % 2 == 1 ? 1.0 : -1.0);
        gm_spec s = *spec;
        x[1] = h0 + step;
        if (x[1] < res->lo[1] || x[1] > res->hi[1]) {
            continue;
        }
        id_x_round_written(x);
        id_set_touchdown(&s, x);
        id_evaluate(tr, &s, 0, &res->best);
        id_evaluate(tr, &s, 1, &res->best_double);
        res->evaluations += 2;
        if (fabs(res->best.objective - res->best_double.objective) <= ID_EDGE_REL * res->best_double.objective) {
            res->edge_step_h = step;
            return;
        }
    }
    x[1] = h0;
    res->edge_left = 1;
    {
        gm_spec s = *spec;
        id_set_touchdown(&s, x);
        id_evaluate(tr, &s, 0, &res->best);
        id_evaluate(tr, &s, 1, &res->best_double);
    }
}

int id_fit(const id_trial *tr, const gm_spec *spec, const id_fit_opts *o, int alone, id_fit_result *res)
{
    fit_ctx c;
    double x0[ID_NX], x[ID_NX];
    double t0_s;
    long n;
    int i;
    gm_spec s;
    memset(res, 0, sizeof *res);
    t0_s = clock_mono_s();
    id_bounds(tr, spec, res->lo, res->hi);
    id_x_estimate(tr, x0);
    c.tr = tr;
    c.spec = spec;
    c.use_double = o->use_double;
    c.only_q = -1;
    minimise(&c, res->lo, res->hi, x0, o->evals, o->threads, o->seed, x, &n);
    res->evaluations = n;
    id_x_round_written(x);
    off_edge(tr, spec, x, res);
    for (i = 0; i < ID_NX; ++i) {
        double w = res->hi[i] - res->lo[i];
        res->at_bound[i] = w <= 0.0 ? 0 : x[i] <= res->lo[i] + 1e-3 * w ? 1 : x[i] >= res->hi[i] - 1e-3 * w ? 2 : 0;
    }
    if (alone) {
        for (i = 0; i < ID_NQ; ++i) {
            double xa[ID_NX];
            id_outcome oa;
            if (!tr->tgt.has[i] || !tr->tgt.accepted[i]) {
                continue;
            }
            c.only_q = i;
            minimise(&c, res->lo, res->hi, x, o->evals / 2, o->threads, o->seed + 1u + (unsigned)i, xa, &n);
            res->evaluations += n;
            s = *spec;
            id_set_touchdown(&s, xa);
            id_evaluate(tr, &s, o->use_double, &oa);
            res->alone_e[i] = oa.e[i];
            res->alone_q[i] = oa.q[i];
            memcpy(res->alone_x[i], xa, sizeof xa);
        }
        res->alone_done = 1;
    }
    res->wall_s = clock_mono_s() - t0_s;
    return 0;
}
