/*
 * sample_asm.c — see sample_asm.h.
 */
#include "sample_asm.h"

#include <string.h>

const char *const rig_emg_names[RIG_N_EMG] = {
    "gastrocnemius", "tibialis_anterior", "biceps_femoris", "vastus_lateralis", "rectus_femoris", "gluteus_maximus",
};

static int part_of(uint32_t id)
{
    switch (id) {
    case RIG_ID_FP_FORCE: return PART_FP_FORCE;
    case RIG_ID_FP_MOMENT: return PART_FP_MOMENT;
    case RIG_ID_EMG_A: return PART_EMG_A;
    case RIG_ID_EMG_B: return PART_EMG_B;
    default: return -1;
    }
}

void sample_asm_init(sample_asm *sa, const sample_asm_config *cfg, hal_issues *issues, rig_sample_fn on_sample,
                     void *ctx)
{
    int i;
    memset(sa, 0, sizeof *sa);
    sa->cfg.window = 8;
    sa->cfg.period_us = 1000;
    if (cfg != NULL) {
        if (cfg->window >= 1 && cfg->window <= SAMPLE_ASM_MAX_WINDOW) {
            sa->cfg.window = cfg->window;
        }
        if (cfg->period_us > 0) {
            sa->cfg.period_us = cfg->period_us;
        }
    }
    for (i = 0; i < SAMPLE_HISTORY; ++i) {
        sa->history_index[i] = -1;
    }
    for (i = 0; i < SAMPLE_ASM_MAX_WINDOW; ++i) {
        sa->slots[i].index = -1;
    }
    sa->stats.emg_first_index = -1;
    sa->issues = issues;
    sa->on_sample = on_sample;
    sa->ctx = ctx;
}

static void report(sample_asm *sa, hal_issue_kind k, long line, int64_t id, int seq, int64_t sample,
                   uint64_t amount, const char *detail)
{
    if (sa->issues != NULL) {
        hal_report(sa->issues, k, line, id, seq, sample, amount, detail);
    }
}

static rig_sample *slot_for(sample_asm *sa, int64_t index)
{
    return &sa->slots[index % sa->cfg.window];
}

static int occupied(sample_asm *sa, int64_t index)
{
    rig_sample *s = slot_for(sa, index);
    return s->index == index && s->parts != 0;
}

static void report_gap(sample_asm *sa)
{
    char detail[96];
    if (sa->gap_len == 0) {
        return;
    }
    sa->stats.gap_events++;
    snprintf(detail, sizeof detail, "no frames for samples %lld..%lld", (long long)sa->gap_start,
             (long long)(sa->gap_start + sa->gap_len - 1));
    report(sa, HAL_ISSUE_SEQ_GAP, 0, -1, (int)(sa->gap_start % 256), sa->gap_start, (uint64_t)sa->gap_len, detail);
    sa->gap_len = 0;
}

#define PLATE_PARTS ((1u << PART_FP_FORCE) | (1u << PART_FP_MOMENT))
#define EMG_PARTS ((1u << PART_EMG_A) | (1u << PART_EMG_B))

unsigned sample_asm_expected(const sample_asm *sa)
{
    return PLATE_PARTS | (sa->seen_parts & EMG_PARTS);
}

/* Whether the stream's set of parts is known: `window` samples seen. */
static int parts_settled(const sample_asm *sa)
{
    return sa->newest - sa->first_index >= sa->cfg.window;
}

static void finish(sample_asm *sa, rig_sample *s)
{
    static const char *const part_names[N_PARTS] = { "FP_FORCE", "FP_MOMENT", "EMG_A", "EMG_B" };
    int p;
    int c;
    report_gap(sa);
    s->missing = (uint8_t)(sample_asm_expected(sa) & ~(unsigned)s->parts);
    for (c = 0; c < 3; ++c) {
        s->force_n[c] = s->raw[PART_FP_FORCE][c] * 0.5;     /* 0.5 N per count (docs/RIG-BUS.md) */
        s->moment_nm[c] = s->raw[PART_FP_MOMENT][c] * 0.1;  /* 0.1 N·m per count */
        s->emg_uv[c] = s->raw[PART_EMG_A][c];               /* 1 µV per count */
        s->emg_uv[3 + c] = s->raw[PART_EMG_B][c];
    }
    sa->stats.samples++;
    if (s->missing == 0) {
        sa->stats.complete++;
        if (!(s->parts & EMG_PARTS)) {
            sa->stats.without_emg++;
        }
    } else {
        char detail[64];
        size_t o = 0;
        sa->stats.incomplete++;
        detail[0] = '\0';
        for (p = 0; p < N_PARTS; ++p) {
            if (s->missing & (1u << p)) {
                int n = snprintf(detail + o, sizeof detail - o, "%s%s", o ? ", " : "missing ", part_names[p]);
                if (n > 0 && (size_t)n < sizeof detail - o) {
                    o += (size_t)n;
                }
            }
        }
        report(sa, HAL_ISSUE_INCOMPLETE, s->line, -1, s->seq, s->index, 1, detail);
    }
    if (s->saturated) {
        sa->stats.saturated++;
        report(sa, HAL_ISSUE_SATURATED, s->line, -1, s->seq, s->index, 1, NULL);
    }
    if (s->lead_off) {
        sa->stats.lead_off++;
        report(sa, HAL_ISSUE_LEAD_OFF, s->line, -1, s->seq, s->index, 1, NULL);
    }
    sa->history_index[s->index % SAMPLE_HISTORY] = s->index;
    sa->history_parts[s->index % SAMPLE_HISTORY] = s->parts;
    if (sa->on_sample != NULL) {
        sa->on_sample(sa->ctx, s);
    }
    s->parts = 0;
    s->index = -1;
}

/* Emit (or count as missing) every sample with index < target. */
static void advance_to(sample_asm *sa, int64_t target)
{
    while (sa->next_out < target) {
        int64_t run_end;
        if (occupied(sa, sa->next_out)) {
            finish(sa, slot_for(sa, sa->next_out));
            sa->next_out++;
            continue;
        }
        /* a run of samples with no frame: open samples only exist inside the window */
        run_end = sa->next_out + 1;
        while (run_end < target && run_end < sa->next_out + sa->cfg.window && !occupied(sa, run_end)) {
            run_end++;
        }
        if (run_end == sa->next_out + sa->cfg.window) {
            run_end = target; /* nothing open beyond the window: the whole stretch is missing */
        }
        /* counted now, reported once per contiguous run (when the run ends) */
        if (sa->gap_len == 0) {
            sa->gap_start = sa->next_out;
        }
        sa->gap_len += run_end - sa->next_out;
        sa->stats.missing += (uint64_t)(run_end - sa->next_out);
        sa->next_out = run_end;
    }
}

/* A sample that can go now: all four frames, or every expected one once
 * the stream's parts are known. */
static int ready(const sample_asm *sa, const rig_sample *s)
{
    unsigned need = sample_asm_expected(sa);
    return s->parts == SAMPLE_ALL_PARTS || (parts_settled(sa) && (s->parts & need) == need);
}

/* Emit complete samples at the head of the window. */
static void emit_ready(sample_asm *sa)
{
    while (occupied(sa, sa->next_out) && ready(sa, slot_for(sa, sa->next_out))) {
        finish(sa, slot_for(sa, sa->next_out));
        sa->next_out++;
    }
}

static int64_t unwrap(sample_asm *sa, unsigned seq, int64_t t_us)
{
    int64_t expected = sa->newest;
    int64_t d;
    if (t_us > 0 && sa->newest_t_us > 0 && t_us > sa->newest_t_us) {
        /* elapsed periods, rounded: resolves seq across outages > 256 samples */
        expected += (t_us - sa->newest_t_us + sa->cfg.period_us / 2) / sa->cfg.period_us;
    }
    d = ((int64_t)seq - (expected % 256) + 256) % 256;
    if (d >= 128) {
        d -= 256;
    }
    return expected + d;
}

/* the parts the stream carries (EMG expected from its first frame on) */
static void note_part(sample_asm *sa, int part, int64_t index)
{
    if (((1u << part) & EMG_PARTS) != 0 && (sa->seen_parts & EMG_PARTS) == 0) {
        sa->stats.emg_first_index = index;
    }
    sa->seen_parts |= (uint8_t)(1u << part);
}

int sample_asm_push(sample_asm *sa, const rig_msg *m, const hal_can_frame *f, long line)
{
    int part = part_of(f->id);
    unsigned seq;
    int64_t index;
    rig_sample *s;
    int c;
    if (part < 0 || m->msg == NULL) {
        return 0;
    }
    seq = (unsigned)m->raw[RIG_SIG_SEQ];
    sa->stats.frames++;
    if (!sa->started) {
        sa->started = 1;
        index = (int64_t)seq;
        sa->next_out = index;
        sa->newest = index;
        sa->newest_t_us = f->t_us;
        sa->first_index = index;
    } else {
        index = unwrap(sa, seq, f->t_us);
    }
    note_part(sa, part, index);
    if (index < sa->next_out) {
        int64_t h = index % SAMPLE_HISTORY;
        if (index >= 0 && sa->history_index[h] == index && (sa->history_parts[h] & (1u << part))) {
            sa->stats.duplicates++;
            report(sa, HAL_ISSUE_DUPLICATE, line, f->id, (int)seq, index, 1, "sample already emitted");
        } else {
            sa->stats.late++;
            report(sa, HAL_ISSUE_LATE, line, f->id, (int)seq, index, 1, "sample already emitted");
        }
        return 1;
    }
    if (index >= sa->next_out + sa->cfg.window) {
        advance_to(sa, index - sa->cfg.window + 1);
        emit_ready(sa);
    }
    if (index < sa->newest) {
        sa->stats.out_of_order++;
        report(sa, HAL_ISSUE_OUT_OF_ORDER, line, f->id, (int)seq, index, 1, NULL);
    } else {
        sa->newest = index;
        if (f->t_us > 0) {
            sa->newest_t_us = f->t_us;
        }
    }
    s = slot_for(sa, index);
    if (s->index != index) {
        memset(s, 0, sizeof *s);
        s->index = index;
        s->seq = (uint8_t)seq;
        s->t_us = f->t_us;
        s->line = line;
    }
    if (s->parts & (1u << part)) {
        sa->stats.duplicates++;
        report(sa, HAL_ISSUE_DUPLICATE, line, f->id, (int)seq, index, 1, "first frame kept");
        return 1;
    }
    s->parts |= (uint8_t)(1u << part);
    for (c = 0; c < 3; ++c) {
        int16_t v = (int16_t)m->raw[RIG_SIG_CH0 + c];
        int bit = (part < PART_EMG_A) ? part * 3 + c : 6 + (part - PART_EMG_A) * 3 + c;
        s->raw[part][c] = v;
        /* full scale: the node's status bit marks the frame; the value marks the channel */
        if (v == INT16_MAX || v == INT16_MIN || (part < PART_EMG_A && m->raw[RIG_SIG_SATURATED])) {
            s->saturated |= (uint16_t)(1u << bit);
        }
        if (part >= PART_EMG_A && m->raw[RIG_SIG_LEADOFF]) {
            s->lead_off |= (uint8_t)(1u << (bit - 6));
        }
    }
    if (part == PART_FP_FORCE) {
        s->plate_trigger = (uint8_t)m->raw[RIG_SIG_TRIGGER];
        s->plate_zeroing = (uint8_t)m->raw[RIG_SIG_ZEROING];
    }
    emit_ready(sa);
    return 1;
}

void sample_asm_flush(sample_asm *sa)
{
    if (sa->started) {
        advance_to(sa, sa->newest + 1);
        report_gap(sa);
    }
}
