/*
 * tools/mujoco/bench_mujoco.c — `make bench-mujoco`: the landing core
 * against MuJoCo on a model of the same size, microseconds per step, both
 * measured in this one run (docs/PERFORMANCE.md).
 *
 *   bench_mujoco MODEL.xml [ROUNDS]
 *
 * MuJoCo (Debian's libmujoco-dev 2.2.2; a test tool, never linked into the
 * product): tools/mujoco/gymnast_planar.xml, 200 steps of 0.5 ms (0.1 s, a
 * landing's default duration) from a touchdown at 6.4 m/s down and 1.1 m/s
 * forward (the back somersault's, docs/MODEL.md §4), with RK4 (the core's
 * integrator) and with MuJoCo's default semi-implicit Euler. The core: the
 * four vault landings of model 3 and model 1 (0.1 s each), fixed point (the
 * product) and double (the reference). Each figure is the best of ROUNDS
 * (default 20) runs, the rounds of all six interleaved so that machine load
 * falls on all alike; wall time by CLOCK_MONOTONIC.
 */
#include <stdio.h>
#include <stdlib.h>

#include <mujoco/mujoco.h>

#include "hal/clock.h"

double core_us_per_step_q(int model, int repeats, long *steps_out, double *dt_us_out);
double core_us_per_step_d(int model, int repeats, long *steps_out, double *dt_us_out);

#define MJ_STEPS 200

/* the one OS clock of the tree (hal/clock.c, tools/layers.sh) */
static double now_s(void)
{
    return clock_mono_s();
}

static int dof_of(const mjModel *m, const char *joint)
{
    int id = mj_name2id(m, mjOBJ_JOINT, joint);
    return (id < 0) ? -1 : m->jnt_dofadr[id];
}

typedef struct mj_run {
    double us_per_step;
    double mean_contacts;
    double mean_constraints;
} mj_run;

/* one landing: reset, touchdown velocity, MJ_STEPS steps */
static void mj_landing(const mjModel *m, mjData *d, int integrator, double *wall_s, double *contacts,
                       double *constraints)
{
    int vz = dof_of(m, "base_z");
    int vx = dof_of(m, "base_x");
    int k;
    double t0;
    ((mjModel *)m)->opt.integrator = integrator;
    mj_resetData(m, d);
    d->qvel[vz] = -6.4;
    d->qvel[vx] = 1.1;
    *contacts = 0.0;
    *constraints = 0.0;
    t0 = now_s();
    for (k = 0; k < MJ_STEPS; ++k) {
        mj_step(m, d);
        *contacts += d->ncon;
        *constraints += d->nefc;
    }
    *wall_s = now_s() - t0;
    *contacts /= MJ_STEPS;
    *constraints /= MJ_STEPS;
}

int main(int argc, char **argv)
{
    char err[1000];
    mjModel *m;
    mjData *d;
    int rounds = (argc > 2) ? atoi(argv[2]) : 20;
    int r;
    mj_run rk4 = { -1.0, 0.0, 0.0 };
    mj_run euler = { -1.0, 0.0, 0.0 };
    double q3 = -1.0, d3 = -1.0, q1 = -1.0, d1 = -1.0;
    long n3 = 0, n1 = 0;
    double dt3_us = 0.0, dt1_us = 0.0; /* the models' own steps (issue 12: model 3 at 0.25 ms) */
    char label[64];
    if (argc < 2 || rounds < 1) {
        fprintf(stderr, "usage: bench_mujoco MODEL.xml [ROUNDS]\n");
        return 2;
    }
    m = mj_loadXML(argv[1], NULL, err, sizeof err);
    if (m == NULL) {
        fprintf(stderr, "bench_mujoco: %s: %s\n", argv[1], err);
        return 1;
    }
    d = mj_makeData(m);
    if (dof_of(m, "base_z") < 0 || dof_of(m, "base_x") < 0) {
        fprintf(stderr, "bench_mujoco: %s has no base_x/base_z joints\n", argv[1]);
        return 1;
    }
    for (r = 0; r < rounds; ++r) {
        double w;
        double c;
        double e;
        double v;
        mj_landing(m, d, mjINT_RK4, &w, &c, &e);
        if (rk4.us_per_step < 0.0 || 1e6 * w / MJ_STEPS < rk4.us_per_step) {
            rk4.us_per_step = 1e6 * w / MJ_STEPS;
        }
        rk4.mean_contacts = c;
        rk4.mean_constraints = e;
        mj_landing(m, d, mjINT_EULER, &w, &c, &e);
        if (euler.us_per_step < 0.0 || 1e6 * w / MJ_STEPS < euler.us_per_step) {
            euler.us_per_step = 1e6 * w / MJ_STEPS;
        }
        euler.mean_contacts = c;
        euler.mean_constraints = e;
        v = core_us_per_step_q(3, 1, &n3, &dt3_us);
        if (v < 0.0) {
            fprintf(stderr, "bench_mujoco: the core's landing data did not load\n");
            return 1;
        }
        q3 = (q3 < 0.0 || v < q3) ? v : q3;
        v = core_us_per_step_d(3, 1, &n3, &dt3_us);
        d3 = (d3 < 0.0 || v < d3) ? v : d3;
        v = core_us_per_step_q(1, 1, &n1, &dt1_us);
        q1 = (q1 < 0.0 || v < q1) ? v : q1;
        v = core_us_per_step_d(1, 1, &n1, &dt1_us);
        d1 = (d1 < 0.0 || v < d1) ? v : d1;
    }
    printf("# bench-mujoco: microseconds per step, best of %d interleaved rounds (CLOCK_MONOTONIC)\n", rounds);
    printf("# MuJoCo %s, %s: nq %d, nv %d, nu %d, dt %.4g s, %d steps per landing\n", mj_versionString(), argv[1],
           m->nq, m->nv, m->nu, m->opt.timestep, MJ_STEPS);
    printf("%-36s %10s %10s\n", "what", "us/step", "x real time");
    printf("%-36s %10.2f %10.1f   (mean %.1f contacts, %.1f constraint rows)\n", "MuJoCo RK4, 0.5 ms", rk4.us_per_step,
           500.0 / rk4.us_per_step, rk4.mean_contacts, rk4.mean_constraints);
    printf("%-36s %10.2f %10.1f   (mean %.1f contacts, %.1f constraint rows)\n", "MuJoCo Euler, 0.5 ms",
           euler.us_per_step, 500.0 / euler.us_per_step, euler.mean_contacts, euler.mean_constraints);
    snprintf(label, sizeof label, "core model 3 fixed (product), %.2g ms", 1e-3 * dt3_us);
    printf("%-36s %10.2f %10.1f   (%ld steps: 4 landings)\n", label, q3, dt3_us / q3, n3);
    printf("%-36s %10.2f %10.1f\n", "core model 3 double (reference)", d3, dt3_us / d3);
    snprintf(label, sizeof label, "core model 1 fixed, %.2g ms", 1e-3 * dt1_us);
    printf("%-36s %10.2f %10.1f   (%ld steps: 4 landings)\n", label, q1, dt1_us / q1, n1);
    printf("%-36s %10.2f %10.1f\n", "core model 1 double", d1, dt1_us / d1);
    /* per simulated second: the core steps twice as often as MuJoCo's 0.5 ms here */
    printf("MuJoCo RK4 / core model 3 fixed: %.2f x per step, %.2f x per simulated second\n",
           rk4.us_per_step / q3, (rk4.us_per_step / (1e6 * m->opt.timestep)) / (q3 / dt3_us));
    mj_deleteData(d);
    mj_deleteModel(m);
    return 0;
}
