/*
 * readings.c — issue 12 in the reproduction: the readings × outcomes
 * table (every combination of the gymnast's mat law, Appendix K's Flexion
 * column, the foot–mat contact and the MP stop, with issue 3's touchdown
 * estimates and identified anew) and the identification of the lost
 * touchdown quantities under the data's readings, as `landing identify
 * --table` computes them (identify.h), at reproduce's budget.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "identify_report.h"
#include "repro.h"

typedef struct repro_issue12 {
    id_trial trials[ID_N_TRIALS];
    id_report rep;
    long evals, table_evals;
    int ok;
} repro_issue12;

int repro_readings_run(repro_state *st)
{
    repro_issue12 *z = calloc(1, sizeof *z);
    int use[ID_N_TRIALS] = { 1, 1, 1, 1 };
    id_readings rd;
    int t, errors = 0;
    int quick = st->o.evals_eval < 200;
    if (z == NULL) {
        return -1;
    }
    st->issue12 = z;
    for (t = 0; t < ID_N_TRIALS; ++t) {
        errors += id_trial_load(&z->trials[t], st->o.data_root, t);
    }
    if (errors != 0) {
        st->data_errors += errors;
        return -1;
    }
    id_readings_of_data(&z->trials[0], &rd);
    /* the identification at 2/3 of the evaluation fits' budget (3000, landing
     * identify's default, at reproduce's default 4500), the table's fits at a
     * tenth of that (landing identify --table runs them in full), so that
     * --evals scales every part of the run; --quick: no fits, the data's
     * identified values */
    z->evals = quick ? 0 : st->o.evals_eval * 2 / 3;
    z->table_evals = quick ? 0 : z->evals / 10;
    if (id_run(&z->rep, z->trials, use, &rd, 1, 0, z->evals, z->table_evals, st->o.threads) != 0) {
        return -1;
    }
    z->ok = 1;
    return 0;
}

void repro_write_readings(FILE *md, const repro_state *st)
{
    const repro_issue12 *z = st->issue12;
    if (z == NULL || !z->ok) {
        return;
    }
    fprintf(md, "## Issue 12 — readings of the thesis and the lost touchdown quantities (model 3)\n\n"
                "What `landing identify --table` computes (host/reproduce/identify.c says why each bound is what it is; "
                "docs/IDENTIFY.md has the full-budget run). Identification: %ld evaluations per trial%s; the "
                "readings table: %ld per fit%s. %.0f s.\n\n",
            z->evals, z->evals > 0 ? "" : " (none: --quick shows the data's identified values)", z->table_evals,
            z->table_evals > 0 ? "" : " (none: --quick)", st->issue12_wall_s);
    id_report_md_body(md, &z->rep);
}

void repro_readings_free(repro_state *st)
{
    repro_issue12 *z = st->issue12;
    if (z != NULL) {
        id_report_free(&z->rep);
        free(z);
        st->issue12 = NULL;
    }
}
