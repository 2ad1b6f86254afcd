/* terratyre simulate: the quarter car over time. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "run_header.h"
#include "escape.h"
#include "plot.h"
#include "read_files.h"
#include "simulate_single_track.h"
#include "terratyre/scenario.h"

static const char synopsis[] =
    "usage: terratyre simulate [SCENARIO.toml] [options] [-o FILE]\n"
    "\n"
    "Runs the quarter car of a scenario file, or the built-in default (the report's set-up:\n"
    "LETE sand, Figure 17 vehicle, v0 = 1 m/s, omega0 = 2.5 rad/s, constant 1000 N m, 10 s,\n"
    "the adaptive integrator at rtol 1e-7), and writes its time history as CSV.  A summary goes to stderr.\n"
    "The run ends at the end time, or earlier when the wheel is immobilised (hub sinkage\n"
    "past the limit) or the state stops being finite; the CSV's last line says which.  An\n"
    "RK4 run whose steps pass the stability limit before a verdict reports that the state\n"
    "diverged (a numerical failure), not that the wheel is immobilised.  The options below\n"
    "override the scenario; the shared ones change its terrain, tyre and model.\n"
    "\n"
    "exit status: 0 end time reached, 1 immobilised, diverged or non-finite state,\n"
    "             2 bad input\n"
    "\n"
    "run:\n";

enum { OPT_TORQUE = 1, OPT_RAMP, OPT_END, OPT_DT, OPT_INTERVAL, OPT_RTOL, OPT_ATOL, OPT_INTEGRATOR, OPT_MODE, OPT_PLOT,
       OPT_SLOPE };
static const cli_option own_rows[] = {
    {"--torque", "T", CLI_NUMBER, -1e7, 1e7, 0, CLI_NO_TABLE, NULL, "constant applied torque [N m]", OPT_TORQUE},
    {"--ramp", "T0:RATE", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, "torque T0 + RATE t [N m, N m/s] (capped at the limit)", OPT_RAMP},
    {"--end", "T", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, "end time [s]", OPT_END},
    {"--dt", "DT", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, "fixed step [s]: RK4 at this step unless --integrator says otherwise", OPT_DT},
    {"--output-interval", "S", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, "time between CSV rows [s]", OPT_INTERVAL},
    {"--rtol", "R", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, "adaptive: relative tolerance", OPT_RTOL},
    {"--atol", "A", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, "adaptive: absolute tolerance", OPT_ATOL},
    {"--integrator", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_INTEGRATOR, CLI_NO_TABLE, NULL, "the integrator", OPT_INTEGRATOR},
    {"--mode", NULL, CLI_CHOICE, 0, 0, TT_CHOICE_QC_MODE, CLI_NO_TABLE, NULL,
     "coupled, the vertical loop alone, or the horizontal (F_x = gain x slip)", OPT_MODE},
    {"--plot", "FIG", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "draw the time histories to FIG (.png/.svg/.pdf) with gnuplot (data to -o FILE or\n"
     "FIG.csv, script to FIG.gp); over a [path] also FIG_path.EXT against distance", OPT_PLOT},
    {"--slope", "DEG", CLI_NUMBER, -89.9, 89.9, 0, CLI_NO_TABLE, NULL,
     "ground slope [deg], uphill positive (the scenario's [path] slope)", OPT_SLOPE},
};

static int apply_run_param(tt_scenario *sc, const char *option, const char *key, const char *value)
{
    size_t n;
    const tt_param_info *p = tt_scenario_run_params(&n);
    const tt_param_info *info = tt_param_find(p, n, key);
    double v;
    if (cli_number(option, value, info->lo, info->hi, &v) != 0)
        return -1;
    tt_param_set(info, sc, v);
    return 0;
}

/* The run options as given, applied once the scenario is loaded. */
typedef struct run_options {
    const char *output, *plot;
    int allow_large;
    const char *values[OPT_SLOPE + 1]; /* by option id; NULL when not given */
    double slope;                     /* --slope [deg], checked by its row */
    int torque_option;                /* OPT_TORQUE or OPT_RAMP, the last given */
    double torque;                    /* --torque, checked by its row */
    int integrator, mode;             /* -1 when not given */
} run_options;

static int take_run_option(void *ctx, const cli_option *opt, const cli_value *v)
{
    run_options *ro = ctx;
    ro->values[opt->id] = v->text;
    if (opt->id == OPT_TORQUE || opt->id == OPT_RAMP)
        ro->torque_option = opt->id;
    if (opt->id == OPT_TORQUE)
        ro->torque = v->number;
    if (opt->id == OPT_INTEGRATOR)
        ro->integrator = v->choice;
    if (opt->id == OPT_MODE)
        ro->mode = v->choice;
    if (opt->id == OPT_PLOT)
        ro->plot = v->text;
    if (opt->id == OPT_SLOPE)
        ro->slope = v->number;
    return 0;
}

static int parse_ramp(tt_scenario *sc, const char *val)
{
    char *buf = strdup(val);
    char *colon = buf ? strchr(buf, ':') : NULL;
    int rc = -1;
    if (!colon)
        cli_error("--ramp '%s' must be T0:RATE", val);
    else {
        *colon = '\0';
        rc = cli_number("--ramp T0", buf, -1e7, 1e7, &sc->torque.value);
        if (rc == 0)
            rc = cli_number("--ramp RATE", colon + 1, -1e7, 1e7, &sc->torque.rate);
        sc->torque.kind = TT_TORQUE_RAMP;
    }
    free(buf);
    return rc;
}

/* The run options onto the loaded scenario. */
static int apply_run_options(tt_scenario *sc, const run_options *ro)
{
    static const struct {
        int id;
        const char *key;
    } params[] = {{OPT_END, "end_time"}, {OPT_DT, "step"}, {OPT_INTERVAL, "output_interval"},
                  {OPT_RTOL, "rtol"}, {OPT_ATOL, "atol"}};
    for (size_t i = 0; i < sizeof params / sizeof params[0]; ++i)
        if (ro->values[params[i].id] &&
            apply_run_param(sc, own_rows[params[i].id - 1].name, params[i].key, ro->values[params[i].id]) != 0)
            return -1;
    if (ro->torque_option == OPT_TORQUE) {
        sc->torque.kind = TT_TORQUE_CONSTANT;
        sc->torque.value = ro->torque;
    } else if (ro->torque_option == OPT_RAMP && parse_ramp(sc, ro->values[OPT_RAMP]) != 0) {
        return -1;
    }
    if (ro->integrator >= 0)
        sc->adaptive = ro->integrator;
    else if (ro->values[OPT_DT]) /* a fixed step asks for the fixed-step method */
        sc->adaptive = TT_INTEGRATOR_RK4;
    if (ro->mode >= 0)
        sc->mode = (tt_qc_mode)ro->mode;
    if (ro->values[OPT_SLOPE])
        sc->slope = ro->slope * M_PI / 180.0;
    return 0;
}

/* The scenario (SCENARIO.toml or the default), then the shared options on
 * its terrain, tyre and model, then the run options.  0, 1 for --help, -1. */
static int parse_args(int argc, char **argv, tt_scenario *sc, run_options *ro)
{
    memset(sc, 0, sizeof *sc);
    cli c;
    memset(&c, 0, sizeof c);
    c.command = "simulate";
    const cli_spec spec = {synopsis, 0, 0, own_rows, sizeof own_rows / sizeof own_rows[0], take_run_option, ro};
    cli_raw r;
    const char *scenario = NULL;
    int rc = cli_read(&c, &r, argc, argv, &spec, &scenario);
    tt_error err;
    tt_terrain_entry terrain; /* the base outlives the resolution: c points into it */
    char stage[sizeof sc->stage];
    if (rc == 0 && (scenario ? tt_scenario_load(scenario, sc, &err) : tt_scenario_default(sc, &err)) != TT_OK) {
        cli_error("%s", err.message);
        rc = -1;
    }
    if (rc == 0) {
        cli_note_input(scenario, "scenario");
        cli_note_input(sc->series_file, "[torque] series");
        cli_note_input(sc->profile_file, "[path] profile");
        terrain = sc->terrain;
        snprintf(stage, sizeof stage, "%s", sc->stage);
        const cli_base base = {&terrain, sc->tyre, sc->model, stage};
        rc = cli_resolve(&c, &r, &spec, &base);
    }
    if (rc == 0) {
        sc->terrain = c.terrains[0];
        sc->tyre = c.tyre;
        sc->model = c.models[0];
        snprintf(sc->stage, sizeof sc->stage, "%s", c.model_labels[0]);
        ro->output = c.output;
        ro->allow_large = c.allow_large;
        rc = apply_run_options(sc, ro);
    }
    cli_raw_free(&r);
    cli_free(&c);
    if (rc == 0 && tt_scenario_validate(sc, &err) != TT_OK) {
        cli_error("%s", err.message);
        rc = -1;
    }
    return rc;
}

static void write_header(FILE *f, const tt_scenario *sc)
{
    fprintf(f, "# terratyre %s simulate: quarter-car time history\n", TERRATYRE_VERSION);
    cli_write_scenario(f, sc);
    fputs("# columns: t [s], x [m], v [m/s], omega [rad/s], slip [-], hub sinkage [m], soil sinkage [m], "
          "body position (down) [m], F_z [N], F_x [N], M_y [N m], applied torque [N m], theta_f [deg], "
          "theta_r [deg], tractive efficiency [-], work of torque [J], work of gravity [J], kinetic "
          "energy [J], spring energy [J], drag loss [J], damper loss [J], soil loss [J]\n"
          "t_s,x_m,v_mps,omega_radps,slip,hub_sinkage_m,soil_sinkage_m,body_position_m,Fz_N,Fx_N,My_Nm,"
          "torque_Nm,theta_f_deg,theta_r_deg,efficiency,W_torque_J,W_gravity_J,kinetic_J,spring_J,"
          "E_drag_J,E_damper_J,E_soil_J",
          f);
    /* over a path: the ground under the hub, the rut left, the soil patch */
    fputs(sc->has_path ? ",ground_m,rut_m,patch\n" : "\n", f);
}

static void write_row(FILE *f, const tt_qc_state *s, const tt_qc_output *o, int path)
{
    const double deg = 180.0 / M_PI;
    fprintf(f, "%.10g,%.10g,%.10g,%.10g,%.8g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.8g,%.8g,%.6g,"
               "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g",
            o->t, o->x, o->v, o->omega, o->slip, o->hub_sinkage, o->soil_sinkage, o->body_position,
            o->Fz, o->Fx, o->My, o->torque, o->theta_f * deg, o->theta_r * deg, o->efficiency,
            s->y[TT_QC_W_TORQUE], s->y[TT_QC_W_GRAVITY], o->kinetic, o->spring, s->y[TT_QC_E_DRAG],
            s->y[TT_QC_E_DAMPER], s->y[TT_QC_E_SOIL]);
    if (path)
        fprintf(f, ",%.10g,%.10g,%d", o->ground, o->rut, o->patch);
    fputc('\n', f);
}

/* Rows as the run hands them on: the outputs at the state, written. */
typedef struct row_writer {
    const tt_quarter_car *qc;
    FILE *f;
    tt_qc_state *last_good; /* the last row written */
    long done, total;
    tt_status failed;
    tt_error err;
} row_writer;

static int write_state_row(void *ctx, const tt_qc_state *row)
{
    row_writer *w = ctx;
    tt_qc_output o;
    w->failed = tt_qc_output_at(w->qc, row, &o, &w->err);
    if (w->failed != TT_OK)
        return 1;
    write_row(w->f, row, &o, w->qc->path != NULL);
    *w->last_good = *row;
    cli_progress("simulate", ++w->done, w->total);
    return 0;
}

/* The run's summary on stderr, with a warning for anything inexact. */
static void print_summary(const tt_quarter_car *qc, const tt_qc_state *fin, const char *status, double wall)
{
    const double slip = tt_qc_slip(qc, fin->y[TT_QC_V], fin->y[TT_QC_OMEGA]);
    if (cli_quiet())
        goto warnings;
    char passes[48] = "";
    if (fin->counters.passes > 0 && fin->evaluations > 0)
        snprintf(passes, sizeof passes, " (%.2f pneumatic passes each)",
                 (double)fin->counters.passes / (double)fin->evaluations);
    fprintf(stderr,
            "terratyre simulate: %s; t = %.4g s, speed %.4g m/s, wheel %.4g rad/s, slip %.3f%s, hub sinkage "
            "%.4g m, body %.4g m; %ld force evaluations%s, wall %.3g s (%.0fx real time)\n",
            status, fin->t, fin->y[TT_QC_V], fin->y[TT_QC_OMEGA], slip,
            slip > 0.99 ? " (wheel spinning, car stalled)" : "", tt_qc_hub_depth(qc, fin->y, NULL, NULL), fin->y[TT_QC_XQ],
            fin->evaluations, passes, wall, wall > 0 ? fin->t / wall : INFINITY);
    if (fin->steps > 0)
        fprintf(stderr, "terratyre simulate: %ld RK4 steps, step x stiffness up to %.3g (stable below %.3g)\n",
                fin->steps, fin->max_h_lambda, TT_QC_RK4_STABILITY);
    const tt_qc_work *w = &fin->work;
    if (w->explicit_steps + w->implicit_steps > 0)
        fprintf(stderr, "terratyre simulate: %ld Dormand-Prince and %ld ROS34PW2 steps (%ld rejected), "
                        "%ld Jacobians, %ld switches to the implicit method and %ld back\n",
                w->explicit_steps, w->implicit_steps, w->rejected_steps, w->jacobians, w->to_implicit,
                w->to_explicit);
warnings: /* --quiet keeps these */
    if (fin->counters.contact_not_converged > 0 || fin->counters.pass_limit > 0)
        fprintf(stderr, "terratyre simulate: warning: %ld contact evaluations did not converge (%ld at "
                        "the pneumatic pass limit); raise --model pneumatic_max_passes\n",
                fin->counters.contact_not_converged, fin->counters.pass_limit);
    if (fin->unstable_steps > 0)
        fprintf(stderr, "terratyre simulate: warning: %ld RK4 steps were beyond the stability limit "
                        "(step x stiffness up to %.3g, stable below %.3g): the results are not to be "
                        "trusted; use a smaller --dt or --integrator adaptive\n",
                fin->unstable_steps, fin->max_h_lambda, TT_QC_RK4_STABILITY);
}

/* The time histories' figure, titled with what drove the run. */
static int draw(const tt_scenario *sc, plot_request *plot, const char *status)
{
    char title[512], drive[160];
    if (sc->mode == TT_QC_VERTICAL)
        snprintf(drive, sizeof drive, "vertical loop only: slip 0, no forward motion");
    else if (sc->mode == TT_QC_HORIZONTAL)
        snprintf(drive, sizeof drive, "horizontal loop only: F_x = %g N x slip; torque %g N m",
                 sc->horizontal_gain, sc->torque.value);
    else
        snprintf(drive, sizeof drive, "torque %s %g N m",
                 (const char *[]){"constant", "ramp from", "series from", "traction control up to"}[sc->torque.kind],
                 sc->torque.kind == TT_TORQUE_TRACTION ? sc->torque.limit : sc->torque.value);
    snprintf(title, sizeof title, "%s, %s, %s; %s; %s", sc->terrain.name, sc->stage,
             sc->wheel_torque == TT_WHEEL_TORQUE_SHEAR ? "M_y = shear torque" : "M_y = F_x r", drive, status);
    FILE *script = plot_begin(plot, "terratyre simulate");
    if (script)
        plot_simulate_script(script, title, sc->tyre.radius);
    if (!script || plot_finish(plot, script) != 0)
        return -1;
    if (!sc->has_path)
        return 0;
    /* over a path also FIG_path.EXT: the ground and the wheel against distance */
    char path_fig[4096];
    const char *dot = strrchr(plot->plot_path, '.');
    snprintf(path_fig, sizeof path_fig, "%.*s_path%s", (int)(dot - plot->plot_path), plot->plot_path, dot);
    plot_request second;
    if (plot_prepare(&second, path_fig, plot->csv_path, 2) != 0)
        return -1;
    script = plot_begin(&second, "terratyre simulate");
    if (script)
        plot_path_script(script, title, sc->tyre.radius);
    return script && plot_finish(&second, script) == 0 ? 0 : -1;
}

/* The status word of a run's end. */
static const char *ending(tt_status st)
{
    return st == TT_OK ? "end time reached" : st == TT_IMMOBILISED ? "immobilised"
           : st == TT_NOT_CONVERGED ? "stopped at the evaluation limit (--allow-large lifts it)"
           : st == TT_ERR_DIVERGED ? "diverged (numerical)" : "non-finite state";
}

/* The size of the run, bounded before anything runs. */
static int check_size(const tt_scenario *sc, int allow_large)
{
    const double rows = ceil(sc->end_time / sc->output_interval - 1e-9);
    const double steps = sc->adaptive ? 0.0 : sc->end_time / sc->step;
    cli size_check;
    memset(&size_check, 0, sizeof size_check);
    size_check.command = "simulate";
    size_check.allow_large = allow_large;
    if (cli_check_work(&size_check, steps, "RK4 steps") != 0 || cli_check_work(&size_check, rows, "CSV rows") != 0)
        return -1;
    if (rows > 1e12) {
        cli_error("simulate: %.3g CSV rows cannot be run", rows);
        return -1;
    }
    return 0;
}

/* A [single_track] scenario: the steering vehicle, which the quarter
 * car's run options do not drive.  Frees the scenario. */
static int single_track(tt_scenario *sc, const run_options *ro, int dry_run)
{
    int rc = EXIT_USAGE;
    if (ro->torque_option || ro->mode >= 0 || ro->values[OPT_DT] || ro->values[OPT_ATOL] || ro->values[OPT_SLOPE] ||
        ro->integrator >= 0) {
        cli_error("the single-track vehicle ([single_track]) takes its torques and steer from that section and runs "
                  "the adaptive integrator at rtol: --torque, --ramp, --mode, --dt, --atol, --slope and --integrator "
                  "are the quarter car's");
    } else {
        rc = dry_run ? EXIT_OK : cli_simulate_single_track(sc, ro->output, ro->plot);
    }
    tt_scenario_free(sc);
    return rc;
}

int cmd_simulate(int argc, char **argv, int dry_run)
{
    tt_scenario sc;
    run_options ro;
    memset(&ro, 0, sizeof ro);
    ro.integrator = ro.mode = -1;
    const int parsed = parse_args(argc, argv, &sc, &ro);
    if (parsed != 0) {
        tt_scenario_free(&sc);
        return parsed > 0 ? EXIT_OK : EXIT_USAGE;
    }
    const char *output = ro.output, *plot_path = ro.plot;
    if (check_size(&sc, ro.allow_large) != 0) {
        tt_scenario_free(&sc);
        return EXIT_USAGE;
    }
    if (sc.has_single_track)
        return single_track(&sc, &ro, dry_run);
    tt_quarter_car qc;
    tt_scenario_quarter_car(&sc, &qc);
    plot_request plot;
    if (plot_path) {
        if (plot_prepare(&plot, plot_path, output, 5) != 0 || plot_check_name(sc.terrain.name) != 0) {
            tt_scenario_free(&sc);
            return EXIT_USAGE;
        }
        output = plot.csv_path;
    }
    cli_output out;
    if (dry_run || cli_output_open_table(&out, output) != 0) {
        tt_scenario_free(&sc);
        return dry_run ? EXIT_OK : EXIT_USAGE;
    }
    write_header(out.f, &sc);
    tt_qc_state state, last_good;
    tt_qc_init(&state, sc.speed0, sc.omega0);
    if (!ro.allow_large) /* the adaptive step count is not known up front: a budget */
        state.evaluation_limit = 4 * CLI_MAX_WORK;
    last_good = state;
    tt_qc_output o;
    tt_error err;
    tt_status st = tt_qc_output_at(&qc, &state, &o, &err);
    if (st == TT_OK)
        write_row(out.f, &state, &o, qc.path != NULL);
    double h = sc.step;
    const tt_qc_integrator integrator = {sc.adaptive, sc.step, sc.rtol, sc.atol};
    row_writer rows = {&qc, out.f, &last_good, 0, (long)ceil(sc.end_time / sc.output_interval - 1e-9),
                       TT_OK, {""}};
    clock_t c0 = clock();
    if (st == TT_OK)
        st = tt_qc_run_rows(&qc, &state, sc.end_time, sc.output_interval, &integrator, &h, write_state_row,
                            &rows, &err);
    if (rows.failed != TT_OK) { /* an output row's forces could not be evaluated */
        st = rows.failed;
        err = rows.err;
    } else if (st == TT_IMMOBILISED || st == TT_NOT_CONVERGED) { /* the state where it stopped */
        if (tt_qc_output_at(&qc, &state, &o, NULL) == TT_OK)
            write_row(out.f, &state, &o, qc.path != NULL);
    }
    const double wall = (double)(clock() - c0) / CLOCKS_PER_SEC;
    const char *status = ending(st);
    if (st == TT_OK)
        fprintf(out.f, "# status: end time reached at t = %g s\n", state.t);
    else if (st == TT_IMMOBILISED || st == TT_NOT_CONVERGED)
        fprintf(out.f, "# status: %s\n", err.message);
    else
        fprintf(out.f, "# status: error: %s; last good state at t = %g s is the last row\n", err.message,
                last_good.t);
    const int written = cli_output_close(&out, 1) == 0;
    const tt_qc_state *fin = st < 0 ? &last_good : &state;
    print_summary(&qc, fin, status, wall);
    if (st != TT_OK)
        cli_error("%s", err.message);
    int rc = !written ? EXIT_USAGE : st == TT_OK ? EXIT_OK : EXIT_MODEL;
    if (written && plot_path && draw(&sc, &plot, status) != 0 && rc == EXIT_OK)
        rc = EXIT_MODEL;
    tt_scenario_free(&sc);
    return rc;
}
