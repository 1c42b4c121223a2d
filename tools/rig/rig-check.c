/*
 * rig-check.c — read the rig's output frames back from candump -l logs
 * (candump's own, the rig's recorder, or `landing rig --pred-out`) for the
 * shell tests.
 *
 *   rig-check compare A.log B.log
 *       the PRED_GRF / PRED_FORECAST / PRED_INTERNAL frames of A and B, in
 *       order: same count, same id, length and bytes, and the same decoded
 *       raw values (rig_decode); exit 0 if all equal, 1 otherwise
 *   rig-check stats LOG
 *       key=value lines: frame counts, landings (runs of PRED_GRF with
 *       consecutive seq), each landing's length and peak predicted Fz, the
 *       OR of the PRED_GRF flags, frames flagged held / overflow, the
 *       RIG_STATUS error bits (OR), states seen and the largest counters,
 *       and the forecasts published in each landing
 *   rig-check accuracy LOG
 *       the first landing's PRED_GRF against what the plate measured, both
 *       from the frames themselves (measured = predicted + the frame's
 *       "measured - predicted"): key=value lines samples, rms_n, rms_pct
 *       (of the measured peak), the predicted and measured peaks and their
 *       landing sample (ms after the trigger), peak_err_pct, peak_dt_ms,
 *       min_pred_n
 *
 *   rig-check bus
 *       the bus table of hal/rig_bus.c as CSV (message, signal, start bit,
 *       length, byte order, sign, scale, offset, unit): what
 *       tests/sh/interop.sh checks cantools' reading of the DBC against
 *   rig-check decode LOG
 *       every frame of LOG on the bus decoded by rig_decode, one CSV line a
 *       frame: line, id, then each signal's physical value
 *
 * Other frames (the sensor frames candump also saw) are ignored by
 * compare and stats.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/candump_log.h"
#include "hal/rig_bus.h"

#define MAX_LANDINGS 64

typedef struct out_frames {
    hal_can_frame *f;
    long n;
    long cap;
    long bad_lines;
} out_frames;

static int is_pred(uint32_t id)
{
    return id == RIG_ID_PRED_GRF || id == RIG_ID_PRED_FORECAST || id == RIG_ID_PRED_INTERNAL;
}

static int read_log(const char *path, out_frames *o, int status_too)
{
    FILE *fp = fopen(path, "r");
    candump_reader rd;
    candump_entry e;
    memset(o, 0, sizeof *o);
    if (fp == NULL) {
        perror(path);
        return 0;
    }
    candump_reader_init(&rd, fp);
    while (candump_reader_next(&rd, &e) == 1) {
        if (e.kind == CANDUMP_BAD) {
            o->bad_lines++;
            fprintf(stderr, "%s:%ld: %s\n", path, rd.line_no, e.error);
            continue;
        }
        if (e.kind != CANDUMP_FRAME || (e.frame.flags & (HAL_CAN_FLAG_ERR | HAL_CAN_FLAG_EFF))) {
            continue;
        }
        if (!is_pred(e.frame.id) && !(status_too && e.frame.id == RIG_ID_RIG_STATUS)) {
            continue;
        }
        if (o->n == o->cap) {
            long cap = o->cap ? 2 * o->cap : 4096;
            hal_can_frame *p = realloc(o->f, (size_t)cap * sizeof *p);
            if (p == NULL) {
                fclose(fp);
                return 0;
            }
            o->f = p;
            o->cap = cap;
        }
        o->f[o->n++] = e.frame;
    }
    fclose(fp);
    return 1;
}

static int compare(const char *a_path, const char *b_path)
{
    out_frames a;
    out_frames b;
    long i;
    long diffs = 0;
    long n;
    if (!read_log(a_path, &a, 0) || !read_log(b_path, &b, 0)) {
        return 2;
    }
    n = a.n < b.n ? a.n : b.n;
    for (i = 0; i < n; ++i) {
        rig_msg ma;
        rig_msg mb;
        int same = a.f[i].id == b.f[i].id && a.f[i].len == b.f[i].len &&
                   memcmp(a.f[i].data, b.f[i].data, a.f[i].len) == 0;
        if (same && (rig_decode(&a.f[i], &ma) != RIG_OK || rig_decode(&b.f[i], &mb) != RIG_OK ||
                     memcmp(ma.raw, mb.raw, sizeof ma.raw) != 0)) {
            same = 0;
        }
        if (!same) {
            if (diffs < 5) {
                char ta[64];
                char tb[64];
                candump_format_frame(ta, sizeof ta, &a.f[i]);
                candump_format_frame(tb, sizeof tb, &b.f[i]);
                printf("  prediction frame %ld differs: %s vs %s\n", i + 1, ta, tb);
            }
            diffs++;
        }
    }
    for (i = n; i < a.n + b.n - n && i < n + 3; ++i) { /* the first frames only one of them has */
        const out_frames *longer = a.n > b.n ? &a : &b;
        char t[64];
        candump_format_frame(t, sizeof t, &longer->f[i]);
        printf("  prediction frame %ld only in %s: %s at %.6f s\n", i + 1, a.n > b.n ? a_path : b_path, t,
               (double)longer->f[i].t_us / 1e6);
    }
    printf("compare: %ld prediction frames in %s, %ld in %s; %ld of the first %ld differ; %ld unreadable lines\n",
           a.n, a_path, b.n, b_path, diffs, n, a.bad_lines + b.bad_lines);
    free(a.f);
    free(b.f);
    return (a.n == b.n && diffs == 0 && a.n > 0 && a.bad_lines + b.bad_lines == 0) ? 0 : 1;
}

/* what `stats` counts over the rig's output frames */
typedef struct out_stats {
    long n_grf, n_fc, n_int, n_status;
    long held, ovf;
    unsigned flags_or, status_bits, states;
    long max_dropped, max_gaps, max_arith;
    int landings;             /* runs of consecutive PRED_GRF seq */
    long len[MAX_LANDINGS];
    double peak[MAX_LANDINGS];
    int last_seq;
} out_stats;

static void count_status(out_stats *t, const rig_msg *m)
{
    t->n_status++;
    t->states |= 1u << (unsigned)(m->raw[0] & 7);
    t->status_bits |= (unsigned)m->raw[1];
    if (m->raw[2] > t->max_dropped) {
        t->max_dropped = (long)m->raw[2];
    }
    if (m->raw[3] > t->max_gaps) {
        t->max_gaps = (long)m->raw[3];
    }
    if (m->raw[4] > t->max_arith) {
        t->max_arith = (long)m->raw[4];
    }
}

/* a PRED_GRF: its flags, and which landing it belongs to (a break in seq starts the next) */
static void count_grf(out_stats *t, const rig_msg *m)
{
    int seq = (int)m->raw[RIG_SIG_OUT_SEQ];
    unsigned fl = 0;
    double fz = rig_phys(m, RIG_SIG_OUT0);
    int b;
    for (b = 0; b < 5; ++b) {
        fl |= (unsigned)m->raw[RIG_SIG_FLAG_RUNNING + b] << b;
    }
    t->flags_or |= fl;
    t->held += (fl & 4u) != 0;
    t->ovf += (fl & 2u) != 0;
    t->n_grf++;
    if (t->last_seq < 0 || seq != (t->last_seq + 1) % 256) {
        if (t->landings < MAX_LANDINGS) {
            t->peak[t->landings] = fz;
        }
        t->landings++;
    }
    if (t->landings <= MAX_LANDINGS) {
        t->len[t->landings - 1]++;
        if (fz > t->peak[t->landings - 1]) {
            t->peak[t->landings - 1] = fz;
        }
    }
    t->last_seq = seq;
}

static void count_forecast(out_stats *t, const rig_msg *m)
{
    t->n_fc++;
    if (t->landings >= 1 && t->landings <= MAX_LANDINGS) {
        printf("forecast.%d=%.1f@%.1fms,%.1fNm,valid=%d,risk=%d\n", t->landings, rig_phys(m, RIG_SIG_OUT0),
               rig_phys(m, RIG_SIG_OUT1), rig_phys(m, RIG_SIG_OUT2), (int)m->raw[RIG_SIG_FLAG_FORECAST_VALID],
               (int)m->raw[RIG_SIG_FLAG_RISK]);
    }
}

static void print_stats(const out_stats *t, long bad_lines)
{
    int l;
    printf("pred_grf=%ld\npred_internal=%ld\npred_forecast=%ld\nrig_status=%ld\n", t->n_grf, t->n_int, t->n_fc,
           t->n_status);
    printf("landings=%d\nlanding_lengths=", t->landings);
    for (l = 0; l < t->landings && l < MAX_LANDINGS; ++l) {
        printf("%s%ld", l ? "," : "", t->len[l]);
    }
    printf("\npeak_fz=");
    for (l = 0; l < t->landings && l < MAX_LANDINGS; ++l) {
        printf("%s%.1f", l ? "," : "", t->peak[l]);
    }
    printf("\ngrf_flags_or=0x%02x\nheld_frames=%ld\noverflow_frames=%ld\n", t->flags_or, t->held, t->ovf);
    printf("status_bits_or=0x%02x\nstatus_states=0x%02x\nstatus_max_dropped=%ld\nstatus_max_gaps=%ld\n"
           "status_max_arith=%ld\nbad_lines=%ld\n",
           t->status_bits, t->states, t->max_dropped, t->max_gaps, t->max_arith, bad_lines);
}

static int stats(const char *path)
{
    static out_stats t;
    out_frames o;
    long i;
    if (!read_log(path, &o, 1)) {
        return 2;
    }
    memset(&t, 0, sizeof t);
    t.last_seq = -1;
    for (i = 0; i < o.n; ++i) {
        rig_msg m;
        if (rig_decode(&o.f[i], &m) != RIG_OK) {
            printf("undecodable=%ld\n", i + 1);
        } else if (m.msg->id == RIG_ID_RIG_STATUS) {
            count_status(&t, &m);
        } else if (m.msg->id == RIG_ID_PRED_GRF) {
            count_grf(&t, &m);
        } else if (m.msg->id == RIG_ID_PRED_FORECAST) {
            count_forecast(&t, &m);
        } else {
            t.n_int++;
        }
    }
    print_stats(&t, o.bad_lines);
    free(o.f);
    return o.bad_lines == 0 ? 0 : 1;
}

static int16_t raw16(const hal_can_frame *f, int off)
{
    return (int16_t)(uint16_t)(f->data[off] | (f->data[off + 1] << 8));
}

static int accuracy(const char *path)
{
    out_frames o;
    double sum2 = 0.0;
    double pk_pred = -1e30;
    double pk_meas = -1e30;
    double min_pred = 1e30;
    long at_pred = -1;
    long at_meas = -1;
    long j = 0;
    long i;
    int last_seq = -1;
    if (!read_log(path, &o, 0)) {
        return 2;
    }
    for (i = 0; i < o.n; ++i) {
        const hal_can_frame *f = &o.f[i];
        double pred;
        double meas;
        if (f->id != RIG_ID_PRED_GRF) {
            continue;
        }
        if (last_seq >= 0 && f->data[6] != (uint8_t)(last_seq + 1)) {
            break; /* the first landing only: its PRED_GRF have consecutive seq */
        }
        last_seq = f->data[6];
        pred = raw16(f, 0) * 0.5;            /* docs/RIG-BUS.md: 0.5 N per count */
        meas = pred + raw16(f, 4) * 0.5;     /* measured - predicted */
        sum2 += (meas - pred) * (meas - pred);
        if (pred > pk_pred) {
            pk_pred = pred;
            at_pred = j;
        }
        if (meas > pk_meas) {
            pk_meas = meas;
            at_meas = j;
        }
        if (pred < min_pred) {
            min_pred = pred;
        }
        j++;
    }
    free(o.f);
    if (j == 0 || !(pk_meas > 0.0)) {
        fprintf(stderr, "%s: no landing with a measured peak\n", path);
        return 1;
    }
    printf("samples=%ld\nrms_n=%.2f\nrms_pct=%.3f\npeak_pred_n=%.1f\npeak_pred_ms=%ld\npeak_meas_n=%.1f\n"
           "peak_meas_ms=%ld\npeak_err_pct=%.3f\npeak_dt_ms=%ld\nmin_pred_n=%.1f\n",
           j, sqrt(sum2 / (double)j), 100.0 * sqrt(sum2 / (double)j) / pk_meas, pk_pred, at_pred, pk_meas, at_meas,
           100.0 * (pk_pred - pk_meas) / pk_meas, at_pred - at_meas, min_pred);
    return 0;
}

static int bus_table(void)
{
    int i;
    int k;
    printf("message,id,dlc,signal,start_bit,length,little_endian,signed,scale,offset,unit\n");
    for (i = 0; i < rig_n_messages; ++i) {
        const rig_message *m = &rig_messages[i];
        for (k = 0; k < m->n_signals; ++k) {
            const rig_signal *g = &m->signals[k];
            printf("%s,%u,%u,%s,%u,%u,%u,%u,%.17g,%.17g,%s\n", m->name, (unsigned)m->id, (unsigned)m->dlc, g->name,
                   (unsigned)g->start_bit, (unsigned)g->length, (unsigned)g->little_endian, (unsigned)g->is_signed,
                   g->scale, g->offset, g->unit);
        }
    }
    return 0;
}

static int decode_log(const char *path)
{
    FILE *fp = fopen(path, "r");
    candump_reader rd;
    candump_entry e;
    if (fp == NULL) {
        perror(path);
        return 1;
    }
    candump_reader_init(&rd, fp);
    while (candump_reader_next(&rd, &e) == 1) {
        rig_msg m;
        int k;
        if (e.kind != CANDUMP_FRAME || rig_decode(&e.frame, &m) != RIG_OK) {
            continue;
        }
        printf("%ld,%u", rd.line_no, (unsigned)e.frame.id);
        for (k = 0; k < m.msg->n_signals; ++k) {
            printf(",%.17g", rig_phys(&m, k));
        }
        printf("\n");
    }
    fclose(fp);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "bus") == 0) {
        return bus_table();
    }
    if (argc == 3 && strcmp(argv[1], "decode") == 0) {
        return decode_log(argv[2]);
    }
    if (argc == 4 && strcmp(argv[1], "compare") == 0) {
        return compare(argv[2], argv[3]);
    }
    if (argc == 3 && strcmp(argv[1], "stats") == 0) {
        return stats(argv[2]);
    }
    if (argc == 3 && strcmp(argv[1], "accuracy") == 0) {
        return accuracy(argv[2]);
    }
    fprintf(stderr, "usage: rig-check compare A.log B.log | rig-check stats LOG | rig-check accuracy LOG | rig-check bus |"
                    " rig-check decode LOG\n");
    return 2;
}
