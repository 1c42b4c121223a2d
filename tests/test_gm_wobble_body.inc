/*
 * test_gm_wobble_body.inc — the wobbling-mass element against hand values,
 * compiled once per number type by test_gm_wobble_q.c / _d.c.
 *
 * The law (core/gm_wobble.c, §4.2.9): at each end e of a wobbling mass,
 * F_e = −k |Δ_e|² Δ_e − c Δ̇_e on the wobbling mass (and −F_e on the bone at
 * its attachment), Δ_e = wobbling-mass end − bone attachment point. A pure
 * translation of the mass by Δ displaces both ends by Δ.
 */
#include <math.h>
#include <stdio.h>

#include "core/gm.h"
#include "core/gm_body.h"
#include "core/gm_forces.h"
#include "host/model/gm_load.h"
#include "host/model/gm_build.h"
#include "host/model/touchdown.h"
#include "check.h"

static gm_model model;
static gm_data data;

static void run(const char *label)
{
    gm_spec spec;
    gm_trial_refs refs;
    int i, e;
    (void)e;
    char name[160];
    CHECK(gm_load(NULL, "front-somersault", 3, &spec, &refs) == 0);
    gm_touchdown_d(&spec);
    spec.gravity_on = 0;
    gm_build(&spec, &model);
    for (i = 0; i < GM_NW; ++i) {
        const double k = r_to_double(model.wob[i].stiffness_n_per_m3);
        const double c = r_to_double(model.wob[i].damping_ns_per_m);
        const double mass = r_to_double(model.wob[i].mass_kg);
        const double dx = 0.012, dy = -0.005; /* m */
        const double vx = 0.3, vy = 0.4;     /* m/s, relative to the bone (at rest here) */
        double r2 = dx * dx + dy * dy;
        snprintf(name, sizeof name, "%s: wobbling mass %d, displaced %.3f/%.3f m: F = -k|d|^2 d at both ends", label, i,
                 dx, dy);
        TEST_CASE(name);
        /* gm_init puts every wobbling mass at rest on its bone, moving with
         * it (both ends' velocities equal the bone points'): a pure shift of
         * the position then leaves Δ̇ = 0 at both ends */
        gm_init(&model, &data);
        data.wob_pos[i][0] = r_add(&data.num, data.wob_pos[i][0], r_from_double(dx));
        data.wob_pos[i][1] = r_add(&data.num, data.wob_pos[i][1], r_from_double(dy));
        gm_kinematics(&model, &data);
        gm_force_wobble(&model, &data);
        for (e = 0; e < 2; ++e) {
            double fx = r_to_double(data.work.wob_force[i][e].x);
            double fy = r_to_double(data.work.wob_force[i][e].y);
            CHECK_NEAR(fx, -k * r2 * dx, 1e-6 * fabs(k * r2 * dx) + 1e-6);
            CHECK_NEAR(fy, -k * r2 * dy, 1e-6 * fabs(k * r2 * dy) + 1e-6);
        }
        CHECK_NEAR(r_to_double(data.work.wob_acc[i].x), -2.0 * k * r2 * dx / mass, 1e-5 * fabs(2.0 * k * r2 * dx / mass));
        snprintf(name, sizeof name, "%s: wobbling mass %d, sliding at %.1f/%.1f m/s: F = -c v at both ends", label, i, vx,
                 vy);
        TEST_CASE(name);
        {
            gm_data ref;
            gm_init(&model, &ref);
            gm_init(&model, &data);
            data.wob_vel[i][0] = r_add(&data.num, ref.wob_vel[i][0], r_from_double(vx));
            data.wob_vel[i][1] = r_add(&data.num, ref.wob_vel[i][1], r_from_double(vy));
        }
        gm_kinematics(&model, &data);
        gm_force_wobble(&model, &data);
        for (e = 0; e < 2; ++e) {
            CHECK_NEAR(r_to_double(data.work.wob_force[i][e].x), -c * vx, 1e-6 * c + 1e-6);
            CHECK_NEAR(r_to_double(data.work.wob_force[i][e].y), -c * vy, 1e-6 * c + 1e-6);
        }
        CHECK(data.num.flags == 0u);
    }
}
