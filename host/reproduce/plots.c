/*
 * plots.c — the SVG figures of `reproduce`, drawn with host/plot/svg.h
 * from the time histories the optimisations kept (fixed-point runs).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "repro.h"
#include "host/plot/svg.h"

enum { CH_VGRF, CH_HGRF, CH_ANKLE, CH_KNEE, CH_HIP, CH_SHOULDER, CH_TRUNK, CH_JRF_A, CH_JRF_K, CH_JRF_H,
       CH_SHANK_T, CH_THIGH_T, CH_FOOT_MAT, CH_ACT0 /* + muscle */ };

static double channel(const gm_sample *s, int ch)
{
    switch (ch) {
    case CH_VGRF: return s->grf_vert_n;
    case CH_HGRF: return s->grf_horiz_n;
    case CH_ANKLE: return s->joint_deg[0];
    case CH_KNEE: return s->joint_deg[1];
    case CH_HIP: return s->joint_deg[2];
    case CH_SHOULDER: return s->joint_deg[3];
    case CH_TRUNK: return s->trunk_deg;
    case CH_JRF_A: return s->jrf_n[0];
    case CH_JRF_K: return s->jrf_n[1];
    case CH_JRF_H: return s->jrf_n[2];
    case CH_SHANK_T: return s->bone_torque_nm[0];
    case CH_THIGH_T: return s->bone_torque_nm[1];
    case CH_FOOT_MAT: return s->foot_mat_force_n;
    default: return s->activation[(ch - CH_ACT0) & 7];
    }
}

#define MAX_LINES 12

typedef struct plot_buf {
    double t[MAX_LINES][REPRO_TRACE_CAP];
    double y[MAX_LINES][REPRO_TRACE_CAP];
    svg_series s[MAX_LINES];
    char label[MAX_LINES][96];
    int n;
} plot_buf;

static void add_line(plot_buf *b, const landing_trace *tr, int ch, const char *label, int slot, svg_dash dash)
{
    int i;
    if (b->n >= MAX_LINES || tr == NULL || tr->s == NULL) {
        return;
    }
    for (i = 0; i < tr->n; ++i) {
        b->t[b->n][i] = tr->s[i].time_s;
        b->y[b->n][i] = channel(&tr->s[i], ch);
    }
    snprintf(b->label[b->n], sizeof b->label[b->n], "%s", label);
    b->s[b->n].label = b->label[b->n];
    b->s[b->n].x = b->t[b->n];
    b->s[b->n].y = b->y[b->n];
    b->s[b->n].n = tr->n;
    b->s[b->n].color = NULL;
    b->s[b->n].palette_slot = slot;
    b->s[b->n].dash = dash;
    b->n++;
}

static int write_plot(const repro_state *st, FILE *md, const char *file, const char *title, const char *y_label,
                      const plot_buf *b, const svg_markers *mk, int n_mk, const char *caption)
{
    char path[1024];
    svg_line_plot p;
    FILE *f;
    int rc;
    snprintf(path, sizeof path, "%s/%s", st->o.out_dir, file);
    f = fopen(path, "w");
    if (f == NULL) {
        return 0;
    }
    memset(&p, 0, sizeof p);
    p.title = title;
    p.x_label = "time from touchdown (s)";
    p.y_label = y_label;
    p.series = b->s;
    p.n_series = b->n;
    p.markers = mk;
    p.n_markers = n_mk;
    rc = svg_line_plot_write(f, &p);
    if (fclose(f) != 0 || rc != 0) {
        return 0;
    }
    fprintf(md, "![%s](%s)\n\n*%s*\n\n", title, file, caption);
    return 1;
}

static plot_buf pb; /* large: one at a time, never concurrently */

/* file stems and joint names shared by the figures below */
static const char *const trial_file[REPRO_N_TRIALS] = { "back", "front", "handspring", "tsukahara" };
static const char *const joint_name[4] = { "ankle", "knee", "hip", "shoulder" };

/* GRF, every skill, model 3, with the measured peaks */
static int plot_grf_model3(const repro_state *st, FILE *md)
{
    int written = 0;
    int ti, k;
    for (k = 0; k < 2; ++k) {
        double mx[REPRO_N_TRIALS], my[REPRO_N_TRIALS];
        svg_markers mk;
        memset(&pb, 0, sizeof pb);
        for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
            const repro_fit *f = &st->eval[2][ti];
            add_line(&pb, &f->best_trace, k ? CH_HGRF : CH_VGRF, repro_trial_labels[ti], ti + 1, SVG_DASH_SOLID);
            mx[ti] = f->refs.measured.v[k ? GQ_TIME_PEAK_HGRF : GQ_TIME_PEAK_VGRF];
            my[ti] = f->refs.measured.v[k ? GQ_PEAK_HGRF : GQ_PEAK_VGRF];
        }
        memset(&mk, 0, sizeof mk);
        mk.label = "measured peak (Table 4.21)";
        mk.x = mx;
        mk.y = my;
        mk.n = REPRO_N_TRIALS;
        written += write_plot(st, md, k ? "hgrf_model3.svg" : "vgrf_model3.svg",
                              k ? "Horizontal GRF, model 3, fitted landings" : "Vertical GRF, model 3, fitted landings",
                              k ? "horizontal GRF (N, - = braking)" : "vertical GRF (N)", &pb, &mk, 1,
                              "Lines: our fitted landings (fixed point). Symbols: the measured peaks and their times.");
    }
    return written;
}

/* GRF per model, front somersault */
static int plot_vgrf_models_front(const repro_state *st, FILE *md)
{
    int mi;
    memset(&pb, 0, sizeof pb);
    for (mi = 0; mi < REPRO_N_MODELS; ++mi) {
        char l[64];
        snprintf(l, sizeof l, "model %d", mi + 1);
        add_line(&pb, &st->eval[mi][1].best_trace, CH_VGRF, l, mi + 1, SVG_DASH_SOLID);
        snprintf(l, sizeof l, "model %d at Appendix K", mi + 1);
        add_line(&pb, &st->eval[mi][1].start_trace, CH_VGRF, l, mi + 1, SVG_DASH_DOTTED);
    }
    return write_plot(st, md, "vgrf_models_front.svg", "Vertical GRF, front somersault, models 1-3",
                      "vertical GRF (N)", &pb, NULL, 0,
                      "Solid: fitted; dotted: driven by Appendix K's activations before fitting.");
}

/* joint angles per skill, model 3 */
static int plot_angles(const repro_state *st, FILE *md)
{
    int written = 0;
    int ti, j;
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        char file[64], title[96];
        memset(&pb, 0, sizeof pb);
        for (j = 0; j < 4; ++j) {
            add_line(&pb, &st->eval[2][ti].best_trace, CH_ANKLE + j, joint_name[j], j + 1, SVG_DASH_SOLID);
        }
        add_line(&pb, &st->eval[2][ti].best_trace, CH_TRUNK, "trunk (from the vertical)", 5, SVG_DASH_DASHED);
        snprintf(file, sizeof file, "angles_%s.svg", trial_file[ti]);
        snprintf(title, sizeof title, "Joint angles, %s, model 3 (fitted)", repro_trial_labels[ti]);
        written += write_plot(st, md, file, title, "angle (deg)", &pb, NULL, 0,
                              "Joint angles as the thesis defines them (180 = straight); the measured histories are lost.");
    }
    return written;
}

/* activations: evaluation, S1, S2, front somersault */
static int plot_activations(const repro_state *st, FILE *md)
{
    int written = 0;
    int j, k;
    for (k = 0; k < REPRO_CH6_SKILLS; ++k) {
        char file[64], title[96];
        memset(&pb, 0, sizeof pb);
        for (j = 0; j < 3; ++j) {
            char l[64];
            snprintf(l, sizeof l, "%s ext, evaluation", joint_name[j]);
            add_line(&pb, &st->eval[2][repro_ch6_trial[k]].best_trace, CH_ACT0 + 2 * j, l, j + 1, SVG_DASH_SOLID);
            snprintf(l, sizeof l, "%s ext, S1", joint_name[j]);
            add_line(&pb, &st->ch6.s1[k].best_trace, CH_ACT0 + 2 * j, l, j + 1, SVG_DASH_DASHED);
            snprintf(l, sizeof l, "%s ext, S2", joint_name[j]);
            add_line(&pb, &st->ch6.s2[k].best_trace, CH_ACT0 + 2 * j, l, j + 1, SVG_DASH_DOTTED);
        }
        snprintf(file, sizeof file, "activations_%s.svg", k ? "back" : "front");
        snprintf(title, sizeof title, "Extensor activations, %s: evaluation and optimised strategies",
                 k ? "back somersault" : "front somersault");
        written += write_plot(st, md, file, title, "activation (0-2 scale)", &pb, NULL, 0,
                              "cf. Figures 6.2 and 6.7.");
    }
    return written;
}

/* joint reaction forces, models 1 and 3, front somersault (cf. Figure 5.19) */
static int plot_jrf_front(const repro_state *st, FILE *md)
{
    int j;
    memset(&pb, 0, sizeof pb);
    for (j = 0; j < 3; ++j) {
        char l[64];
        snprintf(l, sizeof l, "%s, model 3", joint_name[j]);
        add_line(&pb, &st->eval[2][1].best_trace, CH_JRF_A + j, l, j + 1, SVG_DASH_SOLID);
        snprintf(l, sizeof l, "%s, model 1", joint_name[j]);
        add_line(&pb, &st->eval[0][1].best_trace, CH_JRF_A + j, l, j + 1, SVG_DASH_DASHED);
    }
    return write_plot(st, md, "jrf_front.svg", "Joint reaction forces, front somersault, models 1 and 3",
                      "joint reaction force (N)", &pb, NULL, 0, "cf. Figure 5.19.");
}

/* bone torques: evaluation, S1, S2 */
static int plot_bone_torques(const repro_state *st, FILE *md)
{
    int written = 0;
    int k;
    for (k = 0; k < REPRO_CH6_SKILLS; ++k) {
        char file[64], title[96];
        memset(&pb, 0, sizeof pb);
        add_line(&pb, &st->eval[2][repro_ch6_trial[k]].best_trace, CH_SHANK_T, "shank, evaluation", 1, SVG_DASH_SOLID);
        add_line(&pb, &st->ch6.s1[k].best_trace, CH_SHANK_T, "shank, S1 (GRF)", 1, SVG_DASH_DASHED);
        add_line(&pb, &st->ch6.s2[k].best_trace, CH_SHANK_T, "shank, S2 (bone)", 1, SVG_DASH_DOTTED);
        add_line(&pb, &st->eval[2][repro_ch6_trial[k]].best_trace, CH_THIGH_T, "thigh, evaluation", 2, SVG_DASH_SOLID);
        add_line(&pb, &st->ch6.s1[k].best_trace, CH_THIGH_T, "thigh, S1 (GRF)", 2, SVG_DASH_DASHED);
        add_line(&pb, &st->ch6.s2[k].best_trace, CH_THIGH_T, "thigh, S2 (bone)", 2, SVG_DASH_DOTTED);
        snprintf(file, sizeof file, "bone_torque_%s.svg", k ? "back" : "front");
        snprintf(title, sizeof title, "Mid-bone bending torques, %s", k ? "back somersault" : "front somersault");
        written += write_plot(st, md, file, title, "bending torque (N m)", &pb, NULL, 0, "cf. Figures 6.4 and 6.9.");
    }
    return written;
}

/* mat optimisation, front somersault */
static int plot_mat_opt(const repro_state *st, FILE *md)
{
    int written = 0;
    int k;
    for (k = 0; k < 2; ++k) {
        memset(&pb, 0, sizeof pb);
        add_line(&pb, &st->eval[2][1].best_trace, k ? CH_FOOT_MAT : CH_VGRF, "evaluation mat", 1, SVG_DASH_SOLID);
        add_line(&pb, &st->ch6.mat20[0].best_trace, k ? CH_FOOT_MAT : CH_VGRF, "optimised, +-20 %", 2, SVG_DASH_SOLID);
        add_line(&pb, &st->ch6.mat1000.best_trace, k ? CH_FOOT_MAT : CH_VGRF, "optimised, damping up to +1000 %", 3,
                 SVG_DASH_SOLID);
        written += write_plot(st, md, k ? "mat_opt_foot_force.svg" : "mat_opt_vgrf.svg",
                              k ? "Force between the foot and the mat's top layer, front somersault"
                                : "Vertical GRF with the optimised mats, front somersault",
                              k ? "foot-mat force (N)" : "vertical GRF (N)", &pb, NULL, 0,
                              k ? "cf. Figures 6.13 and 6.19: the initial force rises with damping."
                                : "cf. Figures 6.11 and 6.17.");
    }
    return written;
}

/* Table 5.6 as bars */
static int plot_jrf_table_5_6(const repro_state *st, FILE *md)
{
    static const char *const groups[2] = { "thesis", "ours" };
    static const char *cats[12];
    static char catbuf[12][48];
    double vals[24];
    char path[1024];
    FILE *f;
    svg_bar_chart c;
    int ti, j;
    for (ti = 0; ti < REPRO_N_TRIALS; ++ti) {
        for (j = 0; j < 3; ++j) {
            int i = 3 * ti + j;
            const repro_fit *fi = &st->eval[2][ti];
            snprintf(catbuf[i], sizeof catbuf[i], "%s %s", trial_file[ti], joint_name[j]);
            cats[i] = catbuf[i];
            vals[2 * i] = fi->refs.thesis[3].has[GQ_PEAK_ANKLE_JRF + j] ? fi->refs.thesis[3].v[GQ_PEAK_ANKLE_JRF + j] : NAN;
            vals[2 * i + 1] = fi->best.sum.v[GQ_PEAK_ANKLE_JRF + j];
        }
    }
    memset(&c, 0, sizeof c);
    c.title = "Peak joint reaction forces, model 3 (Table 5.6)";
    c.y_label = "peak joint reaction force (N)";
    c.categories = cats;
    c.n_categories = 12;
    c.groups = groups;
    c.n_groups = 2;
    c.values = vals;
    c.show_values = 0;
    snprintf(path, sizeof path, "%s/jrf_table_5_6.svg", st->o.out_dir);
    f = fopen(path, "w");
    if (f != NULL) {
        int rc = svg_bar_chart_write(f, &c);
        if (fclose(f) == 0 && rc == 0) {
            fprintf(md, "![Table 5.6](jrf_table_5_6.svg)\n\n*Table 5.6 as bars.*\n\n");
            return 1;
        }
    }
    return 0;
}

int repro_write_plots(const repro_state *st, FILE *md)
{
    int written = 0;
    fprintf(md, "## Figures\n\n");
    written += plot_grf_model3(st, md);
    written += plot_vgrf_models_front(st, md);
    written += plot_angles(st, md);
    written += plot_activations(st, md);
    written += plot_jrf_front(st, md);
    written += plot_bone_torques(st, md);
    written += plot_mat_opt(st, md);
    written += plot_jrf_table_5_6(st, md);
    return written;
}
