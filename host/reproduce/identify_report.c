/*
 * identify_report.c — the report, CSV and data rewrite of `landing
 * identify` (identify_report.h).
 */
#include "identify_report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const trial_label[ID_N_TRIALS] = { "front somersault", "back somersault", "handspring", "Tsukahara" };
static const char *const x_name[ID_NX] = { "com_ahead_of_mp_m", "angular_momentum_kgm2ps", "mp_dps" };
static const char *const q_label[ID_NQ] = {
    "peak VGRF (N)", "peak HGRF (N, + travel)", "end CoM vy (m/s)", "end CoM vx (m/s, + travel)", "ankle JRF (N)",
    "knee JRF (N)", "hip JRF (N)", "ankle extensor force (N)", "knee extensor force (N)", "hip extensor force (N)",
    "shank torque (N m)", "thigh torque (N m)"
};

void id_readings_str(const id_readings *r, char *buf, size_t n)
{
    snprintf(buf, n, "mat=%s,flexion=%s,contact=%s,mp=%s", id_mat_names[r->mat], id_flex_names[r->flex],
             id_contact_names[r->contact], id_mp_names[r->mp]);
}

static void tol_str(const id_target *t, int i, char *buf, size_t n)
{
    if (t->relative[i]) {
        snprintf(buf, n, "±%.0f %%%s", 100.0 * t->tol[i], i == IDQ_HGRF ? ", sign" : "");
    } else {
        snprintf(buf, n, "±%.1f m/s%s", t->tol[i], t->accepted[i] ? "" : " (fit only)");
    }
}

static const char *td_name(int td)
{
    return td == ID_TD_ESTIMATE ? "issue-3 estimate" : td == ID_TD_DATA ? "data" : "identified";
}

static void outcome_cell(char *buf, size_t n, const id_outcome *o)
{
    if (!isfinite(o->objective)) {
        snprintf(buf, n, "saturated");
    } else {
        snprintf(buf, n, "%d/%d, worst %s %.2f", o->n_pass, o->n_accepted,
                 o->worst_q >= 0 ? id_q_names[o->worst_q] : "-", o->worst);
    }
}

static void write_readings(FILE *out)
{
    fprintf(out,
            "## Readings\n\n"
            "| reading | values | what the thesis says |\n|---|---|---|\n"
            "| mat | hunt-crossley: F = k z + r z dz/dt; kelvin-voigt: F = k z + r dz/dt | Chapter 3's MatLab models "
            "1-4 reproduce only with r z dz/dt (docs/MODEL.md §1.1); the gymnast sat on model five, built in VN4D, which "
            "section 3.2.5 prints as F = k z - r dz/dt; section 3.7.10: the same spring parameters gave a different "
            "result in VN4D; Table 6.3's dampings are in N s/m; finding (d) (more damping raises the initial foot-mat "
            "force) needs a damping force at first contact |\n"
            "| flexion | doubled: Appendix K's Flexion column on its Extension column's 0-2 scale; printed: on Table "
            "5.2's 0-1 scale (half of it); off: no co-activation (a bound, not a reading) | Appendix K's Flexion "
            "values are the same for models 1-3 and rounded to 0.1; 12 of 48 lie outside Table 5.2's bounds on the "
            "0-1 scale, 5 on the doubled one |\n"
            "| contact | columns: heel, MP and toe tip each on a full mat column; chain: a third each (one mat chain "
            "under the foot) | section 4.1.1: three spring-dampers join heel, MP and toe to the mat surface; section "
            "3.2.5: one multi-layer mat body |\n"
            "| mp | stop: passive stop at [150, 220] deg (issue 3's estimate); free: section 4.2.16's 12 N m/rad "
            "spring alone | no stop is named in the thesis |\n\n");
}

/* the results id_fit moved off a fixed/double-fragile edge (identify.h) */
static void write_edge_notes(FILE *out, const id_report *r)
{
    int t;
    for (t = 0; t < ID_N_TRIALS; ++t) {
        const id_fit_result *f = r->fit[t];
        if (r->use[t] && (f->edge_step_h != 0.0 || f->edge_left)) {
            fprintf(out, "%s: the fit ended on a fixed/double-fragile edge (a contact starting one step early or late); %s\n\n",
                    trial_label[t], f->edge_left ? "no step of H up to 0.2 kg m^2/s left it: fixed and double disagree"
                                                 : "moved off it by a step of H (kg m^2/s):");
            if (!f->edge_left) {
                fprintf(out, "%+.2f (objective %.3f fixed, %.3f double).\n\n", f->edge_step_h, f->best.objective,
                        f->best_double.objective);
            }
        }
    }
}

static void write_bounds_and_fit(FILE *out, const id_report *r)
{
    int t, i;
    char rs[128];
    id_readings_str(&r->readings, rs, sizeof rs);
    fprintf(out, "## Identification (%s)%s\n\n", rs,
            r->trials[0].relax ? " — RELAXED (diagnostic: no constraints, angular momentum in either sense)" : "");
    fprintf(out,
            "Fitted per trial: the CoM offset ahead of the MP joint (sets the orientation of Table 4.19's posture), "
            "the whole-body angular momentum about the CoM (+ = rotating forward in the facing sense) and the MP "
            "joint's rate. Objective: the sum of the squared errors of every printed outcome in units of its "
            "tolerance, plus the two constraints' penalties (host/reproduce/identify.c). Search (double, about %ld evaluations "
            "per trial): a 9 x 9 grid over CoM offset x angular momentum, Nelder-Mead from its three best points, "
            "simulated annealing from the best with the rest of the budget; the outcomes below are the fixed-point "
            "(product) run of the fitted state.\n\n",
            r->evals);
    fprintf(out, "| trial | CoM offset range (m) (sole 0-%.0f deg) | H range (kg m^2/s) | MP rate range (deg/s) |\n"
                 "|---|---|---|---|\n",
            ID_PITCH_MAX_DEG);
    for (t = 0; t < ID_N_TRIALS; ++t) {
        const id_fit_result *f = r->fit[t];
        if (!r->use[t]) continue;
        /* (+ 0.0 prints a zero bound as 0, not -0) */
        fprintf(out, "| %s | %.3f ... %.3f | %.0f ... %.0f | %.0f ... %.0f |\n", trial_label[t], f->lo[0], f->hi[0],
                f->lo[1] + 0.0, f->hi[1] + 0.0, f->lo[2] + 0.0, f->hi[2] + 0.0);
    }
    fprintf(out, "\n| trial | CoM ahead of MP (m) | H (kg m^2/s) | MP rate (deg/s) | trunk (deg) | sole pitch (deg) | "
                 "common rotation (deg/s) | MP vx at touchdown (m/s, + travel) | heel lag (ms) | objective | "
                 "at a bound | evaluations | wall (s) |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|\n");
    for (t = 0; t < ID_N_TRIALS; ++t) {
        const id_fit_result *f = r->fit[t];
        const id_outcome *o = &f->best;
        char ab[96] = "";
        size_t u = 0;
        if (!r->use[t]) continue;
        for (i = 0; i < ID_NX; ++i) {
            if (f->at_bound[i]) {
                u += (size_t)snprintf(ab + u, sizeof ab - u, "%s%s %s", u ? ", " : "", x_name[i],
                                      f->at_bound[i] == 1 ? "lower" : "upper");
            }
        }
        fprintf(out, "| %s | %.4f | %.2f | %.1f | %.1f | %.1f | %.1f | %.2f | %.1f | %.2f | %s | %ld | %.1f |\n",
                trial_label[t], o->x[0], o->x[1], o->x[2], o->trunk_deg, o->foot_pitch_deg, o->omega_dps,
                o->mp_vx_travel_mps, 1000.0 * o->heel_lag_s, o->objective, u ? ab : "none", f->evaluations, f->wall_s);
    }
    fprintf(out, "\n");
    write_edge_notes(out, r);
    for (t = 0; t < ID_N_TRIALS; ++t) {
        const id_trial *tr = &r->trials[t];
        const id_outcome *e = r->estimate[t];
        const id_outcome *o = &r->fit[t]->best;
        const id_outcome *od = &r->fit[t]->best_double;
        if (!r->use[t]) continue;
        fprintf(out, "### %s\n\n| quantity | thesis | tolerance | issue-3 estimate | error/tol | identified | error/tol "
                     "| within | identified, double |\n|---|---:|---|---:|---:|---:|---:|---|---:|\n",
                trial_label[t]);
        for (i = 0; i < ID_NQ; ++i) {
            char tol[32];
            if (!tr->tgt.has[i]) {
                fprintf(out, "| %s | - | - | %.4g | - | %.4g | - | - | %.4g |\n", q_label[i], e->q[i], o->q[i], od->q[i]);
                continue;
            }
            tol_str(&tr->tgt, i, tol, sizeof tol);
            fprintf(out, "| %s | %.4g | %s | %.4g | %.2f | %.4g | %.2f | %s | %.4g |\n", q_label[i], tr->tgt.v[i], tol,
                    e->q[i], e->e[i], o->q[i], o->e[i], o->pass[i] ? "yes" : "**no**", od->q[i]);
        }
        fprintf(out, "\nWithin tolerance: %d of %d accepted outcomes (issue-3 estimate: %d of %d). Minimum ankle / knee "
                     "/ hip angle %.0f / %.0f / %.0f deg; max vertical mat deformation %.3f m (thesis %.2f m).\n\n",
                o->n_pass, o->n_accepted, e->n_pass, e->n_accepted, o->le.sum.v[GQ_MIN_ANKLE], o->le.sum.v[GQ_MIN_KNEE],
                o->le.sum.v[GQ_MIN_HIP], o->le.sum.v[GQ_MAX_DEF_V], tr->refs.thesis[3].v[GQ_MAX_DEF_V]);
        if (r->alone && r->fit[t]->alone_done) {
            const id_fit_result *f = r->fit[t];
            fprintf(out, "Each outcome fitted on its own within the same bounds and constraints (the best it can "
                         "reach at all):\n\n| quantity | thesis | best alone | error/tol | reachable | at x (CoM, H, MP "
                         "rate) |\n|---|---:|---:|---:|---|---|\n");
            for (i = 0; i < ID_NQ; ++i) {
                if (!tr->tgt.has[i] || !tr->tgt.accepted[i]) continue;
                fprintf(out, "| %s | %.4g | %.4g | %.2f | %s | %.3f, %.1f, %.0f |\n", q_label[i], tr->tgt.v[i],
                        f->alone_q[i], f->alone_e[i], f->alone_e[i] <= 1.0 ? "yes" : "**no**", f->alone_x[i][0],
                        f->alone_x[i][1], f->alone_x[i][2]);
            }
            fprintf(out, "\n");
        }
    }
}

static void write_balance(FILE *out, const id_report *r)
{
    int t;
    fprintf(out, "### The load path at the identified touchdown\n\n"
                 "At the peak foot-mat force: where the centre of pressure (CoP) is, how far the knee is ahead of "
                 "it, the ground force's moment about the knee (+ extends the knee) and the knee muscles' net "
                 "torque (+ extension); then the means over the loaded phase (foot force > 100 N), and the "
                 "vertical impulse the foot received against the impulse the thesis's end velocity needs "
                 "(m (v_end - v_touchdown) + m g T).\n\n"
                 "| trial | t peak (ms) | peak foot force (N) | CoP ahead of MP (m) | knee ahead of CoP (m) | GRF "
                 "moment about knee (N m) | knee muscle torque (N m) | mean GRF moment (N m) | mean muscle torque (N "
                 "m) | loaded (ms) | impulse (N s) | needed (N s) |\n"
                 "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (t = 0; t < ID_N_TRIALS; ++t) {
        gm_spec s;
        id_knee k;
        const id_trial *tr = &r->trials[t];
        double need;
        if (!r->use[t]) continue;
        s = *r->spec[t];
        id_set_touchdown(&s, r->fit[t]->best.x);
        id_knee_balance(&s, &k);
        need = k.mass_kg * (tr->tgt.v[IDQ_VY] + s.td.v_down_mps) + k.mass_kg * s.gravity_mps2 * s.td.duration_s;
        fprintf(out, "| %s | %.1f | %.0f | %.3f | %.3f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f |\n",
                trial_label[t], 1000.0 * k.t_peak_s, k.peak_foot_force_n, k.cop_ahead_of_mp_m, k.knee_ahead_of_cop_m,
                k.grf_moment_knee_nm, k.knee_muscle_torque_nm, k.mean_grf_moment_knee_nm, k.mean_knee_muscle_torque_nm,
                1000.0 * k.loaded_s, k.foot_impulse_ns, need);
    }
    fprintf(out, "\n");
}

void id_report_table_md(FILE *out, const id_report *r)
{
    static const id_readings ref = { ID_MAT_HC, ID_FLEX_DOUBLED, ID_CONTACT_COLUMNS, ID_MP_STOP };
    int k, t, td;
    if (r->n_comb == 0) {
        return;
    }
    fprintf(out, "## Readings x outcomes (model 3, Appendix K activations)\n\n"
                 "Each cell: accepted outcomes within tolerance / present, and the worst one in tolerance units. "
                 "Touchdown: issue 3's estimates, or identified anew under that row's readings (the search of the "
                 "identification above with %ld evaluations per trial). "
                 "*alone* marks the rows that change one reading from the issue-3 model (hunt-crossley, doubled, "
                 "columns, stop).\n\n"
                 "| mat | flexion | contact | mp | touchdown | front somersault | back somersault | handspring | "
                 "Tsukahara | within (of all) |\n|---|---|---|---|---|---|---|---|---|---|\n",
            r->table_evals);
    for (k = 0; k < r->n_comb; ++k) {
        const id_comb *c = &r->comb[k];
        int diff = (c->readings.mat != ref.mat) + (c->readings.flex != ref.flex) + (c->readings.contact != ref.contact) +
                   (c->readings.mp != ref.mp);
        for (td = 0; td < 2; ++td) {
            int pass = 0, acc = 0;
            fprintf(out, "| %s | %s | %s | %s | %s%s |", id_mat_names[c->readings.mat], id_flex_names[c->readings.flex],
                    id_contact_names[c->readings.contact], id_mp_names[c->readings.mp],
                    td_name(td == 0 ? ID_TD_ESTIMATE : r->table_evals > 0 ? ID_TD_FIT : ID_TD_DATA),
                    diff == 0 ? " (issue-3 model)" : diff == 1 ? " (alone)" : "");
            for (t = 0; t < ID_N_TRIALS; ++t) {
                const id_outcome *o = td == 0 ? &c->estimate[t] : &c->fit[t];
                char cell[96];
                if (!r->use[t]) {
                    fprintf(out, " - |");
                    continue;
                }
                outcome_cell(cell, sizeof cell, o);
                fprintf(out, " %s |", cell);
                pass += o->n_pass;
                acc += o->n_accepted;
            }
            fprintf(out, " %d / %d |\n", pass, acc);
        }
    }
    fprintf(out, "\nKey outcomes of the same runs (identified touchdown): peak VGRF, signed peak HGRF, end vy, knee JRF, "
                 "knee extensor force; thesis front 7725 / -900 / -0.6 / 10978 / 5442, back 7304 / 831 (sign: see "
                 "docs/IDENTIFY.md) / 0.2 / 8452 / 3580.\n\n"
                 "| mat | flexion | contact | mp | front somersault | back somersault | handspring | Tsukahara |\n"
                 "|---|---|---|---|---|---|---|---|\n");
    for (k = 0; k < r->n_comb; ++k) {
        const id_comb *c = &r->comb[k];
        fprintf(out, "| %s | %s | %s | %s |", id_mat_names[c->readings.mat], id_flex_names[c->readings.flex],
                id_contact_names[c->readings.contact], id_mp_names[c->readings.mp]);
        for (t = 0; t < ID_N_TRIALS; ++t) {
            const id_outcome *o = &c->fit[t];
            if (!r->use[t]) {
                fprintf(out, " - |");
                continue;
            }
            fprintf(out, " %.0f / %+.0f / %+.2f / %.0f / %.0f |", o->q[IDQ_VGRF], o->q[IDQ_HGRF], o->q[IDQ_VY],
                    o->q[IDQ_JRF_K], o->q[IDQ_EXT_K]);
        }
        fprintf(out, "\n");
    }
    fprintf(out, "\n");
}

void id_report_md_body(FILE *out, const id_report *r)
{
    write_readings(out);
    write_bounds_and_fit(out, r);
    write_balance(out, r);
    id_report_table_md(out, r);
}

void id_report_md(FILE *out, const id_report *r)
{
    fprintf(out, "# landing identify — readings and the lost touchdown quantities (model 3)\n\n");
    id_report_md_body(out, r);
}

int id_report_csv(const char *path, const id_report *r)
{
    FILE *f = fopen(path, "w");
    int k, t, td, i;
    if (f == NULL) {
        perror(path);
        return -1;
    }
    fprintf(f, "mat,flexion,contact,mp,touchdown,trial,quantity,thesis,tolerance,ours,error_tol,within\n");
    for (k = 0; k < r->n_comb; ++k) {
        const id_comb *c = &r->comb[k];
        for (td = 0; td < 2; ++td) {
            for (t = 0; t < ID_N_TRIALS; ++t) {
                const id_outcome *o = td == 0 ? &c->estimate[t] : &c->fit[t];
                const id_trial *tr = &r->trials[t];
                if (!r->use[t]) continue;
                for (i = 0; i < ID_NQ; ++i) {
                    fprintf(f, "%s,%s,%s,%s,%s,%s,%s,", id_mat_names[c->readings.mat], id_flex_names[c->readings.flex],
                            id_contact_names[c->readings.contact], id_mp_names[c->readings.mp],
                            td == 0 ? "estimate" : "identified", tr->name, id_q_names[i]);
                    if (tr->tgt.has[i]) {
                        fprintf(f, "%.6g,%.6g,%.6g,%.4f,%s\n", tr->tgt.v[i], tr->tgt.tol[i], o->q[i], o->e[i],
                                o->pass[i] ? "yes" : "no");
                    } else {
                        fprintf(f, ",,%.6g,,\n", o->q[i]);
                    }
                }
            }
        }
    }
    if (fclose(f) != 0) {
        perror(path);
        return -1;
    }
    return 0;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    long n;
    char *buf;
    if (f == NULL) return NULL;
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return NULL;
    }
    buf = malloc((size_t)n + 1);
    if (buf != NULL && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    if (buf != NULL) buf[n] = '\0';
    fclose(f);
    return buf;
}

int id_write_trials(const char *root, const id_report *r, FILE *log)
{
    int t, i;
    char rs[128];
    id_readings_str(&r->readings, rs, sizeof rs);
    for (t = 0; t < ID_N_TRIALS; ++t) {
        char path[600], tmp[620];
        char *text, *line, *next;
        FILE *f;
        int in_td = 0, found[ID_NX] = { 0, 0, 0 };
        const id_outcome *o = &r->fit[t]->best;
        snprintf(path, sizeof path, "%s/data/trials/%s.ini", root, r->trials[t].name);
        snprintf(tmp, sizeof tmp, "%s.tmp", path);
        text = slurp(path);
        if (text == NULL) {
            fprintf(log, "landing identify: cannot read %s\n", path);
            return -1;
        }
        f = fopen(tmp, "w");
        if (f == NULL) {
            fprintf(log, "landing identify: cannot write %s\n", tmp);
            free(text);
            return -1;
        }
        for (line = text; line != NULL && *line != '\0'; line = next) {
            int replaced = 0;
            char *nl = strchr(line, '\n');
            next = nl != NULL ? nl + 1 : NULL;
            if (nl != NULL) {
                *nl = '\0'; /* empty lines are kept: every line is written back */
            }
            if (line[0] == '[') {
                in_td = strncmp(line, "[touchdown]", 11) == 0;
            }
            for (i = 0; in_td && i < ID_NX; ++i) {
                size_t n = strlen(x_name[i]);
                if (strncmp(line, x_name[i], n) == 0 && (line[n] == ' ' || line[n] == '=')) {
                    static const char *const what[ID_NX] = { "orients Table 4.19's posture (Figure 4.28 is lost)",
                                                             "+ = rotating forward; not in the text",
                                                             "not measured (Table 4.20)" };
                    fprintf(f, "%s = %.*f ; identified (landing identify --write, issue 12; %s; objective %.2f, %d of "
                               "%d within tolerance; %ld evaluations): %s; host/reproduce/identify.c, docs/IDENTIFY.md\n",
                            x_name[i], id_x_decimals(i), o->x[i], rs, o->objective, o->n_pass, o->n_accepted, r->evals,
                            what[i]);
                    found[i] = replaced = 1;
                }
            }
            if (!replaced) {
                fprintf(f, "%s\n", line);
            }
        }
        free(text);
        if (fclose(f) != 0) {
            fprintf(log, "landing identify: error writing %s\n", tmp);
            return -1;
        }
        for (i = 0; i < ID_NX; ++i) {
            if (!found[i]) {
                fprintf(log, "landing identify: %s has no [touchdown] %s line to replace\n", path, x_name[i]);
                remove(tmp);
                return -1;
            }
        }
        if (rename(tmp, path) != 0) {
            fprintf(log, "landing identify: cannot replace %s\n", path);
            return -1;
        }
        fprintf(log, "landing identify: wrote %s\n", path);
    }
    return 0;
}
