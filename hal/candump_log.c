/*
 * candump_log.c — read and write `candump -l` lines. See candump_log.h.
 * Every index is checked against the given length: this parser is fuzzed
 * (tests/fuzz/fuzz_candump.c).
 */
#include "candump_log.h"

#include <errno.h>
#include <string.h>

#define CAN_ERR_FLAG_BIT 0x20000000u /* linux/can.h CAN_ERR_FLAG */

int hal_canfd_valid_len(unsigned len)
{
    return len <= 8u || len == 12u || len == 16u || len == 20u || len == 24u || len == 32u ||
           len == 48u || len == 64u;
}

static int hex_nibble(char c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    return -1;
}

static int is_space(char c)
{
    return c == ' ' || c == '\t';
}

/* The id: 3 hex digits (11-bit) or 8 (29-bit, or an error frame with
 * CAN_ERR_FLAG); *idx past the '#'. can-utils writes an 8-digit id as the
 * 29 id bits, plus bit 29 for an error frame (lib.c snprintf_canframe), so
 * bits 30 and 31 (CAN_RTR_FLAG, CAN_EFF_FLAG of the kernel's can_id) are
 * never part of the text: an id with them is refused, not masked. */
static int parse_id(const char *s, size_t len, hal_can_frame *f, size_t *idx, const char **error)
{
    size_t i;
    size_t id_digits;
    uint32_t id = 0;
    if (len >= 4 && s[3] == '#') {
        id_digits = 3;
    } else if (len >= 6 && s[5] == '#') {
        *error = "CAN XL frame (5-digit priority/VCID) is not supported";
        return 0;
    } else if (len >= 9 && s[8] == '#') {
        id_digits = 8;
    } else {
        *error = "frame is not ID#DATA with a 3- or 8-digit hex id";
        return 0;
    }
    for (i = 0; i < id_digits; ++i) {
        int v = hex_nibble(s[i]);
        if (v < 0) {
            *error = "non-hex digit in the CAN id";
            return 0;
        }
        id = (id << 4) | (uint32_t)v;
    }
    if (id_digits == 8) {
        if (id > (HAL_CAN_EFF_MASK | CAN_ERR_FLAG_BIT)) {
            *error = "29-bit id with bit 30 or 31 set (flag bits are not part of a candump id)";
            return 0;
        }
        if ((id & CAN_ERR_FLAG_BIT) != 0u) {
            f->flags |= HAL_CAN_FLAG_ERR;
            id &= HAL_CAN_EFF_MASK;
        } else {
            f->flags |= HAL_CAN_FLAG_EFF;
        }
    } else if (id > HAL_CAN_SFF_MASK) {
        *error = "11-bit id above 0x7FF";
        return 0;
    }
    f->id = id;
    *idx = id_digits + 1;
    return 1;
}

/* "R" or "R<dlc>" after the '#': the rest of the text */
static int parse_rtr(const char *s, size_t len, size_t idx, hal_can_frame *f, const char **error)
{
    if (f->flags & HAL_CAN_FLAG_ERR) {
        *error = "error frame cannot be a remote request";
        return 0;
    }
    f->flags |= HAL_CAN_FLAG_RTR;
    idx++;
    if (idx < len) {
        int v = hex_nibble(s[idx]);
        if (v < 0 || v > 8) {
            *error = "remote request DLC must be one digit 0..8";
            return 0;
        }
        f->len = (uint8_t)v;
        idx++;
    }
    if (idx != len) {
        *error = "characters after the remote request DLC";
        return 0;
    }
    return 1;
}

/* "#F" after the id's '#': a CAN FD frame's flags nibble */
static int parse_fd_flags(const char *s, size_t len, size_t *idx, hal_can_frame *f, const char **error)
{
    int v;
    if (f->flags & HAL_CAN_FLAG_ERR) {
        *error = "error frame cannot be a CAN FD frame";
        return 0;
    }
    if (*idx + 1 >= len || (v = hex_nibble(s[*idx + 1])) < 0) {
        *error = "CAN FD frame needs one hex flags digit after '##'";
        return 0;
    }
    f->flags |= HAL_CAN_FLAG_FD;
    if (v & 1) {
        f->flags |= HAL_CAN_FLAG_BRS;
    }
    if (v & 2) {
        f->flags |= HAL_CAN_FLAG_ESI;
    }
    *idx += 2;
    return 1;
}

/* the data bytes from idx to the end ('.' separators, a classic frame's '_' raw DLC) */
static int parse_data(const char *s, size_t len, size_t idx, hal_can_frame *f, const char **error)
{
    unsigned max_len = (f->flags & HAL_CAN_FLAG_FD) ? HAL_CANFD_MAX_DLEN : HAL_CAN_MAX_DLEN;
    unsigned n = 0;
    while (idx < len) {
        int hi;
        int lo;
        if (s[idx] == '.') {
            idx++;
            continue;
        }
        if (s[idx] == '_' && !(f->flags & HAL_CAN_FLAG_FD) && n == HAL_CAN_MAX_DLEN) {
            /* optional raw DLC 9..F of a classic 8-byte frame: accepted, not kept */
            if (idx + 2 != len || hex_nibble(s[idx + 1]) < 9) {
                *error = "raw DLC after '_' must be one digit 9..F";
                return 0;
            }
            break;
        }
        if (idx + 1 >= len) {
            *error = "odd number of hex digits in the data";
            return 0;
        }
        hi = hex_nibble(s[idx]);
        lo = hex_nibble(s[idx + 1]);
        if (hi < 0 || lo < 0) {
            *error = "non-hex character in the data";
            return 0;
        }
        if (n >= max_len) {
            *error = (max_len == HAL_CAN_MAX_DLEN) ? "more than 8 data bytes in a classic frame"
                                                   : "more than 64 data bytes in a CAN FD frame";
            return 0;
        }
        f->data[n++] = (uint8_t)(hi << 4 | lo);
        idx += 2;
    }
    if ((f->flags & HAL_CAN_FLAG_FD) && !hal_canfd_valid_len(n)) {
        *error = "CAN FD data length is not one of 0..8,12,16,20,24,32,48,64";
        return 0;
    }
    f->len = (uint8_t)n;
    return 1;
}

int candump_parse_frame(const char *s, size_t len, hal_can_frame *f, const char **error)
{
    size_t idx = 0;
    memset(f->data, 0, sizeof f->data);
    f->flags = 0;
    f->len = 0;
    f->id = 0;
    if (!parse_id(s, len, f, &idx, error)) {
        return 0;
    }
    if (idx < len && (s[idx] == 'R' || s[idx] == 'r')) {
        return parse_rtr(s, len, idx, f, error);
    }
    if (idx < len && s[idx] == '#' && !parse_fd_flags(s, len, &idx, f, error)) {
        return 0;
    }
    return parse_data(s, len, idx, f, error);
}

/* Parse the unsigned decimal at s[*i..len); at most max_digits digits. */
static int parse_u64(const char *s, size_t len, size_t *i, int max_digits, uint64_t *out, int *n_digits)
{
    uint64_t v = 0;
    int n = 0;
    while (*i < len && s[*i] >= '0' && s[*i] <= '9') {
        if (n == max_digits) {
            return 0;
        }
        v = v * 10u + (uint64_t)(s[*i] - '0');
        n++;
        (*i)++;
    }
    *out = v;
    *n_digits = n;
    return n > 0;
}

/* "DROPCOUNT: dropped %u CAN frame%s on '%s' socket (total drops %u)" and
 * "RECORDER-OVERFLOW: lost %u CAN frame%s (total %u)". */
static int match_lit(const char *s, size_t len, size_t *i, const char *lit)
{
    size_t n = strlen(lit);
    if (len - *i < n || memcmp(s + *i, lit, n) != 0) {
        return 0;
    }
    *i += n;
    return 1;
}

static int parse_u32(const char *s, size_t len, size_t *i, uint32_t *out)
{
    uint64_t v;
    int nd;
    if (!parse_u64(s, len, i, 10, &v, &nd) || v > 0xFFFFFFFFu) {
        return 0;
    }
    *out = (uint32_t)v;
    return 1;
}

static candump_kind parse_note(const char *s, size_t len, candump_entry *e)
{
    size_t i = 0;
    e->error = "malformed DROPCOUNT / RECORDER-OVERFLOW line";
    if (match_lit(s, len, &i, "DROPCOUNT: dropped ")) {
        size_t name_start;
        size_t name_len;
        if (!parse_u32(s, len, &i, &e->dropped) || !match_lit(s, len, &i, " CAN frame")) {
            return e->kind = CANDUMP_BAD;
        }
        (void)match_lit(s, len, &i, "s");
        if (!match_lit(s, len, &i, " on '")) {
            return e->kind = CANDUMP_BAD;
        }
        name_start = i;
        while (i < len && s[i] != '\'') {
            i++;
        }
        name_len = i - name_start;
        if (i >= len || name_len == 0 || name_len >= CANDUMP_IFNAME_MAX) {
            return e->kind = CANDUMP_BAD;
        }
        memcpy(e->iface, s + name_start, name_len);
        e->iface[name_len] = '\0';
        if (!match_lit(s, len, &i, "' socket (total drops ") || !parse_u32(s, len, &i, &e->drops_total) ||
            !match_lit(s, len, &i, ")") || i != len) {
            return e->kind = CANDUMP_BAD;
        }
        e->error = NULL;
        return e->kind = CANDUMP_DROPCOUNT;
    }
    if (match_lit(s, len, &i, "RECORDER-OVERFLOW: lost ")) {
        if (!parse_u32(s, len, &i, &e->dropped) || !match_lit(s, len, &i, " CAN frame")) {
            return e->kind = CANDUMP_BAD;
        }
        (void)match_lit(s, len, &i, "s");
        if (!match_lit(s, len, &i, " (total ") || !parse_u32(s, len, &i, &e->drops_total) ||
            !match_lit(s, len, &i, ")") || i != len) {
            return e->kind = CANDUMP_BAD;
        }
        e->error = NULL;
        return e->kind = CANDUMP_OVERFLOW;
    }
    e->error = "line is neither '(time) iface frame' nor a DROPCOUNT note";
    return e->kind = CANDUMP_BAD;
}

/* "(seconds.fraction)" at s[*i]: µs in *t_us. candump -l writes the seconds
 * as %010ld: 10 digits reach the year 2286; more is not a candump time (a
 * 12-digit one would make a timed replay wait for 30 000 years). */
static int parse_timestamp(const char *s, size_t len, size_t *i, int64_t *t_us, const char **error)
{
    uint64_t sec;
    uint64_t frac;
    int n_digits;
    int n_frac;
    (*i)++;
    if (!parse_u64(s, len, i, 10, &sec, &n_digits) || *i >= len || s[*i] != '.') {
        *error = (*i < len && s[*i] >= '0' && s[*i] <= '9') ? "timestamp seconds have more than 10 digits"
                                                            : "timestamp must be (seconds.fraction)";
        return 0;
    }
    (*i)++;
    if (!parse_u64(s, len, i, 9, &frac, &n_frac) || (n_frac != 6 && n_frac != 9)) {
        *error = "timestamp fraction must have 6 or 9 digits";
        return 0;
    }
    if (*i >= len || s[*i] != ')') {
        *error = "timestamp must end with ')'";
        return 0;
    }
    (*i)++;
    if (n_frac == 9) {
        frac /= 1000u;
    }
    *t_us = (int64_t)(sec * 1000000u + frac);
    return 1;
}

/* the next blank-separated word at s[*i] (after blanks): its start and length */
static size_t next_word(const char *s, size_t len, size_t *i, size_t *start)
{
    while (*i < len && is_space(s[*i])) {
        (*i)++;
    }
    *start = *i;
    while (*i < len && !is_space(s[*i])) {
        (*i)++;
    }
    return *i - *start;
}

/* after the frame: nothing, or candump -x's direction marker R / T */
static int parse_direction(const char *s, size_t len, size_t i, hal_can_frame *f, const char **error)
{
    while (i < len && is_space(s[i])) {
        i++;
    }
    if (i == len) {
        return 1;
    }
    if (i + 1 == len && (s[i] == 'T' || s[i] == 'R')) {
        if (s[i] == 'T') {
            f->flags |= HAL_CAN_FLAG_TX;
        }
        return 1;
    }
    *error = "unexpected text after the frame";
    return 0;
}

/* "(time) iface frame [R|T]" from s[i], the '(' */
static candump_kind parse_frame_line(const char *s, size_t len, size_t i, candump_entry *e)
{
    size_t start;
    size_t n;
    int64_t t_us = 0;
    const char *err = NULL;
    if (!parse_timestamp(s, len, &i, &t_us, &e->error)) {
        return e->kind = CANDUMP_BAD;
    }
    if (i >= len || !is_space(s[i])) {
        e->error = "missing space after the timestamp";
        return e->kind = CANDUMP_BAD;
    }
    n = next_word(s, len, &i, &start);
    if (n == 0 || n >= CANDUMP_IFNAME_MAX) {
        e->error = (n == 0) ? "missing interface name" : "interface name longer than 15 characters";
        return e->kind = CANDUMP_BAD;
    }
    memcpy(e->iface, s + start, n);
    e->iface[n] = '\0';
    n = next_word(s, len, &i, &start);
    if (n == 0) {
        e->error = "missing frame after the interface name";
        return e->kind = CANDUMP_BAD;
    }
    if (!candump_parse_frame(s + start, n, &e->frame, &err) || !parse_direction(s, len, i, &e->frame, &err)) {
        e->error = err;
        return e->kind = CANDUMP_BAD;
    }
    e->frame.t_us = t_us;
    return e->kind = CANDUMP_FRAME;
}

candump_kind candump_parse_line(const char *s, size_t len, candump_entry *e)
{
    size_t i = 0;
    memset(e, 0, sizeof *e);
    if (memchr(s, '\0', len) != NULL) {
        e->error = "line contains a NUL byte";
        return e->kind = CANDUMP_BAD;
    }
    while (len > 0 && (s[len - 1] == '\n' || s[len - 1] == '\r' || is_space(s[len - 1]))) {
        len--;
    }
    while (i < len && is_space(s[i])) {
        i++;
    }
    if (i == len) {
        return e->kind = CANDUMP_BLANK;
    }
    if (s[i] != '(') {
        return parse_note(s + i, len - i, e);
    }
    return parse_frame_line(s, len, i, e);
}

static const char hex_upper[] = "0123456789ABCDEF";

int candump_format_frame(char *buf, size_t size, const hal_can_frame *f)
{
    size_t o = 0;
    unsigned i;
    unsigned max_len = (f->flags & HAL_CAN_FLAG_FD) ? HAL_CANFD_MAX_DLEN : HAL_CAN_MAX_DLEN;
    uint32_t id;
    int digits;
    /* worst case: 8 id digits, "##F", 64 bytes, NUL */
    if (size < 8 + 3 + 2u * f->len + 1 || f->len > max_len) {
        return -1;
    }
    if ((f->flags & HAL_CAN_FLAG_FD) && !hal_canfd_valid_len(f->len)) {
        return -1;
    }
    if (f->flags & HAL_CAN_FLAG_ERR) {
        id = (f->id & HAL_CAN_EFF_MASK) | CAN_ERR_FLAG_BIT;
        digits = 8;
    } else if (f->flags & HAL_CAN_FLAG_EFF) {
        if (f->id > HAL_CAN_EFF_MASK) {
            return -1;
        }
        id = f->id;
        digits = 8;
    } else {
        if (f->id > HAL_CAN_SFF_MASK) {
            return -1;
        }
        id = f->id;
        digits = 3;
    }
    for (i = 0; i < (unsigned)digits; ++i) {
        buf[o++] = hex_upper[(id >> (4u * ((unsigned)digits - 1u - i))) & 0xFu];
    }
    buf[o++] = '#';
    if ((f->flags & HAL_CAN_FLAG_RTR) && !(f->flags & HAL_CAN_FLAG_FD)) {
        buf[o++] = 'R';
        if (f->len > 0) {
            buf[o++] = hex_upper[f->len & 0xFu];
        }
        buf[o] = '\0';
        return (int)o;
    }
    if (f->flags & HAL_CAN_FLAG_FD) {
        unsigned fl = ((f->flags & HAL_CAN_FLAG_BRS) ? 1u : 0u) | ((f->flags & HAL_CAN_FLAG_ESI) ? 2u : 0u);
        buf[o++] = '#';
        buf[o++] = hex_upper[fl];
    }
    for (i = 0; i < f->len; ++i) {
        buf[o++] = hex_upper[f->data[i] >> 4];
        buf[o++] = hex_upper[f->data[i] & 0xFu];
    }
    buf[o] = '\0';
    return (int)o;
}

int candump_format_line(char *buf, size_t size, const hal_can_frame *f, const char *iface)
{
    char fr[8 + 3 + 2 * HAL_CANFD_MAX_DLEN + 1];
    int n;
    long long t = f->t_us < 0 ? 0 : (long long)f->t_us;
    if (candump_format_frame(fr, sizeof fr, f) < 0 || iface == NULL || iface[0] == '\0' ||
        strlen(iface) >= CANDUMP_IFNAME_MAX) {
        return -1;
    }
    n = snprintf(buf, size, "(%010lld.%06lld) %s %s%s\n", t / 1000000, t % 1000000, iface, fr,
                 (f->flags & HAL_CAN_FLAG_TX) ? " T" : "");
    return (n < 0 || (size_t)n >= size) ? -1 : n;
}

int candump_format_dropcount(char *buf, size_t size, uint32_t dropped, uint32_t total, const char *iface)
{
    int n = snprintf(buf, size, "DROPCOUNT: dropped %lu CAN frame%s on '%s' socket (total drops %lu)\n",
                     (unsigned long)dropped, dropped > 1u ? "s" : "", iface, (unsigned long)total);
    return (n < 0 || (size_t)n >= size) ? -1 : n;
}

int candump_format_overflow(char *buf, size_t size, uint32_t lost, uint32_t total)
{
    int n = snprintf(buf, size, "RECORDER-OVERFLOW: lost %lu CAN frame%s (total %lu)\n", (unsigned long)lost,
                     lost > 1u ? "s" : "", (unsigned long)total);
    return (n < 0 || (size_t)n >= size) ? -1 : n;
}

void candump_reader_init(candump_reader *r, FILE *fp)
{
    memset(r, 0, sizeof *r);
    r->fp = fp;
}

int candump_reader_next(candump_reader *r, candump_entry *e)
{
    size_t n = 0;
    int c;
    int too_long = 0;
    for (;;) {
        c = getc_unlocked(r->fp);
        if (c == EOF) {
            if (ferror(r->fp)) {
                return -1;
            }
            if (n == 0 && !too_long) {
                return 0;
            }
            break;
        }
        if (c == '\n') {
            break;
        }
        if (n < CANDUMP_LINE_MAX) {
            r->buf[n++] = (char)c;
        } else {
            too_long = 1; /* keep reading to the end of the line */
        }
    }
    r->line_no++;
    if (too_long) {
        memset(e, 0, sizeof *e);
        e->kind = CANDUMP_BAD;
        e->error = "line longer than 256 characters";
        return 1;
    }
    candump_parse_line(r->buf, n, e);
    return 1;
}
