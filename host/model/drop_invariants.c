/*
 * drop_invariants.c — the balances of a drop test (drop_invariants.h), in
 * either number type: compiled once per build of the core, like
 * sim_drop.c. Everything here reads the core's state and converts to
 * double; the run itself is drop_step's, unchanged.
 */
#include "drop_invariants.h"

#include <math.h>
#include <string.h>

#include "core/drop.h"
#include "drop_model_conv.h"

#define drop_invariants LM_NS(drop_invariants)

/* the state the balances need, in doubles (down positive, as in drop.h) */
typedef struct drop_view {
    double v;          /* impactor */
    double x_down;
    double vx;
    double x_h;
    double lv[MAT_MAX_MASSES];
    double ld[MAT_MAX_MASSES];
    double z[MAT_MAX_SPRINGS];  /* compression of each spring */
    double f[MAT_MAX_SPRINGS];  /* its force (the state's, as drop_forces computed it) */
    double fh;                  /* horizontal force on the impactor */
    int in_contact;
} drop_view;

static void view(const drop_model *m, const drop_data *d, drop_view *o)
{
    int32_t n = m->vert.n_springs;
    int32_t i;
    double below = 0.0;
    memset(o, 0, sizeof *o);
    o->v = r_to_double(d->imp_vel_mps);
    o->x_down = r_to_double(d->imp_disp_m);
    o->vx = r_to_double(d->imp_vx_mps);
    o->x_h = r_to_double(d->imp_x_m);
    for (i = 0; i < n - 1; ++i) {
        o->lv[i] = r_to_double(d->mat.vel_mps[i]);
        o->ld[i] = r_to_double(d->mat.disp_m[i]);
    }
    for (i = 0; i < n; ++i) {
        double above = (i == n - 1) ? o->x_down : o->ld[i];
        o->z[i] = above - below;
        o->f[i] = r_to_double(d->spring_force_n[i]);
        below = above;
    }
    o->fh = r_to_double(d->plate_horiz_n);
    o->in_contact = d->in_contact;
}

/* the horizontal element's elastic force and energy at x, counted only
 * while the impactor touches (as drop_forces applies it) */
static double horiz_elastic(const drop_model *m, const drop_view *v, double *energy_j)
{
    num_status st = { 0u, 0u };
    real_t x = r_from_double(v->x_h);
    int on = (m->horiz.law != MAT_HLAW_NONE) && v->in_contact;
    *energy_j = on ? r_to_double(mat_horiz_energy(&st, &m->horiz, x)) : 0.0;
    return on ? r_to_double(mat_horiz_force(&st, &m->horiz, x, R_ZERO)) : 0.0;
}

static double energy(const drop_model *m, const drop_view *v, double mass, double hmass, double *ke)
{
    double g = r_to_double(m->gravity_mps2);
    double e_h;
    double e;
    int32_t i;
    *ke = 0.5 * mass * v->v * v->v + 0.5 * hmass * v->vx * v->vx;
    e = -mass * g * v->x_down;
    for (i = 0; i < m->vert.n_springs - 1; ++i) {
        double lm = r_to_double(m->vert.layer_mass_kg[i]);
        *ke += 0.5 * lm * v->lv[i] * v->lv[i];
        e -= lm * g * v->ld[i];
    }
    for (i = 0; i < m->vert.n_springs; ++i) {
        double zp = v->z[i] > 0.0 ? v->z[i] : 0.0;
        e += 0.5 * r_to_double(m->vert.spring[i].stiffness_n_per_m) * zp * zp;
    }
    (void)horiz_elastic(m, v, &e_h);
    return *ke + e + e_h;
}

/* work of the non-elastic forces of state a over the step to b: the
 * springs' dampers and clamp, the horizontal damper */
static double passive_work(const drop_model *m, const drop_view *a, const drop_view *b)
{
    double w = 0.0;
    double e_h;
    int32_t i;
    for (i = 0; i < m->vert.n_springs; ++i) {
        double zp = a->z[i] > 0.0 ? a->z[i] : 0.0;
        double elastic = r_to_double(m->vert.spring[i].stiffness_n_per_m) * zp;
        w -= (a->f[i] - elastic) * (b->z[i] - a->z[i]);
    }
    w += (a->fh - horiz_elastic(m, a, &e_h)) * (b->x_h - a->x_h);
    return w;
}

static double momentum(const drop_model *m, const drop_view *v, double mass)
{
    double p = mass * v->v;
    int32_t i;
    for (i = 0; i < m->vert.n_springs - 1; ++i) {
        p += r_to_double(m->vert.layer_mass_kg[i]) * v->lv[i];
    }
    return p;
}

static void keep_worst(double *worst, double value)
{
    *worst = (fabs(value) > *worst) ? fabs(value) : *worst;
}

/* the element's energy switched on or off with the contact between a and
 * b: book all of its change over the step as the switch (taking back the
 * elastic work passive_work left to it) */
static double switch_work(const drop_model *m, const drop_view *a, const drop_view *b)
{
    double e_a;
    double e_b;
    double f_el = horiz_elastic(m, a, &e_a);
    (void)horiz_elastic(m, b, &e_b);
    return (a->in_contact != b->in_contact) ? e_b - e_a + f_el * (b->x_h - a->x_h) : 0.0;
}

void drop_invariants(const drop_spec *spec, drop_inv_result *out)
{
    drop_model m;
    drop_data d; /* on the stack: runs may be concurrent */
    drop_view v0;
    drop_view a;
    drop_view b;
    long max_steps = (long)(spec->t_max_s / spec->dt_s + 0.5);
    double mass;
    double hmass;
    double weight;
    double dt;
    double e0;
    double ke;
    double impulse = 0.0;
    double impulse_h = 0.0;
    long k;
    memset(out, 0, sizeof *out);
    drop_spec_to_model(spec, &m);
    drop_init(&m, &d, r_from_double(spec->v_down_mps), r_from_double(spec->v_horiz_mps));
    mass = r_to_double(m.impactor_mass_kg) + r_to_double(m.effective_mat_mass_kg);
    hmass = r_to_double(m.horiz_mass_kg);
    view(&m, &d, &v0);
    out->total_mass_kg = mass;
    for (k = 0; k < m.vert.n_springs - 1; ++k) {
        out->total_mass_kg += r_to_double(m.vert.layer_mass_kg[k]);
    }
    weight = out->total_mass_kg * r_to_double(m.gravity_mps2);
    dt = r_to_double(m.dt_s);
    e0 = energy(&m, &v0, mass, hmass, &out->peak_ke_j);
    a = v0;
    for (k = 0; k < max_steps; ++k) {
        /* the step uses the forces of its starting state a */
        impulse += (weight - a.f[0]) * dt;
        impulse_h += a.fh * dt;
        drop_step(&m, &d);
        view(&m, &d, &b);
        out->work_passive_j += passive_work(&m, &a, &b);
        out->work_switch_j += switch_work(&m, &a, &b);
        keep_worst(&out->worst_vert_mps, (momentum(&m, &b, mass) - momentum(&m, &v0, mass) - impulse) / out->total_mass_kg);
        keep_worst(&out->worst_horiz_mps, (hmass * (b.vx - v0.vx) - impulse_h) / hmass);
        {
            double residual = energy(&m, &b, mass, hmass, &ke) - e0 - out->work_passive_j - out->work_switch_j;
            if (fabs(residual) > out->worst_energy_j) {
                out->t_worst_energy_s = r_to_double(d.time_s);
            }
            keep_worst(&out->worst_energy_j, residual);
            keep_worst(&out->peak_ke_j, ke);
        }
        a = b;
    }
    out->steps = k;
    out->num_flags = d.num.flags;
}
