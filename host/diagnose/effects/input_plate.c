/*
 * input_plate.c — misstated inputs of the force plate: its calibration
 * (gain) and its zero (an offset left in the compared window), and the
 * clock offset between the kinematics and the plate: one for the session
 * (common) or each trial its own (per_trial: a sync pulse found with
 * jitter, clocks that drift between trials).
 */
#include <stdio.h>

#include "host/diagnose/effect.h"
#include "host/model/series.h"

/* One vertical load cell misreading (cell_front, cell_back). The plate
 * sums four cells at its corners, (+-a, +-b) from its centre (thesis
 * section 3.3.4: a Kistler 9281B, 600 x 400 mm; Kistler's formulae Fz =
 * fz1 + ... + fz4, Mx from b (fz1 + fz2 - fz3 - fz4)). A rigid plate shares
 * a load at (x, y) among them as Fz (1 +- x/a)(1 +- y/b) / 4; the planar
 * model's centre of pressure has x = 0, so a front cell (y = +b) carries
 * Fz (1 + y/b) / 4, a back one Fz (1 - y/b) / 4, whichever side it is on
 * (the planar record cannot tell left from right). The cell reads (1 + e)
 * x its share: Fz gains e x share, and the moment about the MP the trial
 * derives (-Mx - Fz y_MP) gains e x share x (y_cell - y_MP). y of the
 * centre of pressure on the plate: y_MP + (moment about the MP) / Fz.
 * The parameter is the one the other variants have, the plate's reading
 * / load, here for a load at the plate's centre, where the share is 1/4:
 * g = 1 + e / 4, so e = 4 (g - 1), held at -1 (a dead cell) or above. */
#define CELL_B_M 0.20        /* b: the cells' y offset, a 9281B's 400 mm sensor spacing along its 600 mm side */
#define CELL_MIN_LOAD_N 50.0 /* below it the centre of pressure is noise: the share of a centred load */

static double cell_share(const sim_record *r, int i, double y_cell_m)
{
    double fz = r->fz_n[i];
    if (!(fz > CELL_MIN_LOAD_N)) {
        return 0.25;
    }
    /* not held to [0, 1]: the cells are preloaded (bolted), so with the
     * centre of pressure beyond a pair of them the far pair's share is
     * negative, a tension the cell reads as well */
    return 0.25 * (1.0 + (r->mp_on_plate_y_m + r->mfz_nm[i] / fz) / y_cell_m);
}

static double cell_error(const double *p)
{
    double e = 4.0 * (p[0] - 1.0);
    return e < -1.0 ? -1.0 : e;
}

static void cell_post(sim_record *r, double y_cell_m, double e)
{
    int i;
    for (i = 0; i < r->n; ++i) {
        double extra_n = e * cell_share(r, i, y_cell_m) * r->fz_n[i];
        r->fz_n[i] += extra_n;
        r->mfz_nm[i] += extra_n * (y_cell_m - r->mp_on_plate_y_m);
    }
}

static void gain_post(sim_record *r, int variant, const double *p)
{
    int i;
    if (variant >= 2) {
        cell_post(r, variant == 2 ? CELL_B_M : -CELL_B_M, cell_error(p));
        return;
    }
    if (variant == 1) {
        /* the vertical channel alone reads g x its load. The moment channel
         * is right, so the moment about the MP the trial derives from them
         * (-Mx - Fz y_MP, trial_data.c) moves by -(g - 1) Fz y_MP */
        double y = r->mp_on_plate_y_m;
        for (i = 0; i < r->n; ++i) {
            r->mfz_nm[i] -= (p[0] - 1.0) * r->fz_n[i] * y;
            r->fz_n[i] *= p[0];
        }
        return;
    }
    /* the plate reads g x the load: every channel (the moment is Fz x CoP) */
    for (i = 0; i < r->n; ++i) {
        r->fz_n[i] *= p[0];
        r->fy_n[i] *= p[0];
        r->mfz_nm[i] *= p[0];
    }
}

static void gain_describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    if (variant >= 2) {
        double e = cell_error(p);
        snprintf(buf, n,
                 "one of the plate's %s vertical load cells reads x%.3f of its share (%.0f %% %s): its amplifier's "
                 "sensitivity looks misset; a centred load would read x%.3f",
                 variant == 2 ? "two front" : "two back", 1.0 + e, 100.0 * (e >= 0.0 ? e : -e),
                 e >= 0.0 ? "high" : "low", 1.0 + e / 4.0);
        return;
    }
    snprintf(buf, n, "the plate reads x%.3f of the %s: %s calibration looks %.1f %% %s", p[0],
             variant == 1 ? "vertical load" : "load", variant == 1 ? "the vertical channel's" : "its",
             100.0 * (p[0] >= 1.0 ? p[0] - 1.0 : 1.0 - p[0]), p[0] >= 1.0 ? "high" : "low");
}

const effect_def input_plate_gain = {
    "plate_gain",
    "force-plate calibration misstated (input)",
    "The plate's calibration (its sensitivity, N per volt) is off: every force and moment it reports is "
    "scaled by one factor (all), or the vertical channel's alone (vertical: which also moves the moment "
    "about the MP by the MP's distance from the plate's axis), or one of its four vertical load cells "
    "misreads (cell_front, cell_back: an error in the vertical force and the moment by the cell's share "
    "of the load, which moves with the centre of pressure).",
    "every channel too high or low by one factor, in every phase, with no shift; or the vertical force "
    "alone, with a moment about the MP that follows the vertical force; or a vertical error that grows "
    "as the centre of pressure moves towards one end of the plate, with a moment about the MP of its own",
    "section 3.3 (force plate, its calibration), section 3.3.4 (the Kistler plate, four cells), "
    "section 4.2.23 (plate data)",
    EFFECT_LANDING | EFFECT_DROP | EFFECT_INPUT,
    1,
    { { "gain_factor", "plate reading / load", 0.7, 1.4, 1.12, 1.3, 1.0, 1.0, 0 } },
    4, { "all", "vertical", "cell_front", "cell_back" },
    NULL, NULL, NULL, gain_post, 30, gain_describe, 0.0, NULL, 0, 1, 0u, NULL
};

static void offset_post(sim_record *r, int variant, const double *p)
{
    int i;
    (void)variant;
    /* The vertical channel reads p[0] with no load: the plate was zeroed
     * under a load of -p[0] resting at plate y = p[1] (an amplifier's own
     * drift of the vertical channel alone is p[1] = 0). The moment channel
     * was zeroed under the same load, so -Mx reads p[0] p[1] more, and the
     * moment about the MP the trial derives (-Mx - Fz y_MP) moves by
     * p[0] (p[1] - y_MP). */
    for (i = 0; i < r->n; ++i) {
        r->fz_n[i] += p[0];
        r->mfz_nm[i] += p[0] * (p[1] - r->mp_on_plate_y_m);
    }
}

static void offset_describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    (void)variant;
    snprintf(buf, n,
             "the plate's vertical zero looks %.0f N off (it reads %+.0f N with no load), as if zeroed under a load "
             "%.2f m from its centre",
             p[0] >= 0.0 ? p[0] : -p[0], p[0], p[1]);
}

const effect_def input_plate_offset = {
    "plate_offset",
    "force-plate zero misstated (input)",
    "The vertical force's zero in the compared window is not the unloaded plate's: the plate was zeroed "
    "under a load (a hand or an object on the mat, at some place on the plate, which spoils the moment's "
    "zero too), or the vertical amplifier drifted since (the plate's centre: the vertical channel alone).",
    "the vertical force too high or low by a constant, before touchdown as after, with a constant moment "
    "about the MP from where the zeroing load sat",
    "section 3.3 (the plate zeroed with the mat on it), section 4.2.23",
    EFFECT_LANDING | EFFECT_DROP | EFFECT_INPUT,
    2,
    { { "offset_n", "plate zero error", -200.0, 200.0, -90.0, -25.0, 0.0, 0.0, 0 },
      { "zero_load_y_m", "plate y of the load it was zeroed under", -0.3, 0.3, -0.2, 0.2, 0.0, 0.0, 0 } },
    0, { NULL },
    NULL, NULL, NULL, offset_post, 30, offset_describe, 0.0, NULL, 0, 0, 0u, NULL
};

#define CLOCK_MAX_MS 20.0

/* per_trial: each trial's offset within 8 ms of the session's, profiled
 * on a 1 ms grid. 8 ms: the spread of the independent generator's
 * drifting clock at its largest offset (12 ms x (0.5 ... 1.5), +-6 ms)
 * with a margin; a touchdown frame of 100 Hz video is +-5 ms. */
static const effect_per_trial clock_per_trial = { 1u << 1, 8.0, 1.0 };

static void clock_post(sim_record *r, int variant, const double *p)
{
    /* the record on the plate's clock: model(t - d), d may be negative
     * (the model ran CLOCK_MAX_MS longer for that) */
    double s = p[0] * 1e-3 / r->dt_s;
    double buf[SIMREC_MAX];
    double *ch[3] = { r->fz_n, r->fy_n, r->mfz_nm };
    int c;
    int i;
    (void)variant;
    for (c = 0; c < 3; ++c) {
        for (i = 0; i < r->n; ++i) {
            double x = (double)i - s;
            buf[i] = x < 0.0 ? (x > -1.0 ? (1.0 + x) * ch[c][0] : 0.0) : series_at(ch[c], r->n, 1.0, x);
        }
        for (i = 0; i < r->n; ++i) {
            ch[c][i] = buf[i];
        }
    }
}

static double clock_emg_lag(const double *p)
{
    /* the EMG rides on the plate's clock: it moves with the plate */
    return p[0];
}

static void clock_describe(char *buf, size_t n, const effect_base *b, int variant, const double *p)
{
    (void)b;
    if (variant == 1) {
        snprintf(buf, n,
                 "the plate's clock looks off the kinematics' by a different amount in each trial, within %.0f ms of "
                 "%.1f ms %s (each trial's own offset: the per-trial table)",
                 clock_per_trial.halfwidth, p[0] >= 0.0 ? p[0] : -p[0], p[0] >= 0.0 ? "behind" : "ahead");
        return;
    }
    snprintf(buf, n, "the plate's clock looks %.1f ms %s the kinematics' (the touchdown time is off by that much)",
             p[0] >= 0.0 ? p[0] : -p[0], p[0] >= 0.0 ? "behind" : "ahead of");
}

const effect_def input_clock_offset = {
    "clock_offset",
    "clock offset between kinematics and plate (input)",
    "The touchdown instant taken from the kinematics is not the same instant on the plate's clock: the two "
    "systems' synchronisation is off, by one amount for the session (common) or by each trial's own (per_trial: "
    "a sync pulse found with jitter, clocks that drift apart between trials). Plate force and EMG shift together.",
    "the whole plate record shifted against the kinematic touchdown, and the EMG shifted by the same amount; "
    "per_trial: each trial shifted by its own amount",
    "section 4.2.23 (plate data taken from 6 ms before detection), section 3.5.3 (touchdown by video)",
    EFFECT_LANDING | EFFECT_DROP | EFFECT_INPUT,
    1,
    { { "plate_late_ms", "plate record later than the kinematics say", -CLOCK_MAX_MS, CLOCK_MAX_MS, 4.0, 12.0, 0.0, 0.0, 0 } },
    2, { "common", "per_trial" },
    NULL, NULL, NULL, clock_post, 10, clock_describe, CLOCK_MAX_MS * 1e-3, clock_emg_lag, 0, 1, 0u,
    &clock_per_trial
};
