#include "cli.h"
#include "escape.h"
#include "help.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define DEFAULT_TERRAIN "LETE sand"

void cli_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("terratyre: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

int cli_number(const char *option, const char *text, double lo, double hi, double *out)
{
    double v;
    const char *why;
    if (tt_parse_number(text, &v, &why) != 0) {
        cli_error("%s '%s' is %s", option, text, why);
        return -1;
    }
    if (!(v >= lo && v <= hi)) {
        cli_error("%s %s is outside the allowed range [%g, %g]", option, text, lo, hi);
        return -1;
    }
    *out = v;
    return 0;
}

int cli_number_list(const char *option, const char *text, double lo, double hi, double *out,
                    int max)
{
    int n = 0;
    for (const char *p = text;; ++p) {
        const char *comma = strchr(p, ',');
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (len == 0) {
            cli_error("%s '%s' has an empty value", option, text);
            return -1;
        }
        if (n >= max) {
            cli_error("%s: at most %d values", option, max);
            return -1;
        }
        char *item = strndup(p, len);
        const int rc = item ? cli_number(option, item, lo, hi, &out[n]) : -1;
        free(item);
        if (rc != 0)
            return -1;
        ++n;
        if (!comma)
            return n;
        p = comma;
    }
}

int cli_check_work(const cli *c, double work, const char *what)
{
    if (work <= (double)CLI_MAX_WORK || c->allow_large)
        return 0;
    cli_error("%s: %.4g %s is more than the %ld this command runs without --allow-large "
              "(add it to run anyway)", c->command, work, what, CLI_MAX_WORK);
    return -1;
}

static int on_off(const char *option, const char *v, int *out)
{
    if (strcmp(v, "on") == 0 || strcmp(v, "1") == 0 || strcmp(v, "yes") == 0) {
        *out = 1;
        return 0;
    }
    if (strcmp(v, "off") == 0 || strcmp(v, "0") == 0 || strcmp(v, "no") == 0) {
        *out = 0;
        return 0;
    }
    cli_error("%s '%s' must be on or off", option, v);
    return -1;
}

/* v must name a value of the choice; *out gets it */
int cli_choice(const char *option, const char *v, tt_choice_id id, int *out)
{
    const tt_choice_info *c = tt_choice(id);
    const int value = tt_choice_lookup(c, v);
    if (value >= 0) {
        *out = value;
        return 0;
    }
    char names[256];
    tt_choice_names(c, ", ", names, sizeof names);
    cli_error("%s '%s' is not one of: %s", option, v, names);
    return -1;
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
        fprintf(stderr, "terratyre: %s: unknown key '%.*s' (known:", option, (int)(eq - text), text);
        for (size_t i = 0; i < count; ++i)
            fprintf(stderr, "%s %s", i ? "," : "", table[i].key);
        fputs(")\n", stderr);
        return -1;
    }
    return assign_value(option, info, eq + 1, object);
}

/* Repeatable options, in the order given (arrays of argc entries). */
typedef struct raw_options {
    const char *terrain, *terrain_file, *stage;
    const char **sets, **tyre, **model_sets;
    int set_count, tyre_count, model_set_count;
    /* switches applied to every stage's model, -1 when not given */
    int pressure, exit, theta_m, tread, base_shear, pneumatic;
    const char *lambda, *passes, *nodes, *sinkage_limit;
} raw_options;

static int check_choices(cli *c, const raw_options *r, const cli_spec *spec);

/* word is one of the space-separated names of list (exactly). */
static int has_word(const char *list, const char *word)
{
    const size_t n = strlen(word);
    if (!list || n == 0)
        return 0;
    for (const char *p = list;;) {
        const char *end = strchr(p, ' ');
        const size_t len = end ? (size_t)(end - p) : strlen(p);
        if (len == n && strncmp(p, word, n) == 0)
            return 1;
        if (!end)
            return 0;
        p = end + 1;
    }
}

static const char *const common_value_options =
    "--terrain --terrain-file --set --tyre --model --stage --pressure --exit --lambda --theta-m "
    "--tread --base-shear --pneumatic --passes --nodes --sinkage-limit -o --output";

static int take_common(raw_options *r, cli *c, const char *name, const char *v)
{
    if (strcmp(name, "--terrain") == 0)
        r->terrain = v;
    else if (strcmp(name, "--terrain-file") == 0)
        r->terrain_file = v;
    else if (strcmp(name, "--set") == 0)
        r->sets[r->set_count++] = v;
    else if (strcmp(name, "--tyre") == 0)
        r->tyre[r->tyre_count++] = v;
    else if (strcmp(name, "--model") == 0)
        r->model_sets[r->model_set_count++] = v;
    else if (strcmp(name, "--stage") == 0)
        r->stage = v;
    else if (strcmp(name, "--pressure") == 0)
        return cli_choice(name, v, TT_CHOICE_PRESSURE, &r->pressure);
    else if (strcmp(name, "--exit") == 0)
        return cli_choice(name, v, TT_CHOICE_EXIT, &r->exit);
    else if (strcmp(name, "--theta-m") == 0)
        return cli_choice(name, v, TT_CHOICE_THETA_M, &r->theta_m);
    else if (strcmp(name, "--base-shear") == 0)
        return cli_choice(name, v, TT_CHOICE_BASE_SHEAR, &r->base_shear);
    else if (strcmp(name, "--tread") == 0)
        return on_off(name, v, &r->tread);
    else if (strcmp(name, "--pneumatic") == 0)
        return on_off(name, v, &r->pneumatic);
    else if (strcmp(name, "--lambda") == 0)
        r->lambda = v;
    else if (strcmp(name, "--passes") == 0)
        r->passes = v;
    else if (strcmp(name, "--nodes") == 0)
        r->nodes = v;
    else if (strcmp(name, "--sinkage-limit") == 0)
        r->sinkage_limit = v;
    else if (strcmp(name, "-o") == 0 || strcmp(name, "--output") == 0)
        c->output = v;
    else
        return 0;
    return 1;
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

/* Each comma-separated item of list (or list whole when !split), in turn;
 * an empty item is an error. */
typedef int (*item_fn)(void *ctx, const char *item);
static int for_each_item(const char *option, const char *list, int split, item_fn fn, void *ctx)
{
    for (const char *p = list;; ++p) {
        const char *comma = split ? strchr(p, ',') : NULL;
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (len == 0) {
            cli_error("%s '%s' names nothing%s", option, list, split ? " between commas" : "");
            return -1;
        }
        char *item = strndup(p, len);
        const int rc = item ? fn(ctx, item) : (cli_error("out of memory"), -1);
        free(item);
        if (rc != 0)
            return -1;
        if (!comma)
            return 0;
        p = comma;
    }
}

typedef struct terrain_choice {
    cli *c;
    const raw_options *r;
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

static int select_terrains(cli *c, const raw_options *r, const cli_spec *spec)
{
    tt_error err;
    const tt_status st = r->terrain_file ? tt_terrain_library_load(r->terrain_file, &c->lib, &err)
                                         : tt_terrain_library_builtin(&c->lib, &err);
    if (st != TT_OK) {
        cli_error("%s", err.message);
        return -1;
    }
    const char *names = r->terrain ? r->terrain : DEFAULT_TERRAIN;
    if (spec->multi_terrain && strcmp(names, "all") == 0) {
        for (size_t i = 0; i < c->lib.count; ++i)
            if (add_terrain(c, &c->lib.entries[i]) != 0)
                return -1;
    } else {
        terrain_choice tc = {c, r};
        if (for_each_item("--terrain", names, spec->multi_terrain, choose_terrain, &tc) != 0)
            return -1;
    }
    /* overrides apply to every selected terrain, whatever the order given */
    for (int k = 0; k < c->terrain_count; ++k)
        for (int i = 0; i < r->set_count; ++i)
            if (tt_terrain_entry_override(&c->terrains[k], r->sets[i], &err) != TT_OK) {
                cli_error("--set on terrain \"%s\": %s", c->terrains[k].name, err.message);
                return -1;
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

static int build_models(cli *c, const raw_options *r, const cli_spec *spec)
{
    if (for_each_item("--stage", r->stage ? r->stage : "full", spec->multi_stage, choose_stage, c) != 0)
        return -1;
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
        if (r->tread >= 0)
            m->tread = r->tread;
        if (r->pneumatic >= 0)
            m->pneumatic = r->pneumatic;
        const struct {
            const char *option, *key, *value;
        } named[] = {{"--lambda", "lambda", r->lambda},
                     {"--passes", "pneumatic_passes", r->passes},
                     {"--nodes", "nodes", r->nodes},
                     {"--sinkage-limit", "sinkage_limit", r->sinkage_limit}};
        for (size_t i = 0; i < sizeof named / sizeof named[0]; ++i)
            if (named[i].value &&
                assign_value(named[i].option, tt_param_find(params, count, named[i].key),
                             named[i].value, m) != 0)
                return -1;
        for (int i = 0; i < r->model_set_count; ++i)
            if (assign_param("--model", r->model_sets[i], params, count, m) != 0)
                return -1;
        if (r->lambda && r->exit < 0)
            m->exit = TT_EXIT_LAMBDA;
        tt_error err;
        if (tt_model_validate(m, &err) != TT_OK) {
            cli_error("%s", err.message);
            return -1;
        }
    }
    return 0;
}

static int parse_arguments(cli *c, raw_options *r, int argc, char **argv, const cli_spec *spec)
{
    for (int i = 0; i < argc; ++i) {
        const char *arg = argv[i];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            cli_print_usage(stdout, spec->usage);
            c->help = 1;
            return 1;
        }
        if (strcmp(arg, "--csv") == 0) {
            c->csv = 1;
            continue;
        }
        if (strcmp(arg, "--allow-large") == 0) {
            c->allow_large = 1;
            continue;
        }
        /* --name=value, or --name value */
        const char *eq = strncmp(arg, "--", 2) == 0 ? strchr(arg, '=') : NULL;
        char *name = eq ? strndup(arg, (size_t)(eq - arg)) : strdup(arg);
        if (!name)
            return cli_error("out of memory"), -1;
        const char *value = eq ? eq + 1 : NULL;
        int rc = 0;
        if (!has_word(common_value_options, name) && !has_word(spec->value_options, name)) {
            const int own = spec->option && !eq ? spec->option(spec->ctx, name, NULL) : 0;
            if (own == 0)
                cli_error("%s: unknown option '%s' (see 'terratyre %s --help')", c->command, arg,
                          c->command);
            rc = own == 1 ? 0 : -1;
        } else if (!value && i + 1 >= argc) {
            cli_error("%s needs a value", name);
            rc = -1;
        } else {
            if (!value)
                value = argv[++i];
            int took = take_common(r, c, name, value);
            if (took == 0 && spec->option)
                took = spec->option(spec->ctx, name, value);
            rc = took < 0 ? -1 : 0;
        }
        free(name);
        if (rc != 0)
            return -1;
    }
    return 0;
}

int cli_parse(cli *c, int argc, char **argv, const cli_spec *spec)
{
    raw_options r;
    memset(&r, 0, sizeof r);
    r.pressure = r.exit = r.theta_m = r.tread = r.base_shear = r.pneumatic = -1;
    c->tyre = tt_tyre_default();
    const size_t slots = (size_t)argc + 1;
    r.sets = calloc(slots, sizeof *r.sets);
    r.tyre = calloc(slots, sizeof *r.tyre);
    r.model_sets = calloc(slots, sizeof *r.model_sets);
    int rc = r.sets && r.tyre && r.model_sets ? parse_arguments(c, &r, argc, argv, spec)
                                              : (cli_error("out of memory"), -1);
    if (rc == 0)
        rc = check_choices(c, &r, spec);
    free(r.sets);
    free(r.tyre);
    free(r.model_sets);
    return rc < 0 ? EXIT_USAGE : EXIT_OK;
}

static int check_choices(cli *c, const raw_options *rr, const cli_spec *spec)
{
    const raw_options r = *rr;
    if (select_terrains(c, &r, spec) != 0 || build_models(c, &r, spec) != 0)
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

void cli_free(cli *c)
{
    tt_terrain_library_free(&c->lib);
    free(c->terrains);
    c->terrains = NULL;
    c->terrain_count = 0;
}

void cli_model_summary(const tt_model *m, char *buf, size_t size)
{
    char passes[32], exit_text[48];
    if (m->pneumatic_passes > 0)
        snprintf(passes, sizeof passes, "%d fixed passes", m->pneumatic_passes);
    else
        snprintf(passes, sizeof passes, "converged to %g r", m->pneumatic_tol);
    if (m->exit == TT_EXIT_LAMBDA)
        snprintf(exit_text, sizeof exit_text, "lambda (%g)", m->lambda);
    else
        snprintf(exit_text, sizeof exit_text, "%s", tt_exit_angle_name(m->exit));
    snprintf(buf, size,
             "pressure=%s exit=%s theta_m=%s tread=%s base_shear=%s pneumatic=%s (%s) "
             "nodes=%d sinkage_limit=%g r",
             tt_pressure_distribution_name(m->pressure), exit_text,
             tt_theta_m_reference_name(m->theta_m), m->tread ? "on" : "off",
             tt_base_shear_name(m->base_shear), m->pneumatic ? "on" : "off", passes, m->nodes,
             m->sinkage_limit);
}

void cli_write_header(FILE *f, const cli *c, const char *what)
{
    if (what)
        fprintf(f, "# terratyre %s %s: %s\n", TERRATYRE_VERSION, c->command, what);
    size_t count;
    const tt_param_info *tp = tt_terrain_params(&count);
    for (int k = 0; k < c->terrain_count; ++k) {
        const tt_terrain_entry *e = &c->terrains[k];
        fputs("# terrain: ", f);
        escape_comment(f, e->name);
        fprintf(f, " (law %s;", tt_pressure_law_name(e->soil.law));
        for (size_t i = 0; i < count; ++i) {
            if (e->provenance[i] == TT_PROVENANCE_UNUSED)
                continue;
            fprintf(f, " %s=%.6g%s%s", tp[i].key, tt_param_to_shown(&tp[i], tt_param_get(&tp[i], &e->soil)),
                    tp[i].shown_unit ? " " : "", tp[i].shown_unit ? tp[i].shown_unit : "");
            if (e->provenance[i] != TT_PROVENANCE_MEASURED)
                fprintf(f, "(%s)", tt_provenance_name(e->provenance[i]));
        }
        fprintf(f, "; SI units)\n");
    }
    fprintf(f, "# tyre: radius=%g m width=%g m lug_height=%g m lug_fraction=%g lug_friction=%g "
               "stiffness=%g N/m\n",
            c->tyre.radius, c->tyre.width, c->tyre.lug_height, c->tyre.lug_fraction,
            c->tyre.lug_friction, c->tyre.stiffness);
    for (int k = 0; k < c->model_count; ++k) {
        char buf[512];
        cli_model_summary(&c->models[k], buf, sizeof buf);
        fprintf(f, "# model %s: %s\n", c->model_labels[k], buf);
    }
}

void cli_progress(const char *label, long done, long total)
{
    if (!isatty(STDERR_FILENO))
        return;
    fprintf(stderr, "\r%s %ld/%ld", label, done, total);
    if (done == total)
        fputc('\n', stderr);
    fflush(stderr);
}
