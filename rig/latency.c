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
    h->bin[us < LAT_MAX_US ? us : LAT_MAX_US]++;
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
    for (v = 0; v <= LAT_MAX_US; ++v) {
        acc += h->bin[v];
        if (acc >= need) {
            return v < LAT_MAX_US ? v : h->max_us;
        }
    }
    return h->max_us;
}
