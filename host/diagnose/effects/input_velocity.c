/*
 * input_velocity.c — a misstated input: the touchdown (or impact)
 * velocity is not what the kinematics stated, by more than their stated
 * uncertainty. Fitted like an effect; reported as "the input looks wrong"
 * with the corrected value.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static const char *not_applicable(const effect_base *b, int variant)
{
    if (variant == 1 && b->drop != NULL && b->drop->v_horiz_mps == 0.0) {
        return "a vertical drop has no horizontal velocity";
    }
    return NULL;
}

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    if (variant == 0) {
        s->td.v_down_mps += p[0];
    } else {
        s->td.v_horiz_mps += p[0];
    }
}

static void apply_drop(drop_spec *s, int variant, const double *p)
{
    if (variant == 0) {
        s->v_down_mps += p[0];
    } else {
        s->v_horiz_mps += p[0];
    }
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    double stated = b->gm != NULL ? (variant == 0 ? b->gm->td.v_down_mps : b->gm->td.v_horiz_mps)
                                  : (variant == 0 ? b->drop->v_down_mps : b->drop->v_horiz_mps);
    snprintf(buf, n, "the %s velocity looks %.3f m/s %s than stated (%.2f -> %.2f m/s in the first trial)",
             variant == 0 ? "vertical" : "horizontal", p[0] >= 0.0 ? p[0] : -p[0], p[0] >= 0.0 ? "higher" : "lower",
             stated, stated + p[0]);
}

const effect_def input_velocity = {
    "td_velocity",
    "touchdown velocity misstated (input)",
    "The velocity the kinematics give for the instant of touchdown (or the drop's impact) is off by more "
    "than its stated uncertainty: a calibration, digitising or timing error of the video.",
    "every trial's peak too high or low together, the force rising too early or late, with the shape kept",
    "section 4.2.22 (touchdown velocities from video, Table 4.18), section 3.4.2 (drop velocities from video)",
    EFFECT_LANDING | EFFECT_DROP | EFFECT_INPUT,
    1,
    { { "delta_mps", "stated velocity error", -1.2, 1.2, 0.2, 0.5, 0.0, 0.0, 0 } },
    2, { "vertical", "horizontal" },
    not_applicable, apply_gm, apply_drop, NULL, 0, describe, 0.0, NULL, 0, 0
};
