/*
 * dbc.c — see dbc.h. Fuzzed by tests/fuzz/fuzz_dbc.c: every read is bounded by
 * the given length and every stored string by its array.
 */
#include "dbc.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LINE_MAX_CHARS 1024

typedef struct cursor {
    const char *s;
    size_t n;
    size_t i;
} cursor;

static void err(dbc_db *db, dbc_report_fn report, void *ctx, int line, const char *msg)
{
    db->errors++;
    if (report != NULL) {
        report(ctx, line, msg);
    }
}

static void skip_ws(cursor *c)
{
    while (c->i < c->n && (c->s[c->i] == ' ' || c->s[c->i] == '\t')) {
        c->i++;
    }
}

static int expect(cursor *c, char ch)
{
    skip_ws(c);
    if (c->i < c->n && c->s[c->i] == ch) {
        c->i++;
        return 1;
    }
    return 0;
}

/* a C identifier into out (size DBC_NAME_MAX) */
static int ident(cursor *c, char *out)
{
    size_t k = 0;
    skip_ws(c);
    if (c->i >= c->n || !(isalpha((unsigned char)c->s[c->i]) || c->s[c->i] == '_')) {
        return 0;
    }
    while (c->i < c->n && (isalnum((unsigned char)c->s[c->i]) || c->s[c->i] == '_')) {
        if (k + 1 >= DBC_NAME_MAX) {
            return 0;
        }
        out[k++] = c->s[c->i++];
    }
    out[k] = '\0';
    return 1;
}

/* A DBC number: [+|-] digits [. digits] [(e|E) [+|-] digits], nothing
 * else ("0xA9" is not 169, nor 0 followed by junk), and one a double holds
 * as written: no overflow to inf, no non-zero value that underflows (1e-400). */
static int number(cursor *c, double *out)
{
    char buf[64];
    size_t k = 0;
    size_t j = 0;
    int digits = 0;
    char *end;
    skip_ws(c);
    while (c->i < c->n && k + 1 < sizeof buf &&
           (isdigit((unsigned char)c->s[c->i]) || c->s[c->i] == '-' || c->s[c->i] == '+' || c->s[c->i] == '.' ||
            c->s[c->i] == 'e' || c->s[c->i] == 'E')) {
        buf[k++] = c->s[c->i++];
    }
    buf[k] = '\0';
    if (c->i < c->n && isalnum((unsigned char)c->s[c->i])) {
        return 0; /* "0xA9", "1.5kg": a number runs into letters */
    }
    /* the form, checked before strtod (which would take hex, inf and nan) */
    j += (buf[j] == '+' || buf[j] == '-');
    for (; isdigit((unsigned char)buf[j]); ++j) {
        digits++;
    }
    if (buf[j] == '.') {
        for (++j; isdigit((unsigned char)buf[j]); ++j) {
            digits++;
        }
    }
    if (digits == 0) {
        return 0;
    }
    if (buf[j] == 'e' || buf[j] == 'E') {
        int exp_digits = 0;
        ++j;
        j += (buf[j] == '+' || buf[j] == '-');
        for (; isdigit((unsigned char)buf[j]); ++j) {
            exp_digits++;
        }
        if (exp_digits == 0) {
            return 0;
        }
    }
    if (buf[j] != '\0') {
        return 0;
    }
    errno = 0;
    *out = strtod(buf, &end);
    return *end == '\0' && isfinite(*out) && errno != ERANGE;
}

static int uinteger(cursor *c, unsigned long long max, unsigned long long *out)
{
    unsigned long long v = 0;
    int nd = 0;
    skip_ws(c);
    while (c->i < c->n && isdigit((unsigned char)c->s[c->i])) {
        v = v * 10u + (unsigned)(c->s[c->i++] - '0');
        if (v > max || ++nd > 20) {
            return 0;
        }
    }
    *out = v;
    return nd > 0;
}

/* Motorola (big-endian) sawtooth numbering: the next less significant bit */
static unsigned motorola_next(unsigned pos)
{
    return (pos % 8u == 0u) ? pos + 15u : pos - 1u;
}

/* 1 if the signal's bits all lie within dlc bytes */
static int signal_fits(const dbc_signal *s, unsigned dlc)
{
    unsigned bits = dlc * 8u;
    unsigned pos = s->start_bit;
    unsigned k;
    if (s->length == 0 || s->length > 64u) {
        return 0;
    }
    if (s->little_endian) {
        return s->start_bit + s->length <= bits;
    }
    for (k = 0; k < s->length; ++k) {
        if (pos >= bits) {
            return 0;
        }
        if (k + 1 < s->length) {
            pos = motorola_next(pos);
        }
    }
    return 1;
}

static void parse_bo(dbc_db *db, cursor *c, int line, dbc_report_fn report, void *ctx)
{
    dbc_message *m;
    unsigned long long id;
    unsigned long long dlc;
    int i;
    if (db->n_messages >= DBC_MAX_MESSAGES) {
        err(db, report, ctx, line, "too many messages (limit 64)");
        return;
    }
    m = &db->messages[db->n_messages];
    memset(m, 0, sizeof *m);
    if (!uinteger(c, 0xFFFFFFFFull, &id) || !ident(c, m->name) || !expect(c, ':') || !uinteger(c, 64, &dlc) ||
        !ident(c, m->sender)) {
        err(db, report, ctx, line, "BO_ must be: BO_ <id> <name>: <dlc> <sender>");
        return;
    }
    m->extended = (id & 0x80000000ull) != 0;
    m->id = (uint32_t)(id & 0x7FFFFFFFull);
    if ((!m->extended && m->id > 0x7FFu) || (m->extended && m->id > 0x1FFFFFFFu)) {
        err(db, report, ctx, line, "BO_ id out of range");
        return;
    }
    m->dlc = (unsigned)dlc;
    m->line = line;
    m->first_signal = db->n_signals;
    for (i = 0; i < db->n_messages; ++i) {
        if (db->messages[i].id == m->id && db->messages[i].extended == m->extended) {
            err(db, report, ctx, line, "duplicate message id");
            return;
        }
    }
    db->n_messages++;
}

/* "<name> [M|m<n>] : <start>|<length>@<order><sign>" into s; NULL, or what is wrong */
static const char *sg_layout(cursor *c, dbc_signal *s)
{
    unsigned long long start;
    unsigned long long length;
    char mux[DBC_NAME_MAX];
    if (!ident(c, s->name)) {
        return "SG_ needs a signal name";
    }
    skip_ws(c);
    if (c->i < c->n && c->s[c->i] != ':') {
        if (!ident(c, mux) || !(strcmp(mux, "M") == 0 || (mux[0] == 'm' && isdigit((unsigned char)mux[1])))) {
            return "SG_ multiplexer indicator must be M or m<n>";
        }
        s->multiplex = (mux[0] == 'M') ? 1 : 2;
    }
    if (!expect(c, ':') || !uinteger(c, 511, &start) || !expect(c, '|') || !uinteger(c, 64, &length) ||
        !expect(c, '@')) {
        return "SG_ must be: SG_ <name> : <start>|<length>@<order><sign> ...";
    }
    if (c->i + 1 >= c->n || (c->s[c->i] != '0' && c->s[c->i] != '1') ||
        (c->s[c->i + 1] != '+' && c->s[c->i + 1] != '-')) {
        return "SG_ byte order must be @0 or @1 followed by + or -";
    }
    s->little_endian = c->s[c->i] == '1';
    s->is_signed = c->s[c->i + 1] == '-';
    c->i += 2;
    s->start_bit = (unsigned)start;
    s->length = (unsigned)length;
    return NULL;
}

/* "(<scale>,<offset>) [<min>|<max>] "<unit>"" into s; NULL, or what is wrong */
static const char *sg_scaling(cursor *c, dbc_signal *s)
{
    size_t k = 0;
    if (!expect(c, '(') || !number(c, &s->scale) || !expect(c, ',') || !number(c, &s->offset) || !expect(c, ')') ||
        !expect(c, '[') || !number(c, &s->min) || !expect(c, '|') || !number(c, &s->max) || !expect(c, ']') ||
        !expect(c, '"')) {
        return "SG_ scale/offset/range must be (<scale>,<offset>) [<min>|<max>] \"<unit>\"";
    }
    while (c->i < c->n && c->s[c->i] != '"') {
        if (k + 1 >= DBC_UNIT_MAX) {
            return "SG_ unit longer than 31 characters";
        }
        s->unit[k++] = c->s[c->i++];
    }
    if (!expect(c, '"')) {
        return "SG_ unit string not closed";
    }
    return NULL;
}

/* the signal against its message: scale, bits, name; NULL, or what is wrong */
static const char *sg_check(const dbc_db *db, const dbc_message *m, const dbc_signal *s)
{
    int i;
    if (s->scale == 0.0) {
        return "SG_ scale is zero";
    }
    if (!signal_fits(s, m->dlc)) {
        return "SG_ bits do not fit in the message's DLC";
    }
    for (i = m->first_signal; i < db->n_signals; ++i) {
        if (strcmp(db->signals[i].name, s->name) == 0) {
            return "duplicate signal name in message";
        }
    }
    return NULL;
}

static void parse_sg(dbc_db *db, cursor *c, int line, dbc_report_fn report, void *ctx)
{
    dbc_signal *s;
    dbc_message *m;
    const char *why;
    if (db->n_messages == 0) {
        err(db, report, ctx, line, "SG_ before any BO_");
        return;
    }
    if (db->n_signals >= DBC_MAX_SIGNALS) {
        err(db, report, ctx, line, "too many signals (limit 512)");
        return;
    }
    m = &db->messages[db->n_messages - 1];
    s = &db->signals[db->n_signals];
    memset(s, 0, sizeof *s);
    s->message = db->n_messages - 1;
    s->line = line;
    why = sg_layout(c, s);
    if (why == NULL) {
        why = sg_scaling(c, s);
    }
    if (why == NULL) {
        why = sg_check(db, m, s);
    }
    if (why != NULL) {
        err(db, report, ctx, line, why);
        return;
    }
    db->n_signals++;
    m->n_signals++;
}

int dbc_parse(dbc_db *db, const char *text, size_t len, dbc_report_fn report, void *ctx)
{
    size_t pos = 0;
    int line = 0;
    memset(db, 0, sizeof *db);
    while (pos < len) {
        size_t end = pos;
        cursor c;
        line++;
        while (end < len && text[end] != '\n') {
            end++;
        }
        c.s = text + pos;
        c.n = end - pos;
        c.i = 0;
        pos = (end < len) ? end + 1 : end;
        if (c.n > 0 && c.s[c.n - 1] == '\r') {
            c.n--;
        }
        skip_ws(&c);
        if (c.n - c.i >= 4 && memcmp(c.s + c.i, "BO_ ", 4) == 0) {
            if (c.n > LINE_MAX_CHARS) {
                err(db, report, ctx, line, "BO_ line longer than 1024 characters");
                continue;
            }
            c.i += 4;
            parse_bo(db, &c, line, report, ctx);
        } else if (c.n - c.i >= 4 && memcmp(c.s + c.i, "SG_ ", 4) == 0) {
            if (c.n > LINE_MAX_CHARS) {
                err(db, report, ctx, line, "SG_ line longer than 1024 characters");
                continue;
            }
            c.i += 4;
            parse_sg(db, &c, line, report, ctx);
        }
    }
    return db->errors;
}

const dbc_message *dbc_find_message(const dbc_db *db, uint32_t id)
{
    int i;
    for (i = 0; i < db->n_messages; ++i) {
        if (db->messages[i].id == id && !db->messages[i].extended) {
            return &db->messages[i];
        }
    }
    return NULL;
}

const dbc_signal *dbc_find_signal(const dbc_db *db, const dbc_message *m, const char *name)
{
    int i;
    for (i = m->first_signal; i < m->first_signal + m->n_signals; ++i) {
        if (strcmp(db->signals[i].name, name) == 0) {
            return &db->signals[i];
        }
    }
    return NULL;
}

int dbc_signal_raw(const dbc_signal *s, const uint8_t *data, size_t data_len, int64_t *raw)
{
    uint64_t v = 0;
    unsigned k;
    unsigned pos = s->start_bit;
    if (data_len > 64 || !signal_fits(s, (unsigned)data_len)) {
        return 0;
    }
    for (k = 0; k < s->length; ++k) {
        if (s->little_endian) {
            unsigned b = s->start_bit + k;
            v |= (uint64_t)((data[b / 8u] >> (b % 8u)) & 1u) << k;
        } else {
            /* Motorola: start bit is the MSB; walk towards the LSB */
            v |= (uint64_t)((data[pos / 8u] >> (pos % 8u)) & 1u) << (s->length - 1u - k);
            if (k + 1 < s->length) {
                pos = motorola_next(pos);
            }
        }
    }
    if (s->is_signed && s->length < 64u && ((v >> (s->length - 1u)) & 1u)) {
        *raw = -(int64_t)((~v & ((1ull << s->length) - 1u)) + 1u);
    } else {
        *raw = (int64_t)v;
    }
    return 1;
}
