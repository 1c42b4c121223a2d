/*
 * sizes.c — `landing diagnose --effect-sizes`: how big each effect of
 * the library is, against the noise floor, at the ends and middle of its
 * self-test range, on the four vault landings (noise-free: the truth's own
 * simulation stands in for the recording). This is how the self-test
 * ranges were chosen: the part of each physical range where the effect is
 * larger than the floor times the materiality factor.
 */
#include "sizes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model_spec.h"

static const char *const skills[4] = { "back-somersault", "front-somersault", "handspring", "tsukahara" };

/* a noise-free "recording" of a simulated landing */
static void trial_from_record(trial_data *t, const sim_record *r, const gm_spec_touchdown *td, const char *name)
{
    int k;
    memset(t, 0, sizeof *t);
    t->kind = EFFECT_LANDING;
    snprintf(t->name, sizeof t->name, "%s", name);
    t->td = *td;
    t->plate_y_facing = 1;
    t->sigma_angle_deg = 1.0;
    t->sigma_rate_dps = 20.0;
    t->sigma_velocity_mps = 0.05;
    t->sigma_position_m = 0.005;
    for (k = 0; k < TRIAL_MAX_SAMPLES; ++k) {
        double tt = 1e-3 * k;
        double x = tt / r->dt_s;
        int i = (int)floor(x);
        double f = x - i;
        if (i >= r->n - 1) {
            break;
        }
        t->t_s[k] = tt;
        t->fz_n[k] = r->fz_n[i] + f * (r->fz_n[i + 1] - r->fz_n[i]);
        t->fy_n[k] = r->fy_n[i] + f * (r->fy_n[i + 1] - r->fy_n[i]);
        t->mmp_nm[k] = r->mfz_nm[i] + f * (r->mfz_nm[i + 1] - r->mfz_nm[i]);
        t->valid[k] = 1;
        t->n = k + 1;
    }
}

int diag_effect_sizes(FILE *out, double materiality, int threads)
{
    static trial_data data[4];
    static diag_trial trials[4];
    sim_record *rec = malloc(sizeof *rec);
    int e;
    int v;
    int s;
    if (rec == NULL) {
        return -1;
    }
    fprintf(out, "Effect sizes against the noise floor (base: model 3, wobbling masses locked; 0.1 s; noise-free).\n"
                 "Each cell: the base model's gap to the trial with the effect hidden, / the floor; '*' marks gaps\n"
                 "below %.1f x the floor (within noise: not identifiable there).\n\n", materiality);
    fprintf(out, "| effect | parameters | back-somersault | front-somersault | handspring | tsukahara |\n");
    fprintf(out, "|---|---|---:|---:|---:|---:|\n");
    for (e = 0; e < effect_count; ++e) {
        const effect_def *d = effect_table[e];
        int nv = d->n_variants > 0 ? d->n_variants : 1;
        if (!(d->kinds & EFFECT_LANDING)) {
            continue;
        }
        for (v = 0; v < nv; ++v) {
            int lvl;
            for (lvl = 0; lvl < 3; ++lvl) {
                double p[EFFECT_MAX_PARAMS] = { 0.0, 0.0, 0.0 };
                char id[64];
                int k;
                for (k = 0; k < d->n_params; ++k) {
                    const effect_param *q = &d->param[k];
                    double f = lvl / 2.0;
                    p[k] = q->log_scale ? q->hidden_lo * pow(q->hidden_hi / q->hidden_lo, f)
                                        : q->hidden_lo + (q->hidden_hi - q->hidden_lo) * f;
                }
                effect_id(id, sizeof id, d, v);
                fprintf(out, "| %s | ", id);
                for (k = 0; k < d->n_params; ++k) {
                    fprintf(out, "%s%.3g", k ? ", " : "", p[k]);
                }
                fprintf(out, " |");
                for (s = 0; s < 4; ++s) {
                    model_spec spec;
                    trial_model truth;
                    diag_gap g;
                    model_spec_default_landing(&spec, skills[s], 3);
                    spec.wobble = 0;
                    model_spec_build(&spec, &truth);
                    {
                        trial_model base = truth;
                        trial_model_add(&truth, d, v, p);
                        trial_model_run(&truth, rec);
                        trial_from_record(&data[s], rec, &truth.gm.td, skills[s]);
                        diag_trial_prepare(&trials[s], &data[s], &base, 0.0);
                    }
                    diag_floors(&trials[s], 1, threads);
                    diag_eval_uses(&trials[s], NULL, 0, &g, rec);
                    fprintf(out, " %.1f / %.1f%s |", g.combined, trials[s].floor,
                            g.combined < materiality * trials[s].floor ? " *" : "");
                }
                fprintf(out, "\n");
            }
        }
    }
    free(rec);
    return 0;
}
