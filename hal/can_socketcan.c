/*
 * can_socketcan.c — the SocketCAN backend. This is the ONLY file in the
 * project that makes SocketCAN system calls (socket, bind, setsockopt,
 * recvmsg, send, ioctl, poll on a PF_CAN socket).
 *
 * What it does for the rig loop:
 *   - non-blocking raw socket, classic and (reported) CAN FD frames;
 *   - kernel receive timestamps (SO_TIMESTAMP, µs) on every frame: the
 *     kernel stamps them on CLOCK_REALTIME, which the candump log line
 *     keeps (t_us); for judging time (mono_us: seq vs time, latency) the
 *     stamp is moved onto CLOCK_MONOTONIC by the two clocks' offset read
 *     with the frame. An NTP step or `date -s` then shifts at most the
 *     frames already queued when it happened (the assembler judges those
 *     against seq), instead of every frame after it, which aborted a
 *     landing (issue 15 item 1);
 *   - kernel drops (SO_RXQ_OVFL: the socket's running drop counter arrives
 *     as ancillary data with every frame) turned into HAL_EV_DROPS, emitted
 *     before the frame that revealed them. SO_RXQ_OVFL alone misses drops
 *     after the last frame received (the tail of a burst: no later frame
 *     carries the counter), so whenever the queue is empty the same counter
 *     (sk_drops) is read with getsockopt(SO_MEMINFO) as well — found by the
 *     vcan test that replays a trial faster than the HAL reads it;
 *   - all error classes subscribed (CAN_RAW_ERR_FILTER), so error frames
 *     arrive as frames with HAL_CAN_FLAG_ERR;
 *   - link handling: ENETDOWN (ip link set down) -> HAL_EV_LINK_DOWN, then
 *     SIOCGIFFLAGS every retry_ms until IFF_UP -> HAL_EV_LINK_UP (the
 *     binding survives a down/up). ENODEV (interface deleted: the kernel
 *     unbinds the socket) -> HAL_EV_LINK_DOWN, the socket is closed and
 *     reopened every retry_ms until the interface exists again.
 */
#include <errno.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <linux/sock_diag.h>
#include <net/if.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include "can_if.h"
#include "clock.h"

#ifndef SO_RXQ_OVFL
#define SO_RXQ_OVFL 40 /* asm-generic/socket.h, since Linux 2.6.33 */
#endif
#ifndef SO_MEMINFO
#define SO_MEMINFO 55  /* asm-generic/socket.h, since Linux 4.12 */
#endif

typedef enum link_state { LINK_UP = 0, LINK_DOWN, LINK_GONE } link_state;

typedef struct sockcan {
    int fd;                     /* -1 while the interface is gone */
    hal_socketcan_config cfg;
    link_state link;
    int64_t next_check_us;      /* CLOCK_MONOTONIC time of the next link check */
    uint32_t drops_seen;        /* the kernel's counter at the last frame */
    uint32_t drops_total;       /* our running total (survives reopening) */
    int no_meminfo;             /* SO_MEMINFO unsupported (kernel < 4.12) */
    int have_pending;           /* a frame held back behind a HAL_EV_DROPS */
    hal_can_event pending;
    /* CLOCK_REALTIME - CLOCK_MONOTONIC, estimated (stamp()) */
    int64_t off_us;
    int64_t off_w_us;           /* its uncertainty: the bracket it was read in, aged */
    int64_t off_at_us;          /* when (monotonic) */
    int have_off;
} sockcan;

/* Open and bind the socket; 0 or -errno. */
static int sc_open_socket(sockcan *sc, const char *iface)
{
    struct sockaddr_can addr;
    int on = 1;
    can_err_mask_t err_mask = CAN_ERR_MASK;
    unsigned ifindex;
    int fd;
    int e;
    fd = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
    if (fd < 0) {
        return -errno;
    }
    ifindex = if_nametoindex(iface);
    if (ifindex == 0) {
        e = errno;
        close(fd);
        return (e == ENXIO || e == 0) ? -ENODEV : -e;
    }
    /* each option matters: without it a class of events would be lost silently */
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0 ||
        setsockopt(fd, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on) < 0 ||
        setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) < 0) {
        e = errno;
        close(fd);
        return -e;
    }
    if (!sc->cfg.no_fd_frames &&
        setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) < 0) {
        e = errno;
        close(fd);
        return -e;
    }
    /* SO_RCVBUFFORCE (root) may exceed net.core.rmem_max; SO_RCVBUF is capped by it */
    if (sc->cfg.rcvbuf_bytes > 0 &&
        setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &sc->cfg.rcvbuf_bytes, sizeof sc->cfg.rcvbuf_bytes) < 0 &&
        setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &sc->cfg.rcvbuf_bytes, sizeof sc->cfg.rcvbuf_bytes) < 0) {
        e = errno;
        close(fd);
        return -e;
    }
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = (int)ifindex;
    if (bind(fd, (struct sockaddr *)&addr, sizeof addr) < 0) {
        e = errno;
        close(fd);
        return -e;
    }
    sc->fd = fd;
    sc->drops_seen = 0; /* a new socket counts from zero */
    return 0;
}

/* 1 up, 0 down, -errno (-ENODEV: gone) */
static int sc_iface_up(const sockcan *sc, const char *iface)
{
    struct ifreq ifr;
    memset(&ifr, 0, sizeof ifr);
    strncpy(ifr.ifr_name, iface, IFNAMSIZ - 1);
    if (ioctl(sc->fd, SIOCGIFFLAGS, &ifr) < 0) {
        return -errno;
    }
    return (ifr.ifr_flags & IFF_UP) ? 1 : 0;
}

static void link_event(hal_can_event *ev, hal_can_event_kind kind, int err)
{
    memset(ev, 0, sizeof *ev);
    ev->kind = kind;
    ev->err = err;
}

static void sc_gone(sockcan *sc)
{
    if (sc->fd >= 0) {
        close(sc->fd);
        sc->fd = -1;
    }
    sc->link = LINK_GONE;
}

/* While down or gone: check (rate-limited) whether the link is back. */
static int sc_check_link(hal_can *c, sockcan *sc, hal_can_event *ev)
{
    int64_t now = clock_mono_us();
    int r;
    if (now < sc->next_check_us) {
        return 0;
    }
    sc->next_check_us = now + (int64_t)sc->cfg.retry_ms * 1000;
    if (sc->link == LINK_GONE) {
        r = sc_open_socket(sc, c->iface);
        if (r < 0) {
            return 0; /* still gone (or no CAN at all): keep trying */
        }
        sc->link = LINK_DOWN; /* exists again; is it up? */
    }
    r = sc_iface_up(sc, c->iface);
    if (r == 1) {
        sc->link = LINK_UP;
        link_event(ev, HAL_EV_LINK_UP, 0);
        return 1;
    }
    if (r == -ENODEV) {
        sc_gone(sc);
    }
    return 0;
}

/* The kernel's drop counter is now `counter`: if it moved on, fill a
 * HAL_EV_DROPS event and return 1. The counter can arrive out of date (a
 * frame's SO_RXQ_OVFL value is the count when it was queued, possibly
 * before a SO_MEMINFO read), so only an increase counts. */
static int drops_advance(sockcan *sc, uint32_t counter, hal_can_event *ev)
{
    uint32_t new_drops = counter - sc->drops_seen; /* unsigned: wraps correctly */
    if (new_drops == 0 || new_drops > 0x7FFFFFFFu) {
        return 0;
    }
    sc->drops_seen = counter;
    sc->drops_total += new_drops;
    memset(ev, 0, sizeof *ev);
    ev->kind = HAL_EV_DROPS;
    ev->dropped = new_drops;
    ev->drops_total = sc->drops_total;
    return 1;
}

/* queue empty: catch drops no frame will report */
static int sc_poll_drops(sockcan *sc, hal_can_event *ev)
{
    uint32_t mem[SK_MEMINFO_VARS];
    socklen_t len = sizeof mem;
    if (sc->no_meminfo) {
        return 0;
    }
    if (getsockopt(sc->fd, SOL_SOCKET, SO_MEMINFO, mem, &len) < 0 || len < (socklen_t)sizeof(uint32_t) * (SK_MEMINFO_DROPS + 1)) {
        sc->no_meminfo = 1;
        return 0;
    }
    return drops_advance(sc, mem[SK_MEMINFO_DROPS], ev);
}

static void from_kernel(const struct canfd_frame *kf, int nbytes, hal_can_frame *f)
{
    memset(f, 0, sizeof *f);
    if (kf->can_id & CAN_ERR_FLAG) {
        f->flags |= HAL_CAN_FLAG_ERR;
        f->id = kf->can_id & CAN_ERR_MASK;
    } else if (kf->can_id & CAN_EFF_FLAG) {
        f->flags |= HAL_CAN_FLAG_EFF;
        f->id = kf->can_id & CAN_EFF_MASK;
    } else {
        f->id = kf->can_id & CAN_SFF_MASK;
    }
    if (kf->can_id & CAN_RTR_FLAG) {
        f->flags |= HAL_CAN_FLAG_RTR;
    }
    if (nbytes == (int)CANFD_MTU) {
        f->flags |= HAL_CAN_FLAG_FD;
        if (kf->flags & CANFD_BRS) {
            f->flags |= HAL_CAN_FLAG_BRS;
        }
        if (kf->flags & CANFD_ESI) {
            f->flags |= HAL_CAN_FLAG_ESI;
        }
        f->len = kf->len > CANFD_MAX_DLEN ? CANFD_MAX_DLEN : kf->len;
    } else {
        f->len = kf->len > CAN_MAX_DLEN ? CAN_MAX_DLEN : kf->len;
    }
    memcpy(f->data, kf->data, f->len);
}

/* The offset CLOCK_REALTIME - CLOCK_MONOTONIC, kept by a minimum filter:
 * each read brackets a realtime read between two monotonic ones, and a
 * reading is taken when its bracket is narrower than the estimate's (aged
 * by 100 ppm of the time since, to follow NTP's slewing) or when it
 * disagrees with the estimate by more than both brackets and 1 ms (a step
 * of the clock). A wide bracket (the thread preempted between the reads;
 * tens of ms under a loaded emulator, measured in the vcan guest) never
 * enters the estimate, so consecutive frames keep the kernel's order. */
static int64_t clock_offset_us(sockcan *sc, int64_t *now_mono_us)
{
    int64_t m0 = clock_mono_us();
    int64_t rt_now = clock_real_us();
    int64_t m1 = clock_mono_us();
    int64_t w = m1 - m0;
    int64_t off = rt_now - (m0 + w / 2);
    *now_mono_us = m1;
    if (sc->have_off) {
        int64_t aged = sc->off_w_us + (m1 - sc->off_at_us) / 10000;
        int64_t d = off > sc->off_us ? off - sc->off_us : sc->off_us - off;
        if (w > aged && d <= (w + aged) / 2 + 1000) {
            return sc->off_us; /* the estimate is better than this reading and agrees with it */
        }
    }
    sc->have_off = 1;
    sc->off_us = off;
    sc->off_w_us = w;
    sc->off_at_us = m1;
    return off;
}

/* The kernel's CLOCK_REALTIME receive stamp rt_us (0: none) as the log's
 * time, and on CLOCK_MONOTONIC for judging (mono_us). */
static void stamp(sockcan *sc, hal_can_frame *f, int64_t rt_us)
{
    int64_t now_mono;
    int64_t offset_us = clock_offset_us(sc, &now_mono);
    f->t_us = rt_us != 0 ? rt_us : now_mono + offset_us;
    f->mono_us = f->t_us - offset_us;
    if (f->mono_us > now_mono) {
        f->mono_us = now_mono; /* stamped in our future: the offset moved meanwhile; now is the latest it can be */
    }
}

static int sc_recv(hal_can *c, hal_can_event *ev)
{
    sockcan *sc = c->impl;
    struct canfd_frame kf;
    struct iovec iov;
    struct msghdr msg;
    struct cmsghdr *cm;
    char ctrl[CMSG_SPACE(sizeof(struct timeval)) + CMSG_SPACE(sizeof(uint32_t))];
    ssize_t n;
    int64_t t_us = 0;
    int have_ovfl = 0;
    uint32_t ovfl = 0;
    if (sc->have_pending) {
        *ev = sc->pending;
        sc->have_pending = 0;
        return 1;
    }
    if (sc->link != LINK_UP) {
        return sc_check_link(c, sc, ev);
    }
    iov.iov_base = &kf;
    iov.iov_len = sizeof kf;
    memset(&msg, 0, sizeof msg);
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = ctrl;
    msg.msg_controllen = sizeof ctrl;
    n = recvmsg(sc->fd, &msg, MSG_DONTWAIT);
    if (n < 0) {
        int e = errno;
        if (e == EAGAIN || e == EWOULDBLOCK) {
            return sc_poll_drops(sc, ev);
        }
        if (e == EINTR) {
            return 0;
        }
        if (e == ENETDOWN) {
            sc->link = LINK_DOWN;
            sc->next_check_us = clock_mono_us() + (int64_t)sc->cfg.retry_ms * 1000;
            link_event(ev, HAL_EV_LINK_DOWN, e);
            return 1;
        }
        if (e == ENODEV) {
            sc_gone(sc);
            sc->next_check_us = clock_mono_us() + (int64_t)sc->cfg.retry_ms * 1000;
            link_event(ev, HAL_EV_LINK_DOWN, e);
            return 1;
        }
        return -e;
    }
    if (n != (ssize_t)CAN_MTU && n != (ssize_t)CANFD_MTU) {
        /* not a CAN CC/FD frame (e.g. CAN XL): reported as malformed input */
        memset(ev, 0, sizeof *ev);
        ev->kind = HAL_EV_BAD_INPUT;
        ev->what = "socket returned a frame that is neither CAN CC nor CAN FD size";
        return 1;
    }
    for (cm = CMSG_FIRSTHDR(&msg); cm != NULL; cm = CMSG_NXTHDR(&msg, cm)) {
        if (cm->cmsg_level != SOL_SOCKET) {
            continue;
        }
        if (cm->cmsg_type == SCM_TIMESTAMP) {
            struct timeval tv;
            memcpy(&tv, CMSG_DATA(cm), sizeof tv);
            t_us = (int64_t)tv.tv_sec * 1000000 + tv.tv_usec;
        } else if (cm->cmsg_type == SO_RXQ_OVFL) {
            memcpy(&ovfl, CMSG_DATA(cm), sizeof ovfl);
            have_ovfl = 1;
        }
    }
    memset(ev, 0, sizeof *ev);
    ev->kind = HAL_EV_FRAME;
    from_kernel(&kf, (int)n, &ev->frame);
    stamp(sc, &ev->frame, t_us);
    if (have_ovfl) {
        hal_can_event frame_ev = *ev;
        if (drops_advance(sc, ovfl, ev)) {
            sc->pending = frame_ev;
            sc->have_pending = 1;
        }
    }
    return 1;
}

static int sc_send(hal_can *c, const hal_can_frame *f)
{
    sockcan *sc = c->impl;
    struct canfd_frame kf;
    size_t mtu = (f->flags & HAL_CAN_FLAG_FD) ? CANFD_MTU : CAN_MTU;
    ssize_t n;
    if (sc->link != LINK_UP) {
        return sc->link == LINK_GONE ? -ENODEV : -ENETDOWN;
    }
    if (f->len > ((f->flags & HAL_CAN_FLAG_FD) ? CANFD_MAX_DLEN : CAN_MAX_DLEN)) {
        return -EINVAL;
    }
    memset(&kf, 0, sizeof kf);
    if (f->flags & HAL_CAN_FLAG_ERR) {
        kf.can_id = (f->id & CAN_ERR_MASK) | CAN_ERR_FLAG;
    } else if (f->flags & HAL_CAN_FLAG_EFF) {
        kf.can_id = (f->id & CAN_EFF_MASK) | CAN_EFF_FLAG;
    } else {
        kf.can_id = f->id & CAN_SFF_MASK;
    }
    if (f->flags & HAL_CAN_FLAG_RTR) {
        kf.can_id |= CAN_RTR_FLAG;
    }
    kf.len = f->len;
    if (f->flags & HAL_CAN_FLAG_FD) {
        kf.flags = (uint8_t)(((f->flags & HAL_CAN_FLAG_BRS) ? CANFD_BRS : 0) |
                             ((f->flags & HAL_CAN_FLAG_ESI) ? CANFD_ESI : 0));
    }
    memcpy(kf.data, f->data, f->len);
    n = send(sc->fd, &kf, mtu, MSG_DONTWAIT);
    if (n == (ssize_t)mtu) {
        return 0;
    }
    if (n >= 0) {
        return -EIO; /* a short write of a frame: should not happen, never hidden */
    }
    if (errno == ENETDOWN && sc->link == LINK_UP) {
        /* the down is reported once, by recv, as HAL_EV_LINK_DOWN */
        sc->link = LINK_DOWN;
        link_event(&sc->pending, HAL_EV_LINK_DOWN, ENETDOWN);
        sc->have_pending = 1;
        sc->next_check_us = clock_mono_us() + (int64_t)sc->cfg.retry_ms * 1000;
        return -ENETDOWN;
    }
    return -errno;
}

static int sc_wait(hal_can *c, int timeout_ms)
{
    sockcan *sc = c->impl;
    struct pollfd p;
    if (sc->have_pending) {
        return 1;
    }
    if (sc->link != LINK_UP) {
        int64_t left_us = sc->next_check_us - clock_mono_us();
        if (left_us > 0) {
            if (left_us > (int64_t)timeout_ms * 1000) {
                left_us = (int64_t)timeout_ms * 1000;
            }
            clock_sleep_us(left_us);
        }
        return clock_mono_us() >= sc->next_check_us;
    }
    p.fd = sc->fd;
    p.events = POLLIN;
    p.revents = 0;
    return poll(&p, 1, timeout_ms) > 0;
}

static void sc_close(hal_can *c)
{
    sockcan *sc = c->impl;
    if (sc->fd >= 0) {
        close(sc->fd);
    }
    free(sc);
    free(c);
}

static const hal_can_ops socketcan_ops = { "socketcan", sc_recv, sc_send, sc_wait, sc_close };

int hal_socketcan_open(hal_can **out, const char *iface, const hal_socketcan_config *cfg)
{
    hal_can *c;
    sockcan *sc;
    int r;
    *out = NULL;
    if (iface == NULL || strlen(iface) == 0 || strlen(iface) >= IFNAMSIZ) {
        return -EINVAL;
    }
    c = calloc(1, sizeof *c);
    sc = calloc(1, sizeof *sc);
    if (c == NULL || sc == NULL) {
        free(c);
        free(sc);
        return -ENOMEM;
    }
    sc->fd = -1;
    sc->cfg.retry_ms = 100;
    if (cfg != NULL) {
        sc->cfg = *cfg;
        if (sc->cfg.retry_ms <= 0) {
            sc->cfg.retry_ms = 100;
        }
    }
    strcpy(c->iface, iface);
    r = sc_open_socket(sc, iface);
    if (r < 0) {
        free(sc);
        free(c);
        return r;
    }
    c->ops = &socketcan_ops;
    c->impl = sc;
    r = sc_iface_up(sc, iface);
    if (r == 0) {
        /* bound to an interface that is down: say so first */
        sc->link = LINK_DOWN;
        link_event(&sc->pending, HAL_EV_LINK_DOWN, ENETDOWN);
        sc->have_pending = 1;
    }
    *out = c;
    return 0;
}
