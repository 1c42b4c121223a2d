/*
 * test_hal_candump.c — the candump -l log format: every frame kind round
 * trips, every malformed form is rejected with a reason, can-utils'
 * DROPCOUNT line is understood, and the bounded reader reports long lines
 * and NUL bytes with their line numbers.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/candump_log.h"
#include "check.h"

static candump_kind parse(const char *s, candump_entry *e)
{
    return candump_parse_line(s, strlen(s), e);
}

static int frames_equal(const hal_can_frame *a, const hal_can_frame *b)
{
    return a->id == b->id && a->flags == b->flags && a->len == b->len && memcmp(a->data, b->data, a->len) == 0 &&
           a->t_us == b->t_us;
}

static void test_kinds(void)
{
    candump_entry e;
    TEST_CASE("classic 11-bit frame with timestamp and interface");
    CHECK(parse("(1700000000.000123) can0 100#0A00F4FF64000701\n", &e) == CANDUMP_FRAME);
    CHECK(e.frame.id == 0x100 && e.frame.len == 8 && e.frame.flags == 0);
    CHECK(e.frame.data[0] == 0x0A && e.frame.data[7] == 0x01);
    CHECK(e.frame.t_us == 1700000000000123ll);
    CHECK(strcmp(e.iface, "can0") == 0);

    TEST_CASE("29-bit, RTR, error and CAN FD frames");
    CHECK(parse("(1.000000) vcan0 12345678#DEAD", &e) == CANDUMP_FRAME);
    CHECK(e.frame.id == 0x12345678 && (e.frame.flags & HAL_CAN_FLAG_EFF) && e.frame.len == 2);
    CHECK(parse("(1.000000) vcan0 123#R", &e) == CANDUMP_FRAME);
    CHECK((e.frame.flags & HAL_CAN_FLAG_RTR) && e.frame.len == 0);
    CHECK(parse("(1.000000) vcan0 123#R8", &e) == CANDUMP_FRAME);
    CHECK((e.frame.flags & HAL_CAN_FLAG_RTR) && e.frame.len == 8);
    CHECK(parse("(1.000000) vcan0 20000004#0004000000000000", &e) == CANDUMP_FRAME);
    CHECK((e.frame.flags & HAL_CAN_FLAG_ERR) && e.frame.id == 0x4 && !(e.frame.flags & HAL_CAN_FLAG_EFF));
    CHECK(parse("(1.000000) vcan0 100##1112233445566778899AABBCC", &e) == CANDUMP_FRAME);
    CHECK((e.frame.flags & HAL_CAN_FLAG_FD) && (e.frame.flags & HAL_CAN_FLAG_BRS) && e.frame.len == 12);
    CHECK(parse("(1.000000) vcan0 100#11.22.33", &e) == CANDUMP_FRAME && e.frame.len == 3 && e.frame.data[2] == 0x33);
    CHECK(parse("(1.000000) vcan0 100#", &e) == CANDUMP_FRAME && e.frame.len == 0);

    TEST_CASE("nanosecond timestamps, direction marker, CRLF, blank lines");
    CHECK(parse("(1700000000.123456789) can0 100#00\r\n", &e) == CANDUMP_FRAME && e.frame.t_us == 1700000000123456ll);
    CHECK(parse("(1.000000) can0 100#00 T", &e) == CANDUMP_FRAME && (e.frame.flags & HAL_CAN_FLAG_TX));
    CHECK(parse("(1.000000) can0 100#00 R", &e) == CANDUMP_FRAME && !(e.frame.flags & HAL_CAN_FLAG_TX));
    CHECK(parse("   \r\n", &e) == CANDUMP_BLANK);
    CHECK(parse("", &e) == CANDUMP_BLANK);

    TEST_CASE("can-utils DROPCOUNT line and the recorder's overflow note");
    CHECK(parse("DROPCOUNT: dropped 3 CAN frames on 'vcan0' socket (total drops 7)\n", &e) == CANDUMP_DROPCOUNT);
    CHECK(e.dropped == 3 && e.drops_total == 7 && strcmp(e.iface, "vcan0") == 0);
    CHECK(parse("DROPCOUNT: dropped 1 CAN frame on 'can0' socket (total drops 1)", &e) == CANDUMP_DROPCOUNT);
    CHECK(e.dropped == 1);
    CHECK(parse("RECORDER-OVERFLOW: lost 5 CAN frames (total 9)", &e) == CANDUMP_OVERFLOW);
    CHECK(e.dropped == 5 && e.drops_total == 9);
}

static void test_malformed(void)
{
    static const char *const bad[] = {
        "(1700000000.000000 can0 100#00",        /* no ')' */
        "(1700000000.0000) can0 100#00",         /* 4 fraction digits */
        "(1700000000.000000)can0 100#00",        /* no space */
        "(1700000000.000000) can0",              /* no frame */
        "(1700000000.000000) can0 800#00",       /* id > 0x7FF */
        "(1700000000.000000) can0 10#00",        /* 2-digit id */
        "(1700000000.000000) can0 1G0#00",       /* non-hex id */
        "(1700000000.000000) can0 100#0",        /* odd digits */
        "(1700000000.000000) can0 100#0011223344556677889",
        "(1700000000.000000) can0 100#001122334455667788", /* 9 bytes */
        "(1700000000.000000) can0 100#R9",       /* RTR DLC > 8 */
        "(1700000000.000000) can0 100##1001122334455667788", /* FD len 9 */
        "(1700000000.000000) can0 100#zz",
        "(1700000000.000000) can0 100#00 X",     /* junk after frame */
        "(1700000000.000000) can0 C0000000#00",  /* flag bits in id */
        "(1700000000.000000) can0 00123#11:22:12345678#00", /* CAN XL */
        "(1700000000.000000) averyveryverylongifname 100#00",
        "hello world",
        "DROPCOUNT: dropped x CAN frames on 'can0' socket (total drops 1)",
        "(99999999999999999999.000000) can0 100#00", /* seconds overflow */
    };
    candump_entry e;
    size_t i;
    TEST_CASE("malformed lines are rejected, each with a reason");
    for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        candump_kind k = parse(bad[i], &e);
        CHECK_MSG(k == CANDUMP_BAD && e.error != NULL, "accepted: %s", bad[i]);
    }
    TEST_CASE("a NUL byte inside a line is malformed");
    {
        const char s[] = "(1.000000) can0 100#00\0 11";
        CHECK(candump_parse_line(s, sizeof s - 1, &e) == CANDUMP_BAD);
    }
}

static void random_frame(hal_can_frame *f)
{
    static const unsigned fd_lens[] = { 0, 1, 5, 8, 12, 16, 20, 24, 32, 48, 64 };
    unsigned kind = (unsigned)(check_rand64() % 5);
    unsigned i;
    memset(f, 0, sizeof *f);
    f->t_us = (int64_t)(check_rand64() % 4000000000000000ull);
    switch (kind) {
    case 0: f->id = (uint32_t)(check_rand64() & 0x7FF); f->len = (uint8_t)(check_rand64() % 9); break;
    case 1: f->id = (uint32_t)(check_rand64() & 0x1FFFFFFF); f->flags = HAL_CAN_FLAG_EFF; f->len = (uint8_t)(check_rand64() % 9); break;
    case 2: f->id = (uint32_t)(check_rand64() & 0x7FF); f->flags = HAL_CAN_FLAG_RTR; f->len = (uint8_t)(check_rand64() % 9); break;
    case 3: f->id = (uint32_t)(check_rand64() & 0x1FFFFFFF); f->flags = HAL_CAN_FLAG_ERR; f->len = 8; break;
    default:
        f->id = (uint32_t)(check_rand64() & 0x7FF);
        f->flags = (uint8_t)(HAL_CAN_FLAG_FD | ((check_rand64() & 1) ? HAL_CAN_FLAG_BRS : 0));
        f->len = (uint8_t)fd_lens[check_rand64() % (sizeof fd_lens / sizeof fd_lens[0])];
        break;
    }
    if (!(f->flags & HAL_CAN_FLAG_RTR)) {
        for (i = 0; i < f->len; ++i) {
            f->data[i] = (uint8_t)check_rand64();
        }
    }
    if (check_rand64() & 1) {
        f->flags |= HAL_CAN_FLAG_TX;
    }
}

static void test_round_trip(void)
{
    int i;
    int bad = 0;
    TEST_CASE("format then parse gives the same frame (20000 random frames of every kind)");
    for (i = 0; i < 20000; ++i) {
        hal_can_frame f;
        candump_entry e;
        char line[CANDUMP_LINE_MAX];
        int n;
        random_frame(&f);
        n = candump_format_line(line, sizeof line, &f, "can0");
        if (n < 0 || candump_parse_line(line, (size_t)n, &e) != CANDUMP_FRAME || !frames_equal(&f, &e.frame)) {
            if (bad++ < 3) {
                CHECK_MSG(0, "round trip failed: %s", n < 0 ? "(format failed)" : line);
            }
        }
    }
    CHECK(bad == 0);
    TEST_CASE("format matches can-utils' text exactly");
    {
        hal_can_frame f;
        char line[CANDUMP_LINE_MAX];
        memset(&f, 0, sizeof f);
        f.id = 0x100;
        f.len = 2;
        f.data[0] = 0xAB;
        f.data[1] = 0x01;
        f.t_us = 1700000000000001ll;
        CHECK(candump_format_line(line, sizeof line, &f, "vcan0") > 0);
        CHECK(strcmp(line, "(1700000000.000001) vcan0 100#AB01\n") == 0);
        CHECK(candump_format_dropcount(line, sizeof line, 3, 7, "vcan0") > 0);
        CHECK(strcmp(line, "DROPCOUNT: dropped 3 CAN frames on 'vcan0' socket (total drops 7)\n") == 0);
        f.flags = HAL_CAN_FLAG_RTR;
        f.len = 0;
        CHECK(candump_format_frame(line, sizeof line, &f) == 5 && strcmp(line, "100#R") == 0);
        f.flags = 0;
        f.len = 9; /* invalid for classic */
        CHECK(candump_format_frame(line, sizeof line, &f) < 0);
        f.len = 2;
        CHECK(candump_format_frame(line, 4, &f) < 0); /* buffer too small: refused, not overrun */
    }
}

static void test_reader(void)
{
    FILE *fp = tmpfile();
    candump_reader rd;
    candump_entry e;
    int i;
    TEST_CASE("reader: line numbers, over-long lines, NUL bytes, last line without newline");
    CHECK(fp != NULL);
    if (fp == NULL) {
        return;
    }
    fputs("(1.000000) can0 100#00\n", fp);
    for (i = 0; i < 600; ++i) {
        fputc('A', fp);
    }
    fputc('\n', fp);
    fputs("(1.000000) can0 1", fp);
    fputc('\0', fp);
    fputs("0#00\n", fp);
    fputs("\n", fp);
    fputs("(2.000000) can0 101#01", fp);
    rewind(fp);
    candump_reader_init(&rd, fp);
    CHECK(candump_reader_next(&rd, &e) == 1 && e.kind == CANDUMP_FRAME && rd.line_no == 1);
    CHECK(candump_reader_next(&rd, &e) == 1 && e.kind == CANDUMP_BAD && rd.line_no == 2);
    CHECK(candump_reader_next(&rd, &e) == 1 && e.kind == CANDUMP_BAD && rd.line_no == 3);
    CHECK(candump_reader_next(&rd, &e) == 1 && e.kind == CANDUMP_BLANK && rd.line_no == 4);
    CHECK(candump_reader_next(&rd, &e) == 1 && e.kind == CANDUMP_FRAME && rd.line_no == 5 && e.frame.id == 0x101);
    CHECK(candump_reader_next(&rd, &e) == 0);
    fclose(fp);
}

int main(void)
{
    (void)check_rand_uniform; /* check.h helper this test does not need */
    test_kinds();
    test_malformed();
    test_round_trip();
    test_reader();
    return test_summary("test_hal_candump");
}
