/*
 * invariants.c — impulse, angular impulse and energy balances of a landing,
 * from its reported outputs (invariants.h).
 */
#include "invariants.h"

#include <math.h>
#include <string.h>

double gm_spec_total_mass_kg(const gm_spec *s)
{
    /* the bone masses and the wobbling masses; with the wobbling masses
     * locked (wobble_on = 0) the bridge merges them into their bones, so
     * the total is the same */
    return s->toes.mass_kg + s->foot.mass_kg + s->shank.mass_kg + s->thigh.mass_kg + s->trunk.mass_kg +
           s->upper_arm.mass_kg + s->forearm.mass_kg + s->wob_shank.mass_kg + s->wob_thigh.mass_kg +
           s->wob_trunk.mass_kg;
}

void gm_inv_init(gm_invariants *iv, const gm_spec *spec)
{
    memset(iv, 0, sizeof *iv);
    iv->mass_kg = gm_spec_total_mass_kg(spec);
    iv->gravity_mps2 = spec->gravity_on ? spec->gravity_mps2 : 0.0;
}

static double total_energy(const gm_sample *s)
{
    return s->energy_kinetic_j + s->energy_potential_j + s->energy_elastic_j;
}

static void keep_worst(gm_invariants *iv, int k, double residual, double t_s)
{
    if (fabs(residual) > iv->worst[k].value) {
        iv->worst[k].value = fabs(residual);
        iv->worst[k].t_s = t_s;
    }
}

/* The previous sample's means act over [t_prev, t_now]. */
static void integrate_step(gm_invariants *iv, const gm_sample *p, double dt)
{
    iv->impulse_ns[0] += p->grf_horiz_n * dt;
    iv->impulse_ns[1] += (p->foot_mat_force_n - iv->mass_kg * iv->gravity_mps2) * dt;
    iv->ang_impulse += p->torque_com_ext_nm * dt;
    iv->work_active_j += p->power_active_w * dt;
    iv->work_passive_j += p->power_passive_w * dt;
}

void gm_inv_add(gm_invariants *iv, const gm_sample *s)
{
    const gm_sample *f = &iv->first;
    if (iv->n == 0) {
        iv->first = *s;
    } else {
        integrate_step(iv, &iv->prev, s->time_s - iv->prev.time_s);
        /* the anchors moved at t, before the energy at t was measured */
        iv->reanchor_j += s->energy_reanchor_j;
        keep_worst(iv, GM_INV_VX, s->com_vel_mps[0] - f->com_vel_mps[0] - iv->impulse_ns[0] / iv->mass_kg, s->time_s);
        keep_worst(iv, GM_INV_VY, s->com_vel_mps[1] - f->com_vel_mps[1] - iv->impulse_ns[1] / iv->mass_kg, s->time_s);
        keep_worst(iv, GM_INV_H, s->angular_momentum_kgm2ps - f->angular_momentum_kgm2ps - iv->ang_impulse, s->time_s);
        keep_worst(iv, GM_INV_E,
                   total_energy(s) - total_energy(f) - iv->work_active_j - iv->work_passive_j - iv->reanchor_j, s->time_s);
    }
    if (fabs(s->angular_momentum_kgm2ps) > iv->peak_abs_h) {
        iv->peak_abs_h = fabs(s->angular_momentum_kgm2ps);
    }
    if (s->energy_kinetic_j > iv->peak_ke_j) {
        iv->peak_ke_j = s->energy_kinetic_j;
    }
    iv->prev = *s;
    iv->n++;
}

void gm_inv_sample_cb(void *ctx, const gm_sample *s)
{
    gm_inv_add((gm_invariants *)ctx, s);
}

double gm_inv_tolerance(const gm_invariants *iv, int k)
{
    switch (k) {
    case GM_INV_VX:
    case GM_INV_VY: return GM_INV_TOL_LINEAR_MPS;
    case GM_INV_H: return GM_INV_TOL_ANGULAR_FRAC * iv->peak_abs_h;
    default: return GM_INV_TOL_ENERGY_FRAC * iv->peak_ke_j;
    }
}

double gm_inv_ratio(const gm_invariants *iv, int k)
{
    double tol = gm_inv_tolerance(iv, k);
    /* a zero tolerance (no motion at all) passes only an exact balance */
    return (tol > 0.0) ? iv->worst[k].value / tol : ((iv->worst[k].value > 0.0) ? INFINITY : 0.0);
}

int gm_inv_ok(const gm_invariants *iv)
{
    int k;
    for (k = 0; k < GM_INV_N; ++k) {
        if (!(gm_inv_ratio(iv, k) <= 1.0)) {
            return 0;
        }
    }
    return iv->n > 1;
}

const char *gm_inv_name(int k)
{
    static const char *const names[GM_INV_N] = {
        "linear momentum, travel direction: dv_com - impulse/M",
        "linear momentum, vertical: dv_com - impulse/M",
        "angular momentum about the CoM: dH - angular impulse",
        "energy: dE - muscle work - passive work - anchor moves",
    };
    return (k >= 0 && k < GM_INV_N) ? names[k] : "?";
}

const char *gm_inv_unit(int k)
{
    static const char *const units[GM_INV_N] = { "m/s", "m/s", "kg m^2/s", "J" };
    return (k >= 0 && k < GM_INV_N) ? units[k] : "?";
}

void gm_inv_print(FILE *f, const gm_invariants *iv)
{
    static const char *const tol_text[GM_INV_N] = { "fixed", "fixed", "1 % of peak abs(H)", "1 % of peak KE" };
    int k;
    fprintf(f, "Invariants over %ld samples (residuals cumulative from touchdown, worst over the run; "
               "M = %.2f kg, g = %.2f m/s^2):\n\n", iv->n, iv->mass_kg, iv->gravity_mps2);
    fprintf(f, "| invariant | worst residual | at t (s) | tolerance | of tolerance | |\n|---|---:|---:|---:|---:|---|\n");
    for (k = 0; k < GM_INV_N; ++k) {
        double ratio = gm_inv_ratio(iv, k);
        fprintf(f, "| %s | %.3g %s | %.4f | %.3g %s (%s) | %.1f %% | %s |\n", gm_inv_name(k), iv->worst[k].value,
                gm_inv_unit(k), iv->worst[k].t_s, gm_inv_tolerance(iv, k), gm_inv_unit(k), tol_text[k], 100.0 * ratio,
                (ratio <= 1.0) ? "ok" : "VIOLATED");
    }
    fprintf(f, "\nPeak |H| %.3f kg m^2/s, peak KE %.1f J; muscle work %+.1f J, passive work %+.1f J, "
               "anchor moves %+.3f J.\n", iv->peak_abs_h, iv->peak_ke_j, iv->work_active_j, iv->work_passive_j,
            iv->reanchor_j);
    fprintf(f, "%s\n", gm_inv_ok(iv) ? "All invariants hold." : "An invariant is violated: the model or its step "
                                                               "does not obey mechanics here (core/README.md).");
}
