/* One terrain record: its values in the file's units, provenance, assumed
 * and fitted marks, and overrides of an entry (terratyre/terrain_library.h). */
#include "terratyre/terrain_library.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>



const char *tt_provenance_name(tt_provenance p)
{
    static const char *const names[] = {"measured", "assumed", "override", "unused", "not given", "fitted"};
    return (unsigned)p < sizeof names / sizeof names[0] ? names[p] : "unknown";
}

static void set_message(tt_error *err, const char *fmt, const char *a, const char *b)
{
    if (err)
        snprintf(err->message, sizeof err->message, fmt, a, b);
}

/* Units of the values that are not SI in the literature's systems; the
 * others are SI in every system (phi excepted: degrees). */
static const struct file_unit {
    const char *key, *kn_unit, *lb_unit;
    double kn_factor;
    int lb_kind; /* the lb-in factor: 0 psi, 1 psi/in, 2 psi/in^2, 3 in, 4 lbf/in^(n+1), 5 lbf/in^(n+2) */
} file_units[] = {
    {"kc", "kN/m^(n+1)", "lb/in^(n+1)", 1e3, 4},
    {"kphi", "kN/m^(n+2)", "lb/in^(n+2)", 1e3, 5},
    {"c", "kPa", "lb/in^2", 1e3, 0},
    {"k1", "kPa", "lb/in^2", 1e3, 0},
    {"k2", "kPa/m", "lb/in^3", 1e3, 1},
    {"gamma", "kN/m^3", "lb/in^3", 1e3, 1},
    {"K", "m", "in", 1.0, 3},
    {"Ky", "m", "in", 1.0, 3},
    {"k0", "kN/m^3", "lb/in^3", 1e3, 1},
    {"Au", "kN/m^4", "lb/in^4", 1e3, 2},
};

int tt_terrain_file_unit(const char *system, const tt_param_info *info, double n, double *factor,
                         const char **unit)
{
    const int si = strcmp(system, "SI") == 0, kn = strcmp(system, "kN-kPa") == 0,
              lb = strcmp(system, "lb-in") == 0;
    if (!si && !kn && !lb)
        return -1;
    *factor = 1.0;
    *unit = info->unit;
    if (si)
        return 0;
    for (size_t i = 0; i < sizeof file_units / sizeof file_units[0]; ++i) {
        const struct file_unit *u = &file_units[i];
        if (strcmp(info->key, u->key) != 0)
            continue;
        const double lbf = 4.4482216152605, in = 0.0254, psi = lbf / (in * in);
        const double lb_factors[] = {psi, psi / in, psi / (in * in), in, lbf / pow(in, n + 1.0),
                                     lbf / pow(in, n + 2.0)};
        *factor = kn ? u->kn_factor : lb_factors[u->lb_kind];
        *unit = kn ? u->kn_unit : u->lb_unit;
    }
    return 0;
}

static int known_units(const char *system)
{
    return strcmp(system, "SI") == 0 || strcmp(system, "kN-kPa") == 0 ||
           strcmp(system, "lb-in") == 0;
}

static tt_status take_string(const tt_config *config, tt_config_table *table, const char *key,
                             int required, char *out, size_t size, tt_error *err)
{
    tt_config_entry *e = tt_config_take(table, key);
    if (!e) {
        if (required) {
            tt_config_error_at(err, config, table->line, 1, "%s%s%s is missing the required key %s",
                               table->is_array ? "[[" : "[", table->name, table->is_array ? "]]" : "]", key);
            return TT_ERR_INVALID;
        }
        return TT_OK;
    }
    if (e->type != TT_VALUE_STRING) {
        tt_config_error_at(err, config, e->line, e->column, "%s must be a \"quoted string\"", key);
        return TT_ERR_INVALID;
    }
    if (strlen(e->text) >= size) {
        tt_config_error_at(err, config, e->line, e->column, "%s is longer than %zu characters", key,
                           size - 1);
        return TT_ERR_INVALID;
    }
    snprintf(out, size, "%s", e->text);
    return TT_OK;
}

static tt_status units_of(const tt_config *config, tt_config_table *table, char *units,
                          size_t size, tt_error *err)
{
    tt_status st = take_string(config, table, "units", 1, units, size, err);
    if (st != TT_OK)
        return st;
    if (!known_units(units)) {
        const tt_config_entry *e = tt_config_take(table, "units");
        tt_config_error_at(err, config, e->line, e->column,
                           "units = \"%s\" is not a known unit system (allowed: \"SI\", "
                           "\"kN-kPa\", \"lb-in\")",
                           units);
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

/* Reads one parameter from table in its unit system; 1 if present. */
static int read_param(const tt_config *config, tt_config_table *table, const char *units,
                      const tt_param_info *info, double n, tt_terrain *soil, tt_status *st,
                      tt_error *err)
{
    tt_config_entry *e = tt_config_take(table, info->key);
    if (!e)
        return 0;
    if (e->type != TT_VALUE_NUMBER) {
        tt_config_error_at(err, config, e->line, e->column, "%s must be a number", info->key);
        *st = TT_ERR_INVALID;
        return 1;
    }
    double si;
    if (strcmp(info->key, "phi") == 0) {
        si = tt_param_from_shown(info, e->number);
    } else {
        double factor = 1.0;
        const char *unit;
        tt_terrain_file_unit(units, info, n, &factor, &unit);
        si = e->number * factor;
    }
    tt_error why;
    if (tt_param_check(info, si, &why) != TT_OK) {
        tt_config_error_at(err, config, e->line, e->column, "%s = %.9g (%s units): %s", info->key,
                           e->number, units, why.message);
        *st = TT_ERR_INVALID;
        return 1;
    }
    tt_param_set(info, soil, si);
    *st = TT_OK;
    return 1;
}

/* One terrain value: from the record, else from [assumed], else missing
 * (an error, unless the law does not need it); *provenance says which. */
static tt_status take_value(const tt_config *config, tt_config_table *table, tt_config_table *assumed,
                            const char *assumed_units, const tt_param_info *info, tt_terrain_entry *x,
                            tt_provenance *provenance, tt_error *err)
{
    tt_status st = TT_OK;
    if (!tt_terrain_param_applies(x->soil.law, info)) {
        *provenance = TT_PROVENANCE_UNUSED;
        const tt_config_entry *e = tt_config_take(table, info->key);
        if (e) {
            tt_config_error_at(err, config, e->line, e->column, "%s is not read by the %s pressure law",
                               info->key, tt_pressure_law_name(x->soil.law));
            return TT_ERR_INVALID;
        }
        return TT_OK;
    }
    if (read_param(config, table, x->units, info, x->soil.n, &x->soil, &st, err)) {
        *provenance = TT_PROVENANCE_MEASURED;
        return st;
    }
    if (assumed && read_param(config, assumed, assumed_units, info, x->soil.n, &x->soil, &st, err)) {
        *provenance = TT_PROVENANCE_ASSUMED;
        return st;
    }
    if (info->flags & TT_PARAM_OPTIONAL) { /* read by some models only: they refuse without it */
        *provenance = TT_PROVENANCE_MISSING;
        tt_param_set(info, &x->soil, NAN);
        return TT_OK;
    }
    tt_config_error_at(err, config, table->line, 1,
                       "terrain \"%s\" has no value for %s (%s, %s) and no [assumed] default", x->name,
                       info->key, info->description, info->unit);
    return TT_ERR_INVALID;
}

/* assumed = ["K", ...]: marks values of the record as assumed. */
static tt_status take_assumed_marks(const tt_config *config, tt_config_table *table, tt_terrain_entry *x,
                                    tt_error *err)
{
    size_t count;
    const tt_param_info *params = tt_terrain_params(&count);
    tt_config_entry *marks = tt_config_take(table, "assumed");
    if (marks) {
        if (marks->type != TT_VALUE_LIST) {
            tt_config_error_at(err, config, marks->line, marks->column,
                               "assumed must be a list of keys, e.g. [\"K\", \"c1\"]");
            return TT_ERR_INVALID;
        }
        const char *key = marks->text;
        for (int k = 0; k < marks->list_count; ++k, key += strlen(key) + 1) {
            const tt_param_info *info = tt_param_find(params, count, key);
            if (!info || x->provenance[info - params] == TT_PROVENANCE_UNUSED) {
                tt_config_error_at(err, config, marks->line, marks->column,
                                   "assumed lists \"%s\", which is not a value of this terrain",
                                   key);
                return TT_ERR_INVALID;
            }
            x->provenance[info - params] = TT_PROVENANCE_ASSUMED;
        }
    }
    return TT_OK;
}

/* fit_warnings = ["...", ...]: what terratyre fit warned of, joined by "; " */
static tt_status take_fit_warnings(const tt_config *config, tt_config_table *table, tt_terrain_entry *x,
                                   tt_error *err)
{
    tt_config_entry *e = tt_config_take(table, "fit_warnings");
    if (!e)
        return TT_OK;
    if (e->type != TT_VALUE_LIST) {
        tt_config_error_at(err, config, e->line, e->column, "fit_warnings must be a list of strings");
        return TT_ERR_INVALID;
    }
    const char *item = e->text;
    for (int k = 0; k < e->list_count; ++k, item += strlen(item) + 1) {
        const size_t used = strlen(x->fit_warnings);
        snprintf(x->fit_warnings + used, sizeof x->fit_warnings - used, "%s%s", k ? "; " : "", item);
    }
    return TT_OK;
}

/* fitted = ["n", ...], fitted_source = "...", covariance = [...]: what
 * terratyre fit writes.  The covariance must match the fitted list. */
static tt_status take_fitted(const tt_config *config, tt_config_table *table, tt_terrain_entry *x,
                             tt_error *err)
{
    size_t count;
    const tt_param_info *params = tt_terrain_params(&count);
    tt_config_entry *marks = tt_config_take(table, "fitted");
    tt_config_entry *cov = tt_config_take(table, "covariance");
    tt_status st = take_fit_warnings(config, table, x, err);
    if (st == TT_OK)
        st = take_string(config, table, "fitted_source", 0, x->fitted_source, sizeof x->fitted_source, err);
    if (st != TT_OK || !marks) {
        if (st == TT_OK && cov) {
            tt_config_error_at(err, config, cov->line, cov->column, "covariance needs fitted = [...]: "
                               "the values it covers, in its order");
            st = TT_ERR_INVALID;
        }
        return st;
    }
    if (marks->type != TT_VALUE_LIST || marks->list_count > TT_TERRAIN_FIT_MAX) {
        tt_config_error_at(err, config, marks->line, marks->column,
                           "fitted must be a list of at most %d keys, e.g. [\"n\", \"kphi\"]", TT_TERRAIN_FIT_MAX);
        return TT_ERR_INVALID;
    }
    const char *key = marks->text;
    for (int k = 0; k < marks->list_count; ++k, key += strlen(key) + 1) {
        const tt_param_info *info = tt_param_find(params, count, key);
        const int i = info ? (int)(info - params) : -1;
        if (i < 0 || x->provenance[i] == TT_PROVENANCE_UNUSED || x->provenance[i] == TT_PROVENANCE_MISSING) {
            tt_config_error_at(err, config, marks->line, marks->column,
                               "fitted lists \"%s\", which is not a value this record gives", key);
            return TT_ERR_INVALID;
        }
        for (int j = 0; j < k; ++j)
            if (x->fitted_param[j] == i) {
                tt_config_error_at(err, config, marks->line, marks->column, "fitted lists \"%s\" twice", key);
                return TT_ERR_INVALID;
            }
        x->provenance[i] = TT_PROVENANCE_FITTED;
        x->fitted_param[k] = i;
    }
    if (!cov)
        return TT_OK;
    const int n = marks->list_count;
    if (cov->type != TT_VALUE_LIST || cov->list_count != n * n) {
        tt_config_error_at(err, config, cov->line, cov->column,
                           "covariance must be a list of %d x %d = %d numbers (row-major, in the order of "
                           "fitted)", n, n, n * n);
        return TT_ERR_INVALID;
    }
    const char *item = cov->text;
    for (int k = 0; k < n * n; ++k, item += strlen(item) + 1) {
        const char *why;
        if (tt_parse_number(item, &x->covariance[k], &why) != 0) {
            tt_config_error_at(err, config, cov->line, cov->column, "covariance item %d (\"%s\") is not a "
                               "number", k + 1, item);
            return TT_ERR_INVALID;
        }
    }
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const double ab = x->covariance[a * n + b], ba = x->covariance[b * n + a];
            const double scale = sqrt(fabs(x->covariance[a * n + a] * x->covariance[b * n + b]));
            if ((a == b && ab < 0.0) || fabs(ab - ba) > 1e-9 * scale || fabs(ab) > scale * (1.0 + 1e-9)) {
                tt_config_error_at(err, config, cov->line, cov->column,
                                   "covariance is not a covariance matrix at (%d, %d): it must be symmetric, "
                                   "with a non-negative diagonal and correlations within [-1, 1]", a + 1, b + 1);
                return TT_ERR_INVALID;
            }
        }
    x->fitted_count = n;
    return TT_OK;
}

tt_status tt_terrain_entry_from_table(const tt_config *config, tt_config_table *table,
                                      tt_config_table *assumed, tt_terrain_entry *entry,
                                      tt_error *err)
{
    tt_terrain_entry x;
    memset(&x, 0, sizeof x);
    snprintf(x.source, sizeof x.source, "unspecified");
    tt_status st = take_string(config, table, "name", 1, x.name, sizeof x.name, err);
    if (st == TT_OK)
        st = take_string(config, table, "source", 0, x.source, sizeof x.source, err);
    if (st == TT_OK)
        st = units_of(config, table, x.units, sizeof x.units, err);
    char law[32] = "bekker";
    if (st == TT_OK)
        st = take_string(config, table, "law", 0, law, sizeof law, err);
    if (st != TT_OK)
        return st;
    const int law_id = tt_pressure_law_from_name(law);
    if (law_id < 0) {
        const tt_config_entry *e = tt_config_take(table, "law");
        char names[256];
        tt_choice_names(tt_choice(TT_CHOICE_LAW), "\", \"", names, sizeof names);
        tt_config_error_at(err, config, e->line, e->column,
                           "law = \"%s\" is not a pressure law (allowed: \"%s\")", law, names);
        return TT_ERR_INVALID;
    }
    x.soil.law = (tt_pressure_law)law_id;

    tt_config_entry *moisture = tt_config_take(table, "moisture");
    if (moisture) {
        if (moisture->type != TT_VALUE_NUMBER || !(moisture->number >= 0.0 && moisture->number <= 1000.0)) {
            tt_config_error_at(err, config, moisture->line, moisture->column,
                               "moisture must be a number in [0, 1000] per cent (leave it out "
                               "when unknown)");
            return TT_ERR_INVALID;
        }
        x.has_moisture = 1;
        x.moisture = moisture->number;
    }

    char assumed_units[16] = "";
    if (assumed) {
        st = units_of(config, assumed, assumed_units, sizeof assumed_units, err);
        if (st == TT_OK)
            st = take_string(config, assumed, "source", 0, x.assumed_source,
                             sizeof x.assumed_source, err);
        if (st != TT_OK)
            return st;
    }

    size_t count;
    const tt_param_info *params = tt_terrain_params(&count);
    /* n first: the imperial moduli's units depend on it */
    for (int pass = 0; pass < 2; ++pass) {
        for (size_t i = 0; i < count; ++i) {
            if ((strcmp(params[i].key, "n") == 0) != (pass == 0))
                continue;
            st = take_value(config, table, assumed, assumed_units, &params[i], &x, &x.provenance[i], err);
            if (st != TT_OK)
                return st;
        }
    }

    st = take_assumed_marks(config, table, &x, err);
    if (st == TT_OK)
        st = take_fitted(config, table, &x, err);
    if (st != TT_OK)
        return st;
    st = tt_config_check_used(config, table, err);
    if (st != TT_OK)
        return st;
    tt_error why;
    if (tt_terrain_validate(&x.soil, &why) != TT_OK) {
        tt_config_error_at(err, config, table->line, 1, "terrain \"%s\": %s", x.name, why.message);
        return TT_ERR_INVALID;
    }
    *entry = x;
    return TT_OK;
}

/* law=NAME: values the new law reads that the entry never had become
 * missing; values it no longer reads become unused (kept, not shown). */
static tt_status change_law(tt_terrain_entry *entry, const char *name, tt_error *err)
{
    const int law = tt_pressure_law_from_name(name);
    if (law < 0) {
        char names[256];
        tt_choice_names(tt_choice(TT_CHOICE_LAW), ", ", names, sizeof names);
        set_message(err, "override law=%s: not a pressure law (allowed: %s)", name, names);
        return TT_ERR_INVALID;
    }
    size_t count;
    const tt_param_info *params = tt_terrain_params(&count);
    entry->soil.law = (tt_pressure_law)law;
    for (size_t i = 0; i < count; ++i) {
        tt_provenance *p = &entry->provenance[i];
        if (!tt_terrain_param_applies(entry->soil.law, &params[i])) {
            if (*p != TT_PROVENANCE_MISSING)
                *p = TT_PROVENANCE_UNUSED;
        } else if (*p == TT_PROVENANCE_UNUSED) {
            *p = TT_PROVENANCE_MISSING;
            tt_param_set(&params[i], &entry->soil, NAN);
        }
    }
    return TT_OK;
}

tt_status tt_terrain_entry_check(const tt_terrain_entry *entry, tt_error *err)
{
    size_t count;
    const tt_param_info *params = tt_terrain_params(&count);
    for (size_t i = 0; i < count; ++i) {
        if (entry->provenance[i] != TT_PROVENANCE_MISSING || (params[i].flags & TT_PARAM_OPTIONAL))
            continue;
        if (err)
            snprintf(err->message, sizeof err->message,
                     "terrain \"%s\" with law = %s has no value for %s (%s, SI unit %s): set it, "
                     "e.g. --set %s=VALUE",
                     entry->name, tt_pressure_law_name(entry->soil.law), params[i].key,
                     params[i].description, params[i].unit, params[i].key);
        return TT_ERR_INVALID;
    }
    return tt_terrain_validate(&entry->soil, err);
}

tt_status tt_terrain_entry_override(tt_terrain_entry *entry, const char *assignment,
                                    tt_error *err)
{
    const char *eq = strchr(assignment, '=');
    char key[64];
    if (!eq || eq == assignment || (size_t)(eq - assignment) >= sizeof key) {
        set_message(err, "override '%s' is not of the form key=value (e.g. K=0.02)%s", assignment,
                    "");
        return TT_ERR_INVALID;
    }
    memcpy(key, assignment, (size_t)(eq - assignment));
    key[eq - assignment] = '\0';
    size_t count;
    const tt_param_info *params = tt_terrain_params(&count);
    if (strcmp(key, "law") == 0)
        return change_law(entry, eq + 1, err);
    const tt_param_info *info = tt_param_find(params, count, key);
    if (!info) {
        set_message(err, "override '%s': %s is not a terrain value (law, n, n1, kc, kphi, k1, k2, "
                         "kc_prime, kphi_prime, gamma, c, phi, K, k0, Au, c1, c2, n2)",
                    assignment, key);
        return TT_ERR_INVALID;
    }
    if (!tt_terrain_param_applies(entry->soil.law, info)) {
        set_message(err, "override '%s': the terrain's pressure law does not read %s", assignment,
                    key);
        return TT_ERR_INVALID;
    }
    double value;
    const char *why;
    if (tt_parse_number(eq + 1, &value, &why) != 0) {
        if (err)
            snprintf(err->message, sizeof err->message, "override '%s': '%s' is %s", assignment,
                     eq + 1, why);
        return TT_ERR_INVALID;
    }
    const double si = tt_param_from_shown(info, value);
    const tt_status st = tt_param_check(info, si, err);
    if (st != TT_OK)
        return st;
    tt_param_set(info, &entry->soil, si);
    entry->provenance[info - params] = TT_PROVENANCE_OVERRIDE;
    return TT_OK;
}
