/* terratyre sinkage: the hub sinkage that carries a load (load balance). */
#include <math.h>
#include <string.h>

#include "cli.h"
#include "wheel_options.h"

static const char synopsis[] =
    "usage: terratyre sinkage --load W [--slip I] [options] [--csv] [-o FILE]\n"
    "\n"
    "The smallest hub sinkage that carries the vertical load W [N] at slip I (default 0),\n"
    "and the forces there.  If no sinkage up to the sinkage limit carries the load the\n"
    "wheel is immobilised: the answer says so, gives the largest load carried within the\n"
    "limit, and the exit status is 1.\n"
    "\n";

enum { OPT_LOAD = 1, OPT_SLOPE };
static const cli_option own_rows[] = {
    {"--load", "W", CLI_NUMBER, 1e-6, 1e9, 0, CLI_NO_TABLE, NULL, "vertical load [N]", OPT_LOAD},
    CLI_WHEEL_SLIP_ROWS,
    {"--slope", "DEG", CLI_NUMBER, -89.9, 89.9, 0, CLI_NO_TABLE, NULL, CLI_SLOPE_HELP, OPT_SLOPE},
    CLI_WHEEL_PLACE_ROWS(";\nthe hub sinkage is then below the rut's surface"),
};

typedef struct options {
    double load, slope;
    int has_load, has_slope;
    cli_wheel wheel;
} options;

static int own_option(void *ctx, const cli_option *opt, const cli_value *v)
{
    options *o = ctx;
    const int taken = cli_wheel_option(&o->wheel, opt, v);
    if (taken != 0)
        return taken > 0 ? 0 : -1;
    if (opt->id == OPT_LOAD) {
        o->has_load = 1;
        o->load = v->number;
    } else {
        o->has_slope = 1;
        o->slope = v->number;
    }
    return 0;
}

int cmd_sinkage(int argc, char **argv, int dry_run)
{
    options o;
    memset(&o, 0, sizeof o);
    cli c;
    memset(&c, 0, sizeof c);
    c.command = "sinkage";
    const cli_spec spec = {synopsis, 0, 0, own_rows, sizeof own_rows / sizeof own_rows[0], own_option, &o};
    int rc = cli_parse(&c, argc, argv, &spec);
    if (rc != EXIT_OK || c.help) {
        cli_free(&c);
        return rc;
    }
    if (!o.has_load) {
        cli_error("sinkage needs --load W (vertical load in N); see --help");
        cli_free(&c);
        return EXIT_USAGE;
    }
    c.lateral = o.wheel.has_slip_angle;
    if (dry_run) {
        cli_free(&c);
        return EXIT_OK;
    }
    tt_sinkage res;
    tt_error err;
    const double normal = o.has_slope ? o.load * cos(o.slope * M_PI / 180.0) : o.load;
    const tt_kinematics kin = cli_wheel_kinematics(&o.wheel, 0.0);
    const tt_status st = tt_sinkage_solve_kin(&c.terrains[0].soil, &c.tyre, &c.models[0], &kin, normal, 0.0,
                                              &res, &err);
    if (st < 0) {
        cli_error("%s", err.message);
        cli_free(&c);
        return st == TT_ERR_NONFINITE ? EXIT_MODEL : EXIT_USAGE;
    }
    if (st == TT_IMMOBILISED)
        tt_sinkage_unanswered(&res);
    double extra[CLI_LATERAL_VALUES + CLI_SLOPE_VALUES];
    int extras = 0;
    if (o.wheel.has_slip_angle) {
        cli_lateral_values(o.wheel.slip_angle_deg, &res.contact, extra);
        extras += CLI_LATERAL_VALUES;
    }
    if (o.has_slope) {
        cli_slope_values(o.load, o.slope, res.contact.DP, extra + extras);
        extras += CLI_SLOPE_VALUES;
    }
    char names[128];
    snprintf(names, sizeof names, "%s%s", o.wheel.has_slip_angle ? CLI_LATERAL_COLUMNS : "",
             o.has_slope ? CLI_SLOPE_COLUMNS : "");
    const cli_row row = {c.terrains[0].name, c.model_labels[0], cli_status_word(st), o.load,
                         o.wheel.slip, res.z0, &res.contact, res.evaluations, res.max_load,
                         extra, extras, extras ? names : NULL};
    if (st != TT_OK)
        cli_error("%s", err.message);
    rc = cli_emit_result(&c, &row, "load-balanced sinkage", st);
    cli_free(&c);
    return rc;
}
