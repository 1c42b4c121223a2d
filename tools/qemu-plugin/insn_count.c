/*
 * insn_count.c — TCG plugin for qemu-system-arm (plugin API v1, qemu 7.2):
 * exact counts of guest instructions executed between two marker
 * addresses, one count per visit, written one per line to a file.
 *
 *   qemu-system-arm ... -plugin ./libinsn_count.so,begin=0xADDR,end=0xADDR,out=FILE[,profile=K]
 *
 * Every guest instruction gets an inline 64-bit increment of a counter, so
 * the count is exact (independent of how code is split into translation
 * blocks, or of blocks left early). When the instruction at `begin` executes
 * the counter value is remembered; when the instruction at `end` executes,
 * (counter - remembered) is recorded: the number of instructions from the
 * one at `begin` up to the one at `end`, exactly one of those two counted
 * (which one depends on qemu's order of inline ops and callbacks on an
 * instruction, but it is the same at both markers, so the number is the
 * same either way). With begin == end the plugin records the count between
 * successive executions of that one address. Thumb addresses may be given
 * with bit 0 set (as `nm` prints them).
 *
 * profile=K additionally writes FILE.profile: for record K (0-based) only,
 * how often each instruction address below 0x40000 executed in it
 * ("0xADDR COUNT" lines) — diff two such profiles (a cheap and a dear step)
 * to see which branches make a step's cost data-dependent.
 *
 * Debian ships no qemu-plugin.h: the few declarations used are written out
 * below, copied by hand from the v1 API (include/qemu/qemu-plugin.h,
 * QEMU 4.2–8.x, where these signatures did not change).
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- plugin API v1, declared by hand ------------------------------------ */
typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t; /* not looked into */
struct qemu_plugin_tb;
struct qemu_plugin_insn;
enum qemu_plugin_cb_flags {
    QEMU_PLUGIN_CB_NO_REGS,
    QEMU_PLUGIN_CB_R_REGS,
    QEMU_PLUGIN_CB_RW_REGS
};
enum qemu_plugin_op {
    QEMU_PLUGIN_INLINE_ADD_U64
};
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void *userdata);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void *userdata);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn *insn, qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void *userdata);
void qemu_plugin_register_vcpu_insn_exec_inline(struct qemu_plugin_insn *insn, enum qemu_plugin_op op,
                                                void *ptr, uint64_t imm);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void *userdata);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
struct qemu_plugin_insn *qemu_plugin_tb_get_insn(const struct qemu_plugin_tb *tb, size_t idx);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn *insn);
void qemu_plugin_outs(const char *string);

#define QEMU_PLUGIN_EXPORT __attribute__((visibility("default")))
#define QEMU_PLUGIN_VERSION 1
QEMU_PLUGIN_EXPORT extern int qemu_plugin_version;
QEMU_PLUGIN_EXPORT int qemu_plugin_version = QEMU_PLUGIN_VERSION;
QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv);
/* ------------------------------------------------------------------------- */

static uint64_t insn_total; /* one vCPU (Cortex-M): no locking needed */
static uint64_t begin_addr;
static uint64_t end_addr;
static uint64_t at_begin;
static int armed;
static uint64_t *counts;
static size_t n_counts;
static size_t cap_counts;
static uint64_t unmatched_end;
static char out_path[1024];

#define PROFILE_LIMIT 0x40000u /* code addresses profiled: [0, PROFILE_LIMIT) */
#define PROFILE_SLOTS (PROFILE_LIMIT / 2u)
static long long profile_step = -1;
static uint64_t *per_insn;      /* running execution count per halfword address */
static uint64_t *per_insn_snap; /* snapshot at the begin of the profiled record */
static uint64_t *per_insn_diff; /* counts within the profiled record */
static size_t records_started;

static void profile_mark(int at_begin_marker)
{
    size_t i;
    if (per_insn == NULL) {
        return;
    }
    if (at_begin_marker) {
        if ((long long)records_started == profile_step) {
            memcpy(per_insn_snap, per_insn, PROFILE_SLOTS * sizeof *per_insn);
        }
        records_started++;
    } else if ((long long)n_counts == profile_step) {
        for (i = 0; i < PROFILE_SLOTS; ++i) {
            per_insn_diff[i] = per_insn[i] - per_insn_snap[i];
        }
    }
}

static void on_begin(unsigned int vcpu, void *udata)
{
    (void)vcpu;
    (void)udata;
    at_begin = insn_total;
    armed = 1;
    profile_mark(1);
}

static void record(uint64_t v)
{
    if (n_counts == cap_counts) {
        size_t cap = cap_counts ? 2 * cap_counts : 65536;
        uint64_t *p = realloc(counts, cap * sizeof *p);
        if (p == NULL) {
            return; /* reported at exit as fewer records */
        }
        counts = p;
        cap_counts = cap;
    }
    counts[n_counts++] = v;
}

static void on_end(unsigned int vcpu, void *udata)
{
    (void)vcpu;
    (void)udata;
    if (!armed) {
        unmatched_end++;
        return;
    }
    profile_mark(0);
    record(insn_total - at_begin);
    armed = 0;
}

/* begin == end: count between successive visits */
static void on_same(unsigned int vcpu, void *udata)
{
    (void)vcpu;
    (void)udata;
    if (armed) {
        profile_mark(0);
        record(insn_total - at_begin);
    }
    at_begin = insn_total;
    armed = 1;
    profile_mark(1);
}

static void tb_trans(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    size_t n = qemu_plugin_tb_n_insns(tb);
    size_t i;
    (void)id;
    for (i = 0; i < n; ++i) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        uint64_t va = qemu_plugin_insn_vaddr(insn);
        /* the marker callback first, then the increment: whatever order qemu
         * runs them in, it is the same at both markers */
        if (va == begin_addr && va == end_addr) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_same, QEMU_PLUGIN_CB_NO_REGS, NULL);
        } else if (va == begin_addr) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_begin, QEMU_PLUGIN_CB_NO_REGS, NULL);
        } else if (va == end_addr) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_end, QEMU_PLUGIN_CB_NO_REGS, NULL);
        }
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &insn_total, 1);
        if (per_insn != NULL && va < PROFILE_LIMIT) {
            qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &per_insn[va / 2u], 1);
        }
    }
}

static void at_exit(qemu_plugin_id_t id, void *udata)
{
    FILE *f;
    size_t i;
    char msg[1100];
    (void)id;
    (void)udata;
    f = fopen(out_path, "w");
    if (f == NULL) {
        snprintf(msg, sizeof msg, "insn_count: cannot write %s\n", out_path);
        qemu_plugin_outs(msg);
        return;
    }
    fprintf(f, "# insn_count: begin=0x%" PRIx64 " end=0x%" PRIx64 " records=%zu total_insns=%" PRIu64
               " unmatched_end=%" PRIu64 "\n",
            begin_addr, end_addr, n_counts, insn_total, unmatched_end);
    for (i = 0; i < n_counts; ++i) {
        fprintf(f, "%" PRIu64 "\n", counts[i]);
    }
    fclose(f);
    free(counts);
    if (per_insn != NULL) {
        char path[1100];
        snprintf(path, sizeof path, "%s.profile", out_path);
        f = fopen(path, "w");
        if (f != NULL) {
            fprintf(f, "# insn_count profile of record %lld: address executions\n", profile_step);
            for (i = 0; i < PROFILE_SLOTS; ++i) {
                if (per_insn_diff[i] != 0) {
                    fprintf(f, "0x%zx %" PRIu64 "\n", 2 * i, per_insn_diff[i]);
                }
            }
            fclose(f);
        }
        free(per_insn);
        free(per_insn_snap);
        free(per_insn_diff);
    }
}

static int parse_addr(const char *s, uint64_t *out)
{
    char *end;
    unsigned long long v = strtoull(s, &end, 0);
    if (end == s || *end != '\0') {
        return 0;
    }
    *out = (uint64_t)v & ~(uint64_t)1u; /* Thumb bit */
    return 1;
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv)
{
    int i;
    int have_begin = 0;
    int have_end = 0;
    (void)info;
    snprintf(out_path, sizeof out_path, "insn_count.txt");
    for (i = 0; i < argc; ++i) {
        const char *a = argv[i];
        if (strncmp(a, "begin=", 6) == 0) {
            have_begin = parse_addr(a + 6, &begin_addr);
        } else if (strncmp(a, "end=", 4) == 0) {
            have_end = parse_addr(a + 4, &end_addr);
        } else if (strncmp(a, "profile=", 8) == 0) {
            profile_step = strtoll(a + 8, NULL, 10);
        } else if (strncmp(a, "out=", 4) == 0) {
            snprintf(out_path, sizeof out_path, "%s", a + 4);
        } else {
            fprintf(stderr, "insn_count: unknown argument '%s' (begin=ADDR end=ADDR out=FILE profile=K)\n", a);
            return -1;
        }
    }
    if (!have_begin) {
        fprintf(stderr, "insn_count: begin=ADDR is required\n");
        return -1;
    }
    if (!have_end) {
        end_addr = begin_addr;
    }
    if (profile_step >= 0) {
        per_insn = calloc(PROFILE_SLOTS, sizeof *per_insn);
        per_insn_snap = calloc(PROFILE_SLOTS, sizeof *per_insn);
        per_insn_diff = calloc(PROFILE_SLOTS, sizeof *per_insn);
        if (per_insn == NULL || per_insn_snap == NULL || per_insn_diff == NULL) {
            fprintf(stderr, "insn_count: out of memory for profile\n");
            return -1;
        }
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, tb_trans);
    qemu_plugin_register_atexit_cb(id, at_exit, NULL);
    return 0;
}
