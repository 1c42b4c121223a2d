/*
 * input_velocity.c — a misstated input: the touchdown (or impact)
 * velocity is not what the kinematics stated, by more than their stated
 * uncertainty. Fitted like an effect; reported as "the input looks wrong"
 * with the corrected value.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

/* The scale variant: a camera calibration (scale) error, which puts
 * every length the video gives off by one factor: both touchdown
 * velocities and the CoM's placement ahead of the MP (angles and angular
 * rates are ratios of lengths, unchanged). Its parameter keeps the unit of
 * the other variants: the vertical velocity error the factor makes at
 * SCALE_REF_MPS, f = 1 + delta / SCALE_REF_MPS, so one factor holds for
 * every trial of a session whatever its own speed. In a drop it scales
 * the impact velocity: on one drop the vertical form's offset, on drops
 * from several heights an error that grows with the speed, which one
 * offset cannot be. */
#define SCALE_REF_MPS 5.0

static double scale_factor(const double *p)
{
    return 1.0 + p[0] / SCALE_REF_MPS;
}

static const char *not_applicable(const effect_base *b, int variant)
{
    if (variant == 1 && b->drop != NULL && b->drop->v_horiz_mps == 0.0) {
        return "a vertical drop has no horizontal velocity";
    }
    return NULL;
}

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    if (variant == 2) {
        double f = scale_factor(p);
        s->td.v_down_mps *= f;
        s->td.v_horiz_mps *= f;
        s->td.com_ahead_of_mp_m *= f; /* unused where segment angles place the touchdown */
        return;
    }
    if (variant == 0) {
        s->td.v_down_mps += p[0];
    } else {
        s->td.v_horiz_mps += p[0];
    }
}

static void apply_drop(drop_spec *s, int variant, const double *p)
{
    if (variant == 2) {
        double f = scale_factor(p);
        s->v_down_mps *= f;
        s->v_horiz_mps *= f;
        return;
    }
    if (variant == 0) {
        s->v_down_mps += p[0];
    } else {
        s->v_horiz_mps += p[0];
    }
}

static void describe_scale(char *buf, size_t n, const effect_base *b, const double *p)
{
    double f = scale_factor(p);
    double v = b->gm != NULL ? b->gm->td.v_down_mps : b->drop->v_down_mps;
    snprintf(buf, n,
             "the video's scale looks off by x%.3f: every velocity and the CoM placement %.1f %% %s than stated "
             "(vertical %.2f -> %.2f m/s in the first trial)",
             f, 100.0 * (f >= 1.0 ? f - 1.0 : 1.0 - f), f >= 1.0 ? "larger" : "smaller", v, v * f);
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    double stated = b->gm != NULL ? (variant == 0 ? b->gm->td.v_down_mps : b->gm->td.v_horiz_mps)
                                  : (variant == 0 ? b->drop->v_down_mps : b->drop->v_horiz_mps);
    if (variant == 2) {
        describe_scale(buf, n, b, p);
        return;
    }
    snprintf(buf, n, "the %s velocity looks %.3f m/s %s than stated (%.2f -> %.2f m/s in the first trial)",
             variant == 0 ? "vertical" : "horizontal", p[0] >= 0.0 ? p[0] : -p[0], p[0] >= 0.0 ? "higher" : "lower",
             stated, stated + p[0]);
}

const effect_def input_velocity = {
    "td_velocity",
    "touchdown velocity misstated (input)",
    "The velocity the kinematics give for the instant of touchdown (or the drop's impact) is off by more "
    "than its stated uncertainty: a digitising or timing error of the video (vertical, horizontal: one "
    "component off by an amount), or its scale calibration (scale: every velocity and the CoM placement "
    "off by one factor; the parameter is the vertical error that factor makes at 5 m/s).",
    "every trial's peak too high or low together, the force rising too early or late, with the shape kept; "
    "for a scale error the horizontal force and the moment about the MP move with it",
    "section 4.2.22 (touchdown velocities from video, Table 4.18), section 3.4.2 (drop velocities from video)",
    EFFECT_LANDING | EFFECT_DROP | EFFECT_INPUT,
    1,
    { { "delta_mps", "stated velocity error", -1.2, 1.2, 0.2, 0.5, 0.0, 0.0, 0 } },
    3, { "vertical", "horizontal", "scale" },
    not_applicable, apply_gm, apply_drop, NULL, 0, describe, 0.0, NULL, 0, 0, 1u << 2, NULL
};
