/*
 * joint_damping.c — intrinsic joint damping: the passive viscosity
 * of the joints and soft tissue the muscle model does not contain.
 */
#include <stdio.h>

#include "host/diagnose/effect.h"

static void apply_gm(gm_spec *s, int variant, const double *p)
{
    int j;
    (void)variant;
    for (j = 0; j < 3; ++j) { /* ankle, knee, hip: the joints that absorb the landing */
        s->extra.joint_damping_nms_per_rad[j] += p[0];
    }
}

static void describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    (void)variant;
    snprintf(buf, n, "passive damping %.1f N m s/rad at ankle, knee and hip (%.0f N m at 10 rad/s)", p[0], 10.0 * p[0]);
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
    0, { NULL },
    NULL, apply_gm, NULL, NULL, 0, describe, 0.0, NULL, 0, 0
};
