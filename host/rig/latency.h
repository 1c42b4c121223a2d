/*
 * latency.h — a preallocated histogram of latencies in whole microseconds,
 * for percentiles without storing samples or allocating in the loop: 1 µs
 * bins below LAT_FINE_US (100 ms), 1 ms bins up to LAT_MAX_US (10 s), one
 * bin above, and the exact maximum. A quantile is the lower edge of its bin
 * (exact below 100 ms), or the maximum if it falls in the last bin.
 */
#ifndef LM_RIG_LATENCY_H
#define LM_RIG_LATENCY_H

#include <stdint.h>

#define LAT_FINE_US 100000
#define LAT_MAX_US 10000000
#define LAT_COARSE_BINS ((LAT_MAX_US - LAT_FINE_US) / 1000)

typedef struct rig_latency {
    uint32_t bin[LAT_FINE_US];                /* 1 µs each */
    uint32_t coarse[LAT_COARSE_BINS + 1];     /* 1 ms each from LAT_FINE_US; the last: >= LAT_MAX_US */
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
