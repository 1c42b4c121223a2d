/*
 * forecast.c — run-ahead of the landing model; see forecast.h.
 */
#include "forecast.h"

#include <string.h>

#include "stepper.h"

void rig_fc_track(rig_fc_result *r, real_t fz_n, real_t torque_nm, int32_t j)
{
    real_t mag = torque_nm < 0 ? -torque_nm : torque_nm;
    real_t best = r->peak_torque_nm < 0 ? -r->peak_torque_nm : r->peak_torque_nm;
    if (j == 0 || fz_n > r->peak_fz_n) {
        r->peak_fz_n = fz_n;
        r->peak_sample = j;
    }
    if (j == 0 || mag > best) {
        r->peak_torque_nm = torque_nm;
    }
}

long rig_fc_remaining(const rig_forecast *f)
{
    if (!f->running) {
        return 0;
    }
    return (long)(f->end_sample - f->sample) * f->n_sub - f->sub;
}

long rig_fc_steps(int n_sub, int32_t base, int32_t end_sample)
{
    long n = (long)(end_sample - base - 1) * n_sub;
    return n > 0 ? n : 0;
}

void rig_fc_begin(rig_forecast *f, const gm_model *m, const gm_data *snap, const int *from_ramp, int n_sub,
                  int32_t base, int32_t end_sample, const rig_fc_result *so_far)
{
    f->m = m;
    f->from_ramp = from_ramp;
    memcpy(&f->d, snap, sizeof f->d);
    f->n_sub = n_sub;
    f->sample = base + 1;
    f->end_sample = end_sample;
    f->sub = 0;
    f->events0 = snap->num.events;
    f->r = *so_far;
    f->r.overflow = 0;
    f->r.valid = 0;
    f->running = 1;
}

int rig_fc_run(rig_forecast *f, long max_steps)
{
    long k;
    for (k = 0; k < max_steps && f->running; ++k) {
        if (f->sample >= f->end_sample) {
            break;
        }
        rig_model_step(f->m, &f->d, f->from_ramp);
        if (f->sub == 0) {
            rig_fc_track(&f->r, f->d.out.grf_vert_n, f->d.out.bone_torque_nm[0], f->sample);
        }
        if (++f->sub == f->n_sub) {
            f->sub = 0;
            f->sample++;
        }
    }
    if (f->running && f->sample >= f->end_sample) {
        f->running = 0;
        f->r.overflow = f->d.num.events != f->events0;
        f->r.valid = 1;
    }
    return !f->running && f->r.valid;
}
