/*
 * lowpass.c — second-order Butterworth low-pass, forwards and backwards.
 * See lowpass.h.
 */
#include "lowpass.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define LP_PI 3.14159265358979323846

typedef struct biquad {
    double b0, b1, b2, a1, a2;
} biquad;

static biquad butterworth2(double fs_hz, double fc_hz)
{
    double k = tan(LP_PI * fc_hz / fs_hz); /* pre-warped analogue cut-off */
    double norm = 1.0 / (1.0 + sqrt(2.0) * k + k * k);
    biquad q;
    q.b0 = k * k * norm;
    q.b1 = 2.0 * q.b0;
    q.b2 = q.b0;
    q.a1 = 2.0 * (k * k - 1.0) * norm;
    q.a2 = (1.0 - sqrt(2.0) * k + k * k) * norm;
    return q;
}

/* one pass, direct form II transposed, state started at rest for a
 * constant input equal to y[0] (unit DC gain: the output starts at y[0]) */
static void run(const biquad *q, double *y, int n, int step)
{
    int i;
    int idx = (step > 0) ? 0 : n - 1;
    double x0 = y[idx];
    double s1 = x0 * (1.0 - q->b0);
    double s2 = x0 * (q->b2 - q->a2);
    for (i = 0; i < n; ++i, idx += step) {
        double x = y[idx];
        double out = q->b0 * x + s1;
        s1 = q->b1 * x - q->a1 * out + s2;
        s2 = q->b2 * x - q->a2 * out;
        y[idx] = out;
    }
}

int lowpass2_filtfilt(double *x, int n, double fs_hz, double fc_hz, int pad)
{
    biquad q;
    double *buf;
    int total;
    int i;
    if (x == NULL || n < 1 || pad < 0 || !(fs_hz > 0.0) || !(fc_hz > 0.0) || !(fc_hz < 0.5 * fs_hz)) {
        return -1;
    }
    total = n + 2 * pad;
    buf = malloc((size_t)total * sizeof *buf);
    if (buf == NULL) {
        return -1;
    }
    for (i = 0; i < pad; ++i) {
        buf[i] = x[0];
        buf[pad + n + i] = x[n - 1];
    }
    memcpy(buf + pad, x, (size_t)n * sizeof *x);
    q = butterworth2(fs_hz, fc_hz);
    run(&q, buf, total, 1);
    run(&q, buf, total, -1);
    memcpy(x, buf + pad, (size_t)n * sizeof *x);
    free(buf);
    return 0;
}
