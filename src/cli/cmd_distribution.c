/* terratyre distribution: stresses along the contact. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "run_header.h"
#include "escape.h"
#include "plot.h"

#define MAX_POINTS 10001
#define MAX_SLIPS 32

static const char synopsis[] =
    "usage: terratyre distribution (--sinkage Z | --load W) [--slip I,...] [--points N]\n"
    "                              [--terrain NAMES] [options] [-o FILE]\n"
    "\n"
    "Normal and shear stress at N equally spaced angles from the exit to the entry angle\n"
    "(default 181) on the final loaded profile, for each terrain and slip listed: the\n"
    "data of the report's Figures 1, 4, 5 and 6.  With --load the sinkage is load-balanced\n"
    "at each slip.\n"
    "\n";

enum { OPT_SINKAGE = 1, OPT_LOAD, OPT_SLIP, OPT_POINTS, OPT_PLOT, OPT_PROFILE_PLOT, OPT_SLIP_ANGLE };
static const cli_option own_rows[] = {
    {"--sinkage", "Z", CLI_NUMBER, 1e-12, 100.0, 0, CLI_NO_TABLE, NULL, "hub sinkage [m]", OPT_SINKAGE},
    {"--load", "W", CLI_NUMBER, 1e-6, 1e9, 0, CLI_NO_TABLE, NULL,
     "vertical load [N] (solve the sinkage at each slip)", OPT_LOAD},
    {"--slip", "I,...", CLI_NUMBERS, -1.0, 1.0, 0, CLI_NO_TABLE, NULL, "slips (default 0)", OPT_SLIP},
    {"--points", "N", CLI_WHOLE, 2, MAX_POINTS, 0, CLI_NO_TABLE, NULL, "samples per distribution", OPT_POINTS},
    {"--plot", "FIG", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "draw the stresses around the wheel to FIG (.png/.svg/.pdf): one polar panel per\n"
     "terrain, the slips overlaid, entry, exit and maximum-stress angles marked\n"
     "(data to -o FILE or FIG.csv)", OPT_PLOT},
    {"--profile-plot", "FIG", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL,
     "draw the loaded (pneumatic) profile against the rigid circle, for the first\n"
     "terrain and slip", OPT_PROFILE_PLOT},
    {"--slip-angle", "DEG", CLI_NUMBER, -CLI_SLIP_ANGLE_MAX, CLI_SLIP_ANGLE_MAX, 0, CLI_NO_TABLE, NULL,
     "slip angle beta [deg] (ISO 8855, > 0 moving left); adds the columns lateral_shear_Pa\n"
     "and lug_lateral_shear_Pa (the y stresses, left positive)", OPT_SLIP_ANGLE},
};

typedef struct options {
    double value, slips[MAX_SLIPS];
    int has_value, by_load, slip_count, has_slip_angle;
    double points, slip_angle; /* [deg] */
    const char *plot, *profile_plot;
} options;

static int own_option(void *ctx, const cli_option *opt, const cli_value *v)
{
    options *o = ctx;
    switch (opt->id) {
    case OPT_SINKAGE:
    case OPT_LOAD:
        if (o->has_value) {
            cli_error("give either --sinkage or --load, once");
            return -1;
        }
        o->has_value = 1;
        o->by_load = opt->id == OPT_LOAD;
        o->value = v->number;
        return 0;
    case OPT_SLIP:
        o->slip_count = cli_number_list(opt->name, v->text, opt->lo, opt->hi, o->slips, MAX_SLIPS);
        return o->slip_count > 0 ? 0 : -1;
    case OPT_POINTS:
        o->points = v->number;
        return 0;
    case OPT_SLIP_ANGLE:
        o->has_slip_angle = 1;
        o->slip_angle = v->number;
        return 0;
    default:
        *(opt->id == OPT_PLOT ? &o->plot : &o->profile_plot) = v->text;
        return 0;
    }
}

/* One terrain and slip: the sinkage (given, or load-balanced), the
 * stresses at n angles written as rows, and the series for the figures.
 * A status < 0 has been said. */
static tt_status one_series(const cli *c, const options *o, int t, double slip, size_t n,
                            tt_stress_sample *samples, distribution_series *ds, FILE *f)
{
    const tt_terrain_entry *e = &c->terrains[t];
    double z0 = o->value;
    tt_error err;
    tt_status st = TT_OK;
    tt_kinematics kin = tt_kinematics_at(z0, slip);
    kin.slip_angle = o->slip_angle * M_PI / 180.0;
    if (o->by_load) {
        tt_sinkage sink;
        st = tt_sinkage_solve_kin(&e->soil, &c->tyre, &c->models[0], &kin, o->value, 0.0, &sink, &err);
        if (st == TT_IMMOBILISED)
            cli_error("%s at slip %g: %s; showing the stresses at the sinkage limit", e->name, slip,
                      err.message);
        z0 = sink.z0;
    }
    kin.hub_sinkage = z0;
    tt_contact res;
    if (st >= 0)
        st = tt_contact_distribution_at(&e->soil, &c->tyre, &c->models[0], &kin, n, samples, &res, &err);
    if (st < 0) {
        cli_error("%s at slip %g: %s", e->name, slip, err.message);
        return st;
    }
    *ds = (distribution_series){e->name, slip, z0, res.W, res.theta_f, res.theta_r, res.theta_m,
                                res.r_star, 0.0, 0, (long)n};
    const double deg = 180.0 / M_PI;
    for (size_t i = 0; i < n; ++i) {
        const tt_stress_sample *s = &samples[i];
        ds->p_max = fmax(ds->p_max, fmax(s->pressure, fmax(fabs(s->shear), fabs(s->lateral_shear))));
        escape_csv(f, e->name);
        fprintf(f, ",%.6g,%.10g,%.10g,%.8g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.8g,%.8g,%.8g", slip, z0,
                res.W, s->theta * deg, s->radius, s->depth, s->pressure, s->shear, s->lug_pressure,
                s->lug_shear, res.theta_f * deg, res.theta_r * deg, res.theta_m * deg);
        if (o->has_slip_angle)
            fprintf(f, ",%.10g,%.10g", s->lateral_shear, s->lug_lateral_shear);
        fputc('\n', f);
    }
    return st;
}

static void write_columns(FILE *f, const cli *c, const options *o)
{
    cli_write_header(f, c, "stress distribution along the contact");
    if (o->has_slip_angle)
        fprintf(f, "# slip angle %.10g deg\n", o->slip_angle);
    fprintf(f, "# columns: terrain, slip [-], hub sinkage z0 [m], W [N], theta [deg] (from BDC, "
               "positive forward), loaded radius [m], depth [m], normal stress on the base/rim [Pa], "
               "shear stress on the base/rim [Pa], normal stress on the lug tips [Pa], shear stress "
               "on the lug tips [Pa], theta_f [deg], theta_r [deg], theta_m [deg]%s\n"
               "terrain,slip,z0_m,W_N,theta_deg,radius_m,depth_m,pressure_Pa,shear_Pa,lug_pressure_Pa,"
               "lug_shear_Pa,theta_f_deg,theta_r_deg,theta_m_deg%s\n",
            o->has_slip_angle ? ", lateral shear on the base/rim [Pa], on the lug tips [Pa]" : "",
            o->has_slip_angle ? ",lateral_shear_Pa,lug_lateral_shear_Pa" : "");
}

/* The figures' paths (the data goes where they read it) and their checks. */
static int prepare_figures(const options *o, cli *c, plot_request *plot, plot_request *profile)
{
    if (o->plot && plot_prepare(plot, o->plot, c->output, 1) != 0)
        return -1;
    if (o->plot)
        c->output = plot->csv_path;
    if (o->profile_plot && plot_prepare(profile, o->profile_plot, c->output, 1) != 0)
        return -1;
    if (o->profile_plot)
        c->output = profile->csv_path;
    if (o->plot && o->profile_plot &&
        (cli_same_file(o->plot, o->profile_plot) || cli_same_file(plot->script_path, profile->script_path))) {
        cli_error("--plot and --profile-plot must name different figures");
        return -1;
    }
    for (int t = 0; t < c->terrain_count && (o->plot || o->profile_plot); ++t)
        if (plot_check_name(c->terrains[t].name) != 0)
            return -1;
    return 0;
}

int cmd_distribution(int argc, char **argv, int dry_run)
{
    options o;
    memset(&o, 0, sizeof o);
    o.points = 181;
    cli c;
    memset(&c, 0, sizeof c);
    c.command = "distribution";
    const cli_spec spec = {synopsis, 1, 0, own_rows, sizeof own_rows / sizeof own_rows[0], own_option, &o};
    int rc = cli_parse(&c, argc, argv, &spec);
    tt_stress_sample *samples = NULL;
    distribution_series *series = NULL;
    if (rc != EXIT_OK || c.help)
        goto done;
    if (!o.has_value) {
        cli_error("distribution needs --sinkage Z or --load W; see --help");
        rc = EXIT_USAGE;
        goto done;
    }
    if (o.slip_count == 0)
        o.slip_count = 1;
    const size_t n = (size_t)o.points;
    if (cli_check_work(&c, (double)c.terrain_count * o.slip_count * o.points, "stress samples") != 0) {
        rc = EXIT_USAGE;
        goto done;
    }
    plot_request plot, profile;
    if (prepare_figures(&o, &c, &plot, &profile) != 0) {
        rc = EXIT_USAGE;
        goto done;
    }
    c.lateral = o.has_slip_angle;
    if (dry_run)
        goto done;
    samples = malloc(n * sizeof *samples);
    series = calloc((size_t)c.terrain_count * (size_t)o.slip_count, sizeof *series);
    int nseries = 0;
    cli_output out;
    if (!samples || !series || cli_output_open_table(&out, c.output) != 0) {
        rc = EXIT_USAGE;
        goto done;
    }
    write_columns(out.f, &c, &o);
    int ok = 1;
    for (int t = 0; t < c.terrain_count && ok; ++t)
        for (int k = 0; k < o.slip_count && ok; ++k) {
            const tt_status st = one_series(&c, &o, t, o.slips[k], n, samples, &series[nseries], out.f);
            series[nseries].first_row = (long)nseries * (long)n;
            ++nseries;
            if (st < 0) {
                ok = 0;
                rc = st == TT_ERR_NONFINITE ? EXIT_MODEL : EXIT_USAGE;
            }
        }
    if (cli_output_close(&out, ok) != 0 && ok)
        rc = EXIT_USAGE;
    if (rc == EXIT_OK && o.plot) {
        FILE *script = plot_begin(&plot, "terratyre distribution");
        if (script)
            plot_distribution_script(script, &c, series, nseries);
        if (!script || plot_finish(&plot, script) != 0)
            rc = EXIT_MODEL;
    }
    if (rc == EXIT_OK && o.profile_plot) {
        FILE *script = plot_begin(&profile, "terratyre distribution --profile-plot");
        if (script)
            plot_profile_script(script, &c, &series[0]);
        if (!script || plot_finish(&profile, script) != 0)
            rc = EXIT_MODEL;
    }
done:
    free(samples);
    free(series);
    cli_free(&c);
    return rc;
}
