/*
 * test_identify.c — `landing identify` (issue 12, host/reproduce/identify.c):
 *   - each reading sets what it names, absolutely, whatever the data hold;
 *   - the bounds of the lost quantities are what identify.h states (the CoM
 *     range is the sole pitched 0° … 60°, the angular momentum in the
 *     skill's sense of rotation);
 *   - the errors are the outcomes in units of issue 12's tolerances, and the
 *     constraint penalties fire exactly when the constraint is violated;
 *   - the identified values stored in data/trials/NAME.ini are the current
 *     model's identification: under the readings they name, their objective
 *     is the one their source line quotes, and no step of 2 % of a bound's
 *     width from them lowers it by more than 2 % (a model change without a
 *     new `landing identify --write` fails here).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host/model/data_src.h"
#include "host/reproduce/identify.h"
#include "host/reproduce/identify_report.h"
#include "check.h"

static id_trial trials[ID_N_TRIALS];

static void test_readings(void)
{
    static const id_readings all[2] = { { ID_MAT_HC, ID_FLEX_DOUBLED, ID_CONTACT_COLUMNS, ID_MP_STOP },
                                        { ID_MAT_KV, ID_FLEX_PRINTED, ID_CONTACT_CHAIN, ID_MP_FREE } };
    gm_spec a, b, off;
    id_readings r = all[1];
    int i;
    TEST_CASE("readings: mat law, flexion scale, contact shares, MP stop are set absolutely");
    id_apply_readings(&trials[1], &all[0], &a);
    id_apply_readings(&trials[1], &all[1], &b);
    r.flex = ID_FLEX_OFF;
    id_apply_readings(&trials[1], &r, &off);
    for (i = 0; i < a.mat.n_springs; ++i) {
        CHECK(a.mat.law[i] == 0 && b.mat.law[i] == 1);
    }
    for (i = 1; i < GM_SPEC_NM; i += 2) {
        /* back somersault: knee flexion starts at Appendix K's 1.4 */
        CHECK_NEAR(b.mus[i].act_start, 0.5 * a.mus[i].act_start, 1e-12);
        CHECK_NEAR(b.mus[i].act_end, 0.5 * a.mus[i].act_end, 1e-12);
        CHECK(off.mus[i].act_start == 0.0 && off.mus[i].act_end == 0.0);
    }
    CHECK_NEAR(a.mus[3].act_start, 1.4, 1e-12);
    for (i = 0; i < GM_SPEC_NM; i += 2) {
        CHECK(a.mus[i].act_start == b.mus[i].act_start); /* extensors untouched */
    }
    for (i = 0; i < 3; ++i) {
        CHECK(a.contact_vert_share[i] == 1.0);
        CHECK_NEAR(b.contact_vert_share[i], 1.0 / 3.0, 1e-12);
    }
    CHECK(a.limit_min_deg[4] == 150.0 && a.limit_max_deg[4] == 220.0);
    CHECK(b.limit_min_deg[4] <= 0.0 && b.limit_max_deg[4] >= 360.0);
    {
        id_readings back;
        id_apply_readings(&trials[1], &all[1], &b);
        id_trial tmp = trials[1];
        tmp.data = b;
        id_readings_of_data(&tmp, &back);
        CHECK(back.mat == all[1].mat && back.flex == all[1].flex && back.contact == all[1].contact &&
              back.mp == all[1].mp);
    }
}

static void test_bounds(void)
{
    int t;
    TEST_CASE("bounds: CoM range = sole pitched 0 and 60 deg; H in the skill's sense; MP rate 0");
    for (t = 0; t < ID_N_TRIALS; ++t) {
        gm_spec s;
        id_readings rd;
        double lo[ID_NX], hi[ID_NX], x[ID_NX] = { 0.0, 0.0, 0.0 };
        double p_lo, p_hi;
        id_readings_of_data(&trials[t], &rd);
        id_apply_readings(&trials[t], &rd, &s);
        id_bounds(&trials[t], &s, lo, hi);
        CHECK(lo[0] < hi[0]);
        x[0] = lo[0];
        {
            gm_spec u = s;
            id_set_touchdown(&u, x);
            p_lo = -u.q0[3] * 180.0 / M_PI;
        }
        x[0] = hi[0];
        {
            gm_spec u = s;
            id_set_touchdown(&u, x);
            p_hi = -u.q0[3] * 180.0 / M_PI;
        }
        printf("  %s: CoM %.3f .. %.3f m -> sole pitch %.2f .. %.2f deg\n", trials[t].name, lo[0], hi[0], p_lo, p_hi);
        CHECK((fabs(p_lo) < 0.5 && fabs(p_hi - ID_PITCH_MAX_DEG) < 0.5) ||
              (fabs(p_hi) < 0.5 && fabs(p_lo - ID_PITCH_MAX_DEG) < 0.5));
        if (trials[t].forward_rotation) {
            CHECK(lo[1] == 0.0 && hi[1] == ID_H_MAX_KGM2PS);
        } else {
            CHECK(lo[1] == -ID_H_MAX_KGM2PS && hi[1] == 0.0);
        }
        CHECK(lo[2] == 0.0 && hi[2] == 0.0);
    }
    CHECK(trials[0].forward_rotation && !trials[1].forward_rotation && trials[2].forward_rotation &&
          !trials[3].forward_rotation);
}

static void test_errors_and_penalties(void)
{
    gm_spec s;
    id_readings rd;
    id_outcome o;
    double x[ID_NX];
    int i, n = 0;
    const id_trial *tr = &trials[1]; /* back somersault */
    TEST_CASE("errors in tolerance units; constraint penalties fire exactly on a violation");
    id_readings_of_data(tr, &rd);
    id_apply_readings(tr, &rd, &s);
    id_x_estimate(tr, x);
    id_set_touchdown(&s, x);
    id_evaluate(tr, &s, 1, &o);
    for (i = 0; i < ID_NQ; ++i) {
        if (!tr->tgt.has[i]) continue;
        n++;
        CHECK_NEAR(o.e[i], tr->tgt.relative[i] ? fabs(o.q[i] - tr->tgt.v[i]) / (tr->tgt.tol[i] * fabs(tr->tgt.v[i]))
                                              : fabs(o.q[i] - tr->tgt.v[i]) / tr->tgt.tol[i], 1e-9);
        CHECK(o.pass[i] == (o.e[i] <= 1.0));
    }
    CHECK(n == ID_NQ); /* the back somersault: every outcome is printed (Appendix K, Tables 5.6, 5.7, 6.2) */
    CHECK_NEAR(o.q[IDQ_VGRF], o.le.sum.v[GQ_PEAK_VGRF], 0.0);
    CHECK(tr->tgt.has[IDQ_EXT_K] && tr->tgt.v[IDQ_EXT_K] == 3580.0); /* Table 6.2 */
    CHECK(tr->tgt.v[IDQ_HGRF] > 0.0);                                /* the sign docs/IDENTIFY.md derives */
    /* a large backward rotation sweeps the feet toward the vault */
    x[1] = -ID_H_MAX_KGM2PS;
    s = tr->data;
    id_apply_readings(tr, &rd, &s);
    id_set_touchdown(&s, x);
    id_evaluate(tr, &s, 1, &o);
    printf("  back somersault, H = -80: MP vx %.2f m/s (+ travel), heel lag %.1f ms, penalty %.1f\n",
           o.mp_vx_travel_mps, 1000.0 * o.heel_lag_s, o.penalty);
    CHECK(o.mp_vx_travel_mps < 0.0);
    CHECK(o.penalty >= pow(o.mp_vx_travel_mps / 0.01, 2) - 1e-9);
    CHECK_NEAR(o.objective, o.sum_e2 + o.penalty, 1e-9);
    /* the front somersault at its estimate: no heel constraint (forward skill) */
    id_readings_of_data(&trials[0], &rd);
    id_apply_readings(&trials[0], &rd, &s);
    id_x_estimate(&trials[0], x);
    id_set_touchdown(&s, x);
    id_evaluate(&trials[0], &s, 1, &o);
    CHECK(o.penalty == (o.mp_vx_travel_mps < 0.0 ? pow(o.mp_vx_travel_mps / 0.01, 2) : 0.0));
}

/* the "objective X" and the readings the source line of com_ahead_of_mp_m quotes */
static int stored(const char *trial, double *objective, char *readings, size_t n)
{
    ini_doc doc;
    char rel[128];
    const ini_entry *e;
    const char *p, *q;
    int ok = 0;
    snprintf(rel, sizeof rel, "data/trials/%s.ini", trial);
    if (data_load(&doc, NULL, rel) != 0) {
        ini_free(&doc);
        return 0;
    }
    e = ini_find(&doc, "touchdown", "com_ahead_of_mp_m");
    if (e != NULL && (p = strstr(e->source, "objective ")) != NULL && sscanf(p, "objective %lf", objective) == 1 &&
        (q = strstr(e->source, "mat=")) != NULL) {
        size_t k = strcspn(q, ";");
        snprintf(readings, n, "%.*s", (int)k, q);
        ok = 1;
    }
    ini_free(&doc);
    return ok;
}

static void test_stored_identification(void)
{
    int t, i, s;
    TEST_CASE("data/trials: the stored identified values are this model's identification");
    for (t = 0; t < ID_N_TRIALS; ++t) {
        const id_trial *tr = &trials[t];
        double obj = NAN, x[ID_NX], lo[ID_NX], hi[ID_NX];
        char quoted[128] = "", now[128];
        gm_spec base, sp;
        id_readings rd;
        id_outcome o, od;
        CHECK(stored(tr->name, &obj, quoted, sizeof quoted));
        id_readings_of_data(tr, &rd);
        id_readings_str(&rd, now, sizeof now);
        CHECK(strcmp(quoted, now) == 0);
        id_apply_readings(tr, &rd, &base);
        id_x_data(tr, x);
        sp = base;
        id_set_touchdown(&sp, x);
        id_evaluate(tr, &sp, 0, &o);
        id_evaluate(tr, &sp, 1, &od);
        printf("  %s: objective %.3f (fixed) %.3f (double), quoted %.2f; %d of %d within tolerance\n", tr->name,
               o.objective, od.objective, obj, o.n_pass, o.n_accepted);
        CHECK(fabs(o.objective - obj) <= 0.005 + 0.002 * obj);
        id_bounds(tr, &base, lo, hi);
        for (i = 0; i < ID_NX; ++i) {
            CHECK(x[i] >= lo[i] - 1e-9 && x[i] <= hi[i] + 1e-9);
            for (s = -1; s <= 1; s += 2) {
                double y[ID_NX];
                id_outcome op;
                memcpy(y, x, sizeof y);
                y[i] = fmin(fmax(x[i] + s * 0.02 * (hi[i] - lo[i]), lo[i]), hi[i]);
                sp = base;
                id_set_touchdown(&sp, y);
                id_evaluate(tr, &sp, 1, &op);
                if (!(op.objective >= 0.98 * od.objective)) {
                    printf("  %s: step %+d in %d lowers the objective %.3f -> %.3f\n", tr->name, s, i, od.objective,
                           op.objective);
                }
                CHECK(!(op.objective < 0.98 * od.objective));
            }
        }
    }
}

int main(void)
{
    int t, errors = 0;
    for (t = 0; t < ID_N_TRIALS; ++t) {
        errors += id_trial_load(&trials[t], NULL, t);
    }
    TEST_CASE("the four trials load");
    CHECK(errors == 0);
    if (errors == 0) {
        test_readings();
        test_bounds();
        test_errors_and_penalties();
        test_stored_identification();
    }
    return test_summary("test_identify");
}
