/*
 * fuzz_candump.c — libFuzzer target: the candump -l line parser and the
 * bounded file reader. Invariant checked besides memory safety: a line the
 * parser accepts as a frame formats back and re-parses to the same frame.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/candump_log.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    candump_entry e;
    candump_entry back;
    char line[CANDUMP_LINE_MAX + 32];
    FILE *fp;
    candump_reader rd;
    int guard = 0;
    if (candump_parse_line((const char *)data, size, &e) == CANDUMP_FRAME) {
        int n = candump_format_line(line, sizeof line, &e.frame, e.iface);
        if (n < 0 || candump_parse_line(line, (size_t)n, &back) != CANDUMP_FRAME || back.frame.id != e.frame.id ||
            back.frame.len != e.frame.len || back.frame.flags != e.frame.flags ||
            memcmp(back.frame.data, e.frame.data, e.frame.len) != 0 || back.frame.t_us != e.frame.t_us) {
            abort();
        }
    }
    /* the same bytes as a whole file, line by line */
    fp = fmemopen((void *)data, size, "r");
    if (fp != NULL) {
        candump_reader_init(&rd, fp);
        while (candump_reader_next(&rd, &e) == 1 && guard++ < 100000) {
        }
        fclose(fp);
    }
    return 0;
}
