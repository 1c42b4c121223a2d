/*
 * series.h — reading a uniformly sampled time series between its samples.
 */
#ifndef LM_MODEL_SERIES_H
#define LM_MODEL_SERIES_H

/* y[0..n-1] sampled at t = 0, dt_s, 2 dt_s, …: the value at t_s by linear
 * interpolation; 0 before the first sample (the series starts from rest),
 * the last value after the last one. n >= 1. */
double series_at(const double *y, int n, double dt_s, double t_s);

#endif
