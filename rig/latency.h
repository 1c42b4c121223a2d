/*
 * latency.h — a preallocated histogram of latencies in whole microseconds
 * (1 µs bins up to LAT_MAX_US, one overflow bin, the exact maximum), for
 * percentiles without storing samples or allocating in the loop.
 */
#ifndef RIG_LATENCY_H
#define RIG_LATENCY_H

#include <stdint.h>

#define LAT_MAX_US 100000

typedef struct rig_latency {
    uint32_t bin[LAT_MAX_US + 1];   /* [LAT_MAX_US] = everything at or above it */
    uint64_t count;
    int64_t max_us;
    int64_t min_us;
    double sum_us;
    uint64_t negative;              /* clock steps: a send before the arrival stamp (counted, binned as 0) */
} rig_latency;

void rig_lat_reset(rig_latency *h);
void rig_lat_add(rig_latency *h, int64_t us);
/* the smallest value v with at least q of the samples <= v (q in 0..1); -1 if empty */
int64_t rig_lat_quantile(const rig_latency *h, double q);

#endif
