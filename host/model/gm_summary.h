/*
 * gm_summary.h — what a landing is summarised by, and the accumulator that
 * computes it from a run's samples.
 */
#ifndef LM_MODEL_GM_SUMMARY_H
#define LM_MODEL_GM_SUMMARY_H

#include "gm_spec.h"

enum gm_quantity {
    GQ_PEAK_VGRF, GQ_TIME_PEAK_VGRF, GQ_PEAK_HGRF, GQ_TIME_PEAK_HGRF, GQ_MAX_DEF_V, GQ_MAX_DEF_H,
    GQ_END_VY, GQ_END_VX, GQ_MIN_ANKLE, GQ_MIN_KNEE, GQ_MIN_HIP,
    GQ_PEAK_ANKLE_JRF, GQ_PEAK_KNEE_JRF, GQ_PEAK_HIP_JRF, GQ_PEAK_SHANK_T, GQ_PEAK_THIGH_T,
    GQ_PEAK_FOOT_MAT, GQ_END_VGRF, GQ_PEAK_ANKLE_EXT_F, GQ_PEAK_KNEE_EXT_F, GQ_PEAK_HIP_EXT_F,
    GQ_MEAN_WOBBLE_SHANK, GQ_MEAN_WOBBLE_THIGH, GQ_MAX_WOBBLE_TRUNK,
    GQ_COUNT
};

extern const char *const gm_quantity_names[GQ_COUNT];
extern const char *const gm_quantity_labels[GQ_COUNT];

typedef struct gm_ref {
    int has[GQ_COUNT];
    double v[GQ_COUNT];
} gm_ref;

typedef struct gm_summary {
    double v[GQ_COUNT];
    long samples;
    uint32_t flags;       /* OR of the samples' GM_F_* */
    uint32_t num_flags;
    double wob_sum[3];
    int first_contact_seen;
    /* the lowest the knee, hip, shoulder or elbow came (gm_sample's
     * lowest_body_y_m; +inf if no sample had it), which and when */
    double lowest_body_y_m;
    int lowest_body_point;
    double lowest_body_t_s;
} gm_summary;

/* 1 if the body away from the foot went below the mat's undeformed
 * surface: the numbers are then of a landing the model does not hold */
int gm_summary_body_below_surface(const gm_summary *s);

void gm_summary_init(gm_summary *s);
/* gm_sample_fn: add one step */
void gm_summary_add(void *summary, const gm_sample *sample);

#endif
