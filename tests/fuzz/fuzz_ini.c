/*
 * fuzz_ini.c — libFuzzer target: the data-file reader (host/model/ini.c).
 * Invariants: the error count is what was reported; every entry kept has
 * a valid name, lives in a section that exists, and is the one ini_find
 * returns for its (section, key) — one entry per name, the hash index
 * agreeing with the table; a number read is finite and in its range;
 * ini_report_unused reports no more keys than there are.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "host/model/ini.h"
#include "fuzz_quiet.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int valid_name(const char *s)
{
    if (*s == '\0') {
        return 0;
    }
    for (; *s != '\0'; ++s) {
        char c = *s;
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
              c == '-')) {
            return 0;
        }
    }
    return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    ini_doc d;
    int errors;
    int i;
    if (text == NULL) {
        return 0;
    }
    memcpy(text, data, size);
    text[size] = '\0';
    fuzz_quiet_begin();
    errors = ini_parse(&d, "fuzz.ini", text);
    if (errors != d.errors || errors < 0) {
        abort();
    }
    for (i = 0; i < d.n_entries; ++i) {
        const ini_entry *e = &d.entries[i];
        double v = 0.0;
        if (!valid_name(e->key) || !valid_name(e->section) || !ini_has_section(&d, e->section) ||
            ini_find(&d, e->section, e->key) != e || e->source[0] == '\0' || e->value[0] == '\0') {
            abort();
        }
        if (ini_get_number(&d, e->section, e->key, 0, -1e6, 1e6, &v) && !(isfinite(v) && v >= -1e6 && v <= 1e6)) {
            abort();
        }
    }
    if (ini_report_unused(&d, NULL) > d.n_entries) {
        abort();
    }
    fuzz_quiet_end();
    ini_free(&d);
    free(text);
    return 0;
}
