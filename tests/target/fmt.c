/*
 * fmt.c — see fmt.h.
 */
#include "fmt.h"

#define LM_FMT_MAX_STR 4096u /* bound on one appended string */

void lm_fmt_init(lm_fmt *f, char *buf, uint32_t size)
{
    f->buf = buf;
    f->size = size;
    f->len = 0u;
    f->truncated = 0;
    if (size > 0u) {
        buf[0] = '\0';
    }
}

void lm_fmt_char(lm_fmt *f, char c)
{
    if (f->len + 1u >= f->size) {
        f->truncated = 1;
        return;
    }
    f->buf[f->len] = c;
    f->len++;
    f->buf[f->len] = '\0';
}

void lm_fmt_str(lm_fmt *f, const char *s)
{
    uint32_t i;
    /* bounded (no unbounded loop on the target); it stops at the
     * terminator, so a short literal is never read past its end */
    /* cppcheck-suppress arrayIndexOutOfBoundsCond */
    for (i = 0u; (i < LM_FMT_MAX_STR) && (s[i] != '\0'); ++i) {
        /* cppcheck-suppress arrayIndexOutOfBounds */
        lm_fmt_char(f, s[i]);
    }
}

void lm_fmt_u64(lm_fmt *f, uint64_t v)
{
    /* 10^19 ... 10^0 */
    static const uint64_t pow10[20] = {
        10000000000000000000u, 1000000000000000000u, 100000000000000000u,
        10000000000000000u, 1000000000000000u, 100000000000000u, 10000000000000u,
        1000000000000u, 100000000000u, 10000000000u, 1000000000u, 100000000u,
        10000000u, 1000000u, 100000u, 10000u, 1000u, 100u, 10u, 1u };
    int started = 0;
    uint32_t i;
    for (i = 0u; i < 20u; ++i) {
        uint32_t d = 0u;
        uint32_t k;
        for (k = 0u; (k < 9u) && (v >= pow10[i]); ++k) {
            v -= pow10[i];
            d++;
        }
        /* the leading power (10^19) fits at most once in 2^64, so nine passes always suffice */
        if ((d != 0u) || started || (i == 19u)) {
            lm_fmt_char(f, (char)('0' + d));
            started = 1;
        }
    }
}

void lm_fmt_i64(lm_fmt *f, int64_t v)
{
    if (v < 0) {
        lm_fmt_char(f, '-');
        lm_fmt_u64(f, 0u - (uint64_t)v);
    } else {
        lm_fmt_u64(f, (uint64_t)v);
    }
}

void lm_fmt_hex(lm_fmt *f, uint64_t v, uint32_t digits)
{
    static const char hex[16] = { '0', '1', '2', '3', '4', '5', '6', '7',
                                  '8', '9', 'a', 'b', 'c', 'd', 'e', 'f' };
    uint32_t i;
    if (digits < 1u) {
        digits = 1u;
    }
    if (digits > 16u) {
        digits = 16u;
    }
    lm_fmt_str(f, "0x");
    for (i = digits; i > 0u; --i) {
        lm_fmt_char(f, hex[(v >> (4u * (i - 1u))) & 0xFu]);
    }
}
