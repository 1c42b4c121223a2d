/*
 * loop.c — the rig loop; see loop.h.
 */
#include "loop.h"

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "hal/candump_log.h"
#include "hal/rig_input.h"
#include "can_tap.h"
#include "evlog.h"
#include "fc_worker.h"
#include "status.h"
#include "hal/clock.h"

#define EVENTS_PER_WAKE 256 /* events handled between two looks at the RIG_STATUS clock (~64 samples) */
#define DEADLINE_US 1000      /* one sample period */
#define IDLE_CHUNK_STEPS 4    /* forecast steps between two looks at the input (~70 us on the bench host) */

typedef struct rig_loop {
    const rig_profile *prof;
    const rig_loop_opts *o;
    rig_tap tap;
    rig_input ri;
    hal_recorder *rec;
    hal_recorder *pred;
    rig_engine eng;
    rig_fc_worker worker;
    rig_evlog log;
    rig_status status;
    int64_t cur_t_us;            /* timestamp of the sample being processed */
    int64_t samples_since_status;/* offline status clock */
    uint64_t last_td_frames;
    uint64_t last_cmd_frames;
    uint64_t deadline_misses;
    rig_latency *lat;            /* PRED_GRF latency histogram (caller's), or NULL */
    int64_t cpu_idle_ns;         /* inline forecast work in idle time */
    int64_t cpu_landing_ns;
    int64_t cpu_other_ns;
    uint64_t n_landing;
    uint64_t n_other;
    int64_t last_sent_t_us;      /* the stamp of the last frame sent (never goes back) */
    uint64_t pred_lost;          /* PRED_* frames --pred-out's queue refused (live) */
    int io_error;
    /* the run itself */
    int64_t t_start_us;
    int64_t next_status_us;
    int64_t cpu0_ns;
} rig_loop;

/* ---- the event log ------------------------------------------------------- */

static void log_line(void *ctx, const char *text)
{
    rig_loop *L = ctx;
    if (L->o->live) {
        rig_evlog_printf(&L->log, "[%9.3f s] %s", (double)(clock_mono_us() - L->log.t0_us) / 1e6, text);
    } else {
        rig_evlog_line(&L->log, text);
    }
}

static void issue_printer(void *ctx, const hal_issue *issue, const char *source)
{
    char buf[EVLOG_LINE];
    hal_issue_format(buf, sizeof buf, issue, source);
    log_line(ctx, buf);
}

/* ---- status -------------------------------------------------------------- */

static uint64_t issue_events(const rig_loop *L, hal_issue_kind k)
{
    return L->ri.issues.events[k];
}

static void gather(const rig_loop *L, rig_status_counts *c)
{
    const hal_issues *is = &L->ri.issues;
    const rig_engine_counts *n = &L->eng.n;
    uint64_t kernel = is->amount[HAL_ISSUE_KERNEL_DROPS];
    uint64_t rec = is->amount[HAL_ISSUE_RECORDER_OVERFLOW];
    uint64_t tx = is->events[HAL_ISSUE_TX_FAILED];
    memset(c, 0, sizeof *c);
    c->frames_dropped = kernel + rec + tx;
    c->sample_gaps = L->ri.assembly.stats.missing + L->ri.assembly.stats.incomplete;
    c->arith_samples = n->overflow_samples;
    c->gaps = c->sample_gaps;
    c->frame_errors = issue_events(L, HAL_ISSUE_BAD_LINE) + issue_events(L, HAL_ISSUE_UNKNOWN_ID) +
                      issue_events(L, HAL_ISSUE_WRONG_DLC) + issue_events(L, HAL_ISSUE_RTR) +
                      issue_events(L, HAL_ISSUE_FD_FRAME) + issue_events(L, HAL_ISSUE_EXTENDED_ID) +
                      issue_events(L, HAL_ISSUE_DUPLICATE) + issue_events(L, HAL_ISSUE_LATE) +
                      issue_events(L, HAL_ISSUE_OUT_OF_ORDER) + issue_events(L, HAL_ISSUE_TIME_JUMP) +
                      issue_events(L, HAL_ISSUE_TIME_BACKWARDS) + issue_events(L, HAL_ISSUE_SEQ_RESTART) +
                      issue_events(L, HAL_ISSUE_SEQ_JUMP);
    c->bus_errors = issue_events(L, HAL_ISSUE_ERROR_FRAME);
    c->drops = kernel + rec + __atomic_load_n(&L->log.lost, __ATOMIC_ACQUIRE);
    c->link_downs = issue_events(L, HAL_ISSUE_LINK_DOWN);
    c->tx_failed = tx;
    c->arith = n->overflow_samples + n->forecast_overflow + n->encode_clamped;
    c->timing = L->deadline_misses + n->forecasts_late + n->bursts;
}

/* The stamp of a frame sent now, in the time base of the frames received,
 * so that --record holds one time base (issue 15 item 8): live, the wall
 * clock (the kernel stamps received frames on it); a replayed log, the log
 * time of the frame being handled (sent frames had CLOCK_REALTIME among
 * the log's times: 123 steps back in a 2 s record); offline, the sample's. */
static int64_t send_time(rig_loop *L)
{
    int64_t t;
    if (!L->o->live) {
        t = L->cur_t_us;
    } else if (L->o->arrival_now) {
        t = L->tap.last_t_us;
    } else {
        t = clock_real_us();
    }
    if (t < L->last_sent_t_us) {
        t = L->last_sent_t_us;
    }
    L->last_sent_t_us = t;
    return t;
}

static void send_status(rig_loop *L)
{
    rig_status_counts now;
    hal_can_frame f;
    gather(L, &now);
    rig_status_frame(&L->status, &now, L->eng.state, !L->ri.link_up, &f);
    f.t_us = send_time(L);
    if (rig_input_send(&L->ri, &f) == 0) {
        rig_status_sent(&L->status, &now);
    }
}

/* ---- engine callbacks ---------------------------------------------------- */

static void emit(void *ctx, const hal_can_frame *f, int64_t sample_index, int held)
{
    rig_loop *L = ctx;
    hal_can_frame tx = *f;
    int r;
    tx.t_us = send_time(L);
    r = rig_input_send(&L->ri, &tx);
    if (r == 0 && L->o->live && tx.id == RIG_ID_PRED_GRF && !held) {
        int64_t lat = clock_mono_us() - L->tap.last_arrival_us;
        if (lat > DEADLINE_US) {
            if (L->deadline_misses < 20) {
                char line[160];
                snprintf(line, sizeof line, "deadline: PRED_GRF of sample %lld sent %lld us after its frame arrived",
                         (long long)sample_index, (long long)lat);
                log_line(L, line);
            }
            L->deadline_misses++;
        }
        if (L->lat != NULL) {
            rig_lat_add(L->lat, lat);
        }
    }
    if (L->pred != NULL) {
        tx.flags &= (uint8_t)~HAL_CAN_FLAG_TX;
        if (hal_recorder_frame(L->pred, &tx) != 0) {
            L->pred_lost++; /* live: counted, noted in the file, summarised; offline it waits instead */
        }
    }
}

static void after_event(rig_loop *L)
{
    if (L->tap.last_kind != HAL_EV_FRAME) {
        return;
    }
    if (L->ri.stats.touchdown_frames != L->last_td_frames) {
        uint32_t id = L->tap.last_id;
        L->last_td_frames = L->ri.stats.touchdown_frames;
        if (id >= RIG_ID_TD_BODY && id <= RIG_ID_TD_RATES) {
            rig_engine_td(&L->eng, &L->ri.last_td[id - RIG_ID_TD_BODY]);
        }
    }
    if (L->ri.stats.command_frames != L->last_cmd_frames) {
        L->last_cmd_frames = L->ri.stats.command_frames;
        rig_engine_cmd(&L->eng, &L->ri.last_cmd);
    }
}

static void after_sample(rig_loop *L)
{
    if (L->eng.want_plate_reset) {
        forceplate_config cfg = L->ri.plate.cfg;
        forceplate_init(&L->ri.plate, &cfg);
        L->eng.want_plate_reset = 0;
    }
    if (L->eng.reset_requested) {
        rig_status_counts now;
        gather(L, &now);
        rig_status_reset(&L->status, &now);
        L->eng.reset_requested = 0;
    }
}

static void on_sample(void *ctx, const rig_processed *p)
{
    rig_loop *L = ctx;
    int64_t c0 = 0;
    int was_landing = L->eng.state == RIG_LANDING;
    L->cur_t_us = p->sample->t_us;
    if (L->o->measure) {
        c0 = clock_thread_cpu_ns();
    }
    rig_engine_sample(&L->eng, p);
    if (L->o->measure) {
        int64_t dt = clock_thread_cpu_ns() - c0;
        if (was_landing || L->eng.state == RIG_LANDING) {
            L->cpu_landing_ns += dt;
            L->n_landing++;
        } else {
            L->cpu_other_ns += dt;
            L->n_other++;
        }
    }
    after_sample(L);
    if (!L->o->live && ++L->samples_since_status >= L->prof->status_period_ms) {
        L->samples_since_status = 0;
        send_status(L);
    }
}

/* ---- set-up and the loop ------------------------------------------------- */

static int open_all(rig_loop *L, const rig_profile *p, const rig_models *ms, const rig_loop_opts *o)
{
    rig_input_config cfg;
    int fc_mode = o->forecast_mode >= 0 ? o->forecast_mode : p->forecast_mode;
    int r;
    int c;
    const char *iface = o->record_iface != NULL ? o->record_iface : "can0";
    L->prof = p;
    L->o = o;
    r = rig_evlog_open(&L->log, o->events_path, o->live);
    if (r != 0) {
        fprintf(stderr, "landing rig: cannot open the event log %s: %s\n", o->events_path, strerror(-r));
        return r;
    }
    if (o->record_path != NULL) {
        r = hal_recorder_open(&L->rec, o->record_path, iface, p->recorder_queue);
        if (r != 0) {
            fprintf(stderr, "landing rig: cannot open the recorder %s: %s\n", o->record_path, strerror(-r));
            return r;
        }
    }
    if (o->pred_out != NULL) {
        r = hal_recorder_open(&L->pred, o->pred_out, iface, p->recorder_queue);
        if (r != 0) {
            fprintf(stderr, "landing rig: cannot open %s: %s\n", o->pred_out, strerror(-r));
            return r;
        }
    }
    if (!o->live) {
        /* offline nothing waits on the loop: a full queue waits for the disk, it loses nothing */
        if (L->rec != NULL) {
            hal_recorder_set_blocking(L->rec, 1);
        }
        if (L->pred != NULL) {
            hal_recorder_set_blocking(L->pred, 1);
        }
    }
    rig_tap_init(&L->tap, o->can);
    L->tap.arrival_now = o->arrival_now;
    memset(&cfg, 0, sizeof cfg);
    cfg.assembly.window = p->assembly_window;
    cfg.plate.threshold_n = p->plate_threshold_n;
    cfg.plate.zero_window = p->plate_zero_window;
    cfg.plate.pretrigger = p->plate_pretrigger;
    cfg.plate.zero_min = p->plate_zero_min;
    for (c = 0; c < RIG_N_EMG; ++c) {
        cfg.mvc_uv[c] = p->mvc_uv[c];
    }
    cfg.envelope_fc_hz = p->envelope_fc_hz;
    r = rig_input_init(&L->ri, &L->tap.can, L->rec, &cfg, o->source, 20, issue_printer, L, on_sample, L);
    if (r != 0) {
        fprintf(stderr, "landing rig: invalid input configuration in %s\n", p->path);
        return r;
    }
    if (fc_mode == RIG_FC_THREAD) {
        r = rig_fc_worker_start(&L->worker, 0);
        if (r != 0) {
            fprintf(stderr, "landing rig: cannot start the forecast thread: %s\n", strerror(-r));
            return r;
        }
    }
    rig_engine_init(&L->eng, p, ms, fc_mode, fc_mode == RIG_FC_THREAD ? &L->worker : NULL, emit, log_line, L);
    if (o->n_eval > 0) {
        rig_engine_eval_forecasts(&L->eng, o->eval_bases, o->n_eval);
    }
    {
        rig_status_counts now;
        gather(L, &now);
        rig_status_init(&L->status, &now);
    }
    return 0;
}

static void summary(rig_loop *L, rig_loop_stats *s)
{
    const rig_engine_counts *n = &L->eng.n;
    char line[EVLOG_LINE];
    int k;
    snprintf(line, sizeof line,
             "summary: %llu samples, %llu landings (%llu from TD frames, %llu aborted), PRED_GRF %llu, "
             "PRED_INTERNAL %llu, PRED_FORECAST %llu, RIG_STATUS %llu",
             (unsigned long long)n->samples, (unsigned long long)n->landings, (unsigned long long)n->landings_from_td,
             (unsigned long long)n->landings_aborted, (unsigned long long)n->pred_grf,
             (unsigned long long)n->pred_internal, (unsigned long long)n->pred_forecast,
             (unsigned long long)s->status_sent);
    log_line(L, line);
    snprintf(line, sizeof line,
             "summary: input: %llu samples missing, %llu incomplete, %llu held in landings, %llu bursts; "
             "frames: %llu kernel drops, %llu not recorded, %llu sends refused, %llu not in --pred-out",
             (unsigned long long)s->samples_missing, (unsigned long long)s->samples_incomplete,
             (unsigned long long)n->held, (unsigned long long)n->bursts, (unsigned long long)s->kernel_drops,
             (unsigned long long)s->recorder_lost, (unsigned long long)s->tx_failed,
             (unsigned long long)s->pred_lost);
    log_line(L, line);
    snprintf(line, sizeof line,
             "summary: model: %llu landing samples saturated, %llu outputs clamped; forecasts %llu begun, %llu late, "
             "%llu skipped (worker busy), %llu saturated, steps %llu in idle time, %llu at publishing; TD frames %llu "
             "(%llu stale, %llu late, %llu rejected); commands %llu (%llu refused); deadline misses %llu",
             (unsigned long long)n->overflow_samples, (unsigned long long)n->encode_clamped,
             (unsigned long long)n->forecasts, (unsigned long long)n->forecasts_late,
             (unsigned long long)n->forecasts_skipped, (unsigned long long)n->forecast_overflow,
             (unsigned long long)n->forecast_idle_steps, (unsigned long long)n->forecast_forced_steps,
             (unsigned long long)n->td_frames, (unsigned long long)n->td_stale, (unsigned long long)n->td_late,
             (unsigned long long)n->td_rejected, (unsigned long long)n->commands,
             (unsigned long long)n->commands_refused, (unsigned long long)s->deadline_misses);
    log_line(L, line);
    for (k = 0; k < HAL_ISSUE_COUNT; ++k) {
        if (L->ri.issues.events[k] != 0) {
            snprintf(line, sizeof line, "summary: %s: %llu event(s), %llu frame(s)/sample(s)",
                     hal_issue_name((hal_issue_kind)k), (unsigned long long)L->ri.issues.events[k],
                     (unsigned long long)L->ri.issues.amount[k]);
            log_line(L, line);
        }
    }
    snprintf(line, sizeof line, "summary: ran %.3f s (wall), loop thread %.3f s CPU", s->wall_s, s->cpu_s);
    log_line(L, line);
    if (s->stopped_by_signal) {
        log_line(L, "summary: stopped by a signal; logs flushed and closed");
    }
}

/* close what open_all opened after a failure in it */
static void close_partial(rig_loop *L)
{
    if (L->rec != NULL) {
        hal_recorder_close(L->rec, NULL);
    }
    if (L->pred != NULL) {
        hal_recorder_close(L->pred, NULL);
    }
    rig_evlog_close(&L->log);
}

/* live: memory locked, SCHED_FIFO, each said in the event log */
static void realtime_setup(rig_loop *L, const rig_profile *p, const rig_loop_opts *o, rig_loop_stats *s)
{
    int lock = o->lock_memory >= 0 ? o->lock_memory : p->lock_memory;
    int prio = o->fifo_priority >= 0 ? o->fifo_priority : p->fifo_priority;
    char line[128];
    rig_rt_setup(lock != RIG_LOCK_NO, prio, &s->rt);
    if (lock != RIG_LOCK_NO && !s->rt.locked) {
        snprintf(line, sizeof line, "real time: mlockall failed: %s%s", strerror(s->rt.lock_errno),
                 lock == RIG_LOCK_REQUIRED ? " (required by the profile: stopping)" : " (continuing unlocked)");
        log_line(L, line);
        if (lock == RIG_LOCK_REQUIRED) {
            s->backend_error = -s->rt.lock_errno; /* ends the loop before it starts */
        }
    }
    if (prio > 0 && !s->rt.fifo) {
        snprintf(line, sizeof line, "real time: SCHED_FIFO %d refused: %s (normal scheduling)", prio,
                 strerror(s->rt.fifo_errno));
        log_line(L, line);
    }
}

static void start_line(rig_loop *L, const rig_profile *p, const rig_models *ms, const rig_loop_opts *o,
                       const rig_loop_stats *s)
{
    char line[EVLOG_LINE];
    snprintf(line, sizeof line,
             "rig: %s on %.40s, profile %.60s: model %d (%d steps per sample), trial '%.40s', activation %s, forecast %s, "
             "landing %d ms; memory %s, %s",
             o->live ? "live" : "offline", o->source, p->path, p->model, ms->n_sub, p->trial_name[0],
             p->act.source == RIG_ACT_EMG ? "EMG" : "ramps",
             L->eng.fc_mode == RIG_FC_THREAD ? "thread" : (L->eng.fc_mode == RIG_FC_SYNC ? "at once" : "inline"),
             p->landing_samples, s->rt.locked ? "locked" : "not locked", s->rt.fifo ? "SCHED_FIFO" : "normal scheduling");
    log_line(L, line);
}

/* live: RIG_STATUS when due, then wait for input no longer than the next one is due; 0 or 1 (time is up) */
static int live_wait(rig_loop *L, const rig_profile *p, const rig_loop_opts *o)
{
    int64_t now = clock_mono_us();
    int64_t period_us = (int64_t)p->status_period_ms * 1000;
    int timeout_ms;
    if (o->max_seconds > 0.0 && (double)(now - L->t_start_us) >= o->max_seconds * 1e6) {
        return 1;
    }
    /* a replayed log has no time of its own until its first frame: RIG_STATUS waits for it */
    if (now >= L->next_status_us && !(o->arrival_now && L->tap.last_t_us == 0)) {
        send_status(L);
        L->next_status_us += period_us;
        if (L->next_status_us < now) {
            L->next_status_us = now + period_us; /* fell behind: no catch-up burst of status frames */
        }
    }
    timeout_ms = (int)((L->next_status_us - now + 999) / 1000);
    if (timeout_ms > p->status_period_ms) {
        timeout_ms = p->status_period_ms;
    }
    hal_can_wait(&L->tap.can, timeout_ms < 0 ? 0 : timeout_ms);
    return 0;
}

/* up to EVENTS_PER_WAKE events, one at a time; the number handled */
static int handle_events(rig_loop *L, rig_loop_stats *s)
{
    int k;
    for (k = 0; k < EVENTS_PER_WAKE; ++k) {
        int r = rig_input_poll(&L->ri, 1);
        if (r < 0) {
            char line[128];
            s->backend_error = r;
            snprintf(line, sizeof line, "backend error: %s (stopping)", strerror(-r));
            log_line(L, line);
            break;
        }
        if (r == 0) {
            break;
        }
        after_event(L);
    }
    return k;
}

/* inline forecast: steps in small chunks while no input waits */
static void idle_work(rig_loop *L)
{
    int64_t c0 = clock_thread_cpu_ns();
    int worked = 0;
    while (rig_engine_idle(&L->eng, IDLE_CHUNK_STEPS)) {
        worked = 1;
        if (hal_can_wait(&L->tap.can, 0)) {
            break;
        }
    }
    if (worked) {
        L->cpu_idle_ns += clock_thread_cpu_ns() - c0;
    }
}

static void run_loop(rig_loop *L, const rig_profile *p, const rig_loop_opts *o, rig_loop_stats *s)
{
    L->t_start_us = clock_mono_us();
    L->next_status_us = L->t_start_us;
    L->cpu0_ns = clock_thread_cpu_ns();
    while (s->backend_error == 0) {
        int handled;
        if (o->stop != NULL && *o->stop) {
            s->stopped_by_signal = 1;
            break;
        }
        if (o->live && live_wait(L, p, o)) {
            break;
        }
        handled = handle_events(L, s);
        if (L->ri.ended) {
            break;
        }
        if (o->live && L->eng.fc_mode == RIG_FC_INLINE) {
            idle_work(L);
        }
        if (!o->live && handled == 0) {
            /* offline on a backend with nothing pending and no end: wait a little */
            hal_can_wait(&L->tap.can, 10);
        }
    }
}

/* the samples still open, a landing still open, whether any landing was seen */
static void finish_input(rig_loop *L, const rig_loop_opts *o)
{
    sample_asm_flush(&L->ri.assembly);
    rig_engine_finish(&L->eng);
    /* the plate re-zeroes after each landing, so its own "no touchdown" at the end would be wrong */
    if (L->eng.n.landings == 0) {
        hal_report(&L->ri.issues, HAL_ISSUE_NO_TOUCHDOWN, 0, -1, -1, -1, 1, rig_input_no_touchdown_why(&L->ri.plate));
    }
    if (o->live) {
        send_status(L);
    }
}

static void copy_stats(rig_loop *L, rig_loop_stats *s)
{
    int k;
    s->engine = L->eng.n;
    for (k = 0; k < HAL_ISSUE_COUNT && k < 32; ++k) {
        s->hal_issues[k] = L->ri.issues.events[k];
        s->hal_amount[k] = L->ri.issues.amount[k];
    }
    s->samples_missing = L->ri.assembly.stats.missing;
    s->samples_incomplete = L->ri.assembly.stats.incomplete;
    s->frames_in = L->ri.stats.frames;
    s->frames_sent = L->ri.stats.sent;
    s->status_sent = L->status.sent;
    s->tx_failed = L->ri.issues.events[HAL_ISSUE_TX_FAILED];
    s->kernel_drops = L->ri.issues.amount[HAL_ISSUE_KERNEL_DROPS];
    s->recorder_lost = L->ri.issues.amount[HAL_ISSUE_RECORDER_OVERFLOW];
    s->pred_lost = L->pred_lost;
    s->deadline_misses = L->deadline_misses;
    s->cpu_us_landing = L->n_landing ? (double)L->cpu_landing_ns / 1e3 / (double)L->n_landing : 0.0;
    s->cpu_us_other = L->n_other ? (double)L->cpu_other_ns / 1e3 / (double)L->n_other : 0.0;
    s->cpu_idle_s = (double)L->cpu_idle_ns / 1e9;
    s->samples_landing = L->n_landing;
    s->samples_other = L->n_other;
    s->n_eval = L->eng.n_eval;
    memcpy(s->eval_base, L->eng.eval_base, sizeof s->eval_base);
    s->n_eval_landings = L->eng.n_eval_landings;
    memcpy(s->eval, L->eng.eval, sizeof s->eval);
    memcpy(s->eval_final, L->eng.eval_final, sizeof s->eval_final);
}

/* close a recorder; a write error is logged with the file and said on stderr too
 * (the event log may be the file that failed) */
static void close_recorder(rig_loop *L, hal_recorder *r, const char *what, const char *path)
{
    hal_recorder_stats rs;
    if (r == NULL) {
        return;
    }
    if (hal_recorder_close(r, &rs) != 0) {
        char line[EVLOG_LINE];
        L->io_error = 1;
        snprintf(line, sizeof line, "%s %.200s: %llu write error(s), first: %s", what, path,
                 (unsigned long long)rs.write_errors, strerror(rs.first_errno != 0 ? rs.first_errno : EIO));
        log_line(L, line);
        fprintf(stderr, "landing rig: %s\n", line);
    }
}

static void close_all(rig_loop *L, const rig_loop_opts *o, rig_loop_stats *s)
{
    close_recorder(L, L->rec, "recorder", o->record_path);
    close_recorder(L, L->pred, "--pred-out", o->pred_out);
    summary(L, s);
    s->evlog_lost = __atomic_load_n(&L->log.lost, __ATOMIC_ACQUIRE);
    if (rig_evlog_close(&L->log) != 0) {
        L->io_error = 1;
        fprintf(stderr, "landing rig: the event log %s could not be written (%s)\n",
                o->events_path != NULL ? o->events_path : "(stderr)", strerror(L->log.first_errno != 0 ? L->log.first_errno : EIO));
    }
    s->io_error = L->io_error;
}

int rig_loop_run(const rig_profile *p, const rig_models *ms, const rig_loop_opts *o, rig_loop_stats *s)
{
    rig_loop *L = calloc(1, sizeof *L);
    rig_latency *lat = s->lat;
    sigset_t block;
    sigset_t old;
    struct rusage ru;
    int r;
    memset(s, 0, sizeof *s);
    s->lat = lat;
    if (L == NULL) {
        return -ENOMEM;
    }
    /* the helper threads (recorder, event log, forecast) must not take
     * SIGINT/SIGTERM: only this thread's poll() is interrupted by them */
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &block, &old);
    r = open_all(L, p, ms, o);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (r != 0) {
        close_partial(L);
        free(L);
        return r;
    }
    L->lat = s->lat;
    if (o->live) {
        realtime_setup(L, p, o, s);
    }
    start_line(L, p, ms, o, s);
    getrusage(RUSAGE_SELF, &ru);
    s->minor_faults = -(long)ru.ru_minflt;
    s->major_faults = -(long)ru.ru_majflt;
    run_loop(L, p, o, s);
    finish_input(L, o);
    s->cpu_s = (double)(clock_thread_cpu_ns() - L->cpu0_ns) / 1e9;
    getrusage(RUSAGE_SELF, &ru);
    s->minor_faults += (long)ru.ru_minflt;
    s->major_faults += (long)ru.ru_majflt;
    s->wall_s = (double)(clock_mono_us() - L->t_start_us) / 1e6;
    if (L->eng.fc_mode == RIG_FC_THREAD) {
        rig_fc_worker_stop(&L->worker);
        s->worker_cpu_s = (double)__atomic_load_n(&L->worker.cpu_ns, __ATOMIC_ACQUIRE) / 1e9;
    }
    copy_stats(L, s);
    close_all(L, o, s);
    free(L);
    return 0;
}
