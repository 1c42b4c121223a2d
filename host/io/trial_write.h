/*
 * trial_write.h — an imported recording (recording.h) in the rig's own
 * trial form, so that `landing replay`, `rig --offline` and `diagnose`
 * read it as they read a trial recorded on the rig:
 *
 *   LOG      a candump -l log on the rig bus (docs/RIG-BUS.md): FP_FORCE
 *            and FP_MOMENT per 1 kHz sample (plate only: no EMG frames),
 *            seq = sample mod 256, interface name "import"; the file's
 *            rate is resampled to the bus's 1 kHz by linear interpolation
 *            (host/model/series.h) when it differs; values are quantised
 *            to the bus's 0.5 N / 0.1 N·m and a value beyond the int16
 *            range is clamped with status bit 0 (saturated) set and
 *            counted; status bit 1 (trigger) where Fz >= 25 N in the
 *            file's own zero.
 *   LOG.ini  the sidecar: what the file said (source, format, rate,
 *            plates, units, axes, the moments' reference point, absent
 *            channels), what the import did (resampling, sign, sums), and
 *            — as comments — what the user must still supply before
 *            `diagnose` can model the trial (kind, kinematic touchdown
 *            time, touchdown state or drop parameters).
 *   LOG.points.csv  the markers, if the file had any (C3D point data).
 *
 * Timestamps: the file's time from 1700000000.000000 s (the files carry no
 * wall clock; the same origin as `landing synth`).
 */
#ifndef LM_IO_TRIAL_WRITE_H
#define LM_IO_TRIAL_WRITE_H

#include <stddef.h>
#include <stdint.h>

#include "body_weight.h"
#include "recording.h"

#define IO_BUS_RATE_HZ 1000.0
#define IO_T0_US 1700000000000000ll

typedef struct io_trial_result {
    long samples;            /* 1 kHz samples written */
    long frames;
    long saturated;          /* samples with a channel clamped to the bus range */
    int64_t trigger_t_us;    /* first sample with Fz >= 25 N (file's zero); -1 none */
    double peak_fz_n;        /* largest Fz written (after quantisation) */
    int64_t peak_t_us;
    io_body_weight bw;       /* the body weight the recording shows (body_weight.h) */
} io_trial_result;

/* Write LOG, LOG.ini (and LOG.points.csv). command: the command line, for
 * the sidecar (may be NULL). Returns 0, or -1 with the reason in err. */
int io_trial_write(const io_recording *r, const char *log_path, const char *command, io_trial_result *res,
                   char *err, size_t err_size);

#endif
