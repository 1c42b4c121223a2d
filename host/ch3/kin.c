/*
 * kin.c — drop runs as the thesis measured them. See kin.h.
 */
#include "kin.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lowpass.h"

/* the trace of one run: the impactor's deformation and the plate force */
typedef struct trace_buf {
    double *def_m;
    double *plate_n;
    long n;
    long cap;
} trace_buf;

static void trace_cb(void *ctx, double t_s, double plate_vert_n, double plate_horiz_n, double deformation_m,
                     double horiz_deformation_m)
{
    trace_buf *b = ctx;
    (void)t_s;
    (void)plate_horiz_n;
    (void)horiz_deformation_m;
    if (b->n < b->cap) {
        b->def_m[b->n] = deformation_m;
        b->plate_n[b->n] = plate_vert_n;
        b->n++;
    }
}

#define KIN_FS_HZ 1000.0     /* the thesis's video and (probably) force sampling rate */
#define KIN_FC_HZ 20.0       /* its filter cut-off, §3.5.1 */
#define KIN_PAD 200          /* 200 ms of padding each side */

/* The impactor's downward velocity during step n (n >= 2): the travel
 * over the step / dt. Semi-implicit Euler moves the impactor by exactly
 * v_n dt in step n, so this is v_n up to the rounding of the travel
 * (Q32.32: 2.3e-10 m against ~5e-5 m per step). Trace index i holds the
 * state after step i + 1. (Step 1 is not used: the travel before it is
 * the mat's static sag under gravity, not in the trace.) */
static double step_velocity(const trace_buf *b, const drop_spec *s, long n)
{
    return (b->def_m[n - 1] - b->def_m[n - 2]) / s->dt_s;
}

/* The model's plate force and impactor acceleration as the thesis would
 * have measured them: 1 ms means (fs = 1 kHz), both low-pass filtered at
 * 20 Hz. The forces recorded after steps k·per+2 … (k+1)·per+1 drive the
 * velocity changes of the following steps, so the block's mean upward
 * acceleration is −(v((k+1)·per + 2) − v(k·per + 2)) / (per·dt), exactly
 * the mean of the accelerations those forces gave: a mat with no mass
 * then yields R1 = M_i (g + a) sample by sample, and an effective mass of
 * 0. Fills the filtered peaks; returns 0 if the run is too short or out
 * of memory. */
static int filtered_peaks(const trace_buf *b, const drop_spec *s, double *peak_plate_n, double *peak_acc_mps2)
{
    long per = (long)(1.0 / (KIN_FS_HZ * s->dt_s) + 0.5);
    int n = (per > 0) ? (int)((b->n - 2) / per) : 0;
    double *f;
    double *a;
    int k;
    int ok = 0;
    if (n < 3) {
        return 0;
    }
    f = malloc((size_t)n * sizeof *f);
    a = malloc((size_t)n * sizeof *a);
    if (f != NULL && a != NULL) {
        for (k = 0; k < n; ++k) {
            double sf = 0.0;
            long j;
            for (j = 0; j < per; ++j) {
                sf += b->plate_n[k * per + 1 + j];
            }
            f[k] = sf / per;
            a[k] = -(step_velocity(b, s, (k + 1) * per + 2) - step_velocity(b, s, k * per + 2)) / (per * s->dt_s);
        }
        if (lowpass2_filtfilt(f, n, KIN_FS_HZ, KIN_FC_HZ, KIN_PAD) == 0 &&
            lowpass2_filtfilt(a, n, KIN_FS_HZ, KIN_FC_HZ, KIN_PAD) == 0) {
            *peak_plate_n = f[0];
            *peak_acc_mps2 = a[0];
            for (k = 1; k < n; ++k) {
                *peak_plate_n = fmax(*peak_plate_n, f[k]);
                *peak_acc_mps2 = fmax(*peak_acc_mps2, a[k]);
            }
            ok = 1;
        }
    }
    free(f);
    free(a);
    return ok;
}

int ch3_kin_run(const drop_spec *s, int build, double m_i_kg, ch3_kin *out)
{
    drop_result res;
    trace_buf b;
    memset(out, 0, sizeof *out);
    b.n = 0;
    b.cap = (long)(s->t_max_s / s->dt_s) + 2;
    b.def_m = malloc((size_t)b.cap * sizeof *b.def_m);
    b.plate_n = malloc((size_t)b.cap * sizeof *b.plate_n);
    if (b.def_m == NULL || b.plate_n == NULL) {
        free(b.def_m);
        free(b.plate_n);
        return 0;
    }
    if (build == CH3_KIN_FIXED) {
        drop_run_q(s, &res, trace_cb, &b);
    } else {
        drop_run_d(s, &res, trace_cb, &b);
    }
    out->num_flags = res.num_flags;
    out->peak_plate_n = res.peak_vert_n;
    out->peak_acc_mps2 = res.peak_top_n / s->impactor_mass_kg - s->gravity_mps2;
    out->eff_mass_unfilt_kg = res.peak_vert_n / (s->gravity_mps2 + out->peak_acc_mps2) - m_i_kg;
    if (filtered_peaks(&b, s, &out->peak_plate_filt_n, &out->peak_acc_filt_mps2)) {
        out->eff_mass_kg = out->peak_plate_filt_n / (s->gravity_mps2 + out->peak_acc_filt_mps2) - m_i_kg;
    } else {
        out->peak_acc_filt_mps2 = NAN;
        out->peak_plate_filt_n = NAN;
        out->eff_mass_kg = NAN;
    }
    free(b.def_m);
    free(b.plate_n);
    return 1;
}
