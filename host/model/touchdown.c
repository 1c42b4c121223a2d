/*
 * touchdown.c — the touchdown state of a landing (spec->q0, qd0) from
 * what the thesis gives (Tables 4.18–4.20) plus two documented estimates
 * for what it does not (the trunk angle and the whole-body angular velocity
 * survive only in the lost Figure 4.28):
 *   - trunk orientation: as given, or else chosen so the whole-body CoM is
 *     `com_ahead_of_mp_m` in front of the MP joint (default 0: over it);
 *   - the common angular velocity: chosen so the angular momentum about the
 *     CoM equals `angular_momentum_kgm2ps` (default 0).
 * The lowest contact point is placed on the undeformed mat surface.
 *
 * Uses the core's own kinematics (so the geometry is the model's), compiled
 * once per number type like every bridge; the harness uses the double one.
 */
#include "touchdown.h"

#include <math.h>
#include <string.h>

#include "core/gm.h"
#include "core/gm_body.h"
#include "gm_build.h"

#define gm_touchdown LM_NS(gm_touchdown)

typedef struct td_eval {
    double com[2];
    double com_vel[2];
    double h_about_com;
    double lowest_contact_y;
} td_eval;

static void evaluate(const gm_spec *spec, td_eval *e)
{
    gm_model m;
    gm_data d;
    double mass = 0.0;
    double mx = 0.0, my = 0.0, mvx = 0.0, mvy = 0.0, h = 0.0;
    int k;
    gm_build(spec, &m);
    gm_init(&m, &d); /* runs the kinematics and puts the wobbling masses at rest on their bones */
    for (k = 0; k < GM_NB; ++k) {
        double bm = r_to_double(m.body[k].mass_kg);
        gm_vec p, v, arm;
        gm_point_world(&d.num, &m, &d, k, &m.body[k].com, &p, &v, &arm);
        mass += bm;
        mx += bm * r_to_double(p.x);
        my += bm * r_to_double(p.y);
        mvx += bm * r_to_double(v.x);
        mvy += bm * r_to_double(v.y);
    }
    if (m.on.wobble) {
        for (k = 0; k < GM_NW; ++k) {
            double wm = r_to_double(m.wob[k].mass_kg);
            mass += wm;
            mx += wm * r_to_double(d.wob_pos[k][0]);
            my += wm * r_to_double(d.wob_pos[k][1]);
            mvx += wm * r_to_double(d.wob_vel[k][0]);
            mvy += wm * r_to_double(d.wob_vel[k][1]);
        }
    }
    e->com[0] = mx / mass;
    e->com[1] = my / mass;
    e->com_vel[0] = mvx / mass;
    e->com_vel[1] = mvy / mass;
    for (k = 0; k < GM_NB; ++k) {
        double bm = r_to_double(m.body[k].mass_kg);
        gm_vec p, v, arm;
        gm_point_world(&d.num, &m, &d, k, &m.body[k].com, &p, &v, &arm);
        h += r_to_double(m.body[k].inertia_kgm2) * r_to_double(d.qd[2 + k]);
        h += bm * ((r_to_double(p.x) - e->com[0]) * (r_to_double(v.y) - e->com_vel[1]) -
                   (r_to_double(p.y) - e->com[1]) * (r_to_double(v.x) - e->com_vel[0]));
    }
    if (m.on.wobble) {
        for (k = 0; k < GM_NW; ++k) {
            double wm = r_to_double(m.wob[k].mass_kg);
            h += r_to_double(m.wob[k].inertia_kgm2) * r_to_double(d.wob_vel[k][2]);
            h += wm * ((r_to_double(d.wob_pos[k][0]) - e->com[0]) * (r_to_double(d.wob_vel[k][1]) - e->com_vel[1]) -
                       (r_to_double(d.wob_pos[k][1]) - e->com[1]) * (r_to_double(d.wob_vel[k][0]) - e->com_vel[0]));
        }
    }
    e->h_about_com = h;
    e->lowest_contact_y = 1e9;
    for (k = 0; k < GM_NC; ++k) {
        gm_vec p, v, arm;
        gm_point_world(&d.num, &m, &d, m.contact[k].body, &m.contact[k].at, &p, &v, &arm);
        if (r_to_double(p.y) < e->lowest_contact_y) {
            e->lowest_contact_y = r_to_double(p.y);
        }
    }
}

/* absolute angles from the trunk angle φ4 and the joint angles (all rad) */
static void set_angles(gm_spec *s, double trunk_phi)
{
    const double deg = M_PI / 180.0;
    const gm_spec_touchdown *t = &s->td;
    double thigh = trunk_phi - (t->hip_deg - 180.0) * deg;     /* hip = 180 + (φ4 - φ3) */
    double shank = thigh + (t->knee_deg - 180.0) * deg;        /* knee = 180 - (φ3 - φ2) */
    double foot = shank - t->ankle_deg * deg;                  /* ankle = φ2 - φ1 */
    double toes = foot + (180.0 - t->mp_deg) * deg;            /* mp = 180 - (φ0 - φ1) */
    double arm = trunk_phi + (180.0 + t->shoulder_deg) * deg;  /* shoulder flexion = φ5 - φ4 - 180 */
    s->q0[2] = toes;
    s->q0[3] = foot;
    s->q0[4] = shank;
    s->q0[5] = thigh;
    s->q0[6] = trunk_phi;
    s->q0[7] = arm;
}

/* absolute rates from the trunk rate and the joint rates (rad/s) */
static void set_rates(gm_spec *s, double trunk_rate, double vx_mp, double vy_mp)
{
    const double deg = M_PI / 180.0;
    const gm_spec_touchdown *t = &s->td;
    double thigh = trunk_rate - t->hip_dps * deg;   /* hip rate = φ̇4 - φ̇3 */
    double shank = thigh + t->knee_dps * deg;       /* knee rate = -(φ̇3 - φ̇2) */
    double foot = shank - t->ankle_dps * deg;       /* ankle rate = φ̇2 - φ̇1 */
    double toes = foot - t->mp_dps * deg;           /* mp rate = -(φ̇0 - φ̇1) */
    double arm = trunk_rate - t->shoulder_dps * deg;/* shoulder extension rate = -(φ̇5 - φ̇4) */
    s->qd0[0] = vx_mp;
    s->qd0[1] = vy_mp;
    s->qd0[2] = toes;
    s->qd0[3] = foot;
    s->qd0[4] = shank;
    s->qd0[5] = thigh;
    s->qd0[6] = trunk_rate;
    s->qd0[7] = arm;
}

void gm_touchdown(gm_spec *s)
{
    const double deg = M_PI / 180.0;
    td_eval e;
    double trunk_phi = 90.0 * deg;
    double travel = s->td.travel_forward ? 1.0 : -1.0;
    double h0, h1, omega, vx0, vy0;
    int i;
    s->mp_rest_deg = s->td.mp_deg;
    for (i = 0; i < 8; ++i) {
        s->q0[i] = 0.0;
        s->qd0[i] = 0.0;
    }
    if (s->td.have_trunk_angle) {
        trunk_phi = (90.0 - s->td.trunk_deg) * deg;
    } else if (s->td.have_shank_angle) {
        set_angles(s, trunk_phi);
        trunk_phi += (90.0 - s->td.shank_deg) * deg - s->q0[4];
    } else if (s->td.have_foot_pitch) {
        /* the foot's absolute angle is φ4 minus a constant set by the joint
         * angles: shift φ4 until the sole is pitched as given */
        set_angles(s, trunk_phi);
        trunk_phi += (-s->td.foot_pitch_deg * deg) - s->q0[3];
    } else {
        /* rotate the posture about the MP so the CoM sits com_ahead_of_mp_m
         * in front of it (in the facing direction) */
        double rx, ry, r, want;
        set_angles(s, trunk_phi);
        evaluate(s, &e);
        rx = e.com[0];
        ry = e.com[1];
        r = sqrt(rx * rx + ry * ry);
        want = atan2(sqrt(fmax(r * r - s->td.com_ahead_of_mp_m * s->td.com_ahead_of_mp_m, 0.0)),
                     s->td.com_ahead_of_mp_m);
        trunk_phi += want - atan2(ry, rx);
    }
    set_angles(s, trunk_phi);
    evaluate(s, &e);
    s->q0[1] = -e.lowest_contact_y; /* the lowest contact point on the surface */
    /* velocities: H(Ω) and v_com(Ω, v_mp) are linear; two evaluations give them */
    set_rates(s, 0.0, 0.0, 0.0);
    evaluate(s, &e);
    h0 = e.h_about_com;
    vx0 = e.com_vel[0];
    vy0 = e.com_vel[1];
    set_rates(s, 1.0, 0.0, 0.0);
    evaluate(s, &e);
    h1 = e.h_about_com - h0;
    /* + forward rotation = clockwise for a gymnast facing +x */
    omega = (-s->td.angular_momentum_kgm2ps - h0) / h1;
    set_rates(s, omega, 0.0, 0.0);
    evaluate(s, &e);
    (void)vx0;
    (void)vy0;
    set_rates(s, omega, travel * s->td.v_horiz_mps - e.com_vel[0], -s->td.v_down_mps - e.com_vel[1]);
}
