/*
 * profile.c — reading a live-rig profile (profile.h, keys in host/rig/README.md).
 */
#include "profile.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host/model/data_src.h"
#include "host/model/gm_load.h"
#include "host/model/ini.h"
#include "host/model/gm_build.h"
#include "host/model/touchdown.h"
#include "host/model/numtext.h"

const char *const rig_muscle_names[GM_NM] = {
    "ankle_ext", "ankle_flex", "knee_ext", "knee_flex", "hip_ext", "hip_flex", "shoulder_ext", "shoulder_flex",
};

/* default EMG -> muscle map (host/rig/README.md explains the choice) */
static const char *const default_map[GM_NM] = {
    "gastrocnemius",
    "tibialis_anterior",
    "0.6 vastus_lateralis + 0.4 rectus_femoris",
    "0.7 biceps_femoris + 0.3 gastrocnemius",
    "0.6 gluteus_maximus + 0.4 biceps_femoris",
    "rectus_femoris",
    "ramp",
    "ramp",
};

static int emg_index(const char *name, size_t n)
{
    int c;
    for (c = 0; c < RIG_N_EMG; ++c) {
        if (strlen(rig_emg_names[c]) == n && strncmp(rig_emg_names[c], name, n) == 0) {
            return c;
        }
    }
    return -1;
}

/* "ramp" | TERM { "+" TERM } with TERM = [WEIGHT] EMG_NAME. Returns 1 if
 * valid; on error *why says what is wrong. */
static int parse_map(const char *s, double w[RIG_N_EMG], int *from_ramp, const char **why)
{
    const char *p = s;
    int c;
    for (c = 0; c < RIG_N_EMG; ++c) {
        w[c] = 0.0;
    }
    *from_ramp = 0;
    while (isspace((unsigned char)*p)) {
        p++;
    }
    if (strcmp(p, "ramp") == 0) {
        *from_ramp = 1;
        return 1;
    }
    for (;;) {
        double weight = 1.0;
        const char *name;
        int idx;
        while (isspace((unsigned char)*p)) {
            p++;
        }
        if (isdigit((unsigned char)*p) || *p == '.') {
            const char *end;
            if (numtext_scan(p, &end, &weight) != NUMTEXT_OK || !(weight >= 0.0) || weight > 10.0) {
                *why = "a weight must be a number in [0, 10]";
                return 0;
            }
            p = end;
            while (isspace((unsigned char)*p)) {
                p++;
            }
        }
        name = p;
        while (isalnum((unsigned char)*p) || *p == '_') {
            p++;
        }
        idx = emg_index(name, (size_t)(p - name));
        if (idx < 0) {
            *why = "unknown EMG channel (gastrocnemius, tibialis_anterior, biceps_femoris, vastus_lateralis, "
                   "rectus_femoris, gluteus_maximus) or 'ramp'";
            return 0;
        }
        w[idx] += weight;
        while (isspace((unsigned char)*p)) {
            p++;
        }
        if (*p == '\0') {
            return 1;
        }
        if (*p != '+') {
            *why = "expected '+' between terms";
            return 0;
        }
        p++;
    }
}

static int get_int(ini_doc *d, const char *sec, const char *key, double lo, double hi, int dflt)
{
    double v = dflt;
    if (ini_get_number(d, sec, key, 0, lo, hi, &v)) {
        const ini_entry *e = ini_find(d, sec, key);
        if (v != floor(v)) {
            ini_error(d, e != NULL ? e->line : 0, "[%s] %s must be a whole number, not %g", sec, key, v);
        }
    }
    return (int)v;
}

static double get_num(ini_doc *d, const char *sec, const char *key, double lo, double hi, double dflt)
{
    double v = dflt;
    ini_get_number(d, sec, key, 0, lo, hi, &v);
    return v;
}

static int get_enum(ini_doc *d, const char *sec, const char *key, const char *const *words, int dflt)
{
    int v = dflt;
    ini_get_enum(d, sec, key, 0, words, &v);
    return v;
}

static void read_activation(ini_doc *d, rig_profile *p)
{
    static const char *const sources[] = { "ramps", "emg", NULL };
    rig_act_config *a = &p->act;
    int i;
    int c;
    a->source = get_enum(d, "rig", "activation", sources, RIG_ACT_RAMPS);
    p->envelope_fc_hz = get_num(d, "emg", "envelope_fc_hz", 0.5, 100.0, 6.0);
    for (c = 0; c < RIG_N_EMG; ++c) {
        char key[64];
        snprintf(key, sizeof key, "mvc_uv.%s", rig_emg_names[c]);
        p->mvc_uv[c] = 0.0;
        ini_get_number(d, "emg", key, a->source == RIG_ACT_EMG, 1.0, 30000.0, &p->mvc_uv[c]);
    }
    a->tau_act_s = get_num(d, "activation", "tau_act_ms", 0.0, 1000.0, 15.0) / 1000.0;
    a->tau_deact_s = get_num(d, "activation", "tau_deact_ms", 0.0, 1000.0, 50.0) / 1000.0;
    a->emd_samples = get_int(d, "activation", "emd_ms", 0, RIG_MAX_EMD_SAMPLES, 25);
    a->scale = get_num(d, "activation", "scale", 0.0, 2.0, 2.0);
    a->floor = get_num(d, "activation", "floor", 0.0, 2.0, 0.05);
    for (i = 0; i < GM_NM; ++i) {
        char key[64];
        char text[INI_VALUE_MAX];
        const char *why = NULL;
        snprintf(key, sizeof key, "map.%s", rig_muscle_names[i]);
        snprintf(text, sizeof text, "%s", default_map[i]);
        ini_get_string(d, "activation", key, 0, text, sizeof text);
        if (!parse_map(text, a->weight[i], &a->from_ramp[i], &why)) {
            const ini_entry *e = ini_find(d, "activation", key);
            ini_error(d, e != NULL ? e->line : 0, "[activation] %s = '%s': %s", key, text, why);
        }
    }
}

static void read_rig(ini_doc *d, rig_profile *p)
{
    static const char *const modes[] = { "inline", "thread", NULL };
    static const char *const locks[] = { "no", "yes", "required", NULL };
    static const char *const starts[] = { "armed", "idle", NULL };
    static const char *const model_starts[] = { "contact", "trigger", NULL };
    int n;
    double sign;
    p->model = get_int(d, "rig", "model", 1, 3, 3);
    p->n_trials = 1;
    snprintf(p->trial_name[0], sizeof p->trial_name[0], "handspring");
    ini_get_string(d, "rig", "trial", 1, p->trial_name[0], sizeof p->trial_name[0]);
    for (n = 0; n <= RIG_MAX_TRIALS; ++n) {
        p->select_to_trial[n] = -1;
    }
    p->select_to_trial[1] = 0;
    for (n = 1; n <= RIG_MAX_TRIALS; ++n) {
        char key[32];
        char name[96];
        int t;
        snprintf(key, sizeof key, "select.%d", n);
        if (!ini_get_string(d, "rig", key, 0, name, sizeof name)) {
            continue;
        }
        for (t = 0; t < p->n_trials && strcmp(p->trial_name[t], name) != 0; ++t) {
        }
        if (t == p->n_trials) {
            snprintf(p->trial_name[t], sizeof p->trial_name[t], "%s", name);
            p->n_trials++;
        }
        p->select_to_trial[n] = t;
    }
    p->landing_samples = get_int(d, "rig", "landing_ms", 2, 2000, 100);
    p->forecast_every = get_int(d, "rig", "forecast_every", 0, 1000, 10);
    p->internal_every = get_int(d, "rig", "internal_every", 0, 1000, 10);
    p->forecast_mode = get_enum(d, "rig", "forecast_mode", modes, RIG_FC_INLINE);
    p->risk_shank_torque_nm = get_num(d, "rig", "risk_shank_torque_nm", 0.0, 1e5, 300.0);
    sign = get_num(d, "rig", "plate_fy_sign", -1.0, 1.0, 1.0);
    if (sign != 1.0 && sign != -1.0) {
        const ini_entry *e = ini_find(d, "rig", "plate_fy_sign");
        ini_error(d, e != NULL ? e->line : 0, "[rig] plate_fy_sign must be 1 or -1, not %g", sign);
    }
    p->plate_fy_sign = sign;
    p->assembly_window = get_int(d, "rig", "assembly_window", 1, SAMPLE_ASM_MAX_WINDOW, 4);
    p->td_max_age_samples = get_int(d, "rig", "td_max_age_ms", 1, 10000, 500);
    p->rearm_unloaded_samples = get_int(d, "rig", "rearm_unloaded_ms", 1, 60000, 100);
    p->unload_threshold_n = get_num(d, "rig", "unload_threshold_n", 1.0, 1000.0, 25.0);
    p->max_gap_samples = get_int(d, "rig", "max_gap_ms", 1, 1000, 50);
    p->burst_samples = get_int(d, "rig", "burst_samples", 2, 1000, 4);
    p->start_state = get_enum(d, "rig", "start", starts, RIG_START_ARMED);
    p->model_start = get_enum(d, "rig", "model_start", model_starts, RIG_START_AT_CONTACT);
    p->contact_max_samples = get_int(d, "rig", "contact_max_ms", 1, 100, 20);
    p->status_period_ms = get_int(d, "rig", "status_period_ms", 10, 10000, 100);
    p->plate_threshold_n = get_num(d, "plate", "threshold_n", 1.0, 1000.0, 25.0);
    p->plate_zero_window = get_int(d, "plate", "zero_window", 1, 2000, 200);
    p->plate_pretrigger = get_int(d, "plate", "pretrigger", 1, 1000, 100);
    p->plate_zero_min = get_int(d, "plate", "zero_min", 1, 2000, 20);
    p->lock_memory = get_enum(d, "realtime", "lock_memory", locks, RIG_LOCK_YES);
    p->fifo_priority = get_int(d, "realtime", "sched_fifo_priority", 0, 99, 0);
    p->rcvbuf_bytes = get_int(d, "realtime", "rcvbuf_bytes", 0, 1 << 30, 4 << 20);
    p->recorder_queue = get_int(d, "realtime", "recorder_queue", 4, 1 << 24, 16384);
}

/* the profile text: a file if one exists at path, else an embedded data/rig/NAME.ini */
static int load_doc(ini_doc *d, const char *path, const char *data_root)
{
    FILE *f = fopen(path, "r");
    char rel[512];
    if (f != NULL) {
        fclose(f);
        return ini_load_file(d, path);
    }
    if (strchr(path, '/') == NULL) {
        snprintf(rel, sizeof rel, "data/rig/%s%s", path, strstr(path, ".ini") != NULL ? "" : ".ini");
        if (data_root != NULL || data_embedded_text(rel) != NULL) {
            return data_load(d, data_root, rel);
        }
    }
    return ini_load_file(d, path); /* reports "cannot read" with the path */
}

static int build_models(rig_profile *p, const char *data_root, rig_models *ms)
{
    static gm_data scratch; /* for the onset tables (profile load is not real time) */
    int errors = 0;
    int t;
    for (t = 0; t < p->n_trials; ++t) {
        gm_trial_refs refs;
        gm_spec *s = &ms->spec[t];
        double n;
        if (gm_load(data_root, p->trial_name[t], p->model, s, &refs) != 0) {
            fprintf(stderr, "%s: trial '%s' (model %d) could not be loaded\n", p->path, p->trial_name[t], p->model);
            errors++;
            continue;
        }
        gm_touchdown_d(s);
        /* an integer number of model steps per 1 ms sample */
        n = floor(0.001 / s->dt_s + 0.5);
        if (n < 1.0 || fabs(n * s->dt_s - 0.001) > 1e-12) {
            fprintf(stderr, "%s: model %d steps %g s, not a whole fraction of the 1 ms sample\n", p->path, p->model,
                    s->dt_s);
            errors++;
            continue;
        }
        ms->n_sub = (int)n;
        gm_build(s, &ms->model[t]);
        /* the plate force from the contact, over the longest lag the contact is fitted to (+1 ms) */
        rig_onset_compute(&ms->model[t], &scratch, (int)((p->contact_max_samples + 1) * n) + 1, &ms->onset[t]);
    }
    return errors;
}

int rig_profile_load(const char *path, const char *data_root, rig_profile *p, rig_models *ms)
{
    ini_doc d;
    int errors;
    memset(p, 0, sizeof *p);
    memset(ms, 0, sizeof *ms);
    snprintf(p->path, sizeof p->path, "%s", path);
    errors = load_doc(&d, path, data_root);
    if (errors == 0) {
        read_rig(&d, p);
        read_activation(&d, p);
        ini_report_unused(&d, NULL);
        if (p->forecast_every > 0 && p->forecast_every >= p->landing_samples) {
            ini_error(&d, 0, "[rig] forecast_every (%d) must be shorter than landing_ms (%d) or 0", p->forecast_every,
                      p->landing_samples);
        }
        errors = d.errors;
    }
    ini_free(&d);
    if (errors == 0) {
        errors = build_models(p, data_root, ms);
    }
    return errors;
}
