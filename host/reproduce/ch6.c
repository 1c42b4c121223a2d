/*
 * ch6.c — Chapter 6 of the reproduction: the landing strategy
 * optimised with score one (S1, ground reaction forces) and score two (S2,
 * bone torques), and the mat optimised with S1 (§6.1–6.3), for the front
 * and back somersault with model 3, each starting from our evaluated
 * landing of that skill (Chapter 5), as the thesis started from its own.
 *
 *   strategy: the 24 activation parameters within Tables 5.1/5.2 (the
 *             touchdown stays as evaluated: the gymnast controls only the
 *             activations, §5.3)
 *   mat:      the three layers' stiffness ±20 % and damping ±20 % (§6.2),
 *             then damping −20 %…+1000 % (§6.3.5); activations as evaluated
 * Plus two direct runs that isolate the damping effect from the optimiser:
 * every damping +20 % and ×11 (= +1000 %), nothing else changed.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "host/model/data_src.h"
#include "host/opt/jobs.h"
#include "repro.h"
#include "core/mat.h"

enum { CH6_JOBS = 3 * REPRO_CH6_SKILLS + 1 };

static repro_fit *job_fit(repro_state *st, int job)
{
    /* mat1000 first: its +1000 % damping runs are the slowest to converge */
    if (job == 0) return &st->ch6.mat1000;
    job -= 1;
    if (job < REPRO_CH6_SKILLS) return &st->ch6.s1[job];
    job -= REPRO_CH6_SKILLS;
    if (job < REPRO_CH6_SKILLS) return &st->ch6.s2[job];
    return &st->ch6.mat20[job - REPRO_CH6_SKILLS];
}

typedef struct ch6_ctx {
    repro_state *st;
} ch6_ctx;

static void ch6_job(void *vctx, int job)
{
    ch6_ctx *c = vctx;
    repro_fit *f = job_fit(c->st, job);
    repro_fit_run(f);
    repro_progress(c->st, "chapter 6", f);
}

/* f = a fit of the evaluated landing `ev` with its own space */
static void setup(repro_fit *f, const repro_fit *ev, const char *what, repro_score score, long evals)
{
    memset(f, 0, sizeof *f);
    f->model = ev->model;
    f->trial = ev->trial;
    f->base = ev->best_spec;
    f->refs = ev->refs;
    f->score = score;
    f->max_evals = evals;
    snprintf(f->label, sizeof f->label, "%s: %s", ev->trial, what);
    fit_space_init(&f->space);
}

int repro_ch6_run(repro_state *st)
{
    fit_act_bounds b;
    ch6_ctx c;
    int k;
    if (fit_act_bounds_load(st->o.data_root, &b) != 0) {
        st->data_errors++;
        return -1;
    }
    for (k = 0; k < REPRO_CH6_SKILLS; ++k) {
        const repro_fit *ev = &st->eval[2][repro_ch6_trial[k]];
        setup(&st->ch6.s1[k], ev, "strategy, S1", REPRO_SCORE_S1, st->o.evals_strategy);
        fit_space_add_activation(&st->ch6.s1[k].space, &ev->best_spec, &b);
        setup(&st->ch6.s2[k], ev, "strategy, S2", REPRO_SCORE_S2, st->o.evals_strategy);
        fit_space_add_activation(&st->ch6.s2[k].space, &ev->best_spec, &b);
        setup(&st->ch6.mat20[k], ev, "mat +-20 %", REPRO_SCORE_S1_MAT, st->o.evals_mat);
        fit_space_add_mat(&st->ch6.mat20[k].space, &ev->best_spec, 20.0, 20.0, 20.0);
    }
    setup(&st->ch6.mat1000, &st->eval[2][repro_ch6_trial[0]], "mat, damping +1000 %", REPRO_SCORE_S1_MAT,
          st->o.evals_mat);
    fit_space_add_mat(&st->ch6.mat1000.space, &st->eval[2][repro_ch6_trial[0]].best_spec, 20.0, 20.0, 1000.0);
    c.st = st;
    jobs_run(CH6_JOBS, st->o.threads, ch6_job, &c);
    {
        /* the damping effect alone */
        const repro_fit *ev = &st->eval[2][repro_ch6_trial[0]];
        gm_spec s = ev->best_spec;
        int i;
        for (i = 0; i < s.mat.n_springs; ++i) s.mat.damping[i] = ev->best_spec.mat.damping[i] * 1.2;
        landing_run(&s, 0, &ev->refs, &st->ch6.damp20_front, NULL);
        for (i = 0; i < s.mat.n_springs; ++i) s.mat.damping[i] = ev->best_spec.mat.damping[i] * 11.0;
        landing_run(&s, 0, &ev->refs, &st->ch6.damp1000_front, NULL);
    }
    return 0;
}

/* ------------------------------------------------------------ writing --- */

typedef struct peak_row {
    const char *label;
    const char *key;
    int q;
    int absolute;
} peak_row;

static const peak_row peak_rows[] = {
    { "VGRF (N)", "vgrf_n", GQ_PEAK_VGRF, 1 },
    { "HGRF (N)", "hgrf_n", GQ_PEAK_HGRF, 1 },
    { "Ankle JRF (N)", "ankle_jrf_n", GQ_PEAK_ANKLE_JRF, 1 },
    { "Knee JRF (N)", "knee_jrf_n", GQ_PEAK_KNEE_JRF, 1 },
    { "Hip JRF (N)", "hip_jrf_n", GQ_PEAK_HIP_JRF, 1 },
    { "Shank torque (N m)", "shank_torque_nm", GQ_PEAK_SHANK_T, 1 },
    { "Thigh torque (N m)", "thigh_torque_nm", GQ_PEAK_THIGH_T, 1 },
    { "Ankle extensors (N)", "ankle_ext_force_n", GQ_PEAK_ANKLE_EXT_F, 1 },
    { "Knee extensors (N)", "knee_ext_force_n", GQ_PEAK_KNEE_EXT_F, 1 },
    { "Hip extensors (N)", "hip_ext_force_n", GQ_PEAK_HIP_EXT_F, 1 },
};

static double th(ini_doc *doc, const char *table, const char *col, const char *key)
{
    char k[96];
    double v = NAN;
    snprintf(k, sizeof k, "%s.%s", col, key);
    if (ini_find(doc, table, k) != NULL) {
        ini_get_number(doc, table, k, 1, -1e9, 1e9, &v);
    }
    return v;
}

static void pen_list(char *buf, size_t n, const double pen[8], int upto)
{
    int i;
    size_t used = 0;
    buf[0] = '\0';
    for (i = 0; i < upto; ++i) {
        if (pen[i] > 0.0 && used < n) {
            used += (size_t)snprintf(buf + used, n - used, "%spen%d %.3g", used ? ", " : "", i + 1, pen[i]);
        }
    }
    if (used == 0) {
        snprintf(buf, n, "none");
    }
}

static void write_strategy(FILE *md, ini_doc *doc, const repro_state *st, int k)
{
    const char *table = k == 0 ? "table.6.1" : "table.6.2";
    const repro_fit *ev = &st->eval[2][repro_ch6_trial[k]];
    const landing_eval *col[3] = { &ev->best, &st->ch6.s1[k].best, &st->ch6.s2[k].best };
    static const char *const cols[3] = { "evaluation", "s1", "s2" };
    size_t r;
    int c;
    char p[3][160];
    fprintf(md, "### Table 6.%d — Peak forces and torques, evaluation and optimised landing strategies, %s\n\n", k + 1,
            k == 0 ? "front somersault" : "back somersault");
    fprintf(md, "| peak | thesis evaluation | ours evaluation | thesis opt. (GRF, S1) | ours S1 | thesis opt. (bone, S2) | ours S2 |\n"
                "|---|---:|---:|---:|---:|---:|---:|\n");
    for (r = 0; r < sizeof peak_rows / sizeof peak_rows[0]; ++r) {
        fprintf(md, "| %s |", peak_rows[r].label);
        for (c = 0; c < 3; ++c) {
            char a[32], b[32];
            repro_fmt(a, sizeof a, th(doc, table, cols[c], peak_rows[r].key));
            repro_fmt(b, sizeof b, fabs(col[c]->sum.v[peak_rows[r].q]));
            fprintf(md, " %s | %s |", a, b);
        }
        fprintf(md, "\n");
    }
    for (c = 0; c < 3; ++c) {
        pen_list(p[c], sizeof p[c], col[c]->pen, 6);
    }
    fprintf(md, "| S1 score (N) | %s | %.0f | %s | %.0f | - | %.0f |\n",
            k == 0 ? "8625" : "-", col[0]->s1_n, k == 0 ? "7522" : "7450", col[1]->s1_n, col[2]->s1_n);
    fprintf(md, "| S2 score (N m) | %.0f | %.0f | - | %.0f | %.0f | %.0f |\n", th(doc, table, "evaluation", "s2_score_nm"),
            col[0]->s2_nm, col[1]->s2_nm, th(doc, table, "s2", "score_nm"), col[2]->s2_nm);
    fprintf(md, "| penalties (ours) |  | %s |  | %s |  | %s |\n\n", p[0], p[1], p[2]);
    fprintf(md, "Optimisations: S1 %ld evaluations (%s, %.1f s), S2 %ld evaluations (%s, %.1f s), from our evaluated "
                "landing; the thesis's values are its evaluation and optimisations with its model.\n\n",
            st->ch6.s1[k].res.evaluations, opt_stop_name(st->ch6.s1[k].res.stop), st->ch6.s1[k].wall_s,
            st->ch6.s2[k].res.evaluations, opt_stop_name(st->ch6.s2[k].res.stop), st->ch6.s2[k].wall_s);
}

static void write_mat(FILE *md, ini_doc *doc, const char *table, const char *eval_table, int number, const char *title,
                      const repro_fit *f)
{
    static const char *const layer_key[3] = { "top", "middle", "bottom" };
    int i;
    char pe[160], po[160];
    fprintf(md, "### Table 6.%d — %s\n\n", number, title);
    fprintf(md, "| parameter | thesis optimised | ours optimised | ours bounds | thesis evaluation | ours evaluation |\n"
                "|---|---:|---:|---|---:|---:|\n");
    pen_list(pe, sizeof pe, f->start.pen, 8);
    pen_list(po, sizeof po, f->best.pen, 8);
    {
        char a[32], b[32];
        repro_fmt(a, sizeof a, th(doc, table, "optimised", "score_n"));
        repro_fmt(b, sizeof b, th(doc, table, "evaluation", "score_n"));
        fprintf(md, "| score S1 with pen1-8 (N) | %s | %.0f | | %s | %.0f |\n", a, f->best.s1_mat_n, b, f->start.s1_mat_n);
        repro_fmt(a, sizeof a, th(doc, table, "optimised", "penalties"));
        repro_fmt(b, sizeof b, th(doc, table, "evaluation", "penalties"));
        fprintf(md, "| penalties | %s | %s | | %s | %s |\n", a, po, b, pe);
    }
    for (i = 0; i < 6; ++i) {
        const fit_param *p = &f->space.p[i];
        char key[64], a[32], b[32];
        int at_bound = fabs(f->x[i] - p->upper) <= 1e-3 * fabs(p->upper) || fabs(f->x[i] - p->lower) <= 1e-3 * fabs(p->lower);
        snprintf(key, sizeof key, "%s_%s", layer_key[i / 2], i % 2 ? "c" : "k_n_per_m");
        repro_fmt(a, sizeof a, th(doc, table, "optimised", key));
        repro_fmt(b, sizeof b, th(doc, table, "evaluation", key));
        fprintf(md, "| %s layer %s | %s | %.0f%s | %.0f … %.0f | %s | %.0f |\n", layer_key[i / 2],
                i % 2 ? "damping" : "stiffness (N/m)", a, f->x[i], at_bound ? " *" : "", p->lower, p->upper, b, p->x0);
    }
    {
        char a[32], b[32], c[32], d[32];
        repro_fmt(a, sizeof a, th(doc, table, "optimised", "vgrf_n"));
        repro_fmt(b, sizeof b, th(doc, eval_table, "evaluation", "vgrf_n"));
        fprintf(md, "| peak VGRF (N) | %s | %.0f | | %s | %.0f |\n", a, f->best.sum.v[GQ_PEAK_VGRF], b,
                f->start.sum.v[GQ_PEAK_VGRF]);
        repro_fmt(c, sizeof c, th(doc, table, "optimised", "max_mat_def_vert_m"));
        repro_fmt(d, sizeof d, th(doc, table, "evaluation", "max_mat_def_vert_m"));
        fprintf(md, "| peak vertical mat deformation (m) | %s | %.3f | | %s | %.3f |\n", c, f->best.sum.v[GQ_MAX_DEF_V], d,
                f->start.sum.v[GQ_MAX_DEF_V]);
    }
    fprintf(md, "| initial foot–mat force, first %.0f ms (N) | - | %.0f | | - | %.0f |\n", 1000.0 * LE_INITIAL_WINDOW_S,
            f->best.initial_foot_mat_n, f->start.initial_foot_mat_n);
    fprintf(md, "| peak shank / thigh torque (N m) | - | %.0f / %.0f | | - | %.0f / %.0f |\n\n",
            f->best.sum.v[GQ_PEAK_SHANK_T], f->best.sum.v[GQ_PEAK_THIGH_T], f->start.sum.v[GQ_PEAK_SHANK_T],
            f->start.sum.v[GQ_PEAK_THIGH_T]);
    fprintf(md, "\\* = at a bound. %ld evaluations (%s, %.1f s). Damping is the r of %s.\n\n",
            f->res.evaluations, opt_stop_name(f->res.stop), f->wall_s,
            f->base.mat.n_springs > 0 && f->base.mat.law[0] == MAT_LAW_KELVIN_VOIGT ? "F = k z + r ż (Kelvin–Voigt, section 3.2.5)"
                                                       : "F = k z + r z ż (Hunt–Crossley)");
}

void repro_write_ch6(FILE *md, const repro_state *st)
{
    ini_doc doc;
    const repro_fit *ev = &st->eval[2][repro_ch6_trial[0]];
    if (data_load(&doc, st->o.data_root, "data/thesis/ch5-ch6-tables.ini") != 0) {
        fprintf(md, "## Chapter 6 — not written: data/thesis/ch5-ch6-tables.ini has errors\n\n");
        ini_free(&doc);
        return;
    }
    fprintf(md, "## Chapter 6 — Optimising the landing strategy and the landing mat (model 3)\n\n");
    fprintf(md, "Seven optimisations, %.0f s in all, each from our evaluated landing of that skill.\n\n", st->ch6_wall_s);
    write_strategy(md, &doc, st, 0);
    write_strategy(md, &doc, st, 1);
    write_mat(md, &doc, "table.6.3", "table.6.1", 3, "Optimised landing mat parameters, front somersault (±20 %)", &st->ch6.mat20[0]);
    write_mat(md, &doc, "table.6.4", "table.6.2", 4, "Optimised landing mat parameters, back somersault (±20 %)", &st->ch6.mat20[1]);
    write_mat(md, &doc, "table.6.5", "table.6.1", 5,
              "Optimised landing mat parameters, front somersault (damping upper bounds +1000 %)", &st->ch6.mat1000);
    fprintf(md, "Damping alone (front somersault, our evaluated landing, nothing else changed): peak VGRF %.0f N → "
                "%.0f N with every damping +20 %% (%+.2f %%) and %.0f N with ×11 (%+.2f %%); initial foot–mat force "
                "%.0f N → %.0f N (+20 %%) and %.0f N (×11).\n\n",
            ev->best.sum.v[GQ_PEAK_VGRF], st->ch6.damp20_front.sum.v[GQ_PEAK_VGRF],
            repro_pct_diff(st->ch6.damp20_front.sum.v[GQ_PEAK_VGRF], ev->best.sum.v[GQ_PEAK_VGRF]),
            st->ch6.damp1000_front.sum.v[GQ_PEAK_VGRF],
            repro_pct_diff(st->ch6.damp1000_front.sum.v[GQ_PEAK_VGRF], ev->best.sum.v[GQ_PEAK_VGRF]),
            ev->best.initial_foot_mat_n, st->ch6.damp20_front.initial_foot_mat_n,
            st->ch6.damp1000_front.initial_foot_mat_n);
    ini_free(&doc);
}
