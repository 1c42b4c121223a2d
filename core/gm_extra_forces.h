/*
 * gm_extra_forces.h — the step's hooks for the optional physics of
 * gm_extra.h (off by default; see there).
 */
#ifndef LM_GM_EXTRA_FORCES_H
#define LM_GM_EXTRA_FORCES_H

#include "gm_model.h"
#include "mat.h"

#define gm_force_joint_damping LM_NS(gm_force_joint_damping)
#define gm_series_contact_force LM_NS(gm_series_contact_force)
#define gm_series_pad_force LM_NS(gm_series_pad_force)

/* Intrinsic joint damping T = −c ω at the four actuated joints (nothing
 * when m->extra.joint_damping_on is 0). */
void gm_force_joint_damping(const gm_model *m, gm_data *d);

/* Vertical force of a contact point whose column's top spring s is in
 * series with the element e, at total compression z_m (m, > 0 pressed
 * in) and its rate zd_mps. With e->on == 0 this is exactly
 * mat_spring_force(st, s, z_m, zd_mps).
 *
 * The element is massless and the split quasi-static: the compression is
 * shared so that the pad, the linear compliance and the spring's ELASTIC
 * part carry one force (bisection on the pad's compression, fixed step
 * count), the compression rate in proportion to the compliances; the mat
 * spring's own law (with its damping) then gives the force. The pad's own
 * damper (eq. 4.3's C ẋ x) is included with the compression rate the
 * elastic split gives the pad: a first split without it gives that rate,
 * a second split includes it. */
real_t gm_series_contact_force(num_status *st, const gm_series_elem *e, const mat_spring *s, real_t z_m,
                               real_t zd_mps);

/* The pad's elastic force P(x) (N) at compression x_mm and, in *slope,
 * dP/dx (N/mm). */
real_t gm_series_pad_force(num_status *st, const gm_series_elem *e, real_t x_mm, real_t *slope);

#endif
