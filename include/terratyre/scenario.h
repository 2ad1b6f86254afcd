/* Scenario files: a quarter-car run in the terrain files' format (strict
 * TOML subset).  Sections, all optional (the built-in default is the
 * report's set-up: LETE sand, Figure 17 vehicle, v0 = 1 m/s,
 * omega0 = 2.5 rad/s, constant 1000 N m, 10 s):
 *   [terrain]  name = "LETE sand" plus overrides (SI, phi in deg), or a
 *              whole inline record with units = ... as in a terrain file
 *   [tyre]     radius, width, lug_height, lug_fraction, lug_friction, stiffness
 *   [model]    stage, pressure, exit, theta_m, tread, base_shear, pneumatic,
 *              wheel_torque, and the numeric settings
 *   [vehicle]  body_mass, wheel_mass, spring, damper, inertia, air_density,
 *              frontal_area, drag_coefficient, gravity, slip_speed
 *   [initial]  speed [m/s], omega [rad/s]
 *   [torque]   kind; value, rate, limit, file (CSV t,T), target_slip, kp, ki
 *   [run]      end_time, output_interval, integrator, step, rtol, atol,
 *              mode, horizontal_gain, horizontal_sinkage
 *   [path]     slope [deg], uphill positive; profile = "bump" | "step" | "ramp" |
 *              "rut" | "sine" with start, length, height [m], or file =
 *              "x,height CSV" with interpolation = "linear" | "cubic"; soils =
 *              ["library name", ...] from soil_starts = [x, ...] [m]; rut = [z_u [m],
 *              p_u [Pa]]: a rut left by wheels before (terratyre multipass)
 * The string settings (stage, pressure, ..., kind, integrator, mode) take
 * the names of their choice tables (terratyre/choice.h). */
#ifndef TERRATYRE_SCENARIO_H
#define TERRATYRE_SCENARIO_H

#include "terratyre/export.h"

#include "terratyre/path.h"
#include "terratyre/quarter_car.h"
#include "terratyre/single_track.h"
#include "terratyre/terrain_library.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tt_scenario {
    char source[4096];         /* file name, or "built-in default" */
    tt_terrain_entry terrain;
    tt_tyre tyre;
    tt_model model;
    char stage[16];
    tt_vehicle vehicle;
    tt_torque_input torque;    /* series arrays owned by the scenario */
    tt_qc_mode mode;
    tt_wheel_torque wheel_torque;
    double horizontal_gain;    /* [N] */
    double horizontal_sinkage; /* [m] */
    double speed0;             /* [m/s] */
    double omega0;             /* [rad/s] */
    double end_time;           /* [s] */
    double output_interval;    /* [s] */
    int adaptive;              /* a tt_integrator: RK4 with step; the others with rtol, atol */
    double step;               /* [s] */
    double rtol, atol;         /* [-], [state units] */
    double slope;              /* ground slope [rad], uphill positive ([path] slope in deg) */
    int has_path;              /* [path] gave a profile or soil patches */
    tt_path path;              /* its table points into the arrays below */
    double *profile_x, *profile_h, *profile_m; /* owned by the scenario */
    char series_file[4096];    /* the [torque] file read, as resolved ("": none) */
    char profile_file[4096];   /* the [path] file read, as resolved ("": none) */
    tt_terrain_entry path_soils[TT_PATH_MAX_SOILS]; /* the library entries of path.soils, for the record */
    /* [map]: the mobility map tool's vehicle settings (docs/maps.md), checked
     * here and read by python3 -m terratyre.map; simulate does not use them */
    struct {
        double load;     /* the weight on one wheel [N]; 0: not given */
        double mass;     /* the whole vehicle [kg]; 0: not given */
        int wheels;      /* the wheels carrying mass */
        double slip;     /* the stated slip [-] */
        double slip_max; /* the largest slip of the gradeability [-] */
    } map;
    int has_single_track;      /* [single_track]: simulate runs the steering vehicle, not the quarter car */
    tt_single_track single_track; /* its initial speed is speed0, its wheels' omega0 */
} tt_scenario;

TT_API tt_status tt_scenario_default(tt_scenario *sc, tt_error *err);
/* Every loader leaves sc safe to pass to tt_scenario_free, even on failure. */
TT_API tt_status tt_scenario_load(const char *path, tt_scenario *sc, tt_error *err);

/* A scenario from text; name labels it in messages.  A [torque] file is
 * read relative to base_dir ("" for the working directory); with base_dir
 * NULL the text may not name files. */
TT_API tt_status tt_scenario_parse(const char *text, const char *name, const char *base_dir,
                            tt_scenario *sc, tt_error *err);

/* The same, starting from base (without its torque series) instead of the
 * built-in default. */
TT_API tt_status tt_scenario_parse_over(const tt_scenario *base, const char *text, const char *name,
                                 const char *base_dir, tt_scenario *sc, tt_error *err);
TT_API void tt_scenario_free(tt_scenario *sc);

/* Numeric run settings (end_time, step, ...) with ranges, for overrides. */
TT_API const tt_param_info *tt_scenario_run_params(size_t *count);

/* The [path] settings (slope), the same way. */
TT_API const tt_param_info *tt_scenario_path_params(size_t *count);

/* The quarter car the scenario describes (points into sc). */
TT_API void tt_scenario_quarter_car(const tt_scenario *sc, tt_quarter_car *qc);

/* The single-track vehicle the scenario's [single_track] describes (points
 * into sc) and its state at t = 0: the initial speed forward, both axles'
 * wheels at the initial omega. */
TT_API void tt_scenario_single_track(const tt_scenario *sc, tt_st_setup *setup, tt_st_state *state);

/* Reads a torque series CSV (t [s], T [N m] per line, # comments) into
 * arrays owned by sc; errors name file:line. */
TT_API tt_status tt_scenario_load_series(tt_scenario *sc, const char *path, tt_error *err);

/* The same from text (path labels it in messages).  Times must increase
 * within [0, 1e9] s and torques lie within the [torque] value range. */
TT_API tt_status tt_scenario_parse_series(tt_scenario *sc, const char *text, const char *path,
                                   tt_error *err);

TT_API tt_status tt_scenario_validate(const tt_scenario *sc, tt_error *err);

#ifdef __cplusplus
}
#endif
#endif
