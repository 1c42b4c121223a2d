/*
 * fmt.h — a tiny text builder for freestanding code: appends strings,
 * decimal and hexadecimal integers to a caller's fixed buffer. Never writes
 * past the buffer; the text is always NUL-terminated; overflow truncates and
 * is remembered in `truncated`. No division (64-bit decimal conversion by
 * subtracting powers of ten), no libc, every loop bounded.
 */
#ifndef LM_FMT_H
#define LM_FMT_H

#include <stdint.h>

typedef struct lm_fmt {
    char *buf;
    uint32_t size; /* bytes in buf, >= 1 */
    uint32_t len;  /* characters written, excluding the NUL */
    int truncated;
} lm_fmt;

void lm_fmt_init(lm_fmt *f, char *buf, uint32_t size);
void lm_fmt_str(lm_fmt *f, const char *s);
void lm_fmt_char(lm_fmt *f, char c);
/* unsigned decimal, no leading zeros */
void lm_fmt_u64(lm_fmt *f, uint64_t v);
/* signed decimal */
void lm_fmt_i64(lm_fmt *f, int64_t v);
/* "0x" and exactly `digits` lowercase hex digits (1..16) */
void lm_fmt_hex(lm_fmt *f, uint64_t v, uint32_t digits);

#endif
