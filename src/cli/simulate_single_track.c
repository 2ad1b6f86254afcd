/* terratyre simulate with a [single_track] section: the steering vehicle
 * over time (terratyre/single_track.h), its rows and its figure. */
#include <math.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "run_header.h"
#include "escape.h"
#include "plot.h"
#include "simulate_single_track.h"

#define DEG (180.0 / M_PI)

static void write_header(FILE *f, const tt_scenario *sc)
{
    fprintf(f, "# terratyre %s simulate: single-track (bicycle) vehicle time history\n", TERRATYRE_VERSION);
    cli_write_scenario(f, sc);
    fputs("# axes ISO 8855: X, Y on the ground, psi the yaw from X; u, v the body's forward and left speeds; "
          "front and rear axle values are axle totals in the wheel's own axes\n"
          "# columns: t [s], X [m], Y [m], yaw psi [deg], u [m/s], v [m/s], yaw rate r [rad/s], steer [deg], "
          "lateral acceleration [m/s^2], omega front, rear [rad/s], slip front, rear [-], slip angle front, "
          "rear [deg], hub sinkage front, rear [m], F_x front, rear [N], F_y front, rear [N], M_z front, rear "
          "[N m], work of the torques [J], kinetic energy [J], soil loss [J]\n",
          f);
    const char *const *names = tt_st_column_names();
    for (int k = 0; k < TT_ST_COLUMNS; ++k)
        fprintf(f, "%s%s", k ? "," : "", names[k]);
    fputc('\n', f);
}

/* steer, slips and slip angles carry 8 digits, the rest 10 */
static int eight_digits(int column)
{
    return column == 7 || (column >= 11 && column <= 14);
}

typedef struct writer {
    const tt_st_setup *setup;
    FILE *f;
    long done, total;
    tt_st_state last;
    tt_status failed;
    tt_error err;
} writer;

static int write_row(void *ctx, const tt_st_state *s)
{
    writer *w = ctx;
    tt_st_report o;
    w->failed = tt_st_report_at(w->setup, s, &o, &w->err);
    if (w->failed != TT_OK)
        return 1;
    double values[TT_ST_COLUMNS];
    tt_st_row_values(s, &o, values);
    for (int k = 0; k < TT_ST_COLUMNS; ++k)
        fprintf(w->f, eight_digits(k) ? "%s%.8g" : "%s%.10g", k ? "," : "", values[k]);
    fputc('\n', w->f);
    w->last = *s;
    cli_progress("simulate", ++w->done, w->total);
    return 0;
}

static int draw(const tt_scenario *sc, plot_request *plot, const char *status)
{
    const tt_single_track *v = &sc->single_track;
    char title[512];
    snprintf(title, sizeof title, "%s, %s; steer %g deg%s; torque front %g, rear %g N m; %s", sc->terrain.name,
             sc->stage, v->steer * DEG, v->steer_period > 0.0 ? " + lane change" : "", v->torque_front,
             v->torque_rear, status);
    FILE *script = plot_begin(plot, "terratyre simulate");
    if (script)
        plot_single_track_script(script, title);
    return script && plot_finish(plot, script) == 0 ? 0 : -1;
}

int cli_simulate_single_track(const tt_scenario *sc, const char *output, const char *plot_path)
{
    plot_request plot;
    if (plot_path) {
        if (plot_prepare(&plot, plot_path, output, 3) != 0 || plot_check_name(sc->terrain.name) != 0)
            return EXIT_USAGE;
        output = plot.csv_path;
    }
    cli_output out;
    if (cli_output_open_table(&out, output) != 0)
        return EXIT_USAGE;
    write_header(out.f, sc);
    tt_st_setup setup;
    tt_st_state s;
    tt_scenario_single_track(sc, &setup, &s);
    writer w = {&setup, out.f, 0, (long)ceil(sc->end_time / sc->output_interval - 1e-9) + 1, s, TT_OK, {""}};
    tt_error err;
    long evaluations = 0;
    const clock_t c0 = clock();
    tt_status st = tt_st_run(&setup, &s, sc->end_time, sc->output_interval, sc->rtol, write_row, &w, &evaluations,
                             &err);
    const double wall = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (w.failed != TT_OK) {
        st = w.failed;
        err = w.err;
    } else if (st == TT_IMMOBILISED) {
        write_row(&w, &s);
    }
    const char *status = st == TT_OK ? "end time reached" : st == TT_IMMOBILISED ? "immobilised" : "stopped";
    if (st == TT_OK)
        fprintf(out.f, "# status: end time reached at t = %g s\n", s.t);
    else
        fprintf(out.f, "# status: %s%s%s\n", st == TT_IMMOBILISED ? "" : "error: ", err.message,
                w.done ? "; the last row is the last state reached" : "; no state could be written");
    const int written = cli_output_close(&out, 1) == 0;
    if (!cli_quiet())
        fprintf(stderr, "terratyre simulate: single-track vehicle, %s; t = %.4g s at X %.4g m, Y %.4g m, yaw %.4g "
                        "deg, speed %.4g m/s, yaw rate %.4g rad/s; %ld force evaluations (2 load balances each), "
                        "wall %.3g s (%.0fx real time)\n",
                status, w.last.t, w.last.x, w.last.y, w.last.psi * DEG, w.last.u, w.last.r, evaluations, wall,
                wall > 0 ? w.last.t / wall : INFINITY);
    if (st != TT_OK)
        cli_error("%s", err.message);
    int rc = !written ? EXIT_USAGE : st == TT_OK ? EXIT_OK : EXIT_MODEL;
    if (written && plot_path && draw(sc, &plot, status) != 0 && rc == EXIT_OK)
        rc = EXIT_MODEL;
    return rc;
}
