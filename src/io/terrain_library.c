#include "terratyre/terrain_library.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "embedded_data.h"


const char *tt_provenance_name(tt_provenance p)
{
    static const char *const names[] = {"measured", "assumed", "override", "unused"};
    return (unsigned)p < 4 ? names[p] : "unknown";
}

static void set_message(tt_error *err, const char *fmt, const char *a, const char *b)
{
    if (err)
        snprintf(err->message, sizeof err->message, fmt, a, b);
}

/* Factor from a unit system's unit of key to SI (phi excepted: degrees). */
static int unit_factor(const char *system, const tt_param_info *info, double n, double *factor)
{
    const char *key = info->key;
    if (strcmp(info->unit, "-") == 0) { /* dimensionless in every system */
        *factor = 1.0;
        return 0;
    }
    if (strcmp(system, "SI") == 0) {
        *factor = 1.0;
    } else if (strcmp(system, "kN-kPa") == 0) {
        *factor = strcmp(key, "K") == 0 ? 1.0 : 1e3;
    } else if (strcmp(system, "lb-in") == 0) {
        const double lbf = 4.4482216152605, in = 0.0254, psi = lbf / (in * in);
        if (strcmp(key, "kc") == 0)
            *factor = lbf / pow(in, n + 1.0);
        else if (strcmp(key, "kphi") == 0)
            *factor = lbf / pow(in, n + 2.0);
        else if (strcmp(key, "c") == 0 || strcmp(key, "k1") == 0)
            *factor = psi;
        else if (strcmp(key, "k2") == 0 || strcmp(key, "gamma") == 0 || strcmp(key, "k0") == 0)
            *factor = psi / in;
        else if (strcmp(key, "Au") == 0)
            *factor = psi / (in * in);
        else if (strcmp(key, "K") == 0)
            *factor = in;
        else
            return -1;
    } else {
        return -1;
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
            tt_config_error_at(err, config, table->line, 1, "[%s%s] is missing the required key %s",
                               table->is_array ? "[" : "", table->name, key);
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
        unit_factor(units, info, n, &factor);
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
    if (strcmp(info->key, "gamma") == 0 && x->soil.law != TT_LAW_REECE) { /* optional */
        *provenance = TT_PROVENANCE_UNUSED;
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

static void normalise(const char *in, char *out, size_t size)
{
    size_t n = 0;
    for (; *in && n + 1 < size; ++in)
        if (isalnum((unsigned char)*in))
            out[n++] = (char)tolower((unsigned char)*in);
    out[n] = '\0';
}

const tt_terrain_entry *tt_terrain_library_find(const tt_terrain_library *lib, const char *name)
{
    char want[96], have[96];
    normalise(name, want, sizeof want);
    if (!want[0])
        return NULL;
    for (size_t i = 0; i < lib->count; ++i) {
        normalise(lib->entries[i].name, have, sizeof have);
        if (strcmp(want, have) == 0)
            return &lib->entries[i];
    }
    return NULL;
}

tt_status tt_terrain_library_parse(const char *text, const char *name, tt_terrain_library *lib,
                                   tt_error *err)
{
    tt_config config;
    tt_status st = tt_config_parse(text, name, &config, err);
    if (st != TT_OK)
        return st;
    tt_config_table *assumed = NULL;
    size_t records = 0;
    for (size_t i = 0; i < config.count && st == TT_OK; ++i) {
        tt_config_table *t = &config.tables[i];
        if (strcmp(t->name, "assumed") == 0 && !t->is_array)
            assumed = t;
        else if (strcmp(t->name, "terrain") == 0 && t->is_array)
            ++records;
        else if (t->name[0]) {
            tt_config_error_at(err, &config, t->line, 1,
                               "unknown section %s%s%s (allowed: [assumed], [[terrain]])",
                               t->is_array ? "[[" : "[", t->name, t->is_array ? "]]" : "]");
            st = TT_ERR_INVALID;
        } else {
            st = tt_config_check_used(&config, t, err);
        }
    }
    if (st == TT_OK && records == 0) {
        tt_config_error_at(err, &config, 1, 1, "no [[terrain]] records");
        st = TT_ERR_INVALID;
    }
    tt_terrain_library out = {NULL, 0};
    if (st == TT_OK) {
        out.entries = calloc(records, sizeof *out.entries);
        if (!out.entries) {
            set_message(err, "%s: out of memory%s", name, "");
            st = TT_ERR_INVALID;
        }
    }
    for (size_t i = 0; i < config.count && st == TT_OK; ++i) {
        tt_config_table *t = &config.tables[i];
        if (!(t->is_array && strcmp(t->name, "terrain") == 0))
            continue;
        tt_terrain_entry *e = &out.entries[out.count];
        st = tt_terrain_entry_from_table(&config, t, assumed, e, err);
        if (st == TT_OK && tt_terrain_library_find(&out, e->name)) {
            tt_config_error_at(err, &config, t->line, 1, "terrain \"%s\" is defined twice", e->name);
            st = TT_ERR_INVALID;
        }
        if (st == TT_OK)
            out.count++;
    }
    if (st == TT_OK && assumed)
        st = tt_config_check_used(&config, assumed, err);
    tt_config_free(&config);
    if (st != TT_OK) {
        free(out.entries);
        return st;
    }
    *lib = out;
    return TT_OK;
}

tt_status tt_terrain_library_load(const char *path, tt_terrain_library *lib, tt_error *err)
{
    char *text;
    tt_status st = tt_read_text_file(path, &text, err);
    if (st != TT_OK)
        return st;
    st = tt_terrain_library_parse(text, path, lib, err);
    free(text);
    return st;
}

tt_status tt_terrain_library_builtin(tt_terrain_library *lib, tt_error *err)
{
    return tt_terrain_library_parse(tt_embedded_terrains, "<built-in terrains.toml>", lib, err);
}

void tt_terrain_library_free(tt_terrain_library *lib)
{
    free(lib->entries);
    lib->entries = NULL;
    lib->count = 0;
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
    const tt_param_info *info = tt_param_find(params, count, key);
    if (!info) {
        set_message(err, "override '%s': %s is not a terrain value (n, kc, kphi, k1, k2, kc_prime, "
                         "kphi_prime, gamma, c, phi, K, k0, Au, c1, c2)",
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
