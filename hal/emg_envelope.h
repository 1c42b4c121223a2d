/*
 * emg_envelope.h — the linear envelope of an EMG channel (thesis §4.2.23):
 * full-wave rectification, then a causal second-order Butterworth low-pass
 * at 6 Hz, normalised by the channel's MVC (maximum voluntary contraction)
 * amplitude.
 *
 * The filter is the bilinear transform of the analogue Butterworth with
 * the cut-off pre-warped (K = tan(pi fc / fs)), run in direct form I. It
 * is causal (a rig loop cannot look ahead), so the envelope lags the
 * signal by the filter's group delay (~37 ms at 6 Hz, 1 kHz): offline
 * analyses that filter forward and backward will differ by that lag.
 *
 * While an electrode is off (lead-off) its input is not fed to the filter:
 * the envelope holds its last value and the sample is flagged, so the
 * artefact does not ring through the next ~100 ms of envelope.
 */
#ifndef HAL_EMG_ENVELOPE_H
#define HAL_EMG_ENVELOPE_H

typedef struct biquad {
    double b0, b1, b2, a1, a2;  /* a0 normalised to 1 */
    double x1, x2, y1, y2;      /* direct form I state */
} biquad;

/* Second-order Butterworth low-pass, cut-off fc_hz at sample rate fs_hz
 * (0 < fc < fs/2). Returns 0 if the frequencies are invalid. */
int biquad_butter_lowpass(biquad *f, double fc_hz, double fs_hz);
double biquad_step(biquad *f, double x);

typedef struct emg_envelope {
    biquad lp;
    double mvc_uv;        /* MVC envelope amplitude of this channel, µV; 0 = not configured */
    double envelope_uv;   /* last envelope value, µV */
} emg_envelope;

/* mvc_uv 0 = not configured (the % MVC output is then NaN). Returns 0 on
 * an invalid configuration (mvc_uv < 0 or NaN, bad frequencies). */
int emg_envelope_init(emg_envelope *e, double mvc_uv, double fc_hz, double fs_hz);
/* One sample: raw EMG (µV) in, envelope in % of MVC out (NaN without an
 * MVC; the envelope in µV is e->envelope_uv). lead_off holds. */
double emg_envelope_step(emg_envelope *e, double emg_uv, int lead_off);

#endif
