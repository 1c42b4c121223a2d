/*
 * cmd_synth.c — `landing synth`: write a SYNTHETIC recorded trial (a
 * candump -l log and its sidecar) from the model with chosen effects
 * hidden in it (synth.h).
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "host/diagnose/alt.h"
#include "host/diagnose/model_spec.h"
#include "host/diagnose/synth.h"

static void help(void)
{
    printf("usage: landing synth --out LOG [--trial NAME] [--model 1|2|3] [--base SPEC]\n"
           "                     [--effect ID[=P1,P2]]... [--random-effect ID]... [--seed N]\n"
           "                     [--duration S] [--number fixed|double] [--wobble yes|no]\n"
           "                     [--noise-n N] [--kinematic-error] [--alt FORM[=P,...]]\n"
           "       landing synth --out LOG --drop MODEL --v-down V [--v-horiz V] [--effect ...]\n\n"
           "Writes a SYNTHETIC recorded trial: the model (the data's trial and actuator model, or\n"
           "a model spec file, plus the effects given) is run, passed through a sensor model\n"
           "(plate bias and noise, 0.5 N quantisation and int16 saturation, EMG from the neural\n"
           "activation with noise) and written as a candump -l log (interface 'synthetic') with\n"
           "the sidecar LOG.ini: the touchdown state, the sensor model, and which effects,\n"
           "parameters and seed made it. Every file says it is synthetic.\n\n"
           "  --trial NAME       data trial (default back-somersault)\n"
           "  --model N          actuator model (default 3)\n"
           "  --base SPEC        a model spec file (model_spec.h) instead of --trial/--model\n"
           "  --effect ID=P,...  hide an effect with these parameters (ID as 'landing diagnose --list';\n"
           "                     without =P its default start values)\n"
           "  --random-effect ID hide an effect with parameters drawn from its hidden range (--seed)\n"
           "  --seed N           noise and random-parameter seed (default 1)\n"
           "  --duration S       simulated time after touchdown (default the spec's, 0.1 s)\n"
           "  --number T         fixed (default, the product) or double\n"
           "  --wobble yes|no    wobbling masses (default as the data)\n"
           "  --noise-n N        plate force noise, 1 sigma in N (default 1)\n"
           "  --kinematic-error  add the stated kinematic uncertainty to the sidecar's touchdown state\n"
           "  --alt FORM[=P,...] hide an effect (or a misstated input) in a form of the independent\n"
           "                     generator, not the library's (host/diagnose/alt.h; FORM as\n"
           "                     'landing synth --list-alt'); without =P drawn from its range (--seed)\n"
           "  --list-alt         the independent generator's forms\n"
           "  --drop MODEL       a drop test on data/mat/ch3-models.ini [MODEL] (e.g. model.4)\n"
           "  --v-down V         drop: impact velocity (m/s); --v-horiz V: horizontal (oblique drops)\n");
}

static int draw_effect(model_spec *s, const char *id, unsigned long long seed, int index, char *err, size_t n)
{
    const effect_def *def;
    int variant;
    effect_use *u;
    if (!effect_parse_id(id, &def, &variant)) {
        effect_id_problem(err, n, id);
        return 0;
    }
    if (s->n_uses >= TM_MAX_USES) {
        snprintf(err, n, "too many effects");
        return 0;
    }
    u = &s->use[s->n_uses++];
    memset(u, 0, sizeof *u);
    u->def = def;
    u->variant = variant;
    effect_draw_hidden(def, seed * 31ull + (unsigned long long)index, u->p);
    return 1;
}

static void list_alt(void)
{
    int i;
    int k;
    printf("| form | hides | kind | parameters (drawn range) | how it differs from the library's form |\n"
           "|---|---|---|---|---|\n");
    for (i = 0; i < alt_form_count; ++i) {
        const alt_form *f = alt_forms[i];
        char id[96];
        alt_form_id(id, sizeof id, f);
        printf("| %s | %s%s | %s%s%s | ", id, f->hides, f->is_input ? " (input)" : "",
               (f->kinds & EFFECT_LANDING) ? "landing" : "", (f->kinds & EFFECT_LANDING) && (f->kinds & EFFECT_DROP) ? ", " : "",
               (f->kinds & EFFECT_DROP) ? "drop" : "");
        for (k = 0; k < f->n_params; ++k) {
            printf("%s%s %s%g..%g", k ? "; " : "", f->param[k].name, f->param[k].either_sign ? "+-" : "", f->param[k].lo,
                   f->param[k].hi);
        }
        printf(" | %s |\n", f->what);
    }
}

typedef struct synth_opts {
    const char *out;
    const char *trial;
    const char *base_path;
    const char *drop_model;
    const char *effects[TM_MAX_USES];
    const char *randoms[TM_MAX_USES];
    const char *alt;          /* --alt FORM[=P,...] */
    int n_effects, n_randoms;
    int model, use_double, wobble;
    double duration, v_down, v_horiz;
    uint64_t seed;
    synth_sensor sens;
} synth_opts;

static int choose(const char *opt, const char *text, const char *a, const char *b, int *is_b)
{
    static const char *words[3];
    int idx = 0;
    words[0] = a;
    words[1] = b;
    words[2] = NULL;
    if (cli_arg_choice("synth", opt, text, words, &idx) != CLI_OK) {
        return CLI_USAGE;
    }
    *is_b = idx == 1;
    return CLI_OK;
}

static int add_name(const char **list, int *n, const char *name)
{
    if (*n >= TM_MAX_USES) {
        return cli_usage_error("synth", "at most %d effects", TM_MAX_USES);
    }
    list[(*n)++] = name;
    return CLI_OK;
}

/* one option; CLI_OK, CLI_USAGE, or -1 for --help / --list-alt (done) */
static int parse_one(int opt, const char *arg, synth_opts *o)
{
    switch (opt) {
    case 'o': o->out = arg; return CLI_OK;
    case 't': o->trial = arg; return CLI_OK;
    case 'm': return cli_arg_int("synth", "--model", arg, 1, 3, &o->model);
    case 'b': o->base_path = arg; return CLI_OK;
    case 'e': return add_name(o->effects, &o->n_effects, arg);
    case 'r': return add_name(o->randoms, &o->n_randoms, arg);
    case 's': return cli_arg_u64("synth", "--seed", arg, &o->seed);
    case 'u': return cli_arg_real("synth", "--duration", arg, (cli_range){ 0.01, 0.5, 0, 0, "s" }, &o->duration);
    case 'n': return choose("--number", arg, "fixed", "double", &o->use_double);
    case 'w': return choose("--wobble", arg, "no", "yes", &o->wobble);
    case 'N':
        return cli_arg_real("synth", "--noise-n", arg, (cli_range){ 0.0, 1000.0, 0, 0, "N" }, &o->sens.noise_force_n);
    case 'k': o->sens.add_kinematic_error = 1; return CLI_OK;
    case 'd': o->drop_model = arg; return CLI_OK;
    case 'v': return cli_arg_real("synth", "--v-down", arg, (cli_range){ 0.0, 20.0, 1, 0, "m/s" }, &o->v_down);
    case 'V': return cli_arg_real("synth", "--v-horiz", arg, (cli_range){ -20.0, 20.0, 0, 0, "m/s" }, &o->v_horiz);
    case 'a': o->alt = arg; return CLI_OK;
    case 'L': list_alt(); return -1;
    case 'h': help(); return -1;
    default: return cli_usage_error("synth", "unknown or incomplete option '%s'", arg ? arg : "?");
    }
}

static int parse_args(int argc, char **argv, synth_opts *o)
{
    static const struct option opts[] = {
        { "out", required_argument, NULL, 'o' },       { "trial", required_argument, NULL, 't' },
        { "model", required_argument, NULL, 'm' },     { "base", required_argument, NULL, 'b' },
        { "effect", required_argument, NULL, 'e' },    { "random-effect", required_argument, NULL, 'r' },
        { "seed", required_argument, NULL, 's' },      { "duration", required_argument, NULL, 'u' },
        { "number", required_argument, NULL, 'n' },    { "wobble", required_argument, NULL, 'w' },
        { "noise-n", required_argument, NULL, 'N' },   { "kinematic-error", no_argument, NULL, 'k' },
        { "drop", required_argument, NULL, 'd' },      { "v-down", required_argument, NULL, 'v' },
        { "v-horiz", required_argument, NULL, 'V' },   { "alt", required_argument, NULL, 'a' },
        { "list-alt", no_argument, NULL, 'L' },        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 } };
    int opt;
    memset(o, 0, sizeof *o);
    o->trial = "back-somersault";
    o->model = 3;
    o->wobble = -1;
    o->duration = -1.0;
    o->v_down = -1.0;
    o->seed = 1;
    synth_sensor_defaults(&o->sens);
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        int rc = parse_one(opt, opt == '?' ? argv[optind - 1] : optarg, o);
        if (rc != CLI_OK) {
            return rc;
        }
    }
    if (optind < argc) {
        return cli_usage_error("synth", "unexpected argument '%s'", argv[optind]);
    }
    if (o->out == NULL) {
        return cli_usage_error("synth", "--out LOG is required");
    }
    return CLI_OK;
}

/* the spec from --base / --drop / --trial, the effects added */
static int build_spec(const synth_opts *o, model_spec *spec)
{
    char err[512];
    int i;
    if (o->base_path != NULL) {
        if (model_spec_read(o->base_path, spec) != 0) {
            fprintf(stderr, "landing synth: errors in %s; nothing written\n", o->base_path);
            return CLI_FAIL;
        }
    } else if (o->drop_model != NULL) {
        model_spec_default_drop(spec, o->drop_model);
    } else {
        model_spec_default_landing(spec, o->trial, o->model);
    }
    if (spec->kind == EFFECT_DROP) {
        if (o->v_down > 0.0) {
            spec->v_down_mps = o->v_down;
            spec->v_horiz_mps = o->v_horiz;
        }
        if (!(spec->v_down_mps > 0.0)) {
            return cli_usage_error("synth", "a drop test needs --v-down (or [drop] v_down_mps in the spec)");
        }
    }
    if (o->wobble >= 0) {
        spec->wobble = o->wobble;
    }
    if (o->duration > 0.0) {
        spec->duration_s = o->duration;
    }
    for (i = 0; i < o->n_effects; ++i) {
        if (!model_spec_add_arg(spec, o->effects[i], err, sizeof err)) {
            return cli_usage_error("synth", "%s", err);
        }
    }
    for (i = 0; i < o->n_randoms; ++i) {
        if (!draw_effect(spec, o->randoms[i], o->seed, i, err, sizeof err)) {
            return cli_usage_error("synth", "%s", err);
        }
    }
    return CLI_OK;
}

static int build_model(const synth_opts *o, const model_spec *spec, trial_model *tm)
{
    int i;
    if (model_spec_build(spec, tm) != 0) {
        fprintf(stderr, "landing synth: errors in the model; nothing written\n");
        return CLI_FAIL;
    }
    for (i = 0; i < tm->n_uses; ++i) {
        effect_base eb = trial_model_base(tm);
        const char *why;
        if (!(tm->use[i].def->kinds & EFFECT_KNOB) && !effect_usable(tm->use[i].def, tm->use[i].variant, &eb, &why)) {
            fprintf(stderr, "landing synth: effect %s cannot be added to this model: %s\n", tm->use[i].def->name, why);
            return CLI_FAIL;
        }
    }
    tm->use_double = o->use_double;
    return CLI_OK;
}

/* --alt FORM[=P,...]: the form and its parameters (given, or drawn) */
static int parse_alt(const synth_opts *o, const alt_form **form, double *p)
{
    char id[96];
    const char *eq = strchr(o->alt, '=');
    size_t len = eq ? (size_t)(eq - o->alt) : strlen(o->alt);
    const char *text;
    int k;
    snprintf(id, sizeof id, "%.*s", (int)(len < sizeof id ? len : sizeof id - 1), o->alt);
    *form = alt_find(id);
    if (*form == NULL) {
        return cli_usage_error("synth", "--alt: unknown form '%s' (see --list-alt)", id);
    }
    if (eq == NULL) {
        alt_draw(*form, o->seed, 0, 1, p);
        return CLI_OK;
    }
    text = eq + 1;
    for (k = 0; k < (*form)->n_params; ++k) {
        const alt_param *q = &(*form)->param[k];
        const char *end = text;
        char opt[64];
        char one[64];
        double bound = 10.0 * fmax(fabs(q->lo), fabs(q->hi));
        while (*end != '\0' && *end != ',') {
            ++end;
        }
        snprintf(one, sizeof one, "%.*s", (int)(end - text < 63 ? end - text : 63), text);
        snprintf(opt, sizeof opt, "--alt %s", q->name);
        if (cli_arg_real("synth", opt, one, (cli_range){ q->either_sign ? -bound : 0.0, bound, 0, 0, "" }, &p[k]) !=
            CLI_OK) {
            return CLI_USAGE;
        }
        text = *end == ',' ? end + 1 : end;
    }
    if (*text != '\0') {
        return cli_usage_error("synth", "--alt: %s takes %d parameter(s), not '%s'", id, (*form)->n_params, eq + 1);
    }
    return CLI_OK;
}

static void command_line(int argc, char **argv, char *buf, size_t n)
{
    size_t used = 0;
    int i;
    buf[0] = '\0';
    for (i = 0; i < argc && used + 2 < n; ++i) {
        int w = snprintf(buf + used, n - used, "%s%s", i ? " " : "landing ", argv[i]);
        if (w < 0) {
            break;
        }
        used += (size_t)w;
    }
}

/* write the trial, through the independent generator with --alt */
static int write_trial(const synth_opts *o, const model_spec *spec, const trial_model *tm, const synth_meta *meta)
{
    char err[512];
    alt_trial *at = NULL;
    int rc;
    if (o->alt != NULL) {
        const alt_form *f;
        double p[ALT_MAX_PARAMS] = { 0.0, 0.0 };
        alt_where w = { 0, o->seed };
        rc = parse_alt(o, &f, p);
        if (rc != CLI_OK) {
            return rc;
        }
        at = malloc(sizeof *at);
        if (at == NULL || alt_prepare(at, f, p, tm, &w, err, sizeof err) != 0) {
            fprintf(stderr, "landing synth: %s\n", at == NULL ? "out of memory" : err);
            free(at);
            return CLI_FAIL;
        }
    }
    rc = synth_write_alt(tm, &o->sens, meta, at != NULL ? &at->alter : NULL, o->out, err, sizeof err);
    if (rc != 0) {
        fprintf(stderr, "landing synth: %s\n", err);
    } else {
        printf("wrote %s and %s.ini (SYNTHETIC: %s, seed %llu)\n", o->out, o->out,
               at != NULL ? at->id : (tm->n_uses ? "effects of the library" : "no effect"),
               (unsigned long long)o->seed);
    }
    (void)spec;
    free(at);
    return rc == 0 ? CLI_OK : CLI_FAIL;
}

int cmd_synth(int argc, char **argv)
{
    synth_opts o;
    model_spec spec;
    trial_model tm;
    synth_meta meta;
    char cmdline[1024];
    int rc = parse_args(argc, argv, &o);
    if (rc != CLI_OK) {
        return rc < 0 ? CLI_OK : rc;
    }
    rc = build_spec(&o, &spec);
    if (rc == CLI_OK) {
        rc = build_model(&o, &spec, &tm);
    }
    if (rc != CLI_OK) {
        return rc;
    }
    if (o.alt != NULL && tm.n_uses > 0) {
        return cli_usage_error("synth", "--alt hides one form alone: no --effect with it");
    }
    command_line(argc, argv, cmdline, sizeof cmdline);
    memset(&meta, 0, sizeof meta);
    meta.seed = o.seed;
    meta.base_name = spec.kind == EFFECT_LANDING ? spec.trial : spec.mat_model;
    meta.base_note = o.base_path;
    meta.command = cmdline;
    return write_trial(&o, &spec, &tm, &meta);
}
