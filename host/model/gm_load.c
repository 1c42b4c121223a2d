/*
 * gm_load.c — gymnast, muscles, mat and trials from data files (gm_load.h).
 */
#include "gm_load.h"

#include <stdio.h>
#include <math.h>
#include <string.h>

#include "data_src.h"
#include "ini.h"
#include "mat_step.h"

static const char *const muscle_sections[GM_SPEC_NM] = {
    "muscle.ankle_ext", "muscle.ankle_flex", "muscle.knee_ext", "muscle.knee_flex",
    "muscle.hip_ext", "muscle.hip_flex", "muscle.shoulder_ext", "muscle.shoulder_flex"
};
static const char *const joint_names[GM_SPEC_NJ] = { "ankle", "knee", "hip", "shoulder" };

static void num(ini_doc *d, const char *sec, const char *key, double lo, double hi, double *out)
{
    ini_get_number(d, sec, key, 1, lo, hi, out);
}

static void segment(ini_doc *d, const char *sec, gm_spec_segment *s)
{
    num(d, sec, "mass_kg", 0.001, 200.0, &s->mass_kg);
    num(d, sec, "length_m", 0.001, 3.0, &s->length_m);
    num(d, sec, "com_from_proximal_m", 0.0, 3.0, &s->com_from_proximal_m);
    num(d, sec, "inertia_kgm2", 1e-7, 50.0, &s->inertia_kgm2);
}

static void wobble(ini_doc *d, const char *sec, gm_spec_wobble *w)
{
    num(d, sec, "mass_kg", 0.001, 200.0, &w->mass_kg);
    num(d, sec, "com_from_proximal_m", 0.0, 3.0, &w->com_from_proximal_m);
    num(d, sec, "inertia_kgm2", 1e-7, 50.0, &w->inertia_kgm2);
    num(d, sec, "stiffness_n_per_m3", 0.0, 1e10, &w->stiffness_n_per_m3);
    num(d, sec, "damping_ns_per_m", 0.0, 1e5, &w->damping_ns_per_m);
}

static void read_body(ini_doc *d, gm_spec *s)
{
    segment(d, "segment.toes", &s->toes);
    segment(d, "segment.foot", &s->foot);
    num(d, "segment.foot", "ankle_from_heel_m", 0.0, 0.5, &s->ankle_from_heel_m);
    num(d, "segment.foot", "ankle_height_m", 0.0, 0.5, &s->ankle_height_m);
    num(d, "segment.foot", "com_height_m", 0.0, 0.5, &s->foot_com_height_m);
    s->foot_heel_to_mp_m = s->foot.length_m;
    segment(d, "segment.shank", &s->shank);
    segment(d, "segment.thigh", &s->thigh);
    segment(d, "segment.trunk", &s->trunk);
    num(d, "segment.trunk", "shoulder_from_hip_m", 0.0, 2.0, &s->shoulder_from_hip_m);
    segment(d, "segment.upper_arm", &s->upper_arm);
    segment(d, "segment.forearm", &s->forearm);
    wobble(d, "wobble.shank", &s->wob_shank);
    wobble(d, "wobble.thigh", &s->wob_thigh);
    wobble(d, "wobble.trunk", &s->wob_trunk);
    num(d, "mp_joint", "stiffness_nm_per_rad", 0.0, 1e4, &s->mp_stiffness_nm_per_rad);
    num(d, "mp_joint", "damping_nms_per_rad", 0.0, 1e3, &s->mp_damping_nms_per_rad);
    ini_report_unused(d, NULL);
}

static void read_muscles(ini_doc *d, gm_spec *s)
{
    int i;
    for (i = 0; i < GM_SPEC_NM; ++i) {
        const char *sec = muscle_sections[i];
        gm_spec_muscle *m = &s->mus[i];
        snprintf(m->name, sizeof m->name, "%s", sec + strlen("muscle."));
        num(d, sec, "t0_nm", 0.1, 5000.0, &m->fn.t0_nm);
        num(d, sec, "wmax_dps", 10.0, 10000.0, &m->fn.wmax_dps);
        num(d, sec, "wc_dps", 1.0, 10000.0, &m->fn.wc_dps);
        num(d, sec, "amin", 0.0, 0.999, &m->fn.amin);
        num(d, sec, "m_dps", 0.01, 1000.0, &m->fn.m_dps);
        num(d, sec, "w1_dps", -1000.0, 1000.0, &m->fn.w1_dps);
        num(d, sec, "joint.r_per_deg2", 0.0, 0.01, &m->fn.r_joint_per_deg2);
        num(d, sec, "joint.opt_deg", 0.0, 400.0, &m->fn.opt_joint_deg);
        num(d, sec, "muscle.r_per_deg2", 0.0, 0.01, &m->fn.r_muscle_per_deg2);
        num(d, sec, "muscle.opt_deg", 0.0, 400.0, &m->fn.opt_muscle_deg);
        m->fn.r_long_joint_per_deg2 = m->fn.r_joint_per_deg2;
        m->fn.r_long_muscle_per_deg2 = m->fn.r_muscle_per_deg2;
        ini_get_number(d, sec, "joint.r_long_per_deg2", 0, 0.0, 0.01, &m->fn.r_long_joint_per_deg2);
        ini_get_number(d, sec, "muscle.r_long_per_deg2", 0, 0.0, 0.01, &m->fn.r_long_muscle_per_deg2);
        num(d, sec, "sec_rot_nm_per_deg", 0.01, 1e5, &m->sec_rot_nm_per_deg);
        num(d, sec, "sec_lin_n_per_m", 0.0, 1e9, &m->sec_lin_n_per_m);
        num(d, sec, "moment_arm_m", 0.001, 0.5, &m->moment_arm_m);
        m->lumped_in_model3 = (i < 6); /* the shoulder stays rotational (section 4.1.3) */
    }
    ini_report_unused(d, NULL);
}

static void read_model(ini_doc *d, gm_spec *s)
{
    static const char *const yes_no[] = { "no", "yes", NULL };
    static const char *const laws[] = { "hunt_crossley", "kelvin_voigt", NULL };
    static const char *const hlaws[] = { "none", "linear", "poly", NULL };
    static const char *const pts[3] = { "heel", "mp", "toe" };
    double n = 0.0;
    double depth;
    char key[INI_NAME_MAX];
    int i;
    {
        double dts[3] = { 0.0, 0.0, 0.0 };
        num(d, "model", "dt_s.model1", 1e-6, 1e-3, &dts[0]);
        num(d, "model", "dt_s.model2", 1e-6, 1e-3, &dts[1]);
        num(d, "model", "dt_s.model3", 1e-6, 1e-3, &dts[2]);
        s->dt_s = dts[(s->actuator_model >= 1 && s->actuator_model <= 3) ? s->actuator_model - 1 : 0];
    }
    num(d, "model", "gravity_mps2", 0.0, 20.0, &s->gravity_mps2);
    num(d, "model", "angle_factor_floor", 0.0, 1.0, &s->angle_factor_floor);
    num(d, "model", "cc_speed_limit_dps", 100.0, 20000.0, &s->cc_speed_limit_dps);
    num(d, "model", "sec_damping_time_s", 0.0, 0.1, &s->sec_damping_time_s);
    num(d, "model", "appendix_k_flexion_scale", 0.0, 1.0, &s->flexion_scale);
    num(d, "model", "friction_coeff", 0.0, 10.0, &s->friction_coeff);
    ini_get_enum(d, "model", "plate_zeroed", 1, yes_no, &s->plate_zeroed);
    for (i = 0; i < 3; ++i) {
        snprintf(key, sizeof key, "contact.%s.vert_share", pts[i]);
        num(d, "model", key, 0.0, 1.0, &s->contact_vert_share[i]);
        snprintf(key, sizeof key, "contact.%s.horiz_share", pts[i]);
        num(d, "model", key, 0.0, 1.0, &s->contact_horiz_share[i]);
    }
    {
        static const char *const jn[5] = { "ankle", "knee", "hip", "shoulder", "mp" };
        for (i = 0; i < 5; ++i) {
            snprintf(key, sizeof key, "limit.%s.min_deg", jn[i]);
            num(d, "model", key, -360.0, 720.0, &s->limit_min_deg[i]);
            snprintf(key, sizeof key, "limit.%s.max_deg", jn[i]);
            num(d, "model", key, -360.0, 720.0, &s->limit_max_deg[i]);
            snprintf(key, sizeof key, "limit.%s.k_nm_per_deg", jn[i]);
            num(d, "model", key, 0.0, 1e4, &s->limit_k_nm_per_deg[i]);
            snprintf(key, sizeof key, "limit.%s.c_nms_per_deg", jn[i]);
            num(d, "model", key, 0.0, 1e3, &s->limit_c_nms_per_deg[i]);
            /* optional: the max stop's own damper (both stops use c_nms_per_deg otherwise) */
            s->limit_c_max_nms_per_deg[i] = s->limit_c_nms_per_deg[i];
            snprintf(key, sizeof key, "limit.%s.c_max_nms_per_deg", jn[i]);
            ini_get_number(d, "model", key, 0, 0.0, 1e3, &s->limit_c_max_nms_per_deg[i]);
            if (s->limit_min_deg[i] >= s->limit_max_deg[i]) {
                const ini_entry *e = ini_find(d, "model", key);
                ini_error(d, e ? e->line : 0, "limit.%s: min_deg must be below max_deg", jn[i]);
            }
        }
        s->limits_on = 1;
    }
    num(d, "mat", "springs", 1.0, 4.0, &n);
    s->mat.n_springs = (int)n;
    for (i = 0; i < s->mat.n_springs; ++i) {
        snprintf(key, sizeof key, "spring.%d.law", i);
        ini_get_enum(d, "mat", key, 1, laws, &s->mat.law[i]);
        snprintf(key, sizeof key, "spring.%d.stiffness_n_per_m", i);
        num(d, "mat", key, 1.0, 1e9, &s->mat.stiffness_n_per_m[i]);
        snprintf(key, sizeof key, "spring.%d.damping", i);
        num(d, "mat", key, 0.0, 1e7, &s->mat.damping[i]);
        if (i < s->mat.n_springs - 1) {
            snprintf(key, sizeof key, "layer.%d.mass_kg", i);
            num(d, "mat", key, 0.01, 1000.0, &s->mat.layer_mass_kg[i]);
        }
    }
    mat_step_ini_check(d, "mat", s->mat.n_springs, s->mat.law, s->mat.stiffness_n_per_m, s->mat.damping,
                       s->mat.layer_mass_kg, s->dt_s, MAT_STEP_RK4);
    ini_get_enum(d, "mat", "horizontal.law", 1, hlaws, &s->mat.horiz_law);
    num(d, "mat", "horizontal.k1", 0.0, 1e9, &s->mat.horiz_k1);
    ini_get_number(d, "mat", "horizontal.k2", 0, 0.0, 2e9, &s->mat.horiz_k2);
    ini_get_number(d, "mat", "horizontal.k3", 0, 0.0, 2e9, &s->mat.horiz_k3);
    num(d, "mat", "horizontal.damping", 0.0, 1e7, &s->mat.horiz_damping);
    num(d, "mat", "depth_m", 0.01, 2.0, &depth);
    s->mat_depth_m = depth;
    num(d, "mat", "bottom_onset_m", 0.0, 2.0, &s->bottom_onset_m);
    num(d, "mat", "bottom_n_per_m", 0.0, 1e9, &s->bottom_n_per_m);
    if (s->bottom_onset_m > depth) {
        const ini_entry *e = ini_find(d, "mat", "bottom_onset_m");
        ini_error(d, e ? e->line : 0, "bottom_onset_m (%g) is deeper than the mat (%g m)", s->bottom_onset_m, depth);
    }
    ini_report_unused(d, NULL);
}

static void read_refs(ini_doc *d, const char *sec, gm_ref *r, double *score, double bone_def_cm[2])
{
    int q;
    memset(r, 0, sizeof *r);
    for (q = 0; q < GQ_COUNT; ++q) {
        if (ini_find(d, sec, gm_quantity_names[q]) != NULL) {
            r->has[q] = ini_get_number(d, sec, gm_quantity_names[q], 1, -1e7, 1e7, &r->v[q]);
        }
    }
    if (score != NULL) {
        *score = -1.0;
        ini_get_number(d, sec, "score_pct", 0, 0.0, 1000.0, score);
    }
    {
        /* bone deformations (Table 5.8): for the report (NaN = not given) */
        double v[2] = { NAN, NAN };
        ini_get_number(d, sec, "max_shank_deformation_cm", 0, 0.0, 100.0, &v[0]);
        ini_get_number(d, sec, "max_thigh_deformation_cm", 0, 0.0, 100.0, &v[1]);
        if (bone_def_cm != NULL) {
            bone_def_cm[0] = v[0];
            bone_def_cm[1] = v[1];
        }
    }
}

static void read_trial(ini_doc *d, int model, gm_spec *s, gm_trial_refs *refs)
{
    static const char *const travel[] = { "backward", "forward", NULL };
    gm_spec_touchdown *t = &s->td;
    char sec[64];
    char key[INI_NAME_MAX];
    int mi;
    int j;
    const char *base;
    memset(t, 0, sizeof *t);
    base = strrchr(d->path, '/');
    snprintf(t->name, sizeof t->name, "%.63s", base ? base + 1 : d->path);
    if (strlen(t->name) > 4 && strcmp(t->name + strlen(t->name) - 4, ".ini") == 0) {
        t->name[strlen(t->name) - 4] = '\0';
    }
    ini_get_string(d, "touchdown", "skill", 1, t->skill, sizeof t->skill);
    ini_get_enum(d, "touchdown", "travel", 1, travel, &t->travel_forward);
    num(d, "touchdown", "vertical_velocity_mps", 0.0, 20.0, &t->v_down_mps);
    num(d, "touchdown", "horizontal_velocity_mps", -20.0, 20.0, &t->v_horiz_mps);
    num(d, "touchdown", "shoulder_deg", -180.0, 180.0, &t->shoulder_deg);
    num(d, "touchdown", "hip_deg", 30.0, 200.0, &t->hip_deg);
    num(d, "touchdown", "knee_deg", 30.0, 200.0, &t->knee_deg);
    num(d, "touchdown", "ankle_deg", 30.0, 180.0, &t->ankle_deg);
    num(d, "touchdown", "mp_deg", 90.0, 270.0, &t->mp_deg);
    num(d, "touchdown", "elbow_deg", 30.0, 180.0, &t->elbow_deg);
    num(d, "touchdown", "shoulder_dps", -3000.0, 3000.0, &t->shoulder_dps);
    num(d, "touchdown", "hip_dps", -3000.0, 3000.0, &t->hip_dps);
    num(d, "touchdown", "knee_dps", -3000.0, 3000.0, &t->knee_dps);
    num(d, "touchdown", "ankle_dps", -3000.0, 3000.0, &t->ankle_dps);
    num(d, "touchdown", "mp_dps", -3000.0, 3000.0, &t->mp_dps);
    t->have_trunk_angle = ini_get_number(d, "touchdown", "trunk_deg", 0, -180.0, 180.0, &t->trunk_deg);
    t->have_shank_angle = ini_get_number(d, "touchdown", "shank_deg", 0, -60.0, 60.0, &t->shank_deg);
    t->have_foot_pitch = ini_get_number(d, "touchdown", "foot_pitch_deg", 0, -60.0, 89.0, &t->foot_pitch_deg);
    ini_get_number(d, "touchdown", "com_ahead_of_mp_m", !t->have_trunk_angle && !t->have_foot_pitch && !t->have_shank_angle,
                   -1.0, 1.0, &t->com_ahead_of_mp_m);
    num(d, "touchdown", "angular_momentum_kgm2ps", -500.0, 500.0, &t->angular_momentum_kgm2ps);
    num(d, "touchdown", "duration_s", 0.001, 10.0, &t->duration_s);
    for (mi = 1; mi <= 3; ++mi) {
        snprintf(sec, sizeof sec, "activation.model%d", mi);
        for (j = 0; j < GM_SPEC_NJ; ++j) {
            int side;
            for (side = 0; side < 2; ++side) {
                gm_spec_muscle tmp;
                gm_spec_muscle *m;
                memset(&tmp, 0, sizeof tmp); /* the other models' ramps are read (and checked) into it */
                m = (mi == model) ? &s->mus[2 * j + side] : &tmp;
                const char *sd = side ? "flex" : "ext";
                snprintf(key, sizeof key, "%s.%s.start", joint_names[j], sd);
                num(d, sec, key, 0.0, 2.0, &m->act_start);
                snprintf(key, sizeof key, "%s.%s.end", joint_names[j], sd);
                num(d, sec, key, 0.0, 2.0, &m->act_end);
                snprintf(key, sizeof key, "%s.%s.duration_s", joint_names[j], sd);
                num(d, sec, key, 0.001, 1.0, &m->act_duration_s);
            }
        }
    }
    read_refs(d, "measured", &refs->measured, NULL, NULL);
    for (mi = 1; mi <= 3; ++mi) {
        snprintf(sec, sizeof sec, "thesis.model%d", mi);
        read_refs(d, sec, &refs->thesis[mi], &refs->thesis_score_pct[mi], refs->thesis_bone_def_cm[mi]);
    }
    ini_report_unused(d, NULL);
}

int gm_load(const char *data_root, const char *trial, int model, gm_spec *spec, gm_trial_refs *refs)
{
    ini_doc docs[4];
    int errors = 0;
    int i;
    char rel[512];
    memset(spec, 0, sizeof *spec);
    memset(refs, 0, sizeof *refs);
    spec->actuator_model = model;
    spec->gravity_on = spec->damping_on = spec->muscles_on = spec->contact_on = spec->wobble_on = 1;
    errors += data_load(&docs[0], data_root, "data/gymnast/body.ini");
    errors += data_load(&docs[1], data_root, "data/gymnast/muscles.ini");
    errors += data_load(&docs[2], data_root, "data/gymnast/model.ini");
    if (strchr(trial, '/') != NULL || strstr(trial, ".ini") != NULL) {
        errors += ini_load_file(&docs[3], trial);
    } else {
        snprintf(rel, sizeof rel, "data/trials/%s.ini", trial);
        errors += data_load(&docs[3], data_root, rel);
    }
    if (errors == 0) {
        read_body(&docs[0], spec);
        read_muscles(&docs[1], spec);
        read_model(&docs[2], spec);
        read_trial(&docs[3], model, spec, refs);
        errors = docs[0].errors + docs[1].errors + docs[2].errors + docs[3].errors;
        for (i = 1; i < GM_SPEC_NM; i += 2) {
            /* the reading of Appendix K's "Flexion" column (model.ini) */
            spec->mus[i].act_start *= spec->flexion_scale;
            spec->mus[i].act_end *= spec->flexion_scale;
        }
    }
    for (i = 0; i < 4; ++i) {
        ini_free(&docs[i]);
    }
    return errors;
}
