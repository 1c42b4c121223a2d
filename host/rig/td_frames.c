/*
 * td_frames.c — see td_frames.h.
 */
#include "td_frames.h"

#include <math.h>
#include <string.h>

#include "host/model/touchdown.h"

void rig_td_store(rig_td_frames *td, const rig_msg *m, int64_t index)
{
    int g = (int)(m->msg->id - RIG_ID_TD_BODY);
    int i;
    if (g < 0 || g >= RIG_TD_GROUPS) {
        return;
    }
    for (i = 0; i < 4; ++i) {
        td->value[g][i] = rig_phys(m, i);
    }
    td->have[g] = 1;
    td->index[g] = index;
}

static int in(double v, double lo, double hi)
{
    return v >= lo && v <= hi;
}

int rig_td_spec(const gm_spec *trial, const rig_td_frames *td, gm_spec *out, const char **why)
{
    gm_spec_touchdown *t;
    *out = *trial;
    t = &out->td;
    if (td->have[RIG_TD_ANGLES]) {
        const double *a = td->value[RIG_TD_ANGLES];
        if (!in(a[0], -180, 180) || !in(a[1], 30, 200) || !in(a[2], 30, 200) || !in(a[3], 30, 180)) {
            *why = "TD_ANGLES outside shoulder -180..180, hip/knee 30..200, ankle 30..180 deg";
            return -1;
        }
        t->shoulder_deg = a[0];
        t->hip_deg = a[1];
        t->knee_deg = a[2];
        t->ankle_deg = a[3];
    }
    if (td->have[RIG_TD_RATES]) {
        const double *r = td->value[RIG_TD_RATES];
        t->shoulder_dps = r[0];
        t->hip_dps = r[1];
        t->knee_dps = r[2];
        t->ankle_dps = r[3];
    }
    if (td->have[RIG_TD_BODY]) {
        const double *b = td->value[RIG_TD_BODY];
        const double deg = M_PI / 180.0;
        double w0;
        double w1;
        double want;
        if (!in(-b[0], 0.0, 20.0) || !in(b[2], -180, 180)) {
            *why = "TD_BODY: CoM vertical velocity must be 0..-20 m/s (downward), trunk angle -180..180 deg";
            return -1;
        }
        t->v_down_mps = -b[0];
        t->v_horiz_mps = b[1];
        t->have_trunk_angle = 1;
        t->have_shank_angle = 0;
        t->have_foot_pitch = 0;
        t->trunk_deg = b[2];
        /* the trunk rate (phi-dot of the trunk, + anticlockwise) is affine in the angular momentum */
        t->angular_momentum_kgm2ps = 0.0;
        gm_touchdown_d(out);
        w0 = out->qd0[6];
        t->angular_momentum_kgm2ps = 1.0;
        gm_touchdown_d(out);
        w1 = out->qd0[6];
        want = -b[3] * deg; /* + forward rotation = clockwise for a gymnast facing +x */
        if (!(fabs(w1 - w0) > 1e-12)) {
            *why = "TD_BODY: the trunk rate does not depend on the angular momentum (degenerate posture)";
            return -1;
        }
        t->angular_momentum_kgm2ps = (want - w0) / (w1 - w0);
    }
    gm_touchdown_d(out);
    {
        int i;
        for (i = 0; i < 8; ++i) {
            if (!(fabs(out->q0[i]) < 1e3) || !(fabs(out->qd0[i]) < 1e4)) {
                *why = "the touchdown state from the TD frames is not finite";
                return -1;
            }
        }
    }
    return 0;
}
