/*
 * identify_report.h — what `landing identify` writes: the Markdown report
 * (readings, bounds, identified values, outcomes against the thesis and
 * the tolerances, binding constraints, the readings × outcomes table), the
 * table as CSV, and the identified values into data/trials/NAME.ini.
 */
#ifndef LM_IDENTIFY_REPORT_H
#define LM_IDENTIFY_REPORT_H

#include <stdio.h>

#include "identify.h"

#define ID_MAX_COMB (ID_N_MAT * ID_N_FLEX * ID_N_CONTACT * ID_N_MP)

typedef struct id_comb {
    id_readings readings;
    id_outcome estimate[ID_N_TRIALS]; /* issue 3's touchdown estimates */
    id_outcome data[ID_N_TRIALS];     /* the touchdown values the data hold */
    id_outcome fit[ID_N_TRIALS];      /* identified under these readings */
} id_comb;

typedef struct id_report {
    id_readings readings;             /* of the identification */
    const id_trial *trials;           /* ID_N_TRIALS */
    int use[ID_N_TRIALS];
    const id_fit_result *fit[ID_N_TRIALS];
    const id_outcome *estimate[ID_N_TRIALS];
    const id_outcome *data[ID_N_TRIALS];
    const gm_spec *spec[ID_N_TRIALS]; /* the data with the readings applied */
    long evals;
    long table_evals;                 /* per fit of the table */
    int alone;
    int n_comb;
    id_comb comb[ID_MAX_COMB];
    void *jobs;                       /* owns what the pointers above point to */
} id_report;

/* Run the identification under rd for the trials in use (and, with table,
 * every combination of the readings, each identified anew with table_evals
 * per fit) on up to `threads` threads; fills rep. Returns 0, or -1 when out
 * of memory. Release with id_report_free. */
int id_run(id_report *rep, const id_trial trials[ID_N_TRIALS], const int use[ID_N_TRIALS], const id_readings *rd,
           int table, int alone, long evals, long table_evals, int threads);
void id_report_free(id_report *rep);
/* The report without its title (for reproduce's report.md). */
void id_report_md_body(FILE *out, const id_report *r);

/* "mat=kelvin-voigt,flexion=printed,contact=columns,mp=stop" */
void id_readings_str(const id_readings *r, char *buf, size_t n);

void id_report_md(FILE *out, const id_report *r);
/* The readings × outcomes table, one row per combination, touchdown,
 * trial and quantity. Returns 0 or -1 (message on stderr). */
int id_report_csv(const char *path, const id_report *r);
/* The readings table alone (Markdown), for reproduce's report too. */
void id_report_table_md(FILE *out, const id_report *r);
/* Rewrite the [touchdown] keys com_ahead_of_mp_m, angular_momentum_kgm2ps
 * and mp_dps of ROOT/data/trials/NAME.ini with the identified values and
 * their source. Returns 0 or -1 (message on log). */
int id_write_trials(const char *root, const id_report *r, FILE *log);

#endif
