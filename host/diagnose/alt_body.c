/*
 * alt_body.c — the gymnast's effects in other forms than the library's
 * (alt.h): wobbling masses freed segment by segment or more damped, tendon
 * compliance in some muscles only, strength changed through the
 * angle-torque curve or with the biarticular partner, a linear or cubic
 * heel pad, damping at some joints or inside the muscle-tendon units, a
 * forefoot or stiffening leg compliance, slower activation dynamics
 * instead of a pure electromechanical delay.
 *
 * Muscle indices of gm_spec.mus: ankle ext 0, flex 1, knee ext 2, flex 3,
 * hip ext 4, flex 5, shoulder ext 6, flex 7. Joints of gm_spec.extra:
 * ankle 0, knee 1, hip 2, shoulder 3. Contacts: heel 0, MP 1, toe 2.
 */
#include "alt.h"

#include <math.h>

/* --------------------------------------------------------- wobble --- */

static void per_segment_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    /* the thigh's tissue held tighter, the trunk's looser than the shank's */
    s->wobble_on = 1;
    s->wob_shank.stiffness_n_per_m3 *= p[0];
    s->wob_thigh.stiffness_n_per_m3 *= 3.0 * p[0];
    s->wob_trunk.stiffness_n_per_m3 *= 0.3 * p[0];
}

static void damped_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    s->wobble_on = 1;
    s->wob_shank.stiffness_n_per_m3 *= p[0];
    s->wob_thigh.stiffness_n_per_m3 *= p[0];
    s->wob_trunk.stiffness_n_per_m3 *= p[0];
    s->wob_shank.damping_ns_per_m *= p[1];
    s->wob_thigh.damping_ns_per_m *= p[1];
    s->wob_trunk.damping_ns_per_m *= p[1];
}

const alt_form alt_wobble_per_segment = {
    "wobble", "per_segment",
    "the soft tissue freed with a different coupling stiffness per segment (shank x s, thigh x 3s, trunk x 0.3s)",
    EFFECT_LANDING, 0, 1, { { "shank_stiffness_scale", 0.12, 0.5, 1, 0 } },
    per_segment_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_wobble_damped = {
    "wobble", "damped",
    "the soft tissue freed with its damping changed too (Table 4.17's damping x 1.5-3), not only its stiffness",
    EFFECT_LANDING, 0, 2, { { "stiffness_scale", 0.08, 0.22, 1, 0 }, { "damping_scale", 1.5, 3.0, 1, 0 } },
    damped_gm, NULL, NULL, NULL, NULL
};

/* --------------------------------------------------------- tendon --- */

static void scale_sec(gm_spec_muscle *m, double f)
{
    m->sec_rot_nm_per_deg *= f;
    m->sec_lin_n_per_m *= f;
}

static void extensors_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    int i;
    (void)neural;
    for (i = 0; i < GM_SPEC_NM; i += 2) {
        scale_sec(&s->mus[i], p[0]);
    }
}

static void per_joint_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    /* the Achilles tendon the most compliant, the knee's less, the hip's as modelled */
    scale_sec(&s->mus[0], p[0]);
    scale_sec(&s->mus[1], p[0]);
    scale_sec(&s->mus[2], sqrt(p[0]));
    scale_sec(&s->mus[3], sqrt(p[0]));
}

const alt_form alt_tendon_extensors = {
    "tendon", "extensors_only",
    "only the extensors' series elastic components more compliant (the library softens every muscle's)",
    EFFECT_LANDING, 0, 1, { { "extensor_stiffness_scale", 0.12, 0.4, 1, 0 } },
    extensors_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_tendon_per_joint = {
    "tendon", "per_joint",
    "the ankle's tendons x s, the knee's x sqrt(s), the hip's and shoulder's as modelled (the library: one factor for all)",
    EFFECT_LANDING, 0, 1, { { "ankle_stiffness_scale", 0.1, 0.35, 1, 0 } },
    per_joint_gm, NULL, NULL, NULL, NULL
};

/* -------------------------------------------------------- strength --- */

static void narrow_curve(gm_spec_muscle *m, double f)
{
    m->fn.r_joint_per_deg2 *= f;
    m->fn.r_muscle_per_deg2 *= f;
    m->fn.r_long_joint_per_deg2 *= f;
    m->fn.r_long_muscle_per_deg2 *= f;
}

static void ankle_curve_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    narrow_curve(&s->mus[0], p[0]);
}

static void knee_curve_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    narrow_curve(&s->mus[2], p[0]);
}

/* a weaker biarticular muscle weakens both joints it crosses: the
 * gastrocnemius (ankle extensor, knee flexor), the rectus femoris (knee
 * extensor, hip flexor); the partner loses half as much */
static void ankle_biarticular_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    s->mus[0].fn.t0_nm *= p[0];
    s->mus[3].fn.t0_nm *= 0.5 * (1.0 + p[0]);
}

static void knee_biarticular_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    s->mus[2].fn.t0_nm *= p[0];
    s->mus[5].fn.t0_nm *= 0.5 * (1.0 + p[0]);
}

const alt_form alt_ankle_angle_curve = {
    "strength:ankle", "angle_curve",
    "the ankle extensors weaker away from their optimum angle: the angle-torque curvature x f (the library scales T0)",
    EFFECT_LANDING, 0, 1, { { "curvature_factor", 12.0, 30.0, 1, 0 } },
    ankle_curve_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_ankle_biarticular = {
    "strength:ankle", "biarticular",
    "a weaker gastrocnemius: ankle extensor T0 x f and the knee flexor it also is by half as much",
    EFFECT_LANDING, 0, 1, { { "t0_factor", 0.4, 0.65, 0, 0 } },
    ankle_biarticular_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_knee_angle_curve = {
    "strength:knee", "angle_curve",
    "the knee extensors weaker away from their optimum angle: the angle-torque curvature x f (the library scales T0)",
    EFFECT_LANDING, 0, 1, { { "curvature_factor", 20.0, 50.0, 1, 0 } },
    knee_curve_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_knee_biarticular = {
    "strength:knee", "biarticular",
    "a weaker rectus femoris: knee extensor T0 x f and the hip flexor it also is by half as much",
    EFFECT_LANDING, 0, 1, { { "t0_factor", 0.4, 0.65, 0, 0 } },
    knee_biarticular_gm, NULL, NULL, NULL, NULL
};

/* -------------------------------------------------------- heel pad --- */

static void heel_linear_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    /* N/m -> mm per N: x_mm = 1000 F / k */
    s->extra.series[0].on = 1;
    s->extra.series[0].compliance_mm_per_n += 1000.0 / (p[0] * 1000.0);
}

static void heel_cubic_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    gm_spec_series *e = &s->extra.series[0];
    (void)neural;
    /* P(x) = c1 x + c3 x^3 (x in mm), p = P(10 mm), 5 % of it linear; no damper */
    e->on = 1;
    e->has_pad = 1;
    e->c1_n_per_mm = 0.05 * p[0] / 10.0;
    e->c3_n_per_mm3 = 0.95 * p[0] / 1000.0;
    e->c5_n_per_mm5 = 0.0;
    e->c7_n_per_mm7 = 0.0;
    e->damping_n_s_per_mm2 = 0.0;
    e->max_mm = 25.0;
}

const alt_form alt_heel_linear = {
    "heel_pad", "linear",
    "a linear heel pad without damper (the library: eq. 4.3's polynomial with its damper)",
    EFFECT_LANDING, 0, 1, { { "pad_stiffness_kn_per_m", 30.0, 120.0, 1, 0 } },
    heel_linear_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_heel_cubic = {
    "heel_pad", "cubic",
    "a cubic heel pad (stiffening much faster than eq. 4.3 at small compression), no damper",
    EFFECT_LANDING, 0, 1, { { "force_at_1cm_n", 60.0, 300.0, 1, 0 } },
    heel_cubic_gm, NULL, NULL, NULL, NULL
};

/* --------------------------------------------------- joint damping --- */

static void knee_hip_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    s->extra.joint_damping_nms_per_rad[1] += p[0];
    s->extra.joint_damping_nms_per_rad[2] += p[0];
}

static void muscle_viscosity_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    (void)neural;
    /* viscosity in the muscle-tendon units: the SEC damper's time constant */
    s->sec_damping_time_s = p[0] * 1e-3;
}

const alt_form alt_damping_knee_hip = {
    "joint_damping", "knee_hip_only",
    "passive damping at the knee and hip only, none at the ankle (the library: the same at all three)",
    EFFECT_LANDING, 0, 1, { { "damping_nms_per_rad", 4.0, 12.0, 0, 0 } },
    knee_hip_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_damping_muscle = {
    "joint_damping", "muscle_viscosity",
    "the damping inside the muscle-tendon units (the series elastic component's damper, time constant 1 ms in the model) instead of at the joints",
    EFFECT_LANDING, 0, 1, { { "sec_damping_time_ms", 15.0, 50.0, 1, 0 } },
    muscle_viscosity_gm, NULL, NULL, NULL, NULL
};

/* ------------------------------------------------------------ bone --- */

static void forefoot_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    int c;
    (void)neural;
    /* the leg's compliance reaches the mat through the forefoot: half of
     * the leg spring at the MP and at the toe, the heel rigid */
    for (c = 1; c < 3; ++c) {
        s->extra.series[c].on = 1;
        s->extra.series[c].compliance_mm_per_n += 1000.0 / (0.5 * p[0] * 1000.0);
    }
}

static void stiffening_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    int c;
    (void)neural;
    /* bone and cartilage stiffen with load: a third of the leg's stiffness
     * per contact at zero load, twice that at 5 mm (c1 + 3 c3 25 = 2 c1) */
    for (c = 0; c < 3; ++c) {
        gm_spec_series *e = &s->extra.series[c];
        double c1 = p[0] / 3.0; /* kN/m = N/mm */
        e->on = 1;
        e->has_pad = 1;
        e->c1_n_per_mm = c1;
        e->c3_n_per_mm3 = c1 / 75.0;
        e->c5_n_per_mm5 = 0.0;
        e->c7_n_per_mm7 = 0.0;
        e->damping_n_s_per_mm2 = 0.0;
        e->max_mm = 30.0;
    }
}

const alt_form alt_bone_forefoot = {
    "bone", "forefoot",
    "the leg's compliance at the MP and toe contacts only (the library spreads it over the three by their load shares)",
    EFFECT_LANDING, 0, 1, { { "leg_stiffness_kn_per_m", 50.0, 200.0, 1, 0 } },
    forefoot_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_bone_stiffening = {
    "bone", "stiffening",
    "a leg compliance that stiffens with load (linear plus cubic, doubling its stiffness at 5 mm) instead of a linear one",
    EFFECT_LANDING, 0, 1, { { "leg_stiffness_kn_per_m", 40.0, 200.0, 1, 0 } },
    stiffening_gm, NULL, NULL, NULL, NULL
};

/* ------------------------------------------------------------- emd --- */

static void slow_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    int i;
    (void)neural; /* the EMG follows the neural ramps, as they were */
    /* the ramps' midpoints come tau later, but the rise starts at once:
     * activation dynamics, not a transport delay */
    for (i = 0; i < GM_SPEC_NM; ++i) {
        s->mus[i].act_duration_s += 2.0 * p[0] * 1e-3;
    }
}

static void latency_gm(gm_spec *s, gm_spec *neural, const double *p)
{
    int i;
    (void)neural;
    /* a third of it latency, two thirds slower dynamics */
    s->extra.activation_delay_s += p[0] * 1e-3 / 3.0;
    for (i = 0; i < GM_SPEC_NM; ++i) {
        s->mus[i].act_duration_s += 4.0 / 3.0 * p[0] * 1e-3;
    }
}

const alt_form alt_emd_slow = {
    "emd", "slow_activation",
    "slower activation dynamics: every ramp stretched by 2 tau (its midpoint tau later, its start at once) instead of a pure delay",
    EFFECT_LANDING, 0, 1, { { "midpoint_delay_ms", 15.0, 40.0, 0, 0 } },
    slow_gm, NULL, NULL, NULL, NULL
};

const alt_form alt_emd_latency = {
    "emd", "latency_and_dynamics",
    "a third of the delay a latency, the rest slower activation dynamics (the ramps' midpoints tau later)",
    EFFECT_LANDING, 0, 1, { { "midpoint_delay_ms", 15.0, 40.0, 0, 0 } },
    latency_gm, NULL, NULL, NULL, NULL
};
