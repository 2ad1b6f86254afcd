#include "options.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "messages.h"
#include "values.h"
#include "terratyre/terratyre.h"

static const cli_option *find(const cli_option_set *sets, int set_count, const char *name, int *set)
{
    for (int s = 0; s < set_count; ++s)
        for (int i = 0; i < sets[s].count; ++i)
            if (sets[s].rows[i].kind != CLI_HEADING && strcmp(sets[s].rows[i].name, name) == 0) {
                *set = s;
                return &sets[s].rows[i];
            }
    return NULL;
}

/* Checks value against the row's kind. */
static int check(const cli_option *o, const char *text, cli_value *v)
{
    v->text = text;
    switch (o->kind) {
    case CLI_NUMBER:
        return cli_number(o->name, text, o->lo, o->hi, &v->number);
    case CLI_WHOLE:
        if (cli_number(o->name, text, o->lo, o->hi, &v->number) != 0)
            return -1;
        if (v->number != floor(v->number))
            return cli_error("%s %s must be a whole number in [%g, %g]", o->name, text, o->lo, o->hi), -1;
        return 0;
    case CLI_CHOICE:
        return cli_choice(o->name, text, o->choice, &v->choice);
    case CLI_SWITCH:
        if (strcmp(text, "on") == 0 || strcmp(text, "1") == 0 || strcmp(text, "yes") == 0)
            v->choice = 1;
        else if (strcmp(text, "off") == 0 || strcmp(text, "0") == 0 || strcmp(text, "no") == 0)
            v->choice = 0;
        else
            return cli_error("%s '%s' must be on or off", o->name, text), -1;
        return 0;
    case CLI_ASSIGN:
        if (!strchr(text, '=') || text[0] == '=')
            return cli_error("%s '%s' must be key=value", o->name, text), -1;
        return 0;
    default:
        return 0;
    }
}

int cli_read_options(int argc, char **argv, const cli_option_set *sets, int set_count,
                     const char **positional, const char *command, const char *synopsis)
{
    for (int i = 0; i < argc; ++i) {
        const char *arg = argv[i];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            cli_print_options(stdout, synopsis, sets, set_count);
            return 1;
        }
        if (positional && !*positional && i == 0 && arg[0] && arg[0] != '-') {
            *positional = arg;
            continue;
        }
        /* --name=value, or --name value */
        const char *eq = strncmp(arg, "--", 2) == 0 ? strchr(arg, '=') : NULL;
        char *name = eq ? strndup(arg, (size_t)(eq - arg)) : strdup(arg);
        if (!name)
            return cli_error("out of memory"), -1;
        int s = 0;
        const cli_option *o = find(sets, set_count, name, &s);
        free(name);
        if (!o) {
            cli_error("%s: unknown option '%s' (see 'terratyre %s --help')", command, arg, command);
            return -1;
        }
        const char *text = eq ? eq + 1 : NULL;
        if (o->kind == CLI_FLAG && text) {
            cli_error("%s takes no value", o->name);
            return -1;
        }
        if (o->kind != CLI_FLAG && !text) {
            if (i + 1 >= argc) {
                cli_error("%s needs a value", o->name);
                return -1;
            }
            text = argv[++i];
        }
        cli_value v = {text, 0.0, 0};
        if ((text && check(o, text, &v) != 0) || sets[s].take(sets[s].ctx, o, &v) != 0)
            return -1;
    }
    return 0;
}

/* The keys of a parameter table with their defaults. */
static void table_keys(FILE *f, cli_table table)
{
    size_t n = 0;
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    const tt_param_info *p = table == CLI_TERRAIN_TABLE ? tt_terrain_params(&n)
                             : table == CLI_TYRE_TABLE  ? tt_tyre_params(&n)
                                                        : tt_model_params(&n);
    const void *object = table == CLI_TYRE_TABLE ? (const void *)&tyre
                         : table == CLI_MODEL_TABLE ? (const void *)&model : NULL;
    int column = 88;
    for (size_t i = 0; i < n; ++i) {
        char item[64];
        if (object)
            snprintf(item, sizeof item, "%s=%g", p[i].key, tt_param_to_shown(&p[i], tt_param_get(&p[i], object)));
        else
            snprintf(item, sizeof item, "%s", p[i].key);
        if (column + 1 + (int)strlen(item) >= 88) {
            fputs("\n                        ", f);
            column = 24 + fprintf(f, "%s", item);
        } else {
            column += fprintf(f, " %s", item);
        }
    }
}

static void print_row(FILE *f, const cli_option *o)
{
    if (o->kind == CLI_HEADING) {
        fprintf(f, "%s:\n", o->name);
        return;
    }
    char left[64];
    char names[256] = "";
    if (o->kind == CLI_CHOICE || o->kind == CLI_CHOICES)
        tt_choice_names(tt_choice(o->choice), "|", names, sizeof names);
    const char *metavar = o->metavar ? o->metavar : o->kind == CLI_SWITCH ? "on|off" : names;
    snprintf(left, sizeof left, "%s%s%s", o->name, o->kind == CLI_FLAG ? "" : " ", o->kind == CLI_FLAG ? "" : metavar);
    fprintf(f, "  %-21s", left);
    if (strlen(left) >= 21)
        fputs("\n                       ", f);
    for (const char *p = o->help; *p; ++p)
        fputs(*p == '\n' ? "\n                       " : (char[]){*p, 0}, f);
    if ((o->kind == CLI_NUMBER || o->kind == CLI_WHOLE || o->kind == CLI_NUMBERS) && o->hi > o->lo)
        fprintf(f, " [%g, %g]", o->lo, o->hi);
    if (o->default_key) {
        size_t n;
        const tt_param_info *p = tt_model_params(&n);
        const tt_param_info *info = tt_param_find(p, n, o->default_key);
        const tt_model m = tt_model_default();
        if (info)
            fprintf(f, " (default %g)", tt_param_to_shown(info, tt_param_get(info, &m)));
    }
    if (o->kind == CLI_ASSIGN)
        table_keys(f, o->table);
    fputc('\n', f);
}

void cli_print_options(FILE *f, const char *synopsis, const cli_option_set *sets, int set_count)
{
    fputs(synopsis, f);
    for (int s = 0; s < set_count; ++s)
        for (int i = 0; i < sets[s].count; ++i)
            print_row(f, &sets[s].rows[i]);
}
