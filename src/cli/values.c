/* Option values: strict numbers, lists, choices and the rut. */
#include "values.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "messages.h"
#include "terratyre/config_file.h"

int cli_number(const char *option, const char *text, double lo, double hi, double *out)
{
    double v;
    const char *why;
    if (tt_parse_number(text, &v, &why) != 0) {
        double first;
        const char *ignored;
        char head[64];
        const size_t cut = strcspn(text, ",:");
        snprintf(head, sizeof head, "%.*s", (int)(cut < sizeof head - 1 ? cut : sizeof head - 1), text);
        if (text[cut] && tt_parse_number(head, &first, &ignored) == 0)
            cli_error("%s '%s' is a list or a range, and %s takes one number: `terratyre sweep` takes lists "
                      "(A,B,C) and ranges (START:STOP:STEP) of loads, sinkages, slips and slip angles",
                      option, text, option);
        else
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

typedef struct number_list {
    const char *option;
    double lo, hi, *out;
    int max, count;
} number_list;

static int take_number(void *ctx, const char *item)
{
    number_list *l = ctx;
    if (l->count >= l->max) {
        cli_error("%s: at most %d values", l->option, l->max);
        return -1;
    }
    return cli_number(l->option, item, l->lo, l->hi, &l->out[l->count++]);
}

int cli_number_list(const char *option, const char *text, double lo, double hi, double *out,
                    int max)
{
    number_list l = {option, lo, hi, out, max, 0};
    return cli_for_each_item(option, text, 1, take_number, &l) == 0 ? l.count : -1;
}

int cli_rut(const char *text, tt_terrain_state *state)
{
    double v[2];
    const int count = cli_number_list("--rut", text, 0.0, 1e12, v, 2);
    if (count < 0)
        return -1; /* said */
    if (count != 2) {
        cli_error("--rut %s must be ZU,PU: the loaded depth [m] and its pressure [Pa]", text);
        return -1;
    }
    if (!(v[0] < 10.0)) {
        cli_error("--rut %s: the loaded depth %g m is beyond 10 m", text, v[0]);
        return -1;
    }
    state->loaded_depth = v[0];
    state->loaded_pressure = v[1];
    return 0;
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

/* Each comma-separated item of list (or list whole when !split), in turn;
 * an empty item is an error. */
int cli_for_each_item(const char *option, const char *list, int split, int (*fn)(void *, const char *),
                      void *ctx)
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

void cli_warn_angle_units(const tt_terrain_entry *e)
{
    const double deg = e->soil.phi * 180.0 / M_PI;
    if (deg > 0.0 && deg < 1.6) {
        fputs("terratyre: warning: terrain \"", stderr);
        cli_write_escaped(stderr, e->name);
        fprintf(stderr, "\": phi = %.6g deg is below 1.6 deg: was it given in radians? The command line "
                        "and its files take phi in degrees (%.6g rad would be %.4g deg)\n",
                deg, deg, deg * 180.0 / M_PI);
    }
}
