/* Terrain libraries: a file's [[terrain]] records (or the built-in
 * library) read into entries, found by name. */
#include "terratyre/terrain_library.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "embedded_data.h"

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
        else if (!t->is_array && (strcmp(t->name, "tyre") == 0 || strcmp(t->name, "model") == 0))
            continue; /* a fitted record's set-up, read by tt_fitted_load (terratyre/fitted.h) */
        else if (t->name[0]) {
            tt_config_error_at(err, &config, t->line, 1,
                               "unknown section %s%s%s (allowed: [assumed], [[terrain]], and a fitted record's [tyre] and [model])",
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
            snprintf(err->message, sizeof err->message, "%s: out of memory", name);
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
