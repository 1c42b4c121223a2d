/*
 * tools/dev/ode_momentum.c — the measurement behind docs/INVARIANTS.md's
 * "the dynamics create no momentum": for a landing (double build) it checks,
 * at every step, (1) at the level of the ODE, Σ m a over the skeleton and
 * the wobbling masses against the external forces (contacts + gravity) at
 * the same state, and (2) at the level of the integrator, the change of
 * momentum over the step against the Runge–Kutta-weighted impulse of the
 * stage forces. It includes core/gm_step.c to reach its static evaluate().
 * Build: cc -std=c99 -O2 -D_DEFAULT_SOURCE -I. -w tools/dev/ode_momentum.c
 *   build/libhost.a build/libcore_q.a build/libcore_d.a build/libfx.a -lm -lpthread -o build/ode_momentum
 * Run: build/ode_momentum TRIAL MODEL [STEP_FACTOR [C_MAX_ANKLE]]
 */
#define LM_REAL_DOUBLE 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "host/model/gm_load.h"
#include "host/model/touchdown.h"
#include "host/model/gm_build.h"
#include "core/gm_step.c"

static gm_vec momentum(const gm_model *m, gm_data *d)
{
    gm_vec p = v2(0, 0);
    int k;
    gm_kinematics(m, d);
    for (k = 0; k < GM_NB; ++k) {
        gm_vec v = v_madd(&d->num, d->work.origin_vel[k], v_perp(&d->num, d->work.to_com[k]), d->qd[2 + k]);
        p.x += m->body[k].mass_kg * v.x;
        p.y += m->body[k].mass_kg * v.y;
    }
    for (k = 0; m->on.wobble && k < GM_NW; ++k) {
        p.x += m->wob[k].mass_kg * d->wob_vel[k][0];
        p.y += m->wob[k].mass_kg * d->wob_vel[k][1];
    }
    return p;
}

static gm_vec external(const gm_model *m, const gm_data *d)
{
    gm_vec f = v2(0, -m->total_mass_kg * m->gravity_mps2);
    int j;
    for (j = 0; j < GM_NC; ++j) {
        f.x += d->work.contact_force[j].x;
        f.y += d->work.contact_force[j].y;
    }
    return f;
}

/* Σ m a − F_ext at the state in d (N) */
static double ode_residual(const gm_model *m, gm_data *d)
{
    gm_vec ma = v2(0, 0);
    gm_vec f;
    int k;
    evaluate(m, d);
    gm_com_accelerations(m, d);
    for (k = 0; k < GM_NB; ++k) {
        ma.x += m->body[k].mass_kg * d->work.com_acc[k].x;
        ma.y += m->body[k].mass_kg * d->work.com_acc[k].y;
    }
    for (k = 0; m->on.wobble && k < GM_NW; ++k) {
        ma.x += m->wob[k].mass_kg * d->work.wob_acc[k].x;
        ma.y += m->wob[k].mass_kg * d->work.wob_acc[k].y;
    }
    f = external(m, d);
    return fmax(fabs(ma.x - f.x), fabs(ma.y - f.y));
}

/* the step's impulse: the stage forces with weights 1, 2, 2, 1 (as gm_step) */
static gm_vec step_impulse(const gm_model *m, gm_data e)
{
    real_t x0[GM_NX], k[GM_NX], xs[GM_NX];
    gm_vec imp = v2(0, 0);
    double t0 = e.time_s;
    int s, j;
    state_get(&e, x0);
    for (s = 0; s < 4; ++s) {
        double w = (s == 1 || s == 2) ? 2.0 : 1.0;
        gm_vec f;
        e.stage = s;
        evaluate(m, &e);
        f = external(m, &e);
        imp.x += w * f.x * m->dt_s / 6.0;
        imp.y += w * f.y * m->dt_s / 6.0;
        state_rate(m, &e, k);
        for (j = 0; j < GM_NX; ++j) {
            xs[j] = x0[j] + k[j] * ((s == 2) ? m->dt_s : 0.5 * m->dt_s);
        }
        state_set(&e, xs);
        e.time_s = t0 + ((s == 2) ? m->dt_s : 0.5 * m->dt_s);
    }
    return imp;
}

int main(int argc, char **argv)
{
    static gm_model m;
    static gm_data d, tmp;
    gm_spec s;
    gm_trial_refs r;
    double worst_ode = 0.0, err_x = 0.0, err_y = 0.0, worst_x = 0.0, worst_y = 0.0;
    long n, i;
    if (argc < 3 || gm_load(NULL, argv[1], atoi(argv[2]), &s, &r) != 0) {
        fprintf(stderr, "usage: ode_momentum TRIAL MODEL [STEP_FACTOR [C_MAX_ANKLE]]\n");
        return 2;
    }
    gm_touchdown_d(&s);
    s.dt_s *= (argc > 3) ? atof(argv[3]) : 1.0;
    if (argc > 4) {
        s.limit_c_max_nms_per_deg[0] = atof(argv[4]);
    }
    gm_build_d(&s, &m);
    gm_init_d(&m, &d);
    n = (long)(s.td.duration_s / s.dt_s + 0.5);
    for (i = 0; i < n; ++i) {
        gm_vec p0, p1, imp;
        tmp = d;
        worst_ode = fmax(worst_ode, ode_residual(&m, &tmp));
        tmp = d;
        p0 = momentum(&m, &tmp);
        imp = step_impulse(&m, d);
        gm_step_d(&m, &d);
        tmp = d;
        p1 = momentum(&m, &tmp);
        err_x += (p1.x - p0.x - imp.x) / m.total_mass_kg;
        err_y += (p1.y - p0.y - imp.y) / m.total_mass_kg;
        worst_x = fmax(worst_x, fabs(err_x));
        worst_y = fmax(worst_y, fabs(err_y));
    }
    printf("%s model %s, dt %.3g ms: ODE level worst |sum m a - F_ext| %.3g N; integrator: worst cumulative "
           "dp/M - impulse/M x %.5f y %.5f m/s (final %+.5f %+.5f)\n", argv[1], argv[2], 1e3 * s.dt_s, worst_ode,
           worst_x, worst_y, err_x, err_y);
    return 0;
}
