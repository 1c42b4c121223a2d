/*
 * scn_drop.c — drop-test scenarios (core/drop.c) for the target/host
 * determinism test. Models and velocities are Q32.32 constants generated on
 * the host from data/ by tests/target/tools/gen_drop.c (gen_drop.inc): no
 * floating point here.
 *
 *   drop_m4          Table 3.17 set-up: model 4 (three masses, gravity on),
 *                    trial 1541 (5.25 m/s), 10 µs steps, 20000 steps (0.2 s:
 *                    contact, rebound and free flight)
 *   drop_m5_oblique  model 5 with the polynomial horizontal element, oblique
 *                    trial 60lb (5.60 m/s down, 2.60 m/s across), 20000 steps:
 *                    exercises mat_horiz_force, which runs only in contact
 */
#include "core/drop.h"
#include "drop_fields.h"
#include "scenario.h"

#include "gen_drop.inc"

#define DROP_STEPS 20000u

/* ---- drop_m4 ------------------------------------------------------------- */

static drop_data drop_m4_data;

static void drop_m4_init(void)
{
    drop_init(&gen_drop_m4_model, &drop_m4_data, GEN_DROP_M4_V_DOWN_MPS, GEN_DROP_M4_V_HORIZ_MPS);
}

static void drop_m4_step(void)
{
    drop_step(&gen_drop_m4_model, &drop_m4_data);
}

const lm_scenario LM_SCENARIO(drop_m4) = {
    "drop_m4", DROP_STEPS, drop_m4_init, drop_m4_step,
    &drop_m4_data, (uint32_t)sizeof drop_m4_data, drop_data_fields, LM_N_FIELDS(drop_data_fields),
    &gen_drop_m4_model, (uint32_t)sizeof gen_drop_m4_model, drop_model_fields, LM_N_FIELDS(drop_model_fields),
    &drop_m4_data.num, 0,
};

/* ---- drop_m5_oblique ------------------------------------------------------ */

static drop_data drop_m5_data;

static void drop_m5_init(void)
{
    drop_init(&gen_drop_m5_oblique_model, &drop_m5_data, GEN_DROP_M5_OBLIQUE_V_DOWN_MPS,
              GEN_DROP_M5_OBLIQUE_V_HORIZ_MPS);
}

static void drop_m5_step(void)
{
    drop_step(&gen_drop_m5_oblique_model, &drop_m5_data);
}

const lm_scenario LM_SCENARIO(drop_m5_oblique) = {
    "drop_m5_oblique", DROP_STEPS, drop_m5_init, drop_m5_step,
    &drop_m5_data, (uint32_t)sizeof drop_m5_data, drop_data_fields, LM_N_FIELDS(drop_data_fields),
    &gen_drop_m5_oblique_model, (uint32_t)sizeof gen_drop_m5_oblique_model, drop_model_fields,
    LM_N_FIELDS(drop_model_fields),
    &drop_m5_data.num, 0,
};
