/*
 * body_weight.c — see body_weight.h.
 */
#include "body_weight.h"

#include <math.h>
#include <string.h>

#define WINDOW_S 0.5
#define STEP_S 0.05
#define MIN_WEIGHT_N 200.0
#define MAX_REL_SPREAD 0.01

void io_body_weight_find(const io_recording *r, io_body_weight *bw)
{
    long win = (long)floor(WINDOW_S * r->rate_hz + 0.5);
    long step = (long)floor(STEP_S * r->rate_hz + 0.5);
    double best = HUGE_VAL;
    long s;
    memset(bw, 0, sizeof *bw);
    if (win < 2 || step < 1 || r->n < win) {
        return;
    }
    for (s = 0; s + win <= r->n; s += step) {
        const double *fz = r->ch[IO_FZ] + s;
        double m = 0.0;
        double v = 0.0;
        long k;
        for (k = 0; k < win; ++k) {
            m += fz[k];
        }
        m /= (double)win;
        for (k = 0; k < win; ++k) {
            v += (fz[k] - m) * (fz[k] - m);
        }
        v = sqrt(v / (double)(win - 1));
        if (m > MIN_WEIGHT_N && v < MAX_REL_SPREAD * m && v / m < best) {
            best = v / m;
            bw->found = 1;
            bw->weight_n = m;
            bw->spread_n = v;
            bw->from_s = (double)s / r->rate_hz;
            bw->to_s = (double)(s + win) / r->rate_hz;
        }
    }
}
