/*
 * emg_envelope.c — see emg_envelope.h.
 */
#include "emg_envelope.h"

#include <math.h>
#include <string.h>

int biquad_butter_lowpass(biquad *f, double fc_hz, double fs_hz)
{
    const double pi = 3.14159265358979323846;
    double k;
    double norm;
    memset(f, 0, sizeof *f);
    if (!(fs_hz > 0.0) || !(fc_hz > 0.0) || !(fc_hz < 0.5 * fs_hz)) {
        return 0;
    }
    k = tan(pi * fc_hz / fs_hz);
    norm = 1.0 / (1.0 + sqrt(2.0) * k + k * k);
    f->b0 = k * k * norm;
    f->b1 = 2.0 * f->b0;
    f->b2 = f->b0;
    f->a1 = 2.0 * (k * k - 1.0) * norm;
    f->a2 = (1.0 - sqrt(2.0) * k + k * k) * norm;
    return 1;
}

double biquad_step(biquad *f, double x)
{
    double y = f->b0 * x + f->b1 * f->x1 + f->b2 * f->x2 - f->a1 * f->y1 - f->a2 * f->y2;
    f->x2 = f->x1;
    f->x1 = x;
    f->y2 = f->y1;
    f->y1 = y;
    return y;
}

int emg_envelope_init(emg_envelope *e, double mvc_uv, double fc_hz, double fs_hz)
{
    memset(e, 0, sizeof *e);
    if (!(mvc_uv >= 0.0) || !biquad_butter_lowpass(&e->lp, fc_hz, fs_hz)) {
        return 0;
    }
    e->mvc_uv = mvc_uv;
    return 1;
}

double emg_envelope_step(emg_envelope *e, double emg_uv, int lead_off)
{
    if (!lead_off) {
        e->envelope_uv = biquad_step(&e->lp, fabs(emg_uv));
    }
    return (e->mvc_uv > 0.0) ? 100.0 * e->envelope_uv / e->mvc_uv : NAN;
}
