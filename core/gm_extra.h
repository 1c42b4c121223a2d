/*
 * gm_extra.h — optional physics of the gymnast–mat model that the default
 * (thesis) model leaves out: the candidates of the missing-effect workflow
 * (issue 7, host/effect_*.c) that need support inside the step.
 *
 *   intrinsic joint damping   the body's own passive viscosity at ankle,
 *                             knee, hip and shoulder (§7.3.7 names its
 *                             absence as a limitation): T = −c ω
 *   series contact element    a massless element between a foot contact
 *                             point and the mat's top spring: the heel pad
 *                             of eq. 4.3 (§4.2.19, removed in §4.2.20) and/or
 *                             a linear compliance (the bones' and joints'
 *                             axial give, lumped at the contact because the
 *                             skeleton has no axial degree of freedom)
 * (The activation delay, the other core-level option, is gm_ramp.delay_s.)
 *
 * Everything zero = off, and off leaves the step's arithmetic exactly as
 * it was (the functions are not called, or add nothing): results and
 * state hashes of the thesis model do not change. The switches are model
 * constants, so a step's cost does not depend on the data either way.
 *
 * Included by gm_model.h after GM_NJ / GM_NC are defined.
 */
#ifndef LM_GM_EXTRA_H
#define LM_GM_EXTRA_H

#include <stdint.h>
#include "real.h"

/* Bisection steps of the series solve: bracket 0 … max_mm halves each
 * time; 20 steps on a 25 mm bracket resolve 0.024 µm. Fixed, so the cost
 * is constant. */
#define GM_SERIES_BISECT_STEPS 20

/* Series element at one contact point. Its elastic law, x = its
 * compression in MILLIMETRES (so that eq. 4.3's coefficients fit Q32.32):
 *   P(x) = x (c1 + x² (c3 + x² (c5 + x² c7)))   N
 * eq. 4.3 in these units: c1 = 30 N/mm, c3 = 3 N/mm³, c5 = 0.06 N/mm⁵,
 * c7 = 3e-6 N/mm⁷ (K4 = 3e4 N/m, K3 = 3e9 N/m³, K2 = 6e13, K1 = 3e15).
 * In series with it a linear compliance (mm/N). Overflow: x ≤ max_mm
 * ≤ 30 mm keeps every Horner term below 1e6 N for the coefficients above
 * (x² ≤ 900); the compliance term F·c stays below the bracket's mm. */
typedef struct gm_series_elem {
    int32_t on;                   /* 0: the contact is the mat spring alone */
    int32_t has_pad;              /* 1: P(x) above is present */
    real_t c1_n_per_mm;
    real_t c3_n_per_mm3;
    real_t c5_n_per_mm5;
    real_t c7_n_per_mm7;
    real_t damping_n_s_per_mm2;   /* the pad's damper C x ẋ (N, x in mm, ẋ in mm/s);
                                     eq. 4.3: C = 75000 N·s/m² = 0.075 N·s/mm² */
    real_t max_mm;                /* the pad's largest compression (bracket) */
    real_t compliance_mm_per_n;   /* linear element in series (0: none) */
} gm_series_elem;

typedef struct gm_extra {
    int32_t joint_damping_on;
    real_t joint_damping_nms_per_deg[4];  /* ankle, knee, hip, shoulder */
    gm_series_elem series[3];             /* heel, MP, toe tip */
} gm_extra;

#endif
