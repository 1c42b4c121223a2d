/*
 * alt_filter.c — the independent generator's own signal processing
 * (alt.h): causal Butterworth sections, a centred moving average, a
 * dispersive (gamma) delay and a pure delay. Written here, not taken from
 * the effect library or the HAL, so the generator shares no code with
 * what it tests.
 */
#include "alt.h"

#include <math.h>
#include <stdlib.h>

#include "host/model/series.h"

typedef struct section {
    double b0, b1, b2, a1, a2; /* normalised by a0 */
    double x1, x2, y1, y2;
} section;

/* one low-pass section by the bilinear transform, pre-warped at fc
 * (Bristow-Johnson's form), with quality factor q */
static void section_lowpass(section *s, double fc_hz, double fs_hz, double q)
{
    double w0 = 2.0 * M_PI * fc_hz / fs_hz;
    double alpha = sin(w0) / (2.0 * q);
    double c = cos(w0);
    double a0 = 1.0 + alpha;
    s->b0 = (1.0 - c) / 2.0 / a0;
    s->b1 = (1.0 - c) / a0;
    s->b2 = s->b0;
    s->a1 = -2.0 * c / a0;
    s->a2 = (1.0 - alpha) / a0;
}

static double section_step(section *s, double x)
{
    double y = s->b0 * x + s->b1 * s->x1 + s->b2 * s->x2 - s->a1 * s->y1 - s->a2 * s->y2;
    s->x2 = s->x1;
    s->x1 = x;
    s->y2 = s->y1;
    s->y1 = y;
    return y;
}

void alt_butter_causal(double *y, long n, double dt_s, double fc_hz, int order)
{
    /* Butterworth pole pairs: Q = 1 / (2 cos((2k - 1) pi / (2 N))) */
    section s[2];
    int n_sec = order >= 4 ? 2 : 1;
    int m;
    long k;
    if (n < 1 || !(fc_hz > 0.0) || fc_hz >= 0.45 / dt_s) {
        return;
    }
    for (m = 0; m < n_sec; ++m) {
        double theta = (2.0 * (m + 1) - 1.0) * M_PI / (2.0 * (2 * n_sec));
        section_lowpass(&s[m], fc_hz, 1.0 / dt_s, 1.0 / (2.0 * cos(theta)));
        /* settled on the first value: unit gain at DC */
        s[m].x1 = s[m].x2 = s[m].y1 = s[m].y2 = y[0];
    }
    for (k = 0; k < n; ++k) {
        double v = y[k];
        for (m = 0; m < n_sec; ++m) {
            v = section_step(&s[m], v);
        }
        y[k] = v;
    }
}

void alt_rc_causal(double *y, long n, double dt_s, double fc_hz, int stages)
{
    /* dy/dt = (x - y) / RC, RC = 1 / (2 pi fc); exact for x held over a step */
    double a = exp(-2.0 * M_PI * fc_hz * dt_s);
    int m;
    long k;
    if (n < 1 || !(fc_hz > 0.0)) {
        return;
    }
    for (m = 0; m < stages; ++m) {
        double state = y[0];
        for (k = 0; k < n; ++k) {
            state = a * state + (1.0 - a) * y[k];
            y[k] = state;
        }
    }
}

void alt_moving_average(double *y, long n, double dt_s, double width_s)
{
    long half = (long)(0.5 * width_s / dt_s + 0.5);
    double *c = malloc(sizeof(double) * (size_t)(n + 1));
    long k;
    if (c == NULL || half < 1) {
        free(c);
        return;
    }
    /* running sums: c[k] = y[0] + ... + y[k-1] */
    c[0] = 0.0;
    for (k = 0; k < n; ++k) {
        c[k + 1] = c[k] + y[k];
    }
    for (k = 0; k < n; ++k) {
        long a = k - half < 0 ? 0 : k - half;
        long b = k + half + 1 > n ? n : k + half + 1;
        y[k] = (c[b] - c[a]) / (double)(b - a);
    }
    free(c);
}

void alt_dispersive_delay(double *y, long n, double dt_s, double delay_s, int stages)
{
    /* each stage y_k = a y_(k-1) + (1 - a) x_k has a mean delay of
     * dt a / (1 - a) = tau for a = tau / (tau + dt) */
    double tau = delay_s / (double)stages;
    double a = tau / (tau + dt_s);
    int m;
    long k;
    if (!(delay_s > 0.0) || stages < 1) {
        return;
    }
    for (m = 0; m < stages; ++m) {
        double prev = 0.0; /* the plate unloaded before touchdown */
        for (k = 0; k < n; ++k) {
            prev = a * prev + (1.0 - a) * y[k];
            y[k] = prev;
        }
    }
}

void alt_pure_delay(double *y, long n, double dt_s, double delay_s)
{
    long k;
    if (!(delay_s > 0.0)) {
        return;
    }
    /* from the end backwards: every source lies at a lower index */
    for (k = n - 1; k >= 0; --k) {
        y[k] = series_at(y, (int)n, dt_s, (double)k * dt_s - delay_s);
    }
}
