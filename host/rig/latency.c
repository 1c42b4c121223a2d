/*
 * latency.c — see latency.h.
 */
#include "latency.h"

#include <string.h>

void rig_lat_reset(rig_latency *h)
{
    memset(h, 0, sizeof *h);
    h->min_us = INT64_MAX;
}

void rig_lat_add(rig_latency *h, int64_t us)
{
    if (us < 0) {
        h->negative++;
        us = 0;
    }
    if (us < LAT_FINE_US) {
        h->bin[us]++;
    } else if (us < LAT_MAX_US) {
        h->coarse[(us - LAT_FINE_US) / 1000]++;
    } else {
        h->coarse[LAT_COARSE_BINS]++;
    }
    h->count++;
    h->sum_us += (double)us;
    if (us > h->max_us) {
        h->max_us = us;
    }
    if (us < h->min_us) {
        h->min_us = us;
    }
}

int64_t rig_lat_quantile(const rig_latency *h, double q)
{
    uint64_t need;
    uint64_t acc = 0;
    int64_t v;
    if (h->count == 0) {
        return -1;
    }
    need = (uint64_t)(q * (double)h->count + 0.999999);
    if (need < 1) {
        need = 1;
    }
    for (v = 0; v < LAT_FINE_US; ++v) {
        acc += h->bin[v];
        if (acc >= need) {
            return v;
        }
    }
    for (v = 0; v < LAT_COARSE_BINS; ++v) {
        acc += h->coarse[v];
        if (acc >= need) {
            return LAT_FINE_US + v * 1000;
        }
    }
    return h->max_us;
}
