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
    seq_timeline_init(&sa->tl, sa->cfg.period_us);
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

static int64_t judged_t(const hal_can_frame *f)
{
    return f->mono_us != 0 ? f->mono_us : f->t_us;
}

/* the frame's channels and status bits into its (open) sample */
static void merge(sample_asm *sa, rig_sample *s, int part, const rig_msg *m)
{
    int c;
    sa->stats.merged++;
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
}

/* the parts the stream carries (EMG expected from its first frame on) */
static void note_part(sample_asm *sa, int part, int64_t index)
{
    if (((1u << part) & EMG_PARTS) != 0 && (sa->seen_parts & EMG_PARTS) == 0) {
        sa->stats.emg_first_index = index;
    }
    sa->seen_parts |= (uint8_t)(1u << part);
}

/* A frame whose sample is index: late, duplicate, out of order or new.
 * time_ok: its time may anchor the timeline (else it is estimated). */
static void place(sample_asm *sa, const rig_msg *m, const hal_can_frame *f, long line, int64_t index, int time_ok)
{
    int part = part_of(f->id);
    unsigned seq = (unsigned)m->raw[RIG_SIG_SEQ];
    int64_t t_judged = judged_t(f);
    rig_sample *s;
    note_part(sa, part, index);
    if (!time_ok) {
        t_judged = sa->tl.newest_t_us > 0 ? sa->tl.newest_t_us + (index - sa->tl.newest) * sa->cfg.period_us : 0;
    }
    if (index < sa->next_out) {
        int64_t h = index % SAMPLE_HISTORY;
        if (index >= 0 && sa->history_index[h] == index && (sa->history_parts[h] & (1u << part))) {
            sa->stats.duplicates++;
            report(sa, HAL_ISSUE_DUPLICATE, line, f->id, (int)seq, index, 1, "sample already emitted");
        } else {
            sa->stats.late++;
            report(sa, HAL_ISSUE_LATE, line, f->id, (int)seq, index, 1, "sample already emitted");
        }
        return;
    }
    if (index >= sa->next_out + sa->cfg.window) {
        advance_to(sa, index - sa->cfg.window + 1);
        emit_ready(sa);
    }
    seq_timeline_placed(&sa->tl, index, judged_t(f), time_ok);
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
        s->mono_us = t_judged;
        s->line = line;
    }
    if (s->parts & (1u << part)) {
        sa->stats.duplicates++;
        report(sa, HAL_ISSUE_DUPLICATE, line, f->id, (int)seq, index, 1, "first frame kept");
        return;
    }
    merge(sa, s, part, m);
    emit_ready(sa);
}

static void report_back(sample_asm *sa, const sample_held *h)
{
    char detail[96];
    if (h->v.back_us <= 0) {
        return;
    }
    sa->stats.time_backwards++;
    snprintf(detail, sizeof detail, "stamped %.6f s earlier than the frame before it", (double)h->v.back_us * 1e-6);
    report(sa, HAL_ISSUE_TIME_BACKWARDS, h->line, h->f.id, (int)h->v.seq, -1, 1, detail);
}

/* A held frame judged alone: the frames after it kept to the old
 * timeline. t_next, next_index: the time and the sample of the frame that
 * showed it (0 and INT64_MIN: none). */
static void take_alone(sample_asm *sa, const sample_held *h, int64_t t_next, int64_t next_index)
{
    seq_view v;
    char detail[128];
    seq_judge(&sa->tl, h->v.seq, h->v.t_us, &v);
    if (v.a_step > SEQ_TOL_PERIODS && next_index != INT64_MIN && next_index < v.a_index) {
        /* its seq is ahead of its time and of the frame after it: in a stream that
         * keeps its order that is a corrupt seq. (Ahead of its time alone is not:
         * a sender whose pace varies bunches frames early, as in the vcan guest.) */
        sa->stats.discarded++;
        snprintf(detail, sizeof detail, "seq %u is %lld samples ahead of its time and of the frame after it: "
                 "frame discarded", h->v.seq, (long long)v.a_step);
        report(sa, HAL_ISSUE_SEQ_JUMP, h->line, h->f.id, (int)h->v.seq, v.a_index, 1, detail);
        return;
    }
    if (h->v.t_us > 0 && t_next > 0 &&
        (h->v.t_us - t_next > SEQ_TOL_PERIODS * sa->cfg.period_us ||
         t_next - h->v.t_us > SEQ_TOL_PERIODS * sa->cfg.period_us)) {
        sa->stats.time_jumps++;
        snprintf(detail, sizeof detail, "stamped %+.6f s from the frame after it: its seq kept, its time not used",
                 (double)(h->v.t_us - t_next) * 1e-6);
        report(sa, HAL_ISSUE_TIME_JUMP, h->line, h->f.id, (int)h->v.seq, v.a_index, 1, detail);
    } else {
        report_back(sa, h);
    }
    place(sa, &h->m, &h->f, h->line, v.a_index, 0);
}

/* The held frames were not a change of the timeline. One frame alone is
 * judged alone (a bad stamp, a corrupt seq). Several are data of their own
 * samples that the sender bunched or delayed (a burst from a sender whose
 * pace varies: seen in the vcan guest under load, where judging each alone
 * discarded good frames): taken by seq, their times not used, one stall. */
static void release_alone(sample_asm *sa, int64_t t_next, int64_t next_index)
{
    int i;
    int n = sa->n_held;
    sa->n_held = 0;
    if (n == 1) {
        take_alone(sa, &sa->held[0], t_next, next_index);
        return;
    }
    if (n > 1) {
        sa->stats.stalls++;
    }
    for (i = 0; i < n; ++i) {
        seq_view v;
        seq_judge(&sa->tl, sa->held[i].v.seq, sa->held[i].v.t_us, &v);
        report_back(sa, &sa->held[i]);
        place(sa, &sa->held[i].m, &sa->held[i].f, sa->held[i].line, v.a_index, 0);
    }
}

/* what a confirmed change of the timeline at h was, reported */
static void report_change(sample_asm *sa, const sample_held *h, seq_decision d, int64_t index)
{
    char detail[160];
    if (d == SEQ_RESTARTED) {
        sa->stats.seq_restarts++;
        snprintf(detail, sizeof detail, "seq went from %u to %u with the time going on (%+lld ms): "
                 "re-synchronised, this is sample %lld", (unsigned)(sa->tl.newest & 0xFF), h->v.seq,
                 (long long)(h->v.have_t ? h->v.e : 1), (long long)index);
        report(sa, HAL_ISSUE_SEQ_RESTART, h->line, h->f.id, (int)h->v.seq, index, 1, detail);
    } else if (d == SEQ_TIME_STEP && h->v.a_step > SEQ_TOL_PERIODS && h->v.e < 128) {
        /* seq jumped forward: lost samples, reported as a gap when they are passed */
    } else if (d == SEQ_TIME_STEP && h->v.e > h->v.a_step && h->v.e - h->v.a_step < 128) {
        sa->stats.stalls++; /* late on the wire, then a burst: seq says which samples they are */
    } else if (d == SEQ_TIME_STEP) {
        int64_t step_us = h->v.t_us - (sa->tl.newest_t_us + h->v.a_step * sa->cfg.period_us);
        sa->stats.time_jumps++;
        snprintf(detail, sizeof detail, "the frames' time stepped %+.6f s while seq went on: time base re-anchored",
                 (double)step_us * 1e-6);
        report(sa, HAL_ISSUE_TIME_JUMP, h->line, h->f.id, (int)h->v.seq, index, 1, detail);
    }
}

/* Whether the frames held after the first came as a burst: the samples they
 * span arrived in less than a quarter of their periods (a sender catching up
 * after a stall; a node back from a silence sends at its own pace). */
static int held_burst(const sample_asm *sa)
{
    const sample_held *first = &sa->held[1];
    const sample_held *last = &sa->held[sa->n_held - 1];
    int64_t span_samples = last->v.a_index - first->v.a_index;
    if (sa->n_held < 3 || first->v.t_us == 0 || last->v.t_us == 0 || span_samples < 1) {
        return 0;
    }
    return (last->v.t_us - first->v.t_us) * 4 < span_samples * sa->tl.period_us;
}

/* A frame of a later sample agreed with the held ones: the timeline changed at the first. */
static void confirm(sample_asm *sa)
{
    int64_t index = 0;
    int n = sa->n_held;
    int i;
    seq_decision d = seq_decide(&sa->tl, &sa->held[0].v, &index);
    if (d == SEQ_OUTAGE && sa->held[0].v.a_step >= 0 && sa->held[0].v.a_step <= SEQ_TOL_PERIODS && held_burst(sa)) {
        /* seq went on and the frames after it catch up in a burst: the sender
         * stalled (measured in the vcan guest: ~256 periods mid-sample), it did
         * not lose 256 samples whose seq happens to agree modulo 256 */
        d = SEQ_TIME_STEP;
        index = sa->held[0].v.a_index;
    }
    sa->n_held = 0;
    report_change(sa, &sa->held[0], d, index);
    if (d == SEQ_RESTARTED) {
        seq_resync(&sa->tl, sa->held[0].v.seq, index);
    }
    place(sa, &sa->held[0].m, &sa->held[0].f, sa->held[0].line, index, 1);
    for (i = 1; i < n; ++i) {
        seq_view v;
        seq_judge(&sa->tl, sa->held[i].v.seq, sa->held[i].v.t_us, &v);
        place(sa, &sa->held[i].m, &sa->held[i].f, sa->held[i].line, v.a_index, 1);
    }
}

static void hold(sample_asm *sa, const rig_msg *m, const hal_can_frame *f, long line, const seq_view *v)
{
    sample_held *h = &sa->held[sa->n_held++];
    h->m = *m;
    h->f = *f;
    h->line = line;
    h->v = *v;
}

void sample_asm_dropped(sample_asm *sa, uint64_t frames)
{
    release_alone(sa, 0, INT64_MIN); /* held frames came before the loss */
    sa->dropped_pending += frames;
}

/* The first frame after frames were dropped: its sample is the one with its
 * seq nearest to what the count of lost frames says (4 a sample). */
static void take_after_drops(sample_asm *sa, const rig_msg *m, const hal_can_frame *f, long line, const seq_view *v)
{
    int64_t lost = (int64_t)((sa->dropped_pending + 3) / 4);
    int64_t want = sa->tl.newest + (lost > 0 ? lost : 0);
    int64_t index = v->a_index;
    sa->dropped_pending = 0;
    while (index + 128 <= want) {
        index += 256;
    }
    while (index - 128 > want) {
        index -= 256;
    }
    place(sa, m, f, line, index, 1);
}

/* one sensor frame after the first */
static void take(sample_asm *sa, const rig_msg *m, const hal_can_frame *f, long line)
{
    unsigned seq = (unsigned)m->raw[RIG_SIG_SEQ];
    int64_t t = judged_t(f);
    seq_view v;
    seq_judge(&sa->tl, seq, t, &v);
    seq_timeline_saw(&sa->tl, t);
    if (sa->dropped_pending > 0 && sa->n_held == 0) {
        take_after_drops(sa, m, f, line, &v);
        return;
    }
    if (sa->n_held > 0) {
        int64_t after_first = 0;
        int64_t after_last;
        if (!v.consistent && sa->n_held < SAMPLE_HOLD_MAX &&
            seq_follows(&sa->tl, &sa->held[sa->n_held - 1].v, seq, t, &after_last)) {
            (void)seq_follows(&sa->tl, &sa->held[0].v, seq, t, &after_first);
            hold(sa, m, f, line, &v);
            if (after_first >= SEQ_CONFIRM_SAMPLES) {
                confirm(sa);
            }
            return;
        }
        /* this frame keeps to the old timeline: the held ones were alone, and their
         * stamps can be judged against its; if it agrees with neither, only seq can say */
        release_alone(sa, v.consistent ? t : 0, v.consistent ? v.a_index : INT64_MIN);
        seq_judge(&sa->tl, seq, t, &v);
    }
    if (v.consistent) {
        sample_held h;
        memset(&h, 0, sizeof h);
        h.f = *f;
        h.line = line;
        h.v = v;
        report_back(sa, &h);
        place(sa, m, f, line, v.a_index, 1);
    } else {
        hold(sa, m, f, line, &v);
    }
}

int sample_asm_push(sample_asm *sa, const rig_msg *m, const hal_can_frame *f, long line)
{
    int part = part_of(f->id);
    unsigned seq;
    if (part < 0 || m->msg == NULL) {
        return 0;
    }
    seq = (unsigned)m->raw[RIG_SIG_SEQ];
    sa->stats.frames++;
    if (!sa->started) {
        sa->started = 1;
        sa->dropped_pending = 0; /* losses before the first frame: it starts the count */
        seq_timeline_start(&sa->tl, seq, judged_t(f));
        sa->next_out = (int64_t)seq;
        sa->newest = (int64_t)seq;
        sa->newest_t_us = f->t_us;
        sa->first_index = (int64_t)seq;
        place(sa, m, f, line, (int64_t)seq, 1);
        return 1;
    }
    take(sa, m, f, line);
    return 1;
}

void sample_asm_flush(sample_asm *sa)
{
    release_alone(sa, 0, INT64_MIN);
    if (sa->started) {
        advance_to(sa, sa->newest + 1);
        report_gap(sa);
    }
}
