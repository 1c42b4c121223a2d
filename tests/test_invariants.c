/*
 * test_invariants.c — the mechanics every run must obey, checked on what it
 * reports (issue 17; host/model/invariants.h, host/model/drop_invariants.h):
 *
 *   the 12 landings (4 trials x models 1-3), fixed point and double:
 *     impulse of the reported forces = change of momentum, each axis
 *     (<= 0.005 m/s), angular impulse about the CoM = change of H (<= 1 %
 *     of the peak |H|), energy balance with muscle and passive work
 *     (<= 1 % of the peak kinetic energy);
 *   the drop tests of Chapter 3 (Tables 3.14-3.17, the oblique 60lb, the
 *     F.I.G. test), both number types: the same balances for the
 *     impactor and the mat;
 *   and that the checks do catch a violation: the plantarflexion stop's
 *     damper of the issue (0.5 N m s/deg) in the handspring model 3, and
 *     samples whose passive power is dropped.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "host/model/data_src.h"
#include "host/model/drop_invariants.h"
#include "host/model/gm_load.h"
#include "host/model/invariants.h"
#include "host/model/mat_data.h"
#include "host/model/gm_run.h"
#include "host/model/touchdown.h"
#include "check.h"

static const char *const trials[4] = { "back-somersault", "front-somersault", "handspring", "tsukahara" };

/* worst fraction of its tolerance per invariant, over all landings */
static double worst_ratio[2][GM_INV_N];
static double worst_value[2][GM_INV_N];

static int load(const char *trial, int model, gm_spec *spec)
{
    gm_trial_refs refs;
    int errors = gm_load(NULL, trial, model, spec, &refs);
    CHECK_MSG(errors == 0, "gm_load(%s, %d): %d errors", trial, model, errors);
    gm_touchdown_d(spec);
    return errors == 0;
}

static void run_landing(const gm_spec *spec, int dbl, gm_invariants *iv)
{
    gm_run_info info;
    gm_inv_init(iv, spec);
    if (dbl) {
        gm_run_d(spec, spec->td.duration_s, gm_inv_sample_cb, iv, &info);
    } else {
        gm_run_q(spec, spec->td.duration_s, gm_inv_sample_cb, iv, &info);
    }
    CHECK_MSG(info.num_flags == 0u, "fixed-point flags 0x%x", info.num_flags);
}

static void test_landing(const char *trial, int model, int dbl)
{
    /* check.h keeps the pointer until the next case: one buffer per case */
    static char names[2][4][3][160];
    char *name = names[dbl != 0][(trial[0] == 'b') ? 0 : (trial[0] == 'f') ? 1 : (trial[0] == 'h') ? 2 : 3][(model - 1) % 3];
    gm_spec spec;
    gm_invariants iv;
    int k;
    snprintf(name, sizeof names[0][0][0], "%s model %d (%s): impulse, angular impulse and energy balances hold", trial,
             model, dbl ? "double" : "fixed");
    TEST_CASE(name);
    if (!load(trial, model, &spec)) {
        return;
    }
    run_landing(&spec, dbl, &iv);
    CHECK(iv.n == (long)(spec.td.duration_s / spec.dt_s + 0.5));
    printf("  vx %.2e m/s, vy %.2e m/s, H %.2e kg m^2/s (%.4f %% of peak %.2f), E %.3f J (%.4f %% of peak KE %.0f)\n",
           iv.worst[GM_INV_VX].value, iv.worst[GM_INV_VY].value, iv.worst[GM_INV_H].value,
           100.0 * iv.worst[GM_INV_H].value / iv.peak_abs_h, iv.peak_abs_h, iv.worst[GM_INV_E].value,
           100.0 * iv.worst[GM_INV_E].value / iv.peak_ke_j, iv.peak_ke_j);
    /* a landing that does nothing would pass trivially: it must move */
    CHECK(iv.peak_ke_j > 100.0 && iv.peak_abs_h > 1.0);
    CHECK(iv.work_passive_j < 0.0);
    for (k = 0; k < GM_INV_N; ++k) {
        double r = gm_inv_ratio(&iv, k);
        CHECK_MSG(r <= 1.0, "%s: %.4g %s, %.0f %% of the tolerance %.4g", gm_inv_name(k), iv.worst[k].value,
                  gm_inv_unit(k), 100.0 * r, gm_inv_tolerance(&iv, k));
        if (r > worst_ratio[dbl][k]) {
            worst_ratio[dbl][k] = r;
        }
        if (iv.worst[k].value > worst_value[dbl][k]) {
            worst_value[dbl][k] = iv.worst[k].value;
        }
    }
}

/* The issue's case, with the stop's damper it had and the 0.5 ms step it
 * ran at (issue 12 halved model 3's step, which alone takes that mode back
 * inside RK4's stability region): the checks must fail. */
static void test_catches_issue_case(int dbl)
{
    gm_spec spec;
    gm_invariants iv;
    TEST_CASE(dbl ? "the checks flag handspring model 3 with the old 0.5 N m s/deg plantarflexion damper (double)"
                  : "the checks flag handspring model 3 with the old 0.5 N m s/deg plantarflexion damper (fixed)");
    if (!load("handspring", 3, &spec)) {
        return;
    }
    spec.limit_c_max_nms_per_deg[0] = 0.5;
    spec.dt_s = 0.0005;
    run_landing(&spec, dbl, &iv);
    printf("  vx %.3f m/s, vy %.3f m/s, E %.1f J\n", iv.worst[GM_INV_VX].value, iv.worst[GM_INV_VY].value,
           iv.worst[GM_INV_E].value);
    /* Issue 17 measured this case on the Hunt-Crossley model with issue 3's
     * touchdown: +0.36 m/s and -400 J. On issue 12's model (Kelvin-Voigt
     * mat, identified touchdown) the same damper and step break the energy
     * balance (39 J, 2.2 times its 1 % of the 1807 J peak KE) and move the momentum only
     * 0.002 m/s, inside its 0.005: the energy check is the one that must
     * catch it. */
    CHECK(gm_inv_ratio(&iv, GM_INV_E) > 1.0);
    CHECK(!gm_inv_ok(&iv));
}

/* Samples that leave the dampers' work out must fail the energy balance. */
static void test_catches_missing_work(void)
{
    gm_spec spec;
    gm_invariants good;
    gm_invariants bad;
    gm_sample s;
    double t;
    int i;
    TEST_CASE("the energy check fails when the passive work is left out of a reported landing");
    if (!load("back-somersault", 3, &spec)) {
        return;
    }
    /* a synthetic fall of the gymnast's mass: KE up, PE down, and a made-up
     * damper taking 100 W; with its power reported the balance closes */
    gm_inv_init(&good, &spec);
    gm_inv_init(&bad, &spec);
    memset(&s, 0, sizeof s);
    for (i = 0; i <= 100; ++i) {
        t = 0.001 * i;
        s.time_s = t;
        s.com_vel_mps[1] = -9.81 * t;
        s.energy_kinetic_j = 0.5 * good.mass_kg * s.com_vel_mps[1] * s.com_vel_mps[1];
        s.energy_potential_j = -s.energy_kinetic_j;
        s.energy_elastic_j = -100.0 * t; /* as if a store emptied through the damper */
        s.power_passive_w = -100.0;
        s.angular_momentum_kgm2ps = 5.0;
        gm_inv_add(&good, &s);
        s.power_passive_w = 0.0;
        gm_inv_add(&bad, &s);
    }
    CHECK_MSG(gm_inv_ok(&good), "the consistent samples: E residual %.3g J", good.worst[GM_INV_E].value);
    CHECK(gm_inv_ratio(&bad, GM_INV_E) > 1.0);
    CHECK(gm_inv_ratio(&bad, GM_INV_VY) <= 1.0);
}

/* ---- drop tests ---- */

static int drop_ok(const drop_spec *s, int dbl, const char *what)
{
    drop_inv_result r;
    double tol_e;
    if (dbl) {
        drop_invariants_d(s, &r);
    } else {
        drop_invariants_q(s, &r);
    }
    tol_e = GM_INV_TOL_ENERGY_FRAC * r.peak_ke_j;
    printf("  %-28s %s: vert %.2e m/s, horiz %.2e m/s, energy %.3f J of peak KE %.0f (%.3f %%), passive %.0f J\n",
           what, dbl ? "double" : "fixed", r.worst_vert_mps, r.worst_horiz_mps, r.worst_energy_j, r.peak_ke_j,
           100.0 * r.worst_energy_j / r.peak_ke_j, r.work_passive_j);
    CHECK_MSG(r.num_flags == 0u, "%s: fixed-point flags 0x%x", what, r.num_flags);
    CHECK_MSG(r.worst_vert_mps <= GM_INV_TOL_LINEAR_MPS, "%s: vertical %.3g m/s", what, r.worst_vert_mps);
    CHECK_MSG(r.worst_horiz_mps <= GM_INV_TOL_LINEAR_MPS, "%s: horizontal %.3g m/s", what, r.worst_horiz_mps);
    CHECK_MSG(r.worst_energy_j <= tol_e, "%s: energy %.3g J, tolerance %.3g J", what, r.worst_energy_j, tol_e);
    CHECK(r.peak_ke_j > 10.0 && r.work_passive_j <= 0.0);
    return r.worst_energy_j <= tol_e;
}

static void test_drops(int dbl, ini_doc *models, ini_doc *tables)
{
    static const char *const vmodels[4] = { "model.1", "model.2", "model.3", "model.4" };
    static const char *const fig_models[3] = { "model.evaluation", "model.4", "model.5" };
    const char *tr[16];
    int n = ini_sections_with_prefix(tables, "trial.", tr, 16);
    drop_spec s;
    mat_model_info info;
    int m;
    int t;
    TEST_CASE(dbl ? "drop tests (Tables 3.14-3.17, oblique 60lb, F.I.G.): impulse and energy balances (double)"
                  : "drop tests (Tables 3.14-3.17, oblique 60lb, F.I.G.): impulse and energy balances (fixed)");
    CHECK(n == 5);
    for (m = 0; m < 4; ++m) {
        for (t = 0; t < n && t < 16; ++t) {
            char what[64];
            CHECK(mat_data_read_model(models, vmodels[m], &s, &info));
            CHECK(ini_get_number(tables, tr[t], "velocity_mps", 1, 0.1, 20.0, &s.v_down_mps));
            snprintf(what, sizeof what, "%s %s", vmodels[m], tr[t] + strlen("trial."));
            drop_ok(&s, dbl, what);
        }
    }
    CHECK(mat_data_read_model(models, "model.5", &s, &info));
    CHECK(ini_get_number(tables, "oblique.60lb", "vertical_velocity_mps", 1, 0.1, 20.0, &s.v_down_mps));
    CHECK(ini_get_number(tables, "oblique.60lb", "horizontal_velocity_mps", 1, -20.0, 20.0, &s.v_horiz_mps));
    CHECK(s.horiz_law != 0);
    drop_ok(&s, dbl, "model.5 oblique 60lb");
    for (m = 0; m < 3; ++m) {
        char what[64];
        CHECK(mat_data_read_model(models, fig_models[m], &s, &info));
        CHECK(ini_get_number(tables, "fig_test", "mass_kg", 1, 1.0, 100.0, &s.impactor_mass_kg));
        CHECK(ini_get_number(tables, "fig_test", "velocity_mps", 1, 0.1, 20.0, &s.v_down_mps));
        s.horiz_law = 0;
        s.gravity_mps2 = 9.81;
        snprintf(what, sizeof what, "F.I.G. %s", fig_models[m]);
        drop_ok(&s, dbl, what);
    }
}

int main(void)
{
    ini_doc models;
    ini_doc tables;
    int dbl;
    int t;
    int model;
    int k;
    for (dbl = 0; dbl <= 1; ++dbl) {
        for (t = 0; t < 4; ++t) {
            for (model = 1; model <= 3; ++model) {
                test_landing(trials[t], model, dbl);
            }
        }
    }
    TEST_CASE("the worst residual of each invariant over the 12 landings is within its tolerance, both builds");
    for (dbl = 0; dbl <= 1; ++dbl) {
        printf("  %s:", dbl ? "double" : "fixed");
        for (k = 0; k < GM_INV_N; ++k) {
            printf(" %.3g %s (%.1f %% of tol)", worst_value[dbl][k], gm_inv_unit(k), 100.0 * worst_ratio[dbl][k]);
            CHECK(worst_ratio[dbl][k] > 0.0 && worst_ratio[dbl][k] <= 1.0);
        }
        printf("\n");
    }
    test_catches_issue_case(0);
    test_catches_issue_case(1);
    test_catches_missing_work();
    TEST_CASE("drop data load");
    CHECK(data_load(&models, NULL, "data/mat/ch3-models.ini") == 0);
    CHECK(data_load(&tables, NULL, "data/thesis/ch3-tables.ini") == 0);
    test_drops(0, &models, &tables);
    test_drops(1, &models, &tables);
    ini_free(&models);
    ini_free(&tables);
    return test_summary("test_invariants");
}
