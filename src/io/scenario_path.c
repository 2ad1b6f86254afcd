/* A scenario's [path] section: the ground's slope and profile and the
 * soil patches along it (terratyre/path.h). */
#include "scenario_path.h"
#include "base/constants.h"

#include "referenced_file.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "terratyre/terrain_library.h"

#include "base/error.h"

#define PFIELD(name) offsetof(tt_scenario, name)
#define MAX_SLOPE 1.0 /* a profile no steeper than 45 degrees: the wheel meets it as a local slope */
#define MAX_POINTS 1000000

static const tt_param_info path_params[] = {
    {"slope", "rad", PFIELD(slope), -1.5690509975429023, 1.5690509975429023, 0,
     "ground slope, uphill positive (|slope| <= 89.9 deg)", "deg", 180.0 / TT_PI},
    {"start", "m", PFIELD(path.start), -1e7, 1e7, 0, "where the profile's shape begins", NULL, 0},
    {"length", "m", PFIELD(path.length), 0.0, 1e7, TT_PARAM_LO_OPEN,
     "the shape's length (rut: width; sine: wavelength)", NULL, 0},
    {"height", "m", PFIELD(path.height), -100.0, 100.0, 0, "the shape's height (rut: depth; sine: amplitude)",
     NULL, 0},
};

const tt_param_info *tt_scenario_path_params(size_t *count)
{
    if (count)
        *count = sizeof path_params / sizeof path_params[0];
    return path_params;
}

/* One x, height line: numbers, x past the previous point, the stretch no
 * steeper than MAX_SLOPE; errors at file:line. */
static tt_status profile_point(char *s, const char *path, int line, double x_prev, double h_prev, double *xv,
                               double *hv, tt_error *err)
{
    char *comma = strchr(s, ',');
    const char *why = "expected x,height";
    if (comma) {
        comma[strcspn(comma, "\r")] = '\0';
        *comma = '\0';
    }
    if (!comma || tt_parse_number(s, xv, &why) != 0 || tt_parse_number(comma + 1, hv, &why) != 0) {
        tt_error_set(err, "%s:%d: %s (a line is x [m], height [m])", path, line, why);
        return TT_ERR_INVALID;
    }
    if (!isnan(x_prev) && !(*xv > x_prev)) {
        tt_error_set(err, "%s:%d: x = %g m after %g m: the profile must be sorted by "
                 "increasing x", path, line, *xv, x_prev);
        return TT_ERR_INVALID;
    }
    if (!isnan(x_prev) && !(fabs(*hv - h_prev) <= MAX_SLOPE * (*xv - x_prev))) {
        tt_error_set(err, "%s:%d: the height changes by %g m over %g m (%.3g deg): "
                 "the wheel meets the ground as a local slope only up to 45 deg", path, line, *hv - h_prev,
                 *xv - x_prev, atan(fabs(*hv - h_prev) / (*xv - x_prev)) * 180.0 / TT_PI);
        return TT_ERR_DOMAIN;
    }
    return TT_OK;
}

/* x, height per line ('#' comments): x increasing, finite, no stretch
 * steeper than MAX_SLOPE; errors at file:line. */
static tt_status read_profile(tt_scenario *sc, const char *path, tt_error *err)
{
    char *text;
    tt_status st = tt_read_text_file(path, &text, err);
    if (st != TT_OK)
        return st;
    size_t n = 0, cap = 0;
    double *x = NULL, *h = NULL;
    int line = 0;
    for (char *s = text, *next; s && st == TT_OK; s = next) {
        next = strchr(s, '\n');
        if (next)
            *next++ = '\0';
        ++line;
        while (*s == ' ' || *s == '\t' || *s == '\r')
            ++s;
        if (line == 1 && strncmp(s, "\xEF\xBB\xBF", 3) == 0)
            s += 3;
        if (!*s || *s == '#' || (n == 0 && !strchr("+-.0123456789", *s)))
            continue; /* blank, comment, or a header line */
        double xv, hv;
        st = profile_point(s, path, line, n ? x[n - 1] : NAN, n ? h[n - 1] : NAN, &xv, &hv, err);
        if (st != TT_OK) {
            break;
        } else if (n == MAX_POINTS) {
            tt_error_set(err, "%s:%d: more than %d points", path, line, MAX_POINTS);
            st = TT_ERR_INVALID;
        } else {
            if (n == cap) {
                cap = cap ? 2 * cap : 256;
                double *nx = realloc(x, cap * sizeof *x), *nh = nx ? realloc(h, cap * sizeof *h) : NULL;
                if (nx)
                    x = nx;
                if (!nx || !nh) {
                    tt_error_set(err, "%s: out of memory", path);
                    st = TT_ERR_INVALID;
                    break;
                }
                h = nh;
            }
            x[n] = xv;
            h[n++] = hv;
        }
    }
    free(text);
    if (st == TT_OK && n < 2) {
        tt_error_set(err, "%s: a profile needs at least 2 points (x, height)", path);
        st = TT_ERR_INVALID;
    }
    double *m = st == TT_OK ? malloc(n * sizeof *m) : NULL, *work = m ? malloc(n * sizeof *work) : NULL;
    if (st == TT_OK && (!m || !work)) {
        tt_error_set(err, "%s: out of memory", path);
        st = TT_ERR_INVALID;
    }
    if (st != TT_OK) {
        free(x);
        free(h);
        free(m);
        free(work);
        return st;
    }
    tt_path_spline(x, h, n, m, work);
    free(work);
    sc->profile_x = x;
    sc->profile_h = h;
    sc->profile_m = m;
    sc->path.x = x;
    sc->path.h = h;
    sc->path.m = m;
    sc->path.count = n;
    return TT_OK;
}

static tt_status take_file(const tt_config *config, tt_config_entry *file, tt_scenario *sc, const char *base_dir,
                           tt_error *err)
{
    char *path = tt_scenario_file_path(config, file, base_dir, err);
    if (!path)
        return TT_ERR_INVALID;
    const tt_status st = read_profile(sc, path, err);
    snprintf(sc->profile_file, sizeof sc->profile_file, "%s", path);
    free(path);
    sc->path.kind = TT_PROFILE_TABLE;
    return st;
}

/* soils = ["LETE sand", ...] (library names) from soil_starts = [x0, ...] [m] */
static tt_status take_soils(const tt_config *config, tt_config_table *t, tt_scenario *sc, tt_error *err)
{
    tt_config_entry *names = tt_config_take(t, "soils"), *starts = tt_config_take(t, "soil_starts");
    if (!names && !starts)
        return TT_OK;
    const tt_config_entry *where = names ? names : starts;
    if (!names || !starts || names->type != TT_VALUE_LIST || starts->type != TT_VALUE_LIST ||
        names->list_count != starts->list_count || names->list_count < 1 || names->list_count > TT_PATH_MAX_SOILS) {
        tt_config_error_at(err, config, where->line, where->column,
                           "soils = [\"name\", ...] and soil_starts = [x, ...] go together, 1 to %d of each",
                           TT_PATH_MAX_SOILS);
        return TT_ERR_INVALID;
    }
    tt_terrain_library lib;
    tt_status st = tt_terrain_library_builtin(&lib, err);
    if (st != TT_OK)
        return st;
    const char *name = names->text, *start = starts->text;
    for (int k = 0; k < names->list_count && st == TT_OK; ++k) {
        const tt_terrain_entry *e = tt_terrain_library_find(&lib, name);
        double x;
        const char *why;
        if (!e) {
            tt_config_error_at(err, config, names->line, names->column, "soils: no terrain \"%s\" in the library",
                               name);
            st = TT_ERR_INVALID;
        } else if (tt_parse_number(start, &x, &why) != 0 || (k > 0 && !(x > sc->path.soil_start[k - 1]))) {
            tt_config_error_at(err, config, starts->line, starts->column,
                               "soil_starts: item %d (%s) must be a number above the one before", k + 1, start);
            st = TT_ERR_INVALID;
        } else {
            sc->path.soils[k] = e->soil;
            sc->path_soils[k] = *e;
            sc->path.soil_start[k] = x;
        }
        name += strlen(name) + 1;
        start += strlen(start) + 1;
    }
    sc->path.soil_count = st == TT_OK ? names->list_count : 0;
    tt_terrain_library_free(&lib);
    return st;
}

tt_status tt_scenario_read_path(const tt_config *config, tt_config_table *t, tt_scenario *sc, const char *base_dir,
                                tt_error *err)
{
    for (size_t i = 0; i < sizeof path_params / sizeof path_params[0]; ++i) {
        tt_config_entry *e = tt_config_take(t, path_params[i].key);
        if (!e)
            continue;
        double si = tt_param_from_shown(&path_params[i], e->number);
        tt_error why;
        if (e->type != TT_VALUE_NUMBER || tt_param_check(&path_params[i], si, &why) != TT_OK) {
            tt_config_error_at(err, config, e->line, e->column, "%s",
                               e->type != TT_VALUE_NUMBER ? "expected a number" : why.message);
            return TT_ERR_INVALID;
        }
        tt_param_set(&path_params[i], sc, si);
    }
    tt_config_entry *profile = tt_config_take(t, "profile"), *file = tt_config_take(t, "file");
    tt_config_entry *interp = tt_config_take(t, "interpolation");
    if (profile) {
        const int kind = profile->type == TT_VALUE_STRING
                             ? tt_choice_lookup(tt_choice(TT_CHOICE_PROFILE), profile->text) : -1;
        if (kind < 0 || kind == TT_PROFILE_TABLE) {
            tt_config_error_at(err, config, profile->line, profile->column,
                               "profile must be \"flat\", \"bump\", \"step\", \"ramp\", \"rut\" or \"sine\" (a "
                               "table: file = \"profile.csv\")");
            return TT_ERR_INVALID;
        }
        sc->path.kind = (tt_profile_kind)kind;
        sc->has_path = 1;
    }
    if (file && profile) {
        tt_config_error_at(err, config, file->line, file->column, "give profile = \"shape\" or file = \"...\", "
                           "not both");
        return TT_ERR_INVALID;
    }
    tt_status st = file ? take_file(config, file, sc, base_dir, err) : TT_OK;
    sc->has_path |= file != NULL;
    if (st == TT_OK && interp) {
        if (interp->type != TT_VALUE_STRING || (strcmp(interp->text, "linear") && strcmp(interp->text, "cubic"))) {
            tt_config_error_at(err, config, interp->line, interp->column, "interpolation must be \"linear\" or "
                               "\"cubic\"");
            return TT_ERR_INVALID;
        }
        sc->path.cubic = strcmp(interp->text, "cubic") == 0;
    }
    tt_config_entry *rut = tt_config_take(t, "rut");
    if (st == TT_OK && rut) {
        double v[2] = {NAN, NAN};
        const char *why, *item = rut->type == TT_VALUE_LIST && rut->list_count == 2 ? rut->text : NULL;
        for (int k = 0; item && k < 2; ++k, item += strlen(item) + 1)
            if (tt_parse_number(item, &v[k], &why) != 0)
                v[k] = NAN;
        if (!(v[0] >= 0.0 && v[0] < 10.0) || !(v[1] >= 0.0 && v[1] < 1e12)) {
            tt_config_error_at(err, config, rut->line, rut->column,
                               "rut = [loaded depth [m], its pressure [Pa]] (as terratyre multipass gives them), "
                               "each >= 0");
            return TT_ERR_INVALID;
        }
        sc->path.has_rut = 1;
        sc->path.rut = (tt_terrain_state){v[0], v[1]};
        sc->has_path = 1;
    }
    if (st == TT_OK)
        st = take_soils(config, t, sc, err);
    sc->has_path |= sc->path.soil_count > 0;
    if (st == TT_OK && sc->has_path) {
        tt_error why;
        if (tt_path_validate(&sc->path, MAX_SLOPE, &why) != TT_OK) {
            tt_config_error_at(err, config, t->line, 1, "[path]: %s", why.message);
            return TT_ERR_INVALID;
        }
    }
    return st;
}
