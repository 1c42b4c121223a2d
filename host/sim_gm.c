/*
 * sim_gm.c — the bridge between the harness (doubles) and the core's
 * gymnast–mat model in one number type; compiled once per build of the
 * core, giving gm_build_q/gm_run_q and gm_build_d/gm_run_d (sim_gm.h).
 *
 * gm_build turns the thesis-unit description into the core's const model:
 * body frames, the combined arm, the per-model muscle parameters, mat and
 * contacts. Every conversion to the number type happens here.
 */
#include "sim_gm.h"

#include <math.h>
#include <string.h>

#include "../core/gm.h"
#include "sim_gm_core.h"
#include "sim_gm_extra.h"

#define gm_run LM_NS(gm_run)

static gm_point pt(double u, double v)
{
    gm_point p;
    p.u_m = r_from_double(u);
    p.v_m = r_from_double(v);
    return p;
}

static void set_body(gm_body_params *b, double mass, double inertia, gm_point com, gm_point distal)
{
    b->mass_kg = r_from_double(mass);
    b->inertia_kgm2 = r_from_double(inertia);
    b->com = com;
    b->distal = distal;
}

/* a wobbling mass locked to its bone (switch off): one rigid body */
static void merge(double *mass, double *inertia, double *com_u, double wm, double wi, double wcom_u)
{
    double m = *mass + wm;
    double c = (*mass * *com_u + wm * wcom_u) / m;
    double i = *inertia + *mass * (*com_u - c) * (*com_u - c) + wi + wm * (wcom_u - c) * (wcom_u - c);
    *mass = m;
    *inertia = i;
    *com_u = c;
}

static void set_ninep(gm_ninep *fn, const gm_spec_ninep *s, int muscle_angle, int flexor)
{
    /* the longer side: in muscle angle (models 2, 3) the CC angle grows as
     * the muscle lengthens for both extensors and flexors; in joint angle
     * an extensor lengthens as the joint flexes (angle below the optimum) */
    fn->long_above = muscle_angle ? 1 : (flexor ? 1 : 0);
    fn->r_long_per_deg2 = r_from_double(muscle_angle ? s->r_long_muscle_per_deg2 : s->r_long_joint_per_deg2);
    fn->t0_nm = r_from_double(s->t0_nm);
    fn->wmax_dps = r_from_double(s->wmax_dps);
    fn->wc_dps = r_from_double(s->wc_dps);
    fn->amin = r_from_double(s->amin);
    fn->m_dps = r_from_double(s->m_dps);
    fn->w1_dps = r_from_double(s->w1_dps);
    fn->r_per_deg2 = r_from_double(muscle_angle ? s->r_muscle_per_deg2 : s->r_joint_per_deg2);
    fn->opt_deg = r_from_double(muscle_angle ? s->opt_muscle_deg : s->opt_joint_deg);
}

static gm_joint_params jp(int32_t parent, int32_t child, int32_t sign, double offset_deg)
{
    gm_joint_params j;
    j.parent = parent;
    j.child = child;
    j.sign = sign;
    j.offset_deg = r_from_double(offset_deg);
    return j;
}

void gm_build(const gm_spec *s, gm_model *m)
{
    const double deg = M_PI / 180.0;
    double shank_m = s->shank.mass_kg, shank_i = s->shank.inertia_kgm2;
    double thigh_m = s->thigh.mass_kg, thigh_i = s->thigh.inertia_kgm2;
    double trunk_m = s->trunk.mass_kg, trunk_i = s->trunk.inertia_kgm2;
    /* body-frame positions along each axis (origins: ankle, knee, hip) */
    double shank_com = s->shank.length_m - s->shank.com_from_proximal_m;
    double thigh_com = s->thigh.length_m - s->thigh.com_from_proximal_m;
    double trunk_com = s->trunk.com_from_proximal_m;
    double wsh_com = s->shank.length_m - s->wob_shank.com_from_proximal_m;
    double wth_com = s->thigh.length_m - s->wob_thigh.com_from_proximal_m;
    double wtr_com = s->wob_trunk.com_from_proximal_m;
    double heel_u = -s->foot_heel_to_mp_m;
    int i;
    memset(m, 0, sizeof *m);
    m->actuator_model = s->actuator_model;
    m->on.gravity = s->gravity_on;
    m->on.damping = s->damping_on;
    m->on.muscles = s->muscles_on;
    m->on.contact = s->contact_on;
    m->on.wobble = s->wobble_on;
    m->dt_s = r_from_double(s->dt_s);
    m->gravity_mps2 = r_from_double(s->gravity_on ? s->gravity_mps2 : 0.0);
    if (!s->wobble_on) {
        merge(&shank_m, &shank_i, &shank_com, s->wob_shank.mass_kg, s->wob_shank.inertia_kgm2, wsh_com);
        merge(&thigh_m, &thigh_i, &thigh_com, s->wob_thigh.mass_kg, s->wob_thigh.inertia_kgm2, wth_com);
        merge(&trunk_m, &trunk_i, &trunk_com, s->wob_trunk.mass_kg, s->wob_trunk.inertia_kgm2, wtr_com);
    }
    /* toes: origin MP, axis to the toe tip */
    set_body(&m->body[GM_TOES], s->toes.mass_kg, s->toes.inertia_kgm2, pt(s->toes.com_from_proximal_m, 0.0),
             pt(s->toes.length_m, 0.0));
    /* foot: origin MP, axis heel -> MP (the sole), the ankle above the sole */
    set_body(&m->body[GM_FOOT], s->foot.mass_kg, s->foot.inertia_kgm2,
             pt(heel_u + s->foot.com_from_proximal_m, s->foot_com_height_m),
             pt(heel_u + s->ankle_from_heel_m, s->ankle_height_m));
    set_body(&m->body[GM_SHANK], shank_m, shank_i, pt(shank_com, 0.0), pt(s->shank.length_m, 0.0));
    set_body(&m->body[GM_THIGH], thigh_m, thigh_i, pt(thigh_com, 0.0), pt(s->thigh.length_m, 0.0));
    set_body(&m->body[GM_TRUNK], trunk_m, trunk_i, pt(trunk_com, 0.0), pt(s->shoulder_from_hip_m, 0.0));
    m->shoulder_on_trunk = m->body[GM_TRUNK].distal;
    {
        /* arm: upper arm + forearm/hand rigid at the elbow angle; elbow
         * flexion turns the forearm anteriorly (+ about z for a gymnast
         * facing +x with the arm hanging) */
        double beta = (180.0 - s->td.elbow_deg) * deg;
        double mu = s->upper_arm.mass_kg;
        double mf = s->forearm.mass_kg;
        double fu = s->upper_arm.length_m + s->forearm.com_from_proximal_m * cos(beta);
        double fv = s->forearm.com_from_proximal_m * sin(beta);
        double cu = (mu * s->upper_arm.com_from_proximal_m + mf * fu) / (mu + mf);
        double cv = (mf * fv) / (mu + mf);
        double du = s->upper_arm.com_from_proximal_m - cu;
        double inertia = s->upper_arm.inertia_kgm2 + mu * (du * du + cv * cv) + s->forearm.inertia_kgm2 +
                         mf * ((fu - cu) * (fu - cu) + (fv - cv) * (fv - cv));
        set_body(&m->body[GM_ARM], mu + mf, inertia, pt(cu, cv), pt(s->upper_arm.length_m, 0.0));
    }
    /* wobbling masses: attached at both ends of the bone (the thesis gives
     * wobble lengths 2 mm shorter than the bones; the ends are taken at the
     * joints) */
    {
        const gm_spec_wobble *ws[3] = { &s->wob_shank, &s->wob_thigh, &s->wob_trunk };
        const int32_t bones[3] = { GM_SHANK, GM_THIGH, GM_TRUNK };
        const double com_u[3] = { wsh_com, wth_com, wtr_com };
        const double len[3] = { s->shank.length_m, s->thigh.length_m, s->trunk.length_m };
        for (i = 0; i < GM_NW; ++i) {
            gm_wobble_params *w = &m->wob[i];
            w->bone = bones[i];
            w->mass_kg = r_from_double(ws[i]->mass_kg);
            w->inertia_kgm2 = r_from_double(ws[i]->inertia_kgm2);
            w->com = pt(com_u[i], 0.0);
            w->end[0] = pt(0.0, 0.0);
            w->end[1] = pt(len[i], 0.0);
            w->stiffness_n_per_m3 = r_from_double(ws[i]->stiffness_n_per_m3);
            w->damping_ns_per_m = r_from_double(s->damping_on ? ws[i]->damping_ns_per_m : 0.0);
        }
    }
    /* joints: θ = offset + sign (φchild - φparent), thesis conventions
     * (gm_model.h): ankle φshank - φfoot; knee 180 - (φthigh - φshank);
     * hip 180 + (φtrunk - φthigh); shoulder, as an extension-positive
     * "joint angle", 360 - (φarm - φtrunk) = 180 - (flexion); MP 180 - (φtoes - φfoot) */
    m->joint[GM_J_ANKLE] = jp(GM_FOOT, GM_SHANK, 1, 0.0);
    m->joint[GM_J_KNEE] = jp(GM_SHANK, GM_THIGH, -1, 180.0);
    m->joint[GM_J_HIP] = jp(GM_THIGH, GM_TRUNK, 1, 180.0);
    m->joint[GM_J_SHOULDER] = jp(GM_TRUNK, GM_ARM, -1, 360.0);
    m->mp_joint = jp(GM_FOOT, GM_TOES, -1, 180.0);
    m->mp_stiffness_nm_per_rad = r_from_double(s->mp_stiffness_nm_per_rad);
    m->mp_damping_nms_per_rad = r_from_double(s->damping_on ? s->mp_damping_nms_per_rad : 0.0);
    m->mp_rest_deg = r_from_double(s->mp_rest_deg);
    for (i = 0; i < GM_NM; ++i) {
        const gm_spec_muscle *sm = &s->mus[i];
        gm_muscle_params *mp = &m->mus[i];
        int lumped = (s->actuator_model == 3) && sm->lumped_in_model3;
        double k_deg = sm->sec_rot_nm_per_deg;
        /* rotational SEC (model 2, and the shoulder in model 3): the thesis's
         * Tsec = k θsec has no damper; a small one (the same time constant as
         * model 3's linear SEC) is added, because where a(ω) T(ω) is flat the
         * CC velocity is otherwise ill-determined and rounding alone moves
         * the solution (see core/README.md, fixed vs double) */
        double r_deg = s->damping_on ? k_deg * s->sec_damping_time_s : 0.0;
        set_ninep(&mp->fn, &sm->fn, s->actuator_model != 1, i & 1);
        if (lumped) {
            /* a linear SEC of stiffness k at moment arm d is, at the joint,
             * k d² N·m/rad = k d² π/180 N·m/°; its damper likewise */
            double d2 = sm->moment_arm_m * sm->moment_arm_m;
            k_deg = sm->sec_lin_n_per_m * d2 * deg;
            r_deg = s->damping_on ? sm->sec_lin_n_per_m * s->sec_damping_time_s * d2 * deg : 0.0;
        }
        mp->sec_nm_per_deg = r_from_double(k_deg);
        mp->sec_nms_per_deg = r_from_double(r_deg);
        mp->moment_arm_m = r_from_double(sm->moment_arm_m);
        mp->lumped = lumped;
        mp->act.start = r_from_double(sm->act_start);
        mp->act.end = r_from_double(sm->act_end);
        mp->act.duration_s = r_from_double(sm->act_duration_s);
    }
    m->angle_factor_floor = r_from_double(s->angle_factor_floor);
    m->cc_speed_limit_dps = r_from_double(s->cc_speed_limit_dps);
    m->hold_nm_per_rad = r_from_double(s->hold_nm_per_rad);
    m->hold_nms_per_rad = r_from_double(s->hold_nms_per_rad);
    /* mat */
    m->mat.n_springs = s->mat.n_springs;
    for (i = 0; i < s->mat.n_springs && i < MAT_MAX_SPRINGS; ++i) {
        m->mat.spring[i].law = s->mat.law[i];
        m->mat.spring[i].stiffness_n_per_m = r_from_double(s->mat.stiffness_n_per_m[i]);
        m->mat.spring[i].damping = r_from_double(s->damping_on ? s->mat.damping[i] : 0.0);
        if (i < s->mat.n_springs - 1) {
            m->mat.layer_mass_kg[i] = r_from_double(s->mat.layer_mass_kg[i]);
        }
    }
    m->mat_h.law = s->mat.horiz_law;
    m->mat_h.k1 = r_from_double(s->mat.horiz_k1);
    m->mat_h.k2 = r_from_double(s->mat.horiz_k2);
    m->mat_h.k3 = r_from_double(s->mat.horiz_k3);
    m->mat_h.damping_ns_per_m2 = r_from_double(s->damping_on ? s->mat.horiz_damping : 0.0);
    {
        const int32_t bodies[3] = { GM_FOOT, GM_FOOT, GM_TOES };
        gm_point at[3];
        at[0] = pt(heel_u, 0.0);
        at[1] = pt(0.0, 0.0);
        at[2] = pt(s->toes.length_m, 0.0);
        for (i = 0; i < GM_NC; ++i) {
            m->contact[i].body = bodies[i];
            m->contact[i].at = at[i];
            m->contact[i].vert_share = r_from_double(s->contact_vert_share[i]);
            m->contact[i].horiz_share = r_from_double(s->contact_horiz_share[i]);
        }
    }
    m->friction_coeff = r_from_double(s->friction_coeff);
    m->mat_depth_m = r_from_double(s->mat_depth_m);
    m->bottom_onset_m = r_from_double(s->bottom_onset_m);
    m->bottom_n_per_m = r_from_double(s->bottom_n_per_m);
    for (i = 0; i <= GM_NJ; ++i) {
        m->limit_min_deg[i] = r_from_double(s->limits_on ? s->limit_min_deg[i] : -1e4);
        m->limit_max_deg[i] = r_from_double(s->limits_on ? s->limit_max_deg[i] : 1e4);
        m->limit_k_nm_per_deg[i] = r_from_double(s->limit_k_nm_per_deg[i]);
        m->limit_c_nms_per_deg[i] = r_from_double(s->damping_on ? s->limit_c_nms_per_deg[i] : 0.0);
        m->limit_c_max_nms_per_deg[i] = r_from_double(s->damping_on ? s->limit_c_max_nms_per_deg[i] : 0.0);
    }
    m->plate_zeroed = s->plate_zeroed;
    m->half_bone_inertia_frac = RC(0.125);
    for (i = 0; i < GM_NQ; ++i) {
        m->q0[i] = r_from_double(s->q0[i]);
        m->qd0[i] = r_from_double(s->qd0[i]);
    }
    m->travel_sign = s->td.travel_forward ? R_ONE : RC(-1.0);
    gm_build_extra(s, m); /* optional physics; nothing when s->extra is zero */
    gm_model_derive(m);
}

static void fnv(uint64_t *h, const void *p, size_t n)
{
    const unsigned char *b = p;
    size_t i;
    for (i = 0; i < n; ++i) {
        *h ^= b[i];
        *h *= 1099511628211ull;
    }
}

uint64_t gm_state_hash(const gm_data *d)
{
    uint64_t h = 14695981039346656037ull; /* FNV-1a 64 offset basis 0xcbf29ce484222325 */
    int i;
    fnv(&h, d->q, sizeof d->q);
    fnv(&h, d->qd, sizeof d->qd);
    fnv(&h, d->wob_pos, sizeof d->wob_pos);
    fnv(&h, d->wob_vel, sizeof d->wob_vel);
    for (i = 0; i < GM_NC; ++i) {
        fnv(&h, d->mat[i].disp_m, sizeof d->mat[i].disp_m);
        fnv(&h, d->mat[i].vel_mps, sizeof d->mat[i].vel_mps);
    }
    fnv(&h, d->anchor_x_m, sizeof d->anchor_x_m);
    for (i = 0; i < GM_NM; ++i) {
        fnv(&h, &d->mus[i].cc_deg, sizeof d->mus[i].cc_deg);
        fnv(&h, &d->mus[i].a_prev, sizeof d->mus[i].a_prev);
    }
    return h;
}

void gm_to_sample(const gm_data *d, gm_sample *s)
{
    const gm_outputs *o = &d->out;
    int i;
    s->t_s = r_to_double(o->time_s);
    s->grf_vert_n = r_to_double(o->grf_vert_n);
    s->grf_horiz_n = r_to_double(o->grf_horiz_n);
    s->mat_def_vert_m = r_to_double(o->mat_def_vert_m);
    s->mat_def_horiz_m = r_to_double(o->mat_def_horiz_m);
    s->foot_mat_force_n = r_to_double(o->foot_mat_force_n);
    s->foot_mat_force_step_n = r_to_double(o->foot_mat_force_step_n);
    for (i = 0; i < 4; ++i) {
        s->joint_deg[i] = r_to_double(o->joint_deg[i]);
        s->joint_torque_nm[i] = r_to_double(o->joint_torque_nm[i]);
    }
    s->mp_deg = r_to_double(o->mp_deg);
    s->trunk_deg = r_to_double(o->trunk_deg);
    for (i = 0; i < 2; ++i) {
        s->com_m[i] = r_to_double(o->com_m[i]);
        s->com_vel_mps[i] = r_to_double(o->com_vel_mps[i]);
        s->bone_torque_nm[i] = r_to_double(o->bone_torque_nm[i]);
    }
    for (i = 0; i < 3; ++i) {
        s->jrf_n[i] = r_to_double(o->jrf_n[i]);
        s->wobble_disp_m[i] = r_to_double(o->wobble_disp_m[i]);
    }
    for (i = 0; i < 8; ++i) {
        s->muscle_force_n[i] = r_to_double(o->muscle_force_n[i]);
        s->activation[i] = r_to_double(o->activation[i]);
    }
    s->energy_kinetic_j = r_to_double(o->energy_kinetic_j);
    s->energy_potential_j = r_to_double(o->energy_potential_j);
    s->energy_elastic_j = r_to_double(o->energy_elastic_j);
    s->angular_momentum_kgm2ps = r_to_double(o->angular_momentum_kgm2ps);
    s->torque_com_ext_nm = r_to_double(o->torque_com_ext_nm);
    s->power_active_w = r_to_double(o->power_active_w);
    s->power_passive_w = r_to_double(o->power_passive_w);
    s->energy_reanchor_j = r_to_double(o->energy_reanchor_j);
    s->contact_bits = (int)(r_to_double(o->contact_flags) + 0.5);
    s->bottomed_out = r_to_double(o->bottomed_out) > 0.5;
    s->flags = o->flags;
    s->num_flags = d->num.flags;
}

long gm_run(const gm_spec *spec, double duration_s, gm_sample_fn cb, void *ctx, gm_run_info *info)
{
    /* on the caller's stack, not static: optimisers run landings on
     * several threads at once */
    gm_model model;
    gm_data data;
    long n = (long)(duration_s / spec->dt_s + 0.5);
    long k;
    gm_build(spec, &model);
    gm_init(&model, &data);
    for (k = 0; k < n; ++k) {
        gm_step(&model, &data);
        if (cb != NULL) {
            gm_sample s;
            gm_to_sample(&data, &s);
            cb(ctx, &s);
        }
    }
    if (info != NULL) {
        info->steps = n;
        info->num_flags = data.num.flags;
        info->num_events = data.num.events;
        info->model_flags = data.flags;
        info->state_hash = gm_state_hash(&data);
    }
    return n;
}
