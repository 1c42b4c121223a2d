/*
 * onset.h — when the contact was, from the plate's first samples: the
 * rig's trigger is the first sample whose zeroed Fz reaches 25 N
 * (hal/forceplate.h), a few ms after the foot met the mat (3.2 ms in the
 * stored handspring trial, whose sidecar gives touchdown_t_us). The model
 * describes the landing from the contact, so the rig starts it there and
 * catches up on the trigger sample (host/rig/engine.c, issue 15's live path).
 *
 * The lag from the contact to the trigger sample is fitted, by least
 * squares, to the zeroed Fz of the samples before the trigger (the plate's
 * pre-trigger samples) and the trigger sample itself, against the model's
 * own plate force from its contact on (an onset table, made when the model
 * is built: at profile load, or when the TD_* frames came). The scan is
 * over 0..max_s in steps of 0.02 ms; the engine then rounds the lag to the
 * model's step (0.5 ms), since the model steps on a fixed grid from the
 * contact, so the model is at most half a step (±0.25 ms) from the fitted
 * contact.
 */
#ifndef LM_RIG_ONSET_H
#define LM_RIG_ONSET_H

#include "core/gm_model.h"

#define RIG_ONSET_MAX 256      /* steps of the table: 128 ms at 0.5 ms, 51 ms at 0.2 ms */

typedef struct rig_onset {
    int n;                     /* steps recorded (0: none) */
    double dt_s;
    double fz_n[RIG_ONSET_MAX];/* the plate's reading (plate_reading.h) at step k, time k dt from contact */
} rig_onset;

/* Run model m from its touchdown state for n_steps (<= RIG_ONSET_MAX) on
 * scratch (overwritten), with the trial's ramps, recording the plate force. */
void rig_onset_compute(const gm_model *m, gm_data *scratch, int n_steps, rig_onset *out);

/* The lag (s, 0..max_s) from the contact to the trigger sample that fits
 * the measured zeroed Fz fz_n[k] of samples before_s[k] s before the
 * trigger (0: the trigger sample) best. -1 if o has no table or no sample
 * lies within max_s of the trigger. */
double rig_onset_fit_s(const rig_onset *o, const double *fz_n, const double *before_s, int n, double max_s);

#endif
