/*
 * lowpass.h — the zero-phase low-pass filter the thesis applied to its
 * drop-test data (§3.5.1: "low pass Butterworth 2nd order filter
 * (filtering both forwards and backwards) at a frequency of 20 Hz with a
 * padding in the filter to reduce end-point problems"), so that model
 * signals can be compared with its filtered peaks.
 */
#ifndef LM_CH3_LOWPASS_H
#define LM_CH3_LOWPASS_H

/* Filter x[0..n-1], sampled at fs_hz, in place: a second-order
 * Butterworth low-pass with cut-off fc_hz (bilinear transform with
 * pre-warping), run forwards and then backwards. `pad` copies of the first
 * and of the last value are put before and after the data while
 * filtering. Returns 0, or -1 for bad arguments (n < 1, fc_hz not in
 * (0, fs_hz / 2), pad < 0) or when out of memory (x unchanged). */
int lowpass2_filtfilt(double *x, int n, double fs_hz, double fc_hz, int pad);

#endif
