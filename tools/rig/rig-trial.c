/*
 * rig-trial.c — write a SYNTHETIC rig trial as a candump -l log: repeated
 * landings from the HAL's synthetic generator (host/rig/cycle.h, hal/rig_synth.c:
 * hand-made shapes, not measurements), optionally with the kinematics
 * system's TD_* frames before touchdown, operator commands, and injected
 * faults. A sidecar OUT.txt says that it is synthetic and how it was made.
 *
 *   rig-trial [--landings N] [--cycle-ms C] [--touchdown-ms T] [--unload-ms U] [--seed S]
 *             [--iface NAME] [--td TRIAL] [--td-landings L,L,...] [--td-groups body,angles,rates]
 *             [--td-before-ms MS] [--td-v-down MPS]
 *             [--cmd SAMPLE:CMD[:ARG]] [--gap SAMPLE:N] [--drop SAMPLE[:ID]] [--dup SAMPLE[:ID]]
 *             [--late SAMPLE:ID:DELAY] [--burst SAMPLE:N] [--error-frame SAMPLE] [--saturate SAMPLE]
 *             OUT.log
 *
 * Samples are numbered from 0 over the whole log; landing L (1-based)
 * touches down at sample (L-1)*C + T. ID is hexadecimal (default 100,
 * FP_FORCE). Fault options may repeat (up to 64 of each).
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/candump_log.h"
#include "hal/rig_bus.h"
#include "host/model/gm_load.h"
#include "host/model/touchdown.h"
#include "host/rig/cycle.h"
#include "host/model/numtext.h"

#define MAX_FAULTS 64

typedef struct fault {
    long sample;
    long n;        /* gap / burst length, late delay */
    unsigned id;
    int cmd;
    int arg;
} fault;

typedef struct flist {
    fault f[MAX_FAULTS];
    int n;
} flist;

typedef struct entry {
    hal_can_frame f;
    long order;    /* generation order: ties in time keep it */
} entry;

static entry *entries;
static long n_entries;
static long cap_entries;

static void add(const hal_can_frame *f)
{
    if (n_entries == cap_entries) {
        long cap = cap_entries ? 2 * cap_entries : 65536;
        entry *p = realloc(entries, (size_t)cap * sizeof *p);
        if (p == NULL) {
            fprintf(stderr, "rig-trial: out of memory\n");
            exit(1);
        }
        entries = p;
        cap_entries = cap;
    }
    entries[n_entries].f = *f;
    entries[n_entries].order = n_entries;
    n_entries++;
}

static int cmp_entry(const void *a, const void *b)
{
    const entry *x = a;
    const entry *y = b;
    if (x->f.t_us != y->f.t_us) {
        return x->f.t_us < y->f.t_us ? -1 : 1;
    }
    return x->order < y->order ? -1 : (x->order > y->order);
}

/* "A[:B[:C]]" into v[]; field i is hexadecimal if bit i of hexmask is set.
 * Returns the number of fields, 0 if malformed. */
static int fields(const char *s, long v[3], unsigned hexmask)
{
    int n = 0;
    const char *p = s;
    while (n < 3) {
        char *end;
        v[n] = strtol(p, &end, (hexmask >> n) & 1u ? 16 : 10);
        if (end == p || v[n] < 0) {
            return 0;
        }
        n++;
        if (*end == '\0') {
            return n;
        }
        if (*end != ':') {
            return 0;
        }
        p = end + 1;
    }
    return 0;
}

/* opt: which option (its fields: cmd S:CMD[:ARG], gap/burst S:N, drop/dup S[:ID],
 * late S:ID:DELAY, error-frame/saturate S) */
static int parse_fault(const char *s, fault *out, const char *opt)
{
    long v[3] = { 0, 0, 0 };
    int n;
    int ok;
    memset(out, 0, sizeof *out);
    out->id = 0x100;
    if (!strcmp(opt, "drop") || !strcmp(opt, "dup") || !strcmp(opt, "late")) {
        n = fields(s, v, 2u);
    } else {
        n = fields(s, v, 0u);
    }
    out->sample = v[0];
    if (!strcmp(opt, "cmd")) {
        ok = n >= 2;
        out->cmd = (int)v[1];
        out->arg = (int)v[2];
    } else if (!strcmp(opt, "gap") || !strcmp(opt, "burst")) {
        ok = n == 2 && v[1] >= 1;
        out->n = v[1];
    } else if (!strcmp(opt, "drop") || !strcmp(opt, "dup")) {
        ok = n >= 1 && n <= 2;
        if (n == 2) {
            out->id = (unsigned)v[1];
        }
    } else if (!strcmp(opt, "late")) {
        ok = n == 3 && v[2] >= 1;
        out->id = (unsigned)v[1];
        out->n = v[2];
    } else {
        ok = n == 1;
    }
    if (!ok) {
        fprintf(stderr, "rig-trial: bad --%s '%s' (see the header of tools/rig/rig-trial.c)\n", opt, s);
    }
    return ok;
}

static void push(flist *l, const fault *f)
{
    if (l->n < MAX_FAULTS) {
        l->f[l->n++] = *f;
    }
}

static int in_list(const flist *l, long k, unsigned id, int use_id)
{
    int i;
    for (i = 0; i < l->n; ++i) {
        if (l->f[i].sample == k && (!use_id || l->f[i].id == id)) {
            return i + 1;
        }
    }
    return 0;
}

static void td_frames(const gm_spec *s, double v_down, const int groups[3], int64_t t_us)
{
    const double deg = 180.0 / M_PI;
    double body[4];
    double angles[4];
    double rates[4];
    const double *vals[3];
    int g;
    body[0] = -v_down;
    body[1] = s->td.v_horiz_mps;
    body[2] = 90.0 - s->q0[6] * deg;
    body[3] = -s->qd0[6] * deg;
    angles[0] = s->td.shoulder_deg;
    angles[1] = s->td.hip_deg;
    angles[2] = s->td.knee_deg;
    angles[3] = s->td.ankle_deg;
    rates[0] = s->td.shoulder_dps;
    rates[1] = s->td.hip_dps;
    rates[2] = s->td.knee_dps;
    rates[3] = s->td.ankle_dps;
    vals[0] = body;
    vals[1] = angles;
    vals[2] = rates;
    for (g = 0; g < 3; ++g) {
        hal_can_frame f;
        if (!groups[g]) {
            continue;
        }
        rig_encode(rig_message_by_id(RIG_ID_TD_BODY + (uint32_t)g), vals[g], &f);
        f.t_us = t_us + 100 * g;
        add(&f);
    }
}

/* everything the command line asks for */
typedef struct trial_opts {
    flist gaps, drops, dups, lates, bursts, errs, sats, cmds;
    rig_cycle_config cc;
    int landings;
    const char *iface;
    const char *td_trial;
    char td_landings[256];   /* ",L,L," or "" for every landing */
    int groups[3];           /* TD_BODY, TD_ANGLES, TD_RATES */
    int td_before_ms;
    double td_v_down;        /* m/s; < 0: the trial's own */
    const char *out_path;
} trial_opts;

static void usage(void)
{
    printf("usage: rig-trial [--landings N] [--cycle-ms C] [--touchdown-ms T] [--unload-ms U] [--seed S]\n"
           "  [--iface NAME] [--td TRIAL] [--td-landings L,..] [--td-groups body,angles,rates]\n"
           "  [--td-before-ms MS] [--td-v-down MPS] [--cmd SAMPLE:CMD[:ARG]] [--gap SAMPLE:N]\n"
           "  [--drop SAMPLE[:ID]] [--dup SAMPLE[:ID]] [--late SAMPLE:ID:DELAY] [--burst SAMPLE:N]\n"
           "  [--error-frame SAMPLE] [--saturate SAMPLE] OUT.log\n"
           "Writes a SYNTHETIC rig trial (and OUT.log.txt saying so); see tools/rig/rig-trial.c.\n");
}

/* a fault option into its list; 0 if malformed (reported) */
static int fault_opt(flist *l, const char *arg, const char *name)
{
    fault f;
    if (!parse_fault(arg, &f, name)) {
        return 0;
    }
    push(l, &f);
    return 1;
}

#define OPT_OK 0
#define OPT_USAGE 2

/* a whole number in [lo, hi] (strict: host/model/numtext.h); OPT_OK or OPT_USAGE (reported) */
static int int_opt(const char *name, const char *arg, long lo, long hi, int *out)
{
    long v;
    numtext_status st = numtext_long(arg, &v);
    if (st != NUMTEXT_OK || v < lo || v > hi) {
        fprintf(stderr, "rig-trial: %s '%s' %s (a whole number in [%ld, %ld])\n", name, arg,
                st != NUMTEXT_OK ? numtext_problem(st) : "is out of range", lo, hi);
        return OPT_USAGE;
    }
    *out = (int)v;
    return OPT_OK;
}

/* the numeric and naming options; OPT_OK or OPT_USAGE (reported) */
static int value_opt(int opt, const char *arg, trial_opts *o)
{
    int seed = 0;
    double v = 0.0;
    switch (opt) {
    case 'n': return int_opt("--landings", arg, 1, 100000, &o->landings);
    case 'c': return int_opt("--cycle-ms", arg, 1, 3600000, &o->cc.cycle_ms);
    case 't': return int_opt("--touchdown-ms", arg, 0, 3600000, &o->cc.touchdown_ms);
    case 'u': return int_opt("--unload-ms", arg, 0, 3600000, &o->cc.unload_ms);
    case 'r':
        if (int_opt("--seed", arg, 0, 2147483647L, &seed) != OPT_OK) {
            return OPT_USAGE;
        }
        o->cc.seed = (uint64_t)seed;
        return OPT_OK;
    case 'i': o->iface = arg; return OPT_OK;
    case 'T': o->td_trial = arg; return OPT_OK;
    case 'L': snprintf(o->td_landings, sizeof o->td_landings, ",%s,", arg); return OPT_OK;
    case 'G':
        o->groups[0] = strstr(arg, "body") != NULL;
        o->groups[1] = strstr(arg, "angles") != NULL;
        o->groups[2] = strstr(arg, "rates") != NULL;
        return OPT_OK;
    case 'B': return int_opt("--td-before-ms", arg, 0, 3600000, &o->td_before_ms);
    case 'V':
        if (numtext_real(arg, &v) != NUMTEXT_OK || !(v >= 0.0 && v <= 100.0)) {
            fprintf(stderr, "rig-trial: --td-v-down '%s' is not a speed in [0, 100] m/s\n", arg);
            return OPT_USAGE;
        }
        o->td_v_down = v;
        return OPT_OK;
    default: return OPT_USAGE;
    }
}

/* one option; OPT_OK, OPT_USAGE, or -1 after --help */
static int one_opt(int opt, const char *arg, trial_opts *o)
{
    switch (opt) {
    case 'C': return fault_opt(&o->cmds, arg, "cmd") ? OPT_OK : OPT_USAGE;
    case 'g': return fault_opt(&o->gaps, arg, "gap") ? OPT_OK : OPT_USAGE;
    case 'd': return fault_opt(&o->drops, arg, "drop") ? OPT_OK : OPT_USAGE;
    case 'D': return fault_opt(&o->dups, arg, "dup") ? OPT_OK : OPT_USAGE;
    case 'l': return fault_opt(&o->lates, arg, "late") ? OPT_OK : OPT_USAGE;
    case 'b': return fault_opt(&o->bursts, arg, "burst") ? OPT_OK : OPT_USAGE;
    case 'e': return fault_opt(&o->errs, arg, "error-frame") ? OPT_OK : OPT_USAGE;
    case 's': return fault_opt(&o->sats, arg, "saturate") ? OPT_OK : OPT_USAGE;
    case 'h': usage(); return -1;
    case '?': fprintf(stderr, "rig-trial: bad option (see --help)\n"); return OPT_USAGE;
    default: return value_opt(opt, arg, o);
    }
}

static int parse_opts(int argc, char **argv, trial_opts *o)
{
    static const struct option opts[] = {
        { "landings", required_argument, NULL, 'n' }, { "cycle-ms", required_argument, NULL, 'c' },
        { "touchdown-ms", required_argument, NULL, 't' }, { "unload-ms", required_argument, NULL, 'u' },
        { "seed", required_argument, NULL, 'r' }, { "iface", required_argument, NULL, 'i' },
        { "td", required_argument, NULL, 'T' }, { "td-landings", required_argument, NULL, 'L' },
        { "td-groups", required_argument, NULL, 'G' }, { "td-before-ms", required_argument, NULL, 'B' },
        { "td-v-down", required_argument, NULL, 'V' }, { "cmd", required_argument, NULL, 'C' },
        { "gap", required_argument, NULL, 'g' }, { "drop", required_argument, NULL, 'd' },
        { "dup", required_argument, NULL, 'D' }, { "late", required_argument, NULL, 'l' },
        { "burst", required_argument, NULL, 'b' }, { "error-frame", required_argument, NULL, 'e' },
        { "saturate", required_argument, NULL, 's' }, { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 } };
    int opt;
    memset(o, 0, sizeof *o);
    o->cc.cycle_ms = 1000;
    o->cc.touchdown_ms = 400;
    o->cc.unload_ms = 800;
    o->landings = 2;
    o->iface = "can0";
    o->groups[0] = o->groups[1] = o->groups[2] = 1;
    o->td_before_ms = 50;
    o->td_v_down = -1.0;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        int r = one_opt(opt, optarg, o);
        if (r != OPT_OK) {
            return r;
        }
    }
    if (optind + 1 != argc) {
        fprintf(stderr, "rig-trial: need exactly one OUT.log (see --help)\n");
        return OPT_USAGE;
    }
    o->out_path = argv[optind];
    return OPT_OK;
}

static int in_gap(const flist *gaps, long k)
{
    int g;
    for (g = 0; g < gaps->n; ++g) {
        if (k >= gaps->f[g].sample && k < gaps->f[g].sample + gaps->f[g].n) {
            return 1;
        }
    }
    return 0;
}

/* a burst: held back by a stall, then released together just before the last one's time */
static void apply_bursts(const flist *bursts, const rig_cycle *cyc, long k, hal_can_frame f[4])
{
    int b;
    int j;
    for (b = 0; b < bursts->n; ++b) {
        long s0 = bursts->f[b].sample;
        long n = bursts->f[b].n;
        if (k >= s0 && k < s0 + n) {
            for (j = 0; j < 4; ++j) {
                f[j].t_us = cyc->cfg.t0_us + (int64_t)(s0 + n - 1) * 1000 + (int64_t)(k - s0) * 40 + j * 5;
            }
        }
    }
}

/* the sample's four sensor frames, each dropped, delayed or duplicated as asked */
static void add_sensor_frames(const trial_opts *o, const rig_cycle *cyc, long k, const hal_can_frame f[4])
{
    int j;
    for (j = 0; j < 4; ++j) {
        int li;
        if (in_list(&o->drops, k, f[j].id, 1)) {
            continue;
        }
        li = in_list(&o->lates, k, f[j].id, 1);
        if (li) {
            hal_can_frame late = f[j];
            late.t_us = cyc->cfg.t0_us + (k + o->lates.f[li - 1].n) * 1000 + 500;
            add(&late);
            continue;
        }
        add(&f[j]);
        if (in_list(&o->dups, k, f[j].id, 1)) {
            hal_can_frame d = f[j];
            d.t_us += 50;
            add(&d);
        }
    }
}

/* an error frame and the operator commands due at sample k */
static void add_extra_frames(const trial_opts *o, const rig_cycle *cyc, long k)
{
    int i;
    if (in_list(&o->errs, k, 0, 0)) {
        hal_can_frame e;
        memset(&e, 0, sizeof e);
        e.id = 0x004; /* CAN_ERR_CRTL: controller problem */
        e.flags = HAL_CAN_FLAG_ERR;
        e.len = 8;
        e.data[1] = 0x04; /* CAN_ERR_CRTL_RX_WARNING */
        e.t_us = cyc->cfg.t0_us + k * 1000 + 700;
        add(&e);
    }
    for (i = 0; i < o->cmds.n; ++i) {
        if (o->cmds.f[i].sample == k) {
            double v[2];
            hal_can_frame c;
            v[0] = o->cmds.f[i].cmd;
            v[1] = o->cmds.f[i].arg;
            rig_encode(rig_message_by_id(RIG_ID_RIG_CMD), v, &c);
            c.t_us = cyc->cfg.t0_us + k * 1000 + 800;
            add(&c);
        }
    }
}

static void add_sample(const trial_opts *o, rig_cycle *cyc, long k)
{
    hal_can_frame f[4];
    rig_cycle_sample(cyc, k, f);
    if (in_gap(&o->gaps, k)) {
        return;
    }
    apply_bursts(&o->bursts, cyc, k, f);
    if (in_list(&o->sats, k, 0, 0)) {
        f[0].data[4] = 0xFF;
        f[0].data[5] = 0x7F;
        f[0].data[7] |= 1u;
    }
    add_sensor_frames(o, cyc, k, f);
    add_extra_frames(o, cyc, k);
}

/* the kinematics system's TD_* frames td_before_ms before each chosen landing */
static void add_td_frames(const trial_opts *o, const rig_cycle *cyc, const gm_spec *spec)
{
    int l;
    for (l = 1; l <= o->landings; ++l) {
        char key[16];
        long td_sample = (long)(l - 1) * cyc->cfg.cycle_ms + cyc->cfg.touchdown_ms - o->td_before_ms;
        snprintf(key, sizeof key, ",%d,", l);
        if (o->td_landings[0] != '\0' && strstr(o->td_landings, key) == NULL) {
            continue;
        }
        if (td_sample >= 0) {
            td_frames(spec, o->td_v_down, o->groups, cyc->cfg.t0_us + td_sample * 1000 + 500);
        }
    }
}

/* the frames in time order as a candump -l log; 0 or 1 (reported) */
static int write_log(const trial_opts *o)
{
    long i;
    FILE *out;
    qsort(entries, (size_t)n_entries, sizeof *entries, cmp_entry);
    out = fopen(o->out_path, "w");
    if (out == NULL) {
        perror(o->out_path);
        return 1;
    }
    for (i = 0; i < n_entries; ++i) {
        char line[CANDUMP_LINE_MAX];
        int len = candump_format_line(line, sizeof line, &entries[i].f, o->iface);
        if (len < 0 || fwrite(line, 1, (size_t)len, out) != (size_t)len) {
            fprintf(stderr, "rig-trial: write error\n");
            fclose(out);
            return 1;
        }
    }
    return fclose(out) == 0 ? 0 : 1;
}

/* OUT.log.txt: that the trial is synthetic, and how it was made */
static int write_sidecar(const trial_opts *o, const rig_cycle *cyc, long n_samples, int argc, char **argv)
{
    char side[1024];
    FILE *out;
    int i;
    snprintf(side, sizeof side, "%s.txt", o->out_path);
    out = fopen(side, "w");
    if (out == NULL) {
        perror(side);
        return 1;
    }
    fprintf(out, "SYNTHETIC DATA - NOT A MEASUREMENT.\n"
                 "%s was generated by tools/rig/rig-trial (host/rig/cycle.c on hal/rig_synth.c: hand-made\n"
                 "force-plate and EMG shapes with pseudo-random noise). It was not recorded on any rig.\n\n"
                 "command:",
            o->out_path);
    for (i = 0; i < argc; ++i) {
        fprintf(out, " %s", argv[i]);
    }
    fprintf(out, "\nframes: %ld, samples: %ld, landings: %d (cycle %d ms, touchdown at %d ms, unload at %d ms)\n",
            n_entries, n_samples, o->landings, cyc->cfg.cycle_ms, cyc->cfg.touchdown_ms, cyc->cfg.unload_ms);
    if (o->td_trial != NULL) {
        fprintf(out, "TD_* frames from trial %s's touchdown state (vertical velocity %.3f m/s), %d ms before touchdown\n",
                o->td_trial, o->td_v_down, o->td_before_ms);
    }
    return fclose(out) == 0 ? 0 : 1;
}

int main(int argc, char **argv)
{
    static trial_opts o;
    static gm_spec spec;
    rig_cycle cyc;
    long n_samples;
    long k;
    int r = parse_opts(argc, argv, &o);
    if (r != OPT_OK) {
        return r < 0 ? 0 : 2;
    }
    if (rig_cycle_init(&cyc, &o.cc) != 0) {
        fprintf(stderr, "rig-trial: the cycle does not fit (touchdown < unload <= cycle, cycle - unload <= touchdown)\n");
        return 2;
    }
    if (o.td_trial != NULL) {
        gm_trial_refs refs;
        if (gm_load(NULL, o.td_trial, 3, &spec, &refs) != 0) {
            return 2;
        }
        gm_touchdown_d(&spec);
        if (o.td_v_down < 0.0) {
            o.td_v_down = spec.td.v_down_mps;
        }
    }
    n_samples = (long)o.landings * cyc.cfg.cycle_ms;
    for (k = 0; k < n_samples; ++k) {
        add_sample(&o, &cyc, k);
    }
    if (o.td_trial != NULL) {
        add_td_frames(&o, &cyc, &spec);
    }
    r = write_log(&o) || write_sidecar(&o, &cyc, n_samples, argc, argv);
    free(entries);
    return r;
}
