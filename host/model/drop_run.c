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

/* Samples around the vertical peak, for the parabolic refinement (it makes
 * the time of the peak continuous instead of snapping to a step), and
 * whether the impactor has touched the mat yet. */
typedef struct drop_track {
    double f_before;
    double f_after;
    double f_last;
    int awaiting_after;
    int was_in_contact;
} drop_track;

/* the peaks and extremes after one step */
static void track_peaks(drop_result *res, drop_track *tr, int top_layer, const drop_data *d)
{
    double t = r_to_double(d->time_s);
    double fv = r_to_double(d->plate_vert_n);
    double fh = r_to_double(d->plate_horiz_n);
    double def = r_to_double(d->imp_disp_m);
    double hdef = r_to_double(d->imp_x_m);
    if (tr->awaiting_after) {
        tr->f_after = fv;
        tr->awaiting_after = 0;
    }
    if (fv > res->peak_vert_n) {
        res->peak_vert_n = fv;
        res->time_to_peak_vert_s = t;
        res->deformation_at_peak_m = def;
        tr->f_before = tr->f_last;
        tr->awaiting_after = 1;
    }
    tr->f_last = fv;
    if (r_to_double(d->top_force_n) > res->peak_top_n) {
        res->peak_top_n = r_to_double(d->top_force_n);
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
    if (top_layer >= 0 && r_to_double(d->mat.disp_m[top_layer]) > res->top_layer_max_m) {
        res->top_layer_max_m = r_to_double(d->mat.disp_m[top_layer]);
    }
}

/* contact, separation and the rebound; 1 once the rest of the flight is
 * ballistic (the run can stop) */
static int track_contact(drop_result *res, drop_track *tr, const drop_spec *spec, const drop_data *d)
{
    double def = r_to_double(d->imp_disp_m);
    if (d->in_contact) {
        tr->was_in_contact = 1;
        res->separated = 0;
    } else if (tr->was_in_contact && r_to_double(d->imp_vel_mps) < 0.0) {
        /* off the mat and moving up (it may still come back down onto a
         * mat whose layers are still moving, so keep going) */
        if (!res->separated) {
            res->contact_time_s = r_to_double(d->time_s);
        }
        res->separated = 1;
    }
    if (res->separated && spec->gravity_mps2 > 0.0 && def < 0.0) {
        /* above the undeformed surface, in free flight: the rest of the
         * rebound is ballistic, apex height = current height + v^2/2g */
        double v_up = -r_to_double(d->imp_vel_mps);
        res->rebound_height_m = -def + v_up * v_up / (2.0 * spec->gravity_mps2);
        return 1;
    }
    return 0;
}

/* 1 when nothing the run reports can change any more, so the rest of
 * t_max need not be run: without gravity (the thesis's Chapter 3 tables)
 * a single spring-damper mat (no layer mass that could still move) whose
 * impactor has left it, is above the surface and moving up, meets no
 * force again: its velocities stay as they are, so the deformation only
 * falls, the plate reads its constant no-load value (at most the peak
 * already kept, whose after-sample is taken), the horizontal travel does
 * not grow (vx <= 0) and the contact time is set. Only `steps` differs
 * from running to t_max (tests/test_mat.c checks every other field,
 * bit for bit). With gravity, track_contact's ballistic end comes first. */
static int tail_is_inert(const drop_result *res, const drop_track *tr, const drop_spec *spec, const drop_data *d)
{
    return spec->gravity_mps2 == 0.0 && spec->n_springs == 1 && res->separated && !tr->awaiting_after &&
           !d->in_contact && r_to_double(d->imp_disp_m) < 0.0 && r_to_double(d->imp_vel_mps) < 0.0 &&
           r_to_double(d->imp_vx_mps) <= 0.0 && r_to_double(d->plate_vert_n) <= res->peak_vert_n;
}

/* 1 when the vertical peak (with its time, its deformation and its
 * parabola's after-sample) and the deepest deformation are final, for a
 * spec that asks only for those (stop_after_peaks). Without gravity, on a
 * single spring-damper with k, r >= 0, once the impactor has touched and
 * moves up: its acceleration -f/m is never positive (f >= 0), so the
 * velocity stays negative and the deformation z never grows again; with
 * z <= z_max and a rate term z zdot or zdot <= 0 the spring force is at
 * most k z_max. The first step that reached z_max did so moving down
 * (zdot > 0), so its force, already in the peak, was at least k z_max.
 * Every rounding here is monotone (round to nearest; the fixed build's
 * saturation too) and track_peaks keeps only a strictly higher value, so
 * the claim holds for the computed numbers, bit for bit (tests/test_mat.c
 * compares with the full run). Nothing in the tail can overflow: every
 * value there is bounded by one already met. */
static int peaks_are_final(const drop_track *tr, const drop_spec *spec, const drop_data *d)
{
    return spec->stop_after_peaks && spec->gravity_mps2 == 0.0 && spec->n_springs == 1 &&
           spec->stiffness_n_per_m[0] >= 0.0 && spec->damping[0] >= 0.0 &&
           spec->impactor_mass_kg + spec->effective_mat_mass_kg > 0.0 && tr->was_in_contact && !tr->awaiting_after &&
           r_to_double(d->imp_vel_mps) < 0.0;
}

/* the vertical peak through the parabola of the samples either side of it */
static void refine_peak(drop_result *res, const drop_track *tr, double dt_s)
{
    double curv;
    if (tr->awaiting_after || !(res->peak_vert_n > 0.0)) {
        return;
    }
    curv = tr->f_before - 2.0 * res->peak_vert_n + tr->f_after;
    if (curv < 0.0) {
        double off = 0.5 * (tr->f_before - tr->f_after) / curv; /* in steps, |off| <= 0.5 */
        if (off > -1.0 && off < 1.0) {
            res->time_to_peak_vert_s += off * dt_s;
            res->peak_vert_n -= 0.25 * (tr->f_before - tr->f_after) * off;
        }
    }
}

void drop_run(const drop_spec *spec, drop_result *res, drop_trace_fn trace, void *ctx)
{
    drop_model m;
    drop_data d; /* on the stack: runs may be concurrent */
    drop_track tr;
    long max_steps = (long)(spec->t_max_s / spec->dt_s + 0.5);
    long k;
    int top_layer = spec->n_springs - 2;
    memset(res, 0, sizeof *res);
    memset(&tr, 0, sizeof tr);
    drop_spec_to_model(spec, &m);
    drop_init(&m, &d, r_from_double(spec->v_down_mps), r_from_double(spec->v_horiz_mps));
    for (k = 0; k < max_steps; ++k) {
        drop_step(&m, &d);
        if (trace != NULL) {
            trace(ctx, r_to_double(d.time_s), r_to_double(d.plate_vert_n), r_to_double(d.plate_horiz_n),
                  r_to_double(d.imp_disp_m), r_to_double(d.imp_x_m));
        }
        track_peaks(res, &tr, top_layer, &d);
        if (track_contact(res, &tr, spec, &d) ||
            (trace == NULL && (tail_is_inert(res, &tr, spec, &d) || peaks_are_final(&tr, spec, &d)))) {
            k++;
            break;
        }
    }
    res->steps = k;
    refine_peak(res, &tr, spec->dt_s);
    res->num_flags = d.num.flags;
    res->num_events = d.num.events;
}
