#include "cli.h"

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
    char buf[1024];
    if (strlen(text) >= sizeof buf) {
        cli_error("%s: list too long", option);
        return -1;
    }
    strcpy(buf, text);
    int n = 0;
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        if (n >= max) {
            cli_error("%s: at most %d values", option, max);
            return -1;
        }
        if (cli_number(option, tok, lo, hi, &out[n]) != 0)
            return -1;
        ++n;
    }
    if (n == 0) {
        cli_error("%s needs at least one value", option);
        return -1;
    }
    return n;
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

static int choice(const char *option, const char *v, const char *const *names, int count, int *out)
{
    for (int i = 0; i < count; ++i)
        if (strcmp(v, names[i]) == 0) {
            *out = i;
            return 0;
        }
    char list[256] = "";
    for (int i = 0; i < count; ++i) {
        strcat(list, i ? ", " : "");
        strcat(list, names[i]);
    }
    cli_error("%s '%s' is not one of: %s", option, v, list);
    return -1;
}

/* key=value for a parameter table (tyre, model) */
static int assign_param(const char *option, const char *text, const tt_param_info *table,
                        size_t count, void *object)
{
    const char *eq = strchr(text, '=');
    char key[64];
    if (!eq || eq == text || (size_t)(eq - text) >= sizeof key) {
        cli_error("%s '%s' must be key=value", option, text);
        return -1;
    }
    memcpy(key, text, (size_t)(eq - text));
    key[eq - text] = '\0';
    const tt_param_info *info = tt_param_find(table, count, key);
    if (!info) {
        char keys[512] = "";
        for (size_t i = 0; i < count; ++i) {
            strcat(keys, i ? ", " : "");
            strcat(keys, table[i].key);
        }
        cli_error("%s: unknown key '%s' (known: %s)", option, key, keys);
        return -1;
    }
    double v;
    const char *why;
    if (tt_parse_number(eq + 1, &v, &why) != 0) {
        cli_error("%s %s: '%s' is %s", option, key, eq + 1, why);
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

typedef struct raw_options {
    const char *terrain, *terrain_file, *stage;
    const char *sets[CLI_MAX_LIST];
    int set_count;
    const char *tyre[16];
    int tyre_count;
    const char *model_sets[16];
    int model_set_count;
    /* switches applied to every stage's model, -1 when not given */
    int pressure, exit, theta_m, tread, base_shear, pneumatic;
    const char *lambda, *passes, *nodes, *sinkage_limit;
} raw_options;

static int has_word(const char *list, const char *word)
{
    if (!list)
        return 0;
    const size_t n = strlen(word);
    for (const char *p = list; (p = strstr(p, word)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

static const char *const common_value_options =
    "--terrain --terrain-file --set --tyre --model --stage --pressure --exit --lambda --theta-m "
    "--tread --base-shear --pneumatic --passes --nodes --sinkage-limit -o --output";

static int take_common(raw_options *r, cli *c, const char *name, const char *v)
{
    static const char *const pressures[] = {"bekker-front", "bekker-return", "wong-reece"};
    static const char *const exits[] = {"none", "return", "lambda"};
    static const char *const refs[] = {"total", "entry"};
    static const char *const shears[] = {"janosi", "literal"};
    if (strcmp(name, "--terrain") == 0)
        r->terrain = v;
    else if (strcmp(name, "--terrain-file") == 0)
        r->terrain_file = v;
    else if (strcmp(name, "--set") == 0) {
        if (r->set_count >= CLI_MAX_LIST)
            return cli_error("too many --set"), -1;
        r->sets[r->set_count++] = v;
    } else if (strcmp(name, "--tyre") == 0) {
        if (r->tyre_count >= 16)
            return cli_error("too many --tyre"), -1;
        r->tyre[r->tyre_count++] = v;
    } else if (strcmp(name, "--model") == 0) {
        if (r->model_set_count >= 16)
            return cli_error("too many --model"), -1;
        r->model_sets[r->model_set_count++] = v;
    } else if (strcmp(name, "--stage") == 0)
        r->stage = v;
    else if (strcmp(name, "--pressure") == 0)
        return choice(name, v, pressures, 3, &r->pressure);
    else if (strcmp(name, "--exit") == 0)
        return choice(name, v, exits, 3, &r->exit);
    else if (strcmp(name, "--theta-m") == 0)
        return choice(name, v, refs, 2, &r->theta_m);
    else if (strcmp(name, "--base-shear") == 0)
        return choice(name, v, shears, 2, &r->base_shear);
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
        for (size_t i = 0; i < c->lib.count && i < CLI_MAX_LIST; ++i)
            c->terrains[c->terrain_count++] = c->lib.entries[i];
        return 0;
    }
    char buf[2048];
    snprintf(buf, sizeof buf, "%s", names);
    char *save = NULL;
    for (char *tok = spec->multi_terrain ? strtok_r(buf, ",", &save) : buf; tok;
         tok = spec->multi_terrain ? strtok_r(NULL, ",", &save) : NULL) {
        const tt_terrain_entry *e = tt_terrain_library_find(&c->lib, tok);
        if (!e) {
            cli_error("unknown terrain '%s'; run 'terratyre terrains' for the %zu names%s", tok,
                      c->lib.count, r->terrain_file ? " in that file" : "");
            return -1;
        }
        if (c->terrain_count >= CLI_MAX_LIST) {
            cli_error("at most %d terrains", CLI_MAX_LIST);
            return -1;
        }
        c->terrains[c->terrain_count++] = *e;
    }
    for (int k = 0; k < c->terrain_count; ++k)
        for (int i = 0; i < r->set_count; ++i)
            if (tt_terrain_entry_override(&c->terrains[k], r->sets[i], &err) != TT_OK) {
                cli_error("--set on terrain \"%s\": %s", c->terrains[k].name, err.message);
                return -1;
            }
    return 0;
}

static int build_models(cli *c, const raw_options *r, const cli_spec *spec)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", r->stage ? r->stage : "full");
    char *save = NULL;
    for (char *tok = spec->multi_stage ? strtok_r(buf, ",", &save) : buf; tok;
         tok = spec->multi_stage ? strtok_r(NULL, ",", &save) : NULL) {
        const int stage = tt_stage_from_name(tok);
        if (stage < 0) {
            cli_error("--stage '%s' is not one of: front, return, wong-reece, tread, full", tok);
            return -1;
        }
        if (c->model_count >= TT_STAGE_COUNT) {
            cli_error("--stage: at most %d stages", TT_STAGE_COUNT);
            return -1;
        }
        c->model_labels[c->model_count] = tt_stage_name((tt_stage)stage);
        c->models[c->model_count++] = tt_model_stage((tt_stage)stage);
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
        for (size_t i = 0; i < sizeof named / sizeof named[0]; ++i) {
            if (!named[i].value)
                continue;
            char assignment[128];
            snprintf(assignment, sizeof assignment, "%s=%s", named[i].key, named[i].value);
            if (assign_param(named[i].option, assignment, params, count, m) != 0)
                return -1;
        }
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

int cli_parse(cli *c, int argc, char **argv, const cli_spec *spec)
{
    raw_options r;
    memset(&r, 0, sizeof r);
    r.pressure = r.exit = r.theta_m = r.tread = r.base_shear = r.pneumatic = -1;
    c->tyre = tt_tyre_default();
    for (int i = 0; i < argc; ++i) {
        const char *arg = argv[i];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            fputs(spec->usage, stdout);
            c->help = 1;
            return EXIT_OK;
        }
        if (strcmp(arg, "--csv") == 0) {
            c->csv = 1;
            continue;
        }
        char name[64];
        const char *value = NULL;
        const char *eq = strncmp(arg, "--", 2) == 0 ? strchr(arg, '=') : NULL;
        if (eq && (size_t)(eq - arg) < sizeof name) {
            memcpy(name, arg, (size_t)(eq - arg));
            name[eq - arg] = '\0';
            value = eq + 1;
        } else {
            snprintf(name, sizeof name, "%s", arg);
        }
        const int takes_value = has_word(common_value_options, name) || has_word(spec->value_options, name);
        if (!takes_value) {
            const int own = spec->option ? spec->option(spec->ctx, name, NULL) : 0;
            if (own < 0)
                return EXIT_USAGE;
            if (own == 0) {
                cli_error("%s: unknown option '%s' (see 'terratyre %s --help')", c->command, arg,
                          c->command);
                return EXIT_USAGE;
            }
            continue;
        }
        if (!value) {
            if (i + 1 >= argc) {
                cli_error("%s needs a value", name);
                return EXIT_USAGE;
            }
            value = argv[++i];
        }
        int took = take_common(&r, c, name, value);
        if (took == 0 && spec->option)
            took = spec->option(spec->ctx, name, value);
        if (took < 0)
            return EXIT_USAGE;
    }
    if (select_terrains(c, &r, spec) != 0 || build_models(c, &r, spec) != 0)
        return EXIT_USAGE;
    size_t count;
    const tt_param_info *params = tt_tyre_params(&count);
    for (int i = 0; i < r.tyre_count; ++i)
        if (assign_param("--tyre", r.tyre[i], params, count, &c->tyre) != 0)
            return EXIT_USAGE;
    tt_error err;
    if (tt_tyre_validate(&c->tyre, &err) != TT_OK) {
        cli_error("%s", err.message);
        return EXIT_USAGE;
    }
    for (int k = 0; k < c->terrain_count; ++k) {
        double coef;
        if (tt_terrain_pressure_coefficient(&c->terrains[k].soil, c->tyre.width, &coef, &err) != TT_OK) {
            cli_error("terrain \"%s\": %s", c->terrains[k].name, err.message);
            return EXIT_USAGE;
        }
    }
    return EXIT_OK;
}

void cli_free(cli *c)
{
    tt_terrain_library_free(&c->lib);
}

int cli_output_open(cli_output *o, const char *path)
{
    memset(o, 0, sizeof o[0]);
    if (!path || strcmp(path, "-") == 0) {
        o->f = stdout;
        return 0;
    }
    if (strlen(path) >= sizeof o->final_path) {
        cli_error("output path too long");
        return -1;
    }
    strcpy(o->final_path, path);
    snprintf(o->temp_path, sizeof o->temp_path, "%s.partial", path);
    o->f = fopen(o->temp_path, "w");
    if (!o->f) {
        cli_error("cannot write %s: %s", o->temp_path, strerror(errno));
        return -1;
    }
    return 0;
}

int cli_output_close(cli_output *o, int success)
{
    if (!o->f)
        return -1;
    if (o->f == stdout) {
        return fflush(stdout) == 0 ? 0 : -1;
    }
    const int failed = ferror(o->f) | (fclose(o->f) != 0);
    o->f = NULL;
    if (!success || failed) {
        remove(o->temp_path);
        if (failed)
            cli_error("writing %s failed; nothing was written", o->final_path);
        return -1;
    }
    if (rename(o->temp_path, o->final_path) != 0) {
        cli_error("cannot create %s: %s", o->final_path, strerror(errno));
        remove(o->temp_path);
        return -1;
    }
    return 0;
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
        fprintf(f, "# terrain: %s (law %s;", e->name, tt_pressure_law_name(e->soil.law));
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
