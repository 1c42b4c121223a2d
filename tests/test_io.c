/*
 * test_io.c — host/io's parts on inputs made here: the C3D number
 * formats (Intel, DEC/VAX, SGI) against values built bit by bit from the
 * formats' definitions; a C3D file written in memory and read back
 * (header, parameters, analog values, points, a plate); every prefix of
 * it refused with a byte offset; the axes rotation; text tables (CRLF,
 * line numbers of bad fields); the storage writer's refusals; the body
 * weight finder; the trial writer's quantisation and saturation count.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host/io/axes.h"
#include "host/io/body_weight.h"
#include "host/io/c3d.h"
#include "host/io/c3d_internal.h"
#include "host/io/storage.h"
#include "host/io/text_table.h"
#include "host/io/trial_write.h"
#include "check.h"


/* NAME beside the test binaries of this build (BUILD: build, build/asan, ...);
 * four buffers, so a call may use a few at once */
static const char *tpath(const char *name)
{
    static char buf[4][512];
    static int k;
    const char *b = getenv("BUILD");
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/tests/%s", b != NULL ? b : "build", name);
    return buf[k];
}

static void test_floats(void)
{
    c3d_file f;
    unsigned char b[4];
    TEST_CASE("C3D floats: 1.5 as Intel, SGI and DEC bytes (VAX F: halves swapped, a quarter of the IEEE reading)");
    memset(&f, 0, sizeof f);
    f.buf = b;
    f.len = 4;
    /* IEEE 1.5 = 0x3FC00000 */
    f.proc = C3D_INTEL;
    b[0] = 0x00; b[1] = 0x00; b[2] = 0xC0; b[3] = 0x3F;
    CHECK(c3d_f32(&f, 0) == 1.5);
    f.proc = C3D_SGI;
    b[0] = 0x3F; b[1] = 0xC0; b[2] = 0x00; b[3] = 0x00;
    CHECK(c3d_f32(&f, 0) == 1.5);
    /* VAX F 1.5: exponent 129 (bias 128, fraction 0.f): word0 = 0x40C0, word1 = 0, little-endian words */
    f.proc = C3D_DEC;
    b[0] = 0xC0; b[1] = 0x40; b[2] = 0x00; b[3] = 0x00;
    CHECK(c3d_f32(&f, 0) == 1.5);
    /* VAX zero, and the reserved operand (sign set, exponent 0) as NaN */
    b[0] = 0x00; b[1] = 0x00;
    CHECK(c3d_f32(&f, 0) == 0.0);
    b[1] = 0x80;
    CHECK(isnan(c3d_f32(&f, 0)));
    TEST_CASE("C3D int16: little-endian for Intel and DEC, big-endian for SGI; reads outside the buffer give 0 / NaN");
    b[0] = 0xFE; b[1] = 0xFF;
    f.proc = C3D_DEC;
    CHECK(c3d_i16(&f, 0) == -2);
    f.proc = C3D_SGI;
    CHECK(c3d_i16(&f, 0) == (int)(int16_t)0xFEFF);
    CHECK(c3d_i16(&f, 3) == 0 && isnan(c3d_f32(&f, 1)) && !c3d_in(&f, 2, 3) && c3d_in(&f, 0, 4));
}

/* ---------------------------------------------------- a C3D file in memory */

typedef struct buf {
    unsigned char b[8192];
    long n;
} buf;

static void put8(buf *w, int v) { w->b[w->n++] = (unsigned char)v; }
static void put16(buf *w, int v) { put8(w, v & 0xFF); put8(w, (v >> 8) & 0xFF); }
static void putf(buf *w, float v)
{
    unsigned char c[4];
    memcpy(c, &v, 4); /* the host is little-endian IEEE (x86-64, ARM): Intel's format */
    put8(w, c[0]); put8(w, c[1]); put8(w, c[2]); put8(w, c[3]);
}

/* a parameter record: name, group, type, dims, data (written by fill), description "" */
static void param(buf *w, const char *name, int gid, int type, int nd, const int *dims, long count, const float *fv,
                  const int *iv, const char *sv, int last)
{
    long i;
    long at_next;
    put8(w, (int)strlen(name));
    put8(w, gid);
    memcpy(w->b + w->n, name, strlen(name));
    w->n += (long)strlen(name);
    at_next = w->n;
    put16(w, 0);
    put8(w, type & 0xFF);
    put8(w, nd);
    for (i = 0; i < nd; ++i) {
        put8(w, dims[i]);
    }
    for (i = 0; i < count; ++i) {
        if (type == 4) {
            putf(w, fv[i]);
        } else if (type == 2) {
            put16(w, iv[i]);
        } else {
            put8(w, (unsigned char)sv[i]);
        }
    }
    put8(w, 0);
    if (!last) {
        long off = w->n - at_next;
        w->b[at_next] = (unsigned char)(off & 0xFF);
        w->b[at_next + 1] = (unsigned char)(off >> 8);
    }
}

static void group(buf *w, const char *name, int gid)
{
    put8(w, (int)strlen(name));
    put8(w, -gid);
    memcpy(w->b + w->n, name, strlen(name));
    w->n += (long)strlen(name);
    put16(w, 3); /* to the next record: this field, the description length byte */
    put8(w, 0);
}

/* one point, 6 analog channels (one TYPE 2 plate), 4 frames, 2 analog samples a frame, Intel integer */
static long make_c3d(unsigned char *out)
{
    static buf w;
    static const int one[1] = { 1 };
    static const int d6[1] = { 6 };
    static const int d61[2] = { 6, 1 };
    static const int d31[2] = { 3, 1 };
    static const int d341[3] = { 3, 4, 1 };
    static const int i0[1] = { 0 };
    static const int i1[1] = { 1 };
    static const int i2[1] = { 2 };
    static const int i6[1] = { 6 };
    static const int i4[1] = { 4 };
    static const int ch[6] = { 1, 2, 3, 4, 5, 6 };
    static const int off[6] = { 0, 0, 0, 0, 0, 0 };
    static const int zero2[2] = { 0, 0 };
    static const int d2[1] = { 2 };
    static const float sc[6] = { 0.5f, 0.5f, -2.0f, 1.0f, 1.0f, 1.0f };
    static const float ps[1] = { 0.1f };
    static const float pr[1] = { 100.0f };
    static const float orig[3] = { 0.0f, 0.0f, -40.0f };
    static const float cor[12] = { 200, 300, 0, -200, 300, 0, -200, -300, 0, 200, -300, 0 };
    int fr;
    int k;
    memset(&w, 0, sizeof w);
    /* header: parameter block 2, key, 1 point, 12 analog values a frame, frames 1..4, scale 0.1, data block 4,
     * 2 analog samples a frame, 100 Hz */
    put8(&w, 2); put8(&w, 0x50); put16(&w, 1); put16(&w, 12); put16(&w, 1); put16(&w, 4); put16(&w, 0);
    putf(&w, 0.1f); put16(&w, 4); put16(&w, 2); putf(&w, 100.0f);
    w.n = 512;
    put8(&w, 1); put8(&w, 0x50); put8(&w, 2); put8(&w, 84);
    group(&w, "POINT", 1);
    group(&w, "ANALOG", 2);
    group(&w, "FORCE_PLATFORM", 3);
    param(&w, "USED", 1, 2, 0, one, 1, NULL, i1, NULL, 0);
    param(&w, "SCALE", 1, 4, 0, one, 1, ps, NULL, NULL, 0);
    param(&w, "RATE", 1, 4, 0, one, 1, pr, NULL, NULL, 0);
    param(&w, "DATA_START", 1, 2, 0, one, 1, NULL, i4, NULL, 0);
    param(&w, "UNITS", 1, -1, 1, d2, 2, NULL, NULL, "mm", 0);
    param(&w, "USED", 2, 2, 0, one, 1, NULL, i6, NULL, 0);
    param(&w, "SCALE", 2, 4, 1, d6, 6, sc, NULL, NULL, 0);
    param(&w, "OFFSET", 2, 2, 1, d6, 6, NULL, off, NULL, 0);
    param(&w, "USED", 3, 2, 0, one, 1, NULL, i1, NULL, 0);
    param(&w, "TYPE", 3, 2, 1, one, 1, NULL, i2, NULL, 0);
    param(&w, "ZERO", 3, 2, 1, d2, 2, NULL, zero2, NULL, 0);
    param(&w, "CHANNEL", 3, 2, 2, d61, 6, NULL, ch, NULL, 0);
    param(&w, "ORIGIN", 3, 4, 2, d31, 3, orig, NULL, NULL, 0);
    param(&w, "CORNERS", 3, 4, 3, d341, 12, cor, NULL, NULL, 1);
    (void)i0;
    w.n = 3 * 512;
    for (fr = 0; fr < 4; ++fr) {
        put16(&w, 10 * fr); put16(&w, 20); put16(&w, 30); put16(&w, fr == 2 ? -1 : 0); /* point: frame 3 invalid */
        for (k = 0; k < 2; ++k) {
            int s = 2 * fr + k;
            put16(&w, s); put16(&w, 0); put16(&w, -100 * s); put16(&w, 0); put16(&w, 0); put16(&w, 0);
        }
    }
    memcpy(out, w.b, (size_t)w.n);
    return w.n;
}

static void test_c3d_memory(void)
{
    static unsigned char file[8192];
    static double v[8];
    static float xyz[12];
    c3d_file f;
    io_recording r;
    io_import_opts o;
    char err[640];
    long n = make_c3d(file);
    long cut;
    int all_refused = 1;
    int all_located = 1;
    TEST_CASE("a C3D built here reads back: counts, rates, analog (raw - OFFSET) x SCALE, points x POINT:SCALE");
    CHECK(c3d_open_buffer(file, n, "mem", &f, err, sizeof err) == 0);
    CHECK(f.n_points == 1 && f.n_analog == 6 && f.analog_per_frame == 2 && f.n_frames == 4);
    CHECK(f.analog_rate_hz == 200.0 && !f.is_float && f.data_offset == 1536);
    CHECK(c3d_analog(&f, 2, v, err, sizeof err) == 0 && v[0] == 0.0 && v[5] == 1000.0 && v[7] == 1400.0);
    CHECK(c3d_analog(&f, 0, v, err, sizeof err) == 0 && v[3] == 1.5);
    CHECK(c3d_points(&f, xyz, err, sizeof err) == 0 && fabsf(xyz[3] - 1.0f) < 1e-6f && fabsf(xyz[5] - 3.0f) < 1e-6f);
    CHECK(isnan(xyz[6]) && isnan(xyz[8])); /* frame 3: residual -1, not seen */
    TEST_CASE("a C3D built here: its TYPE 2 plate (-2 N per count, up), the moment moved from the transducer to the surface");
    memset(&o, 0, sizeof o);
    memset(&r, 0, sizeof r);
    o.forward = 2; /* lab +y forward: with +z up the bus frame is the lab's */
    CHECK(c3d_read_plates(&f, &o, &r, err, sizeof err) == 0 && io_import_finish(&r, &o, err, sizeof err) == 0);
    /* plate z is down (corners: x = c1 - c2 = +x, y = c1 - c4 = +y ... z = x cross y = +z here, so z up) */
    CHECK(r.n == 8 && fabs(r.ch[IO_FZ][5] - 1000.0) < 1e-9 && fabs(r.ch[IO_FX][3] - 1.5) < 1e-9);
    /* ORIGIN z = -40 mm: Mx_c = Mx_o - (r x F)_x = 0 - (0 * Fz - (-0.04) Fy) = 0 (Fy = 0); My_c = 0 - (-0.04 Fx - 0) */
    CHECK(fabs(r.ch[IO_MY][3] - 0.04 * 1.5) < 1e-9);
    io_recording_free(&r);
    c3d_close(&f);
    TEST_CASE("every prefix of that file (0 .. all but one byte) is refused with a byte offset, none crashes");
    for (cut = 0; cut < n; cut += (cut < 1700 ? 1 : 7)) {
        if (c3d_open_buffer(file, cut, "cut", &f, err, sizeof err) == 0) {
            all_refused = 0;
            c3d_close(&f);
        } else if (strstr(err, "byte offset") == NULL) {
            all_located = 0;
        }
    }
    CHECK(all_refused && all_located);
}

static void test_axes(void)
{
    io_axes a = { 1, 3 };
    double in[3] = { 1.0, 2.0, 3.0 };
    double out[3];
    TEST_CASE("axes: lab +x forward, +z up -> bus (x = forward x up = -y, y = x, z = z); OpenSim +x, +y -> z right");
    io_axes_apply(&a, in, out);
    CHECK(out[0] == -2.0 && out[1] == 1.0 && out[2] == 3.0);
    a.up = 2;
    io_axes_apply(&a, in, out);
    CHECK(out[0] == 3.0 && out[1] == 1.0 && out[2] == 2.0);
    a.forward = 2;
    CHECK(io_axes_check(&a) != 0 && io_axis_parse("-y") == -2 && io_axis_parse("Z") == 3 && io_axis_parse("w") == 0);
}

static void test_text_and_storage(void)
{
    static text_table t;
    const char *path = tpath("test_io.txt");
    char err[640];
    FILE *f = fopen(path, "wb");
    if (f == NULL) {
        CHECK_MSG(0, "cannot write %s", path);
        return;
    }
    static const char *const labels[2] = { "time", "x" };
    double rows[6] = { 0.0, 1.0, 0.1, 2.0, 0.1, 3.0 };
    io_table tab = { "t", 2, labels, 3, rows, 0 };
    TEST_CASE("text table: CRLF and a header; the bad field reported at its own line and column");
    fputs("a,b\r\n1,2\r\n\r\n3,4\r\n", f);
    fclose(f);
    CHECK(text_table_read(path, &t, err, sizeof err) == 0 && t.n_rows == 2 && t.n_cols == 2 && t.line[1] == 4);
    CHECK(t.v[3] == 4.0 && text_table_col(&t, "B") == 1);
    text_table_free(&t);
    f = fopen(path, "wb");
    fputs("a\tb\r\n1\t2\r\n3\tx\r\n", f);
    fclose(f);
    CHECK(text_table_read(path, &t, err, sizeof err) != 0 && strstr(err, "1 bad row") != NULL);
    text_table_free(&t);
    TEST_CASE("storage: a time that does not increase, or a NaN, is refused and nothing is written");
    CHECK(io_write_mot(tpath("test_io.mot"), &tab, err, sizeof err) != 0 && strstr(err, "row 3") != NULL);
    rows[4] = 0.2;
    rows[5] = NAN;
    CHECK(io_write_csv(tpath("test_io.csv"), &tab, err, sizeof err) != 0 && strstr(err, "not a number") != NULL);
    rows[5] = 3.0;
    CHECK(io_write_mot(tpath("test_io.mot"), &tab, err, sizeof err) == 0);
}

static void test_body_weight_and_trial(void)
{
    io_recording r;
    io_body_weight bw;
    io_trial_result res;
    char err[640];
    long k;
    FILE *f;
    char line[256];
    long sat_lines = 0;
    TEST_CASE("body weight: the quiet standing (700 N +- 2 N) found, a landing (4000 N peak) not taken for it");
    memset(&r, 0, sizeof r);
    CHECK(io_recording_alloc(&r, 3000) == 0);
    r.rate_hz = 1000.0;
    snprintf(r.source, sizeof r.source, "made here");
    for (k = 0; k < 3000; ++k) {
        double t = (double)k / 1000.0;
        r.ch[IO_FZ][k] = k < 1000 ? 0.0 : k < 1300 ? 4000.0 * sin(M_PI * (t - 1.0) / 0.3) + 700.0 * (t - 1.0) / 0.3
                                                   : 700.0 + 2.0 * sin(40.0 * t);
        r.have[IO_FZ] = 1;
    }
    r.ch[IO_FZ][1100] = 20000.0; /* beyond the bus's int16 x 0.5 N */
    io_body_weight_find(&r, &bw);
    CHECK(bw.found && fabs(bw.weight_n - 700.0) < 1.0 && bw.from_s >= 1.3);
    TEST_CASE("trial writer: 1 kHz log with plate frames only; a value beyond the bus range clamped and counted");
    CHECK(io_trial_write(&r, tpath("test_io.log"), NULL, &res, err, sizeof err) == 0);
    CHECK(res.samples == 3000 && res.frames == 6000 && res.saturated == 1 && res.trigger_t_us == IO_T0_US + 1001000);
    f = fopen(tpath("test_io.log"), "r");
    while (f != NULL && fgets(line, sizeof line, f) != NULL) {
        /* FP_FORCE with status byte bit 0 (saturated) set: the last byte's low bit */
        size_t len = strlen(line);
        if (strstr(line, " 100#") != NULL && len > 2 && (strtol(line + len - 3, NULL, 16) & 1)) {
            sat_lines++;
        }
    }
    if (f != NULL) {
        fclose(f);
    }
    CHECK(sat_lines == 1);
    io_recording_free(&r);
}

int main(void)
{
    (void)check_rand_uniform;
    test_floats();
    test_c3d_memory();
    test_axes();
    test_text_and_storage();
    test_body_weight_and_trial();
    return test_summary("test_io");
}
