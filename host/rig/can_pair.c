/*
 * can_pair.c — see can_pair.h.
 */
#include "can_pair.h"

#include <errno.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

typedef struct pair {
    int fd;
} pair;

static int pair_recv(hal_can *c, hal_can_event *ev)
{
    pair *p = c->impl;
    hal_can_frame f;
    ssize_t n = recv(p->fd, &f, sizeof f, MSG_DONTWAIT);
    if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) {
            return 0;
        }
        return -errno;
    }
    if (n == 0) {
        memset(ev, 0, sizeof *ev);
        ev->kind = HAL_EV_END; /* the producer closed its end */
        return 1;
    }
    if (n != (ssize_t)sizeof f) {
        memset(ev, 0, sizeof *ev);
        ev->kind = HAL_EV_BAD_INPUT;
        ev->what = "short packet on the bench socket pair";
        return 1;
    }
    memset(ev, 0, sizeof *ev);
    ev->kind = HAL_EV_FRAME;
    ev->frame = f;
    return 1;
}

static int pair_send(hal_can *c, const hal_can_frame *f)
{
    pair *p = c->impl;
    ssize_t n = send(p->fd, f, sizeof *f, MSG_DONTWAIT);
    if (n == (ssize_t)sizeof *f) {
        return 0;
    }
    return n < 0 ? -errno : -EIO;
}

static int pair_wait(hal_can *c, int timeout_ms)
{
    pair *p = c->impl;
    struct pollfd pf;
    pf.fd = p->fd;
    pf.events = POLLIN;
    pf.revents = 0;
    return poll(&pf, 1, timeout_ms) > 0;
}

static void pair_close(hal_can *c)
{
    pair *p = c->impl;
    close(p->fd);
    free(p);
    free(c);
}

static const hal_can_ops pair_ops = { "loopback", pair_recv, pair_send, pair_wait, pair_close };

int rig_pair_open(hal_can **rig_side, int *producer_fd, int buf_bytes)
{
    int sv[2];
    hal_can *c;
    pair *p;
    *rig_side = NULL;
    if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv) != 0) {
        return -errno;
    }
    if (buf_bytes > 0) {
        int i;
        for (i = 0; i < 2; ++i) {
            setsockopt(sv[i], SOL_SOCKET, SO_SNDBUF, &buf_bytes, sizeof buf_bytes);
            setsockopt(sv[i], SOL_SOCKET, SO_RCVBUF, &buf_bytes, sizeof buf_bytes);
        }
    }
    c = calloc(1, sizeof *c);
    p = calloc(1, sizeof *p);
    if (c == NULL || p == NULL) {
        free(c);
        free(p);
        close(sv[0]);
        close(sv[1]);
        return -ENOMEM;
    }
    p->fd = sv[0];
    c->ops = &pair_ops;
    c->impl = p;
    strcpy(c->iface, "loop0");
    *producer_fd = sv[1];
    *rig_side = c;
    return 0;
}

int rig_pair_write(int fd, const hal_can_frame *f)
{
    ssize_t n = send(fd, f, sizeof *f, MSG_DONTWAIT);
    if (n == (ssize_t)sizeof *f) {
        return 0;
    }
    return n < 0 ? -errno : -EIO;
}

long rig_pair_drain(int fd)
{
    hal_can_frame f;
    long n = 0;
    while (recv(fd, &f, sizeof f, MSG_DONTWAIT) > 0) {
        n++;
    }
    return n;
}
