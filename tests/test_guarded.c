/*
 * test_guarded.c — the guarded bodies of the step (issue 14, third pass;
 * core/README.md "Cost of a step"): each runs unchecked inside a box of its
 * inputs where a range proof holds, checked outside it. Here the guarded
 * force functions are compared, on states planted at, inside and beyond
 * their boxes, with the same functions run with every operation checked:
 * the whole gm_data (values, status flags, event count) must be equal; the
 * Runge-Kutta update likewise (gm_step against gm_step_checked, issue 14's
 * fourth pass).
 * Fixed-point build (the product); tests/test_guarded_d.c runs the same in
 * the double build.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/gm.h"
#include "core/gm_body.h"
#include "core/gm_forces.h"
#include "core/linsolve.h"
#include "core/muscle.h"
#include "core/vec2.h"
#include "host/model/gm_build.h"
#include "host/model/gm_load.h"
#include "host/model/touchdown.h"
#include "check.h"

static gm_model model;

/* the gymnast model 3 of a trial after n steps of its landing */
static void landing_state(const char *trial, int steps, gm_data *d)
{
    gm_spec spec;
    gm_trial_refs refs;
    int i;
    CHECK(gm_load(NULL, trial, 3, &spec, &refs) == 0);
    gm_touchdown_d(&spec);
    gm_build(&spec, &model);
    gm_init(&model, d);
    for (i = 0; i < steps; ++i) {
        gm_step(&model, d);
    }
}

/* a perturbation: mostly small, sometimes at or beyond an edge */
static double draw(double small, double edge, int *far)
{
    double u = check_rand_uniform(0.0, 1.0);
    double sgn = (check_rand64() & 1u) ? 1.0 : -1.0;
    if (u < 0.6) {
        return sgn * check_rand_uniform(0.0, small);
    }
    if (u < 0.8) {
        return sgn * edge * check_rand_uniform(0.9, 1.1);
    }
    if (u < 0.9) {
        return sgn * edge;
    }
    *far = 1;
    return sgn * edge * check_rand_uniform(1.0, 1e6);
}

/* wobbling mass i's end-0 stretch in the state d (the checked geometry, as
 * gm_wobble.c computes it) */
static gm_vec stretch0(const gm_data *d, int32_t i, gm_vec *p_b, gm_vec *arm_w)
{
    num_status st = { 0u, 0u };
    const gm_wobble_params *wp = &model.wob[i];
    int32_t b = wp->bone;
    real_t c;
    real_t s;
    r_sincos(&st, d->wob_pos[i][2], &s, &c);
    *arm_w = v_rot(&st, c, s, &model.drv.wob_off[i][0]);
    *p_b = v_add(&st, d->work.origin[b], v_rot(&st, d->work.cs[b], d->work.sn[b], &wp->end[0]));
    return v_sub(&st, v_add(&st, v2(d->wob_pos[i][0], d->wob_pos[i][1]), *arm_w), *p_b);
}

static void test_wobble(void)
{
    static gm_data base;
    long n;
    long bad = 0;
    long quiet = 0;
    long flagged = 0;
    long edge = 0;
    long near_flagged = 0;
    int32_t i;
    TEST_CASE("wobbling masses: the range proof holds for the gymnast's three (model 3)");
    landing_state("back-somersault", 40, &base);
    for (i = 0; i < GM_NW; ++i) {
        CHECK(model.drv.wob_fast[i] == 1);
    }
    TEST_CASE("wobbling masses guarded == all checked (all of gm_data, flags, events), at/in/beyond the boxes");
    for (n = 0; n < 100000; ++n) {
        static gm_data d1;
        static gm_data d2;
        int far = 0;
        int32_t b;
        gm_vec p_b;
        gm_vec arm_w;
        gm_vec delta;
        i = (int32_t)(check_rand64() % GM_NW);
        b = model.wob[i].bone;
        d1 = base;
        d1.stage = (int32_t)(check_rand64() % 4u);
        /* the stretch of end 0 planted: pos = p_b - arm_w + target */
        delta = stretch0(&d1, i, &p_b, &arm_w);
        (void)delta;
        {
            double tx = draw(0.02, 0.125, &far);
            double ty = draw(0.02, 0.125, &far);
            d1.wob_pos[i][0] = p_b.x - arm_w.x + r_from_double(tx);
            d1.wob_pos[i][1] = p_b.y - arm_w.y + r_from_double(ty);
            edge += (fabs(tx) == 0.125) || (fabs(ty) == 0.125);
        }
        d1.wob_vel[i][0] = d1.work.origin_vel[b].x + r_from_double(draw(2.0, 32.0, &far));
        d1.wob_vel[i][1] = d1.work.origin_vel[b].y + r_from_double(draw(2.0, 32.0, &far));
        d1.wob_vel[i][2] = d1.qd[2 + b] + r_from_double(draw(5.0, 1024.0, &far));
        if ((n % 7) == 0) {
            /* the geometry box's edges: the bone (and the mass with it) far away */
            real_t sx = r_from_double(draw(1.0, 1024.0, &far));
            d1.work.origin[b].x += sx;
            d1.wob_pos[i][0] += sx;
        }
        if ((n % 11) == 0) {
            d1.work.origin_vel[b].y = r_from_double(draw(1.0, 256.0, &far));
            d1.qd[2 + b] = r_from_double(draw(1.0, 1024.0, &far));
        }
        d2 = d1;
        gm_force_wobble(&model, &d1);
        gm_force_wobble_checked(&model, &d2);
        bad += memcmp(&d1, &d2, sizeof d1) != 0;
        flagged += (d2.num.flags != base.num.flags) || (d2.num.events != base.num.events);
        quiet += !far && (d2.num.events == base.num.events);
        near_flagged += !far && (d2.num.events != base.num.events);
    }
    printf("  100000 states: %ld with a planted stretch at the edge, %ld flagged by the checked form, %ld "
           "near the landing's own values\n",
           edge, flagged, quiet);
    CHECK_MSG(bad == 0, "%ld of 100000 differ", bad);
    CHECK(flagged > 1000);
    CHECK(quiet > 20000);
    CHECK(edge > 1000);
    /* the bounds' margin: nothing at or near the box edges saturates */
    CHECK_MSG(near_flagged == 0, "%ld states at or near the box edges flagged", near_flagged);
}

/* one state coordinate: mostly the landing's own, sometimes at, near or far
 * beyond the box edge */
static real_t coord(real_t own, double box, int *far)
{
    double u = check_rand_uniform(0.0, 1.0);
    double sgn = (check_rand64() & 1u) ? 1.0 : -1.0;
    if (u < 0.5) {
        return own;
    }
    if (u < 0.7) {
        return r_from_double(sgn * check_rand_uniform(0.0, box));
    }
    if (u < 0.85) {
        return r_from_double(sgn * box); /* the edge */
    }
    if (u < 0.93) {
        /* one raw step beyond (double: one part in 10^15) */
#if defined(LM_REAL_DOUBLE)
        return sgn * box * (1.0 + 1e-15);
#else
        return r_from_double(sgn * box) + ((sgn > 0) ? 1 : -1);
#endif
    }
    *far = 1;
    return r_from_double(sgn * box * check_rand_uniform(1.0, 1e4));
}

static void test_body(void)
{
    static gm_data base;
    long n;
    long bad = 0;
    long quiet = 0;
    long flagged = 0;
    long near_flagged = 0;
    TEST_CASE("kinematics and mass matrix: the range proof holds for the gymnast (model 3)");
    landing_state("tsukahara", 60, &base);
    CHECK(model.drv.body_fast == 1);
    TEST_CASE("kinematics, mass matrix, CoM accelerations guarded == all checked (all of gm_data, flags, events), at/in/beyond the box");
    for (n = 0; n < 200000; ++n) {
        static gm_data d1;
        static gm_data d2;
        int far = 0;
        int32_t k;
        d1 = base;
        d1.q[0] = coord(d1.q[0], 1024.0, &far);
        d1.q[1] = coord(d1.q[1], 1024.0, &far);
        d1.qd[0] = coord(d1.qd[0], 256.0, &far);
        d1.qd[1] = coord(d1.qd[1], 256.0, &far);
        d1.qdd[0] = coord(d1.qdd[0], 262144.0, &far);
        d1.qdd[1] = coord(d1.qdd[1], 262144.0, &far);
        for (k = 0; k < GM_NB; ++k) {
            d1.q[2 + k] = coord(d1.q[2 + k], 1024.0, &far);
            d1.qd[2 + k] = coord(d1.qd[2 + k], 512.0, &far);
            d1.qdd[2 + k] = coord(d1.qdd[2 + k], 1048576.0, &far);
        }
        d2 = d1;
        gm_kinematics(&model, &d1);
        gm_kinematics_checked(&model, &d2);
        bad += memcmp(&d1, &d2, sizeof d1) != 0;
        gm_mass_matrix(&model, &d1);
        gm_mass_matrix_checked(&model, &d2);
        bad += memcmp(&d1, &d2, sizeof d1) != 0;
        gm_com_accelerations(&model, &d1);
        gm_com_accelerations_checked(&model, &d2);
        bad += memcmp(&d1, &d2, sizeof d1) != 0;
        flagged += (d2.num.events != base.num.events);
        quiet += !far && (d2.num.events == base.num.events);
        near_flagged += !far && (d2.num.events != base.num.events);
    }
    printf("  200000 states: %ld flagged by the checked forms, %ld within 1 raw step of the box\n", flagged, quiet);
    CHECK_MSG(bad == 0, "%ld of 600000 calls differ", bad);
    CHECK(flagged > 1000);
    CHECK(quiet > 20000);
    CHECK_MSG(near_flagged == 0, "%ld states at or near the box edges flagged", near_flagged);
}

static void test_contact(void)
{
    static gm_data base;
    long n;
    long bad = 0;
    long quiet = 0;
    long flagged = 0;
    long near_flagged = 0;
    long touching = 0;
    int32_t c;
    TEST_CASE("contact: the range proof holds for the gymnast's three contact points (model 3)");
    landing_state("handspring", 40, &base);
    for (c = 0; c < GM_NC; ++c) {
        CHECK(model.drv.contact_fast[c] == 1);
    }
    TEST_CASE("contact guarded == all checked (all of gm_data, flags, events), at/in/beyond the boxes");
    for (n = 0; n < 100000; ++n) {
        static gm_data d1;
        static gm_data d2;
        num_status s0 = { 0u, 0u };
        int far = 0;
        int32_t b;
        int32_t i;
        gm_vec arm;
        c = (int32_t)(check_rand64() % GM_NC);
        b = model.contact[c].body;
        d1 = base;
        d1.stage = (int32_t)(check_rand64() % 4u);
        d1.in_contact[c] = (int32_t)(check_rand64() & 1u);
        arm = v_rot(&s0, d1.work.cs[b], d1.work.sn[b], &model.contact[c].at);
        /* the point's height, velocity, stretch planted through its body's origin */
        d1.work.origin[b].y = r_from_double(draw(0.05, 1.0, &far)) - arm.y;
        d1.work.origin_vel[b].x = coord(d1.work.origin_vel[b].x, 16.0, &far);
        d1.work.origin_vel[b].y = coord(d1.work.origin_vel[b].y, 16.0, &far);
        d1.qd[2 + b] = coord(d1.qd[2 + b], 512.0, &far);
        if ((n % 5) == 0) {
            d1.work.origin[b].x = coord(d1.work.origin[b].x, 1024.0, &far);
        }
        /* every point of the body (heel and MP share the foot) keeps its
         * stretch from the anchor in or near the box */
        for (i = 0; i < GM_NC; ++i) {
            if (model.contact[i].body == b) {
                gm_vec arm_i = v_rot(&s0, d1.work.cs[b], d1.work.sn[b], &model.contact[i].at);
                d1.anchor_x_m[i] = d1.work.origin[b].x + arm_i.x - r_from_double(draw(0.02, 1.0, &far));
            }
        }
        for (i = 0; i < MAT_MAX_MASSES; ++i) {
            d1.mat[c].disp_m[i] = coord(d1.mat[c].disp_m[i], 0.5, &far);
            d1.mat[c].vel_mps[i] = coord(d1.mat[c].vel_mps[i], 32.0, &far);
        }
        d2 = d1;
        gm_force_contact(&model, &d1);
        gm_force_contact_checked(&model, &d2);
        bad += memcmp(&d1, &d2, sizeof d1) != 0;
        touching += d2.in_contact[c];
        flagged += (d2.num.events != base.num.events);
        quiet += !far && (d2.num.events == base.num.events);
        /* (the stage-0 slip ratio's division stays checked in both forms and
         * may overflow on these planted states: a point not in contact whose
         * column is compressed; not a bound of the proof) */
        near_flagged += !far && (((d2.num.flags ^ base.num.flags) & (FX_F_ADD_OVF | FX_F_MUL_OVF)) != 0u);
    }
    printf("  100000 states: %ld touching, %ld flagged by the checked form, %ld within 1 raw step of the boxes\n",
           touching, flagged, quiet);
    CHECK_MSG(bad == 0, "%ld of 100000 differ", bad);
    CHECK(flagged > 1000);
    CHECK(quiet > 20000);
    CHECK(touching > 20000);
    CHECK_MSG(near_flagged == 0, "%ld states at or near the box edges saturated an add or multiply", near_flagged);
}

static void test_limits(void)
{
    static gm_data base;
    long n;
    long bad = 0;
    long quiet = 0;
    long flagged = 0;
    long near_flagged = 0;
    TEST_CASE("joint stops: the range proof holds for the gymnast (model 3)");
    landing_state("front-somersault", 60, &base);
    CHECK(model.drv.limits_fast == 1);
    TEST_CASE("joint stops guarded == all checked (all of gm_data, flags, events), at/in/beyond the box");
    for (n = 0; n < 100000; ++n) {
        static gm_data d1;
        static gm_data d2;
        int far = 0;
        int32_t j;
        d1 = base;
        for (j = 0; j <= GM_NJ; ++j) {
            d1.work.joint_deg[j] = coord(d1.work.joint_deg[j], 4096.0, &far);
            d1.work.joint_dps[j] = coord(d1.work.joint_dps[j], 16384.0, &far);
        }
        d2 = d1;
        gm_force_limits(&model, &d1);
        gm_force_limits_checked(&model, &d2);
        bad += memcmp(&d1, &d2, sizeof d1) != 0;
        flagged += (d2.num.events != base.num.events);
        quiet += !far && (d2.num.events == base.num.events);
        near_flagged += !far && (d2.num.events != base.num.events);
    }
    printf("  100000 states: %ld flagged by the checked form, %ld within 1 raw step of the box\n", flagged, quiet);
    CHECK_MSG(bad == 0, "%ld of 100000 differ", bad);
    CHECK(flagged > 1000);
    CHECK(quiet > 20000);
    CHECK_MSG(near_flagged == 0, "%ld states at or near the box edges flagged", near_flagged);
}

/* one coordinate of the integrated state for the Runge-Kutta update's box
 * (|x| <= 2^25): the landing's own, inside, at the edge, one raw step
 * beyond, or 1 to 64 times beyond (far) */
static real_t rk4_coord(real_t own, int *far)
{
    const double box = 33554432.0;
    double u = check_rand_uniform(0.0, 1.0);
    double sgn = (check_rand64() & 1u) ? 1.0 : -1.0;
    if (u < 0.5) {
        return own;
    }
    if (u < 0.65) {
        return r_from_double(sgn * check_rand_uniform(0.0, box));
    }
    if (u < 0.75) {
        return r_from_double(sgn * box);
    }
    if (u < 0.83) {
#if defined(LM_REAL_DOUBLE)
        return sgn * box * (1.0 + 1e-15);
#else
        return r_from_double(sgn * box) + ((sgn > 0) ? 1 : -1);
#endif
    }
    *far = 1;
    return r_from_double(sgn * box * pow(2.0, check_rand_uniform(0.0, 6.0)));
}

static void test_rk4(void)
{
    static gm_data base;
    long n;
    long bad = 0;
    long inbox = 0;
    long flagged = 0;
    long far_n = 0;
    TEST_CASE("Runge-Kutta update: the range proof holds (model 3)");
    landing_state("handspring", 80, &base);
    CHECK(model.drv.rk4_fast == 1);
    TEST_CASE("Runge-Kutta update guarded == all checked (gm_step vs gm_step_checked: all of gm_data), at/in/beyond the box");
    for (n = 0; n < 20000; ++n) {
        static gm_data d1;
        static gm_data d2;
        int far = 0;
        int32_t i;
        int32_t k;
        d1 = base;
        /* a few coordinates of each kind planted (most stay the landing's) */
        for (i = 0; i < GM_NQ; ++i) {
            if ((check_rand64() % 4u) == 0u) {
                d1.q[i] = rk4_coord(d1.q[i], &far);
            }
            if ((check_rand64() % 4u) == 0u) {
                d1.qd[i] = rk4_coord(d1.qd[i], &far);
            }
        }
        for (i = 0; i < GM_NW; ++i) {
            for (k = 0; k < 3; ++k) {
                if ((check_rand64() % 6u) == 0u) {
                    d1.wob_pos[i][k] = rk4_coord(d1.wob_pos[i][k], &far);
                }
                if ((check_rand64() % 6u) == 0u) {
                    d1.wob_vel[i][k] = rk4_coord(d1.wob_vel[i][k], &far);
                }
            }
        }
        for (i = 0; i < GM_NC; ++i) {
            for (k = 0; k < MAT_MAX_MASSES; ++k) {
                if ((check_rand64() % 8u) == 0u) {
                    d1.mat[i].disp_m[k] = rk4_coord(d1.mat[i].disp_m[k], &far);
                }
                if ((check_rand64() % 8u) == 0u) {
                    d1.mat[i].vel_mps[k] = rk4_coord(d1.mat[i].vel_mps[k], &far);
                }
            }
        }
        for (i = 0; i < GM_NM; ++i) {
            if ((check_rand64() % 4u) == 0u) {
                d1.mus[i].cc_deg = rk4_coord(d1.mus[i].cc_deg, &far);
            }
        }
        d2 = d1;
        gm_step(&model, &d1);
        gm_step_checked(&model, &d2);
        bad += memcmp(&d1, &d2, sizeof d1) != 0;
        flagged += (d2.num.flags != base.num.flags) || (d2.num.events != base.num.events);
        inbox += !far;
        far_n += far;
    }
    printf("  20000 steps: %ld with every planted coordinate within 1 raw step of the box, %ld beyond it, %ld "
           "flagged by the checked form\n",
           inbox, far_n, flagged);
    CHECK_MSG(bad == 0, "%ld of 20000 differ", bad);
    CHECK(inbox > 1000);
    CHECK(far_n > 1000);
    CHECK(flagged > 1000);
    {
        /* the landing itself: guarded and checked steps agree step by step */
        static gm_data d1;
        static gm_data d2;
        long same = 0;
        d1 = base;
        d2 = base;
        for (n = 0; n < 100; ++n) {
            gm_step(&model, &d1);
            gm_step_checked(&model, &d2);
            same += memcmp(&d1, &d2, sizeof d1) == 0;
        }
        CHECK(same == 100);
    }
}

/* the update alone: x0 and the four k planted element by element at, inside
 * and beyond its box, the guarded stages against the all-checked ones */
static real_t rk4_elem(real_t own, double p_own, double scale)
{
    const double box = 33554432.0;
    double u = check_rand_uniform(0.0, 1.0);
    double sgn = (check_rand64() & 1u) ? 1.0 : -1.0;
    if (u < p_own) {
        return own;
    }
    u = check_rand_uniform(0.0, 1.0);
    if (u < 0.1) {
        return r_from_double(sgn * box); /* the edge */
    }
    if (u < 0.2) {
#if defined(LM_REAL_DOUBLE)
        return sgn * box * (1.0 + 1e-15); /* one step beyond */
#else
        return r_from_double(sgn * box) + ((sgn > 0) ? 1 : -1);
#endif
    }
    if (u < 0.3) {
        return r_from_double(sgn * box * check_rand_uniform(0.99, 1.0));
    }
    return r_from_double(sgn * scale * check_rand_uniform(0.0, 1.0));
}

static void test_rk4_update(void)
{
    static gm_data base;
    static const double p_own[4] = { 1.0, 0.95, 0.5, 0.0 };
    long n;
    long bad = 0;
    long quiet_fast = 0;
    long flagged = 0;
    long near_flagged = 0;
    long beyond = 0;
    TEST_CASE("Runge-Kutta update alone, guarded == all checked (values, flags, events), x0 and k at/in/beyond the box");
    landing_state("back-somersault", 120, &base);
    for (n = 0; n < 200000; ++n) {
        real_t x0[GM_NX];
        real_t k[4][GM_NX];
        real_t acc1[GM_NX];
        real_t acc2[GM_NX];
        real_t xs1[GM_NX];
        real_t xs2[GM_NX];
        num_status st1 = base.num;
        num_status st2 = base.num;
        int32_t f1;
        int32_t f2 = 0;
        int32_t s;
        int32_t i;
        int far = 0;
        /* per draw: how many elements keep the landing's values, and the
         * scale of the others (a quarter of the box to 32 times it) */
        double po = p_own[check_rand64() % 4u];
        double scale = 33554432.0 * pow(2.0, check_rand_uniform(-2.0, 5.0));
        real_t dt = model.dt_s;
        real_t half = r_mul_unit(&st1, dt, RC(0.5));
        real_t dt6 = r_mul_unit(&st1, dt, RC(1.0 / 6.0));
        if ((n % 5) == 0) {
            /* the largest steps the update takes (dt = 1 s) */
            dt = R_ONE;
            half = RC(0.5);
            dt6 = r_mul_unit(&st1, dt, RC(1.0 / 6.0));
        }
        st1 = base.num;
        for (i = 0; i < GM_NX; ++i) {
            x0[i] = rk4_elem(base.q[i % GM_NQ], po, scale);
            far |= !r_within(x0[i], RC(33554432.0));
            for (s = 0; s < 4; ++s) {
                k[s][i] = rk4_elem(base.qd[i % GM_NQ], po, scale);
                far |= !r_within(k[s][i], RC(33554432.0));
            }
        }
        if ((n % 3) == 0) {
            /* one slot planted in x0 and every k with one sign: the largest
             * sums the box allows (the others the landing's) */
            int32_t j = (int32_t)(check_rand64() % GM_NX);
            double sg = (check_rand64() & 1u) ? 1.0 : -1.0;
            x0[j] = r_from_double(sg * scale * check_rand_uniform(0.5, 1.0));
            far = !r_within(x0[j], RC(33554432.0));
            for (i = 0; i < GM_NX; ++i) {
                x0[i] = (i == j) ? x0[j] : base.q[i % GM_NQ];
                for (s = 0; s < 4; ++s) {
                    k[s][i] = (i == j) ? r_from_double(sg * scale * check_rand_uniform(0.5, 1.0)) : base.qd[i % GM_NQ];
                    far |= !r_within(k[s][i], RC(33554432.0));
                }
            }
        }
        f1 = gm_rk4_box(x0, GM_NX);
        for (s = 0; s < 5; ++s) {
            real_t h = (s == 2) ? dt : ((s == 4) ? dt6 : half);
            gm_rk4_stage(&st1, &f1, s, GM_NX, h, x0, k[(s < 4) ? s : 3], acc1, xs1);
            gm_rk4_stage(&st2, &f2, s, GM_NX, h, x0, k[(s < 4) ? s : 3], acc2, xs2);
            bad += (memcmp(acc1, acc2, sizeof acc1) != 0) || ((s != 3) && (memcmp(xs1, xs2, sizeof xs1) != 0)) ||
                   (st1.flags != st2.flags) || (st1.events != st2.events);
        }
        flagged += (st2.events != base.num.events);
        quiet_fast += f1 && !far;
        beyond += far;
        near_flagged += !far && (st2.events != base.num.events);
    }
    printf("  200000 updates: %ld flagged by the checked form, %ld with an element beyond the box, %ld run "
           "unchecked (x0 and every k within it)\n",
           flagged, beyond, quiet_fast);
    CHECK_MSG(bad == 0, "%ld stages of 200000 updates differ", bad);
    CHECK(flagged > 10000);
    CHECK(quiet_fast > 10000);
    /* the bounds' margin: nothing at or inside the box edges saturates */
    CHECK_MSG(near_flagged == 0, "%ld updates within the box flagged", near_flagged);
}

/* the stage outputs' guarded body (gm_outputs.c): its inputs planted at,
 * inside and beyond the box (A = 2^17, to_distal 2^2, rates 512) */
static real_t out_coord(real_t own, double box, int *far)
{
    double u = check_rand_uniform(0.0, 1.0);
    double sgn = (check_rand64() & 1u) ? 1.0 : -1.0;
    if (u < 0.7) {
        return own;
    }
    if (u < 0.82) {
        return r_from_double(sgn * check_rand_uniform(0.0, box));
    }
    if (u < 0.92) {
        return r_from_double(sgn * box * check_rand_uniform(0.999, 1.0)); /* at the edge */
    }
    if (u < 0.97) {
        return r_from_double(-box); /* the edge (fixed: -2^e is inside, +2^e one step beyond) */
    }
    *far = 1;
    return r_from_double(sgn * box * pow(2.0, check_rand_uniform(0.0, 12.0)));
}

static void test_outputs_stage(void)
{
    static gm_data base;
    long n;
    long bad = 0;
    long quiet = 0;
    long flagged = 0;
    long near_flagged = 0;
    TEST_CASE("stage outputs (joint forces, mid-bone moments): the range proof holds (model 3)");
    landing_state("front-somersault", 100, &base);
    CHECK(model.drv.outputs_fast == 1);
    TEST_CASE("stage outputs guarded == all checked (all of gm_data, flags, events), at/in/beyond the box");
    for (n = 0; n < 200000; ++n) {
        static gm_data d1;
        static gm_data d2;
        const double a = 131072.0;
        int far = 0;
        int32_t i;
        int32_t weight = (int32_t)(check_rand64() % 2u) + 1;
        gm_work *w;
        d1 = base;
        w = &d1.work;
        for (i = 0; i < GM_NB; ++i) {
            w->com_acc[i].x = out_coord(w->com_acc[i].x, a, &far);
            w->com_acc[i].y = out_coord(w->com_acc[i].y, a, &far);
        }
        for (i = 0; i < GM_NW; ++i) {
            w->wob_acc[i].x = out_coord(w->wob_acc[i].x, a, &far);
            w->wob_acc[i].y = out_coord(w->wob_acc[i].y, a, &far);
            w->wob_force[i][0].x = out_coord(w->wob_force[i][0].x, a, &far);
            w->wob_force[i][0].y = out_coord(w->wob_force[i][0].y, a, &far);
        }
        for (i = 0; i < GM_NJ; ++i) {
            w->joint_torque[i] = out_coord(w->joint_torque[i], a, &far);
        }
        d1.qdd[2 + GM_SHANK] = out_coord(d1.qdd[2 + GM_SHANK], a, &far);
        d1.qdd[2 + GM_THIGH] = out_coord(d1.qdd[2 + GM_THIGH], a, &far);
        d1.qd[2 + GM_SHANK] = out_coord(d1.qd[2 + GM_SHANK], 512.0, &far);
        d1.qd[2 + GM_THIGH] = out_coord(d1.qd[2 + GM_THIGH], 512.0, &far);
        if ((n % 3) == 0) {
            w->to_distal[GM_SHANK].x = out_coord(w->to_distal[GM_SHANK].x, 4.0, &far);
            w->to_distal[GM_SHANK].y = out_coord(w->to_distal[GM_SHANK].y, 4.0, &far);
            w->to_distal[GM_THIGH].x = out_coord(w->to_distal[GM_THIGH].x, 4.0, &far);
            w->to_distal[GM_THIGH].y = out_coord(w->to_distal[GM_THIGH].y, 4.0, &far);
        }
        d2 = d1;
        gm_outputs_stage(&model, &d1, weight);
        gm_outputs_stage_checked(&model, &d2, weight);
        bad += memcmp(&d1, &d2, sizeof d1) != 0;
        flagged += (d2.num.flags != base.num.flags) || (d2.num.events != base.num.events);
        quiet += !far && (d2.num.events == base.num.events);
        near_flagged += !far && (d2.num.events != base.num.events);
    }
    printf("  200000 stages: %ld flagged by the checked form, %ld at or inside the box edges\n", flagged, quiet);
    CHECK_MSG(bad == 0, "%ld of 200000 differ", bad);
    CHECK(flagged > 1000);
    CHECK(quiet > 20000);
    /* the bounds' margin: nothing at or near the box edges saturates */
    CHECK_MSG(near_flagged == 0, "%ld states at or near the box edges flagged", near_flagged);
}

/* the state outputs' guarded body (gm_outputs.c momenta_k): its inputs
 * planted at, inside and beyond the boxes (P 64, C 2, V 64, W 128) */
static void test_outputs_state(void)
{
    static gm_data base;
    long n;
    long bad = 0;
    long quiet = 0;
    long flagged = 0;
    long near_flagged = 0;
    TEST_CASE("momenta and energies at t: the range proof holds (model 3)");
    landing_state("tsukahara", 90, &base);
    CHECK(model.drv.momenta_fast == 1);
    TEST_CASE("momenta and energies guarded == all checked (all of gm_data, flags, events), at/in/beyond the boxes");
    for (n = 0; n < 200000; ++n) {
        static gm_data d1;
        static gm_data d2;
        int far = 0;
        int32_t i;
        int32_t k;
        gm_work *w;
        d1 = base;
        w = &d1.work;
        for (i = 0; i < GM_NB; ++i) {
            w->origin[i].x = out_coord(w->origin[i].x, 64.0, &far);
            w->origin[i].y = out_coord(w->origin[i].y, 64.0, &far);
            if ((n % 3) == 0) {
                w->to_com[i].x = out_coord(w->to_com[i].x, 2.0, &far);
                w->to_com[i].y = out_coord(w->to_com[i].y, 2.0, &far);
            }
            w->origin_vel[i].x = out_coord(w->origin_vel[i].x, 64.0, &far);
            w->origin_vel[i].y = out_coord(w->origin_vel[i].y, 64.0, &far);
            d1.qd[2 + i] = out_coord(d1.qd[2 + i], 128.0, &far);
        }
        for (i = 0; i < GM_NW; ++i) {
            d1.wob_pos[i][0] = out_coord(d1.wob_pos[i][0], 64.0, &far);
            d1.wob_pos[i][1] = out_coord(d1.wob_pos[i][1], 64.0, &far);
            d1.wob_vel[i][0] = out_coord(d1.wob_vel[i][0], 64.0, &far);
            d1.wob_vel[i][1] = out_coord(d1.wob_vel[i][1], 64.0, &far);
            d1.wob_vel[i][2] = out_coord(d1.wob_vel[i][2], 128.0, &far);
        }
        for (k = 0; k < GM_NC; ++k) {
            for (i = 0; i < model.mat.n_springs - 1; ++i) {
                d1.mat[k].disp_m[i] = out_coord(d1.mat[k].disp_m[i], 64.0, &far);
                d1.mat[k].vel_mps[i] = out_coord(d1.mat[k].vel_mps[i], 64.0, &far);
            }
        }
        d2 = d1;
        gm_outputs_state(&model, &d1);
        gm_outputs_state_checked(&model, &d2);
        bad += memcmp(&d1, &d2, sizeof d1) != 0;
        flagged += (d2.num.flags != base.num.flags) || (d2.num.events != base.num.events);
        quiet += !far && (d2.num.events == base.num.events);
        near_flagged += !far && (d2.num.events != base.num.events);
    }
    printf("  200000 states: %ld flagged by the checked form, %ld at or inside the box edges\n", flagged, quiet);
    CHECK_MSG(bad == 0, "%ld of 200000 differ", bad);
    CHECK(flagged > 1000);
    CHECK(quiet > 5000);
    CHECK_MSG(near_flagged == 0, "%ld states at or near the box edges flagged", near_flagged);
}

/* The CC solves in the step (issue 14, fifth pass): gm_force_muscles runs
 * the solve inline (muscle_cc.h, muscle_cc_solve_inline) instead of
 * calling muscle_cc_solve. Against the same muscles with every solve
 * checked (a copy of the model with cc_fast cleared: cc_solve_k with
 * chk = 1, muscle_cc_solve_checked's body), on states whose solve inputs
 * (activation, CC and joint angles, joint rates: the SEC's angle and rate)
 * and warm-start points are planted at, inside and beyond the solve's box
 * (muscle.h MUSCLE_BOX_*, gm_derived.cc_bound). */
static void test_muscles(void)
{
    static gm_data base;
    static gm_model all_checked;
    long n;
    long bad = 0;
    long quiet = 0;
    long flagged = 0;
    long near_flagged = 0;
    int32_t i;
    TEST_CASE("CC solves: the range proof holds for the gymnast's muscles (model 3)");
    landing_state("handspring", 50, &base);
    for (i = 0; i < GM_NM; ++i) {
        CHECK(model.drv.cc_fast[i] == 1);
    }
    all_checked = model;
    for (i = 0; i < GM_NM; ++i) {
        all_checked.drv.cc_fast[i] = 0;
    }
    TEST_CASE("muscles with the solve inline, guarded == all checked (all of gm_data, flags, events), at/in/beyond the box");
    for (n = 0; n < 100000; ++n) {
        static gm_data d1;
        static gm_data d2;
        int far = 0;
        int32_t j;
        d1 = base;
        d1.act_ext_on = 1;
        for (i = 0; i < GM_NM; ++i) {
            const gm_cc_point *b = &model.drv.cc_bound[i];
            d1.act_ext[i] = coord(base.work.act[i], r_to_double(MUSCLE_BOX_ACT), &far);
            d1.mus[i].cc_deg = coord(d1.mus[i].cc_deg, r_to_double(MUSCLE_BOX_ANGLE_DEG) * 0.5, &far);
            d1.mus[i].at.w_dps = coord(d1.mus[i].at.w_dps, r_to_double(b->w_dps), &far);
            d1.mus[i].at.at_nm = coord(d1.mus[i].at.at_nm, r_to_double(b->at_nm), &far);
            d1.mus[i].at.dat_nm = coord(d1.mus[i].at.dat_nm, r_to_double(b->dat_nm), &far);
            d1.mus[i].at.dw_dps = coord(d1.mus[i].at.dw_dps, r_to_double(b->dw_dps), &far);
        }
        for (j = 0; j < GM_NJ; ++j) {
            d1.work.joint_deg[j] = coord(d1.work.joint_deg[j], r_to_double(MUSCLE_BOX_ANGLE_DEG) * 0.5, &far);
            d1.work.joint_dps[j] = coord(d1.work.joint_dps[j], r_to_double(MUSCLE_BOX_RATE_DPS), &far);
        }
        d2 = d1;
        gm_force_muscles(&model, &d1);
        gm_force_muscles(&all_checked, &d2);
        bad += memcmp(&d1, &d2, sizeof d1) != 0;
        flagged += (d2.num.events != base.num.events);
        quiet += !far && (d2.num.events == base.num.events);
        near_flagged += !far && (d2.num.events != base.num.events);
    }
    printf("  100000 states: %ld flagged by the checked form, %ld not far beyond and unflagged, %ld not far beyond and flagged\n",
           flagged, quiet, near_flagged);
    CHECK_MSG(bad == 0, "%ld of 100000 differ", bad);
    CHECK(flagged > 1000);
    CHECK(quiet > 1000);
}

/* The floating-base solve (issue 14, sixth pass; core/linsolve.c): the
 * guarded form (its unchecked attempt, tests of the values it makes, the
 * checked form when one leaves its box) against the checked form, on the
 * mass matrices and right-hand sides of landing states, planted: the
 * right-hand side scaled from 10^-3 to 10^4 times (its box is a sum of
 * 2^20), the angle block's couplings stretched or shrunk (pivots near zero
 * or below: negative ones are replaced), one pivot planted at 10^-10 to 1
 * (small ones leave 1/D's box, and what is made from them the others'),
 * the whole matrix scaled up to 10^4 times. x, the return value, the flags
 * and the event count must be equal; the attempts that completed too. */
/* pivot j of S = A - B Bᵀ / M (its diagonal sd) by an LDLᵀ in double, the
 * test's own */
static double schur_pivot(real_t a[GM_NQ][GM_NQ], const double sd[GM_NQ - 2], int j)
{
    double l[GM_NQ - 2][GM_NQ - 2];
    double dd[GM_NQ - 2];
    double inv_m = r_to_double(model.drv.inv_skeleton_mass);
    int p;
    int q;
    int k;
    for (p = 0; p < GM_NQ - 2; ++p) {
        for (q = 0; q <= p; ++q) {
            double bb = r_to_double(a[0][2 + p]) * r_to_double(a[0][2 + q]) + r_to_double(a[1][2 + p]) * r_to_double(a[1][2 + q]);
            l[p][q] = (p == q) ? sd[p] : (r_to_double(a[2 + p][2 + q]) - bb * inv_m); /* (sd is S's diagonal) */
        }
    }
    for (q = 0; q <= j; ++q) {
        dd[q] = l[q][q];
        for (k = 0; k < q; ++k) {
            dd[q] -= l[q][k] * l[q][k] * dd[k];
        }
        for (p = q + 1; p < GM_NQ - 2; ++p) {
            for (k = 0; k < q; ++k) {
                l[p][q] -= l[p][k] * l[q][k] * dd[k];
            }
            l[p][q] /= dd[q];
        }
    }
    return dd[j];
}

/* a Schur diagonal whose pivot j comes out about delta (from 1e-10 up):
 * tiny pivots leave 1/D's box, and values made from them the others' */
static void solve_plant_pivot(real_t a[GM_NQ][GM_NQ], real_t sd[GM_NQ - 2])
{
    double sdd[GM_NQ - 2];
    /* the last pivot half the time: a tiny one there leaves S positive
     * definite; one before it makes the later pivots negative */
    int j = (check_rand64() & 1u) ? (GM_NQ - 3) : (int)(check_rand64() % (GM_NQ - 2));
    double delta = pow(10.0, check_rand_uniform(-10.0, 0.0));
    int i;
    for (i = 0; i < GM_NQ - 2; ++i) {
        sdd[i] = r_to_double(model.drv.schur_diag[i]);
    }
    sdd[j] += delta - schur_pivot(a, sdd, j);
    sd[j] = r_from_double(sdd[j]);
}

static void solve_plant(const gm_data *src, real_t a[GM_NQ][GM_NQ], real_t b[GM_NQ])
{
    num_status st = { 0u, 0u };
    double sb = pow(10.0, check_rand_uniform(-3.0, 4.0));
    double sa = (check_rand_uniform(0.0, 1.0) < 0.1) ? pow(10.0, check_rand_uniform(0.0, 4.0)) : 1.0;
    int stretch = check_rand_uniform(0.0, 1.0) < 0.3;
    int32_t i;
    int32_t j;
    for (i = 0; i < GM_NQ; ++i) {
        b[i] = r_from_double(r_to_double(r_sub(&st, src->work.force[i], src->work.bias[i])) * sb);
        for (j = 0; j < GM_NQ; ++j) {
            a[i][j] = src->work.mass[i][j];
        }
    }
    for (i = 2; i < GM_NQ; ++i) {
        for (j = 2; j < i; ++j) {
            double f = stretch ? check_rand_uniform(0.7, 1.4) : 1.0;
            a[i][j] = r_from_double(r_to_double(a[i][j]) * f);
            a[j][i] = a[i][j];
        }
    }
    for (i = 0; i < GM_NQ; ++i) {
        for (j = 0; j < GM_NQ; ++j) {
            if ((i >= 2) || (j >= 2)) {
                a[i][j] = r_from_double(r_to_double(a[i][j]) * sa);
            }
        }
    }
}

static void test_solve(void)
{
    static const char *const trials[4] = { "back-somersault", "front-somersault", "handspring", "tsukahara" };
    static gm_data base[4][4];
    long n;
    long bad = 0;
    long done = 0;
    long left = 0;
    long flagged = 0;
    long singular = 0;
    int t;
    int k;
    TEST_CASE("floating-base solve: the range proof holds for the gymnast (model 3)");
    for (t = 0; t < 4; ++t) {
        for (k = 0; k < 4; ++k) {
            landing_state(trials[t], 1 + 45 * k, &base[t][k]);
            CHECK(model.drv.solve_fast == 1);
        }
    }
    TEST_CASE("floating-base solve: the range proof fails for a 1 kg skeleton (t b reaches 2^30)");
    CHECK(linsolve_box_derive(RC(1.0), model.drv.schur_diag) == 0);
    CHECK(linsolve_box_derive(model.drv.inv_skeleton_mass, model.drv.schur_diag) == 1);
    TEST_CASE("floating-base solve guarded == all checked (x, return, flags, events), planted in/at/beyond its boxes");
    for (n = 0; n < 200000; ++n) {
        const gm_data *src = &base[n % 4][(n / 4) % 4];
        real_t a[GM_NQ][GM_NQ];
        real_t b[GM_NQ];
        real_t x1[GM_NQ];
        real_t x2[GM_NQ];
        real_t x3[GM_NQ];
        num_status s1 = { 0u, 0u };
        num_status s2 = { 0u, 0u };
        num_status s3 = { 0u, 0u };
        int r1;
        int r2;
        int r3;
        memset(x1, 0, sizeof x1);
        memset(x2, 0, sizeof x2);
        memset(x3, 0, sizeof x3);
        real_t sd[GM_NQ - 2];
        memcpy(sd, model.drv.schur_diag, sizeof sd);
        solve_plant(src, a, b);
        if (check_rand_uniform(0.0, 1.0) < 0.4) {
            solve_plant_pivot(a, sd); /* (a diagonal lowered: the proof's bound on it still holds) */
        }
        r1 = linsolve_floating_base(&s1, model.drv.solve_fast, model.drv.inv_skeleton_mass, sd, a, b, x1);
        r2 = linsolve_floating_base_checked(&s2, model.drv.inv_skeleton_mass, sd, a, b, x2);
        r3 = linsolve_floating_base_attempt(&s3, model.drv.inv_skeleton_mass, sd, a, b, x3);
        bad += (r1 != r2) || (memcmp(x1, x2, sizeof x1) != 0) || (s1.flags != s2.flags) || (s1.events != s2.events);
        if (r3 >= 0) {
            ++done;
            bad += (r3 != r2) || (memcmp(x3, x2, sizeof x3) != 0) || (s3.flags != s2.flags) || (s3.events != s2.events);
        } else {
            ++left;
        }
        flagged += (s2.events != 0u);
        singular += (r2 == 0);
    }
    printf("  200000 solves: %ld done unchecked, %ld left a box, %ld flagged by the checked form, %ld with a pivot <= 0\n",
           done, left, flagged, singular);
    CHECK_MSG(bad == 0, "%ld of 200000 differ", bad);
    CHECK(done > 50000);
    CHECK(left > 20000);
    CHECK(flagged > 1000);
    CHECK(singular > 1000);
}

int main(void)
{
    test_wobble();
    test_body();
    test_contact();
    test_limits();
    test_rk4();
    test_rk4_update();
    test_outputs_stage();
    test_outputs_state();
    test_muscles();
    test_solve();
#if defined(LM_REAL_DOUBLE)
    return test_summary("test_guarded_d");
#else
    return test_summary("test_guarded");
#endif
}
