/*
 * tools/dev/stiff_modes.c — the measurement behind core/README.md's "the
 * fastest mode": runs a landing (double build, at dt/4) to time T, then
 * writes the Jacobian of the state derivative there (central differences
 * of evaluate() + state_rate(), at a mid-step stage so no contact anchor
 * moves) for tools/dev/stiff_modes.py, which prints the eigenvalues × dt
 * with RK4's amplification |R(λ dt)| and the states each mode moves.
 * It includes core/gm_step.c to reach its static functions.
 * Build: cc -std=c99 -O2 -D_DEFAULT_SOURCE -I. -w tools/dev/stiff_modes.c
 *   build/libhost.a build/libcore_q.a build/libcore_d.a build/libfx.a -lm -lpthread -o build/stiff_modes
 * Run: build/stiff_modes TRIAL MODEL T [C_MAX_ANKLE] | python3 tools/dev/stiff_modes.py
 *   (needs numpy: Debian python3-numpy)
 */
#define LM_REAL_DOUBLE 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "host/model/gm_load.h"
#include "host/model/touchdown.h"
#include "host/model/gm_build.h"
#include "core/gm_step.c"

static void name_of(int i, char *b)
{
    if (i < GM_NQ) {
        sprintf(b, "q%d", i);
    } else if (i < 2 * GM_NQ) {
        sprintf(b, "qd%d", i - GM_NQ);
    } else if (i < 2 * GM_NQ + 6 * GM_NW) {
        sprintf(b, "wob%d.%d", (i - 2 * GM_NQ) / 6, (i - 2 * GM_NQ) % 6);
    } else if (i < 2 * GM_NQ + 6 * GM_NW + 2 * GM_NC * MAT_MAX_MASSES) {
        sprintf(b, "mat%d.%d", (i - 2 * GM_NQ - 6 * GM_NW) / 6, (i - 2 * GM_NQ - 6 * GM_NW) % 6);
    } else {
        sprintf(b, "cc%d", i - (2 * GM_NQ + 6 * GM_NW + 2 * GM_NC * MAT_MAX_MASSES));
    }
}

static void rate_at(const gm_model *m, const gm_data *d, const real_t x[GM_NX], real_t f[GM_NX])
{
    static gm_data e;
    e = *d;
    e.stage = 1;
    state_set(&e, x);
    evaluate(m, &e);
    state_rate(m, &e, f);
}

int main(int argc, char **argv)
{
    static gm_model m;
    static gm_data d;
    gm_spec s;
    gm_trial_refs r;
    real_t x0[GM_NX], x[GM_NX], f1[GM_NX], f2[GM_NX];
    double dt;
    char b[32];
    int i, j;
    if (argc < 4 || gm_load(NULL, argv[1], atoi(argv[2]), &s, &r) != 0) {
        fprintf(stderr, "usage: stiff_modes TRIAL MODEL T [C_MAX_ANKLE]\n");
        return 2;
    }
    gm_touchdown_d(&s);
    if (argc > 4) {
        s.limit_c_max_nms_per_deg[0] = atof(argv[4]);
    }
    dt = s.dt_s;
    s.dt_s = dt / 4;
    gm_build_d(&s, &m);
    gm_init_d(&m, &d);
    while (d.time_s < atof(argv[3]) - 1e-9) {
        gm_step_d(&m, &d);
    }
    state_get(&d, x0);
    printf("%d %g\n", GM_NX, dt);
    for (j = 0; j < GM_NX; ++j) { /* row j: d f / d x_j */
        double h = 1e-7 * (fabs(x0[j]) + 1e-3);
        for (i = 0; i < GM_NX; ++i) {
            x[i] = x0[i];
        }
        x[j] = x0[j] + h;
        rate_at(&m, &d, x, f1);
        x[j] = x0[j] - h;
        rate_at(&m, &d, x, f2);
        for (i = 0; i < GM_NX; ++i) {
            printf("%.10g ", (f1[i] - f2[i]) / (2 * h));
        }
        printf("\n");
    }
    for (i = 0; i < GM_NX; ++i) {
        name_of(i, b);
        printf("%s ", b);
    }
    printf("\n");
    return 0;
}
