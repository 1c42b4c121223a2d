/*
 * body_weight.h — the body weight a force-plate recording shows: the
 * vertical force of its quietest stretch of standing.
 *
 * Windows of 0.5 s, every 0.05 s; a window counts as standing when its
 * mean vertical force is above 200 N and its standard deviation below 1 %
 * of that mean (quiet standing sways a few N; a landing or a jump changes
 * by hundreds). The body weight is the mean of the window with the
 * smallest relative spread. Used to state peaks in body weights; with no
 * such window there is none, and the sidecar says so.
 */
#ifndef LM_IO_BODY_WEIGHT_H
#define LM_IO_BODY_WEIGHT_H

#include "recording.h"

typedef struct io_body_weight {
    int found;
    double weight_n;
    double from_s, to_s;   /* the window, from the file's first sample */
    double spread_n;       /* its standard deviation */
} io_body_weight;

void io_body_weight_find(const io_recording *r, io_body_weight *bw);

#endif
