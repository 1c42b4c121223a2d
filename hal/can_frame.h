/*
 * can_frame.h — the HAL's CAN frame: one struct for classic CAN, RTR, error
 * and CAN FD frames, with explicit flag bits (the shape of Zephyr's
 * struct can_frame) and the receive time in microseconds.
 *
 * Nothing here depends on <linux/can.h>: only hal/can_socketcan.c converts
 * to and from the kernel's structs, so the rest of the HAL builds and tests
 * anywhere.
 */
#ifndef HAL_CAN_FRAME_H
#define HAL_CAN_FRAME_H

#include <stdint.h>

#define HAL_CAN_MAX_DLEN 8     /* classic CAN payload */
#define HAL_CANFD_MAX_DLEN 64  /* CAN FD payload */
#define HAL_CAN_SFF_MASK 0x7FFu
#define HAL_CAN_EFF_MASK 0x1FFFFFFFu

/* hal_can_frame.flags */
#define HAL_CAN_FLAG_EFF 0x01u /* 29-bit identifier */
#define HAL_CAN_FLAG_RTR 0x02u /* remote transmission request (no data) */
#define HAL_CAN_FLAG_ERR 0x04u /* error frame: id holds the error class bits (linux/can/error.h) */
#define HAL_CAN_FLAG_FD 0x08u  /* CAN FD frame */
#define HAL_CAN_FLAG_BRS 0x10u /* CAN FD bit-rate switch */
#define HAL_CAN_FLAG_ESI 0x20u /* CAN FD error state indicator */
#define HAL_CAN_FLAG_TX 0x40u  /* sent by this program (the recorder marks it " T") */

typedef struct hal_can_frame {
    uint32_t id;     /* 11- or 29-bit identifier without flag bits; error class for ERR */
    uint8_t flags;   /* HAL_CAN_FLAG_* */
    uint8_t len;     /* payload length in bytes: 0..8 (classic, RTR: requested DLC), 0..64 (FD) */
    uint8_t data[HAL_CANFD_MAX_DLEN];
    int64_t t_us;    /* receive (or send) time, µs since the Unix epoch; 0 = unknown. The wall
                        clock: what a candump log line says (readers expect seconds since 1970) */
    int64_t mono_us; /* the time to judge intervals by, µs, 0 = use t_us: live, the kernel's receive
                        stamp on CLOCK_MONOTONIC (or the adapter's hardware clock), which no clock
                        change steps; a replay leaves it 0 (the log's time is all there is) */
} hal_can_frame;

/* 1 if len is a length a CAN FD frame can have (0..8, 12, 16, 20, 24, 32, 48, 64). */
int hal_canfd_valid_len(unsigned len);

#endif
