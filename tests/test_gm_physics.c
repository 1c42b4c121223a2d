/*
 * test_gm_physics.c — physics checks of the gymnast–mat model:
 * conservation of energy without dissipation, ballistic free flight with
 * conserved angular momentum, impulse = change of momentum, quiet standing
 * settling at body weight. Run in both number types.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "host/model/gm_load.h"
#include "host/model/gm_run.h"
#include "host/model/touchdown.h"
#include "check.h"

#define MAX_SAMPLES 25000

typedef struct trace {
    gm_sample s[MAX_SAMPLES];
    int n;
} trace;

static trace tr;

static void collect(void *ctx, const gm_sample *s)
{
    trace *t = ctx;
    if (t->n < MAX_SAMPLES) {
        t->s[t->n++] = *s;
    }
}

static gm_spec base_spec(const char *trial, int model)
{
    gm_spec spec;
    gm_trial_refs refs;
    int errors = gm_load(NULL, trial, model, &spec, &refs);
    CHECK_MSG(errors == 0, "gm_load(%s) gave %d errors", trial, errors);
    return spec;
}

static double total_energy(const gm_sample *s)
{
    return s->energy_kinetic_j + s->energy_potential_j + s->energy_elastic_j;
}

static void run(const gm_spec *spec, int dbl, double duration)
{
    tr.n = 0;
    if (dbl) {
        gm_run_d(spec, duration, collect, &tr, NULL);
    } else {
        gm_run_q(spec, duration, collect, &tr, NULL);
    }
}

static void test_energy(int dbl)
{
    gm_spec spec = base_spec("back-somersault", 1);
    double e0;
    double worst = 0.0;
    double ke0;
    int i;
    TEST_CASE(dbl ? "energy conserved within 0.5 % of KE over 0.5 s, no damping/muscles/contact (double)"
                  : "energy conserved within 0.5 % of KE over 0.5 s, no damping/muscles/contact (fixed)");
    spec.damping_on = 0;
    spec.muscles_on = 0;
    spec.contact_on = 0;
    gm_touchdown_d(&spec);
    run(&spec, dbl, 0.5);
    CHECK(tr.n == (int)(0.5 / spec.dt_s + 0.5));
    e0 = total_energy(&tr.s[0]);
    ke0 = tr.s[0].energy_kinetic_j;
    for (i = 0; i < tr.n; ++i) {
        double d = fabs(total_energy(&tr.s[i]) - e0);
        if (d > worst) {
            worst = d;
        }
    }
    printf("  worst |E - E0| = %.4f J of KE0 %.1f J (%.4f %%)\n", worst, ke0, 100.0 * worst / ke0);
    CHECK_MSG(worst < 0.005 * ke0, "worst energy drift %.3f J", worst);
    /* the energy must actually move between forms for the test to mean
     * anything: the wobbling masses and the MP spring oscillate */
    {
        double emax = 0.0;
        for (i = 0; i < tr.n; ++i) {
            if (tr.s[i].energy_elastic_j > emax) {
                emax = tr.s[i].energy_elastic_j;
            }
        }
        CHECK_MSG(emax > 0.01, "elastic energy stays at %.4f J: nothing was exchanged", emax);
    }
}

static void free_flight_errors(gm_spec *spec, int dbl, double *worst_pos, double *worst_h)
{
    double g = spec->gravity_mps2;
    double h0;
    double sx = spec->td.travel_forward ? 1.0 : -1.0;
    int i;
    gm_touchdown_d(spec);
    run(spec, dbl, 0.5);
    h0 = tr.s[0].angular_momentum_kgm2ps;
    *worst_pos = 0.0;
    *worst_h = 0.0;
    for (i = 0; i < tr.n; ++i) {
        double t = tr.s[i].time_s;
        double y = tr.s[0].com_m[1] + tr.s[0].com_vel_mps[1] * t - 0.5 * g * t * t;
        double x = tr.s[0].com_m[0] + sx * tr.s[0].com_vel_mps[0] * t;
        double e = fabs(tr.s[i].com_m[1] - y) + fabs(tr.s[i].com_m[0] - x);
        if (e > *worst_pos) {
            *worst_pos = e;
        }
        if (fabs(tr.s[i].angular_momentum_kgm2ps - h0) > *worst_h) {
            *worst_h = fabs(tr.s[i].angular_momentum_kgm2ps - h0);
        }
    }
}

static void test_free_flight(int dbl)
{
    gm_spec spec = base_spec("front-somersault", 2);
    double pos;
    double h;
    double pos2;
    double h2;
    TEST_CASE(dbl ? "free flight, passive body: ballistic CoM within 0.1 mm, |dH| < 1e-3 kg m^2/s over 0.5 s (double)"
                  : "free flight, passive body: ballistic CoM within 0.1 mm, |dH| < 1e-3 kg m^2/s over 0.5 s (fixed)");
    spec.contact_on = 0;
    spec.muscles_on = 0; /* wobbling masses, MP spring and dampers stay on */
    free_flight_errors(&spec, dbl, &pos, &h);
    printf("  worst CoM deviation %.3g m, worst |H - H0| %.3g kg m^2/s\n", pos, h);
    CHECK_MSG(pos < 1e-4, "CoM off the parabola by %.3g m", pos);
    CHECK_MSG(h < 1e-3, "angular momentum changed by %.3g", h);
    CHECK_MSG(tr.s[tr.n - 1].wobble_disp_m[2] > 1e-4 || tr.s[tr.n / 2].wobble_disp_m[0] > 1e-4,
              "the wobbling masses did not move: the check would be trivial");

    TEST_CASE(dbl ? "free flight, muscles on: CoM and H errors small and shrink with the step (double)"
                  : "free flight, muscles on: CoM and H errors small and shrink with the step (fixed)");
    spec.muscles_on = 1;
    free_flight_errors(&spec, dbl, &pos, &h);
    CHECK_MSG(fabs(tr.s[tr.n - 1].joint_deg[1] - tr.s[0].joint_deg[1]) > 1.0, "the knee did not move");
    spec.dt_s /= 2.0;
    free_flight_errors(&spec, dbl, &pos2, &h2);
    printf("  dt %.2g: CoM %.3g m, dH %.3g; dt/2: CoM %.3g m, dH %.3g\n", 2.0 * spec.dt_s, pos, h, pos2, h2);
    CHECK_MSG(pos < 1e-3 && h < 0.05, "errors %.3g m, %.3g", pos, h);
    /* integration error (not a modelling error): halving dt must cut it */
    CHECK_MSG(h2 < 0.5 * h || h < 1e-6, "dH %.3g -> %.3g did not converge", h, h2);
}

static void test_impulse(int dbl)
{
    gm_spec spec = base_spec("back-somersault", 3);
    double g = spec.gravity_mps2;
    double imp_v = 0.0;
    double imp_h = 0.0;
    double mass = spec.toes.mass_kg + spec.foot.mass_kg + spec.shank.mass_kg + spec.thigh.mass_kg +
                  spec.trunk.mass_kg + spec.upper_arm.mass_kg + spec.forearm.mass_kg + spec.wob_shank.mass_kg +
                  spec.wob_thigh.mass_kg + spec.wob_trunk.mass_kg;
    double dpv;
    double dph;
    int i;
    TEST_CASE(dbl ? "landing: foot-mat impulse = change of momentum, vertical 0.1 %, horizontal 0.5 % (double)"
                  : "landing: foot-mat impulse = change of momentum, vertical 0.1 %, horizontal 0.5 % (fixed)");
    gm_touchdown_d(&spec);
    run(&spec, dbl, 0.1);
    for (i = 0; i + 1 < tr.n; ++i) {
        double dt = tr.s[i + 1].time_s - tr.s[i].time_s;
        /* trapezoid rule over the samples (forces at each step's start) */
        /* the step-averaged (Runge-Kutta weighted) force is what acted over
         * [t_i, t_i+1]; the sample at t_i is instantaneous */
        imp_v += (tr.s[i].foot_mat_force_step_n - mass * g) * dt;
        imp_h += 0.5 * (tr.s[i].grf_horiz_n + tr.s[i + 1].grf_horiz_n) * dt;
    }
    dpv = mass * (tr.s[tr.n - 1].com_vel_mps[1] - tr.s[0].com_vel_mps[1]);
    dph = mass * (tr.s[tr.n - 1].com_vel_mps[0] - tr.s[0].com_vel_mps[0]);
    printf("  vertical impulse %.2f N s vs dp %.2f; horizontal %.2f vs %.2f\n", imp_v, dpv, imp_h, dph);
    CHECK_MSG(fabs(imp_v - dpv) < 0.001 * fabs(dpv), "vertical %.3f vs %.3f", imp_v, dpv);
    CHECK_MSG(fabs(imp_h - dph) < 0.005 * fabs(dpv), "horizontal %.3f vs %.3f", imp_h, dph);
}

static void test_standing(int dbl)
{
    gm_spec spec = base_spec("back-somersault", 1);
    double weight;
    double mean_step = 0.0;
    double mean_plate = 0.0;
    int i;
    int n = 0;
    TEST_CASE(dbl ? "quiet standing settles at GRF = body weight within 1 % (double)"
                  : "quiet standing settles at GRF = body weight within 1 % (fixed)");
    /* upright, foot flat, CoM over the foot, at rest on the mat; joints held
     * by stiff test springs (muscles off) */
    spec.td.ankle_deg = 89.0;
    spec.td.knee_deg = 180.0;
    spec.td.hip_deg = 180.0;
    spec.td.shoulder_deg = 0.0;
    spec.td.mp_deg = 180.0;
    spec.td.elbow_deg = 180.0;
    spec.td.shoulder_dps = spec.td.hip_dps = spec.td.knee_dps = spec.td.ankle_dps = spec.td.mp_dps = 0.0;
    spec.td.v_down_mps = 0.0;
    spec.td.v_horiz_mps = 0.0;
    spec.td.have_foot_pitch = 1;
    spec.td.foot_pitch_deg = 0.0;
    spec.muscles_on = 0;
    spec.hold_nm_per_rad = 3000.0;
    spec.hold_nms_per_rad = 20.0;
    /* A passive rigid body cannot stand on the thesis's mat: its rocking
     * stiffness (sum of k d^2 under the foot, about 700 N m/rad) is below
     * m g h (750 N m/rad), and its z-proportional damping vanishes as a
     * bounce unloads it, so the body rocks off its forefoot and falls over
     * (people balance actively). This test is about the vertical
     * equilibrium - gravity, contact, the mat columns, plate zeroing - so it
     * stands on a floor-like single Kelvin-Voigt layer (10x the mat's
     * series stiffness, damped), at a step fine enough for that damper. */
    spec.mat.n_springs = 1;
    spec.mat.law[0] = 1;
    spec.mat.stiffness_n_per_m[0] = 288000.0;
    spec.mat.damping[0] = 5000.0;
    spec.contact_vert_share[2] = 0.02; /* the toe tip's effective mass is 0.07 kg: a damper that
                                          settles the body would make it chatter at any step */
    spec.dt_s = 0.0001;
    gm_touchdown_d(&spec);
    weight = 9.81 * (spec.toes.mass_kg + spec.foot.mass_kg + spec.shank.mass_kg + spec.thigh.mass_kg +
                     spec.trunk.mass_kg + spec.upper_arm.mass_kg + spec.forearm.mass_kg + spec.wob_shank.mass_kg +
                     spec.wob_thigh.mass_kg + spec.wob_trunk.mass_kg);
    run(&spec, dbl, 2.0);
    for (i = tr.n / 2; i < tr.n; ++i) {
        mean_step += tr.s[i].foot_mat_force_step_n;
        mean_plate += tr.s[i].grf_vert_n;
        n++;
    }
    mean_step /= n;
    mean_plate /= n;
    printf("  last 1 s: mean plate GRF %.2f N, mean foot force %.2f N, final GRF %.2f N; body weight %.2f N; trunk %.2f deg\n",
           mean_plate, mean_step, tr.s[tr.n - 1].grf_vert_n, weight, tr.s[tr.n - 1].trunk_deg);
    CHECK_MSG(fabs(mean_plate - weight) < 0.01 * weight, "mean GRF %.1f vs weight %.1f", mean_plate, weight);
    CHECK_MSG(fabs(tr.s[tr.n - 1].grf_vert_n - weight) < 0.01 * weight, "final GRF %.1f vs weight %.1f",
              tr.s[tr.n - 1].grf_vert_n, weight);
    CHECK(tr.s[tr.n - 1].contact_bits != 0);
    CHECK(fabs(tr.s[tr.n - 1].trunk_deg) < 10.0);
}

int main(void)
{
    int dbl;
    for (dbl = 1; dbl >= 0; --dbl) {
        test_energy(dbl);
        test_free_flight(dbl);
        test_impulse(dbl);
        test_standing(dbl);
    }
    return test_summary("test_gm_physics");
}
