/*
 * trial_write.c — see trial_write.h.
 */
#include "trial_write.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hal/candump_log.h"
#include "hal/rig_bus.h"
#include "host/model/series.h"

#define IFACE "import"
#define SRC "; landing import"
#define TRIGGER_N 25.0 /* docs/RIG-BUS.md: plate trigger threshold */

/* the value of channel c at bus sample k (resampled if the rates differ) */
static double value_at(const io_recording *r, int c, long k)
{
    if (fabs(r->rate_hz - IO_BUS_RATE_HZ) < 1e-9) {
        return r->ch[c][k];
    }
    return series_at(r->ch[c], (int)r->n, 1.0 / r->rate_hz, (double)k / IO_BUS_RATE_HZ);
}

/* one plate frame: three channels, seq, status (bit 0 saturated, bit 1
 * trigger). Returns 1 if a value was clamped, 0, or -1 on a write error. */
static int put_plate_frame(FILE *out, uint32_t id, const double v[3], long k, int trigger, int64_t t_us)
{
    const rig_message *m = rig_message_by_id(id);
    double phys[RIG_MAX_SIGNALS];
    hal_can_frame f;
    char line[CANDUMP_LINE_MAX];
    int clamped;
    int len;
    memset(phys, 0, sizeof phys);
    phys[0] = v[0];
    phys[1] = v[1];
    phys[2] = v[2];
    phys[3] = (double)(k % 256);
    clamped = rig_encode(m, phys, &f); /* a probe: which values the bus cannot carry */
    phys[4] = clamped > 0 ? 1.0 : 0.0;
    phys[5] = trigger ? 1.0 : 0.0;
    memset(&f, 0, sizeof f);
    (void)rig_encode(m, phys, &f);
    f.t_us = t_us;
    len = candump_format_line(line, sizeof line, &f, IFACE);
    if (len <= 0 || fwrite(line, 1, (size_t)len, out) != (size_t)len) {
        return -1;
    }
    return clamped > 0;
}

static int write_log(FILE *out, const io_recording *r, io_trial_result *res)
{
    long n_out = (long)floor((double)(r->n - 1) * IO_BUS_RATE_HZ / r->rate_hz + 1e-9) + 1;
    long k;
    res->trigger_t_us = -1;
    res->peak_fz_n = -HUGE_VAL;
    for (k = 0; k < n_out; ++k) {
        double f[3];
        double m[3];
        int64_t t_us = IO_T0_US + (int64_t)k * 1000;
        int c;
        int a;
        int b;
        for (c = 0; c < 3; ++c) {
            f[c] = value_at(r, IO_FX + c, k);
            m[c] = value_at(r, IO_MX + c, k);
        }
        if (res->trigger_t_us < 0 && f[2] >= TRIGGER_N) {
            res->trigger_t_us = t_us;
        }
        a = put_plate_frame(out, RIG_ID_FP_FORCE, f, k, f[2] >= TRIGGER_N, t_us);
        b = put_plate_frame(out, RIG_ID_FP_MOMENT, m, k, f[2] >= TRIGGER_N, t_us + 120);
        if (a < 0 || b < 0) {
            return -1;
        }
        res->saturated += (a > 0 || b > 0);
        if (f[2] > res->peak_fz_n) {
            res->peak_fz_n = f[2];
            res->peak_t_us = t_us;
        }
        res->frames += 2;
    }
    res->samples = n_out;
    return 0;
}

/* a note as an ini value: no ';' (the source separator), one line, bounded */
static void put_value(FILE *f, const char *key, const char *text, const char *why)
{
    char v[240];
    size_t i;
    snprintf(v, sizeof v, "%s", text[0] ? text : "-");
    for (i = 0; v[i]; ++i) {
        if (v[i] == ';' || v[i] == '\n' || v[i] == '\r') {
            v[i] = ',';
        }
    }
    fprintf(f, "%s = %s %s%s\n", key, v, SRC, why);
}

static void absent_channels(const io_recording *r, char *out, size_t size)
{
    static const char *const names[IO_NCH] = { "Fx", "Fy", "Fz", "Mx", "My", "Mz" };
    size_t o = 0;
    int c;
    out[0] = '\0';
    for (c = 0; c < IO_NCH; ++c) {
        if (!r->have[c] && o + 4 < size) {
            o += (size_t)snprintf(out + o, size - o, "%s%s", o ? " " : "", names[c]);
        }
    }
    if (o == 0) {
        snprintf(out, size, "none");
    }
}

static void sidecar_header(FILE *f, const char *base, const io_recording *r, const char *command)
{
    fprintf(f, "# MEASURED DATA (not synthetic): %s was imported by `landing import` from\n#   %s\n", base, r->source);
    if (command != NULL) {
        fprintf(f, "# command: %s\n", command);
    }
    fprintf(f, "#\n# What the file does not say, and `landing diagnose` needs before it can model this trial\n"
               "# (add these lines; replay and rig --offline need none of them):\n"
               "#   [recording] kind = landing | drop ; your source\n"
               "#   [recording] touchdown_t_us = the kinematic touchdown (plate_trigger_t_us below is the\n"
               "#               plate's 25 N crossing, a few ms after it) ; your source\n"
               "#   [recording] mp_on_plate_y_m = plate y of the MP joint at touchdown (landings) ; your source\n"
               "#   landings: [touchdown] the touchdown state in data/trials keys (skill, travel,\n"
               "#             vertical_velocity_mps, ... as in data/trials/*.ini) ; your source\n"
               "#   drops:    [drop] mat_model = model.N, v_down_mps = the impact velocity ; your source\n");
}

static int write_sidecar(const char *path, const char *log_path, const io_recording *r, const char *command,
                         const io_trial_result *res)
{
    FILE *f = fopen(path, "w");
    const char *base = strrchr(log_path, '/');
    char absent[64];
    char buf[256];
    if (f == NULL) {
        return -1;
    }
    base = base ? base + 1 : log_path;
    sidecar_header(f, base, r, command);
    absent_channels(r, absent, sizeof absent);
    fprintf(f, "\n[import]\n");
    put_value(f, "source", r->source, "");
    put_value(f, "format", r->format, "");
    fprintf(f, "file_rate_hz = %.6g %s (the file's, or --rate)\n", r->rate_hz, SRC);
    fprintf(f, "file_samples = %ld %s\n", r->n, SRC);
    fprintf(f, "file_t0_s = %.6f %s (the file's time of its first sample)\n", r->t0_s, SRC);
    if (fabs(r->rate_hz - IO_BUS_RATE_HZ) < 1e-9) {
        fprintf(f, "resampled = no %s (the file is at the bus's 1000 Hz)\n", SRC);
    } else {
        fprintf(f, "resampled = linear interpolation from %.6g Hz to 1000 Hz %s (no anti-alias filter)\n",
                r->rate_hz, SRC);
    }
    put_value(f, "plates", r->plates, "");
    put_value(f, "axes", r->axes, " (check the facing direction: --forward)");
    put_value(f, "moment_reference", r->moment_ref, "");
    put_value(f, "units", r->units, "");
    fprintf(f, "channels_absent = %s %s (sent as 0 on the bus)\n", absent, SRC);
    put_value(f, "notes", r->notes, "");
    fprintf(f, "saturated_samples = %ld %s (a value beyond the bus's int16 range, clamped, status bit 0)\n",
            res->saturated, SRC);
    if (r->points.n_points > 0) {
        snprintf(buf, sizeof buf, "%d markers, %ld frames at %.6g Hz in %s.points.csv", r->points.n_points,
                 r->points.n_frames, r->points.rate_hz, base);
        put_value(f, "points", buf, " (lab frame, m)");
    } else {
        fprintf(f, "points = none %s\n", SRC);
    }
    fprintf(f, "\n[recording]\n");
    fprintf(f, "log = %s %s (candump -l, interface '%s', plate frames only: no EMG)\n", base, SRC, IFACE);
    fprintf(f, "samples = %ld %s\nframes = %ld %s\nsample_rate_hz = 1000 %s\n", res->samples, SRC, res->frames, SRC,
            SRC);
    fprintf(f, "first_sample_t_us = %lld %s (the file's first sample)\n", (long long)IO_T0_US, SRC);
    if (res->trigger_t_us >= 0) {
        fprintf(f, "plate_trigger_t_us = %lld %s (first sample with Fz >= 25 N in the file's zero: the plate's, "
                   "not a kinematic touchdown)\n", (long long)res->trigger_t_us, SRC);
    }
    fprintf(f, "plate_y_axis = facing %s (Fy along the --forward axis)\n", SRC);
    if (res->bw.found) {
        fprintf(f, "body_weight_n = %.2f %s (mean Fz of the quietest 0.5 s of standing, %.3f-%.3f s of the file, "
                   "sd %.2f N)\n", res->bw.weight_n, SRC, res->bw.from_s, res->bw.to_s, res->bw.spread_n);
    } else {
        fprintf(f, "# body_weight_n: no quiet standing in the file (0.5 s above 200 N within 1 %%): add it "
                   "for peaks in body weights\n");
    }
    fprintf(f, "emg = none %s (the file has no EMG on the rig's channels: plate-only recording)\n", SRC);
    return fclose(f) == 0 ? 0 : -1;
}

static int write_points(const char *path, const io_points *p)
{
    FILE *f = fopen(path, "w");
    long k;
    int i;
    if (f == NULL) {
        return -1;
    }
    fprintf(f, "frame,t_s");
    for (i = 0; i < p->n_points; ++i) {
        fprintf(f, ",%s_x_m,%s_y_m,%s_z_m", p->labels[i], p->labels[i], p->labels[i]);
    }
    fprintf(f, "\n");
    for (k = 0; k < p->n_frames; ++k) {
        fprintf(f, "%ld,%.6f", k, (double)k / p->rate_hz);
        for (i = 0; i < p->n_points * 3; ++i) {
            float v = p->xyz_m[((size_t)k * (size_t)p->n_points) * 3 + (size_t)i];
            if (isnan(v)) {
                fprintf(f, ","); /* not seen in this frame: empty, never a made-up number */
            } else {
                fprintf(f, ",%.6f", (double)v);
            }
        }
        fprintf(f, "\n");
    }
    return fclose(f) == 0 ? 0 : -1;
}

int io_trial_write(const io_recording *r, const char *log_path, const char *command, io_trial_result *res,
                   char *err, size_t err_size)
{
    char side[600];
    FILE *out;
    memset(res, 0, sizeof *res);
    io_body_weight_find(r, &res->bw);
    if (r->n < 2 || !(r->rate_hz > 0.0)) {
        snprintf(err, err_size, "%s: fewer than 2 samples or no sample rate: nothing to write", r->source);
        return -1;
    }
    out = fopen(log_path, "w");
    if (out == NULL) {
        snprintf(err, err_size, "%s: %s", log_path, strerror(errno));
        return -1;
    }
    {
        int w = write_log(out, r, res);
        if (fclose(out) != 0 || w != 0) {
            snprintf(err, err_size, "%s: write error", log_path);
            return -1;
        }
    }
    snprintf(side, sizeof side, "%s.ini", log_path);
    if (write_sidecar(side, log_path, r, command, res) != 0) {
        snprintf(err, err_size, "%s: write error", side);
        return -1;
    }
    if (r->points.n_points > 0) {
        snprintf(side, sizeof side, "%s.points.csv", log_path);
        if (write_points(side, &r->points) != 0) {
            snprintf(err, err_size, "%s: write error", side);
            return -1;
        }
    }
    return 0;
}
