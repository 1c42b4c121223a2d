/*
 * drop_run.c — drop-test runner, generic over the number type: compiled
 * once per build of the core (see drop_run.h). Conversions to and from
 * double happen only here, at the edge.
 */
#include "drop_run.h"

#include <string.h>

#include "core/drop.h"
#include "drop_model_conv.h"

#define drop_run LM_NS(drop_run)

void drop_spec_to_model(const drop_spec *s, drop_model *m)
{
    int i;
    memset(m, 0, sizeof *m);
    m->vert.n_springs = s->n_springs;
    for (i = 0; i < s->n_springs && i < MAT_MAX_SPRINGS; ++i) {
        m->vert.spring[i].law = s->law[i];
        m->vert.spring[i].stiffness_n_per_m = r_from_double(s->stiffness_n_per_m[i]);
        m->vert.spring[i].damping = r_from_double(s->damping[i]);
    }
    for (i = 0; i < s->n_springs - 1 && i < MAT_MAX_MASSES; ++i) {
        m->vert.layer_mass_kg[i] = r_from_double(s->layer_mass_kg[i]);
    }
    m->horiz.law = s->horiz_law;
    m->horiz.k1 = r_from_double(s->horiz_k1);
    m->horiz.k2 = r_from_double(s->horiz_k2);
    m->horiz.k3 = r_from_double(s->horiz_k3);
    m->horiz.damping_ns_per_m2 = r_from_double(s->horiz_damping);
    m->impactor_mass_kg = r_from_double(s->impactor_mass_kg);
    m->horiz_mass_kg = r_from_double(s->horiz_mass_kg > 0.0 ? s->horiz_mass_kg : s->impactor_mass_kg);
    m->effective_mat_mass_kg = r_from_double(s->effective_mat_mass_kg);
    m->reported_offset_n = r_from_double(s->reported_offset_n);
    m->zero_plate = s->plate_zeroed ? 1 : 0;
    m->gravity_mps2 = r_from_double(s->gravity_mps2);
    m->dt_s = r_from_double(s->dt_s);
}

void drop_run(const drop_spec *spec, drop_result *res, drop_trace_fn trace, void *ctx)
{
    drop_model m;
    drop_data d; /* on the stack: runs may be concurrent */
    long max_steps = (long)(spec->t_max_s / spec->dt_s + 0.5);
    long k;
    int was_in_contact = 0;
    int top_layer = spec->n_springs - 2;
    /* samples around the vertical peak, for parabolic refinement (makes the
     * time of the peak continuous instead of snapping to a step) */
    double f_before = 0.0;
    double f_after = 0.0;
    double f_last = 0.0;
    int awaiting_after = 0;
    memset(res, 0, sizeof *res);
    drop_spec_to_model(spec, &m);
    drop_init(&m, &d, r_from_double(spec->v_down_mps), r_from_double(spec->v_horiz_mps));
    for (k = 0; k < max_steps; ++k) {
        double t;
        double fv;
        double fh;
        double def;
        double hdef;
        drop_step(&m, &d);
        t = r_to_double(d.time_s);
        fv = r_to_double(d.plate_vert_n);
        fh = r_to_double(d.plate_horiz_n);
        def = r_to_double(d.imp_disp_m);
        hdef = r_to_double(d.imp_x_m);
        if (trace != NULL) {
            trace(ctx, t, fv, fh, def, hdef);
        }
        if (awaiting_after) {
            f_after = fv;
            awaiting_after = 0;
        }
        if (fv > res->peak_vert_n) {
            res->peak_vert_n = fv;
            res->time_to_peak_vert_s = t;
            res->deformation_at_peak_m = def;
            f_before = f_last;
            awaiting_after = 1;
        }
        f_last = fv;
        if (r_to_double(d.top_force_n) > res->peak_top_n) {
            res->peak_top_n = r_to_double(d.top_force_n);
        }
        if ((fh < 0 ? -fh : fh) > res->peak_horiz_n) {
            res->peak_horiz_n = fh < 0 ? -fh : fh;
            res->time_to_peak_horiz_s = t;
        }
        if (def > res->max_deformation_m) {
            res->max_deformation_m = def;
        }
        if (hdef > res->max_horiz_deformation_m) {
            res->max_horiz_deformation_m = hdef;
        }
        if (top_layer >= 0 && r_to_double(d.mat.disp_m[top_layer]) > res->top_layer_max_m) {
            res->top_layer_max_m = r_to_double(d.mat.disp_m[top_layer]);
        }
        if (d.in_contact) {
            was_in_contact = 1;
            res->separated = 0;
        } else if (was_in_contact && r_to_double(d.imp_vel_mps) < 0.0) {
            /* off the mat and moving up (it may still come back down onto a
             * mat whose layers are still moving, so keep going) */
            if (!res->separated) {
                res->contact_time_s = t;
            }
            res->separated = 1;
        }
        if (res->separated && spec->gravity_mps2 > 0.0 && def < 0.0) {
            /* above the undeformed surface, in free flight: the rest of the
             * rebound is ballistic, apex height = current height + v^2/2g */
            double v_up = -r_to_double(d.imp_vel_mps);
            res->rebound_height_m = -def + v_up * v_up / (2.0 * spec->gravity_mps2);
            k++;
            break;
        }
    }
    res->steps = k;
    if (!awaiting_after && res->peak_vert_n > 0.0) {
        double curv = f_before - 2.0 * res->peak_vert_n + f_after;
        if (curv < 0.0) {
            double off = 0.5 * (f_before - f_after) / curv; /* in steps, |off| <= 0.5 */
            if (off > -1.0 && off < 1.0) {
                res->time_to_peak_vert_s += off * spec->dt_s;
                res->peak_vert_n -= 0.25 * (f_before - f_after) * off;
            }
        }
    }
    res->num_flags = d.num.flags;
    res->num_events = d.num.events;
}
