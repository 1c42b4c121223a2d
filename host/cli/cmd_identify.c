/*
 * cmd_identify.c — `landing identify` (issue 12): the readings × outcomes
 * table, the identification of the lost touchdown quantities for the
 * readings the data hold, the binding constraints, and (--write) the
 * identified values written into data/trials/NAME.ini. See identify.h.
 */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "host/reproduce/identify.h"
#include "host/reproduce/identify_report.h"

static void help(void)
{
    printf("usage: landing identify [--table] [--alone] [--relax] [--write] [--readings LIST] [--trial NAME]\n"
           "                        [--evals N] [--table-evals N] [--threads N] [--out FILE] [--csv FILE]\n"
           "                        [--data DIR]\n\n"
           "Identifies the touchdown quantities the thesis lost with Figure 4.28 (the CoM\n"
           "position relative to the MP joint, the whole-body angular momentum, the MP joint's\n"
           "rate) for model 3 and the four vaults, by a fit to the thesis's printed outcomes\n"
           "(peak VGRF, signed peak HGRF, end CoM velocities, Tables 5.6, 5.7, 6.1, 6.2) with\n"
           "Appendix K's activations, inside the physical bounds host/reproduce/identify.c states.\n\n"
           "  --table          also the readings x outcomes table: every combination of the\n"
           "                   mat law, Appendix K's Flexion column, the foot-mat contact and\n"
           "                   the MP stop, with issue 3's touchdown estimates and identified\n"
           "  --alone          also the best each outcome can reach on its own within the\n"
           "                   bounds (the binding constraints)\n"
           "  --relax          diagnostic: drop the two constraints and let the angular\n"
           "                   momentum take either sense (shows what the bounds cost)\n"
           "  --write          write the identified values into DATA/data/trials/NAME.ini\n"
           "                   (DATA from --data, default the current directory)\n"
           "  --readings LIST  fit under these readings instead of the data's, e.g.\n"
           "                   mat=kelvin-voigt,flexion=printed,contact=columns,mp=stop\n"
           "  --trial NAME     one trial only (front-somersault, back-somersault, handspring,\n"
           "                   tsukahara)\n"
           "  --evals N        evaluations per fit (default 3000: a 9 x 9 grid, Nelder-Mead\n"
           "                   from its three best points, simulated annealing after)\n"
           "  --table-evals N  evaluations per fit of the table (default 1000; 0: no fits, the\n"
           "                   data's values)\n"
           "  --threads N      fits run at once (default: online processors)\n"
           "  --out FILE       the report (Markdown) to FILE instead of stdout\n"
           "  --csv FILE       the readings table as CSV\n"
           "  --data DIR       read DIR/data/... instead of the embedded copy of data/\n");
}

static int parse_one(const char *key, const char *val, id_readings *r)
{
    int i;
    if (strcmp(key, "mat") == 0) {
        for (i = 0; i < ID_N_MAT; ++i) if (strcmp(val, id_mat_names[i]) == 0) { r->mat = i; return 0; }
    } else if (strcmp(key, "flexion") == 0) {
        for (i = 0; i < ID_N_FLEX; ++i) if (strcmp(val, id_flex_names[i]) == 0) { r->flex = i; return 0; }
    } else if (strcmp(key, "contact") == 0) {
        for (i = 0; i < ID_N_CONTACT; ++i) if (strcmp(val, id_contact_names[i]) == 0) { r->contact = i; return 0; }
    } else if (strcmp(key, "mp") == 0) {
        for (i = 0; i < ID_N_MP; ++i) if (strcmp(val, id_mp_names[i]) == 0) { r->mp = i; return 0; }
    }
    return -1;
}

static int parse_readings(const char *list, id_readings *r)
{
    char buf[256];
    char *tok, *save = NULL;
    snprintf(buf, sizeof buf, "%s", list);
    for (tok = strtok_r(buf, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save)) {
        char *eq = strchr(tok, '=');
        if (eq == NULL) {
            return -1;
        }
        *eq = '\0';
        if (parse_one(tok, eq + 1, r) != 0) {
            return -1;
        }
    }
    return 0;
}

/* the command line of `landing identify` */
typedef struct id_opts {
    int do_table, do_alone, do_write, do_relax, threads;
    long evals, table_evals;
    const char *readings_arg, *trial_arg, *out_path, *csv_path, *data_root;
} id_opts;

#define ID_HELP_SHOWN (-1) /* --help printed: exit 0 */

static int parse_opts(int argc, char **argv, id_opts *o)
{
    static const struct option opts[] = {
        { "table", no_argument, NULL, 'T' }, { "relax", no_argument, NULL, 'R' },
        { "alone", no_argument, NULL, 'A' }, { "write", no_argument, NULL, 'W' },
        { "readings", required_argument, NULL, 'r' }, { "trial", required_argument, NULL, 't' },
        { "evals", required_argument, NULL, 'e' }, { "table-evals", required_argument, NULL, 'E' },
        { "threads", required_argument, NULL, 'j' },
        { "out", required_argument, NULL, 'o' }, { "csv", required_argument, NULL, 'c' },
        { "data", required_argument, NULL, 'd' }, { "help", no_argument, NULL, 'h' }, { NULL, 0, NULL, 0 } };
    int opt, rc = CLI_OK;
    memset(o, 0, sizeof *o);
    o->evals = 3000;
    o->table_evals = 1000;
    optind = 1;
    opterr = 0;
    while (rc == CLI_OK && (opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (opt) {
        case 'T': o->do_table = 1; break;
        case 'R': o->do_relax = 1; break;
        case 'A': o->do_alone = 1; break;
        case 'W': o->do_write = 1; break;
        case 'r': o->readings_arg = optarg; break;
        case 't': o->trial_arg = optarg; break;
        case 'e': rc = cli_arg_long("identify", "--evals", optarg, 10, 1000000, &o->evals); break;
        case 'E': rc = cli_arg_long("identify", "--table-evals", optarg, 0, 1000000, &o->table_evals); break;
        case 'j': rc = cli_arg_int("identify", "--threads", optarg, 1, 256, &o->threads); break;
        case 'o': o->out_path = optarg; break;
        case 'c': o->csv_path = optarg; break;
        case 'd': o->data_root = optarg; break;
        case 'h': help(); return ID_HELP_SHOWN;
        default: return cli_usage_error("identify", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (rc == CLI_OK && optind < argc) {
        return cli_usage_error("identify", "unexpected argument '%s'", argv[optind]);
    }
    if (rc == CLI_OK && o->do_write && o->do_relax) {
        return cli_usage_error("identify", "--relax is a diagnostic; it cannot --write");
    }
    if (rc == CLI_OK && o->do_write && o->trial_arg != NULL) {
        return cli_usage_error("identify", "--write identifies all four trials; drop --trial");
    }
    return rc;
}

/* run the identification and write its report (and, with --write, the data) */
static int run_report(const id_opts *o, id_trial *trials, const int *use, const id_readings *rd, FILE *out)
{
    int rc = CLI_OK;
    id_report *rep = calloc(1, sizeof *rep);
    if (rep == NULL || id_run(rep, trials, use, rd, o->do_table, o->do_alone, o->evals, o->table_evals,
                              o->threads) != 0) {
        fprintf(stderr, "landing identify: out of memory\n");
        free(rep);
        return CLI_FAIL;
    }
    id_report_md(out, rep);
    if (o->csv_path != NULL && rep->n_comb > 0 && id_report_csv(o->csv_path, rep) != 0) {
        rc = CLI_FAIL;
    }
    if (o->do_write && rc == CLI_OK &&
        id_write_trials(o->data_root != NULL ? o->data_root : ".", rep, stderr) != 0) {
        rc = CLI_FAIL;
    }
    id_report_free(rep);
    free(rep);
    return rc;
}

int cmd_identify(int argc, char **argv)
{
    static id_trial trials[ID_N_TRIALS];
    int use[ID_N_TRIALS];
    int n_use = 0, t, errors = 0, rc;
    id_readings rd;
    id_opts o;
    FILE *out = stdout;
    rc = parse_opts(argc, argv, &o);
    if (rc != CLI_OK) {
        return rc == ID_HELP_SHOWN ? CLI_OK : rc;
    }
    for (t = 0; t < ID_N_TRIALS; ++t) {
        use[t] = o.trial_arg == NULL || strcmp(o.trial_arg, id_trial_names[t]) == 0;
        n_use += use[t];
    }
    if (n_use == 0) {
        return cli_usage_error("identify", "unknown trial '%s'", o.trial_arg);
    }
    for (t = 0; t < ID_N_TRIALS; ++t) {
        errors += id_trial_load(&trials[t], o.data_root, t);
        trials[t].relax = o.do_relax;
    }
    if (errors != 0) {
        fprintf(stderr, "landing identify: errors in the data; nothing identified\n");
        return CLI_FAIL;
    }
    id_readings_of_data(&trials[0], &rd);
    if (o.readings_arg != NULL && parse_readings(o.readings_arg, &rd) != 0) {
        return cli_usage_error("identify", "bad --readings '%s' (keys mat, flexion, contact, mp)", o.readings_arg);
    }
    if (o.do_write) {
        id_readings data_rd;
        id_readings_of_data(&trials[0], &data_rd);
        if (memcmp(&data_rd, &rd, sizeof rd) != 0) {
            return cli_usage_error("identify", "--write stores values for the data's own readings; drop --readings "
                                               "(or change data/gymnast/model.ini first)");
        }
    }
    if (o.out_path != NULL && (out = fopen(o.out_path, "w")) == NULL) {
        perror(o.out_path);
        return CLI_FAIL;
    }
    rc = run_report(&o, trials, use, &rd, out);
    if (out != stdout && fclose(out) != 0) {
        perror(o.out_path);
        rc = CLI_FAIL;
    }
    return rc;
}
