/*
 * cmd_bench_rig.c — `landing bench-rig`: the rig loop at 1 kHz under a
 * SYNTHETIC stream of landings (host/rig/cycle.h), measuring for every PRED_GRF
 * the time from its sample's frame arrival (kernel receive timestamp on
 * SocketCAN; the producer's send stamp on the loopback pair) to its send,
 * and the loop's CPU time per sample. A producer thread paces the stream
 * with absolute 1 ms ticks (clock_sleep_until_mono_ns).
 */
#include <errno.h>
#include <getopt.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "hal/can_if.h"
#include "host/rig/can_pair.h"
#include "host/rig/cycle.h"
#include "host/rig/loop.h"
#include "host/rig/profile.h"
#include "args.h"
#include "cli.h"
#include "rig_opts.h"
#include "hal/clock.h"

typedef struct producer {
    int use_pair;
    int fd;                 /* pair */
    hal_can *can;           /* vcan: the producer's own socket */
    rig_cycle cycle;
    int64_t n_samples;
    int fifo_priority;
    volatile int stop;
    uint64_t sent;
    uint64_t lost;          /* writes refused */
    uint64_t late_ticks;    /* woke more than 500 us after its tick */
    uint64_t drained;
    int64_t max_wake_late_us;
} producer;

static void *producer_main(void *arg)
{
    producer *p = arg;
    int64_t tick_ns;
    int64_t k;
    if (p->fifo_priority > 0) {
        struct sched_param sp;
        memset(&sp, 0, sizeof sp);
        sp.sched_priority = p->fifo_priority;
        pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    }
    tick_ns = clock_mono_ns() + 20 * 1000000L; /* let the loop settle */
    for (k = 0; k < p->n_samples && !p->stop; ++k) {
        hal_can_frame f[4];
        int64_t late;
        int i;
        clock_sleep_until_mono_ns(tick_ns);
        late = (clock_mono_ns() - tick_ns) / 1000;
        if (late > 500) {
            p->late_ticks++;
        }
        if (late > p->max_wake_late_us) {
            p->max_wake_late_us = late;
        }
        rig_cycle_sample(&p->cycle, k, f);
        for (i = 0; i < 4; ++i) {
            int r;
            f[i].t_us = clock_real_us();
            f[i].mono_us = clock_mono_us(); /* the latency clock (host/rig/can_tap.h) */
            r = p->use_pair ? rig_pair_write(p->fd, &f[i]) : hal_can_send(p->can, &f[i]);
            if (r == 0) {
                p->sent++;
            } else {
                p->lost++;
            }
        }
        if (p->use_pair) {
            p->drained += (uint64_t)rig_pair_drain(p->fd);
        } else {
            hal_can_event ev;
            while (hal_can_recv(p->can, &ev) == 1) {
                p->drained++;
            }
        }
        tick_ns += 1000000L;
    }
    return NULL;
}

static void help(void)
{
    printf("usage: landing bench-rig [--backend loopback|vcan] [--iface IFACE] [--seconds S] [--profile FILE]\n"
           "                         [--forecast inline|thread] [--rt-priority N] [--format csv|md]\n"
           "                         [--record FILE] [--events FILE]\n\n"
           "Runs the rig loop (landing rig) for S seconds (default 60) against a SYNTHETIC 1 kHz stream\n"
           "of landings, one every 0.5 s (host/rig/cycle.h), and prints the latency of every PRED_GRF from its\n"
           "sample's frame arrival to its send, and what was lost:\n"
           "  backend,samples,p50_us,p99_us,p999_us,max_us,lost\n"
           "(csv, the default; md: a table). Backends:\n"
           "  loopback  an in-process socket pair and a producer thread (any host)\n"
           "  vcan      SocketCAN on IFACE (default vcan0): the producer sends on its own socket\n"
           "            (needs a kernel with CAN: make bench-rig-vcan runs it in the qemu guest)\n"
           "The profile defaults to the embedded data/rig/bench.ini. CPU time per sample (landing and\n"
           "other samples), the forecast worker's CPU, deadline misses and the producer's wake-up\n"
           "lateness follow as '#' lines (on stderr in csv mode). lost = frames the producer could not\n"
           "send + kernel drops + missing or incomplete samples + refused sends + recorder losses.\n");
}

static void print_extra(FILE *out, const char *backend, const producer *prod, const rig_loop_stats *st,
                        const rig_latency *lat, const rig_profile *prof)
{
    fprintf(out,
            "# %s: %.1f s, %llu samples sent by the producer (%llu frames, %llu refused), %llu landings, "
            "%llu PRED_GRF (%llu expected), mean latency %.1f us\n",
            backend, st->wall_s, (unsigned long long)prod->n_samples, (unsigned long long)prod->sent,
            (unsigned long long)prod->lost, (unsigned long long)st->engine.landings,
            (unsigned long long)st->engine.pred_grf,
            (unsigned long long)(st->engine.landings * (uint64_t)prof->landing_samples),
            lat->count ? lat->sum_us / (double)lat->count : 0.0);
    fprintf(out,
            "# cpu: loop thread %.3f s = %.1f us per sample; %.1f us per landing sample (%llu), %.1f us per other "
            "sample (%llu); forecast: %.3f s in the loop's idle time (%.1f us per landing sample), worker %.3f s; "
            "forecast steps %llu in idle time, %llu at publishing\n",
            st->cpu_s, st->engine.samples ? st->cpu_s * 1e6 / (double)st->engine.samples : 0.0, st->cpu_us_landing,
            (unsigned long long)st->samples_landing, st->cpu_us_other, (unsigned long long)st->samples_other,
            st->cpu_idle_s, st->samples_landing ? st->cpu_idle_s * 1e6 / (double)st->samples_landing : 0.0,
            st->worker_cpu_s, (unsigned long long)st->engine.forecast_idle_steps,
            (unsigned long long)st->engine.forecast_forced_steps);
    fprintf(out,
            "# deadline misses (PRED_GRF > 1000 us) %llu; forecasts %llu, late %llu; kernel drops %llu, missing "
            "samples %llu, incomplete %llu; producer woke > 500 us late %llu times (max %lld us); memory %s, %s; "
            "page faults while running %ld minor, %ld major\n",
            (unsigned long long)st->deadline_misses, (unsigned long long)st->engine.forecasts,
            (unsigned long long)st->engine.forecasts_late, (unsigned long long)st->kernel_drops,
            (unsigned long long)st->samples_missing, (unsigned long long)st->samples_incomplete,
            (unsigned long long)prod->late_ticks, (long long)prod->max_wake_late_us,
            st->rt.locked ? "locked" : "not locked", st->rt.fifo ? "SCHED_FIFO" : "normal scheduling",
            st->minor_faults, st->major_faults);
}

typedef struct bench_opts {
    const char *backend;
    const char *iface;
    const char *profile;
    int csv;
    double seconds;
} bench_opts;

/* one of bench-rig's own options; CLI_OK, CLI_USAGE, or -1 for --help */
static int bench_opt(int opt, const char *arg, const char *bad, bench_opts *b)
{
    switch (opt) {
    case 'b': b->backend = arg; return CLI_OK;
    case 'i': b->iface = arg; return CLI_OK;
    case 's': return cli_arg_real("bench-rig", "--seconds", arg, (cli_range){ 0.5, 86400.0, 0, 0, "s" }, &b->seconds);
    case 'p': b->profile = arg; return CLI_OK;
    case 'F':
        if (strcmp(arg, "csv") != 0 && strcmp(arg, "md") != 0) {
            return cli_usage_error("bench-rig", "--format must be csv or md, not '%s'", arg);
        }
        b->csv = strcmp(arg, "csv") == 0;
        return CLI_OK;
    case 'h': help(); return -1;
    default: return cli_usage_error("bench-rig", "unknown or incomplete option '%s'", bad);
    }
}

static int parse_opts(int argc, char **argv, bench_opts *b, rig_loop_opts *o)
{
    static const struct option opts[] = {
        { "backend", required_argument, NULL, 'b' }, { "iface", required_argument, NULL, 'i' },
        { "seconds", required_argument, NULL, 's' }, { "profile", required_argument, NULL, 'p' },
        { "forecast", required_argument, NULL, 'f' }, { "rt-priority", required_argument, NULL, 'q' },
        { "format", required_argument, NULL, 'F' },  { "record", required_argument, NULL, 'R' },
        { "events", required_argument, NULL, 'e' },  { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 } };
    int opt;
    b->backend = "loopback";
    b->iface = "vcan0";
    b->profile = "bench";
    b->csv = 1;
    b->seconds = 60.0;
    cli_rig_opts_init(o);
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        /* 98 at most: the producer thread runs one priority above the loop */
        int r = cli_rig_shared_opt("bench-rig", opt, optarg, 98, o);
        if (r == CLI_NOT_MINE) {
            r = bench_opt(opt, optarg, argv[optind - 1], b);
        }
        if (r != CLI_OK) {
            return r;
        }
    }
    if (optind < argc) {
        return cli_usage_error("bench-rig", "unexpected argument '%s'", argv[optind]);
    }
    if (strcmp(b->backend, "loopback") != 0 && strcmp(b->backend, "vcan") != 0) {
        return cli_usage_error("bench-rig", "--backend must be loopback or vcan, not '%s'", b->backend);
    }
    return CLI_OK;
}

/* the producer (the bus) and the loop's backend; 0 or CLI_FAIL (said why) */
static int open_backends(const bench_opts *b, const rig_profile *prof, const rig_loop_opts *o, producer *prod,
                         hal_can **can)
{
    rig_cycle_config cc;
    int loop_prio = o->fifo_priority >= 0 ? o->fifo_priority : prof->fifo_priority;
    int r;
    memset(&cc, 0, sizeof cc);
    cc.cycle_ms = 500;
    cc.touchdown_ms = 250;
    cc.unload_ms = 400;
    memset(prod, 0, sizeof *prod);
    if (rig_cycle_init(&prod->cycle, &cc) != 0) {
        fprintf(stderr, "landing bench-rig: bad landing cycle\n");
        return CLI_FAIL;
    }
    prod->n_samples = (int64_t)(b->seconds * 1000.0 + 0.5);
    /* the producer stands for the bus: one priority above the loop when FIFO is used */
    prod->fifo_priority = loop_prio > 0 ? loop_prio + 1 : 0;
    if (strcmp(b->backend, "loopback") == 0) {
        r = rig_pair_open(can, &prod->fd, 4 << 20);
        prod->use_pair = 1;
    } else {
        r = cli_rig_open_socketcan(b->iface, prof, can);
        if (r == 0) {
            r = hal_socketcan_open(&prod->can, b->iface, NULL);
        }
    }
    if (r != 0) {
        fprintf(stderr, "landing bench-rig: cannot open the %s backend: %s\n", b->backend, strerror(-r));
        hal_can_close(*can);
        return CLI_FAIL;
    }
    return 0;
}

/* the loop with the producer on its own thread (signals stay with the loop) */
static int run_bench(const rig_profile *prof, const rig_models *models, const rig_loop_opts *o, producer *prod,
                     rig_loop_stats *st)
{
    pthread_t th;
    sigset_t block;
    sigset_t old;
    int r;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &block, &old);
    r = pthread_create(&th, NULL, producer_main, prod);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (r != 0) {
        fprintf(stderr, "landing bench-rig: cannot start the producer: %s\n", strerror(r));
        return -1;
    }
    r = rig_loop_run(prof, models, o, st);
    prod->stop = 1;
    pthread_join(th, NULL);
    return r;
}

static void print_latency(const bench_opts *b, const rig_latency *lat, uint64_t lost)
{
    if (b->csv) {
        printf("backend,samples,p50_us,p99_us,p999_us,max_us,lost\n");
        printf("%s,%llu,%lld,%lld,%lld,%lld,%llu\n", b->backend, (unsigned long long)lat->count,
               (long long)rig_lat_quantile(lat, 0.5), (long long)rig_lat_quantile(lat, 0.99),
               (long long)rig_lat_quantile(lat, 0.999), (long long)lat->max_us, (unsigned long long)lost);
    } else {
        printf("| backend | PRED_GRF samples | p50 us | p99 us | p99.9 us | max us | lost |\n"
               "|---|---:|---:|---:|---:|---:|---:|\n");
        printf("| %s | %llu | %lld | %lld | %lld | %lld | %llu |\n\n", b->backend, (unsigned long long)lat->count,
               (long long)rig_lat_quantile(lat, 0.5), (long long)rig_lat_quantile(lat, 0.99),
               (long long)rig_lat_quantile(lat, 0.999), (long long)lat->max_us, (unsigned long long)lost);
    }
    fflush(stdout);
}

int cmd_bench_rig(int argc, char **argv)
{
    static rig_profile prof;
    static rig_models models;
    static rig_loop_stats st;
    static rig_latency lat;
    static producer prod;
    bench_opts b;
    rig_loop_opts o;
    hal_can *can = NULL;
    uint64_t lost;
    int r = parse_opts(argc, argv, &b, &o);
    if (r != CLI_OK) {
        return r < 0 ? CLI_OK : r;
    }
    if (rig_profile_load(b.profile, NULL, &prof, &models) != 0) {
        fprintf(stderr, "landing bench-rig: errors in the profile %s\n", b.profile);
        return CLI_FAIL;
    }
    if (open_backends(&b, &prof, &o, &prod, &can) != 0) {
        return CLI_FAIL;
    }
    rig_lat_reset(&lat);
    o.can = can;
    o.source = prod.use_pair ? "loop0" : b.iface;
    o.record_iface = o.source;
    o.live = 1;
    o.measure = 1;
    o.max_seconds = b.seconds + 0.3; /* the producer starts 20 ms late; let the last sample through */
    memset(&st, 0, sizeof st);
    st.lat = &lat;
    r = run_bench(&prof, &models, &o, &prod, &st);
    hal_can_close(can);
    if (prod.can != NULL) {
        hal_can_close(prod.can);
    }
    if (prod.use_pair) {
        close(prod.fd);
    }
    if (r != 0) {
        return CLI_FAIL;
    }
    lost = prod.lost + st.kernel_drops + st.samples_missing + st.samples_incomplete + st.tx_failed + st.recorder_lost;
    print_latency(&b, &lat, lost);
    print_extra(b.csv ? stderr : stdout, b.backend, &prod, &st, &lat, &prof);
    return st.backend_error != 0 ? CLI_FAIL : CLI_OK;
}
