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
#include "host/diagnose/model_spec.h"
#include "host/diagnose/synth.h"

static void help(void)
{
    printf("usage: landing synth --out LOG [--trial NAME] [--model 1|2|3] [--base SPEC]\n"
           "                     [--effect ID[=P1,P2]]... [--random-effect ID]... [--seed N]\n"
           "                     [--duration S] [--number fixed|double] [--wobble yes|no]\n"
           "                     [--noise-n N] [--kinematic-error]\n"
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
           "  --drop MODEL       a drop test on data/mat/ch3-models.ini [MODEL] (e.g. model.4)\n"
           "  --v-down V         drop: impact velocity (m/s); --v-horiz V: horizontal (oblique drops)\n");
}

static int draw_effect(model_spec *s, const char *id, unsigned long long seed, int index, char *err, size_t n)
{
    const effect_def *def;
    int variant;
    effect_use *u;
    if (!effect_parse_id(id, &def, &variant)) {
        snprintf(err, n, "unknown effect '%s'", id);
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

int cmd_synth(int argc, char **argv)
{
    static const struct option opts[] = {
        { "out", required_argument, NULL, 'o' },       { "trial", required_argument, NULL, 't' },
        { "model", required_argument, NULL, 'm' },     { "base", required_argument, NULL, 'b' },
        { "effect", required_argument, NULL, 'e' },    { "random-effect", required_argument, NULL, 'r' },
        { "seed", required_argument, NULL, 's' },      { "duration", required_argument, NULL, 'u' },
        { "number", required_argument, NULL, 'n' },    { "wobble", required_argument, NULL, 'w' },
        { "noise-n", required_argument, NULL, 'N' },   { "kinematic-error", no_argument, NULL, 'k' },
        { "drop", required_argument, NULL, 'd' },      { "v-down", required_argument, NULL, 'v' },
        { "v-horiz", required_argument, NULL, 'V' },   { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 } };
    const char *out = NULL;
    const char *trial = "back-somersault";
    const char *base_path = NULL;
    const char *drop_model = NULL;
    const char *effects[TM_MAX_USES];
    const char *randoms[TM_MAX_USES];
    int n_effects = 0;
    int n_randoms = 0;
    int model = 3;
    int use_double = 0;
    int wobble = -1;
    double duration = -1.0;
    double v_down = -1.0;
    double v_horiz = 0.0;
    uint64_t seed = 1;
    synth_sensor sens;
    synth_meta meta;
    model_spec spec;
    trial_model tm;
    char err[512];
    char cmdline[1024];
    size_t used = 0;
    int opt;
    int i;
    synth_sensor_defaults(&sens);
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (opt) {
        case 'o': out = optarg; break;
        case 't': trial = optarg; break;
        case 'm':
            if (cli_arg_int("synth", "--model", optarg, 1, 3, &model) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'b': base_path = optarg; break;
        case 'e':
            if (n_effects >= TM_MAX_USES) {
                return cli_usage_error("synth", "at most %d effects", TM_MAX_USES);
            }
            effects[n_effects++] = optarg;
            break;
        case 'r':
            if (n_randoms >= TM_MAX_USES) {
                return cli_usage_error("synth", "at most %d effects", TM_MAX_USES);
            }
            randoms[n_randoms++] = optarg;
            break;
        case 's':
            if (cli_arg_u64("synth", "--seed", optarg, &seed) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'u':
            if (cli_arg_real("synth", "--duration", optarg, (cli_range){ 0.01, 0.5, 0, 0, "s" }, &duration) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'n':
            if (strcmp(optarg, "fixed") != 0 && strcmp(optarg, "double") != 0) {
                return cli_usage_error("synth", "--number must be fixed or double, not '%s'", optarg);
            }
            use_double = strcmp(optarg, "double") == 0;
            break;
        case 'w':
            if (strcmp(optarg, "yes") != 0 && strcmp(optarg, "no") != 0) {
                return cli_usage_error("synth", "--wobble must be yes or no, not '%s'", optarg);
            }
            wobble = strcmp(optarg, "yes") == 0;
            break;
        case 'N':
            if (cli_arg_real("synth", "--noise-n", optarg, (cli_range){ 0.0, 1000.0, 0, 0, "N" },
                             &sens.noise_force_n) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'k': sens.add_kinematic_error = 1; break;
        case 'd': drop_model = optarg; break;
        case 'v':
            if (cli_arg_real("synth", "--v-down", optarg, (cli_range){ 0.0, 20.0, 1, 0, "m/s" }, &v_down) != CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'V':
            if (cli_arg_real("synth", "--v-horiz", optarg, (cli_range){ -20.0, 20.0, 0, 0, "m/s" }, &v_horiz) !=
                CLI_OK) {
                return CLI_USAGE;
            }
            break;
        case 'h': help(); return CLI_OK;
        default: return cli_usage_error("synth", "unknown or incomplete option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc) {
        return cli_usage_error("synth", "unexpected argument '%s'", argv[optind]);
    }
    if (out == NULL) {
        return cli_usage_error("synth", "--out LOG is required");
    }
    if (base_path != NULL) {
        if (model_spec_read(base_path, &spec) != 0) {
            fprintf(stderr, "landing synth: errors in %s; nothing written\n", base_path);
            return CLI_FAIL;
        }
    } else if (drop_model != NULL) {
        model_spec_default_drop(&spec, drop_model);
    } else {
        model_spec_default_landing(&spec, trial, model);
    }
    if (spec.kind == EFFECT_DROP) {
        if (v_down > 0.0) {
            spec.v_down_mps = v_down;
            spec.v_horiz_mps = v_horiz;
        }
        if (!(spec.v_down_mps > 0.0)) {
            return cli_usage_error("synth", "a drop test needs --v-down (or [drop] v_down_mps in the spec)");
        }
    }
    if (wobble >= 0) {
        spec.wobble = wobble;
    }
    if (duration > 0.0) {
        spec.duration_s = duration;
    }
    for (i = 0; i < n_effects; ++i) {
        if (!model_spec_add_arg(&spec, effects[i], err, sizeof err)) {
            return cli_usage_error("synth", "%s", err);
        }
    }
    for (i = 0; i < n_randoms; ++i) {
        if (!draw_effect(&spec, randoms[i], seed, i, err, sizeof err)) {
            return cli_usage_error("synth", "%s", err);
        }
    }
    if (model_spec_build(&spec, &tm) != 0) {
        fprintf(stderr, "landing synth: errors in the model; nothing written\n");
        return CLI_FAIL;
    }
    for (i = 0; i < tm.n_uses; ++i) {
        effect_base eb = trial_model_base(&tm);
        const char *why;
        if (!(tm.use[i].def->kinds & EFFECT_KNOB) && !effect_usable(tm.use[i].def, tm.use[i].variant, &eb, &why)) {
            fprintf(stderr, "landing synth: effect %s cannot be added to this model: %s\n", tm.use[i].def->name, why);
            return CLI_FAIL;
        }
    }
    tm.use_double = use_double;
    for (i = 0; i < argc && used + 2 < sizeof cmdline; ++i) {
        int w = snprintf(cmdline + used, sizeof cmdline - used, "%s%s", i ? " " : "landing ", argv[i]);
        if (w < 0) {
            break;
        }
        used += (size_t)w;
    }
    memset(&meta, 0, sizeof meta);
    meta.seed = seed;
    meta.base_name = spec.kind == EFFECT_LANDING ? spec.trial : spec.mat_model;
    meta.base_note = base_path;
    meta.command = cmdline;
    if (synth_write(&tm, &sens, &meta, out, err, sizeof err) != 0) {
        fprintf(stderr, "landing synth: %s\n", err);
        return CLI_FAIL;
    }
    printf("wrote %s and %s.ini (SYNTHETIC: %d effect(s), seed %llu)\n", out, out, tm.n_uses, (unsigned long long)seed);
    return CLI_OK;
}
