/*
 * drop_run.h — run a drop test in either number type from a plain-double
 * description. The runner (drop_run.c) is compiled twice, against the
 * fixed-point and the double build of the core: drop_run_q / drop_run_d.
 */
#ifndef LM_MODEL_DROP_RUN_H
#define LM_MODEL_DROP_RUN_H

#include <stdint.h>

#define DROP_MAX_SPRINGS 4

typedef struct drop_spec {
    char name[64];
    int n_springs;
    int law[DROP_MAX_SPRINGS];          /* 0 Hunt–Crossley, 1 Kelvin–Voigt */
    double stiffness_n_per_m[DROP_MAX_SPRINGS];
    double damping[DROP_MAX_SPRINGS];
    double layer_mass_kg[DROP_MAX_SPRINGS - 1];
    int horiz_law;                      /* 0 none, 1 linear, 2 poly */
    double horiz_k1, horiz_k2, horiz_k3, horiz_damping;
    double horiz_mass_kg;               /* 0: same as impactor */
    double impactor_mass_kg;
    double effective_mat_mass_kg;
    double reported_offset_n;
    int plate_zeroed;                   /* 1: subtract the resting mat's weight from the plate force */
    double gravity_mps2;
    double dt_s;
    double v_down_mps;
    double v_horiz_mps;
    double t_max_s;
    /* 1: the caller reads only peak_vert_n, time_to_peak_vert_s,
     * deformation_at_peak_m, max_deformation_m and the numeric flags (an
     * objective): where drop_run.c proves they cannot change any more the
     * run stops, and the other fields are the stopped run's */
    int stop_after_peaks;
} drop_spec;

typedef struct drop_result {
    double peak_vert_n;          /* peak plate force (zeroed, minus offset) */
    double time_to_peak_vert_s;  /* from first contact */
    double peak_horiz_n;         /* largest |horizontal plate force| */
    double time_to_peak_horiz_s;
    double max_deformation_m;    /* impactor's deepest point below the undeformed surface */
    double deformation_at_peak_m;
    double peak_top_n;           /* peak force between impactor and mat (what an accelerometer on the impactor sees) */
    double max_horiz_deformation_m;
    double top_layer_max_m;      /* deepest travel of the top layer mass (0 for one spring) */
    double rebound_height_m;     /* ballistic rebound above the undeformed surface (g > 0), else 0 */
    int separated;               /* impactor left the mat before t_max */
    double contact_time_s;
    long steps;                  /* run; a tail in which nothing reported can change is not run (drop_run.c) */
    uint32_t num_flags;          /* sticky numeric flags (FX_F_*) */
    uint32_t num_events;
} drop_result;

typedef void (*drop_trace_fn)(void *ctx, double t_s, double plate_vert_n, double plate_horiz_n,
                              double deformation_m, double horiz_deformation_m);

void drop_run_q(const drop_spec *spec, drop_result *res, drop_trace_fn trace, void *ctx);
void drop_run_d(const drop_spec *spec, drop_result *res, drop_trace_fn trace, void *ctx);

#endif
