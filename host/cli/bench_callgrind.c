/*
 * bench_callgrind.c — see bench_callgrind.h.
 */
#include "bench_callgrind.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#define MAX_ARGS 48

int bench_cg_find_valgrind(char *out, size_t size)
{
    const char *p = getenv("PATH");
    while (p != NULL && *p != '\0') {
        const char *colon = strchr(p, ':');
        size_t n = colon ? (size_t)(colon - p) : strlen(p);
        if (n > 0 && (size_t)snprintf(out, size, "%.*s/valgrind", (int)n, p) < size && access(out, X_OK) == 0) {
            return 1;
        }
        p = colon ? colon + 1 : NULL;
    }
    return 0;
}

/* run argv with stdout to out_path; the exit status, or -1 if it did not run */
static int run_child(char *const argv[], const char *out_path)
{
    pid_t pid;
    int status;
    fflush(NULL);
    pid = fork();
    if (pid < 0) {
        return -1;
    }
    if (pid == 0) {
        if (freopen(out_path, "w", stdout) == NULL) {
            _exit(127);
        }
        execv(argv[0], argv);
        _exit(127);
    }
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            return -1;
        }
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* the program's "steps N" lines; returns the number of runs, -1 on error */
static int read_runs(const char *path, long calls[BENCH_CG_MAX_RUNS])
{
    FILE *f = fopen(path, "r");
    int n = 0;
    if (f == NULL) {
        return -1;
    }
    while (n < BENCH_CG_MAX_RUNS && fscanf(f, " steps %ld", &calls[n]) == 1) {
        n++;
    }
    if (!feof(f) && n == BENCH_CG_MAX_RUNS) {
        n = -1; /* more runs than we can attribute */
    }
    fclose(f);
    return n;
}

/* the "totals:" of every profile part of a combined callgrind file: the
 * first part (before the first call) must be empty, each later one is a call */
static int read_parts(const char *path, const long calls[], int n_runs, const char *what, bench_cg_result *r)
{
    FILE *f = fopen(path, "r");
    char line[256];
    long part = 0;
    int run = 0;
    long k = 0; /* call index within run */
    double sum = 0.0;
    long expect = 0;
    int i;
    for (i = 0; i < n_runs; ++i) {
        expect += calls[i];
    }
    if (f == NULL) {
        fprintf(stderr, "%s: no callgrind output %s\n", what, path);
        return 0;
    }
    r->calls = 0;
    while (fgets(line, sizeof line, f) != NULL) {
        unsigned long long ir;
        if (strncmp(line, "totals:", 7) != 0 || sscanf(line + 7, "%llu", &ir) != 1) {
            continue;
        }
        if (part++ == 0) {
            if (ir != 0u) {
                fprintf(stderr, "%s: callgrind collected %llu Ir before the first call\n", what, ir);
                fclose(f);
                return 0;
            }
            continue;
        }
        while (run < n_runs && k >= calls[run]) {
            run++;
            k = 0;
        }
        if (r->calls == 0 || ir < r->min) {
            r->min = ir;
            r->min_run = run;
            r->min_call = k;
        }
        if (r->calls == 0 || ir > r->max) {
            r->max = ir;
            r->max_run = run;
            r->max_call = k;
        }
        sum += (double)ir;
        r->calls++;
        k++;
    }
    fclose(f);
    if (r->calls != expect || expect == 0 || r->min == 0u) {
        fprintf(stderr, "%s: %ld per-call records in %s for %ld calls\n", what, r->calls, path, expect);
        return 0;
    }
    r->mean = sum / (double)r->calls;
    return 1;
}

int bench_cg_measure(const char *valgrind, const char *fn, char *const argv[], const char *what,
                     bench_cg_result *r)
{
    char dir[] = "/tmp/landing-bench-XXXXXX";
    char cg[64], log[64], out[64];
    char a_cg[96], a_log[96], a_tog[96], a_dump[96];
    char *args[MAX_ARGS];
    long calls[BENCH_CG_MAX_RUNS];
    int n = 0;
    int i;
    int rc;
    int n_runs;
    memset(r, 0, sizeof *r);
    if (mkdtemp(dir) == NULL) {
        fprintf(stderr, "%s: cannot create a temporary directory: %s\n", what, strerror(errno));
        return 0;
    }
    snprintf(cg, sizeof cg, "%s/callgrind.out", dir);
    snprintf(log, sizeof log, "%s/valgrind.log", dir);
    snprintf(out, sizeof out, "%s/child.out", dir);
    snprintf(a_cg, sizeof a_cg, "--callgrind-out-file=%s", cg);
    snprintf(a_log, sizeof a_log, "--log-file=%s", log);
    snprintf(a_tog, sizeof a_tog, "--toggle-collect=%s", fn);
    snprintf(a_dump, sizeof a_dump, "--dump-before=%s", fn);
    args[n++] = (char *)valgrind;
    args[n++] = "--tool=callgrind";
    args[n++] = a_cg;
    args[n++] = a_log;
    args[n++] = a_tog;
    args[n++] = a_dump;
    args[n++] = "--combine-dumps=yes";
    args[n++] = "--dump-line=no";
    args[n++] = "--dump-instr=no";
    for (i = 0; argv[i] != NULL && n < MAX_ARGS - 1; ++i) {
        args[n++] = argv[i];
    }
    args[n] = NULL;
    rc = run_child(args, out);
    if (rc != 0) {
        fprintf(stderr, "%s: valgrind exit %d (log %s)\n", what, rc, log);
        return 0; /* the directory stays, for the log */
    }
    n_runs = read_runs(out, calls);
    if (n_runs <= 0) {
        fprintf(stderr, "%s: unexpected output of the program under callgrind (%s)\n", what, out);
        return 0;
    }
    if (!read_parts(cg, calls, n_runs, what, r)) {
        return 0;
    }
    remove(cg);
    remove(log);
    remove(out);
    rmdir(dir);
    return 1;
}
