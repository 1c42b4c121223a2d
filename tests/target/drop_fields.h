/*
 * drop_fields.h — field tables of core/drop.h's drop_model and drop_data:
 * what the drop scenarios hash (every value of drop_data, in declaration
 * order) and what the model generator prints. Included by tests/target/scn_drop.c
 * and tests/target/tools/gen_drop.c. When drop.h gains a field, add it here; the
 * host layout check (build/target/host/host_run --check-layout, run by
 * tests/sh/target.sh) fails while a value of the struct is not described.
 */
#ifndef LM_DROP_FIELDS_H
#define LM_DROP_FIELDS_H

#include "core/drop.h"
#include "fields.h"

static const lm_field drop_model_fields[] = {
    LM_FIELD(drop_model, vert.n_springs, LM_F_I32),
    LM_FIELD_REPEAT(drop_model, vert.spring[0].law, LM_F_I32, MAT_MAX_SPRINGS, sizeof(mat_spring)),
    LM_FIELD_REPEAT(drop_model, vert.spring[0].stiffness_n_per_m, LM_F_REAL, MAT_MAX_SPRINGS, sizeof(mat_spring)),
    LM_FIELD_REPEAT(drop_model, vert.spring[0].damping, LM_F_REAL, MAT_MAX_SPRINGS, sizeof(mat_spring)),
    LM_FIELD_ARRAY(drop_model, vert.layer_mass_kg, LM_F_REAL),
    LM_FIELD(drop_model, horiz.law, LM_F_I32),
    LM_FIELD(drop_model, horiz.k1, LM_F_REAL),
    LM_FIELD(drop_model, horiz.k2, LM_F_REAL),
    LM_FIELD(drop_model, horiz.k3, LM_F_REAL),
    LM_FIELD(drop_model, horiz.damping_ns_per_m2, LM_F_REAL),
    LM_FIELD(drop_model, impactor_mass_kg, LM_F_REAL),
    LM_FIELD(drop_model, horiz_mass_kg, LM_F_REAL),
    LM_FIELD(drop_model, effective_mat_mass_kg, LM_F_REAL),
    LM_FIELD(drop_model, reported_offset_n, LM_F_REAL),
    LM_FIELD(drop_model, zero_plate, LM_F_I32),
    LM_FIELD(drop_model, gravity_mps2, LM_F_REAL),
    LM_FIELD(drop_model, dt_s, LM_F_REAL),
};

static const lm_field drop_data_fields[] = {
    LM_FIELD(drop_data, num.flags, LM_F_U32),
    LM_FIELD(drop_data, num.events, LM_F_U32),
    LM_FIELD(drop_data, step, LM_F_I32),
    LM_FIELD(drop_data, time_s, LM_F_REAL),
    LM_FIELD_ARRAY(drop_data, mat.disp_m, LM_F_REAL),
    LM_FIELD_ARRAY(drop_data, mat.vel_mps, LM_F_REAL),
    LM_FIELD(drop_data, imp_disp_m, LM_F_REAL),
    LM_FIELD(drop_data, imp_vel_mps, LM_F_REAL),
    LM_FIELD(drop_data, imp_x_m, LM_F_REAL),
    LM_FIELD(drop_data, imp_vx_mps, LM_F_REAL),
    LM_FIELD(drop_data, rest_plate_force_n, LM_F_REAL),
    LM_FIELD_ARRAY(drop_data, spring_force_n, LM_F_REAL),
    LM_FIELD(drop_data, plate_vert_n, LM_F_REAL),
    LM_FIELD(drop_data, plate_horiz_n, LM_F_REAL),
    LM_FIELD(drop_data, top_force_n, LM_F_REAL),
    LM_FIELD(drop_data, in_contact, LM_F_I32),
};

#endif
