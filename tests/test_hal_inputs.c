/*
 * test_hal_inputs.c — what the HAL reads from people and files, at the edges
 * issue 15 found (items 4 and 10): candump timestamps of more than 10 digits
 * of seconds (a 12-digit one made a timed replay wait for millennia), an
 * 8-digit id with bits 30/31 set (its EFF/RTR bits were dropped silently),
 * and DBC numbers read as C's strtod reads them (0xA9, 1e-400, inf).
 */
#include <stdio.h>
#include <string.h>

#include "hal/candump_log.h"
#include "hal/dbc.h"
#include "check.h"

static candump_kind parse(const char *s, candump_entry *e)
{
    return candump_parse_line(s, strlen(s), e);
}

static void test_timestamps(void)
{
    candump_entry e;
    TEST_CASE("candump: 10 digits of seconds at most (to 2286), more is a malformed line naming why");
    CHECK(parse("(9999999999.999999) can0 100#00", &e) == CANDUMP_FRAME && e.frame.t_us == 9999999999999999ll);
    CHECK(parse("(0000000001.000000) can0 100#00", &e) == CANDUMP_FRAME && e.frame.t_us == 1000000);
    CHECK(parse("(170000000000.000000) can0 100#00", &e) == CANDUMP_BAD && e.error != NULL &&
          strstr(e.error, "more than 10 digits") != NULL);
    CHECK(parse("(10000000000.000000) can0 100#00", &e) == CANDUMP_BAD);
}

static void test_ids(void)
{
    candump_entry e;
    TEST_CASE("candump: an 8-digit id with bit 30 or 31 set is refused (not masked into an error frame)");
    CHECK(parse("(1.000000) can0 FFFFFFFF#00", &e) == CANDUMP_BAD && e.error != NULL &&
          strstr(e.error, "bit 30 or 31") != NULL);
    CHECK(parse("(1.000000) can0 9FFFFFFF#00", &e) == CANDUMP_BAD);
    CHECK(parse("(1.000000) can0 40000000#00", &e) == CANDUMP_BAD);
    CHECK(parse("(1.000000) can0 3FFFFFFF#0000000000000000", &e) == CANDUMP_FRAME &&
          (e.frame.flags & HAL_CAN_FLAG_ERR) && e.frame.id == 0x1FFFFFFF);
    CHECK(parse("(1.000000) can0 1FFFFFFF#00", &e) == CANDUMP_FRAME && (e.frame.flags & HAL_CAN_FLAG_EFF) &&
          e.frame.id == 0x1FFFFFFF);
}

static int n_errors;
static int err_line;

static void count(void *ctx, int line, const char *message)
{
    (void)ctx;
    (void)message;
    n_errors++;
    err_line = line;
}

static int dbc_errors(const char *offset, int *line)
{
    static dbc_db db;
    char text[256];
    snprintf(text, sizeof text, "BO_ 256 M: 8 N\n SG_ A : 0|8@1+ (1,%s) [-1000|1000] \"\" X\n", offset);
    n_errors = 0;
    err_line = 0;
    dbc_parse(&db, text, strlen(text), count, NULL);
    *line = err_line;
    return n_errors;
}

static void test_dbc_numbers(void)
{
    static const char *const bad[] = { "0xA9", "1e-400", "1e400", "inf", "nan", "1.5kg", "1e", ".", "+-1", "--1" };
    static const char *const good[] = { "0.5", "-1", "+2", ".25", "1e-3", "1E+2", "10." };
    int line;
    size_t i;
    TEST_CASE("DBC: numbers are decimal as written: 0xA9, 1e-400, 1e400, inf, nan refused at their line");
    for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        int n = dbc_errors(bad[i], &line);
        CHECK_MSG(n == 1 && line == 2, "offset %s: %d errors, line %d", bad[i], n, line);
    }
    TEST_CASE("DBC: ordinary decimal offsets still read");
    for (i = 0; i < sizeof good / sizeof good[0]; ++i) {
        int n = dbc_errors(good[i], &line);
        CHECK_MSG(n == 0, "offset %s: %d errors", good[i], n);
    }
}

int main(void)
{
    (void)check_rand_uniform;
    (void)check_rand64;
    test_timestamps();
    test_ids();
    test_dbc_numbers();
    return test_summary("test_hal_inputs");
}
