/*
 * host_run.c — the host build of the target test program: runs the same
 * scenarios (target/scn_*.c, tests/target/run.c, compiled for the host with
 * -DLM_FREESTANDING) and prints the same result lines as tests/target/main.c.
 *
 * usage: host_run [--check-layout] [--list] [NAME...]
 *   NAME...          run only these scenarios (default: all)
 *   --list           print the registered scenario names and exit
 *   --check-layout   check every scenario's state and model field tables
 *                    against the struct sizes (modelgen.h) instead of running
 * Exit status: 0 ok, 1 layout problem or unknown name, 2 usage.
 */
#include <stdio.h>
#include <string.h>

#include "tests/target/run.h"
#include "modelgen.h"

#define MAX_SCENARIOS 64

static int check_layout(void)
{
    int problems = 0;
    int i;
    for (i = 0; i < MAX_SCENARIOS && lm_scenarios[i] != NULL; ++i) {
        const lm_scenario *s = lm_scenarios[i];
        char what[128];
        int p;
        snprintf(what, sizeof what, "%s state", s->name);
        p = mg_check_layout(stdout, what, s->state_size, s->state_fields, s->n_state_fields);
        printf("%s %s (%u bytes, %u fields)\n", p ? "FAIL" : "ok  ", what, (unsigned)s->state_size,
               (unsigned)s->n_state_fields);
        problems += p;
        if (s->model != NULL) {
            snprintf(what, sizeof what, "%s model", s->name);
            p = mg_check_layout(stdout, what, s->model_size, s->model_fields, s->n_model_fields);
            printf("%s %s (%u bytes, %u fields)\n", p ? "FAIL" : "ok  ", what, (unsigned)s->model_size,
                   (unsigned)s->n_model_fields);
            problems += p;
        }
    }
    if (i == 0) {
        printf("FAIL no scenario registered\n");
        problems++;
    }
    return problems ? 1 : 0;
}

static int run_one(const lm_scenario *s)
{
    lm_run_result r;
    char line[160];
    int whole;
    lm_run(s, &r);
    whole = lm_format_result(line, sizeof line, s, &r);
    fputs(line, stdout);
    return whole ? 0 : 1;
}

int main(int argc, char **argv)
{
    int status = 0;
    int named = 0;
    int i;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--check-layout") == 0) {
            return check_layout();
        }
        if (strcmp(argv[i], "--list") == 0) {
            int k;
            for (k = 0; k < MAX_SCENARIOS && lm_scenarios[k] != NULL; ++k) {
                printf("%s\n", lm_scenarios[k]->name);
            }
            return 0;
        }
        if (argv[i][0] == '-') {
            fprintf(stderr, "usage: host_run [--check-layout] [--list] [NAME...]\n");
            return 2;
        }
    }
    for (i = 1; i < argc; ++i) {
        const lm_scenario *s = lm_find_scenario(argv[i]);
        named = 1;
        if (s == NULL) {
            fprintf(stderr, "host_run: unknown scenario '%s'\n", argv[i]);
            return 1;
        }
        status |= run_one(s);
    }
    if (!named) {
        for (i = 0; i < MAX_SCENARIOS && lm_scenarios[i] != NULL; ++i) {
            status |= run_one(lm_scenarios[i]);
        }
    }
    return status;
}
