/* Fitted records: a terrain record with the tyre and model of its fit. */
#include "terratyre/fitted.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "setup_sections.h"

/* snprintf that keeps counting past a full buffer */
static void append(char *buf, size_t size, size_t *n, const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    const int k = vsnprintf(*n < size ? buf + *n : NULL, *n < size ? size - *n : 0, format, ap);
    va_end(ap);
    if (k > 0)
        *n += (size_t)k;
}

static void append_params(char *buf, size_t size, size_t *n, const tt_param_info *p, size_t count,
                          const void *object)
{
    for (size_t i = 0; i < count; ++i)
        append(buf, size, n, "%s = %.17g\n", p[i].key, tt_param_to_shown(&p[i], tt_param_get(&p[i], object)));
}

size_t tt_fitted_setup_text(const tt_tyre *tyre, const tt_model *m, const char *stage, char *buf, size_t size)
{
    size_t n = 0, count;
    if (size)
        buf[0] = '\0';
    append(buf, size, &n, "[tyre]\n");
    const tt_param_info *p = tt_tyre_params(&count);
    append_params(buf, size, &n, p, count, tyre);
    append(buf, size, &n, "[model]\nstage = \"%s\"\n", stage);
    const tt_model_switch *sw = tt_model_switches(&count);
    for (size_t i = 0; i < count; ++i) {
        const tt_choice_info *c = tt_choice(sw[i].id);
        int value;
        memcpy(&value, (const char *)m + sw[i].offset, sizeof value); /* the enums are ints */
        append(buf, size, &n, "%s = \"%s\"\n", c->key, tt_choice_name(c, value));
    }
    append(buf, size, &n, "tread = %s\npneumatic = %s\n", m->tread ? "true" : "false",
           m->pneumatic ? "true" : "false");
    p = tt_model_params(&count);
    append_params(buf, size, &n, p, count, m);
    return n;
}

static tt_status read_setup(const tt_config *config, tt_fitted *out, tt_error *err)
{
    int have_tyre = 0, have_model = 0;
    size_t count;
    const tt_param_info *p = tt_tyre_params(&count);
    tt_status st = TT_OK;
    for (size_t i = 0; i < config->count && st == TT_OK; ++i) {
        tt_config_table *t = &config->tables[i];
        if (t->is_array)
            continue;
        if (strcmp(t->name, "tyre") == 0) {
            have_tyre = 1;
            st = tt_config_apply_params(config, t, p, count, &out->tyre, err);
        } else if (strcmp(t->name, "model") == 0) {
            have_model = 1;
            st = tt_read_model_section(config, t, &out->model, out->stage, sizeof out->stage, NULL, err);
        } else {
            continue;
        }
        if (st == TT_OK)
            st = tt_config_check_used(config, t, err);
    }
    if (st == TT_OK && !(have_tyre && have_model)) {
        tt_config_error_at(err, config, 1, 1,
                           "not a fitted record with its set-up: no [%s] section (a terrain file, or a record "
                           "of an earlier terratyre fit: read it with --terrain-file and repeat the fit's "
                           "--tyre, --stage and switches)",
                           have_tyre ? "model" : "tyre");
        st = TT_ERR_INVALID;
    }
    if (st == TT_OK && (st = tt_tyre_validate(&out->tyre, err)) == TT_OK)
        st = tt_model_validate(&out->model, err);
    return st;
}

tt_status tt_fitted_parse(const char *text, const char *name, tt_fitted *out, tt_error *err)
{
    memset(out, 0, sizeof *out);
    tt_terrain_library lib;
    tt_status st = tt_terrain_library_parse(text, name, &lib, err);
    if (st != TT_OK)
        return st;
    if (lib.count != 1) {
        snprintf(err->message, sizeof err->message,
                 "%s: a fitted record holds one [[terrain]] record, this file %zu", name, lib.count);
        tt_terrain_library_free(&lib);
        return TT_ERR_INVALID;
    }
    out->terrain = lib.entries[0];
    tt_terrain_library_free(&lib);
    out->tyre = tt_tyre_default();
    out->model = tt_model_default();
    snprintf(out->stage, sizeof out->stage, "full");
    tt_config config;
    if ((st = tt_config_parse(text, name, &config, err)) != TT_OK)
        return st;
    st = read_setup(&config, out, err);
    tt_config_free(&config);
    return st;
}

tt_status tt_fitted_load(const char *path, tt_fitted *out, tt_error *err)
{
    char *text;
    tt_status st = tt_read_text_file(path, &text, err);
    if (st != TT_OK)
        return st;
    st = tt_fitted_parse(text, path, out, err);
    free(text);
    return st;
}
