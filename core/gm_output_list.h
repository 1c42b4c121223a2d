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
    /* plate under the mat, vertical (zeroed if plate_zeroed) */                                                 \
    R(grf_vert_n, "grf_vert_n", "%.3f")                                                                          \
    /* horizontal force on the gymnast, + in the travel direction */                                             \
    R(grf_horiz_n, "grf_horiz_n", "%.3f")                                                                        \
    /* deepest mat surface point under the foot */                                                               \
    R(mat_def_vert_m, "mat_def_vert_m", "%.6f")                                                                  \
    /* largest |horizontal deformation| of a contact point */                                                    \
    R(mat_def_horiz_m, "mat_def_horiz_m", "%.6f")                                                                \
    /* between the foot and the mat's top layer */                                                               \
    R(foot_mat_force_n, "foot_mat_force_n", "%.3f")                                                              \
    /* its Runge-Kutta average over the step [t, t+dt]: the force that acted (impulse / dt) */                   \
    R(foot_mat_force_step_n, "foot_mat_force_step_n", "%.3f")                                                    \
    /* ankle, knee, hip, shoulder (thesis conventions) */                                                        \
    RA(joint_deg, GM_NJ, "ankle_deg,knee_deg,hip_deg,shoulder_deg", "%.4f")                                      \
    R(mp_deg, "mp_deg", "%.4f")                                                                                  \
    /* trunk to the vertical, + leaning forward */                                                               \
    R(trunk_deg, "trunk_deg", "%.4f")                                                                            \
    RA(com_m, 2, "com_x_m,com_y_m", "%.6f")                                                                      \
    /* [0] in the travel direction */                                                                            \
    RA(com_vel_mps, 2, "com_vx_mps,com_vy_mps", "%.5f")                                                          \
    /* ankle, knee, hip joint reaction (incl. lumped-muscle compression) */                                      \
    RA(jrf_n, 3, "jrf_ankle_n,jrf_knee_n,jrf_hip_n", "%.2f")                                                     \
    /* mid-shank, mid-thigh bending moment (signed) */                                                           \
    RA(bone_torque_nm, 2, "shank_torque_nm,thigh_torque_nm", "%.3f")                                             \
    /* lumped-muscle force (model 3); torque / arm otherwise */                                                  \
    RA(muscle_force_n, GM_NM,                                                                                    \
       "f_ankle_ext_n,f_ankle_flex_n,f_knee_ext_n,f_knee_flex_n,f_hip_ext_n,f_hip_flex_n,f_sh_ext_n,f_sh_flex_n", \
       "%.2f")                                                                                                   \
    /* net muscle torque, extension positive */                                                                  \
    RA(joint_torque_nm, GM_NJ, "tau_ankle_nm,tau_knee_nm,tau_hip_nm,tau_shoulder_nm", "%.3f")                    \
    RA(activation, GM_NM,                                                                                        \
       "act_ankle_ext,act_ankle_flex,act_knee_ext,act_knee_flex,act_hip_ext,act_hip_flex,act_sh_ext,act_sh_flex", \
       "%.4f")                                                                                                   \
    /* distance of each wobbling mass CoM from its rest position on the bone */                                  \
    RA(wobble_disp_m, GM_NW, "wobble_shank_m,wobble_thigh_m,wobble_trunk_m", "%.6f")                             \
    R(energy_kinetic_j, "energy_kinetic_j", "%.3f")                                                              \
    /* gravity, relative to y = 0 */                                                                             \
    R(energy_potential_j, "energy_potential_j", "%.3f")                                                          \
    /* wobble, MP, SEC and mat springs */                                                                        \
    R(energy_elastic_j, "energy_elastic_j", "%.3f")                                                              \
    /* whole body about its CoM (z, + anticlockwise) */                                                          \
    R(angular_momentum_kgm2ps, "angular_momentum_kgm2ps", "%.4f")                                                \
    /* bit i: contact point i loaded (as a number for tracing) */                                                \
    R(contact_flags, "contact_bits", "%.0f")                                                                     \
    /* 1 while the mat is bottomed out under a point */                                                          \
    R(bottomed_out, "bottomed_out", "%.0f")

#endif
