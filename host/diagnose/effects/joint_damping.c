/*
 * joint_damping.c — intrinsic joint damping: the passive viscosity
 * of the joints and soft tissue the muscle model does not contain.
 *
 * Where (variants are places, as for strength: several can be named):
 * the same damping at the three joints that absorb the landing, or at
 * one of them. Why the single joints: the tissue that damps is not the
 * same at every joint (the knee's capsule and menisci, the hip's mass of
 * muscle, the ankle's heel pad and tendons), and damping at one joint is
 * what that joint's extensor strength otherwise has to imitate (a higher
 * extensor torque while the joint flexes fast); with the joint's own
 * damping among the rivals the two are fitted side by side.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

enum { FORM_ALL = 0, FORM_ANKLE = 1, FORM_KNEE = 2, FORM_HIP = 3 };

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    int j;
    for (j = 0; j < 3; ++j) { /* ankle, knee, hip: the joints that absorb the landing */
        if (variant == FORM_ALL || variant == j + 1) {
            s->extra.joint_damping_nms_per_rad[j] += p[0];
        }
    }
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    static const char *const where[4] = { "ankle, knee and hip", "the ankle alone", "the knee alone", "the hip alone" };
    (void)b;
    snprintf(buf, n, "passive damping %.1f N m s/rad at %s (%.0f N m at 10 rad/s)", p[0],
             where[variant >= 0 && variant < 4 ? variant : 0], 10.0 * p[0]);
}

const effect_def effect_joint_damping = {
    "joint_damping",
    "intrinsic joint damping",
    "Joints and the tissue around them resist motion viscously, independent of muscle activation; "
    "the model's only passive joint torques are its range-of-motion stops.",
    "joint flexion resisted in proportion to its speed: a higher force while the legs flex fastest",
    "section 7.3.7 (no intrinsic damping in the body: a named limitation)",
    EFFECT_LANDING,
    1,
    { { "damping_nms_per_rad", "damping per joint", 0.0, 60.0, 6.0, 25.0, 0.0, 5.0, 0 } },
    4, { "all", "ankle", "knee", "hip" },
    NULL, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0, 0u, NULL
};
