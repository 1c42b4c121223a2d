/*
 * rig_synth.c — SYNTHETIC trial generator; see rig_synth.h.
 *
 * Shapes (hand-made, magnitudes typical of a gymnast's landing, not fitted
 * to any data):
 *   Fz   0 before contact; then body weight plus two smooth impact peaks
 *        (forefoot 2.5 BW at 12 ms, heel 7 BW at 35 ms) and a damped
 *        settling oscillation (4 Hz, 0.25 s) to standing at 1 BW.
 *   Fy   braking, -0.25 of the impact part of Fz; Fx small sway.
 *   M    moments of the force about a centre of pressure that moves a few
 *        cm (My = Fz * x_cop, Mx = -Fz * y_cop).
 *   EMG  band-limited noise whose amplitude is a tonic level plus
 *        pre-activation (100 ms before contact) and an impact burst,
 *        different per muscle.
 *   plus a plate offset (Fz +12.5 N, Fx -3 N, Fy +2 N) and 1 N noise,
 *   which the HAL's zeroing must remove.
 */
#include "rig_synth.h"

#include <math.h>
#include <string.h>

#include "candump_log.h"
#include "rig_bus.h"

#define G_MPS2 9.81

static double rnd_uniform(rig_synth *g)
{
    g->rng ^= g->rng >> 12;
    g->rng ^= g->rng << 25;
    g->rng ^= g->rng >> 27;
    return ((double)((g->rng * 2685821657736338717ull) >> 11) + 0.5) / 9007199254740992.0;
}

static double rnd_gauss(rig_synth *g)
{
    double u1 = rnd_uniform(g);
    double u2 = rnd_uniform(g);
    return sqrt(-2.0 * log(u1)) * cos(6.283185307179586 * u2);
}

void rig_synth_init(rig_synth *g, const rig_synth_config *cfg)
{
    memset(g, 0, sizeof *g);
    g->cfg.duration_s = 60.0;
    g->cfg.touchdown_s = 5.0;
    g->cfg.mass_kg = 50.0;
    g->cfg.t0_us = 1700000000000000ll;
    g->cfg.seed = 1;
    if (cfg != NULL) {
        if (cfg->duration_s > 0.0) {
            g->cfg.duration_s = cfg->duration_s;
        }
        if (cfg->touchdown_s > 0.0) {
            g->cfg.touchdown_s = cfg->touchdown_s;
        }
        if (cfg->mass_kg > 0.0) {
            g->cfg.mass_kg = cfg->mass_kg;
        }
        if (cfg->t0_us > 0) {
            g->cfg.t0_us = cfg->t0_us;
        }
        if (cfg->seed != 0) {
            g->cfg.seed = cfg->seed;
        }
    }
    g->rng = g->cfg.seed * 0x9E3779B97F4A7C15ull + 1u;
    g->n_samples = (int64_t)(g->cfg.duration_s * 1000.0 + 0.5);
}

static double bump(double t, double centre, double width)
{
    double z = (t - centre) / width;
    return exp(-0.5 * z * z);
}

double rig_synth_fz_n(const rig_synth_config *cfg, double t)
{
    double mass = cfg->mass_kg > 0.0 ? cfg->mass_kg : 50.0;
    double bw = mass * G_MPS2;
    double ramp;
    if (t < 0.0) {
        return 0.0;
    }
    ramp = 1.0 - exp(-t / 0.004); /* contact builds over a few ms */
    return bw * (ramp + 2.5 * bump(t, 0.012, 0.005) + 7.0 * bump(t, 0.035, 0.009) +
                 0.3 * exp(-t / 0.25) * sin(2.0 * 3.141592653589793 * 4.0 * t) * (t > 0.06 ? 1.0 : 0.0));
}

static int16_t to_i16(double v)
{
    v = floor(v + 0.5);
    if (v > 32767.0) {
        return 32767;
    }
    if (v < -32768.0) {
        return -32768;
    }
    return (int16_t)v;
}

static void put_frame(hal_can_frame *f, uint32_t id, const int16_t ch[3], unsigned seq, unsigned status,
                      int64_t t_us)
{
    int c;
    memset(f, 0, sizeof *f);
    f->id = id;
    f->len = 8;
    for (c = 0; c < 3; ++c) {
        uint16_t u = (uint16_t)ch[c];
        f->data[2 * c] = (uint8_t)(u & 0xFFu);
        f->data[2 * c + 1] = (uint8_t)(u >> 8);
    }
    f->data[6] = (uint8_t)seq;
    f->data[7] = (uint8_t)status;
    f->t_us = t_us;
}

void rig_synth_sample(rig_synth *g, int64_t k, hal_can_frame out[4])
{
    /* EMG: tonic, pre-activation and impact-burst amplitudes per muscle, µV */
    static const double tonic_uv[6] = { 15, 12, 10, 15, 12, 8 };
    static const double pre_uv[6] = { 180, 120, 60, 150, 90, 70 };
    static const double burst_uv[6] = { 600, 350, 300, 700, 450, 400 };
    static const double stand_uv[6] = { 60, 25, 20, 45, 30, 20 };
    const double t = (double)k / 1000.0;
    const double tc = t - g->cfg.touchdown_s;  /* time since contact */
    const double bw = g->cfg.mass_kg * G_MPS2;
    double fz = rig_synth_fz_n(&g->cfg, tc);
    double impact = fz - (tc >= 0.0 ? bw * (1.0 - exp(-tc / 0.004)) : 0.0);
    double fy = -0.25 * impact + 3.0 * sin(0.7 * t) * (tc > 0.0 ? 1.0 : 0.0);
    double fx = 4.0 * sin(1.3 * t) * (tc > 0.0 ? 1.0 : 0.0);
    double x_cop = 0.03 * sin(0.5 * t) + (tc > 0.0 && tc < 0.1 ? 0.05 * (1.0 - tc / 0.1) : 0.0);
    double y_cop = 0.01 * cos(0.9 * t);
    int16_t ch[3];
    unsigned seq = (unsigned)(k % 256);
    unsigned fp_status = 0;
    int64_t t_us = g->cfg.t0_us + k * 1000;
    int m;
    double emg[6];
    /* the plate's own view: trigger above 25 N, zeroing during its first 100 ms */
    if (fz > 25.0) {
        fp_status |= 2u;
    }
    if (k < 100) {
        fp_status |= 4u;
    }
    ch[0] = to_i16((fx - 3.0 + rnd_gauss(g)) / 0.5);
    ch[1] = to_i16((fy + 2.0 + rnd_gauss(g)) / 0.5);
    ch[2] = to_i16((fz + 12.5 + rnd_gauss(g)) / 0.5);
    put_frame(&out[0], RIG_ID_FP_FORCE, ch, seq, fp_status, t_us);
    ch[0] = to_i16((-fz * y_cop + 0.2 * rnd_gauss(g)) / 0.1);
    ch[1] = to_i16((fz * x_cop + 0.2 * rnd_gauss(g)) / 0.1);
    ch[2] = to_i16((0.5 * fy * x_cop + 0.1 * rnd_gauss(g)) / 0.1);
    put_frame(&out[1], RIG_ID_FP_MOMENT, ch, seq, fp_status, t_us + 120);
    for (m = 0; m < 6; ++m) {
        double a = tonic_uv[m];
        if (tc > -0.1 && tc < 0.0) {
            a += pre_uv[m] * (tc + 0.1) / 0.1;
        } else if (tc >= 0.0) {
            a += pre_uv[m] * exp(-tc / 0.05) + burst_uv[m] * bump(tc, 0.04, 0.025) + stand_uv[m] * (1.0 - exp(-tc / 0.3));
        }
        emg[m] = a * rnd_gauss(g);
    }
    ch[0] = to_i16(emg[0]);
    ch[1] = to_i16(emg[1]);
    ch[2] = to_i16(emg[2]);
    put_frame(&out[2], RIG_ID_EMG_A, ch, seq, 0, t_us + 240);
    ch[0] = to_i16(emg[3]);
    ch[1] = to_i16(emg[4]);
    ch[2] = to_i16(emg[5]);
    put_frame(&out[3], RIG_ID_EMG_B, ch, seq, 0, t_us + 360);
}

long rig_synth_write_log(const rig_synth_config *cfg, FILE *out, const char *iface)
{
    rig_synth g;
    int64_t k;
    long n = 0;
    rig_synth_init(&g, cfg);
    for (k = 0; k < g.n_samples; ++k) {
        hal_can_frame f[4];
        int i;
        rig_synth_sample(&g, k, f);
        for (i = 0; i < 4; ++i) {
            char line[CANDUMP_LINE_MAX];
            int len = candump_format_line(line, sizeof line, &f[i], iface);
            if (len < 0 || fwrite(line, 1, (size_t)len, out) != (size_t)len) {
                return -1;
            }
            n++;
        }
    }
    return fflush(out) == 0 ? n : -1;
}
