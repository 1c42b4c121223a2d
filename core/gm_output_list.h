/*
 * gm_output_list.h — every output of a gymnast–mat step, declared once.
 *
 * GM_OUTPUT_LIST(R, RA) expands, in this order,
 *   R(name, column, format)            for a real_t scalar
 *   RA(name, count, columns, format)   for a real_t array of count
 * where name is the field of the core's gm_outputs (gm_model.h) and of the
 * harness's gm_sample (host/model/gm_spec.h, in doubles), column(s) the
 * trace's CSV column name(s) (comma-separated, one per element) and format
 * the printf conversion of each element in the trace. The order is the
 * struct order, which the Cortex-M hash of the outputs follows
 * (tests/target/gm_fields.h): append new outputs at the end.
 *
 * Adding an output: one line here, and the line of gm_outputs.c that
 * computes it. The struct fields, the conversion to doubles
 * (host/model/gm_run.c), the target's field table and the trace columns
 * (host/cli/cmd_simulate.c) are expanded from this list.
 */
#ifndef LM_GM_OUTPUT_LIST_H
#define LM_GM_OUTPUT_LIST_H

#include "gm_sizes.h"

#define GM_OUTPUT_LIST(R, RA)                                                                                   \
    R(time_s, "t_s", "%.5f")                                                                                     \
    /* [mean] plate under the mat, vertical (zeroed if plate_zeroed) */                                                 \
    R(grf_vert_n, "grf_vert_n", "%.3f")                                                                          \
    /* [mean] horizontal force on the gymnast, + in the travel direction */                                             \
    R(grf_horiz_n, "grf_horiz_n", "%.3f")                                                                        \
    /* deepest mat surface point under the foot */                                                               \
    R(mat_def_vert_m, "mat_def_vert_m", "%.6f")                                                                  \
    /* largest |horizontal deformation| of a contact point */                                                    \
    R(mat_def_horiz_m, "mat_def_horiz_m", "%.6f")                                                                \
    /* [mean] between the foot and the mat's top layer */                                                               \
    R(foot_mat_force_n, "foot_mat_force_n", "%.3f")                                                              \
    /* the same (kept for its readers; it was the only mean when the other forces were stage 0's) */                   \
    R(foot_mat_force_step_n, "foot_mat_force_step_n", "%.3f")                                                    \
    /* ankle, knee, hip, shoulder (thesis conventions) */                                                        \
    RA(joint_deg, GM_NJ, "ankle_deg,knee_deg,hip_deg,shoulder_deg", "%.4f")                                      \
    R(mp_deg, "mp_deg", "%.4f")                                                                                  \
    /* trunk to the vertical, + leaning forward */                                                               \
    R(trunk_deg, "trunk_deg", "%.4f")                                                                            \
    RA(com_m, 2, "com_x_m,com_y_m", "%.6f")                                                                      \
    /* [0] in the travel direction */                                                                            \
    RA(com_vel_mps, 2, "com_vx_mps,com_vy_mps", "%.5f")                                                          \
    /* [mean] ankle, knee, hip joint reaction (incl. lumped-muscle compression): |mean vector| */                                      \
    RA(jrf_n, 3, "jrf_ankle_n,jrf_knee_n,jrf_hip_n", "%.2f")                                                     \
    /* [mean] mid-shank, mid-thigh bending moment (signed) */                                                           \
    RA(bone_torque_nm, 2, "shank_torque_nm,thigh_torque_nm", "%.3f")                                             \
    /* [mean] lumped-muscle force (model 3); torque / arm otherwise */                                                  \
    RA(muscle_force_n, GM_NM,                                                                                    \
       "f_ankle_ext_n,f_ankle_flex_n,f_knee_ext_n,f_knee_flex_n,f_hip_ext_n,f_hip_flex_n,f_sh_ext_n,f_sh_flex_n", \
       "%.2f")                                                                                                   \
    /* [mean] net muscle torque, extension positive */                                                                  \
    RA(joint_torque_nm, GM_NJ, "tau_ankle_nm,tau_knee_nm,tau_hip_nm,tau_shoulder_nm", "%.3f")                    \
    RA(activation, GM_NM,                                                                                        \
       "act_ankle_ext,act_ankle_flex,act_knee_ext,act_knee_flex,act_hip_ext,act_hip_flex,act_sh_ext,act_sh_flex", \
       "%.4f")                                                                                                   \
    /* distance of each wobbling mass CoM from its rest position on the bone */                                  \
    RA(wobble_disp_m, GM_NW, "wobble_shank_m,wobble_thigh_m,wobble_trunk_m", "%.6f")                             \
    /* skeleton, wobbling masses and mat layers */                                                            \
    R(energy_kinetic_j, "energy_kinetic_j", "%.3f")                                                              \
    /* gravity, relative to y = 0 */                                                                             \
    R(energy_potential_j, "energy_potential_j", "%.3f")                                                          \
    /* wobble, MP, SEC, joint-stop and mat springs (incl. bottoming out) */                                                                        \
    R(energy_elastic_j, "energy_elastic_j", "%.3f")                                                              \
    /* whole body about its CoM (z, + anticlockwise) */                                                          \
    R(angular_momentum_kgm2ps, "angular_momentum_kgm2ps", "%.5f")                                                \
    /* [mean] moment of the contact forces about the whole-body CoM (z) */                                       \
    R(torque_com_ext_nm, "torque_com_ext_nm", "%.4f")                                                            \
    /* [mean] power the muscles put in: torque generators (model 1), contractile components (2, 3) */           \
    R(power_active_w, "power_active_w", "%.3f")                                                                  \
    /* [mean] power of the dampers, contact friction, the mat springs' compression-only clamp (<= 0) */         \
    R(power_passive_w, "power_passive_w", "%.3f")                                                                \
    /* elastic energy of the horizontal mat element changed when the contact anchors moved at t */              \
    R(energy_reanchor_j, "energy_reanchor_j", "%.6f")                                                            \
    /* [any] bit i: contact point i loaded (as a number for tracing) */                                                \
    R(contact_flags, "contact_bits", "%.0f")                                                                     \
    /* [any] 1 while the mat is bottomed out under a point */                                                          \
    R(bottomed_out, "bottomed_out", "%.0f")

#endif
