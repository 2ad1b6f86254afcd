/* terratyre simulate: the quarter car over time. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "escape.h"
#include "help.h"
#include "plot.h"
#include "terratyre/scenario.h"

static const char usage[] =
    "usage: terratyre simulate [SCENARIO.toml] [options] [-o FILE]\n"
    "\n"
    "Runs the quarter car of a scenario file, or the built-in default (the report's set-up:\n"
    "LETE sand, Figure 17 vehicle, v0 = 1 m/s, omega0 = 2.5 rad/s, constant 1000 N m, 10 s,\n"
    "RK4 with 1 ms steps), and writes its time history as CSV.  A summary goes to stderr.\n"
    "The run ends at the end time, or earlier when the wheel is immobilised (hub sinkage\n"
    "past the limit) or the state stops being finite; the CSV's last line says which.\n"
    "\n"
    "overrides of the scenario:\n"
    "  --terrain NAME        a library terrain instead of the scenario's\n"
    "  --set KEY=VALUE       override one terrain value (SI, phi in degrees)\n"
    "  --stage NAME          front | return | wong-reece | tread | full\n"
    "  --torque T            constant applied torque [N m]\n"
    "  --ramp T0:RATE        torque T0 + RATE t [N m, N m/s] (capped at 1e4 N m)\n"
    "  --end T               end time [s]\n"
    "  --dt DT               fixed step [s] (rk4)\n"
    "  --output-interval S   time between CSV rows [s]\n"
    "  --integrator NAME     rk4 | adaptive (Dormand-Prince 5(4), --rtol, --atol)\n"
    "  --mode NAME           coupled | vertical (the vertical loop alone) |\n"
    "                        horizontal (F_x = horizontal_gain * slip, fixed sinkage)\n"
    "  -o FILE               write to FILE (complete or not at all; default stdout)\n"
    "  --allow-large         run more than 1e6 RK4 steps or CSV rows, or more than 4e6\n"
    "                        force evaluations of the adaptive integrator\n"
    "  --plot FIG            draw the time histories to FIG (.png/.svg/.pdf) with gnuplot:\n"
    "                        speeds, sinkages, slip, forces and torques on shared time axes\n"
    "                        (data to -o FILE or FIG.csv, script to FIG.gp)\n"
    "\n"
    "An RK4 run whose steps pass the stability limit before a verdict reports that the\n"
    "state diverged (a numerical failure), not that the wheel is immobilised.\n"
    "\n"
    "exit status: 0 end time reached, 1 immobilised, diverged or non-finite state,\n"
    "             2 bad input\n";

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

typedef struct run_options {
    const char *output, *plot;
    int allow_large;
} run_options;

static int choose_terrain(tt_scenario *sc, const char *name)
{
    tt_terrain_library lib;
    tt_error err;
    if (tt_terrain_library_builtin(&lib, &err) != TT_OK)
        return cli_error("%s", err.message), -1;
    const tt_terrain_entry *e = tt_terrain_library_find(&lib, name);
    if (e)
        sc->terrain = *e;
    tt_terrain_library_free(&lib);
    if (!e)
        return cli_error("unknown terrain '%s'; run 'terratyre terrains' for the names", name), -1;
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

static int take_option(tt_scenario *sc, run_options *ro, const char *opt, const char *val)
{
    int rc = 0;
    if (strcmp(opt, "--stage") == 0) {
        int stage = tt_stage_from_name(val);
        if (stage < 0 && cli_choice(opt, val, TT_CHOICE_STAGE, &stage) != 0)
            return -1;
        sc->model = tt_model_stage((tt_stage)stage);
        snprintf(sc->stage, sizeof sc->stage, "%s", tt_stage_name((tt_stage)stage));
    } else if (strcmp(opt, "--torque") == 0) {
        rc = cli_number(opt, val, -1e7, 1e7, &sc->torque.value);
        sc->torque.kind = TT_TORQUE_CONSTANT;
    } else if (strcmp(opt, "--ramp") == 0) {
        rc = parse_ramp(sc, val);
    } else if (strcmp(opt, "--end") == 0) {
        rc = apply_run_param(sc, opt, "end_time", val);
    } else if (strcmp(opt, "--dt") == 0) {
        rc = apply_run_param(sc, opt, "step", val);
    } else if (strcmp(opt, "--output-interval") == 0) {
        rc = apply_run_param(sc, opt, "output_interval", val);
    } else if (strcmp(opt, "--rtol") == 0) {
        rc = apply_run_param(sc, opt, "rtol", val);
    } else if (strcmp(opt, "--atol") == 0) {
        rc = apply_run_param(sc, opt, "atol", val);
    } else if (strcmp(opt, "--integrator") == 0) {
        rc = cli_choice(opt, val, TT_CHOICE_INTEGRATOR, &sc->adaptive);
    } else if (strcmp(opt, "--mode") == 0) {
        int mode = 0;
        rc = cli_choice(opt, val, TT_CHOICE_QC_MODE, &mode);
        sc->mode = (tt_qc_mode)mode;
    } else if (strcmp(opt, "--plot") == 0) {
        ro->plot = val;
    } else if (strcmp(opt, "-o") == 0 || strcmp(opt, "--output") == 0) {
        ro->output = val;
    } else {
        return cli_error("simulate: unknown option '%s' (see terratyre simulate --help)", opt), -1;
    }
    return rc;
}

static int parse_args(int argc, char **argv, tt_scenario *sc, run_options *ro)
{
    int i = 0;
    tt_error err;
    tt_status st;
    if (argc > 0 && argv[0][0] != '-') {
        st = tt_scenario_load(argv[0], sc, &err);
        i = 1;
    } else {
        st = tt_scenario_default(sc, &err);
    }
    if (st != TT_OK) {
        cli_error("%s", err.message);
        return -1;
    }
    /* the terrain first, then every --set on it, whatever the order given */
    const char *terrain = NULL;
    const char **sets = calloc((size_t)argc + 1, sizeof *sets);
    int set_count = 0, rc = sets ? 0 : -1;
    for (; i < argc && rc == 0; ++i) {
        const char *opt = argv[i];
        if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0) {
            cli_print_usage(stdout, usage);
            free(sets);
            return 1;
        }
        if (strcmp(opt, "--allow-large") == 0) {
            ro->allow_large = 1;
            continue;
        }
        if (i + 1 >= argc) {
            cli_error("simulate: '%s' needs a value or is unknown (see terratyre simulate --help)", opt);
            rc = -1;
            break;
        }
        const char *val = argv[++i];
        if (strcmp(opt, "--terrain") == 0)
            terrain = val;
        else if (strcmp(opt, "--set") == 0)
            sets[set_count++] = val;
        else
            rc = take_option(sc, ro, opt, val);
    }
    if (rc == 0 && terrain)
        rc = choose_terrain(sc, terrain);
    for (int k = 0; k < set_count && rc == 0; ++k)
        if (tt_terrain_entry_override(&sc->terrain, sets[k], &err) != TT_OK) {
            cli_error("--set: %s", err.message);
            rc = -1;
        }
    free(sets);
    if (rc != 0)
        return -1;
    if (tt_scenario_validate(sc, &err) != TT_OK) {
        cli_error("%s", err.message);
        return -1;
    }
    return 0;
}

static void write_header(FILE *f, const tt_scenario *sc)
{
    fprintf(f, "# terratyre %s simulate: quarter-car time history\n", TERRATYRE_VERSION);
    fputs("# scenario: ", f);
    escape_comment(f, sc->source);
    fprintf(f, "; mode %s (%s)\n", tt_choice_name(tt_choice(TT_CHOICE_QC_MODE), (int)sc->mode),
            tt_choice(TT_CHOICE_QC_MODE)->descriptions[sc->mode]);
    cli c;
    memset(&c, 0, sizeof c);
    c.command = "simulate";
    tt_terrain_entry terrain = sc->terrain;
    c.terrains = &terrain;
    c.terrain_count = 1;
    c.tyre = sc->tyre;
    c.models[0] = sc->model;
    c.model_labels[0] = sc->stage;
    c.model_count = 1;
    cli_write_header(f, &c, NULL);
    const tt_vehicle *v = &sc->vehicle;
    fprintf(f, "# vehicle: body_mass=%g kg wheel_mass=%g kg spring=%g N/m damper=%g N s/m inertia=%g kg m^2 "
               "air_density=%g kg/m^3 frontal_area=%g m^2 drag_coefficient=%g gravity=%g m/s^2; "
               "wheel torque %s\n",
            v->body_mass, v->wheel_mass, v->spring, v->damper, v->inertia, v->air_density,
            v->frontal_area, v->drag_coefficient, v->gravity,
            sc->wheel_torque == TT_WHEEL_TORQUE_SHEAR ? "M (shear torque)" : "F_x r (report eq. 33)");
    fprintf(f, "# torque: %s value=%g N m rate=%g N m/s limit=%g N m",
            tt_choice_name(tt_choice(TT_CHOICE_TORQUE_KIND), (int)sc->torque.kind),
            sc->torque.value, sc->torque.rate, sc->torque.limit);
    if (sc->torque.kind == TT_TORQUE_SERIES)
        fprintf(f, " (%zu points)", sc->torque.count);
    if (sc->torque.kind == TT_TORQUE_TRACTION)
        fprintf(f, " target_slip=%g kp=%g ki=%g", sc->torque.target_slip, sc->torque.kp, sc->torque.ki);
    fprintf(f, "\n# run: v0=%g m/s omega0=%g rad/s end_time=%g s output_interval=%g s integrator=%s",
            sc->speed0, sc->omega0, sc->end_time, sc->output_interval,
            tt_choice_name(tt_choice(TT_CHOICE_INTEGRATOR), sc->adaptive));
    if (sc->adaptive)
        fprintf(f, " rtol=%g atol=%g\n", sc->rtol, sc->atol);
    else
        fprintf(f, " step=%g s\n", sc->step);
    fputs("# columns: t [s], x [m], v [m/s], omega [rad/s], slip [-], hub sinkage [m], soil sinkage [m], "
          "body position (down) [m], F_z [N], F_x [N], M_y [N m], applied torque [N m], theta_f [deg], "
          "theta_r [deg], tractive efficiency [-], work of torque [J], work of gravity [J], kinetic "
          "energy [J], spring energy [J], drag loss [J], damper loss [J], soil loss [J]\n"
          "t_s,x_m,v_mps,omega_radps,slip,hub_sinkage_m,soil_sinkage_m,body_position_m,Fz_N,Fx_N,My_Nm,"
          "torque_Nm,theta_f_deg,theta_r_deg,efficiency,W_torque_J,W_gravity_J,kinetic_J,spring_J,"
          "E_drag_J,E_damper_J,E_soil_J\n",
          f);
}

static void write_row(FILE *f, const tt_qc_state *s, const tt_qc_output *o)
{
    const double deg = 180.0 / M_PI;
    fprintf(f, "%.10g,%.10g,%.10g,%.10g,%.8g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.8g,%.8g,%.6g,"
               "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
            o->t, o->x, o->v, o->omega, o->slip, o->hub_sinkage, o->soil_sinkage, o->body_position,
            o->Fz, o->Fx, o->My, o->torque, o->theta_f * deg, o->theta_r * deg, o->efficiency,
            s->y[TT_QC_W_TORQUE], s->y[TT_QC_W_GRAVITY], o->kinetic, o->spring, s->y[TT_QC_E_DRAG],
            s->y[TT_QC_E_DAMPER], s->y[TT_QC_E_SOIL]);
}

/* The run's summary on stderr, with a warning for anything inexact. */
static void print_summary(const tt_quarter_car *qc, const tt_qc_state *fin, const char *status, double wall)
{
    const double slip = tt_qc_slip(qc, fin->y[TT_QC_V], fin->y[TT_QC_OMEGA]);
    fprintf(stderr,
            "terratyre simulate: %s; t = %.4g s, speed %.4g m/s, wheel %.4g rad/s, slip %.3f%s, hub sinkage "
            "%.4g m, body %.4g m; %ld force evaluations, wall %.3g s (%.0fx real time)\n",
            status, fin->t, fin->y[TT_QC_V], fin->y[TT_QC_OMEGA], slip,
            slip > 0.99 ? " (wheel spinning, car stalled)" : "", fin->y[TT_QC_XW], fin->y[TT_QC_XQ],
            fin->evaluations, wall, wall > 0 ? fin->t / wall : INFINITY);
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
    return script && plot_finish(plot, script) == 0 ? 0 : -1;
}

/* The status word of a run's end. */
static const char *ending(tt_status st)
{
    return st == TT_OK ? "end time reached" : st == TT_IMMOBILISED ? "immobilised"
           : st == TT_NOT_CONVERGED ? "stopped at the evaluation limit (--allow-large lifts it)"
           : st == TT_ERR_DIVERGED ? "diverged (numerical)" : "non-finite state";
}

int cmd_simulate(int argc, char **argv, int dry_run)
{
    tt_scenario sc;
    run_options ro = {NULL, NULL, 0};
    const int parsed = parse_args(argc, argv, &sc, &ro);
    if (parsed != 0) {
        tt_scenario_free(&sc);
        return parsed > 0 ? EXIT_OK : EXIT_USAGE;
    }
    const char *output = ro.output, *plot_path = ro.plot;
    /* the size of the run, bounded before anything runs */
    const double rows_wanted = ceil(sc.end_time / sc.output_interval - 1e-9);
    const double steps_wanted = sc.adaptive ? 0.0 : sc.end_time / sc.step;
    cli size_check;
    memset(&size_check, 0, sizeof size_check);
    size_check.command = "simulate";
    size_check.allow_large = ro.allow_large;
    if (cli_check_work(&size_check, steps_wanted, "RK4 steps") != 0 ||
        cli_check_work(&size_check, rows_wanted, "CSV rows") != 0 ||
        (rows_wanted > 1e12 && (cli_error("simulate: %.3g CSV rows cannot be run", rows_wanted), 1))) {
        tt_scenario_free(&sc);
        return EXIT_USAGE;
    }
    tt_quarter_car qc;
    tt_scenario_quarter_car(&sc, &qc);
    plot_request plot;
    if (plot_path) {
        if (plot_prepare(&plot, plot_path, output) != 0 || plot_check_name(sc.terrain.name) != 0) {
            tt_scenario_free(&sc);
            return EXIT_USAGE;
        }
        output = plot.csv_path;
    }
    cli_output out;
    if (dry_run || cli_output_open(&out, output) != 0) {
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
        write_row(out.f, &state, &o);
    const long rows = (long)rows_wanted;
    double h = sc.step;
    const tt_qc_integrator integrator = {sc.adaptive, sc.step, sc.rtol, sc.atol};
    clock_t c0 = clock();
    for (long k = 1; k <= rows && st == TT_OK; ++k) {
        last_good = state;
        const double t_row = k == rows ? sc.end_time : k * sc.output_interval; /* a short last row */
        st = tt_qc_run(&qc, &state, t_row, &integrator, &h, &err);
        if (st == TT_OK || st == TT_IMMOBILISED || st == TT_NOT_CONVERGED) {
            tt_status so = tt_qc_output_at(&qc, &state, &o, st == TT_OK ? &err : NULL);
            if (so == TT_OK)
                write_row(out.f, &state, &o);
            else if (st == TT_OK)
                st = so;
        }
        cli_progress("simulate", k, rows);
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
