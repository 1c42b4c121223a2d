/*
 * dbc.h — a small reader for the Vector DBC format: messages (BO_) and
 * signals (SG_), enough to check the code's bus table against
 * data/can/landing-rig.dbc and to decode frames generically.
 *
 * Every other statement (VERSION, NS_, BU_, CM_, BA_, VAL_, ...) is
 * skipped. A comment string that spans lines must not have a line that
 * begins with "BO_" or "SG_". Errors are reported with the line number and
 * counted; parsing goes on. Storage is fixed (no allocation): the bounds
 * below are errors, not silent truncation.
 */
#ifndef HAL_DBC_H
#define HAL_DBC_H

#include <stddef.h>
#include <stdint.h>

#define DBC_MAX_MESSAGES 64
#define DBC_MAX_SIGNALS 512
#define DBC_NAME_MAX 64
#define DBC_UNIT_MAX 32

typedef struct dbc_signal {
    char name[DBC_NAME_MAX];
    int message;            /* index into dbc_db.messages */
    unsigned start_bit;     /* as written: Intel = LSB, Motorola = MSB (sawtooth numbering) */
    unsigned length;        /* 1..64 */
    int little_endian;      /* @1 = 1 (Intel), @0 = 0 (Motorola) */
    int is_signed;          /* '-' = 1 */
    int multiplex;          /* 0 none, 1 multiplexer switch (M), 2 multiplexed (m<n>) */
    double scale;
    double offset;
    double min;
    double max;
    char unit[DBC_UNIT_MAX];
    int line;
} dbc_signal;

typedef struct dbc_message {
    uint32_t id;            /* without the extended flag */
    int extended;           /* id had bit 31 set */
    char name[DBC_NAME_MAX];
    unsigned dlc;
    char sender[DBC_NAME_MAX];
    int first_signal;       /* index into dbc_db.signals */
    int n_signals;
    int line;
} dbc_message;

typedef void (*dbc_report_fn)(void *ctx, int line, const char *message);

typedef struct dbc_db {
    dbc_message messages[DBC_MAX_MESSAGES];
    int n_messages;
    dbc_signal signals[DBC_MAX_SIGNALS];
    int n_signals;
    int errors;
} dbc_db;

/* Parse len bytes of text. report (may be NULL) gets each error. Returns
 * the number of errors. */
int dbc_parse(dbc_db *db, const char *text, size_t len, dbc_report_fn report, void *ctx);

const dbc_message *dbc_find_message(const dbc_db *db, uint32_t id);
const dbc_signal *dbc_find_signal(const dbc_db *db, const dbc_message *m, const char *name);

/* Raw value of signal s in an 8..64-byte payload of data_len bytes:
 * sign-extended when signed. Returns 0 if the signal does not fit in
 * data_len bytes, else 1. */
int dbc_signal_raw(const dbc_signal *s, const uint8_t *data, size_t data_len, int64_t *raw);

#endif
