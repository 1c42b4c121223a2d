/*
 * gm_fields.h — field tables of the gymnast–mat model (core/gm_model.h):
 *
 *   gm_model_fields   every value of gm_model: what tests/target/tools/gen_gm.c
 *                     prints as the flash-resident const model and what the
 *                     target folds into the trace hash once
 *   gm_data_fields    every value of gm_data (integration state, outputs,
 *                     the last stage's scratch): folded after init and after
 *                     every step, so the trace hash covers each step's outputs
 *   lm_gm_state_hash  the product's final state hash, value for value the
 *                     one host/model/gm_build.c gm_state_hash() computes (the hash
 *                     `landing simulate` prints as "State hash")
 *
 * Included by tests/target/scn_gm.c and tests/target/tools/gen_gm.c. When gm_model.h
 * gains a field, add it here: `host_run --check-layout` (tests/sh/target.sh)
 * fails while a value of either struct is not described.
 *
 * Designators: modelgen.c replaces the FIRST "[0]" of a repeated field's
 * name by the element index, so every repeat here runs over the OUTERMOST
 * array and inner indices are written out (one entry per inner index).
 */
#ifndef LM_GM_FIELDS_H
#define LM_GM_FIELDS_H

#include "core/gm_model.h"
#include "fields.h"

#define GMF_I(m) LM_FIELD(gm_model, m, LM_F_I32)
#define GMF_R(m) LM_FIELD(gm_model, m, LM_F_REAL)
#define GMF_IA(m) LM_FIELD_ARRAY(gm_model, m, LM_F_I32)
#define GMF_RA(m) LM_FIELD_ARRAY(gm_model, m, LM_F_REAL)
/* member `first` of each element of an array of structs of type T */
#define GMF_IR(first, n, T) LM_FIELD_REPEAT(gm_model, first, LM_F_I32, n, sizeof(T))
#define GMF_RR(first, n, T) LM_FIELD_REPEAT(gm_model, first, LM_F_REAL, n, sizeof(T))
#define GMF_MUS(m) GMF_RR(mus[0].m, GM_NM, gm_muscle_params)
#define GMF_COL_SPRING(i)                                                         \
    GMF_IR(mat_col[0].spring[i].law, GM_NC, mat_vert),                            \
    GMF_RR(mat_col[0].spring[i].stiffness_n_per_m, GM_NC, mat_vert),              \
    GMF_RR(mat_col[0].spring[i].damping, GM_NC, mat_vert)

static const lm_field gm_model_fields[] = {
    GMF_I(actuator_model),
    GMF_I(on.gravity),
    GMF_I(on.damping),
    GMF_I(on.muscles),
    GMF_I(on.contact),
    GMF_I(on.wobble),
    GMF_R(dt_s),
    GMF_R(gravity_mps2),
    GMF_RR(body[0].mass_kg, GM_NB, gm_body_params),
    GMF_RR(body[0].inertia_kgm2, GM_NB, gm_body_params),
    GMF_RR(body[0].com.u_m, GM_NB, gm_body_params),
    GMF_RR(body[0].com.v_m, GM_NB, gm_body_params),
    GMF_RR(body[0].distal.u_m, GM_NB, gm_body_params),
    GMF_RR(body[0].distal.v_m, GM_NB, gm_body_params),
    GMF_R(shoulder_on_trunk.u_m),
    GMF_R(shoulder_on_trunk.v_m),
    GMF_IR(wob[0].bone, GM_NW, gm_wobble_params),
    GMF_RR(wob[0].mass_kg, GM_NW, gm_wobble_params),
    GMF_RR(wob[0].inertia_kgm2, GM_NW, gm_wobble_params),
    GMF_RR(wob[0].com.u_m, GM_NW, gm_wobble_params),
    GMF_RR(wob[0].com.v_m, GM_NW, gm_wobble_params),
    GMF_RR(wob[0].end[0].u_m, GM_NW, gm_wobble_params),
    GMF_RR(wob[0].end[0].v_m, GM_NW, gm_wobble_params),
    GMF_RR(wob[0].end[1].u_m, GM_NW, gm_wobble_params),
    GMF_RR(wob[0].end[1].v_m, GM_NW, gm_wobble_params),
    GMF_RR(wob[0].stiffness_n_per_m3, GM_NW, gm_wobble_params),
    GMF_RR(wob[0].damping_ns_per_m, GM_NW, gm_wobble_params),
    GMF_IR(joint[0].parent, GM_NJ, gm_joint_params),
    GMF_IR(joint[0].child, GM_NJ, gm_joint_params),
    GMF_IR(joint[0].sign, GM_NJ, gm_joint_params),
    GMF_RR(joint[0].offset_deg, GM_NJ, gm_joint_params),
    GMF_I(mp_joint.parent),
    GMF_I(mp_joint.child),
    GMF_I(mp_joint.sign),
    GMF_R(mp_joint.offset_deg),
    GMF_R(mp_stiffness_nm_per_rad),
    GMF_R(mp_damping_nms_per_rad),
    GMF_R(mp_rest_deg),
    GMF_MUS(fn.t0_nm),
    GMF_MUS(fn.wmax_dps),
    GMF_MUS(fn.wc_dps),
    GMF_MUS(fn.amin),
    GMF_MUS(fn.m_dps),
    GMF_MUS(fn.w1_dps),
    GMF_MUS(fn.r_per_deg2),
    GMF_MUS(fn.opt_deg),
    GMF_MUS(fn.r_long_per_deg2),
    GMF_IR(mus[0].fn.long_above, GM_NM, gm_muscle_params),
    GMF_MUS(fn.tc_nm),
    GMF_MUS(fn.c_nm_dps),
    GMF_MUS(fn.tmax_nm),
    GMF_MUS(fn.we_dps),
    GMF_MUS(fn.amid),
    GMF_MUS(fn.ecc_num_nm_dps),
    GMF_MUS(act.start),
    GMF_MUS(act.end),
    GMF_MUS(act.duration_s),
    GMF_MUS(act.inv_duration_per_s),
    GMF_MUS(act.delay_s),
    GMF_MUS(sec_nm_per_deg),
    GMF_MUS(sec_nms_per_deg),
    GMF_MUS(moment_arm_m),
    GMF_IR(mus[0].lumped, GM_NM, gm_muscle_params),
    GMF_R(angle_factor_floor),
    GMF_R(cc_speed_limit_dps),
    GMF_RA(limit_min_deg),
    GMF_RA(limit_max_deg),
    GMF_RA(limit_k_nm_per_deg),
    GMF_RA(limit_c_nms_per_deg),
    GMF_RA(limit_c_max_nms_per_deg),
    GMF_R(hold_nm_per_rad),
    GMF_R(hold_nms_per_rad),
    GMF_RA(hold_angle_deg),
    GMF_I(mat.n_springs),
    GMF_IR(mat.spring[0].law, MAT_MAX_SPRINGS, mat_spring),
    GMF_RR(mat.spring[0].stiffness_n_per_m, MAT_MAX_SPRINGS, mat_spring),
    GMF_RR(mat.spring[0].damping, MAT_MAX_SPRINGS, mat_spring),
    GMF_RA(mat.layer_mass_kg),
    GMF_IR(mat_col[0].n_springs, GM_NC, mat_vert),
    GMF_COL_SPRING(0),
    GMF_COL_SPRING(1),
    GMF_COL_SPRING(2),
    GMF_COL_SPRING(3),
    GMF_RR(mat_col[0].layer_mass_kg[0], GM_NC, mat_vert),
    GMF_RR(mat_col[0].layer_mass_kg[1], GM_NC, mat_vert),
    GMF_RR(mat_col[0].layer_mass_kg[2], GM_NC, mat_vert),
    GMF_I(mat_h.law),
    GMF_R(mat_h.k1),
    GMF_R(mat_h.k2),
    GMF_R(mat_h.k3),
    GMF_R(mat_h.damping_ns_per_m2),
    GMF_IR(contact[0].body, GM_NC, gm_contact_params),
    GMF_RR(contact[0].at.u_m, GM_NC, gm_contact_params),
    GMF_RR(contact[0].at.v_m, GM_NC, gm_contact_params),
    GMF_RR(contact[0].vert_share, GM_NC, gm_contact_params),
    GMF_RR(contact[0].horiz_share, GM_NC, gm_contact_params),
    GMF_R(friction_coeff),
    GMF_R(mat_depth_m),
    GMF_R(bottom_onset_m),
    GMF_R(bottom_n_per_m),
    GMF_I(plate_zeroed),
    GMF_R(rest_plate_force_n),
    GMF_R(half_bone_inertia_frac),
    GMF_IA(parent),
    GMF_IR(ancestor[0][0], GM_NB, int32_t[GM_NB]),
    GMF_IR(ancestor[0][1], GM_NB, int32_t[GM_NB]),
    GMF_IR(ancestor[0][2], GM_NB, int32_t[GM_NB]),
    GMF_IR(ancestor[0][3], GM_NB, int32_t[GM_NB]),
    GMF_IR(ancestor[0][4], GM_NB, int32_t[GM_NB]),
    GMF_IR(ancestor[0][5], GM_NB, int32_t[GM_NB]),
    GMF_RA(subtree_mass_kg),
    GMF_R(skeleton_mass_kg),
    GMF_R(total_mass_kg),
    GMF_RA(mus_a_lo),
    GMF_RA(mus_a_hi),
    GMF_RA(mus_a_zero),
    GMF_RA(q0),
    GMF_RA(qd0),
    GMF_R(travel_sign),
    /* optional physics (core/gm_extra.h), all zero in the thesis model */
    GMF_I(extra.joint_damping_on),
    GMF_RA(extra.joint_damping_nms_per_deg),
    GMF_IR(extra.series[0].on, GM_NC, gm_series_elem),
    GMF_IR(extra.series[0].has_pad, GM_NC, gm_series_elem),
    GMF_RR(extra.series[0].c1_n_per_mm, GM_NC, gm_series_elem),
    GMF_RR(extra.series[0].c3_n_per_mm3, GM_NC, gm_series_elem),
    GMF_RR(extra.series[0].c5_n_per_mm5, GM_NC, gm_series_elem),
    GMF_RR(extra.series[0].c7_n_per_mm7, GM_NC, gm_series_elem),
    GMF_RR(extra.series[0].damping_n_s_per_mm2, GM_NC, gm_series_elem),
    GMF_RR(extra.series[0].max_mm, GM_NC, gm_series_elem),
    GMF_RR(extra.series[0].compliance_mm_per_n, GM_NC, gm_series_elem),
    /* constants of the step (gm_derived) */
    GMF_R(drv.inv_skeleton_mass),
    GMF_R(drv.inv_total_mass),
    GMF_RA(drv.mass_diag),
    GMF_RA(drv.schur_diag),
    GMF_RR(drv.at_zero[0][0].w_dps, GM_NM, gm_cc_point[2]),
    GMF_RR(drv.at_zero[0][0].at_nm, GM_NM, gm_cc_point[2]),
    GMF_RR(drv.at_zero[0][0].dat_nm, GM_NM, gm_cc_point[2]),
    GMF_RR(drv.at_zero[0][0].dw_dps, GM_NM, gm_cc_point[2]),
    GMF_RR(drv.at_zero[0][1].w_dps, GM_NM, gm_cc_point[2]),
    GMF_RR(drv.at_zero[0][1].at_nm, GM_NM, gm_cc_point[2]),
    GMF_RR(drv.at_zero[0][1].dat_nm, GM_NM, gm_cc_point[2]),
    GMF_RR(drv.at_zero[0][1].dw_dps, GM_NM, gm_cc_point[2]),
    GMF_RR(drv.cc_branch[0][0].base_nm, GM_NM, gm_cc_branch[2]),
    GMF_RR(drv.cc_branch[0][0].num_nm_dps, GM_NM, gm_cc_branch[2]),
    GMF_RR(drv.cc_branch[0][0].k1_dps, GM_NM, gm_cc_branch[2]),
    GMF_RR(drv.cc_branch[0][0].msig_dps, GM_NM, gm_cc_branch[2]),
    GMF_RR(drv.cc_branch[0][1].base_nm, GM_NM, gm_cc_branch[2]),
    GMF_RR(drv.cc_branch[0][1].num_nm_dps, GM_NM, gm_cc_branch[2]),
    GMF_RR(drv.cc_branch[0][1].k1_dps, GM_NM, gm_cc_branch[2]),
    GMF_RR(drv.cc_branch[0][1].msig_dps, GM_NM, gm_cc_branch[2]),
    GMF_RA(drv.inv_moment_arm),
    GMF_RR(drv.wob_off[0][0].u_m, GM_NW, gm_point[2]),
    GMF_RR(drv.wob_off[0][0].v_m, GM_NW, gm_point[2]),
    GMF_RR(drv.wob_off[0][1].u_m, GM_NW, gm_point[2]),
    GMF_RR(drv.wob_off[0][1].v_m, GM_NW, gm_point[2]),
    GMF_RA(drv.wob_weight_n),
    GMF_RR(drv.first_moment_body[0].u_m, GM_NB, gm_point),
    GMF_RR(drv.first_moment_body[0].v_m, GM_NB, gm_point),
    GMF_RA(drv.inv_wob_mass),
    GMF_RA(drv.inv_wob_inertia),
    GMF_RR(drv.inv_layer_mass[0][0], GM_NC, real_t[MAT_MAX_MASSES]),
    GMF_RR(drv.inv_layer_mass[0][1], GM_NC, real_t[MAT_MAX_MASSES]),
    GMF_RR(drv.inv_layer_mass[0][2], GM_NC, real_t[MAT_MAX_MASSES]),
    GMF_RA(drv.bottom_k),
    GMF_RA(drv.residual_tol_nm),
    GMF_RR(drv.cc_bound[0].w_dps, GM_NM, gm_cc_point),
    GMF_RR(drv.cc_bound[0].at_nm, GM_NM, gm_cc_point),
    GMF_RR(drv.cc_bound[0].dat_nm, GM_NM, gm_cc_point),
    GMF_RR(drv.cc_bound[0].dw_dps, GM_NM, gm_cc_point),
    GMF_IA(drv.cc_fast),
    GMF_IA(drv.wob_fast),
    GMF_I(drv.body_fast),
    GMF_IA(drv.contact_fast),
    GMF_I(drv.limits_fast),
    GMF_I(drv.rk4_fast),
    GMF_I(drv.outputs_fast),
    GMF_I(drv.momenta_fast),
    GMF_I(drv.solve_fast),
};

#define GDF_U(m) LM_FIELD(gm_data, m, LM_F_U32)
#define GDF_I(m) LM_FIELD(gm_data, m, LM_F_I32)
#define GDF_R(m) LM_FIELD(gm_data, m, LM_F_REAL)
#define GDF_IA(m) LM_FIELD_ARRAY(gm_data, m, LM_F_I32)
#define GDF_RA(m) LM_FIELD_ARRAY(gm_data, m, LM_F_REAL)
#define GDF_RR(first, n, T) LM_FIELD_REPEAT(gm_data, first, LM_F_REAL, n, sizeof(T))
#define GDF_OUT(name, column, format) GDF_R(out.name),
#define GDF_OUT_ARRAY(name, count, columns, format) GDF_RA(out.name),
/* an array of gm_vec: its x and its y members */
#define GDF_VEC(m, n) GDF_RR(m[0].x, n, gm_vec), GDF_RR(m[0].y, n, gm_vec)

static const lm_field gm_data_fields[] = {
    GDF_U(num.flags),
    GDF_U(num.events),
    GDF_U(flags),
    GDF_I(step),
    GDF_R(time_s),
    GDF_RA(q),
    GDF_RA(qd),
    GDF_RA(qdd),
    GDF_RR(wob_pos[0][0], GM_NW, real_t[3]),
    GDF_RR(wob_pos[0][1], GM_NW, real_t[3]),
    GDF_RR(wob_pos[0][2], GM_NW, real_t[3]),
    GDF_RR(wob_vel[0][0], GM_NW, real_t[3]),
    GDF_RR(wob_vel[0][1], GM_NW, real_t[3]),
    GDF_RR(wob_vel[0][2], GM_NW, real_t[3]),
    GDF_RR(mat[0].disp_m[0], GM_NC, mat_vert_state),
    GDF_RR(mat[0].disp_m[1], GM_NC, mat_vert_state),
    GDF_RR(mat[0].disp_m[2], GM_NC, mat_vert_state),
    GDF_RR(mat[0].vel_mps[0], GM_NC, mat_vert_state),
    GDF_RR(mat[0].vel_mps[1], GM_NC, mat_vert_state),
    GDF_RR(mat[0].vel_mps[2], GM_NC, mat_vert_state),
    GDF_RA(anchor_x_m),
    GDF_IA(in_contact),
    GDF_I(stage),
    GDF_RR(mus[0].cc_deg, GM_NM, gm_muscle_state),
    GDF_RR(mus[0].a_prev, GM_NM, gm_muscle_state),
    GDF_RR(mus[0].at.w_dps, GM_NM, gm_muscle_state),
    GDF_RR(mus[0].at.at_nm, GM_NM, gm_muscle_state),
    GDF_RR(mus[0].at.dat_nm, GM_NM, gm_muscle_state),
    GDF_RR(mus[0].at.dw_dps, GM_NM, gm_muscle_state),
    LM_FIELD_REPEAT(gm_data, mus[0].branch, LM_F_I32, GM_NM, sizeof(gm_muscle_state)),
    GDF_I(act_ext_on),
    GDF_RA(act_ext),
    /* the step's outputs, in the order of core/gm_output_list.h */
    GM_OUTPUT_LIST(GDF_OUT, GDF_OUT_ARRAY)
    GDF_U(out.flags),
    /* the last Runge-Kutta stage's scratch */
    GDF_RA(work.cs),
    GDF_RA(work.sn),
    GDF_VEC(work.origin, GM_NB),
    GDF_VEC(work.origin_vel, GM_NB),
    GDF_VEC(work.origin_bias, GM_NB),
    GDF_VEC(work.to_distal, GM_NB),
    GDF_VEC(work.to_com, GM_NB),
    GDF_VEC(work.com_bias, GM_NB),
    GDF_VEC(work.com_acc, GM_NB),
    GDF_VEC(work.first_moment, GM_NB),
    GDF_RR(work.mass[0][0], GM_NQ, real_t[GM_NQ]),
    GDF_RR(work.mass[0][1], GM_NQ, real_t[GM_NQ]),
    GDF_RR(work.mass[0][2], GM_NQ, real_t[GM_NQ]),
    GDF_RR(work.mass[0][3], GM_NQ, real_t[GM_NQ]),
    GDF_RR(work.mass[0][4], GM_NQ, real_t[GM_NQ]),
    GDF_RR(work.mass[0][5], GM_NQ, real_t[GM_NQ]),
    GDF_RR(work.mass[0][6], GM_NQ, real_t[GM_NQ]),
    GDF_RR(work.mass[0][7], GM_NQ, real_t[GM_NQ]),
    GDF_RA(work.force),
    GDF_RA(work.bias),
    GDF_RR(work.wob_force[0][0].x, GM_NW, gm_vec[2]),
    GDF_RR(work.wob_force[0][0].y, GM_NW, gm_vec[2]),
    GDF_RR(work.wob_force[0][1].x, GM_NW, gm_vec[2]),
    GDF_RR(work.wob_force[0][1].y, GM_NW, gm_vec[2]),
    GDF_VEC(work.wob_acc, GM_NW),
    GDF_RA(work.wob_alpha),
    GDF_VEC(work.contact_force, GM_NC),
    GDF_RA(work.joint_deg),
    GDF_RA(work.joint_dps),
    GDF_RA(work.act),
    GDF_RA(work.joint_torque),
    GDF_R(work.mp_torque),
    GDF_RA(work.limit_torque),
    GDF_RA(work.muscle_force),
    GDF_RA(work.cc_rate_dps),
    GDF_RR(work.layer_acc[0][0], GM_NC, real_t[MAT_MAX_MASSES]),
    GDF_RR(work.layer_acc[0][1], GM_NC, real_t[MAT_MAX_MASSES]),
    GDF_RR(work.layer_acc[0][2], GM_NC, real_t[MAT_MAX_MASSES]),
    GDF_RR(work.spring_force[0][0], GM_NC, real_t[MAT_MAX_SPRINGS]),
    GDF_RR(work.spring_force[0][1], GM_NC, real_t[MAT_MAX_SPRINGS]),
    GDF_RR(work.spring_force[0][2], GM_NC, real_t[MAT_MAX_SPRINGS]),
    GDF_RR(work.spring_force[0][3], GM_NC, real_t[MAT_MAX_SPRINGS]),
    GDF_RA(work.slip_ratio),
    GDF_VEC(work.contact_pos, GM_NC),
    GDF_VEC(work.contact_vel, GM_NC),
    GDF_RA(work.contact_z),
    GDF_RA(work.bottom_force),
    GDF_RA(work.contact_xrel),
    GDF_RR(work.wob_r2[0][0], GM_NW, real_t[2]),
    GDF_RR(work.wob_r2[0][1], GM_NW, real_t[2]),
    GDF_RA(work.sec_deg),
    GDF_RR(work.layer_z[0][0], GM_NC, real_t[MAT_MAX_SPRINGS]),
    GDF_RR(work.layer_z[0][1], GM_NC, real_t[MAT_MAX_SPRINGS]),
    GDF_RR(work.layer_z[0][2], GM_NC, real_t[MAT_MAX_SPRINGS]),
    GDF_RR(work.layer_z[0][3], GM_NC, real_t[MAT_MAX_SPRINGS]),
    GDF_R(work.power_active_w),
    GDF_R(work.power_passive_w),
    GDF_R(work.reanchor_j),
    GDF_VEC(work.jrf_sum, 3),
    GDF_I(work.contact_any),
    GDF_I(work.bottomed_any),
};

/* The final state hash of a landing, as host/model/gm_run.c gm_state_hash()
 * computes it (FNV-1a 64 over the raw bytes of q, qd, wob_pos, wob_vel,
 * each mat column's disp_m then vel_mps, anchor_x_m, and each muscle's
 * cc_deg then a_prev). That function folds memory; this one folds values
 * least significant byte first — the same bytes on the little-endian
 * x86-64 and Cortex-M. tests/target/tools/gen_gm.c checks the two agree on the
 * host for every generated landing. Keep both in step. */
static inline uint64_t lm_gm_state_hash(const gm_data *d)
{
    uint64_t h = LM_FNV64_OFFSET;
    int32_t i;
    int32_t k;
    for (i = 0; i < GM_NQ; ++i) {
        h = lm_fnv_u64(h, (uint64_t)d->q[i]);
    }
    for (i = 0; i < GM_NQ; ++i) {
        h = lm_fnv_u64(h, (uint64_t)d->qd[i]);
    }
    for (i = 0; i < GM_NW; ++i) {
        for (k = 0; k < 3; ++k) {
            h = lm_fnv_u64(h, (uint64_t)d->wob_pos[i][k]);
        }
    }
    for (i = 0; i < GM_NW; ++i) {
        for (k = 0; k < 3; ++k) {
            h = lm_fnv_u64(h, (uint64_t)d->wob_vel[i][k]);
        }
    }
    for (i = 0; i < GM_NC; ++i) {
        for (k = 0; k < MAT_MAX_MASSES; ++k) {
            h = lm_fnv_u64(h, (uint64_t)d->mat[i].disp_m[k]);
        }
        for (k = 0; k < MAT_MAX_MASSES; ++k) {
            h = lm_fnv_u64(h, (uint64_t)d->mat[i].vel_mps[k]);
        }
    }
    for (i = 0; i < GM_NC; ++i) {
        h = lm_fnv_u64(h, (uint64_t)d->anchor_x_m[i]);
    }
    for (i = 0; i < GM_NM; ++i) {
        h = lm_fnv_u64(h, (uint64_t)d->mus[i].cc_deg);
        h = lm_fnv_u64(h, (uint64_t)d->mus[i].a_prev);
    }
    return h;
}

#endif
