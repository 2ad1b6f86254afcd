#include "terratyre/scenario.h"

#include "referenced_file.h"
#include "scenario_path.h"
#include "setup_sections.h"
#include "torque_series.h"
#include "base/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FIELD(name) offsetof(tt_scenario, name)

static const tt_param_info run_params[] = {
    {"end_time", "s", FIELD(end_time), 0.0, 1e6, TT_PARAM_LO_OPEN, "simulated time", NULL, 0},
    {"output_interval", "s", FIELD(output_interval), 0.0, 1e6, TT_PARAM_LO_OPEN, "time between CSV rows", NULL, 0},
    {"step", "s", FIELD(step), 1e-7, 1.0, 0, "fixed step (rk4), first step (adaptive)", NULL, 0},
    {"rtol", "-", FIELD(rtol), 1e-14, 1e-1, 0, "adaptive: relative tolerance", NULL, 0},
    {"atol", "-", FIELD(atol), 1e-16, 1.0, 0, "adaptive: absolute tolerance (state units)", NULL, 0},
    {"horizontal_gain", "N", FIELD(horizontal_gain), 0.0, 1e9, 0, "horizontal mode: F_x per unit slip", NULL, 0},
    {"horizontal_sinkage", "m", FIELD(horizontal_sinkage), 0.0, 10.0, 0, "horizontal mode: fixed hub sinkage", NULL, 0},
};

static const tt_param_info initial_params[] = {
    {"speed", "m/s", FIELD(speed0), 0.0, 1e3, 0, "initial forward speed", NULL, 0},
    {"omega", "rad/s", FIELD(omega0), 0.0, 1e4, 0, "initial wheel speed", NULL, 0},
};

static const tt_param_info map_params[] = {
    {"load", "N", FIELD(map.load), 0.0, 1e8, TT_PARAM_LO_OPEN, "the weight on one wheel", NULL, 0},
    {"mass", "kg", FIELD(map.mass), 0.0, 1e8, TT_PARAM_LO_OPEN, "the whole vehicle's mass", NULL, 0},
    {"wheels", "-", FIELD(map.wheels), 1.0, 64.0, TT_PARAM_INTEGER, "the wheels carrying mass", NULL, 0},
    {"slip", "-", FIELD(map.slip), 0.0, 1.0, TT_PARAM_HI_OPEN, "the stated slip", NULL, 0},
    {"slip_max", "-", FIELD(map.slip_max), 0.0, 1.0, TT_PARAM_LO_OPEN | TT_PARAM_HI_OPEN,
     "the largest slip of the gradeability", NULL, 0},
};

const tt_param_info *tt_scenario_run_params(size_t *count)
{
    if (count)
        *count = sizeof run_params / sizeof run_params[0];
    return run_params;
}

tt_status tt_scenario_default(tt_scenario *sc, tt_error *err)
{
    memset(sc, 0, sizeof *sc);
    snprintf(sc->source, sizeof sc->source, "built-in default (the report's set-up)");
    tt_terrain_library lib;
    tt_status st = tt_terrain_library_builtin(&lib, err);
    if (st != TT_OK)
        return st;
    sc->terrain = *tt_terrain_library_find(&lib, "LETE sand");
    tt_terrain_library_free(&lib);
    sc->tyre = tt_tyre_default();
    sc->model = tt_model_default();
    snprintf(sc->stage, sizeof sc->stage, "full");
    sc->vehicle = tt_vehicle_default();
    sc->map.wheels = 4;
    sc->map.slip = 0.2;
    sc->map.slip_max = 0.9;
    sc->torque.kind = TT_TORQUE_CONSTANT;
    sc->torque.value = 1000.0; /* the report's Figure 17: T = 1000 */
    sc->torque.limit = 1e4;
    sc->torque.target_slip = 0.2;
    sc->torque.kp = 2000.0;
    sc->torque.ki = 20000.0;
    sc->mode = TT_QC_COUPLED;
    sc->wheel_torque = TT_WHEEL_TORQUE_SHEAR;
    sc->horizontal_gain = 10e3;
    sc->horizontal_sinkage = 0.02;
    sc->speed0 = 1.0;
    sc->omega0 = 2.5;
    sc->end_time = 10.0;
    sc->output_interval = 0.01;
    sc->adaptive = TT_INTEGRATOR_ADAPTIVE;
    sc->step = 1e-3;
    sc->rtol = 1e-7;
    sc->atol = 1e-10;
    return TT_OK;
}

void tt_scenario_free(tt_scenario *sc)
{
    free(sc->profile_x);
    free(sc->profile_h);
    free(sc->profile_m);
    sc->profile_x = sc->profile_h = sc->profile_m = NULL;
    tt_scenario_free_series(sc);
}

static tt_status read_terrain(const tt_config *config, tt_config_table *t, tt_scenario *sc,
                              tt_error *err)
{
    if (tt_config_take(t, "units")) /* a whole inline record */
        return tt_terrain_entry_from_table(config, t, NULL, &sc->terrain, err);
    tt_config_entry *name = tt_config_take(t, "name");
    if (name) {
        tt_terrain_library lib;
        tt_status st = tt_terrain_library_builtin(&lib, err);
        if (st != TT_OK)
            return st;
        const tt_terrain_entry *e =
            name->type == TT_VALUE_STRING ? tt_terrain_library_find(&lib, name->text) : NULL;
        if (e)
            sc->terrain = *e;
        tt_terrain_library_free(&lib);
        if (!e) {
            tt_config_error_at(err, config, name->line, name->column,
                               "name must be a library terrain (run 'terratyre terrains')");
            return TT_ERR_INVALID;
        }
    }
    /* law = "NAME" changes the law first, then the other keys override
     * single values, SI with phi in degrees */
    tt_config_entry *law = tt_config_take(t, "law");
    if (law) {
        char assignment[96];
        snprintf(assignment, sizeof assignment, "law=%s", law->type == TT_VALUE_STRING ? law->text : "");
        tt_error why;
        if (law->type != TT_VALUE_STRING || tt_terrain_entry_override(&sc->terrain, assignment, &why) != TT_OK) {
            tt_config_error_at(err, config, law->line, law->column, "%s",
                               law->type == TT_VALUE_STRING ? why.message : "law must be a \"name\"");
            return TT_ERR_INVALID;
        }
    }
    for (size_t i = 0; i < t->count; ++i) {
        tt_config_entry *e = &t->entries[i];
        if (e->used)
            continue;
        e->used = 1;
        if (e->type != TT_VALUE_NUMBER) {
            tt_config_error_at(err, config, e->line, e->column, "%s must be a number", e->key);
            return TT_ERR_INVALID;
        }
        char assignment[128];
        snprintf(assignment, sizeof assignment, "%s=%.17g", e->key, e->number);
        tt_error why;
        if (tt_terrain_entry_override(&sc->terrain, assignment, &why) != TT_OK) {
            tt_config_error_at(err, config, e->line, e->column, "%s", why.message);
            return TT_ERR_INVALID;
        }
    }
    tt_error why;
    if (tt_terrain_entry_check(&sc->terrain, &why) != TT_OK) {
        tt_config_error_at(err, config, t->line, 1, "%s", why.message);
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

static tt_status read_model(const tt_config *config, tt_config_table *t, tt_scenario *sc,
                            tt_error *err)
{
    int wheel_torque = (int)sc->wheel_torque;
    const tt_status st = tt_read_model_section(config, t, &sc->model, sc->stage, sizeof sc->stage,
                                               &wheel_torque, err);
    sc->wheel_torque = (tt_wheel_torque)wheel_torque;
    return st;
}

static tt_status read_torque(const tt_config *config, tt_config_table *t, tt_scenario *sc,
                             const char *base_dir, tt_error *err)
{
    int kind = (int)sc->torque.kind;
    tt_status st = tt_config_take_choice(config, t, TT_CHOICE_TORQUE_KIND, &kind, err);
    if (st != TT_OK)
        return st;
    sc->torque.kind = (tt_torque_kind)kind;
    size_t torque_count;
    const tt_param_info *torque_params = tt_scenario_torque_params(&torque_count);
    st = tt_config_apply_params(config, t, torque_params, torque_count,
                      &sc->torque, err);
    if (st != TT_OK)
        return st;
    tt_config_entry *file = tt_config_take(t, "file");
    if (file) {
        char *path = tt_scenario_file_path(config, file, base_dir, err);
        if (!path)
            return TT_ERR_INVALID;
        st = tt_scenario_load_series(sc, path, err);
        snprintf(sc->series_file, sizeof sc->series_file, "%s", path);
        free(path);
        if (st != TT_OK)
            return st;
    }
    if (sc->torque.kind == TT_TORQUE_SERIES && sc->torque.count == 0) {
        tt_config_error_at(err, config, t->line, 1, "kind = \"series\" needs file = \"torque.csv\"");
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

static tt_status read_run(const tt_config *config, tt_config_table *t, tt_scenario *sc,
                          tt_error *err)
{
    int mode = (int)sc->mode;
    tt_status st = tt_config_take_choice(config, t, TT_CHOICE_INTEGRATOR, &sc->adaptive, err);
    if (st == TT_OK)
        st = tt_config_take_choice(config, t, TT_CHOICE_QC_MODE, &mode, err);
    if (st != TT_OK)
        return st;
    sc->mode = (tt_qc_mode)mode;
    return tt_config_apply_params(config, t, run_params, sizeof run_params / sizeof run_params[0], sc, err);
}

/* The directory part of path ("" for none), for files named relative to it. */
static tt_status directory_of(const char *path, char *dir, size_t size, tt_error *err)
{
    const char *slash = strrchr(path, '/');
    const size_t n = slash ? (size_t)(slash - path) + 1 : 0;
    if (n >= size) {
        if (err)
            snprintf(err->message, sizeof err->message, "path of %zu characters is too long (at most %zu)",
                     n, size - 1);
        return TT_ERR_INVALID;
    }
    memcpy(dir, path, n);
    dir[n] = '\0';
    return TT_OK;
}

static tt_status parse_sections(tt_config *config, tt_scenario *sc, const char *base_dir,
                                tt_error *err)
{
    tt_status st = TT_OK;
    for (size_t i = 0; i < config->count && st == TT_OK; ++i) {
        tt_config_table *t = &config->tables[i];
        size_t n;
        const tt_param_info *p;
        if (t->is_array) {
            tt_config_error_at(err, config, t->line, 1, "[[%s]] is not a scenario section", t->name);
            st = TT_ERR_INVALID;
        } else if (strcmp(t->name, "terrain") == 0) {
            st = read_terrain(config, t, sc, err);
        } else if (strcmp(t->name, "tyre") == 0) {
            p = tt_tyre_params(&n);
            st = tt_config_apply_params(config, t, p, n, &sc->tyre, err);
        } else if (strcmp(t->name, "model") == 0) {
            st = read_model(config, t, sc, err);
        } else if (strcmp(t->name, "vehicle") == 0) {
            p = tt_vehicle_params(&n);
            st = tt_config_apply_params(config, t, p, n, &sc->vehicle, err);
        } else if (strcmp(t->name, "initial") == 0) {
            st = tt_config_apply_params(config, t, initial_params, 2, sc, err);
        } else if (strcmp(t->name, "torque") == 0) {
            st = read_torque(config, t, sc, base_dir, err);
        } else if (strcmp(t->name, "run") == 0) {
            st = read_run(config, t, sc, err);
        } else if (strcmp(t->name, "path") == 0) {
            st = tt_scenario_read_path(config, t, sc, base_dir, err);
        } else if (strcmp(t->name, "map") == 0) {
            st = tt_config_apply_params(config, t, map_params, sizeof map_params / sizeof map_params[0], sc, err);
        } else if (strcmp(t->name, "single_track") == 0) {
            if (!sc->has_single_track)
                sc->single_track = tt_single_track_default();
            sc->has_single_track = 1;
            p = tt_single_track_params(&n);
            st = tt_config_apply_params(config, t, p, n, &sc->single_track, err);
        } else if (t->name[0]) {
            tt_config_error_at(err, config, t->line, 1,
                               "unknown section [%s] (allowed: terrain, tyre, model, vehicle, "
                               "initial, torque, run, path, single_track, map)", t->name);
            st = TT_ERR_INVALID;
        }
        if (st == TT_OK)
            st = tt_config_check_used(config, t, err);
    }
    return st;
}

tt_status tt_scenario_parse(const char *text, const char *name, const char *base_dir,
                            tt_scenario *sc, tt_error *err)
{
    memset(sc, 0, sizeof *sc); /* freeable whatever happens */
    tt_scenario base;
    const tt_status st = tt_scenario_default(&base, err);
    return st == TT_OK ? tt_scenario_parse_over(&base, text, name, base_dir, sc, err) : st;
}

tt_status tt_scenario_parse_over(const tt_scenario *base, const char *text, const char *name,
                                 const char *base_dir, tt_scenario *sc, tt_error *err)
{
    tt_status st = TT_OK;
    *sc = *base;
    sc->torque.times = sc->torque.torques = NULL; /* the series belongs to base */
    sc->torque.count = 0;
    if (sc->torque.kind == TT_TORQUE_SERIES)
        sc->torque.kind = TT_TORQUE_CONSTANT;
    sc->profile_x = sc->profile_h = sc->profile_m = NULL; /* so is a profile table */
    if (sc->path.kind == TT_PROFILE_TABLE) {
        sc->path.kind = TT_PROFILE_FLAT;
        sc->path.x = sc->path.h = sc->path.m = NULL;
        sc->path.count = 0;
    }
    if (strlen(name) >= sizeof sc->source) {
        if (err)
            snprintf(err->message, sizeof err->message,
                     "scenario name of %zu characters is too long (at most %zu)", strlen(name),
                     sizeof sc->source - 1);
        return TT_ERR_INVALID;
    }
    snprintf(sc->source, sizeof sc->source, "%s", name);
    tt_config config;
    st = tt_config_parse(text, name, &config, err);
    if (st != TT_OK)
        return st;
    st = parse_sections(&config, sc, base_dir, err);
    tt_config_free(&config);
    if (st == TT_OK)
        st = tt_scenario_validate(sc, err);
    if (st != TT_OK)
        tt_scenario_free(sc);
    return st;
}

tt_status tt_scenario_load(const char *path, tt_scenario *sc, tt_error *err)
{
    memset(sc, 0, sizeof *sc); /* freeable whatever happens */
    char dir[4096];
    tt_status st = directory_of(path, dir, sizeof dir, err);
    char *text = NULL;
    if (st == TT_OK)
        st = tt_read_text_file(path, &text, err);
    if (st == TT_OK)
        st = tt_scenario_parse(text, path, dir, sc, err);
    free(text);
    return st;
}

void tt_scenario_quarter_car(const tt_scenario *sc, tt_quarter_car *qc)
{
    memset(qc, 0, sizeof *qc);
    qc->soil = &sc->terrain.soil;
    qc->tyre = &sc->tyre;
    qc->model = &sc->model;
    qc->vehicle = sc->vehicle;
    qc->torque = sc->torque;
    qc->mode = sc->mode;
    qc->wheel_torque = sc->wheel_torque;
    qc->horizontal_gain = sc->horizontal_gain;
    qc->horizontal_sinkage = sc->horizontal_sinkage;
    qc->ground_slope = sc->slope;
    qc->path = sc->has_path ? &sc->path : NULL;
}

void tt_scenario_single_track(const tt_scenario *sc, tt_st_setup *setup, tt_st_state *state)
{
    *setup = (tt_st_setup){&sc->terrain.soil, &sc->tyre, &sc->model, &sc->single_track};
    *state = (tt_st_state){0.0, 0.0, 0.0, 0.0, sc->speed0, 0.0, 0.0, sc->omega0, sc->omega0, 0.0, 0.0};
}

tt_status tt_scenario_validate(const tt_scenario *sc, tt_error *err)
{
    if (sc->map.load > 0.0 && sc->map.mass > 0.0) {
        tt_error_set(err, "[map] load = %g N and mass = %g kg: give the weight on one wheel or the vehicle's "
                          "mass, not both", sc->map.load, sc->map.mass);
        return TT_ERR_INVALID;
    }
    if (!(sc->map.slip <= sc->map.slip_max)) {
        tt_error_set(err, "[map] slip = %g is above slip_max = %g", sc->map.slip, sc->map.slip_max);
        return TT_ERR_INVALID;
    }
    if (sc->has_single_track) {
        if (sc->has_path || sc->slope != 0.0) {
            tt_error_set(err, "[path] and its slope are the quarter car's; the single-track vehicle runs on level "
                              "uniform ground");
            return TT_ERR_INVALID;
        }
        const tt_status st = tt_single_track_validate(&sc->single_track, err);
        if (st != TT_OK)
            return st;
    }
    tt_quarter_car qc;
    tt_scenario_quarter_car(sc, &qc);
    tt_status st = tt_quarter_car_validate(&qc, err);
    if (st != TT_OK)
        return st;
    double k;
    st = tt_terrain_pressure_coefficient(&sc->terrain.soil, sc->tyre.width, &k, err);
    if (st != TT_OK)
        return st;
    if (sc->output_interval > sc->end_time) {
        if (err)
            snprintf(err->message, sizeof err->message,
                     "output_interval = %g s ([run] output_interval, --output-interval) is longer than end_time = "
                     "%g s ([run] end_time, --end)", sc->output_interval, sc->end_time);
        return TT_ERR_INVALID;
    }
    if (!sc->adaptive && sc->step > sc->output_interval) {
        if (err)
            snprintf(err->message, sizeof err->message,
                     "step = %g s ([run] step, --dt) is longer than output_interval = %g s ([run] output_interval, "
                     "--output-interval): shorten the step or lengthen the interval", sc->step, sc->output_interval);
        return TT_ERR_INVALID;
    }
    return TT_OK;
}
