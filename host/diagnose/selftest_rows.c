/*
 * selftest_rows.c — the rows of the hidden-effect matrix and their cases
 * (selftest_int.h): the library's own forms (the regression check), or the
 * independent generator's (the headline matrix).
 */
#include "selftest_int.h"

#include <stdio.h>
#include <string.h>

#include "model_spec.h"

int st_row_expects_nothing(const st_row *r)
{
    return r->kind == ROW_NONE || r->kind == ROW_NONE_KIN || r->kind == ROW_THESIS_HEEL;
}

int st_row_is_single(const st_row *r)
{
    return r->kind == ROW_EFFECT || r->kind == ROW_ALT;
}

int st_row_is_input(const st_row *r)
{
    return r->kind == ROW_INPUT || r->kind == ROW_ALT_INPUT;
}

static st_row *new_row(st_row *rows, int *n, int kind, int cases)
{
    st_row *r;
    if (*n >= ST_MAX_ROWS) {
        return NULL;
    }
    r = &rows[(*n)++];
    memset(r, 0, sizeof *r);
    r->kind = kind;
    r->n_cases = cases;
    return r;
}

static int add_row(st_row *rows, int *n, int kind, const char *a, const char *b, int cases)
{
    st_row *r = new_row(rows, n, kind, cases);
    if (r == NULL) {
        return 0;
    }
    if ((a != NULL && !effect_parse_id(a, &r->def[0], &r->variant[0])) ||
        (b != NULL && !effect_parse_id(b, &r->def[1], &r->variant[1]))) {
        (*n)--;
        return 0;
    }
    r->n_hidden = (a != NULL) + (b != NULL);
    switch (kind) {
    case ROW_NONE: snprintf(r->name, sizeof r->name, "none"); break;
    case ROW_NONE_KIN: snprintf(r->name, sizeof r->name, "none:kinematic_error"); break;
    case ROW_PAIR: snprintf(r->name, sizeof r->name, "%s+%s", a, b); break;
    case ROW_THESIS_ANKLE: snprintf(r->name, sizeof r->name, "thesis:ankle_strength_138_vs_255"); break;
    case ROW_THESIS_HEEL: snprintf(r->name, sizeof r->name, "thesis:heel_pad_negligible"); break;
    default: snprintf(r->name, sizeof r->name, "%s", a); break;
    }
    if (a != NULL) {
        snprintf(r->expect, sizeof r->expect, "%s", a);
    }
    return 1;
}

static void mark_drop(st_row *rows, int n)
{
    char name[96];
    snprintf(name, sizeof name, "drop:%.80s", rows[n - 1].name);
    snprintf(rows[n - 1].name, sizeof rows[n - 1].name, "%s", name);
    rows[n - 1].drop = 1;
}

/* the library's effects that a landing can hide */
static void own_single_rows(st_row *rows, int *n, int per)
{
    int e;
    int v;
    for (e = 0; e < effect_count; ++e) {
        const effect_def *d = effect_table[e];
        int nv = d->n_variants > 0 ? d->n_variants : 1;
        if (!(d->kinds & EFFECT_LANDING) || (d->kinds & EFFECT_INPUT)) {
            continue;
        }
        for (v = 0; v < nv; ++v) {
            char id[64];
            /* hip strength: below the noise floor over the 0.1 s window
             * (see diagnose --effect-sizes): a candidate, not a row */
            if (d->n_variants > 0 && strcmp(d->variant[v], "hip") == 0) {
                continue;
            }
            effect_id(id, sizeof id, d, v);
            add_row(rows, n, ROW_EFFECT, id, NULL, per);
        }
    }
}

static void own_drop_rows(st_row *rows, int *n, int per)
{
    model_spec ds;
    trial_model dm;
    effect_base eb;
    int e;
    model_spec_default_drop(&ds, ST_DROP_BASE);
    if (model_spec_build(&ds, &dm) != 0) {
        return;
    }
    eb = trial_model_base(&dm);
    for (e = 0; e < effect_count; ++e) {
        const effect_def *d = effect_table[e];
        int nv = d->n_variants > 0 ? d->n_variants : 1;
        int v;
        for (v = 0; v < nv; ++v) {
            const char *why;
            char id[64];
            effect_id(id, sizeof id, d, v);
            if ((d->kinds & EFFECT_DROP) && !(d->kinds & EFFECT_INPUT) && effect_usable(d, v, &eb, &why) &&
                add_row(rows, n, ROW_EFFECT, id, NULL, per)) {
                mark_drop(rows, *n);
            }
        }
    }
    if (add_row(rows, n, ROW_NONE, NULL, NULL, per)) {
        mark_drop(rows, *n);
    }
}

static void own_rows(const diag_selftest_options *o, st_row *rows, int *n, int per)
{
    static const char *const pairs[5][2] = { { "strength:ankle", "shock_delay" }, { "tendon", "horiz_nonlin" },
                                             { "mat_mass", "emd" },               { "bone", "strength:knee" },
                                             { "wobble", "plate_lowpass:zero_phase" } };
    static const char *const inputs[] = { "td_velocity:vertical", "plate_gain:all",    "clock_offset:common",
                                          "plate_gain:vertical",  "td_velocity:scale", "plate_gain:cell_front" };
    int i;
    own_single_rows(rows, n, per);
    add_row(rows, n, ROW_NONE, NULL, NULL, 2 * per);
    /* nothing hidden, but the touchdown state each sidecar states carries
     * the kinematics' stated error: the realistic no-effect case */
    add_row(rows, n, ROW_NONE_KIN, NULL, NULL, per);
    for (i = 0; i < (o->full ? 5 : 2); ++i) {
        add_row(rows, n, ROW_PAIR, pairs[i][0], pairs[i][1], o->full ? (per + 1) / 2 : 1);
    }
    own_drop_rows(rows, n, per);
    add_row(rows, n, ROW_THESIS_ANKLE, NULL, NULL, o->full ? 3 : 1);
    add_row(rows, n, ROW_THESIS_HEEL, "heel_pad", NULL, o->full ? 3 : 1);
    /* misstated inputs hidden through the library's own input candidates
     * (last: the rows above keep the seeds they had before inputs existed) */
    for (i = 0; i < (int)(sizeof inputs / sizeof inputs[0]); ++i) {
        add_row(rows, n, ROW_INPUT, inputs[i], NULL, per);
    }
}

static void alt_row(st_row *rows, int *n, const alt_form *f, int drop, int per)
{
    st_row *r = new_row(rows, n, f->is_input ? ROW_ALT_INPUT : ROW_ALT, per);
    char id[96];
    if (r == NULL) {
        return;
    }
    alt_form_id(id, sizeof id, f);
    snprintf(r->name, sizeof r->name, "%s%.80s", drop ? "drop:" : "", id);
    snprintf(r->expect, sizeof r->expect, "%s", f->hides);
    r->form = f;
    r->drop = drop;
}

/* the rows of forms [from, to) that apply to landings (drop = 0) or drops */
static void alt_rows(st_row *rows, int *n, int from, int to, int drop, int per)
{
    int i;
    for (i = from; i < to; ++i) {
        if (alt_forms[i]->kinds & (drop ? EFFECT_DROP : EFFECT_LANDING)) {
            alt_row(rows, n, alt_forms[i], drop, per);
        }
    }
}

/* every form of the independent generator, landings then drops; the
 * effect-free rows as in the own-form matrix; the forms added later at the
 * end (alt.h: alt_form_added_from), so every earlier row keeps its seed */
static void independent_rows(st_row *rows, int *n, int per)
{
    alt_rows(rows, n, 0, alt_form_added_from, 0, per);
    add_row(rows, n, ROW_NONE, NULL, NULL, 2 * per);
    add_row(rows, n, ROW_NONE_KIN, NULL, NULL, per);
    alt_rows(rows, n, 0, alt_form_added_from, 1, per);
    if (add_row(rows, n, ROW_NONE, NULL, NULL, per)) {
        mark_drop(rows, *n);
    }
    alt_rows(rows, n, alt_form_added_from, alt_form_count, 0, per);
    alt_rows(rows, n, alt_form_added_from, alt_form_count, 1, per);
}

int st_build_rows(const diag_selftest_options *o, st_row *rows)
{
    int per = o->cases_per_row > 0 ? o->cases_per_row : (o->full ? 10 : 2);
    int n = 0;
    int i;
    if (o->independent) {
        independent_rows(rows, &n, per);
    } else {
        own_rows(o, rows, &n, per);
    }
    for (i = 0; i < n; ++i) {
        rows[i].seed_index = i;
    }
    if (o->only != NULL) {
        int m = 0;
        for (i = 0; i < n; ++i) {
            if (strstr(rows[i].name, o->only) != NULL) {
                rows[m++] = rows[i];
            }
        }
        n = m;
    }
    return n;
}

int st_build_cases(const diag_selftest_options *o, const st_row *rows, int n_rows, st_case *cases)
{
    int n = 0;
    int r;
    int i;
    for (r = 0; r < n_rows; ++r) {
        for (i = 0; i < rows[r].n_cases && n < ST_MAX_CASES; ++i) {
            st_case *c = &cases[n++];
            int h;
            memset(c, 0, sizeof *c);
            c->row = r;
            c->index = i;
            /* the independent matrix draws its own noise and sizes; the
             * seed follows the row's place in the whole matrix, not in
             * an --only selection */
            c->seed = 1000ull * (unsigned long long)(rows[r].seed_index + 1) + (unsigned long long)i + 1ull +
                      (o->independent ? 7000000ull : 0ull);
            if (rows[r].form != NULL) {
                alt_draw(rows[r].form, c->seed, i, rows[r].n_cases, c->p[0]);
            }
            for (h = 0; h < rows[r].n_hidden; ++h) {
                if (rows[r].kind == ROW_THESIS_HEEL) {
                    c->p[h][0] = 1.0; /* eq. 4.3 as printed (section 4.2.19) */
                } else {
                    effect_draw_hidden(rows[r].def[h], c->seed * 7ull + (unsigned long long)h, c->p[h]);
                }
            }
        }
    }
    return n;
}
