/*
 * identify_knee.c — the knee moment balance of a landing (identify.h,
 * id_knee_balance): where the ground force passes the knee and what the
 * knee muscles hold against it. Works on the core's own state (double
 * build), stepping the model like the harness does. The forces of the state
 * at time t are read from a copy of the data stepped by a model whose step
 * is zero: every Runge–Kutta stage is then evaluated at that state, and the
 * work area holds its forces (after a real step it holds those of the last
 * stage's trial point, which a stiff contact makes unrepresentative).
 */
#define LM_REAL_DOUBLE 1

#include "identify.h"

#include <math.h>
#include <string.h>

#include "core/gm.h"
#include "host/model/gm_build.h"

void id_knee_balance(const gm_spec *spec, id_knee *out)
{
    static gm_model m; /* large: not on the stack (the report is single-threaded) */
    static gm_model m0;
    static gm_data d;
    static gm_data probe;
    long n = (long)(spec->td.duration_s / spec->dt_s + 0.5);
    long k;
    double impulse = 0.0, sum_m = 0.0, sum_t = 0.0;
    long loaded = 0;
    memset(out, 0, sizeof *out);
    gm_build(spec, &m);
    m0 = m;
    m0.dt_s = 0.0;
    gm_init(&m, &d);
    for (k = 0; k < n; ++k) {
        const gm_work *w = &probe.work;
        double fy = 0.0, fx = 0.0, mz = 0.0, cop = 0.0;
        double kx, ky;
        int c;
        probe = d;
        gm_step(&m0, &probe);
        gm_step(&m, &d);
        kx = w->origin[GM_THIGH].x;
        ky = w->origin[GM_THIGH].y;
        for (c = 0; c < GM_NC; ++c) {
            double px = w->contact_pos[c].x, py = w->contact_pos[c].y;
            double cx = w->contact_force[c].x, cy = w->contact_force[c].y;
            fx += cx;
            fy += cy;
            cop += px * cy;
            /* moment about the knee of the force on the foot: + extends the knee */
            mz += (px - kx) * cy - (py - ky) * cx;
        }
        impulse += fy * spec->dt_s;
        if (fy > 100.0) {
            sum_m += mz;
            sum_t += w->joint_torque[GM_J_KNEE];
            loaded++;
        }
        if (fy > out->peak_foot_force_n) {
            out->peak_foot_force_n = fy;
            out->t_peak_s = probe.time_s;
            out->grf_moment_knee_nm = mz;
            out->knee_muscle_torque_nm = w->joint_torque[GM_J_KNEE];
            out->cop_ahead_of_mp_m = cop / fy - w->origin[GM_TOES].x;
            out->knee_ahead_of_cop_m = kx - cop / fy;
            out->knee_deg = r_to_double(probe.out.joint_deg[GM_J_KNEE]);
            out->hgrf_at_peak_n = fx;
        }
    }
    out->foot_impulse_ns = impulse;
    out->loaded_s = (double)loaded * spec->dt_s;
    out->mean_grf_moment_knee_nm = loaded > 0 ? sum_m / (double)loaded : 0.0;
    out->mean_knee_muscle_torque_nm = loaded > 0 ? sum_t / (double)loaded : 0.0;
    out->mass_kg = r_to_double(m.total_mass_kg);
}
