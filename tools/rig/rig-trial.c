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

int main(int argc, char **argv)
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
    static flist gaps, drops, dups, lates, bursts, errs, sats, cmds;
    static gm_spec spec;
    rig_cycle_config cc;
    rig_cycle cyc;
    int landings = 2;
    const char *iface = "can0";
    const char *td_trial = NULL;
    char td_landings[256] = "";
    int groups[3] = { 1, 1, 1 };
    int td_before_ms = 50;
    double td_v_down = -1.0;
    long n_samples;
    long k;
    long i;
    int opt;
    FILE *out;
    char side[1024];
    memset(&cc, 0, sizeof cc);
    cc.cycle_ms = 1000;
    cc.touchdown_ms = 400;
    cc.unload_ms = 800;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        fault f;
        int ok = 1;
        switch (opt) {
        case 'n': landings = atoi(optarg); break;
        case 'c': cc.cycle_ms = atoi(optarg); break;
        case 't': cc.touchdown_ms = atoi(optarg); break;
        case 'u': cc.unload_ms = atoi(optarg); break;
        case 'r': cc.seed = strtoull(optarg, NULL, 10); break;
        case 'i': iface = optarg; break;
        case 'T': td_trial = optarg; break;
        case 'L': snprintf(td_landings, sizeof td_landings, ",%s,", optarg); break;
        case 'G':
            groups[0] = strstr(optarg, "body") != NULL;
            groups[1] = strstr(optarg, "angles") != NULL;
            groups[2] = strstr(optarg, "rates") != NULL;
            break;
        case 'B': td_before_ms = atoi(optarg); break;
        case 'V': td_v_down = atof(optarg); break;
        case 'C': ok = parse_fault(optarg, &f, "cmd"); push(&cmds, &f); break;
        case 'g': ok = parse_fault(optarg, &f, "gap"); push(&gaps, &f); break;
        case 'd': ok = parse_fault(optarg, &f, "drop"); push(&drops, &f); break;
        case 'D': ok = parse_fault(optarg, &f, "dup"); push(&dups, &f); break;
        case 'l': ok = parse_fault(optarg, &f, "late"); push(&lates, &f); break;
        case 'b': ok = parse_fault(optarg, &f, "burst"); push(&bursts, &f); break;
        case 'e': ok = parse_fault(optarg, &f, "error-frame"); push(&errs, &f); break;
        case 's': ok = parse_fault(optarg, &f, "saturate"); push(&sats, &f); break;
        case 'h':
            printf("usage: rig-trial [--landings N] [--cycle-ms C] [--touchdown-ms T] [--unload-ms U] [--seed S]\n"
                   "  [--iface NAME] [--td TRIAL] [--td-landings L,..] [--td-groups body,angles,rates]\n"
                   "  [--td-before-ms MS] [--td-v-down MPS] [--cmd SAMPLE:CMD[:ARG]] [--gap SAMPLE:N]\n"
                   "  [--drop SAMPLE[:ID]] [--dup SAMPLE[:ID]] [--late SAMPLE:ID:DELAY] [--burst SAMPLE:N]\n"
                   "  [--error-frame SAMPLE] [--saturate SAMPLE] OUT.log\n"
                   "Writes a SYNTHETIC rig trial (and OUT.log.txt saying so); see tools/rig/rig-trial.c.\n");
            return 0;
        default: fprintf(stderr, "rig-trial: bad option (see --help)\n"); return 2;
        }
        if (!ok) {
            return 2;
        }
    }
    if (optind + 1 != argc || landings < 1) {
        fprintf(stderr, "rig-trial: need exactly one OUT.log and --landings >= 1 (see --help)\n");
        return 2;
    }
    if (rig_cycle_init(&cyc, &cc) != 0) {
        fprintf(stderr, "rig-trial: the cycle does not fit (touchdown < unload <= cycle, cycle - unload <= touchdown)\n");
        return 2;
    }
    if (td_trial != NULL) {
        gm_trial_refs refs;
        if (gm_load(NULL, td_trial, 3, &spec, &refs) != 0) {
            return 2;
        }
        gm_touchdown_d(&spec);
        if (td_v_down < 0.0) {
            td_v_down = spec.td.v_down_mps;
        }
    }
    n_samples = (long)landings * cyc.cfg.cycle_ms;
    for (k = 0; k < n_samples; ++k) {
        hal_can_frame f[4];
        int j;
        int b;
        rig_cycle_sample(&cyc, k, f);
        {
            int g;
            int skip = 0;
            for (g = 0; g < gaps.n; ++g) {
                if (k >= gaps.f[g].sample && k < gaps.f[g].sample + gaps.f[g].n) {
                    skip = 1;
                }
            }
            if (skip) {
                continue;
            }
        }
        for (b = 0; b < bursts.n; ++b) {
            long s0 = bursts.f[b].sample;
            long n = bursts.f[b].n;
            if (k >= s0 && k < s0 + n) {
                /* held back by a stall, then released together just before the last one's time */
                for (j = 0; j < 4; ++j) {
                    f[j].t_us = cyc.cfg.t0_us + (int64_t)(s0 + n - 1) * 1000 + (int64_t)(k - s0) * 40 + j * 5;
                }
            }
        }
        if (in_list(&sats, k, 0, 0)) {
            f[0].data[4] = 0xFF;
            f[0].data[5] = 0x7F;
            f[0].data[7] |= 1u;
        }
        for (j = 0; j < 4; ++j) {
            int li;
            if (in_list(&drops, k, f[j].id, 1)) {
                continue;
            }
            li = in_list(&lates, k, f[j].id, 1);
            if (li) {
                hal_can_frame late = f[j];
                late.t_us = cyc.cfg.t0_us + (k + lates.f[li - 1].n) * 1000 + 500;
                add(&late);
                continue;
            }
            add(&f[j]);
            if (in_list(&dups, k, f[j].id, 1)) {
                hal_can_frame d = f[j];
                d.t_us += 50;
                add(&d);
            }
        }
        if (in_list(&errs, k, 0, 0)) {
            hal_can_frame e;
            memset(&e, 0, sizeof e);
            e.id = 0x004; /* CAN_ERR_CRTL: controller problem */
            e.flags = HAL_CAN_FLAG_ERR;
            e.len = 8;
            e.data[1] = 0x04; /* CAN_ERR_CRTL_RX_WARNING */
            e.t_us = cyc.cfg.t0_us + k * 1000 + 700;
            add(&e);
        }
        for (i = 0; i < cmds.n; ++i) {
            if (cmds.f[i].sample == k) {
                double v[2];
                hal_can_frame c;
                v[0] = cmds.f[i].cmd;
                v[1] = cmds.f[i].arg;
                rig_encode(rig_message_by_id(RIG_ID_RIG_CMD), v, &c);
                c.t_us = cyc.cfg.t0_us + k * 1000 + 800;
                add(&c);
            }
        }
    }
    if (td_trial != NULL) {
        int l;
        for (l = 1; l <= landings; ++l) {
            char key[16];
            long td_sample = (long)(l - 1) * cyc.cfg.cycle_ms + cyc.cfg.touchdown_ms - td_before_ms;
            snprintf(key, sizeof key, ",%d,", l);
            if (td_landings[0] != '\0' && strstr(td_landings, key) == NULL) {
                continue;
            }
            if (td_sample >= 0) {
                td_frames(&spec, td_v_down, groups, cyc.cfg.t0_us + td_sample * 1000 + 500);
            }
        }
    }
    qsort(entries, (size_t)n_entries, sizeof *entries, cmp_entry);
    out = fopen(argv[optind], "w");
    if (out == NULL) {
        perror(argv[optind]);
        return 1;
    }
    for (i = 0; i < n_entries; ++i) {
        char line[CANDUMP_LINE_MAX];
        int len = candump_format_line(line, sizeof line, &entries[i].f, iface);
        if (len < 0 || fwrite(line, 1, (size_t)len, out) != (size_t)len) {
            fprintf(stderr, "rig-trial: write error\n");
            return 1;
        }
    }
    if (fclose(out) != 0) {
        return 1;
    }
    snprintf(side, sizeof side, "%s.txt", argv[optind]);
    out = fopen(side, "w");
    if (out == NULL) {
        perror(side);
        return 1;
    }
    fprintf(out, "SYNTHETIC DATA - NOT A MEASUREMENT.\n"
                 "%s was generated by tools/rig/rig-trial (host/rig/cycle.c on hal/rig_synth.c: hand-made\n"
                 "force-plate and EMG shapes with pseudo-random noise). It was not recorded on any rig.\n\n"
                 "command:",
            argv[optind]);
    for (i = 0; i < argc; ++i) {
        fprintf(out, " %s", argv[i]);
    }
    fprintf(out, "\nframes: %ld, samples: %ld, landings: %d (cycle %d ms, touchdown at %d ms, unload at %d ms)\n",
            n_entries, n_samples, landings, cyc.cfg.cycle_ms, cyc.cfg.touchdown_ms, cyc.cfg.unload_ms);
    if (td_trial != NULL) {
        fprintf(out, "TD_* frames from trial %s's touchdown state (vertical velocity %.3f m/s), %d ms before touchdown\n",
                td_trial, td_v_down, td_before_ms);
    }
    free(entries);
    return fclose(out) == 0 ? 0 : 1;
}
