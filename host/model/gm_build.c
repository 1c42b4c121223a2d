/*
 * gm_build.c — the model compiler: a gm_spec (doubles, thesis units) into
 * the core's const gm_model in one number type; compiled once per build of
 * the core, giving gm_build_q and gm_build_d (gm_build.h).
 *
 * gm_build turns the thesis-unit description into the core's const model:
 * body frames, the combined arm, the per-model muscle parameters, mat and
 * contacts. Every conversion to the number type happens here.
 */
#include "gm_build.h"

#include <math.h>
#include <string.h>

#include "core/gm.h"
#include "gm_build_extra.h"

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

/* the segments' body frames; with the wobbling masses switched off each is
 * merged into its bone (one rigid body) */
static void build_bodies(const gm_spec *s, gm_model *m)
{
    double shank_m = s->shank.mass_kg, shank_i = s->shank.inertia_kgm2;
    double thigh_m = s->thigh.mass_kg, thigh_i = s->thigh.inertia_kgm2;
    double trunk_m = s->trunk.mass_kg, trunk_i = s->trunk.inertia_kgm2;
    /* body-frame positions along each axis (origins: ankle, knee, hip) */
    double shank_com = s->shank.length_m - s->shank.com_from_proximal_m;
    double thigh_com = s->thigh.length_m - s->thigh.com_from_proximal_m;
    double trunk_com = s->trunk.com_from_proximal_m;
    double heel_u = -s->foot_heel_to_mp_m;
    if (!s->wobble_on) {
        merge(&shank_m, &shank_i, &shank_com, s->wob_shank.mass_kg, s->wob_shank.inertia_kgm2,
              s->shank.length_m - s->wob_shank.com_from_proximal_m);
        merge(&thigh_m, &thigh_i, &thigh_com, s->wob_thigh.mass_kg, s->wob_thigh.inertia_kgm2,
              s->thigh.length_m - s->wob_thigh.com_from_proximal_m);
        merge(&trunk_m, &trunk_i, &trunk_com, s->wob_trunk.mass_kg, s->wob_trunk.inertia_kgm2,
              s->wob_trunk.com_from_proximal_m);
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
}

/* arm: upper arm + forearm/hand rigid at the elbow angle; elbow flexion
 * turns the forearm anteriorly (+ about z for a gymnast facing +x with the
 * arm hanging) */
static void build_arm(const gm_spec *s, gm_model *m)
{
    const double deg = M_PI / 180.0;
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
static void build_wobble(const gm_spec *s, gm_model *m)
{
    const gm_spec_wobble *ws[3] = { &s->wob_shank, &s->wob_thigh, &s->wob_trunk };
    const int32_t bones[3] = { GM_SHANK, GM_THIGH, GM_TRUNK };
    const double com_u[3] = { s->shank.length_m - s->wob_shank.com_from_proximal_m,
                              s->thigh.length_m - s->wob_thigh.com_from_proximal_m,
                              s->wob_trunk.com_from_proximal_m };
    const double len[3] = { s->shank.length_m, s->thigh.length_m, s->trunk.length_m };
    int i;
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
static void build_joints(const gm_spec *s, gm_model *m)
{
    m->joint[GM_J_ANKLE] = jp(GM_FOOT, GM_SHANK, 1, 0.0);
    m->joint[GM_J_KNEE] = jp(GM_SHANK, GM_THIGH, -1, 180.0);
    m->joint[GM_J_HIP] = jp(GM_THIGH, GM_TRUNK, 1, 180.0);
    m->joint[GM_J_SHOULDER] = jp(GM_TRUNK, GM_ARM, -1, 360.0);
    m->mp_joint = jp(GM_FOOT, GM_TOES, -1, 180.0);
    m->mp_stiffness_nm_per_rad = r_from_double(s->mp_stiffness_nm_per_rad);
    m->mp_damping_nms_per_rad = r_from_double(s->damping_on ? s->mp_damping_nms_per_rad : 0.0);
    m->mp_rest_deg = r_from_double(s->mp_rest_deg);
}

static void build_muscle(const gm_spec *s, int i, gm_muscle_params *mp)
{
    const double deg = M_PI / 180.0;
    const gm_spec_muscle *sm = &s->mus[i];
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

static void build_muscles(const gm_spec *s, gm_model *m)
{
    int i;
    for (i = 0; i < GM_NM; ++i) {
        build_muscle(s, i, &m->mus[i]);
    }
    m->angle_factor_floor = r_from_double(s->angle_factor_floor);
    m->cc_speed_limit_dps = r_from_double(s->cc_speed_limit_dps);
    m->hold_nm_per_rad = r_from_double(s->hold_nm_per_rad);
    m->hold_nms_per_rad = r_from_double(s->hold_nms_per_rad);
}

static void build_mat(const gm_spec *s, gm_model *m)
{
    int i;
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
    m->mat_depth_m = r_from_double(s->mat_depth_m);
    m->bottom_onset_m = r_from_double(s->bottom_onset_m);
    m->bottom_n_per_m = r_from_double(s->bottom_n_per_m);
    m->plate_zeroed = s->plate_zeroed;
}

/* the foot's three contact points: heel rear, MP, toe tip */
static void build_contacts(const gm_spec *s, gm_model *m)
{
    const int32_t bodies[3] = { GM_FOOT, GM_FOOT, GM_TOES };
    gm_point at[3];
    int i;
    at[0] = pt(-s->foot_heel_to_mp_m, 0.0);
    at[1] = pt(0.0, 0.0);
    at[2] = pt(s->toes.length_m, 0.0);
    for (i = 0; i < GM_NC; ++i) {
        m->contact[i].body = bodies[i];
        m->contact[i].at = at[i];
        m->contact[i].vert_share = r_from_double(s->contact_vert_share[i]);
        m->contact[i].horiz_share = r_from_double(s->contact_horiz_share[i]);
    }
    m->friction_coeff = r_from_double(s->friction_coeff);
}

static void build_limits(const gm_spec *s, gm_model *m)
{
    int i;
    for (i = 0; i <= GM_NJ; ++i) {
        m->limit_min_deg[i] = r_from_double(s->limits_on ? s->limit_min_deg[i] : -1e4);
        m->limit_max_deg[i] = r_from_double(s->limits_on ? s->limit_max_deg[i] : 1e4);
        m->limit_k_nm_per_deg[i] = r_from_double(s->limit_k_nm_per_deg[i]);
        m->limit_c_nms_per_deg[i] = r_from_double(s->damping_on ? s->limit_c_nms_per_deg[i] : 0.0);
        m->limit_c_max_nms_per_deg[i] = r_from_double(s->damping_on ? s->limit_c_max_nms_per_deg[i] : 0.0);
    }
}

void gm_build(const gm_spec *s, gm_model *m)
{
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
    build_bodies(s, m);
    build_arm(s, m);
    build_wobble(s, m);
    build_joints(s, m);
    build_muscles(s, m);
    build_mat(s, m);
    build_contacts(s, m);
    build_limits(s, m);
    m->half_bone_inertia_frac = RC(0.125);
    for (i = 0; i < GM_NQ; ++i) {
        m->q0[i] = r_from_double(s->q0[i]);
        m->qd0[i] = r_from_double(s->qd0[i]);
    }
    m->travel_sign = s->td.travel_forward ? R_ONE : RC(-1.0);
    gm_build_extra(s, m); /* optional physics; nothing when s->extra is zero */
    gm_model_derive(m);
}
