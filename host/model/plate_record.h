/*
 * plate_record.h — what a force plate under the mat would have seen during a
 * simulated landing or drop test: the series the missing-effect workflow
 * compares with a recorded trial (host/diag_*.c) and writes as one
 * (host/synth_*.c).
 *
 * gm_record_q / gm_record_d run a landing (fixed point / double);
 * drop_record_q / drop_record_d a drop test. Samples are uniform from the
 * instant of touchdown (t = 0) at dt_s: the model's step for landings, the
 * drop model's step decimated to at most 0.1 ms for drops. Safe to call
 * from several threads (everything is on the caller's stack / in *out).
 */
#ifndef LM_MODEL_PLATE_RECORD_H
#define LM_MODEL_PLATE_RECORD_H

#include <stdint.h>

#include "drop_run.h"
#include "gm_spec.h"

#define SIMREC_MAX 2048

typedef struct sim_record {
    int n;                       /* samples, t_i = i·dt_s */
    double dt_s;
    int travel_forward;          /* landing: 1 the gymnast travels the way it faces */
    /* plate quantities (what post-processing effects act on) */
    double fz_n[SIMREC_MAX];     /* vertical, zeroed with the resting mat on the plate (N), as the plate
                                    reads it: never below zero (plate_reading.h) */
    double fy_n[SIMREC_MAX];     /* horizontal force on the body, + in the gymnast's FACING
                                    direction (drop: + in the impactor's travel) (N) */
    double mfz_nm[SIMREC_MAX];   /* Σ (column force − its resting force) · (column x − MP x at
                                    touchdown), x along the facing direction: the vertical
                                    force's first moment about the MP's touchdown point (N·m);
                                    0 for drops */
    double mp_on_plate_y_m;      /* the plate y of the moment's origin (the trial sidecar's
                                    mp_on_plate_y_m), set by whoever reads the record through a
                                    plate (host/diagnose/trial_model.c); what an effect on one raw
                                    plate channel needs to carry it into mfz_nm; 0 when unknown */
    /* for the report only */
    double mat_def_m[SIMREC_MAX];/* deepest mat point under the foot / impactor (m) */
    uint32_t model_flags;        /* GM_F_* of the run */
    uint32_t num_flags;          /* sticky fixed-point flags */
    int bottomed_out;            /* the mat bottomed out somewhere in the run */
    int finite;                  /* 0: a non-finite output (a failed run) */
} sim_record;

/* Landing from spec (spec->q0/qd0 set by gm_touchdown_d), duration_s of it
 * (at most (SIMREC_MAX − 1)·dt; longer is cut there). Returns samples. */
int gm_record_q(const gm_spec *spec, double duration_s, sim_record *out);
int gm_record_d(const gm_spec *spec, double duration_s, sim_record *out);

/* Drop test; spec->t_max_s is overridden by duration_s. */
int drop_record_q(const drop_spec *spec, double duration_s, sim_record *out);
int drop_record_d(const drop_spec *spec, double duration_s, sim_record *out);

#endif
