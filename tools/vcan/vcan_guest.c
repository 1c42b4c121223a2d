/*
 * vcan_guest.c — the HAL's integration tests on a real (virtual) CAN
 * interface. Built statically so it runs inside the initramfs of the qemu
 * guest (tools/vcan/run.sh) as well as on a host whose kernel has CAN.
 *
 *   vcan-guest probe                      exit 0 if this kernel has PF_CAN
 *   vcan-guest roundtrip IFACE N          N frames HAL -> HAL, in order, timestamped
 *   vcan-guest burst IFACE N              N frames into a socket that is not read:
 *                                         received + reported drops == N
 *   vcan-guest replay IFACE LOG timed|fast RECORD [RCVBUF]
 *                                         canplayer replays LOG onto IFACE; the HAL
 *                                         receives and records; every frame received
 *                                         in order, or every loss counted
 *   vcan-guest candump IFACE OUT N        candump -L records what the HAL sends; the
 *                                         decoder reads both logs back identically
 *   vcan-guest errors IFACE               unknown id, wrong DLC, RTR, error frame,
 *                                         CAN FD and 29-bit frames from cansend
 *   vcan-guest link IFACE                 interface down/up and deleted/re-created
 *   vcan-guest clockstep IFACE            the wall clock stepped +5 s and -10 s while
 *                                         receiving: samples judged on CLOCK_MONOTONIC
 *
 * Each command prints check.h's "ok"/"FAIL" lines and one "N passed, N
 * failed" summary. It drives can-utils and busybox `ip` as child
 * processes; only hal/can_socketcan.c touches SocketCAN.
 */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include "hal/can_if.h"
#include "hal/candump_log.h"
#include "hal/recorder.h"
#include "hal/rig_bus.h"
#include "hal/rig_input.h"
#include "tests/check.h"
#include "hal/clock.h"

static void sleep_ms(int ms)
{
    clock_sleep_us((int64_t)ms * 1000);
}

/* run a shell command in which every %s stands for iface */
static int sh(const char *fmt, const char *iface)
{
    char cmd[256];
    size_t o = 0;
    size_t i;
    size_t n_iface = strlen(iface);
    int r;
    for (i = 0; fmt[i] != '\0' && o + n_iface + 1 < sizeof cmd; ++i) {
        if (fmt[i] == '%' && fmt[i + 1] == 's') {
            memcpy(cmd + o, iface, n_iface);
            o += n_iface;
            i++;
        } else {
            cmd[o++] = fmt[i];
        }
    }
    cmd[o] = '\0';
    r = system(cmd);
    if (r != 0) {
        printf("  command failed (%d): %s\n", r, cmd);
    }
    return r;
}

/* start argv as a child, stdout to out_path (NULL: inherit) */
static pid_t spawn(char *const argv[], const char *out_path)
{
    pid_t pid = fork();
    if (pid == 0) {
        if (out_path != NULL) {
            int fd = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd < 0 || dup2(fd, 1) < 0) {
                _exit(126);
            }
            close(fd);
        }
        execvp(argv[0], argv);
        _exit(127);
    }
    return pid;
}

/* frames (only) of a candump log, in order */
typedef struct frame_list {
    hal_can_frame *f;
    long n;
    long cap;
    long dropcount_notes;
    long bad_lines;
} frame_list;

static int read_frames(const char *path, frame_list *fl)
{
    FILE *fp = fopen(path, "r");
    candump_reader rd;
    candump_entry e;
    memset(fl, 0, sizeof *fl);
    if (fp == NULL) {
        return 0;
    }
    candump_reader_init(&rd, fp);
    while (candump_reader_next(&rd, &e) == 1) {
        if (e.kind == CANDUMP_FRAME) {
            if (fl->n == fl->cap) {
                long cap = fl->cap ? 2 * fl->cap : 4096;
                hal_can_frame *p = realloc(fl->f, (size_t)cap * sizeof *p);
                if (p == NULL) {
                    fclose(fp);
                    return 0;
                }
                fl->f = p;
                fl->cap = cap;
            }
            fl->f[fl->n++] = e.frame;
        } else if (e.kind == CANDUMP_DROPCOUNT || e.kind == CANDUMP_OVERFLOW) {
            fl->dropcount_notes++;
        } else if (e.kind == CANDUMP_BAD) {
            fl->bad_lines++;
        }
    }
    fclose(fp);
    return 1;
}

static int same_frame(const hal_can_frame *a, const hal_can_frame *b)
{
    return a->id == b->id && (a->flags & ~HAL_CAN_FLAG_TX) == (b->flags & ~HAL_CAN_FLAG_TX) && a->len == b->len &&
           memcmp(a->data, b->data, a->len) == 0;
}

/* softnet backlog drops (column 2 of /proc/net/softnet_stat, summed over CPUs) */
static unsigned long backlog_drops(void)
{
    FILE *f = fopen("/proc/net/softnet_stat", "r");
    unsigned long total = 0;
    unsigned long processed;
    unsigned long dropped;
    char line[512];
    if (f == NULL) {
        return 0;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        if (sscanf(line, "%lx %lx", &processed, &dropped) == 2) {
            total += dropped;
        }
    }
    fclose(f);
    return total;
}

/* ---- roundtrip --------------------------------------------------------- */

static int send_frame_k(hal_can *tx, long k)
{
    hal_can_frame f;
    memset(&f, 0, sizeof f);
    f.id = (uint32_t)(k % 0x7FF);
    f.len = 8;
    memcpy(f.data, &k, sizeof k);
    return hal_can_send(tx, &f);
}

static int cmd_roundtrip(const char *iface, long n)
{
    hal_can *tx;
    hal_can *rx;
    long sent = 0;
    long got = 0;
    long out_of_order = 0;
    long bad_ts = 0;
    int64_t last_t = 0;
    int64_t t0 = (clock_mono_us() / 1000);
    hal_can_event ev;
    TEST_CASE("roundtrip: open two HAL sockets");
    CHECK(hal_socketcan_open(&tx, iface, NULL) == 0);
    CHECK(hal_socketcan_open(&rx, iface, NULL) == 0);
    if (tx == NULL || rx == NULL) {
        return test_summary("vcan-roundtrip");
    }
    TEST_CASE("roundtrip: every frame arrives once, in order, with a kernel timestamp");
    while (got < n && (clock_mono_us() / 1000) - t0 < 30000) {
        /* keep at most 64 frames in flight: vcan has no flow control */
        while (sent < n && sent - got < 64) {
            hal_can_frame f;
            memset(&f, 0, sizeof f);
            f.id = (uint32_t)(sent % 0x7FF);
            f.len = 8;
            memcpy(f.data, &sent, sizeof sent);
            if (hal_can_send(tx, &f) != 0) {
                break;
            }
            sent++;
        }
        hal_can_wait(rx, 10);
        while (hal_can_recv(rx, &ev) == 1) {
            long k;
            if (ev.kind != HAL_EV_FRAME) {
                printf("  unexpected event %d (dropped %u)\n", (int)ev.kind, ev.dropped);
                continue;
            }
            memcpy(&k, ev.frame.data, sizeof k);
            if (k != got || ev.frame.id != (uint32_t)(got % 0x7FF)) {
                out_of_order++;
            }
            if (ev.frame.t_us <= 0 || ev.frame.t_us < last_t) {
                bad_ts++;
            }
            last_t = ev.frame.t_us;
            got++;
        }
    }
    {
        int64_t ms = (clock_mono_us() / 1000) - t0;
        printf("  sent %ld, received %ld, out of order %ld, bad timestamps %ld, kernel drops %llu, %lld ms\n", sent,
               got, out_of_order, bad_ts, (unsigned long long)rx->stats.rx_dropped, (long long)ms);
        /* the emulator's speed, for the steps that must keep a pace (scenarios.sh passes it on) */
        printf("VCAN-SPEED %lld\n", (long long)(ms > 0 ? (int64_t)got * 1000 / ms : 0));
    }
    CHECK(sent == n && got == n);
    CHECK(out_of_order == 0 && bad_ts == 0 && rx->stats.rx_dropped == 0);
    hal_can_close(tx);
    hal_can_close(rx);
    return test_summary("vcan-roundtrip");
}

/* ---- burst into a receiver that is not reading ------------------------------- */

/* Every drop here happens after the last frame that got queued, so no
 * frame's SO_RXQ_OVFL value reveals it: the SO_MEMINFO read must. */
static int cmd_burst(const char *iface, long n)
{
    hal_can *tx = NULL;
    hal_can *rx = NULL;
    hal_can_event ev;
    long sent = 0;
    long got = 0;
    unsigned long drops = 0;
    int64_t t0;
    TEST_CASE("burst: two HAL sockets; the receiver reads nothing while the sender sends");
    CHECK(hal_socketcan_open(&tx, iface, NULL) == 0 && hal_socketcan_open(&rx, iface, NULL) == 0);
    if (tx == NULL || rx == NULL) {
        return test_summary("vcan-burst");
    }
    while (sent < n && send_frame_k(tx, sent) == 0) {
        sent++;
    }
    CHECK(sent == n);
    t0 = (clock_mono_us() / 1000);
    while ((clock_mono_us() / 1000) - t0 < 500) {
        int r = hal_can_recv(rx, &ev);
        if (r == 1 && ev.kind == HAL_EV_FRAME) {
            got++;
        } else if (r == 1 && ev.kind == HAL_EV_DROPS) {
            drops += ev.dropped;
        } else if (r == 0) {
            hal_can_wait(rx, 10);
        }
    }
    printf("  sent %ld into an unread socket: received %ld, drops reported %lu\n", sent, got, drops);
    TEST_CASE("burst: frames dropped after the last queued one are counted (received + drops == sent)");
    CHECK(got > 0 && got < n);
    CHECK_MSG((unsigned long)got + drops == (unsigned long)sent, "%ld + %lu != %ld", got, drops, sent);
    hal_can_close(tx);
    hal_can_close(rx);
    return test_summary("vcan-burst");
}

/* ---- canplayer -> HAL ------------------------------------------------------ */

/* The trial at a pace this emulator keeps: its frame rate (frames over
 * the log's duration) at most 1/4 of the speed the round trip measured
 * (speed_fps, frames/s; 0: not measured). Writes the log stretched in time
 * to out and returns the stretch (1: the log as it is, not rewritten). A
 * loaded machine slows the emulator, not the log: judged against the wall
 * clock, a timed replay failed 1 run in 40 on a busy machine (issue 15). */
static double paced_log(const char *log, long speed_fps, const char *out)
{
    frame_list fl;
    double rate;
    double stretch;
    FILE *f;
    long i;
    if (speed_fps <= 0 || !read_frames(log, &fl) || fl.n < 2 || fl.f[fl.n - 1].t_us <= fl.f[0].t_us) {
        return 1.0;
    }
    rate = (double)fl.n * 1e6 / (double)(fl.f[fl.n - 1].t_us - fl.f[0].t_us);
    stretch = 4.0 * rate / (double)speed_fps;
    printf("  pacing: the emulator moves %ld frames/s, the trial needs %.0f: played %s\n", speed_fps, rate,
           stretch > 1.0 ? "slower (each interval stretched, 4x margin)" : "as recorded (4x margin or more)");
    if (stretch <= 1.0 || (f = fopen(out, "w")) == NULL) {
        free(fl.f);
        return 1.0;
    }
    for (i = 0; i < fl.n; ++i) {
        char line[CANDUMP_LINE_MAX];
        hal_can_frame g = fl.f[i];
        g.t_us = fl.f[0].t_us + (int64_t)((double)(fl.f[i].t_us - fl.f[0].t_us) * stretch);
        if (candump_format_line(line, sizeof line, &g, "can0") > 0) {
            fputs(line, f);
        }
    }
    fclose(f);
    free(fl.f);
    printf("  pacing: stretched %.2fx into %s\n", stretch, out);
    return stretch;
}

/* canplayer as a child; receive until it is done and the bus has been quiet
 * for 1 s (10 min at most). Returns 1 if the child ended (its status in *status). */
static int play_and_receive(hal_can *can, rig_input *ri, char **argv, int *status)
{
    int64_t t0 = clock_mono_us() / 1000;
    int64_t last_rx = t0;
    int child_done = 0;
    pid_t pid = spawn(argv, NULL);
    while (!(child_done && (clock_mono_us() / 1000) - last_rx > 1000) && (clock_mono_us() / 1000) - t0 < 600000) {
        int r;
        hal_can_wait(can, 20);
        r = rig_input_poll(ri, 100000);
        if (r > 0) {
            last_rx = clock_mono_us() / 1000;
        }
        if (!child_done && waitpid(pid, status, WNOHANG) == pid) {
            child_done = 1;
        }
    }
    return child_done;
}

/* rec against src frame for frame (subsequence 0), or as a subsequence of it
 * (frames lost, order kept; subsequence 1): the frames that do not match */
static long count_mismatches(const frame_list *src, const frame_list *rec, int subsequence)
{
    long mismatches = 0;
    long i;
    long j = 0;
    for (i = 0; i < rec->n; ++i) {
        if (!subsequence) {
            if (i >= src->n || !same_frame(&src->f[i], &rec->f[i])) {
                if (mismatches++ < 3) {
                    printf("  frame %ld differs (id 0x%X)\n", i, (unsigned)rec->f[i].id);
                }
            }
            continue;
        }
        while (j < src->n && !same_frame(&src->f[j], &rec->f[i])) {
            j++;
        }
        if (j == src->n) {
            return mismatches + 1;
        }
        j++;
    }
    return mismatches;
}

static int cmd_replay(const char *iface, const char *log, const char *mode, const char *record, int rcvbuf,
                      long speed_fps)
{
    frame_list src;
    frame_list rec_fl;
    hal_socketcan_config cfg;
    hal_can *can = NULL;
    hal_recorder *rec = NULL;
    hal_recorder_stats rst;
    static rig_input ri;
    char assign[64];
    char *argv_timed[] = { "canplayer", "-I", (char *)log, assign, NULL };
    char *argv_fast[] = { "canplayer", "-t", "-g", "0", "-I", (char *)log, assign, NULL };
    int fast = strcmp(mode, "fast") == 0;
    int status = 0;
    int child_done = 0;
    int64_t t0;
    unsigned long backlog0;
    unsigned long backlog;
    long received;
    unsigned long long kdrops;
    char name[64];
    snprintf(name, sizeof name, "vcan-replay-%s", mode);
    snprintf(assign, sizeof assign, "%s=can0", iface);
    if (!fast) {
        static char paced[256];
        snprintf(paced, sizeof paced, "%s.paced", record);
        if (paced_log(log, speed_fps, paced) > 1.0) {
            log = paced;
            argv_timed[2] = paced;
        }
    }
    TEST_CASE("replay: read the source log");
    CHECK(read_frames(log, &src) && src.n > 0);
    memset(&cfg, 0, sizeof cfg);
    cfg.rcvbuf_bytes = rcvbuf;
    TEST_CASE("replay: HAL socket and recorder open");
    CHECK(hal_socketcan_open(&can, iface, &cfg) == 0);
    CHECK(hal_recorder_open(&rec, record, "can0", 1 << 18) == 0);
    if (can == NULL || rec == NULL) {
        return test_summary(name);
    }
    CHECK(rig_input_init(&ri, can, rec, NULL, iface, 10, hal_issue_print_file, stdout, NULL, NULL) == 0);
    backlog0 = backlog_drops();
    t0 = (clock_mono_us() / 1000);
    child_done = play_and_receive(can, &ri, fast ? argv_fast : argv_timed, &status);
    rig_input_finish(&ri);
    CHECK(hal_recorder_close(rec, &rst) == 0);
    backlog = backlog_drops() - backlog0;
    received = (long)ri.stats.frames;
    kdrops = (unsigned long long)ri.issues.amount[HAL_ISSUE_KERNEL_DROPS];
    printf("  canplayer %s: log %ld frames; HAL received %ld, kernel socket drops %llu, backlog drops %lu; "
           "samples %llu complete, %llu incomplete, %llu missing; recorded %llu, recorder lost %llu; %.1f s\n",
           mode, src.n, received, kdrops, backlog, (unsigned long long)ri.assembly.stats.complete,
           (unsigned long long)ri.assembly.stats.incomplete, (unsigned long long)ri.assembly.stats.missing,
           (unsigned long long)rst.frames_written, (unsigned long long)rst.frames_lost,
           (double)((clock_mono_us() / 1000) - t0) / 1000.0);
    TEST_CASE("replay: canplayer finished without error");
    CHECK(child_done && WIFEXITED(status) && WEXITSTATUS(status) == 0);
    TEST_CASE("replay: no silent loss: received + kernel drops + backlog drops == frames in the log");
    CHECK_MSG((unsigned long long)received + kdrops + backlog == (unsigned long long)src.n,
              "%ld + %llu + %lu != %ld", received, kdrops, backlog, src.n);
    TEST_CASE("replay: every frame the HAL received was recorded, and the record re-reads identically");
    CHECK(rst.frames_lost == 0 && (long)rst.frames_written == received);
    CHECK(read_frames(record, &rec_fl) && rec_fl.n == received && rec_fl.bad_lines == 0);
    CHECK((unsigned long long)rec_fl.dropcount_notes == (unsigned long long)ri.issues.events[HAL_ISSUE_KERNEL_DROPS]);
    TEST_CASE("replay: canplayer's stream neither restarts nor repeats: no seq restart, seq jump, duplicate or "
              "late frame, whatever the emulator's stalls");
    printf("  timeline: %llu stalls, %llu timestamp jumps, %llu steps back, %llu restarts, %llu discarded\n",
           (unsigned long long)ri.assembly.stats.stalls, (unsigned long long)ri.assembly.stats.time_jumps,
           (unsigned long long)ri.assembly.stats.time_backwards, (unsigned long long)ri.assembly.stats.seq_restarts,
           (unsigned long long)ri.assembly.stats.discarded);
    CHECK(ri.issues.events[HAL_ISSUE_SEQ_RESTART] == 0 && ri.issues.events[HAL_ISSUE_SEQ_JUMP] == 0 &&
          ri.assembly.stats.duplicates == 0 && ri.assembly.stats.late == 0 &&
          ri.issues.events[HAL_ISSUE_TIME_BACKWARDS] == 0);
    if (!fast) {
        TEST_CASE("replay (timed): every frame received, in order, nothing dropped, every sample complete");
        CHECK(received == src.n && kdrops == 0 && backlog == 0);
        CHECK(count_mismatches(&src, &rec_fl, 0) == 0);
        CHECK((long)ri.assembly.stats.complete * 4 == src.n && ri.assembly.stats.missing == 0 &&
              ri.assembly.stats.duplicates == 0 && ri.assembly.stats.late == 0);
    } else {
        TEST_CASE("replay (fast): the frames that arrived are in log order; every missing sample accounted");
        CHECK(count_mismatches(&src, &rec_fl, 1) == 0);
        CHECK(kdrops + backlog == 0 || ri.assembly.stats.incomplete + ri.assembly.stats.missing > 0);
    }
    free(src.f);
    free(rec_fl.f);
    hal_can_close(can);
    return test_summary(name);
}

/* ---- HAL -> candump ------------------------------------------------------- */

static int count_receivers(const char *iface)
{
    FILE *f = fopen("/proc/net/can/rcvlist_all", "r");
    char line[256];
    int n = 0;
    if (f == NULL) {
        return -1;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        char dev[32];
        if (sscanf(line, " %31s", dev) == 1 && strcmp(dev, iface) == 0) {
            n++;
        }
    }
    fclose(f);
    return n;
}

static int cmd_candump(const char *iface, const char *out, long n_samples)
{
    char dump_path[256];
    char *argv_dump[] = { "candump", "-L", "-d", (char *)iface, NULL };
    hal_can *can = NULL;
    hal_recorder *rec = NULL;
    static rig_input ri;
    frame_list dumped;
    frame_list ours;
    pid_t pid;
    int base;
    int64_t t0;
    long k;
    long i;
    long mismatches = 0;
    long decode_diffs = 0;
    int status;
    snprintf(dump_path, sizeof dump_path, "%s.candump", out);
    TEST_CASE("candump: HAL socket and recorder open; candump's receiver registered");
    CHECK(hal_socketcan_open(&can, iface, NULL) == 0);
    CHECK(hal_recorder_open(&rec, out, iface, 0) == 0);
    if (can == NULL || rec == NULL) {
        return test_summary("vcan-candump");
    }
    CHECK(rig_input_init(&ri, can, rec, NULL, iface, 10, hal_issue_print_file, stdout, NULL, NULL) == 0);
    base = count_receivers(iface);
    pid = spawn(argv_dump, dump_path);
    t0 = (clock_mono_us() / 1000);
    while (count_receivers(iface) <= base && (clock_mono_us() / 1000) - t0 < 10000) {
        sleep_ms(10); /* candump prints no "ready": wait for its receiver (docs/PLATFORM.md) */
    }
    CHECK(count_receivers(iface) > base);
    TEST_CASE("candump: the HAL sends the controller's outputs (PRED_*, RIG_STATUS) at 1 kHz pace");
    for (k = 0; k < n_samples; ++k) {
        double grf[9] = { 1000.0 + (double)k, -50.5, 12.0, (double)(k % 256), 1, 0, 0, k > 100, 0 };
        hal_can_frame f;
        rig_encode(rig_message_by_id(RIG_ID_PRED_GRF), grf, &f);
        f.t_us = clock_real_us();
        rig_input_send(&ri, &f);
        if (k % 10 == 0) {
            double fc[9] = { 3900.0, 35.2, -120.3, (double)(k % 256), 1, 0, 0, 1, k % 20 == 0 };
            double in[9] = { 5000.0, -3200.0, 88.8, (double)(k % 256), 1, 0, 0, 0, 0 };
            rig_encode(rig_message_by_id(RIG_ID_PRED_FORECAST), fc, &f);
            f.t_us = clock_real_us();
            rig_input_send(&ri, &f);
            rig_encode(rig_message_by_id(RIG_ID_PRED_INTERNAL), in, &f);
            f.t_us = clock_real_us();
            rig_input_send(&ri, &f);
        }
        if (k % 100 == 0) {
            double st[6] = { 2, 0, (double)k, 3, 0, (double)((k / 100) % 256) };
            rig_encode(rig_message_by_id(RIG_ID_RIG_STATUS), st, &f);
            f.t_us = clock_real_us();
            rig_input_send(&ri, &f);
        }
        if (k % 4 == 3) {
            sleep_ms(4);
        }
    }
    sleep_ms(500);
    kill(pid, SIGINT);
    waitpid(pid, &status, 0);
    CHECK(hal_recorder_close(rec, NULL) == 0);
    CHECK(ri.issues.events[HAL_ISSUE_TX_FAILED] == 0);
    TEST_CASE("candump: its log holds every frame the HAL sent, in order, and no drops");
    CHECK(read_frames(dump_path, &dumped) && read_frames(out, &ours));
    printf("  HAL sent %llu frames; candump logged %ld (DROPCOUNT notes %ld); HAL's own log %ld\n",
           (unsigned long long)ri.stats.sent, dumped.n, dumped.dropcount_notes, ours.n);
    CHECK(ours.n == (long)ri.stats.sent && dumped.n == ours.n && dumped.dropcount_notes == 0 && dumped.bad_lines == 0);
    for (i = 0; i < dumped.n && i < ours.n; ++i) {
        rig_msg a;
        rig_msg b;
        if (!same_frame(&dumped.f[i], &ours.f[i])) {
            mismatches++;
            continue;
        }
        if (rig_decode(&dumped.f[i], &a) != RIG_OK || rig_decode(&ours.f[i], &b) != RIG_OK ||
            memcmp(a.raw, b.raw, sizeof a.raw) != 0) {
            decode_diffs++;
        }
        /* candump's kernel receive time is shortly after our send time */
        if (dumped.f[i].t_us < ours.f[i].t_us - 1000 || dumped.f[i].t_us > ours.f[i].t_us + 1000000) {
            mismatches++;
        }
    }
    TEST_CASE("candump: the project's decoder reads candump's log back identically to what was sent");
    CHECK(mismatches == 0 && decode_diffs == 0);
    free(dumped.f);
    free(ours.f);
    hal_can_close(can);
    return test_summary("vcan-candump");
}

/* ---- malformed frames from cansend ---------------------------------------- */

static int cmd_errors(const char *iface)
{
    static const char *const sends[] = {
        "cansend %s 555#0011",                     /* unknown id */
        "cansend %s 100#0102",                     /* FP_FORCE with DLC 2 */
        "cansend %s 110#R",                        /* RTR */
        "cansend %s 20000004#0004000000000000",    /* error frame: controller problem */
        "cansend %s 111##1001122334455667788990011", /* CAN FD, 12 bytes */
        "cansend %s 12345678#00",                  /* 29-bit id */
        /* then one good sample: its 4 frames from one shell line, close together as a node
         * sends them (each spawned from this process, they can come > 128 ms apart under the
         * emulator, which the seq unwrap rightly reads as samples 256 later) */
        "cansend %s 100#0000000000000700; cansend %s 101#0000000000000700; "
        "cansend %s 110#0000000000000700; cansend %s 111#0000000000000700",
    };
    hal_can *can = NULL;
    static rig_input ri;
    size_t i;
    int64_t t0;
    TEST_CASE("errors: interface set to CAN FD MTU; HAL socket open");
    CHECK(sh("ip link set %s down && ip link set %s mtu 72 && ip link set %s up", iface) == 0);
    CHECK(hal_socketcan_open(&can, iface, NULL) == 0);
    if (can == NULL) {
        return test_summary("vcan-errors");
    }
    CHECK(rig_input_init(&ri, can, NULL, NULL, iface, 10, hal_issue_print_file, stdout, NULL, NULL) == 0);
    for (i = 0; i < sizeof sends / sizeof sends[0]; ++i) {
        sh(sends[i], iface);
        rig_input_poll(&ri, 100);
    }
    t0 = (clock_mono_us() / 1000);
    while (ri.stats.frames < 10 && (clock_mono_us() / 1000) - t0 < 3000) {
        hal_can_wait(can, 50);
        rig_input_poll(&ri, 100);
    }
    rig_input_finish(&ri);
    TEST_CASE("errors: each malformed frame counted once with its id; the good sample still assembled");
    CHECK(ri.stats.frames == 10);
    CHECK(ri.issues.events[HAL_ISSUE_UNKNOWN_ID] == 1);
    CHECK(ri.issues.events[HAL_ISSUE_WRONG_DLC] == 1);
    CHECK(ri.issues.events[HAL_ISSUE_RTR] == 1);
    CHECK(ri.issues.events[HAL_ISSUE_ERROR_FRAME] == 1);
    CHECK(ri.issues.events[HAL_ISSUE_FD_FRAME] == 1);
    CHECK(ri.issues.events[HAL_ISSUE_EXTENDED_ID] == 1);
    CHECK(ri.assembly.stats.complete == 1);
    hal_can_close(can);
    sh("ip link set %s down && ip link set %s mtu 16 && ip link set %s up", iface);
    return test_summary("vcan-errors");
}

/* ---- interface down / up / gone ------------------------------------------- */

/* poll the HAL until an event of kind k arrives (or timeout); returns 1 if seen */
static int await_event(hal_can *can, hal_can_event_kind k, int timeout_ms, hal_can_event *out)
{
    int64_t t0 = (clock_mono_us() / 1000);
    while ((clock_mono_us() / 1000) - t0 < timeout_ms) {
        hal_can_event ev;
        hal_can_wait(can, 20);
        while (hal_can_recv(can, &ev) == 1) {
            if (ev.kind == k) {
                if (out != NULL) {
                    *out = ev;
                }
                return 1;
            }
        }
    }
    return 0;
}

static int send_one(hal_can *tx, uint32_t id)
{
    hal_can_frame f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.len = 1;
    return hal_can_send(tx, &f);
}

static int cmd_link(const char *iface)
{
    hal_can *can = NULL;
    hal_can *tx = NULL;
    hal_can_event ev;
    hal_can_frame f;
    int r;
    TEST_CASE("link: HAL sockets open; a frame goes through");
    CHECK(hal_socketcan_open(&can, iface, NULL) == 0 && hal_socketcan_open(&tx, iface, NULL) == 0);
    if (can == NULL || tx == NULL) {
        return test_summary("vcan-link");
    }
    CHECK(send_one(tx, 0x100) == 0 && await_event(can, HAL_EV_FRAME, 2000, &ev) && ev.frame.id == 0x100);
    TEST_CASE("link: ip link set down -> HAL_EV_LINK_DOWN (ENETDOWN); sending refused with -ENETDOWN");
    sh("ip link set %s down", iface);
    CHECK(await_event(can, HAL_EV_LINK_DOWN, 3000, &ev) && ev.err == ENETDOWN);
    memset(&f, 0, sizeof f);
    f.id = 0x101;
    r = hal_can_send(can, &f);
    CHECK_MSG(r == -ENETDOWN, "send returned %d", r);
    CHECK(can->stats.link_downs == 1 && can->stats.tx_errors == 1);
    {
        /* through the pipeline: counted as a failed send, and not logged as sent */
        static rig_input ri;
        hal_recorder *rec = NULL;
        hal_recorder_stats rst;
        CHECK(hal_recorder_open(&rec, "/tmp/link-sent.log", iface, 0) == 0);
        CHECK(rec != NULL && rig_input_init(&ri, can, rec, NULL, iface, 10, hal_issue_print_file, stdout, NULL, NULL) == 0);
        if (rec != NULL) {
            CHECK(rig_input_send(&ri, &f) == -ENETDOWN);
            CHECK(ri.issues.events[HAL_ISSUE_TX_FAILED] == 1 && ri.stats.sent == 0);
            CHECK(hal_recorder_close(rec, &rst) == 0 && rst.frames_written == 0);
        }
    }
    TEST_CASE("link: ip link set up -> HAL_EV_LINK_UP; frames flow again");
    sh("ip link set %s up", iface);
    CHECK(await_event(can, HAL_EV_LINK_UP, 3000, NULL));
    await_event(tx, HAL_EV_LINK_UP, 1000, NULL); /* the sender saw the same down/up */
    CHECK(send_one(tx, 0x102) == 0 && await_event(can, HAL_EV_FRAME, 2000, &ev) && ev.frame.id == 0x102);
    TEST_CASE("link: interface deleted -> HAL_EV_LINK_DOWN (ENODEV); re-created -> reopened, frames flow");
    sh("ip link del %s", iface);
    CHECK(await_event(can, HAL_EV_LINK_DOWN, 3000, &ev) && ev.err == ENODEV);
    r = send_one(can, 0x103);
    CHECK_MSG(r == -ENODEV, "send returned %d", r);
    sh("ip link add dev %s type vcan && ip link set %s up", iface);
    CHECK(await_event(can, HAL_EV_LINK_UP, 3000, NULL));
    hal_can_close(tx);
    tx = NULL;
    CHECK(hal_socketcan_open(&tx, iface, NULL) == 0);
    CHECK(tx != NULL && send_one(tx, 0x104) == 0 && await_event(can, HAL_EV_FRAME, 2000, &ev) && ev.frame.id == 0x104);
    CHECK(can->stats.link_downs == 2 && can->stats.rx_frames == 3);
    hal_can_close(tx);
    hal_can_close(can);
    return test_summary("vcan-link");
}

/* ---- a step of the wall clock while receiving (issue 15 item 1) ------------ */

/* Samples of the clock-step run: the kernel's stamp (CLOCK_REALTIME, the
 * log's time) and the time the HAL judged the sample by (mono_us). */
#define STEP_SAMPLES 600
static int64_t step_t_us[STEP_SAMPLES];
static int64_t step_judged_us[STEP_SAMPLES];
static int step_n;
static int step_out_of_order;

static void on_step_sample(void *ctx, const rig_processed *p)
{
    (void)ctx;
    if (step_n < STEP_SAMPLES) {
        if (p->sample->index != step_n) {
            step_out_of_order++;
        }
        step_t_us[step_n] = p->sample->t_us;
        step_judged_us[step_n] = p->sample->mono_us;
        step_n++;
    }
}

/* CLOCK_REALTIME stepped by delta_us, as NTP (or an operator's `date -s`) steps it
 * (read through hal/clock.h; setting it is this test's alone) */
static int step_wall_clock(int64_t delta_us)
{
    struct timespec ts;
    int64_t us = clock_real_us() + delta_us;
    ts.tv_sec = (time_t)(us / 1000000);
    ts.tv_nsec = (long)(us % 1000000) * 1000;
    return clock_settime(CLOCK_REALTIME, &ts);
}

/* one sample's four frames, as a node sends them (seq in byte 6, a loaded plate) */
static int send_sample(hal_can *tx, unsigned seq)
{
    static const uint32_t ids[4] = { RIG_ID_FP_FORCE, RIG_ID_FP_MOMENT, RIG_ID_EMG_A, RIG_ID_EMG_B };
    int p;
    for (p = 0; p < 4; ++p) {
        hal_can_frame f;
        memset(&f, 0, sizeof f);
        f.id = ids[p];
        f.len = 8;
        f.data[4] = 0x40;
        f.data[6] = (uint8_t)seq;
        if (hal_can_send(tx, &f) != 0) {
            return -1;
        }
    }
    return 0;
}

/* receive until `frames` sensor frames are in (or timeout_ms) */
static void receive_until(hal_can *rx, rig_input *ri, uint64_t frames, int timeout_ms)
{
    int64_t t0 = clock_mono_us() / 1000;
    while (ri->assembly.stats.frames < frames && clock_mono_us() / 1000 - t0 < timeout_ms) {
        hal_can_wait(rx, 5);
        rig_input_poll(ri, 1 << 16);
    }
}

/* The largest step between consecutive samples' times, in ms (signed: the
 * one of largest magnitude). */
static double largest_step_ms(const int64_t *t_us, int n)
{
    double worst = 0.0;
    int i;
    for (i = 1; i < n; ++i) {
        double d = (double)(t_us[i] - t_us[i - 1]) / 1000.0;
        if ((d < 0 ? -d : d) > (worst < 0 ? -worst : worst)) {
            worst = d;
        }
    }
    return worst;
}

/* A sender at about 1 kHz; between samples 199 and 200 the wall clock is
 * stepped +5 s, between 399 and 400 -10 s, each with nothing in flight (a
 * frame stamped before a step and read after it is judged with the new
 * offset: hal/README.md). Before issue 15 the HAL judged the kernel's
 * CLOCK_REALTIME stamp: the +5 s step made ~5000 missing samples and
 * aborted a landing; the -10 s step went unreported. */
static int cmd_clockstep(const char *iface)
{
    hal_can *tx = NULL;
    hal_can *rx = NULL;
    static rig_input ri;
    int k;
    int stepped = 0;
    double wall_ms;
    double judged_ms;
    TEST_CASE("clockstep: HAL sockets open");
    CHECK(hal_socketcan_open(&tx, iface, NULL) == 0);
    CHECK(hal_socketcan_open(&rx, iface, NULL) == 0);
    if (tx == NULL || rx == NULL) {
        return test_summary("vcan-clockstep");
    }
    CHECK(rig_input_init(&ri, rx, NULL, NULL, iface, 10, hal_issue_print_file, stdout, on_step_sample, NULL) == 0);
    step_n = 0;
    step_out_of_order = 0;
    for (k = 0; k < STEP_SAMPLES; ++k) {
        if (k == 200 || k == 400) {
            receive_until(rx, &ri, (uint64_t)k * 4, 5000);
            stepped += step_wall_clock(k == 200 ? 5000000 : -10000000) == 0;
        }
        if (send_sample(tx, (unsigned)(k % 256)) != 0) {
            break;
        }
        sleep_ms(1);
        rig_input_poll(&ri, 1 << 16);
    }
    receive_until(rx, &ri, (uint64_t)STEP_SAMPLES * 4, 5000);
    rig_input_finish(&ri);
    wall_ms = largest_step_ms(step_t_us, step_n);
    judged_ms = largest_step_ms(step_judged_us, step_n);
    printf("  %d samples (%llu missing, %llu time jumps, %llu steps back, %llu restarts, %llu stalls); largest step "
           "between samples: kernel stamp %+.1f ms, judged time %+.1f ms\n",
           step_n, (unsigned long long)ri.assembly.stats.missing, (unsigned long long)ri.issues.events[HAL_ISSUE_TIME_JUMP],
           (unsigned long long)ri.issues.events[HAL_ISSUE_TIME_BACKWARDS],
           (unsigned long long)ri.issues.events[HAL_ISSUE_SEQ_RESTART], (unsigned long long)ri.assembly.stats.stalls,
           wall_ms, judged_ms);
    TEST_CASE("clockstep: the wall clock stepped +5 s and -10 s, and the kernel's stamps show it");
    CHECK(stepped == 2);
    CHECK(step_n >= 401 && step_t_us[200] - step_t_us[199] > 4000000 && step_t_us[400] - step_t_us[399] < -9000000);
    TEST_CASE("clockstep: every sample in order and complete, none missing, no restart; judged on the monotonic "
              "clock (no step of a second or more between samples)");
    CHECK(step_n == STEP_SAMPLES && step_out_of_order == 0 && ri.assembly.stats.complete == STEP_SAMPLES);
    CHECK(ri.assembly.stats.missing == 0 && ri.issues.events[HAL_ISSUE_SEQ_RESTART] == 0);
    /* a sender stall in the loaded emulator is < 1 s (up to 185 ms measured, docs/PLATFORM.md) */
    CHECK_MSG(judged_ms > -1000.0 && judged_ms < 1000.0, "judged time stepped %+.1f ms", judged_ms);
    hal_can_close(tx);
    hal_can_close(rx);
    return test_summary("vcan-clockstep");
}

int main(int argc, char **argv)
{
    (void)check_rand_uniform;
    (void)check_rand64;
    setvbuf(stdout, NULL, _IOLBF, 0);
    if (argc >= 2 && strcmp(argv[1], "probe") == 0) {
        hal_can *c = NULL;
        int r = hal_socketcan_open(&c, "lo", NULL);
        hal_can_close(c);
        return r == -EAFNOSUPPORT ? 3 : 0;
    }
    if (argc == 4 && strcmp(argv[1], "roundtrip") == 0) {
        return cmd_roundtrip(argv[2], atol(argv[3]));
    }
    if (argc == 4 && strcmp(argv[1], "burst") == 0) {
        return cmd_burst(argv[2], atol(argv[3]));
    }
    if (argc >= 6 && argc <= 8 && strcmp(argv[1], "replay") == 0) {
        return cmd_replay(argv[2], argv[3], argv[4], argv[5], argc >= 7 ? atoi(argv[6]) : 0,
                          argc == 8 ? atol(argv[7]) : 0);
    }
    if (argc == 5 && strcmp(argv[1], "candump") == 0) {
        return cmd_candump(argv[2], argv[3], atol(argv[4]));
    }
    if (argc == 3 && strcmp(argv[1], "errors") == 0) {
        return cmd_errors(argv[2]);
    }
    if (argc == 3 && strcmp(argv[1], "link") == 0) {
        return cmd_link(argv[2]);
    }
    if (argc == 3 && strcmp(argv[1], "clockstep") == 0) {
        return cmd_clockstep(argv[2]);
    }
    fprintf(stderr, "usage: vcan-guest probe | roundtrip IFACE N | burst IFACE N | replay IFACE LOG timed|fast RECORD [RCVBUF [SPEED]] |\n"
                    "       candump IFACE OUT N | errors IFACE | link IFACE | clockstep IFACE\n");
    return 2;
}
