/*
 * findings.c — the thesis's five key findings (issue 5 item 5),
 * each judged on our results with the numbers that decide it. A finding
 * we do not reproduce is reported as "no": that is a result.
 *
 * Rules (stated here so they can be argued with):
 *  (a) S1 raises bone torques: shank + thigh peak torque of the S1 landing
 *      above the evaluated landing's — yes in both skills, partly in one.
 *  (b) S2 lowers the GRF too: S2's peak VGRF below the evaluation's —
 *      yes in both skills, partly in one.
 *  (c) +20 % mat damping lowers peak GRF slightly: every damping +20 %,
 *      nothing else changed (front somersault): peak VGRF falls by less
 *      than 5 % — yes; falls by more — partly; does not fall — no.
 *  (d) more damping raises the initial foot–mat force (1253 → 2580 N): the
 *      +1000 %-bounds optimum vs the evaluation, peak foot–mat force over
 *      the first 10 ms — yes if it rises by ≥ 20 %, partly if it rises
 *      less, no otherwise.
 *  (e) JRFs roughly constant across skills except the Tsukahara (≈ 30 %
 *      higher, §7.2): model 3 peaks at ankle, knee and hip — yes if the
 *      Tsukahara has the highest peak at 2 or more of the 3 joints AND its
 *      excess over the other skills' mean, averaged over the joints, is
 *      ≥ 15 %; partly if one of the two holds; no if neither. (The rule is
 *      set so that the thesis's own Table 5.6 passes it: highest at ankle
 *      and hip, mean excess +35 %; a rule on the other skills' spread
 *      would fail the thesis itself, whose knee peaks differ by 47 %.)
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "repro.h"
#include "core/mat.h"

static double bone_sum(const landing_eval *le)
{
    return le->sum.v[GQ_PEAK_SHANK_T] + le->sum.v[GQ_PEAK_THIGH_T];
}

static const char *count_verdict(int n, int of)
{
    return n == of ? "yes" : n > 0 ? "partly" : "no";
}

static void set(repro_finding *f, const char *id, const char *text, const char *thesis)
{
    snprintf(f->id, sizeof f->id, "%s", id);
    snprintf(f->text, sizeof f->text, "%s", text);
    snprintf(f->thesis, sizeof f->thesis, "%s", thesis);
}

/* (a): S1 against the evaluation, shank + thigh peak torque, both skills */
static void finding_a(const repro_state *st, repro_finding *f)
{
    const repro_ch6 *c = &st->ch6;
    int k, n = 0;
    size_t used = 0;
    set(f, "a", "minimising GRF (S1) raises bone torques",
        "shank+thigh 643 -> 821 N m (front), 608 -> 673 N m (back); Tables 6.1, 6.2");
    for (k = 0; k < REPRO_CH6_SKILLS; ++k) {
        const landing_eval *ev = &st->eval[2][repro_ch6_trial[k]].best;
        double b0 = bone_sum(ev), b1 = bone_sum(&c->s1[k].best);
        n += b1 > b0;
        used += (size_t)snprintf(f->ours + used, sizeof f->ours - used,
                                 "%sshank+thigh %.0f -> %.0f N m, VGRF+HGRF %.0f -> %.0f N, S1 with penalties %.0f -> "
                                 "%.0f N (%s)",
                                 k ? "; " : "", b0, b1, fabs(ev->sum.v[GQ_PEAK_VGRF]) + fabs(ev->sum.v[GQ_PEAK_HGRF]),
                                 fabs(c->s1[k].best.sum.v[GQ_PEAK_VGRF]) + fabs(c->s1[k].best.sum.v[GQ_PEAK_HGRF]),
                                 ev->s1_n, c->s1[k].best.s1_n, k == 0 ? "front" : "back");
    }
    f->reproduced = count_verdict(n, REPRO_CH6_SKILLS);
}

/* (b): S2 against the evaluation, peak VGRF, both skills */
static void finding_b(const repro_state *st, repro_finding *f)
{
    const repro_ch6 *c = &st->ch6;
    int k, n = 0;
    size_t used = 0;
    set(f, "b", "minimising bone torque (S2) lowers GRF too",
        "peak VGRF 7725 -> 6582 N (front), 7304 -> 6667 N (back); Tables 6.1, 6.2");
    for (k = 0; k < REPRO_CH6_SKILLS; ++k) {
        const landing_eval *ev = &st->eval[2][repro_ch6_trial[k]].best;
        double v0 = ev->sum.v[GQ_PEAK_VGRF], v1 = c->s2[k].best.sum.v[GQ_PEAK_VGRF];
        n += v1 < v0;
        used += (size_t)snprintf(f->ours + used, sizeof f->ours - used,
                                 "%speak VGRF %.0f -> %.0f N, shank+thigh %.0f -> %.0f N m, S2 with penalties %.0f -> "
                                 "%.0f N m (%s)",
                                 k ? "; " : "", v0, v1, bone_sum(ev), bone_sum(&c->s2[k].best), ev->s2_nm,
                                 c->s2[k].best.s2_nm, k == 0 ? "front" : "back");
    }
    f->reproduced = count_verdict(n, REPRO_CH6_SKILLS);
}

/* (c): every damping +20 %, front somersault, and how many of the S1 mat optimum's dampings sit at the bound */
static void finding_c(const repro_state *st, repro_finding *f)
{
    const repro_ch6 *c = &st->ch6;
    const landing_eval *ev = &st->eval[2][repro_ch6_trial[0]].best;
    double d = repro_pct_diff(c->damp20_front.sum.v[GQ_PEAK_VGRF], ev->sum.v[GQ_PEAK_VGRF]);
    int at_bound = 0;
    int i;
    set(f, "c", "+20 % mat damping lowers peak GRF slightly",
        "peak VGRF 7725 -> 7642 N (-1.1 %), front somersault, Table 6.3; damping at its upper bounds");
    for (i = 1; i < 6; i += 2) {
        const fit_param *p = &c->mat20[0].space.p[i];
        at_bound += fabs(c->mat20[0].x[i] - p->upper) <= 1e-3 * p->upper;
    }
    snprintf(f->ours, sizeof f->ours,
             "every damping +20 %%: peak VGRF %.0f -> %.0f N (%+.2f %%); the S1 mat optimum has %d of 3 dampings "
             "at the upper bound, peak VGRF %.0f N",
             ev->sum.v[GQ_PEAK_VGRF], c->damp20_front.sum.v[GQ_PEAK_VGRF], d, at_bound,
             c->mat20[0].best.sum.v[GQ_PEAK_VGRF]);
    f->reproduced = !(d < 0.0) ? "no" : d > -5.0 ? "yes" : "partly";
}

/* (d): the initial foot-mat force at the +1000 % optimum against the evaluation */
static void finding_d(const repro_state *st, repro_finding *f)
{
    const repro_ch6 *c = &st->ch6;
    double i0 = c->mat1000.start.initial_foot_mat_n, i1 = c->mat1000.best.initial_foot_mat_n;
    double d = repro_pct_diff(i1, i0);
    int ns = c->mat1000.base.mat.n_springs; /* 0 when the +1000 % fit did not run */
    int kv = ns > 0 && c->mat1000.base.mat.law[ns - 1] == MAT_LAW_KELVIN_VOIGT;
    set(f, "d", "more damping raises the initial foot-mat force", "1253 -> 2580 N (+106 %), section 6.4");
    snprintf(f->ours, sizeof f->ours,
             "peak foot-mat force over the first %.0f ms: %.0f -> %.0f N (%+.1f %%) at the +1000 %% optimum; "
             "%.0f N with every damping x11 (%s)",
             1000.0 * LE_INITIAL_WINDOW_S, i0, i1, d, c->damp1000_front.initial_foot_mat_n,
             kv ? "the Kelvin-Voigt mat of section 3.2.5: its damper r dz/dt acts from the first contact"
                : "the damping term r z dz/dt of the Hunt-Crossley law is zero at first contact, so damping can "
                  "raise only the later part of the initial force");
    f->reproduced = d >= 20.0 ? "yes" : d > 0.0 ? "partly" : "no";
}

/* (e): model 3's peak JRFs, the other skills' spread and the Tsukahara's excess over their mean */
static void finding_e(const repro_state *st, repro_finding *f)
{
    double spread = 0.0, excess = 0.0;
    int highest = 0;
    int j, t;
    char per[3][48];
    set(f, "e", "joint reaction forces roughly constant across skills except the Tsukahara",
        "other skills' spread 11 % / 47 % / 46 % (ankle/knee/hip), Tsukahara +40 % / +20 % / +46 %; about 30 % (7.2 Q1)");
    for (j = 0; j < 3; ++j) {
        double lo = INFINITY, hi = 0.0, sum = 0.0;
        double ts = st->eval[2][3].best.sum.v[GQ_PEAK_ANKLE_JRF + j];
        for (t = 0; t < 3; ++t) {
            double v = st->eval[2][t].best.sum.v[GQ_PEAK_ANKLE_JRF + j];
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
            sum += v;
        }
        spread += (hi / lo - 1.0) * 100.0 / 3.0;
        highest += ts > hi;
        excess += (ts / (sum / 3.0) - 1.0) * 100.0 / 3.0;
        snprintf(per[j], sizeof per[j], "%.0f %% / %+.0f %%", (hi / lo - 1.0) * 100.0, (ts / (sum / 3.0) - 1.0) * 100.0);
    }
    snprintf(f->ours, sizeof f->ours,
             "spread of the other skills / Tsukahara excess over their mean: ankle %s, knee %s, hip %s; mean "
             "spread %.0f %%, mean excess %+.0f %%; Tsukahara highest at %d of 3 joints",
             per[0], per[1], per[2], spread, excess, highest);
    f->reproduced = (highest >= 2 && excess >= 15.0) ? "yes" : (highest >= 2 || excess >= 15.0) ? "partly" : "no";
}

void repro_findings(repro_state *st)
{
    finding_a(st, &st->findings[0]);
    finding_b(st, &st->findings[1]);
    finding_c(st, &st->findings[2]);
    finding_d(st, &st->findings[3]);
    finding_e(st, &st->findings[4]);
}

static void csv_field(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; ++s) {
        if (*s == '"') {
            fputc('"', f);
        }
        fputc(*s, f);
    }
    fputc('"', f);
}

int repro_write_findings_csv(const char *path, const repro_state *st)
{
    FILE *f = fopen(path, "w");
    int i;
    if (f == NULL) {
        return -1;
    }
    fprintf(f, "finding,thesis,ours,reproduced\n");
    for (i = 0; i < REPRO_N_FINDINGS; ++i) {
        char name[200];
        snprintf(name, sizeof name, "(%s) %s", st->findings[i].id, st->findings[i].text);
        csv_field(f, name);
        fputc(',', f);
        csv_field(f, st->findings[i].thesis);
        fputc(',', f);
        csv_field(f, st->findings[i].ours);
        fprintf(f, ",%s\n", st->findings[i].reproduced);
    }
    return fclose(f) == 0 ? 0 : -1;
}

void repro_write_findings_md(FILE *md, const repro_state *st)
{
    int i;
    fprintf(md, "## Key findings\n\n| finding | thesis | ours | reproduced |\n|---|---|---|---|\n");
    for (i = 0; i < REPRO_N_FINDINGS; ++i) {
        const repro_finding *f = &st->findings[i];
        fprintf(md, "| (%s) %s | %s | %s | **%s** |\n", f->id, f->text, f->thesis, f->ours, f->reproduced);
    }
    fprintf(md, "\nHow each verdict is decided is written at the top of host/reproduce/findings.c.\n\n");
}
