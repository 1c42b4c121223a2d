/*
 * test_hal_dbc.c — data/can/landing-rig.dbc and the code agree bit for bit:
 * every message (id, DLC, sender) and every signal (start bit, length,
 * byte order, sign, scale, offset, unit) of the DBC is in hal/rig_bus.c and
 * vice versa, and random payloads decode to the same values through the
 * DBC (generic extraction in hal/dbc.c) and through the codec. Also: the
 * DBC parser reports malformed statements with their line numbers.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hal/dbc.h"
#include "hal/rig_bus.h"
#include "check.h"

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    if (f == NULL) {
        return NULL;
    }
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    rewind(f);
    buf = malloc((size_t)n + 1);
    if (buf == NULL || fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        fclose(f);
        return NULL;
    }
    fclose(f);
    buf[n] = '\0';
    *len = (size_t)n;
    return buf;
}

static void print_error(void *ctx, int line, const char *msg)
{
    printf("  %s:%d: %s\n", (const char *)ctx, line, msg);
}

static int count_line;
static void count_error(void *ctx, int line, const char *msg)
{
    (void)ctx;
    (void)msg;
    count_line = line;
}

static void test_tables(const dbc_db *db)
{
    int i;
    int j;
    int total_signals = 0;
    TEST_CASE("every DBC message is in the code with the same name, DLC and sender");
    CHECK(db->n_messages == rig_n_messages);
    for (i = 0; i < db->n_messages; ++i) {
        const dbc_message *dm = &db->messages[i];
        const rig_message *cm = rig_message_by_id(dm->id);
        CHECK_MSG(cm != NULL, "DBC message 0x%X %s not in the code", (unsigned)dm->id, dm->name);
        if (cm == NULL) {
            continue;
        }
        CHECK_MSG(!dm->extended, "%s: extended id", dm->name);
        CHECK_MSG(strcmp(cm->name, dm->name) == 0, "0x%X: name %s vs %s", (unsigned)dm->id, cm->name, dm->name);
        CHECK_MSG(cm->dlc == dm->dlc, "%s: DLC %u vs %u", dm->name, cm->dlc, dm->dlc);
        CHECK_MSG(strcmp(cm->sender, dm->sender) == 0, "%s: sender %s vs %s", dm->name, cm->sender, dm->sender);
        CHECK_MSG(cm->n_signals == dm->n_signals, "%s: %d signals in code, %d in DBC", dm->name, cm->n_signals,
                  dm->n_signals);
    }
    TEST_CASE("every signal agrees: start bit, length, byte order, sign, scale, offset, unit");
    for (i = 0; i < rig_n_messages; ++i) {
        const rig_message *cm = &rig_messages[i];
        const dbc_message *dm = dbc_find_message(db, cm->id);
        CHECK_MSG(dm != NULL, "code message %s not in the DBC", cm->name);
        if (dm == NULL) {
            continue;
        }
        for (j = 0; j < cm->n_signals; ++j) {
            const rig_signal *cs = &cm->signals[j];
            const dbc_signal *ds = dbc_find_signal(db, dm, cs->name);
            total_signals++;
            CHECK_MSG(ds != NULL, "%s.%s not in the DBC", cm->name, cs->name);
            if (ds == NULL) {
                continue;
            }
            CHECK_MSG(ds->start_bit == cs->start_bit, "%s.%s start %u vs %u", cm->name, cs->name, ds->start_bit, cs->start_bit);
            CHECK_MSG(ds->length == cs->length, "%s.%s length %u vs %u", cm->name, cs->name, ds->length, cs->length);
            CHECK_MSG(ds->little_endian == cs->little_endian, "%s.%s byte order", cm->name, cs->name);
            CHECK_MSG(ds->is_signed == cs->is_signed, "%s.%s sign", cm->name, cs->name);
            CHECK_MSG(ds->scale == cs->scale, "%s.%s scale %g vs %g", cm->name, cs->name, ds->scale, cs->scale);
            CHECK_MSG(ds->offset == cs->offset, "%s.%s offset %g vs %g", cm->name, cs->name, ds->offset, cs->offset);
            CHECK_MSG(strcmp(ds->unit, cs->unit) == 0, "%s.%s unit '%s' vs '%s'", cm->name, cs->name, ds->unit, cs->unit);
            /* the DBC range is the raw range times the scale */
            {
                double lo = cs->is_signed ? -ldexp(1.0, cs->length - 1) : 0.0;
                double hi = cs->is_signed ? ldexp(1.0, cs->length - 1) - 1.0 : ldexp(1.0, cs->length) - 1.0;
                CHECK_MSG(ds->min >= lo * cs->scale - 1e-9 && ds->max <= hi * cs->scale + 1e-9,
                          "%s.%s range [%g|%g] outside the raw range", cm->name, cs->name, ds->min, ds->max);
            }
        }
    }
    CHECK(total_signals == db->n_signals);
}

static void test_random_payloads(const dbc_db *db)
{
    int i;
    int k;
    int bad = 0;
    TEST_CASE("random payloads: DBC generic decode == codec decode, and encode(decode(x)) == x");
    for (i = 0; i < rig_n_messages; ++i) {
        const rig_message *cm = &rig_messages[i];
        const dbc_message *dm = dbc_find_message(db, cm->id);
        if (dm == NULL) {
            continue;
        }
        for (k = 0; k < 2000; ++k) {
            hal_can_frame f;
            hal_can_frame g;
            rig_msg m;
            double phys[RIG_MAX_SIGNALS];
            int j;
            unsigned b;
            memset(&f, 0, sizeof f);
            f.id = cm->id;
            f.len = cm->dlc;
            for (b = 0; b < f.len; ++b) {
                f.data[b] = (uint8_t)check_rand64();
            }
            if (rig_decode(&f, &m) != RIG_OK) {
                bad++;
                continue;
            }
            for (j = 0; j < cm->n_signals; ++j) {
                const dbc_signal *ds = dbc_find_signal(db, dm, cm->signals[j].name);
                int64_t raw = 0;
                if (ds == NULL || !dbc_signal_raw(ds, f.data, f.len, &raw) || raw != m.raw[j] ||
                    fabs((double)raw * ds->scale + ds->offset - rig_phys(&m, j)) > 1e-9) {
                    if (bad++ < 3) {
                        CHECK_MSG(0, "%s.%s: DBC raw %lld, codec %lld", cm->name, cm->signals[j].name, (long long)raw,
                                  (long long)m.raw[j]);
                    }
                }
                phys[j] = rig_phys(&m, j);
            }
            /* re-encode: the signals' bits come back; undefined bits are zero */
            if (rig_encode(cm, phys, &g) != 0) {
                bad++;
            }
            for (j = 0; j < cm->n_signals; ++j) {
                const rig_signal *s = &cm->signals[j];
                if (rig_bits_get(g.data, s->start_bit, s->length) != rig_bits_get(f.data, s->start_bit, s->length)) {
                    bad++;
                }
            }
        }
    }
    CHECK(bad == 0);
}

static void test_codec_edges(void)
{
    hal_can_frame f;
    rig_msg m;
    double phys[RIG_MAX_SIGNALS] = { 20000.0, -20000.0, 0.26, 300, 1, 0, 0, 0, 0 };
    TEST_CASE("codec: clamping is counted; each non-decodable frame kind has its own result");
    CHECK(rig_encode(rig_message_by_id(RIG_ID_PRED_GRF), phys, &f) == 3); /* +-20000 N beyond +-16384 N, seq 300 > 255 */
    CHECK(rig_decode(&f, &m) == RIG_OK);
    CHECK_NEAR(rig_phys(&m, 0), 16383.5, 1e-9);
    CHECK_NEAR(rig_phys(&m, 1), -16384.0, 1e-9);
    CHECK_NEAR(rig_phys(&m, 2), 0.5, 1e-9); /* 0.26 N rounds to one 0.5 N step */
    f.len = 7;
    CHECK(rig_decode(&f, &m) == RIG_WRONG_DLC && m.msg != NULL);
    f.len = 8;
    f.id = 0x555;
    CHECK(rig_decode(&f, &m) == RIG_UNKNOWN_ID && m.msg == NULL);
    f.id = RIG_ID_FP_FORCE;
    f.flags = HAL_CAN_FLAG_RTR;
    CHECK(rig_decode(&f, &m) == RIG_RTR);
    f.flags = HAL_CAN_FLAG_ERR;
    CHECK(rig_decode(&f, &m) == RIG_ERROR_FRAME);
    f.flags = HAL_CAN_FLAG_FD;
    CHECK(rig_decode(&f, &m) == RIG_FD_FRAME);
    f.flags = HAL_CAN_FLAG_EFF;
    CHECK(rig_decode(&f, &m) == RIG_EXTENDED_ID);
}

static void test_parser_errors(void)
{
    static const struct {
        const char *text;
        int line;
    } cases[] = {
        { "VERSION \"\"\n SG_ A : 0|8@1+ (1,0) [0|1] \"\" X\n", 2 },             /* SG_ before BO_ */
        { "BO_ 256 M: 8 N\n SG_ A : 60|8@1+ (1,0) [0|1] \"\" X\n", 2 },           /* past the DLC */
        { "BO_ 256 M: 8 N\n SG_ A : 0|8@2+ (1,0) [0|1] \"\" X\n", 2 },            /* byte order */
        { "BO_ 256 M: 8 N\n SG_ A : 0|8@1+ (0,0) [0|1] \"\" X\n", 2 },            /* zero scale */
        { "BO_ 256 M: 8 N\n\nBO_ 256 M2: 8 N\n", 3 },                            /* duplicate id */
        { "BO_ 4096 M: 8 N\n", 1 },                                              /* 11-bit id too big */
        { "BO_ 256 M: 8 N\n SG_ A : 0|8@1+ (1,0) [0|1] \"\" X\n SG_ A : 8|8@1+ (1,0) [0|1] \"\" X\n", 3 },
        { "BO_ 256 M: 8 N\n SG_ A : 0|8@1+ (1,0) [0|1] \"unterminated\n", 2 },
        { "BO_ 256 M 8 N\n", 1 },                                                /* no colon */
    };
    size_t i;
    TEST_CASE("DBC parser: each malformed statement is an error at its line");
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        static dbc_db db;
        count_line = 0;
        CHECK_MSG(dbc_parse(&db, cases[i].text, strlen(cases[i].text), count_error, NULL) == 1 &&
                      count_line == cases[i].line,
                  "case %d: errors %d at line %d", (int)i, db.errors, count_line);
    }
    TEST_CASE("DBC parser: Motorola signals decode MSB first");
    {
        static dbc_db db;
        const char *t = "BO_ 256 M: 8 N\n SG_ B : 7|16@0+ (1,0) [0|65535] \"\" X\n";
        uint8_t d[8] = { 0x12, 0x34, 0, 0, 0, 0, 0, 0 };
        int64_t raw = 0;
        CHECK(dbc_parse(&db, t, strlen(t), NULL, NULL) == 0);
        CHECK(db.n_signals == 1 && dbc_signal_raw(&db.signals[0], d, 8, &raw) && raw == 0x1234);
    }
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "data/can/landing-rig.dbc";
    static dbc_db db;
    size_t len = 0;
    char *text = slurp(path, &len);
    (void)check_rand_uniform; /* check.h helper this test does not need */
    TEST_CASE("the project's DBC parses without errors");
    CHECK_MSG(text != NULL, "cannot read %s (run from the repository root)", path);
    if (text != NULL) {
        CHECK(dbc_parse(&db, text, len, print_error, (void *)path) == 0);
        CHECK(db.n_messages == 12);
        test_tables(&db);
        test_random_payloads(&db);
    }
    test_codec_edges();
    test_parser_errors();
    free(text);
    return test_summary("test_hal_dbc");
}
