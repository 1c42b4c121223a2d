/*
 * engine.c — the rig's state machine and model stepping; see engine.h.
 */
#include "engine.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/gm.h"
#include "host/model/gm_build.h"
#include "host/model/plate_reading.h"
#include "stepper.h"

#define GAP_ACT_HOLD_MAX 1000 /* after this many held samples the activation dynamics are settled */

const char *rig_state_name(int state)
{
    static const char *const names[] = { "idle", "armed", "landing", "done", "fault" };
    return (state >= 0 && state <= RIG_FAULT) ? names[state] : "?";
}

static void note(rig_engine *e, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void note(rig_engine *e, const char *fmt, ...)
{
    char line[256];
    va_list ap;
    if (e->note == NULL) {
        return;
    }
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    e->note(e->ctx, line);
}

void rig_engine_init(rig_engine *e, const rig_profile *p, const rig_models *ms, int fc_mode, rig_fc_worker *worker,
                     rig_emit_fn emit, rig_note_fn note_fn, void *ctx)
{
    memset(e, 0, sizeof *e);
    e->prof = p;
    e->models = ms;
    e->fc_mode = fc_mode;
    e->worker = fc_mode == RIG_FC_THREAD ? worker : NULL;
    if (fc_mode == RIG_FC_THREAD && worker == NULL) {
        e->fc_mode = RIG_FC_INLINE;
    }
    e->emit = emit;
    e->note = note_fn;
    e->ctx = ctx;
    e->state = p->start_state == RIG_START_IDLE ? RIG_IDLE : RIG_ARMED;
    e->next_index = -1;
    e->td_index = -1;
    rig_act_init(&e->act, &p->act, 0.001);
}

/* ---- output frames ------------------------------------------------------ */

static uint8_t risk_bits(const rig_engine *e)
{
    uint8_t b = 0;
    if (e->published.valid) {
        double t = r_to_double(e->published.peak_torque_nm);
        b |= RIG_FLAG_FORECAST_VALID;
        if ((t < 0 ? -t : t) > e->prof->risk_shank_torque_nm) {
            b |= RIG_FLAG_RISK;
        }
    }
    return b;
}

/* encode v0..v2, seq and the flags; a clamped value sets the overflow bit */
static void send_out(rig_engine *e, uint32_t id, double v0, double v1, double v2, int64_t index, uint8_t flags,
                     int held)
{
    const rig_message *msg = rig_message_by_id(id);
    double phys[9];
    hal_can_frame f;
    int b;
    phys[0] = v0;
    phys[1] = v1;
    phys[2] = v2;
    phys[3] = (double)(index % 256);
    for (b = 0; b < 5; ++b) {
        phys[4 + b] = (flags >> b) & 1u;
    }
    if (rig_encode(msg, phys, &f) > 0) {
        e->n.encode_clamped++;
        phys[4 + 1] = 1.0;
        rig_encode(msg, phys, &f);
    }
    if (e->emit != NULL) {
        e->emit(e->ctx, &f, index, held);
    }
}

/* ---- touchdown ------------------------------------------------------------ */

static int td_fresh(const rig_engine *e, int g, int64_t now)
{
    return e->td.have[g] && now - e->td.index[g] <= e->prof->td_max_age_samples;
}

/* the TD frames' state on top of the selected trial, into m; 0 or -1 (rejected) */
static int td_build(rig_engine *e, const rig_td_frames *td, gm_model *m)
{
    const char *why = "";
    if (rig_td_spec(&e->models->spec[e->trial], td, &e->spec_scratch, &why) != 0) {
        e->n.td_rejected++;
        note(e, "TD frames rejected (trial touchdown state used): %s", why);
        return -1;
    }
    gm_build(&e->spec_scratch, m);
    return 0;
}

static void td_clear(rig_engine *e)
{
    memset(&e->td, 0, sizeof e->td);
    e->td_ready = 0;
}

void rig_engine_td(rig_engine *e, const rig_msg *m)
{
    int64_t now = e->next_index - 1;
    e->n.td_frames++;
    if (e->state == RIG_LANDING) {
        e->n.td_late++;
        note(e, "%s frame during landing %u (after touchdown): not used", m->msg->name, (unsigned)e->landing_id);
        return;
    }
    rig_td_store(&e->td, m, now);
    e->td_ready = 0;
    if (e->state == RIG_ARMED && e->td.have[RIG_TD_BODY] && e->td.have[RIG_TD_ANGLES] && e->td.have[RIG_TD_RATES]) {
        /* all three: build the model now, before touchdown, off the latency-critical sample */
        if (td_build(e, &e->td, &e->td_model) == 0) {
            e->td_ready = 1;
            e->td_ready_trial = e->trial;
            /* its onset too, now, off the touchdown sample (e->data is free while armed) */
            rig_onset_compute(&e->td_model, &e->data, e->models->onset[e->trial].n, &e->td_onset);
        } else {
            td_clear(e);
        }
    }
}

/* this landing's model into e->model; returns its onset table */
static const rig_onset *landing_model(rig_engine *e, int64_t index)
{
    const rig_onset *onset;
    rig_td_frames fresh;
    int g;
    int n_fresh = 0;
    int n_stale = 0;
    memset(&fresh, 0, sizeof fresh);
    for (g = 0; g < RIG_TD_GROUPS; ++g) {
        if (td_fresh(e, g, index)) {
            fresh.have[g] = 1;
            fresh.index[g] = e->td.index[g];
            memcpy(fresh.value[g], e->td.value[g], sizeof fresh.value[g]);
            n_fresh++;
        } else if (e->td.have[g]) {
            n_stale++;
        }
    }
    if (n_stale > 0) {
        e->n.td_stale += (uint64_t)n_stale;
        note(e, "%d TD frame(s) older than %d samples at touchdown: not used", n_stale, e->prof->td_max_age_samples);
    }
    e->landing_td = 0;
    onset = &e->models->onset[e->trial];
    if (n_fresh == RIG_TD_GROUPS && e->td_ready && e->td_ready_trial == e->trial) {
        memcpy(&e->model, &e->td_model, sizeof e->model);
        e->landing_td = 1;
        onset = &e->td_onset;
    } else if (n_fresh > 0 && td_build(e, &fresh, &e->model) == 0) {
        e->landing_td = 1;
        if (n_fresh < RIG_TD_GROUPS) {
            note(e, "only %d of the 3 TD frames came: the others from trial '%s'", n_fresh,
                 e->prof->trial_name[e->trial]);
        }
        if (e->prof->model_start == RIG_START_AT_CONTACT) {
            /* built only now: its onset costs the touchdown sample (the rare path) */
            rig_onset_compute(&e->model, &e->data, e->models->onset[e->trial].n, &e->td_onset);
            onset = &e->td_onset;
        }
    } else {
        memcpy(&e->model, &e->models->model[e->trial], sizeof e->model);
    }
    td_clear(e);
    return onset;
}

/* EMG-driven muscles: the activation the EMG gives now (each sample, before its steps) */
static void set_act_ext(rig_engine *e)
{
    int k;
    if (e->data.act_ext_on) {
        for (k = 0; k < GM_NM; ++k) {
            if (!e->fc_from_ramp[k]) {
                e->data.act_ext[k] = r_from_double(rig_act_level(&e->act, k));
            }
        }
    }
}

/* The lag from the contact to the trigger sample p, fitted to the plate's
 * pre-trigger samples and p (onset.h); -1 if there is nothing to fit. */
static double fit_contact(const rig_engine *e, const rig_onset *onset, const rig_processed *p)
{
    double fz[FP_MAX_PRETRIGGER + 1];
    double before[FP_MAX_PRETRIGGER + 1];
    int n = 0;
    int k;
    if (p->pre == NULL || !(p->sample->parts & (1u << PART_FP_FORCE))) {
        return -1.0;
    }
    for (k = 0; k < p->n_pre && k < FP_MAX_PRETRIGGER; ++k) {
        fz[n] = p->pre[k].force_n[2];
        before[n] = (double)(p->sample->index - p->pre[k].index) * 1e-3; /* on the sample clock */
        n++;
    }
    fz[n] = p->force_n[2];
    before[n] = 0.0;
    n++;
    return rig_onset_fit_s(onset, fz, before, n, (double)e->prof->contact_max_samples * 1e-3);
}

/* the model from the fitted contact to the trigger sample: n_back steps now */
static void catch_up(rig_engine *e, const rig_onset *onset, const rig_processed *p)
{
    double dt_s = r_to_double(e->model.dt_s);
    int32_t k;
    e->n_back = 0;
    e->contact_lag_s = -1.0;
    if (e->prof->model_start != RIG_START_AT_CONTACT || !(dt_s > 0.0)) {
        return;
    }
    e->contact_lag_s = fit_contact(e, onset, p);
    if (e->contact_lag_s < 0.0) {
        return;
    }
    /* the model steps on a fixed grid from the contact: the nearest step (±dt/2) */
    e->n_back = (int32_t)(e->contact_lag_s / dt_s + 0.5);
    set_act_ext(e);
    for (k = 0; k < e->n_back; ++k) {
        rig_model_step(&e->model, &e->data, e->fc_from_ramp);
    }
}

static void landing_start(rig_engine *e, const rig_processed *p)
{
    int64_t index = p->sample->index;
    int emg = e->prof->act.source == RIG_ACT_EMG;
    const rig_onset *onset = landing_model(e, index);
    int i;
    for (i = 0; i < GM_NM; ++i) {
        e->fc_from_ramp[i] = emg ? e->prof->act.from_ramp[i] : 1;
        if (emg && !e->prof->act.from_ramp[i]) {
            /* gm_init sets up the contractile state for the activation at
             * t = 0 (the ramp's start): give it the EMG's level */
            e->model.mus[i].act.start = r_from_double(rig_act_level(&e->act, i));
        }
    }
    gm_init(&e->model, &e->data);
    e->data.act_ext_on = emg;
    catch_up(e, onset, p);
    e->state = RIG_LANDING;
    e->td_index = index;
    e->j = 0;
    e->held_run = 0;
    e->landing_id++;
    memset(&e->main_peak, 0, sizeof e->main_peak);
    memset(&e->published, 0, sizeof e->published);
    e->fc_pending = 0;
    e->fc.running = 0;
    e->n.landings++;
    if (e->landing_td) {
        e->n.landings_from_td++;
    }
    note(e, "landing %u: touchdown at sample %lld (seq %d), model %d, trial '%s', state from %s, activation %s",
         (unsigned)e->landing_id, (long long)index, (int)(index % 256), e->prof->model, e->prof->trial_name[e->trial],
         e->landing_td ? "TD frames" : "the trial", emg ? "EMG" : "ramps");
    if (e->contact_lag_s >= 0.0) {
        note(e, "landing %u: contact fitted %.2f ms before the trigger sample: the model started %d steps (%.1f ms) "
                "before it", (unsigned)e->landing_id, e->contact_lag_s * 1e3, (int)e->n_back,
             (double)e->n_back * r_to_double(e->model.dt_s) * 1e3);
    } else if (e->prof->model_start == RIG_START_AT_CONTACT) {
        note(e, "landing %u: no pre-trigger samples to fit the contact to: the model starts at the trigger sample",
             (unsigned)e->landing_id);
    }
}

static void landing_end(rig_engine *e, int state, const char *why)
{
    if (e->n_eval > 0 && e->landing_id >= 1 && e->landing_id <= RIG_EVAL_LANDINGS) {
        e->eval_final[e->landing_id - 1] = e->main_peak;
        e->eval_final[e->landing_id - 1].valid = (state == RIG_DONE);
        e->n_eval_landings = (int)e->landing_id;
    }
    e->state = state;
    e->unloaded_run = 0;
    note(e, "landing %u %s after %d samples: peak predicted Fz %.1f N at %d ms, peak shank torque %.1f N m%s",
         (unsigned)e->landing_id, why, (int)e->j, r_to_double(e->main_peak.peak_fz_n), (int)e->main_peak.peak_sample,
         r_to_double(e->main_peak.peak_torque_nm), e->data.num.events ? " (arithmetic saturated: flagged)" : "");
    if (state == RIG_FAULT) {
        e->n.landings_aborted++;
    }
}

/* ---- forecast ------------------------------------------------------------ */

static void forecast_publish(rig_engine *e, int64_t index, int held)
{
    rig_fc_result r;
    int got = 0;
    uint8_t flags = RIG_FLAG_RUNNING | (held ? RIG_FLAG_HELD : 0);
    memset(&r, 0, sizeof r);
    if (e->fc_mode == RIG_FC_THREAD) {
        got = rig_fc_worker_result(e->worker, e->fc_epoch, &r);
    } else {
        if (e->fc.running) {
            /* inline: the idle time before this sample did not suffice; finish
             * now (PRED_GRF of this sample is already out) */
            e->n.forecast_forced_steps += (uint64_t)rig_fc_remaining(&e->fc);
            rig_fc_run(&e->fc, 1L << 30);
        }
    }
    if (e->fc_mode != RIG_FC_THREAD && !e->fc.running && e->fc.r.valid) {
        r = e->fc.r;
        got = 1;
    }
    e->fc_pending = 0;
    if (!got) {
        e->n.forecasts_late++;
        note(e, "forecast of landing %u from sample %d not done at sample %d: published as not valid",
             (unsigned)e->landing_id, (int)(e->j - e->prof->forecast_every), (int)e->j);
        memset(&e->published, 0, sizeof e->published);
    } else {
        e->published = r;
        if (r.overflow) {
            e->n.forecast_overflow++;
            flags |= RIG_FLAG_OVERFLOW;
        }
    }
    flags |= risk_bits(e);
    e->n.pred_forecast++;
    send_out(e, RIG_ID_PRED_FORECAST, r_to_double(r.peak_fz_n), got ? (double)r.peak_sample : 0.0,
             r_to_double(r.peak_torque_nm), index, flags, held);
}

static void forecast_background(rig_engine *e)
{
    int f = e->prof->forecast_every;
    int32_t end = e->prof->landing_samples;
    if (f > 0 && e->j % f == 0 && e->j + f < end) {
        e->fc_epoch++;
        e->fc_pending = 1;
        e->n.forecasts++;
        if (e->fc_mode == RIG_FC_THREAD) {
            if (rig_fc_worker_post(e->worker, e->fc_epoch, &e->model, e->landing_id, &e->data, e->fc_from_ramp,
                                   e->models->n_sub, e->j, end, &e->main_peak) != 0) {
                e->n.forecasts_skipped++;
            }
        } else {
            rig_fc_begin(&e->fc, &e->model, &e->data, e->fc_from_ramp, e->models->n_sub, e->j, end, &e->main_peak);
            if (e->fc_mode == RIG_FC_SYNC) {
                rig_fc_run(&e->fc, 1L << 30);
            }
        }
    }
}

int rig_engine_idle(rig_engine *e, long max_steps)
{
    if (e->fc_mode != RIG_FC_INLINE || !e->fc.running) {
        return 0;
    }
    e->n.forecast_idle_steps += (uint64_t)(max_steps < rig_fc_remaining(&e->fc) ? max_steps : rig_fc_remaining(&e->fc));
    rig_fc_run(&e->fc, max_steps);
    return e->fc.running;
}

/* ---- one landing sample ------------------------------------------------- */

static void landing_sample(rig_engine *e, int64_t index, int held, int saturated)
{
    const rig_profile *p = e->prof;
    gm_data *d = &e->data;
    uint32_t events0 = d->num.events;
    real_t fz = 0;
    real_t fy = 0;
    real_t jrf_ankle = 0;
    real_t jrf_knee = 0;
    real_t torque = 0;
    double fz_n;
    uint8_t flags;
    int k;
    set_act_ext(e);
    for (k = 0; k < e->models->n_sub; ++k) {
        rig_model_step(&e->model, d, e->fc_from_ramp);
        if (k == 0) { /* the outputs at this sample's time, j ms after touchdown */
            fz = d->out.grf_vert_n;
            fy = d->out.grf_horiz_n;
            jrf_ankle = d->out.jrf_n[0];
            jrf_knee = d->out.jrf_n[1];
            torque = d->out.bone_torque_nm[0];
        }
    }
    rig_fc_track(&e->main_peak, fz, torque, e->j);
    flags = RIG_FLAG_RUNNING;
    if (d->num.events != events0) {
        if (e->n.overflow_samples == 0 || events0 == 0) {
            note(e, "landing %u sample %d: fixed-point saturation in the model (flags 0x%x, %u events so far): "
                    "frames flagged",
                 (unsigned)e->landing_id, (int)e->j, (unsigned)d->num.flags, (unsigned)d->num.events);
        }
        e->n.overflow_samples++;
        flags |= RIG_FLAG_OVERFLOW;
    }
    if (saturated) {
        flags |= RIG_FLAG_OVERFLOW;
    }
    if (held) {
        flags |= RIG_FLAG_HELD;
    }
    flags |= risk_bits(e);
    fz_n = plate_reading_fz_n(r_to_double(fz)); /* what the zeroed plate will read (plate_reading.h) */
    e->n.pred_grf++;
    send_out(e, RIG_ID_PRED_GRF, fz_n, r_to_double(fy) * p->plate_fy_sign, e->last_fz_n - fz_n, index, flags, held);
    if (p->internal_every > 0 && e->j % p->internal_every == 0) {
        e->n.pred_internal++;
        send_out(e, RIG_ID_PRED_INTERNAL, r_to_double(jrf_ankle), r_to_double(jrf_knee), r_to_double(torque), index,
                 flags, held);
    }
    if (p->forecast_every > 0 && e->j > 0 && e->j % p->forecast_every == 0 && e->fc_pending) {
        forecast_publish(e, index, held);
    }
    /* after the frames went out: begin the next forecast (its steps run in
     * the loop's idle time, or on the worker) */
    forecast_background(e);
    if (e->n_eval > 0 && e->landing_id >= 1 && e->landing_id <= RIG_EVAL_LANDINGS) {
        int b;
        for (b = 0; b < e->n_eval; ++b) {
            if (e->eval_base[b] == e->j) {
                rig_fc_begin(&e->eval_fc, &e->model, &e->data, e->fc_from_ramp, e->models->n_sub, e->j,
                             p->landing_samples, &e->main_peak);
                rig_fc_run(&e->eval_fc, 1L << 30);
                e->eval[e->landing_id - 1][b] = e->eval_fc.r;
            }
        }
    }
    e->j++;
    if (e->j >= p->landing_samples) {
        landing_end(e, RIG_DONE, "ended");
    }
}

/* ---- samples ---------------------------------------------------------------- */

static void handle_gap(rig_engine *e, int64_t first, int64_t count)
{
    int64_t k;
    e->n.gaps_seen += (uint64_t)count;
    if (e->state == RIG_LANDING && count > e->prof->max_gap_samples) {
        note(e, "landing %u: %lld samples missing from sample %lld (more than max_gap_ms %d): landing aborted",
             (unsigned)e->landing_id, (long long)count, (long long)first, e->prof->max_gap_samples);
        landing_end(e, RIG_FAULT, "aborted");
    }
    for (k = 0; k < count; ++k) {
        if (k < GAP_ACT_HOLD_MAX) {
            rig_act_step(&e->act, NULL);
        }
        if (e->state == RIG_LANDING) {
            e->n.held++;
            landing_sample(e, first + k, 1, 0);
        } else if (k >= GAP_ACT_HOLD_MAX) {
            break; /* nothing else changes while the samples are missing */
        }
    }
}

static void burst_check(rig_engine *e, int64_t t_us, int64_t index)
{
    if (e->last_t_us > 0 && t_us > 0 && t_us - e->last_t_us < 250) {
        e->fast_run++;
        if (e->fast_run + 1 >= e->prof->burst_samples && !e->fast_run_counted) {
            e->fast_run_counted = 1;
            e->n.bursts++;
            note(e, "burst: %d samples arrived less than 250 us apart, up to sample %lld", e->fast_run + 1,
                 (long long)index);
        }
    } else {
        e->fast_run = 0;
        e->fast_run_counted = 0;
    }
    e->last_t_us = t_us;
}

/* After a landing (or a plate that could not be zeroed): armed again,
 * with the plate re-zeroed, once it has been unloaded long enough. */
static void rearm_when_unloaded(rig_engine *e, int have_fz, int64_t index)
{
    if (have_fz && e->last_fz_n < e->prof->unload_threshold_n) {
        if (++e->unloaded_run >= e->prof->rearm_unloaded_samples) {
            e->state = RIG_ARMED;
            e->unloaded_run = 0;
            e->want_plate_reset = 1;
            note(e, "plate unloaded for %d samples at sample %lld: armed (plate re-zeroing)",
                 e->prof->rearm_unloaded_samples, (long long)index);
        }
    } else {
        e->unloaded_run = 0;
    }
}

void rig_engine_sample(rig_engine *e, const rig_processed *p)
{
    const rig_sample *s = p->sample;
    int64_t index = s->index;
    int have_fz = (s->parts & (1u << PART_FP_FORCE)) != 0;
    /* EMG is optional in a recording (hal/sample_asm.h) but is an input of
     * an EMG-driven profile: without it that profile's sample is held */
    int emg_needed = e->prof->act.source == RIG_ACT_EMG;
    unsigned emg_parts = (1u << PART_EMG_A) | (1u << PART_EMG_B);
    int complete = s->missing == 0 && (!emg_needed || (s->parts & emg_parts) == emg_parts);
    int saturated = s->saturated != 0;
    if (e->next_index >= 0 && index > e->next_index) {
        handle_gap(e, e->next_index, index - e->next_index);
    }
    if (e->next_index >= 0 && index < e->next_index) {
        return; /* the HAL emits in index order; never step backwards */
    }
    e->next_index = index + 1;
    e->n.samples++;
    burst_check(e, s->mono_us != 0 ? s->mono_us : s->t_us, index); /* the judged time (hal/sample_asm.h) */
    if (have_fz) {
        e->last_fz_n = p->force_n[2];
    }
    if (!complete) {
        e->n.incomplete++; /* the HAL held what is missing (EMG envelope; the force here) */
    }
    if (saturated) {
        e->n.saturated++;
    }
    rig_act_step(&e->act, p->emg_pct_mvc);
    switch (e->state) {
    case RIG_ARMED:
        if (p->plate_zero_failed) {
            /* a trigger the plate could not be zeroed for (hal/forceplate.h): zero again once it is unloaded */
            rearm_when_unloaded(e, have_fz, index);
        } else if (p->touchdown) {
            landing_start(e, p);
            if (emg_needed && (s->parts & emg_parts) != emg_parts) {
                note(e, "landing %u: no EMG in this sample (a plate-only recording?): the EMG-driven activation has "
                        "no input, its samples are held (flag bit 2); a profile with activation = ramps needs none",
                     (unsigned)e->landing_id);
            }
            landing_sample(e, index, !complete, saturated);
        }
        break;
    case RIG_LANDING:
        landing_sample(e, index, !complete, saturated);
        break;
    case RIG_DONE:
    case RIG_FAULT:
        rearm_when_unloaded(e, have_fz, index);
        break;
    default:
        break;
    }
}

void rig_engine_finish(rig_engine *e)
{
    if (e->state == RIG_LANDING) {
        /* the input ended inside the window: the landing still gets its line, saying so */
        landing_end(e, RIG_DONE, "ended with the input");
    }
}

void rig_engine_eval_forecasts(rig_engine *e, const int32_t *bases, int n)
{
    int i;
    e->n_eval = n < RIG_EVAL_BASES ? n : RIG_EVAL_BASES;
    for (i = 0; i < e->n_eval; ++i) {
        e->eval_base[i] = bases[i];
    }
}

/* ---- commands --------------------------------------------------------------- */

void rig_engine_cmd(rig_engine *e, const rig_msg *m)
{
    int cmd = (int)m->raw[0];
    int arg = (int)m->raw[1];
    const char *refused = NULL;
    e->n.commands++;
    switch (cmd) {
    case 1: /* arm */
        if (e->state == RIG_LANDING) {
            refused = "a landing is in progress";
            break;
        }
        e->state = RIG_ARMED;
        e->want_plate_reset = 1;
        note(e, "RIG_CMD arm: armed (plate re-zeroing)");
        break;
    case 2: /* disarm */
        if (e->state == RIG_LANDING) {
            landing_end(e, RIG_IDLE, "stopped by RIG_CMD disarm");
            e->n.landings_aborted++;
        }
        e->state = RIG_IDLE;
        note(e, "RIG_CMD disarm: idle");
        break;
    case 3: /* reset */
        if (e->state == RIG_LANDING) {
            refused = "a landing is in progress";
            break;
        }
        e->reset_requested = 1;
        e->state = RIG_ARMED;
        e->want_plate_reset = 1;
        td_clear(e);
        note(e, "RIG_CMD reset: counters restarted, armed (plate re-zeroing)");
        break;
    case 4: /* select trial profile */
        if (e->state == RIG_LANDING) {
            refused = "a landing is in progress";
        } else if (arg < 1 || arg > RIG_MAX_TRIALS || e->prof->select_to_trial[arg] < 0) {
            refused = "no such profile number in the profile's select.N list";
        } else {
            e->trial = e->prof->select_to_trial[arg];
            e->td_ready = 0; /* a TD model built for the old trial is rebuilt at touchdown */
            note(e, "RIG_CMD select %d: trial '%s' for the next landing", arg, e->prof->trial_name[e->trial]);
        }
        break;
    default:
        refused = "unknown command";
        break;
    }
    if (refused != NULL) {
        e->n.commands_refused++;
        note(e, "RIG_CMD %d (argument %d) refused: %s", cmd, arg, refused);
    }
}
