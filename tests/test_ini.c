/*
 * test_ini.c — the data-file reader (host/model/ini.c) at scale and at its
 * edges: loading and looking up n keys costs O(n) (issue 15 item 7: 80 000
 * lines took 84 s with the old duplicate scan), duplicates are still found
 * with the first line, a directory or a device is named as such (item 10:
 * `--profile /tmp` said "out of memory"), and the numbers people write wrong
 * are reported for what they are ("1e-400" too small, "0xA9" not a number).
 */
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hal/clock.h"
#include "host/model/ini.h"
#include "check.h"

/* ---- stderr captured, so the messages can be checked ------------------------------ */

static FILE *cap;
static int saved_fd = -1;

static void capture_begin(void)
{
    fflush(stderr);
    cap = tmpfile();
    saved_fd = dup(fileno(stderr));
    dup2(fileno(cap), fileno(stderr));
}

static void capture_end(char *buf, size_t size)
{
    size_t n;
    fflush(stderr);
    dup2(saved_fd, fileno(stderr));
    close(saved_fd);
    rewind(cap);
    n = fread(buf, 1, size - 1, cap);
    buf[n] = '\0';
    fclose(cap);
}

/* ---- scale -------------------------------------------------------------------------- */

/* n keys in n/50 sections */
static char *big_text(int n)
{
    size_t size = (size_t)n * 64 + 64;
    char *t = malloc(size);
    size_t o = 0;
    int i;
    for (i = 0; i < n; ++i) {
        if (i % 50 == 0) {
            o += (size_t)snprintf(t + o, size - o, "[section.%d]\n", i / 50);
        }
        o += (size_t)snprintf(t + o, size - o, "key_%d_m = %d.5 ; estimate: test\n", i, i);
    }
    return t;
}

/* CPU seconds to parse the text and look every key up once (best of reps) */
static double parse_and_find_s(const char *text, int n, int reps, int *errors, int *found)
{
    double best = 1e30;
    int r;
    for (r = 0; r < reps; ++r) {
        ini_doc d;
        int i;
        int64_t t0 = clock_thread_cpu_ns();
        *errors = ini_parse(&d, "big.ini", text);
        *found = 0;
        for (i = 0; i < n; ++i) {
            char sec[32];
            char key[32];
            snprintf(sec, sizeof sec, "section.%d", i / 50);
            snprintf(key, sizeof key, "key_%d_m", i);
            *found += ini_find(&d, sec, key) != NULL;
        }
        if ((double)(clock_thread_cpu_ns() - t0) * 1e-9 < best) {
            best = (double)(clock_thread_cpu_ns() - t0) * 1e-9;
        }
        ini_free(&d);
        if (best > 1.0) {
            break; /* clearly too slow: no need to repeat it */
        }
    }
    return best;
}

static void test_scale(void)
{
    const int n_small = 2500;
    const int n_big = 40000;
    char *small = big_text(n_small);
    char *big = big_text(n_big);
    int e_small, e_big, f_small, f_big;
    double t_small, t_big;
    TEST_CASE("40 000 keys load and are found in linear time (CPU time ratio to 2 500 keys < 48; "
              "linear is 16, the old scan 256)");
    /* keep the entry arrays on the heap, so that every timed run after the
     * first reuses memory already faulted in: without this, a 40 000-key
     * document (28 MB of entries) is mmap'ed afresh each time and its page
     * faults, not the parsing, set the ratio (measured 55 with this reader) */
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    t_small = parse_and_find_s(small, n_small, 3, &e_small, &f_small);
    t_big = parse_and_find_s(big, n_big, 2, &e_big, &f_big);
    printf("  2 500 keys %.4f s, 40 000 keys %.4f s CPU: ratio %.1f\n", t_small, t_big,
           t_small > 0.0 ? t_big / t_small : 0.0);
    CHECK(e_small == 0 && e_big == 0 && f_small == n_small && f_big == n_big);
    /* the floor keeps a timer tick on a tiny time from deciding the ratio */
    CHECK_MSG(t_big < 48.0 * (t_small > 1e-3 ? t_small : 1e-3), "ratio %.1f", t_big / t_small);
    free(small);
    free(big);
}

/* ---- duplicates and look-ups --------------------------------------------------------- */

static void test_duplicates(void)
{
    static const char text[] = "[a]\nx_m = 1 ; s\ny_m = 2 ; s\n[b]\nx_m = 3 ; s\n[a.c]\nx_m = 4 ; s\n"
                               "[a]\nz_m = 5 ; s\n[b]\nx_m = 6 ; s\n";
    char msg[480];
    ini_doc d;
    int errors;
    TEST_CASE("a duplicate section and a duplicate key are errors naming the first line; look-ups exact");
    capture_begin();
    errors = ini_parse(&d, "dup.ini", text);
    capture_end(msg, sizeof msg);
    CHECK_MSG(errors == 3, "%d errors: %s", errors, msg);
    CHECK_MSG(strstr(msg, "dup.ini:8: error: duplicate section [a] (first at line 1)") != NULL, "%s", msg);
    CHECK_MSG(strstr(msg, "dup.ini:11: error: duplicate key 'x_m' in [b] (first at line 5)") != NULL, "%s", msg);
    CHECK(ini_find(&d, "a", "x_m") != NULL && strcmp(ini_find(&d, "a", "x_m")->value, "1") == 0);
    CHECK(ini_find(&d, "b", "x_m") != NULL && strcmp(ini_find(&d, "b", "x_m")->value, "3") == 0);
    CHECK(ini_find(&d, "a.c", "x_m") != NULL && strcmp(ini_find(&d, "a.c", "x_m")->value, "4") == 0);
    CHECK(ini_find(&d, "a", "y") == NULL && ini_find(&d, "ax", "_m") == NULL && ini_has_section(&d, "a.c"));
    ini_free(&d);
}

/* ---- files that are not data files --------------------------------------------------- */

static void test_not_a_file(void)
{
    char msg[480];
    ini_doc d;
    int errors;
    TEST_CASE("a directory is named as one (not 'out of memory'); a device is not a regular file");
    capture_begin();
    errors = ini_load_file(&d, "/tmp");
    capture_end(msg, sizeof msg);
    CHECK_MSG(errors == 1 && strstr(msg, "/tmp: error: is a directory") != NULL, "%s", msg);
    CHECK(strstr(msg, "memory") == NULL);
    ini_free(&d);
    capture_begin();
    errors = ini_load_file(&d, "/dev/null");
    capture_end(msg, sizeof msg);
    CHECK_MSG(errors == 1 && strstr(msg, "/dev/null: error: is not a regular file") != NULL, "%s", msg);
    ini_free(&d);
}

static void test_numbers(void)
{
    static const char text[] = "[n]\ntiny_m = 1e-400 ; s\nhex_m = 0xA9 ; s\nbig_m = 1e400 ; s\nok_m = -2.5e-3 ; s\n";
    char msg[480];
    ini_doc d;
    double v = 7.0;
    int ok_tiny, ok_hex, ok_big, ok_ok;
    TEST_CASE("numbers: 1e-400 is too small (not 'not finite'), 0xA9 is not a number, 1e400 too large");
    capture_begin();
    ini_parse(&d, "num.ini", text);
    ok_tiny = ini_get_number(&d, "n", "tiny_m", 1, -1e9, 1e9, &v);
    ok_hex = ini_get_number(&d, "n", "hex_m", 1, -1e9, 1e9, &v);
    ok_big = ini_get_number(&d, "n", "big_m", 1, -1e9, 1e9, &v);
    ok_ok = ini_get_number(&d, "n", "ok_m", 1, -1e9, 1e9, &v);
    capture_end(msg, sizeof msg);
    CHECK(!ok_tiny && !ok_hex && !ok_big && ok_ok && v == -2.5e-3);
    CHECK_MSG(strstr(msg, "num.ini:2: error: 'tiny_m' = '1e-400' is too small to represent") != NULL, "%s", msg);
    CHECK_MSG(strstr(msg, "num.ini:3: error: 'hex_m' must be a number, got '0xA9'") != NULL, "%s", msg);
    CHECK_MSG(strstr(msg, "num.ini:4: error: 'big_m' = '1e400' is too large") != NULL, "%s", msg);
    CHECK(strstr(msg, "not a finite") == NULL);
    ini_free(&d);
}

int main(void)
{
    (void)check_rand_uniform;
    (void)check_rand64;
    test_scale();
    test_duplicates();
    test_not_a_file();
    test_numbers();
    return test_summary("test_ini");
}
