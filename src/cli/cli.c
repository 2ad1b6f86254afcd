/* The shared options: reading them, choosing terrains and stages, and
 * resolving them into the models a command runs. */
#include "cli.h"
#include "options.h"
#include "read_files.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define DEFAULT_TERRAIN "LETE sand"

int cli_check_work_limit(const cli *c, double work, long limit, const char *what)
{
    if (work <= (double)limit || c->allow_large)
        return 0;
    cli_error("%s: %.4g %s is more than the %ld this command runs without --allow-large "
              "(add it to run anyway)", c->command, work, what, limit);
    return -1;
}

int cli_check_work(const cli *c, double work, const char *what)
{
    return cli_check_work_limit(c, work, CLI_MAX_WORK, what);
}

/* One value for a parameter table entry (tyre, model), in its shown unit. */
static int assign_value(const char *option, const tt_param_info *info, const char *text,
                        void *object)
{
    double v;
    const char *why;
    if (tt_parse_number(text, &v, &why) != 0) {
        cli_error("%s %s: '%s' is %s", option, info->key, text, why);
        return -1;
    }
    const double si = tt_param_from_shown(info, v);
    tt_error err;
    if (tt_param_check(info, si, &err) != TT_OK) {
        cli_error("%s: %s", option, err.message);
        return -1;
    }
    tt_param_set(info, object, si);
    return 0;
}

/* key=value for a parameter table (tyre, model) */
static int assign_param(const char *option, const char *text, const tt_param_info *table,
                        size_t count, void *object)
{
    const char *eq = strchr(text, '=');
    if (!eq || eq == text) {
        cli_error("%s '%s' must be key=value", option, text);
        return -1;
    }
    const tt_param_info *info = NULL;
    for (size_t i = 0; i < count && !info; ++i)
        if (strlen(table[i].key) == (size_t)(eq - text) && strncmp(table[i].key, text, (size_t)(eq - text)) == 0)
            info = &table[i];
    if (!info) {
        char known[1024];
        size_t used = 0;
        for (size_t i = 0; i < count && used < sizeof known; ++i)
            used += (size_t)snprintf(known + used, sizeof known - used, "%s %s", i ? "," : "", table[i].key);
        cli_error("%s: unknown key '%.*s' (known:%s)", option, (int)(eq - text), text, known);
        return -1;
    }
    return assign_value(option, info, eq + 1, object);
}

enum {
    OPT_TERRAIN = 1, OPT_TERRAIN_FILE, OPT_SET, OPT_TYRE, OPT_MODEL, OPT_STAGE, OPT_PRESSURE, OPT_EXIT,
    OPT_LAMBDA, OPT_THETA_M, OPT_TREAD, OPT_BASE_SHEAR, OPT_PNEUMATIC, OPT_PASSES, OPT_NODES,
    OPT_SINKAGE_LIMIT, OPT_MATH, OPT_OUTPUT, OPT_CSV, OPT_ALLOW_LARGE, OPT_THETA_R, OPT_BRAKING,
    OPT_LATERAL_SHEAR, OPT_BULLDOZING, OPT_FITTED, OPT_SLIP_SINKAGE, OPT_WALL_FRICTION
};

/* A row for the numeric setting --theta-m DEG reads (the option itself
 * also takes the names of the theta_m choice). */
static const cli_option theta_m_angle_row = {"--theta-m", "DEG", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE,
                                             "max_stress_angle", "", OPT_THETA_M};

/* The options every model command shares. */
static const cli_option common_rows[] = {
    {"terrain", NULL, CLI_HEADING, 0, 0, 0, CLI_NO_TABLE, NULL, "", 0},
    {"--terrain", "NAME", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "library terrain (default \"LETE sand\"; case, spaces, - and _ are ignored);\n"
     "sweep and distribution: NAME,NAME,... or all", OPT_TERRAIN},
    {"--terrain-file", "FILE", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "read the library from FILE instead of the built-in one", OPT_TERRAIN_FILE},
    {"--fitted", "FILE", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "a record of terratyre fit -o: its terrain, tyre and model (--terrain, --set,\n"
     "--tyre, --stage and the switches change them)", OPT_FITTED},
    {"--set", "KEY=VALUE", CLI_ASSIGN, 0, 0, 0, CLI_TERRAIN_TABLE, NULL,
     "override a terrain value (SI, phi in degrees), on every terrain chosen:", OPT_SET},
    {"tyre", NULL, CLI_HEADING, 0, 0, 0, CLI_NO_TABLE, NULL, "", 0},
    {"--tyre", "KEY=VALUE", CLI_ASSIGN, 0, 0, 0, CLI_TYRE_TABLE, NULL,
     "a tyre value (SI); the defaults:", OPT_TYRE},
    {"model (a stage, then switches that change it)", NULL, CLI_HEADING, 0, 0, 0, CLI_NO_TABLE, NULL, "", 0},
    {"--stage", NULL, CLI_CHOICES, 0, 0, TT_CHOICE_STAGE, CLI_NO_TABLE, NULL,
     "the report's stage (default full); sweep: several, comma-separated", OPT_STAGE},
    {"--pressure", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_PRESSURE, CLI_NO_TABLE, NULL, "pressure distribution", OPT_PRESSURE},
    {"--exit", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_EXIT, CLI_NO_TABLE, NULL, "exit angle", OPT_EXIT},
    {"--lambda", "X", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, "lambda", "rear sinkage ratio (sets --exit lambda)", OPT_LAMBDA},
    {"--theta-r", "DEG", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, "exit_angle",
     "a fixed exit angle [deg], capped at theta_f (sets --exit angle)", OPT_THETA_R},
    {"--theta-m", "total|entry|fixed|DEG", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "the maximum-stress angle: (c1 + c2 i) (theta_f + theta_r) - theta_r (total, the\n"
     "report), (c1 + c2 i) theta_f (entry, classic Wong-Reece), or fixed at DEG", OPT_THETA_M},
    {"--braking", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_BRAKING, CLI_NO_TABLE, NULL,
     "negative slip with Wong-Reece: slip-law (Part I's forms) or towed (Part II)", OPT_BRAKING},
    {"--tread", NULL, CLI_SWITCH, 0, 0, 0, CLI_NO_TABLE, NULL, "lug tips and base (Harnisch)", OPT_TREAD},
    {"--base-shear", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_BASE_SHEAR, CLI_NO_TABLE, NULL, "shear on the tread base", OPT_BASE_SHEAR},
    {"--pneumatic", NULL, CLI_SWITCH, 0, 0, 0, CLI_NO_TABLE, NULL, "substitute-circle pneumatic tyre", OPT_PNEUMATIC},
    {"--lateral-shear", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_LATERAL_SHEAR, CLI_NO_TABLE, NULL,
     "shear under a slip angle: isotropic (Janosi on |j|, the default) or independent\n"
     "(j_x on K, j_y on the terrain's Ky, as Ishigami)", OPT_LATERAL_SHEAR},
    {"--bulldozing", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_BULLDOZING, CLI_NO_TABLE, NULL,
     "side-wall bulldozing under a slip angle (Hegedus; reads the terrain's gamma)", OPT_BULLDOZING},
    {"--slip-sinkage", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_SLIP_SINKAGE, CLI_NO_TABLE, NULL,
     "the slip a slip-dependent exponent (bekker-slip) reads under a slip angle:\n"
     "longitudinal (the default) or total (the hub's whole velocity against the rim)", OPT_SLIP_SINKAGE},
    {"--wall-friction", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_WALL_FRICTION, CLI_NO_TABLE, NULL,
     "friction on the bulldozing side wall: none (the default) or soil (tan(phi) of the\n"
     "bulldozing force, against the travel)", OPT_WALL_FRICTION},
    {"--passes", "N", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, "pneumatic_passes",
     "pneumatic passes: 0 converges, 3 is the report's loop", OPT_PASSES},
    {"--nodes", "N", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, "nodes", "Gauss-Legendre nodes per contact segment", OPT_NODES},
    {"--sinkage-limit", "F", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, "sinkage_limit",
     "largest hub sinkage as a fraction of r", OPT_SINKAGE_LIMIT},
    {"--math", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_MATH, CLI_NO_TABLE, NULL,
     "kernels over the nodes (speed only: every path gives the same results)", OPT_MATH},
    {"--model", "KEY=VALUE", CLI_ASSIGN, 0, 0, 0, CLI_MODEL_TABLE, NULL,
     "any numeric model setting; the defaults:", OPT_MODEL},
    {"output", NULL, CLI_HEADING, 0, 0, 0, CLI_NO_TABLE, NULL, "", 0},
    {"-o", "FILE", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, "write to FILE (complete or not at all; default stdout)", OPT_OUTPUT},
    {"--output", "FILE", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, "the same as -o", OPT_OUTPUT},
    {"--csv", NULL, CLI_FLAG, 0, 0, 0, CLI_NO_TABLE, NULL, "contact, sinkage: CSV instead of the readable block", OPT_CSV},
    {"--allow-large", NULL, CLI_FLAG, 0, 0, 0, CLI_NO_TABLE, NULL,
     "run more than 1e6 rows, samples or steps (4e6 adaptive evaluations)", OPT_ALLOW_LARGE},
};

typedef struct common_target {
    cli *c;
    cli_raw *r;
} common_target;

static int take_common(void *ctx, const cli_option *o, const cli_value *v)
{
    common_target *t = ctx;
    cli_raw *r = t->r;
    switch (o->id) {
    case OPT_TERRAIN: r->terrain = v->text; break;
    case OPT_TERRAIN_FILE: r->terrain_file = v->text; break;
    case OPT_FITTED: r->fitted = v->text; break;
    case OPT_SET: r->sets[r->set_count++] = v->text; break;
    case OPT_TYRE: r->tyre[r->tyre_count++] = v->text; break;
    case OPT_MODEL: r->model_sets[r->model_set_count++] = v->text; break;
    case OPT_STAGE: r->stage = v->text; break;
    case OPT_PRESSURE: r->pressure = v->choice; break;
    case OPT_EXIT: r->exit = v->choice; break;
    case OPT_THETA_M: {
        double deg;
        const char *why;
        if (tt_parse_number(v->text, &deg, &why) == 0) { /* a fixed angle */
            r->theta_m = TT_THETA_M_FIXED;
            r->settings[r->setting_count].option = &theta_m_angle_row;
            r->settings[r->setting_count++].text = v->text;
        } else if (tt_choice_lookup(tt_choice(TT_CHOICE_THETA_M), v->text) >= 0) {
            r->theta_m = tt_choice_lookup(tt_choice(TT_CHOICE_THETA_M), v->text);
        } else {
            cli_error("--theta-m '%s' is neither total, entry, fixed nor an angle in degrees", v->text);
            return -1;
        }
        break;
    }
    case OPT_BRAKING: r->braking = v->choice; break;
    case OPT_LATERAL_SHEAR: r->lateral_shear = v->choice; break;
    case OPT_BULLDOZING: r->bulldozing = v->choice; break;
    case OPT_SLIP_SINKAGE: r->slip_sinkage = v->choice; break;
    case OPT_WALL_FRICTION: r->wall_friction = v->choice; break;
    case OPT_BASE_SHEAR: r->base_shear = v->choice; break;
    case OPT_MATH: r->math = v->choice; break;
    case OPT_TREAD: r->tread = v->choice; break;
    case OPT_PNEUMATIC: r->pneumatic = v->choice; break;
    case OPT_LAMBDA:
    case OPT_THETA_R:
    case OPT_PASSES:
    case OPT_NODES:
    case OPT_SINKAGE_LIMIT: /* a model setting under its own name: the row names its key */
        r->lambda_given |= o->id == OPT_LAMBDA;
        r->theta_r_given |= o->id == OPT_THETA_R;
        r->settings[r->setting_count].option = o;
        r->settings[r->setting_count++].text = v->text;
        break;
    case OPT_OUTPUT: t->c->output = v->text; break;
    case OPT_CSV: t->c->csv = 1; break;
    case OPT_ALLOW_LARGE: t->c->allow_large = 1; break;
    default: return -1;
    }
    return 0;
}

static int add_terrain(cli *c, const tt_terrain_entry *e)
{
    tt_terrain_entry *p = realloc(c->terrains, ((size_t)c->terrain_count + 1) * sizeof *p);
    if (!p) {
        cli_error("out of memory");
        return -1;
    }
    c->terrains = p;
    c->terrains[c->terrain_count++] = *e;
    return 0;
}

typedef struct terrain_choice {
    cli *c;
    const cli_raw *r;
} terrain_choice;

static int choose_terrain(void *ctx, const char *name)
{
    terrain_choice *tc = ctx;
    const tt_terrain_entry *e = tt_terrain_library_find(&tc->c->lib, name);
    if (!e) {
        cli_error("unknown terrain '%s'; run 'terratyre terrains' for the %zu names%s", name,
                  tc->c->lib.count, tc->r->terrain_file ? " in that file" : "");
        return -1;
    }
    return add_terrain(tc->c, e);
}

static int select_terrains(cli *c, const cli_raw *r, const cli_spec *spec, const cli_base *base)
{
    tt_error err;
    const tt_status st = r->terrain_file ? tt_terrain_library_load(r->terrain_file, &c->lib, &err)
                                         : tt_terrain_library_builtin(&c->lib, &err);
    if (st != TT_OK) {
        cli_error("%s", err.message);
        return -1;
    }
    cli_note_input(r->terrain_file, "--terrain-file");
    const char *names = r->terrain ? r->terrain : DEFAULT_TERRAIN;
    if (base && base->terrain && !r->terrain && !r->terrain_file) {
        if (add_terrain(c, base->terrain) != 0)
            return -1;
    } else if (spec->multi_terrain && strcmp(names, "all") == 0) {
        for (size_t i = 0; i < c->lib.count; ++i)
            if (add_terrain(c, &c->lib.entries[i]) != 0)
                return -1;
    } else {
        terrain_choice tc = {c, r};
        if (cli_for_each_item("--terrain", names, spec->multi_terrain, choose_terrain, &tc) != 0)
            return -1;
    }
    /* overrides apply to every selected terrain, whatever the order given:
     * a change of law first, then the values, then the check that the law
     * has every value it reads */
    for (int k = 0; k < c->terrain_count; ++k) {
        for (int pass = 0; pass < 2; ++pass)
            for (int i = 0; i < r->set_count; ++i)
                if ((strncmp(r->sets[i], "law=", 4) == 0) == (pass == 0) &&
                    tt_terrain_entry_override(&c->terrains[k], r->sets[i], &err) != TT_OK) {
                    cli_error("--set on terrain \"%s\": %s", c->terrains[k].name, err.message);
                    return -1;
                }
        if (tt_terrain_entry_check(&c->terrains[k], &err) != TT_OK) {
            cli_error("%s", err.message);
            return -1;
        }
        cli_warn_angle_units(&c->terrains[k]);
    }
    return 0;
}

static int choose_stage(void *ctx, const char *name)
{
    cli *c = ctx;
    int stage = tt_stage_from_name(name); /* the names, and the alias pneumatic */
    if (stage < 0 && cli_choice("--stage", name, TT_CHOICE_STAGE, &stage) != 0)
        return -1;
    if (c->model_count >= TT_STAGE_COUNT) {
        cli_error("--stage: at most %d stages", TT_STAGE_COUNT);
        return -1;
    }
    c->model_labels[c->model_count] = tt_stage_name((tt_stage)stage);
    c->models[c->model_count++] = tt_model_stage((tt_stage)stage);
    return 0;
}

static int build_models(cli *c, const cli_raw *r, const cli_spec *spec, const cli_base *base)
{
    if (base && !r->stage) {
        c->model_labels[0] = base->stage;
        c->models[c->model_count++] = base->model;
    } else if (cli_for_each_item("--stage", r->stage ? r->stage : "full", spec->multi_stage, choose_stage, c) != 0) {
        return -1;
    }
    size_t count;
    const tt_param_info *params = tt_model_params(&count);
    for (int k = 0; k < c->model_count; ++k) {
        tt_model *m = &c->models[k];
        if (r->pressure >= 0)
            m->pressure = (tt_pressure_distribution)r->pressure;
        if (r->exit >= 0)
            m->exit = (tt_exit_angle)r->exit;
        if (r->theta_m >= 0)
            m->theta_m = (tt_theta_m_reference)r->theta_m;
        if (r->base_shear >= 0)
            m->base_shear = (tt_base_shear)r->base_shear;
        if (r->braking >= 0)
            m->braking = (tt_braking)r->braking;
        if (r->lateral_shear >= 0)
            m->lateral_shear = (tt_lateral_shear)r->lateral_shear;
        if (r->bulldozing >= 0)
            m->bulldozing = (tt_bulldozing)r->bulldozing;
        if (r->slip_sinkage >= 0)
            m->slip_sinkage = (tt_slip_sinkage)r->slip_sinkage;
        if (r->wall_friction >= 0)
            m->wall_friction = (tt_wall_friction)r->wall_friction;
        if (r->math >= 0)
            m->math = (tt_math)r->math;
        if (r->tread >= 0)
            m->tread = r->tread;
        if (r->pneumatic >= 0)
            m->pneumatic = r->pneumatic;
        for (int i = 0; i < r->setting_count; ++i) {
            const cli_option *o = r->settings[i].option;
            if (assign_value(o->name, tt_param_find(params, count, o->default_key), r->settings[i].text, m) != 0)
                return -1;
        }
        for (int i = 0; i < r->model_set_count; ++i)
            if (assign_param("--model", r->model_sets[i], params, count, m) != 0)
                return -1;
        if (r->lambda_given && r->exit < 0)
            m->exit = TT_EXIT_LAMBDA;
        if (r->theta_r_given && r->exit < 0)
            m->exit = TT_EXIT_ANGLE;
        tt_model_settle_implied(m, r->exit >= 0 || r->lambda_given || r->theta_r_given,
                                r->theta_m >= 0);
        tt_error err;
        if (tt_model_validate(m, &err) != TT_OK) {
            cli_error("%s", err.message);
            return -1;
        }
    }
    return 0;
}

int cli_read(cli *c, cli_raw *r, int argc, char **argv, const cli_spec *spec, const char **positional)
{
    memset(r, 0, sizeof *r);
    r->pressure = r->exit = r->theta_m = r->tread = r->base_shear = r->pneumatic = r->math =
        r->braking = r->lateral_shear = r->bulldozing = r->slip_sinkage = r->wall_friction = -1;
    const size_t slots = (size_t)argc + 1;
    r->sets = calloc(slots, sizeof *r->sets);
    r->tyre = calloc(slots, sizeof *r->tyre);
    r->model_sets = calloc(slots, sizeof *r->model_sets);
    r->settings = calloc(slots, sizeof *r->settings);
    if (!r->sets || !r->tyre || !r->model_sets || !r->settings)
        return cli_error("out of memory"), -1;
    common_target target = {c, r};
    const cli_option_set sets[2] = {{spec->rows, spec->row_count, spec->take, spec->ctx},
                                    {common_rows, (int)(sizeof common_rows / sizeof common_rows[0]),
                                     take_common, &target}};
    const int rc = cli_read_options(argc, argv, sets, 2, positional, c->command, spec->synopsis);
    c->help = rc == 1;
    return rc;
}

void cli_raw_free(cli_raw *r)
{
    free(r->sets);
    free(r->tyre);
    free(r->model_sets);
    free(r->settings);
    memset(r, 0, sizeof *r);
}

void cli_print_help(FILE *f, const cli_spec *spec)
{
    const cli_option_set sets[2] = {{spec->rows, spec->row_count, spec->take, spec->ctx},
                                    {common_rows, (int)(sizeof common_rows / sizeof common_rows[0]), NULL, NULL}};
    cli_print_options(f, spec->synopsis, sets, 2);
}

int cli_parse(cli *c, int argc, char **argv, const cli_spec *spec)
{
    cli_raw r;
    int rc = cli_read(c, &r, argc, argv, spec, NULL);
    if (rc == 0)
        rc = cli_resolve(c, &r, spec, NULL);
    cli_raw_free(&r);
    return rc < 0 ? EXIT_USAGE : EXIT_OK;
}

/* --fitted FILE: the record's terrain, tyre and model become the base the
 * other options change (over a scenario's, for simulate). */
static int read_fitted(cli *c, const cli_raw *r, cli_base *fitted_base)
{
    if (r->terrain_file) {
        cli_error("--fitted %s and --terrain-file %s both name the terrain file: give one", r->fitted,
                  r->terrain_file);
        return -1;
    }
    tt_error err;
    if (tt_fitted_load(r->fitted, &c->fitted, &err) != TT_OK) {
        cli_error("--fitted: %s", err.message);
        return -1;
    }
    cli_note_input(r->fitted, "--fitted");
    *fitted_base = (cli_base){&c->fitted.terrain, c->fitted.tyre, c->fitted.model, c->fitted.stage};
    return 0;
}

int cli_resolve(cli *c, const cli_raw *rr, const cli_spec *spec, const cli_base *base)
{
    const cli_raw r = *rr;
    cli_base fitted_base;
    if (r.fitted) {
        if (read_fitted(c, &r, &fitted_base) != 0)
            return -1;
        base = &fitted_base;
    }
    c->tyre = base ? base->tyre : tt_tyre_default();
    if (select_terrains(c, &r, spec, base) != 0 || build_models(c, &r, spec, base) != 0)
        return -1;
    size_t count;
    const tt_param_info *params = tt_tyre_params(&count);
    for (int i = 0; i < r.tyre_count; ++i)
        if (assign_param("--tyre", r.tyre[i], params, count, &c->tyre) != 0)
            return -1;
    tt_error err;
    if (tt_tyre_validate(&c->tyre, &err) != TT_OK) {
        cli_error("%s", err.message);
        return -1;
    }
    for (int k = 0; k < c->terrain_count; ++k) {
        double coef;
        if (tt_terrain_pressure_coefficient(&c->terrains[k].soil, c->tyre.width, &coef, &err) != TT_OK) {
            cli_error("terrain \"%s\": %s", c->terrains[k].name, err.message);
            return -1;
        }
    }
    return 0;
}

void *cli_new_command(size_t size, cli **c)
{
    void *options = calloc(1, size);
    *c = calloc(1, sizeof **c);
    if (!options || !*c) {
        free(options);
        free(*c);
        *c = NULL;
        cli_error("out of memory");
        return NULL;
    }
    return options;
}

void cli_free(cli *c)
{
    tt_terrain_library_free(&c->lib);
    free(c->terrains);
    c->terrains = NULL;
    c->terrain_count = 0;
}

