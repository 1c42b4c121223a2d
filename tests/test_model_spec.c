/*
 * test_model_spec.c — model-spec files (host/diagnose/model_spec.c): an
 * override key is matched whole and its value checked against the range
 * its data file allows, every error located as file:line (issue 15 items
 * 3 and 10). Before: `muscle.ankle_ext.wmax_dps = 138` set t0_nm,
 * `mat.spring.0.damping_typo` was accepted, `stiffness_n_per_m = -1e9` ran,
 * and "unknown override" / "more than 8 effects" named no line.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "host/diagnose/model_spec.h"
#include "check.h"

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

static char path[64];

/* a handspring spec with the given [override] lines (line 5 on) and extra text */
static void write_spec(const char *overrides, const char *extra)
{
    FILE *f = fopen(path, "w");
    fprintf(f, "[spec]\nkind = landing ; t\ntrial = handspring ; t\nmodel = 3 ; t\n[override]\n%s%s", overrides, extra);
    fclose(f);
}

/* read + build; errors of both, messages in msg */
static int read_build(model_spec *s, trial_model *tm, char *msg, size_t size)
{
    int errors;
    capture_begin();
    errors = model_spec_read(path, s);
    if (errors == 0) {
        errors = model_spec_build(s, tm);
    }
    capture_end(msg, size);
    return errors;
}

static int has(const char *msg, const char *want)
{
    return strstr(msg, want) != NULL;
}

static void test_keys(void)
{
    static model_spec s;
    static trial_model tm;
    char msg[480];
    char want[160];
    int errors;
    TEST_CASE("override keys are matched whole: a wrong suffix is an unknown key at file:line, t0 untouched");
    write_spec("muscle.ankle_ext.wmax_dps = 138 ; t\n", "");
    errors = read_build(&s, &tm, msg, sizeof msg);
    snprintf(want, sizeof want, "%s:6: error: unknown override 'muscle.ankle_ext.wmax_dps'", path);
    CHECK_MSG(errors >= 1 && has(msg, want), "%d errors: %s", errors, msg);
    write_spec("mat.spring.0.damping_typo = 1 ; t\n", "");
    errors = read_build(&s, &tm, msg, sizeof msg);
    snprintf(want, sizeof want, "%s:6: error: unknown override 'mat.spring.0.damping_typo'", path);
    CHECK_MSG(errors >= 1 && has(msg, want), "%d errors: %s", errors, msg);

    TEST_CASE("override values are held to the data files' ranges (stiffness -1e9 refused at file:line)");
    write_spec("mat.spring.0.stiffness_n_per_m = -1e9 ; t\n", "");
    errors = read_build(&s, &tm, msg, sizeof msg);
    snprintf(want, sizeof want, "%s:6: error: 'mat.spring.0.stiffness_n_per_m' = -1e+09 is out of range", path);
    CHECK_MSG(errors >= 1 && has(msg, want), "%d errors: %s", errors, msg);
    write_spec("muscle.ankle_ext.t0_nm = 0 ; t\n", "");
    errors = read_build(&s, &tm, msg, sizeof msg);
    CHECK_MSG(errors >= 1 && has(msg, "out of range [0.1, 5000]"), "%d errors: %s", errors, msg);

    TEST_CASE("an override naming no muscle or no spring of this model: an error at file:line");
    write_spec("muscle.ankle_extensor.t0_nm = 100 ; t\nmat.spring.7.damping = 10 ; t\n", "");
    errors = read_build(&s, &tm, msg, sizeof msg);
    snprintf(want, sizeof want, "%s:6: error: override 'muscle.ankle_extensor.t0_nm' = 100: no muscle", path);
    CHECK_MSG(errors == 2 && has(msg, want), "%d errors: %s", errors, msg);
    snprintf(want, sizeof want, "%s:7: error: override 'mat.spring.7.damping' = 10: the mat has no spring", path);
    CHECK_MSG(has(msg, want), "%s", msg);

    TEST_CASE("valid overrides apply exactly what they name");
    write_spec("muscle.ankle_ext.t0_nm = 138 ; Table 4.10\nmat.spring.0.damping = 12.5 ; t\n", "");
    errors = read_build(&s, &tm, msg, sizeof msg);
    CHECK_MSG(errors == 0, "%s", msg);
    CHECK(errors == 0 && strcmp(tm.gm.mus[0].name, "ankle_ext") == 0 && tm.gm.mus[0].fn.t0_nm == 138.0);
    CHECK(errors == 0 && tm.gm.mat.damping[0] == 12.5 && tm.gm.mus[0].fn.wmax_dps != 138.0);
}

static void test_effects_limit(void)
{
    static model_spec s;
    static trial_model tm;
    char extra[2048];
    char msg[480];
    char want[160];
    size_t o = 0;
    int i;
    int errors;
    TEST_CASE("more effects than a model holds: the error names the section's file:line");
    for (i = 1; i <= TM_MAX_USES + 1; ++i) {
        o += (size_t)snprintf(extra + o, sizeof extra - o, "[effect.%d]\nid = shock_delay ; t\ndelay_ms = 3 ; t\n", i);
    }
    write_spec("", extra);
    errors = read_build(&s, &tm, msg, sizeof msg);
    /* [effect.9] is on line 6 + 3 * 8 */
    snprintf(want, sizeof want, "%s:%d: error: [effect.%d]: more than %d effects", path, 6 + 3 * TM_MAX_USES,
             TM_MAX_USES + 1, TM_MAX_USES);
    CHECK_MSG(errors >= 1 && has(msg, want), "%d errors: %s", errors, msg);
}

int main(void)
{
    (void)check_rand_uniform;
    (void)check_rand64;
    snprintf(path, sizeof path, "/tmp/test_model_spec_%d.ini", (int)getpid());
    test_keys();
    test_effects_limit();
    remove(path);
    return test_summary("test_model_spec");
}
