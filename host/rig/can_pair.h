/*
 * can_pair.h — the bench's loopback bus: a hal_can backend for the rig on
 * one end of an AF_UNIX SOCK_SEQPACKET socket pair, a producer thread on
 * the other. One frame per packet; the producer stamps each frame with
 * CLOCK_REALTIME just before writing it (there is no kernel CAN timestamp
 * here), so the rig's latency clock includes the socket hand-over and the
 * loop's wake-up, as on SocketCAN. The rig's sends go back to the
 * producer, which drains them. A full socket refuses the producer's write
 * (counted by the producer as lost); nothing is dropped silently.
 */
#ifndef LM_RIG_CAN_PAIR_H
#define LM_RIG_CAN_PAIR_H

#include "hal/can_if.h"

/* Open the pair; *producer_fd is the producer's non-blocking end. */
int rig_pair_open(hal_can **rig_side, int *producer_fd, int buf_bytes);
/* Producer side: 0, or -errno (-EAGAIN: full). */
int rig_pair_write(int fd, const hal_can_frame *f);
/* Producer side: read and discard what the rig sent; returns frames read. */
long rig_pair_drain(int fd);

#endif
