/*
 * scn_gm.c — the full gymnast–mat landing (core/gm_*.c) on the target: the
 * four vault landings of data/trials/ × actuator models 1, 2, 3, each for
 * the trial's whole default duration, exactly as `landing simulate --trial
 * NAME --model N` runs it (same model bits, same step count).
 *
 * The twelve models are const Q32.32 structs generated on the host from
 * data/ by tests/target/tools/gen_gm.c (gen_gm.inc), so they live in flash
 * (.rodata); the one gm_data they share is in .bss (the scenarios run one
 * after another, and lm_run re-initialises it through gm_init).
 *
 * Two hashes per landing (tests/target/README.md):
 *   hash   the trace hash: the model once, then every value of gm_data
 *          (state, the step's outputs, the last stage's scratch) after init
 *          and after every step (gm_data_fields)
 *   final  the product's state hash after the last step, the one the host
 *          harness prints as "State hash" (lm_gm_state_hash)
 */
#include "core/gm.h"
#include "gm_fields.h"
#include "scenario.h"

#include "gen_gm.inc"

static gm_data gm_d;

static uint64_t gm_final(void)
{
    return lm_gm_state_hash(&gm_d);
}

/* init/step pair and scenario entry of one generated landing */
#define GM_SCN_FUNCS(id, ID)                                                   \
    static void id##_init(void) { gm_init(&gen_gm_##id##_model, &gm_d); }      \
    static void id##_step(void) { gm_step(&gen_gm_##id##_model, &gm_d); }
#define GM_SCN_BODY(id, ID)                                                    \
    { "gm_" #id, GEN_GM_##ID##_STEPS, id##_init, id##_step,                      \
      &gm_d, (uint32_t)sizeof gm_d, gm_data_fields, LM_N_FIELDS(gm_data_fields), \
      &gen_gm_##id##_model, (uint32_t)sizeof gen_gm_##id##_model, gm_model_fields, \
      LM_N_FIELDS(gm_model_fields), &gm_d.num, gm_final }

GM_SCN_FUNCS(back_somersault_m1, BACK_SOMERSAULT_M1)
GM_SCN_FUNCS(back_somersault_m2, BACK_SOMERSAULT_M2)
GM_SCN_FUNCS(back_somersault_m3, BACK_SOMERSAULT_M3)
GM_SCN_FUNCS(front_somersault_m1, FRONT_SOMERSAULT_M1)
GM_SCN_FUNCS(front_somersault_m2, FRONT_SOMERSAULT_M2)
GM_SCN_FUNCS(front_somersault_m3, FRONT_SOMERSAULT_M3)
GM_SCN_FUNCS(handspring_m1, HANDSPRING_M1)
GM_SCN_FUNCS(handspring_m2, HANDSPRING_M2)
GM_SCN_FUNCS(handspring_m3, HANDSPRING_M3)
GM_SCN_FUNCS(tsukahara_m1, TSUKAHARA_M1)
GM_SCN_FUNCS(tsukahara_m2, TSUKAHARA_M2)
GM_SCN_FUNCS(tsukahara_m3, TSUKAHARA_M3)

/* the registry collects lines starting "const lm_scenario LM_SCENARIO(" */
const lm_scenario LM_SCENARIO(gm_back_somersault_m1) = GM_SCN_BODY(back_somersault_m1, BACK_SOMERSAULT_M1);
const lm_scenario LM_SCENARIO(gm_back_somersault_m2) = GM_SCN_BODY(back_somersault_m2, BACK_SOMERSAULT_M2);
const lm_scenario LM_SCENARIO(gm_back_somersault_m3) = GM_SCN_BODY(back_somersault_m3, BACK_SOMERSAULT_M3);
const lm_scenario LM_SCENARIO(gm_front_somersault_m1) = GM_SCN_BODY(front_somersault_m1, FRONT_SOMERSAULT_M1);
const lm_scenario LM_SCENARIO(gm_front_somersault_m2) = GM_SCN_BODY(front_somersault_m2, FRONT_SOMERSAULT_M2);
const lm_scenario LM_SCENARIO(gm_front_somersault_m3) = GM_SCN_BODY(front_somersault_m3, FRONT_SOMERSAULT_M3);
const lm_scenario LM_SCENARIO(gm_handspring_m1) = GM_SCN_BODY(handspring_m1, HANDSPRING_M1);
const lm_scenario LM_SCENARIO(gm_handspring_m2) = GM_SCN_BODY(handspring_m2, HANDSPRING_M2);
const lm_scenario LM_SCENARIO(gm_handspring_m3) = GM_SCN_BODY(handspring_m3, HANDSPRING_M3);
const lm_scenario LM_SCENARIO(gm_tsukahara_m1) = GM_SCN_BODY(tsukahara_m1, TSUKAHARA_M1);
const lm_scenario LM_SCENARIO(gm_tsukahara_m2) = GM_SCN_BODY(tsukahara_m2, TSUKAHARA_M2);
const lm_scenario LM_SCENARIO(gm_tsukahara_m3) = GM_SCN_BODY(tsukahara_m3, TSUKAHARA_M3);
