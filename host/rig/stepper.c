/*
 * stepper.c — see stepper.h.
 */
#include "stepper.h"

#include "core/gm.h"
#include "core/muscle.h"

void rig_model_step(const gm_model *m, gm_data *d, const int from_ramp[GM_NM])
{
    int i;
    if (d->act_ext_on) {
        for (i = 0; i < GM_NM; ++i) {
            if (from_ramp[i]) {
                d->act_ext[i] = muscle_ramp_level(&d->num, &m->mus[i].act, d->time_s);
            }
        }
    }
    gm_step(m, d);
}
