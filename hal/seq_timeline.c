/*
 * seq_timeline.c — see seq_timeline.h.
 */
#include "seq_timeline.h"

#include <string.h>

void seq_timeline_init(seq_timeline *tl, int64_t period_us)
{
    memset(tl, 0, sizeof *tl);
    tl->period_us = period_us > 0 ? period_us : 1000;
}

void seq_timeline_start(seq_timeline *tl, unsigned seq, int64_t t_us)
{
    tl->started = 1;
    tl->newest = (int64_t)(seq & 0xFFu);
    tl->newest_t_us = t_us > 0 ? t_us : 0;
    tl->pace_index = tl->newest;
    tl->pace_t_us = tl->newest_t_us;
    tl->prev_t_us = t_us;
}

/* (s - ref) mod 256 as -128..127 */
static int64_t wrap_step(unsigned s, int64_t ref)
{
    int64_t d = ((int64_t)(s & 0xFFu) - (ref & 0xFF) + 256) % 256;
    return d >= 128 ? d - 256 : d;
}

/* dt in periods, rounded to nearest (symmetric for negative dt) */
static int64_t periods(int64_t dt_us, int64_t period_us)
{
    return dt_us >= 0 ? (dt_us + period_us / 2) / period_us : -((-dt_us + period_us / 2) / period_us);
}

static int64_t abs64(int64_t v)
{
    return v < 0 ? -v : v;
}

void seq_judge(const seq_timeline *tl, unsigned seq, int64_t t_us, seq_view *v)
{
    unsigned s = (seq + tl->offset) & 0xFFu;
    memset(v, 0, sizeof *v);
    v->seq = seq & 0xFFu;
    v->t_us = t_us;
    v->a_step = wrap_step(s, tl->newest);
    v->a_index = tl->newest + v->a_step;
    v->have_t = t_us > 0 && tl->newest_t_us > 0;
    if (t_us > 0 && tl->prev_t_us > 0 && t_us < tl->prev_t_us) {
        v->back_us = tl->prev_t_us - t_us;
    }
    if (v->have_t) {
        v->e = periods(t_us - tl->newest_t_us, tl->period_us);
    }
    if (v->have_t && abs64(v->a_step - v->e) <= SEQ_TOL_PERIODS) {
        v->consistent = 1; /* also a frame of an older sample stamped as old: late, by its seq */
    } else if (v->a_step < 0) {
        v->consistent = 0; /* an older seq stamped now: late, or a restart; the next frames tell */
    } else {
        /* forward by seq: with no time, or a time that does not run at real time
         * (it cannot count samples), a gap of a_step - 1 as seq alone says */
        v->consistent = !v->have_t || !tl->trusted;
    }
}

int seq_follows(const seq_timeline *tl, const seq_view *h, unsigned seq, int64_t t_us, int64_t *samples_after)
{
    int64_t ds = wrap_step(seq & 0xFFu, (int64_t)h->seq);
    *samples_after = ds;
    if (ds < 0) {
        return 0;
    }
    if (t_us > 0 && h->t_us > 0) {
        /* the time may run ahead of seq (the sender stalled again), not behind it */
        return periods(t_us - h->t_us, tl->period_us) >= ds - SEQ_TOL_PERIODS;
    }
    return 1;
}

/* the index nearest to newest + e with seq s (mod 256) */
static int64_t nearest_to_time(const seq_timeline *tl, unsigned s, int64_t e)
{
    int64_t b = tl->newest + e;
    return b + wrap_step(s, b);
}

seq_decision seq_decide(const seq_timeline *tl, const seq_view *h, int64_t *index)
{
    unsigned s = (h->seq + tl->offset) & 0xFFu;
    if (h->have_t && h->e > 128 && abs64(nearest_to_time(tl, s, h->e) - (tl->newest + h->e)) <= SEQ_TOL_PERIODS) {
        /* a long silence by the clock, and seq agrees: the samples it spans are missing */
        *index = nearest_to_time(tl, s, h->e);
        return SEQ_OUTAGE;
    }
    if (h->a_step >= 0 && h->a_step <= SEQ_TOL_PERIODS) {
        *index = h->a_index; /* seq went on as it should: the time stepped */
        return SEQ_TIME_STEP;
    }
    if (h->have_t && h->e > 128) {
        /* more missing than seq can count, by a clock that may not run at real
         * time (a sender whose pace varies, drops between): the nearest index
         * seq allows to what the time says */
        *index = nearest_to_time(tl, s, h->e);
        return SEQ_OUTAGE;
    }
    if (h->a_step >= 0) {
        /* seq jumped forward: lost samples (a gap) — a restart to a higher seq
         * cannot be told from them: kernel drops on a sender whose pace varies
         * look the same (measured in the vcan guest under load) */
        *index = h->a_index;
        return SEQ_TIME_STEP;
    }
    /* seq went back with the time going on: a restart */
    if (!h->have_t || !tl->trusted) {
        *index = tl->newest + 1; /* a restart whose time says nothing: the next sample */
        return SEQ_RESTARTED;
    }
    if (h->e < -SEQ_TOL_PERIODS) {
        *index = h->a_index; /* the time stepped back and seq with it: keep seq, re-anchor */
        return SEQ_TIME_STEP;
    }
    *index = tl->newest + (h->e >= 1 ? h->e : 1);
    return SEQ_RESTARTED;
}

void seq_resync(seq_timeline *tl, unsigned seq, int64_t index)
{
    tl->offset = (unsigned)(((index & 0xFF) - (int64_t)(seq & 0xFFu) + 256) % 256);
}

void seq_timeline_placed(seq_timeline *tl, int64_t index, int64_t t_us, int time_ok)
{
    if (index < tl->newest) {
        return;
    }
    tl->newest = index;
    if (time_ok && t_us > 0) {
        tl->newest_t_us = t_us;
    }
    if (tl->pace_t_us <= 0) {
        tl->pace_index = tl->newest;
        tl->pace_t_us = tl->newest_t_us;
    } else if (tl->newest - tl->pace_index >= SEQ_PACE_SAMPLES) {
        /* the window ran at real time (3/4 to 4/3 of it): only then does the time
         * count samples; a sender slower or faster than the node's clock (canplayer
         * under a loaded emulator, a log replayed as fast as it goes) does not */
        int64_t span_us = tl->newest_t_us - tl->pace_t_us;
        int64_t real_us = (tl->newest - tl->pace_index) * tl->period_us;
        tl->trusted = 4 * span_us >= 3 * real_us && 3 * span_us <= 4 * real_us;
        tl->pace_index = tl->newest;
        tl->pace_t_us = tl->newest_t_us;
    }
}

void seq_timeline_saw(seq_timeline *tl, int64_t t_us)
{
    if (t_us > 0) {
        tl->prev_t_us = t_us;
    }
}
