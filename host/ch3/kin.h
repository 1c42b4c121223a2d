/*
 * kin.h — a vertical drop run seen as the thesis's instruments saw
 * the drop tests (§3.5.1, §3.5.6): the impactor's peak acceleration and
 * the plate's peak force, raw and after the thesis's 20 Hz filter, and the
 * mat's effective mass from eq. 3.6, R1 = (M_i + m)(g + a).
 */
#ifndef LM_CH3_KIN_H
#define LM_CH3_KIN_H

#include <stdint.h>

#include "host/model/drop_run.h"

#define CH3_KIN_FIXED 0
#define CH3_KIN_DOUBLE 1

typedef struct ch3_kin {
    double peak_acc_mps2;       /* largest upward impactor acceleration, unfiltered: top force / mass − g */
    double peak_acc_filt_mps2;  /* the same from the 1 kHz, 20 Hz filtered travel (NaN if the run is too short) */
    double peak_plate_n;        /* largest plate force, unfiltered */
    double peak_plate_filt_n;   /* the same, 1 kHz, 20 Hz filtered */
    double eff_mass_kg;         /* eq. 3.6 with the filtered peaks: R1 / (g + a) − M_i */
    double eff_mass_unfilt_kg;  /* eq. 3.6 with the unfiltered peaks */
    uint32_t num_flags;         /* the run's sticky numeric flags */
} ch3_kin;

/* Run s (velocities set by the caller) in the fixed (CH3_KIN_FIXED) or the
 * double build; m_i_kg is eq. 3.6's impactor mass. Returns 1, or 0 when
 * out of memory. */
int ch3_kin_run(const drop_spec *s, int build, double m_i_kg, ch3_kin *out);

#endif
