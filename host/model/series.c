/*
 * series.c — linear interpolation in a uniform series (series.h).
 */
#include "series.h"

#include <math.h>

double series_at(const double *y, int n, double dt_s, double t_s)
{
    double x = t_s / dt_s;
    int i;
    double f;
    if (x < 0.0) {
        return 0.0;
    }
    i = (int)floor(x);
    f = x - (double)i;
    if (i >= n - 1) {
        return y[n - 1];
    }
    if (f == 0.0) {
        return y[i]; /* at a sample: that sample, bit for bit (y + 0 would turn -0 into +0) */
    }
    return y[i] + f * (y[i + 1] - y[i]);
}
