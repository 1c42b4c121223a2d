/*
 * td_frames.h — the touchdown state from the kinematics system's TD_BODY,
 * TD_ANGLES and TD_RATES frames (docs/RIG-BUS.md).
 *
 * Conventions (the same as data/trials/ files, Tables 4.18-4.20 of the
 * thesis): joint angles in degrees, rates in deg/s with + = extending;
 * TD_BODY's CoM vertical velocity is + upward (a landing gymnast sends a
 * negative value), its horizontal velocity + in the trial's direction of
 * travel, the trunk angle from the vertical, + leaning forward, and the
 * trunk angular velocity + rotating forward.
 *
 * Groups that did not come keep the trial's values; the MP joint and the
 * elbow always come from the trial. The trunk angle replaces the trial's
 * CoM-over-MP estimate. The trunk angular velocity is met exactly by
 * choosing the whole-body angular momentum passed to gm_touchdown_d: the
 * trunk rate it produces is affine in that momentum, so two evaluations
 * give the line and a third lands on the wanted rate.
 */
#ifndef LM_RIG_TD_FRAMES_H
#define LM_RIG_TD_FRAMES_H

#include <stdint.h>

#include "hal/rig_bus.h"
#include "host/model/gm_spec.h"

enum { RIG_TD_BODY = 0, RIG_TD_ANGLES = 1, RIG_TD_RATES = 2, RIG_TD_GROUPS = 3 };

typedef struct rig_td_frames {
    int have[RIG_TD_GROUPS];
    int64_t index[RIG_TD_GROUPS];     /* sample index current when each arrived */
    double value[RIG_TD_GROUPS][4];   /* physical values, in the frame's signal order */
} rig_td_frames;

/* Store a decoded TD_* message (ids 0x130-0x132) seen at sample index. */
void rig_td_store(rig_td_frames *td, const rig_msg *m, int64_t index);

/* trial (touchdown computed) + the groups present -> out (touchdown
 * recomputed). Returns 0, or -1 with *why when a value is outside the
 * range the trial files allow (the caller then keeps the trial's state). */
int rig_td_spec(const gm_spec *trial, const rig_td_frames *td, gm_spec *out, const char **why);

#endif
