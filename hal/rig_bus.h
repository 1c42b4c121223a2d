/*
 * rig_bus.h — the landing rig's CAN bus (docs/RIG-BUS.md) as data,
 * and the one table-driven encoder/decoder that uses it.
 *
 * rig_messages[] is the code's copy of data/can/landing-rig.dbc; the test
 * tests/test_hal_dbc.c parses the DBC and checks every message (id, DLC,
 * sender) and every signal (start bit, length, byte order, sign, scale,
 * offset, unit) against this table, and decodes random payloads both ways.
 * Change the two together.
 *
 * All signals are Intel (little-endian) as the bus defines; start_bit is
 * the DBC start bit (the LSB's position, bit 0 = byte 0 bit 0).
 */
#ifndef HAL_RIG_BUS_H
#define HAL_RIG_BUS_H

#include <stdint.h>

#include "can_frame.h"

#define RIG_ID_FP_FORCE 0x100u
#define RIG_ID_FP_MOMENT 0x101u
#define RIG_ID_EMG_A 0x110u
#define RIG_ID_EMG_B 0x111u
#define RIG_ID_TD_BODY 0x130u
#define RIG_ID_TD_ANGLES 0x131u
#define RIG_ID_TD_RATES 0x132u
#define RIG_ID_PRED_GRF 0x200u
#define RIG_ID_PRED_FORECAST 0x201u
#define RIG_ID_PRED_INTERNAL 0x202u
#define RIG_ID_RIG_STATUS 0x210u
#define RIG_ID_RIG_CMD 0x300u

#define RIG_MAX_SIGNALS 10

/* Signal positions shared by the four sensor frames (FP_FORCE, FP_MOMENT,
 * EMG_A, EMG_B): three int16 channels, seq, then status bits. */
enum {
    RIG_SIG_CH0 = 0,          /* Fx | Mx | gastrocnemius | vastus lateralis */
    RIG_SIG_CH1 = 1,          /* Fy | My | tibialis anterior | rectus femoris */
    RIG_SIG_CH2 = 2,          /* Fz | Mz | biceps femoris | gluteus maximus */
    RIG_SIG_SEQ = 3,
    RIG_SIG_SATURATED = 4,    /* force plate status bit 0 */
    RIG_SIG_TRIGGER = 5,      /* force plate status bit 1 (Fz above 25 N) */
    RIG_SIG_ZEROING = 6,      /* force plate status bit 2 */
    RIG_SIG_LEADOFF = 4       /* EMG status bit 0 */
};

/* Controller outputs PRED_GRF / PRED_FORECAST / PRED_INTERNAL: three values,
 * seq, then the flag bits. */
enum {
    RIG_SIG_OUT0 = 0,
    RIG_SIG_OUT1 = 1,
    RIG_SIG_OUT2 = 2,
    RIG_SIG_OUT_SEQ = 3,
    RIG_SIG_FLAG_RUNNING = 4,
    RIG_SIG_FLAG_OVERFLOW = 5,
    RIG_SIG_FLAG_HELD = 6,
    RIG_SIG_FLAG_FORECAST_VALID = 7,
    RIG_SIG_FLAG_RISK = 8
};

typedef struct rig_signal {
    const char *name;      /* as in the DBC */
    uint8_t start_bit;     /* DBC start bit (Intel: LSB position) */
    uint8_t length;        /* bits */
    uint8_t little_endian; /* 1 = Intel (@1); every signal on this bus */
    uint8_t is_signed;     /* two's complement */
    double scale;          /* physical = raw * scale + offset */
    double offset;
    const char *unit;
} rig_signal;

typedef struct rig_message {
    uint32_t id;
    const char *name;
    uint8_t dlc;
    const char *sender;
    const rig_signal *signals;
    int n_signals;
} rig_message;

extern const rig_message rig_messages[];
extern const int rig_n_messages;

const rig_message *rig_message_by_id(uint32_t id);

/* Why a frame could not be decoded (0 = decoded). */
typedef enum rig_decode_result {
    RIG_OK = 0,
    RIG_UNKNOWN_ID,     /* not on this bus */
    RIG_WRONG_DLC,      /* known id, length differs from the DBC */
    RIG_RTR,            /* remote request: no data */
    RIG_ERROR_FRAME,    /* error frame (bus/controller condition) */
    RIG_FD_FRAME,       /* the bus is classic CAN */
    RIG_EXTENDED_ID     /* the bus uses 11-bit ids only */
} rig_decode_result;

const char *rig_decode_result_name(rig_decode_result r);

typedef struct rig_msg {
    const rig_message *msg;
    int64_t raw[RIG_MAX_SIGNALS];  /* sign-extended raw values, in signal order */
} rig_msg;

/* Decode frame f by the table. On anything but RIG_OK, out->msg is the
 * message the id names (or NULL) and raw[] is zero. */
rig_decode_result rig_decode(const hal_can_frame *f, rig_msg *out);

/* Physical value of signal i: raw * scale + offset. */
double rig_phys(const rig_msg *m, int i);

/* Encode physical values (phys[i] for each signal of msg) into a classic
 * frame. Values are rounded to the nearest step; values outside the
 * signal's range (or NaN) are clamped (NaN -> 0). Returns the number of
 * values clamped, so the caller can set its overflow flag. */
int rig_encode(const rig_message *msg, const double *phys, hal_can_frame *f);

/* Raw bit access, Intel byte order: the value of `length` bits starting at
 * start_bit of an 8-byte payload (unsigned), and its inverse. */
uint64_t rig_bits_get(const uint8_t *data, unsigned start_bit, unsigned length);
void rig_bits_set(uint8_t *data, unsigned start_bit, unsigned length, uint64_t value);

#endif
