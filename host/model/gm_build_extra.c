/*
 * gm_build_extra.c — gm_spec.extra (doubles, thesis units) into
 * gm_model.extra and the ramps' delays (bridge: compiled per number type).
 * A zero extra leaves the model as gm_build made it (all fields 0 = off).
 */
#include "gm_build_extra.h"

#include <math.h>

void gm_build_extra(const gm_spec *s, gm_model *m)
{
    const gm_spec_extra *x = &s->extra;
    int i;
    int any_damping = 0;
    for (i = 0; i < GM_NJ; ++i) {
        /* N·m·s/rad -> N·m·s/° (the core's joint rates are in °/s) */
        double c = s->damping_on ? x->joint_damping_nms_per_rad[i] * M_PI / 180.0 : 0.0;
        m->extra.joint_damping_nms_per_deg[i] = r_from_double(c);
        any_damping |= (c != 0.0);
    }
    m->extra.joint_damping_on = any_damping;
    for (i = 0; i < GM_NC; ++i) {
        const gm_spec_series *e = &x->series[i];
        gm_series_elem *o = &m->extra.series[i];
        o->on = e->on ? 1 : 0;
        o->has_pad = e->has_pad ? 1 : 0;
        o->c1_n_per_mm = r_from_double(e->c1_n_per_mm);
        o->c3_n_per_mm3 = r_from_double(e->c3_n_per_mm3);
        o->c5_n_per_mm5 = r_from_double(e->c5_n_per_mm5);
        o->c7_n_per_mm7 = r_from_double(e->c7_n_per_mm7);
        o->damping_n_s_per_mm2 = r_from_double(s->damping_on ? e->damping_n_s_per_mm2 : 0.0);
        o->max_mm = r_from_double(e->max_mm > 0.0 ? e->max_mm : 25.0);
        o->compliance_mm_per_n = r_from_double(e->compliance_mm_per_n);
    }
    for (i = 0; i < GM_NM; ++i) {
        m->mus[i].act.delay_s = r_from_double(x->activation_delay_s);
    }
}
