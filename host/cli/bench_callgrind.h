/*
 * bench_callgrind.h — exact per-call instruction counts of one function on
 * the host: run a program under `valgrind --tool=callgrind` with collection
 * switched on only inside that function and a profile part dumped at each
 * of its entries (--toggle-collect, --dump-before, --combine-dumps), so each
 * part after the first holds exactly one call. Used by `landing bench`
 * (cmd_bench.c) for the instructions of every gm_step.
 */
#ifndef LM_CLI_BENCH_CALLGRIND_H
#define LM_CLI_BENCH_CALLGRIND_H

#include <stddef.h>

#define BENCH_CG_MAX_RUNS 16

typedef struct bench_cg_result {
    long calls;                 /* per-call records read */
    double mean;                /* instructions (Ir) per call */
    unsigned long long min, max;
    int min_run, max_run;       /* which run (see below) and which call within it */
    long min_call, max_call;
} bench_cg_result;

/* The path of valgrind on $PATH in out; 0 if there is none. */
int bench_cg_find_valgrind(char *out, size_t size);

/* Run `valgrind --tool=callgrind ... argv[0] argv[1] ...` with collection
 * inside function fn only. The program must print one line "steps N" per
 * run it makes (at most BENCH_CG_MAX_RUNS), N = its calls of fn in that
 * run, so each record can be attributed to a run and a call index. Returns
 * 1 with *r filled, or 0 with the reason on stderr (prefixed by what). */
int bench_cg_measure(const char *valgrind, const char *fn, char *const argv[], const char *what,
                     bench_cg_result *r);

#endif
