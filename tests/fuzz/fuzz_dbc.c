/*
 * fuzz_dbc.c — libFuzzer target: the DBC parser, then generic decoding of
 * a payload taken from the input with every signal it accepted (which
 * must all fit their message's DLC).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hal/dbc.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static dbc_db db;
    uint8_t payload[64];
    int i;
    dbc_parse(&db, (const char *)data, size, NULL, NULL);
    memset(payload, 0, sizeof payload);
    memcpy(payload, data, size < sizeof payload ? size : sizeof payload);
    for (i = 0; i < db.n_signals; ++i) {
        const dbc_signal *s = &db.signals[i];
        const dbc_message *m = &db.messages[s->message];
        int64_t raw;
        if (m->dlc > 64 || !dbc_signal_raw(s, payload, m->dlc, &raw)) {
            abort(); /* the parser let through a signal that does not fit */
        }
    }
    return 0;
}
