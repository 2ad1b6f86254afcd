/* terratyre contact: forces at a given hub sinkage and slip. */
#include <math.h>
#include <string.h>

#include "cli.h"
#include "wheel_options.h"

static const char synopsis[] =
    "usage: terratyre contact --sinkage Z [--slip I] [options] [--csv] [-o FILE]\n"
    "\n"
    "Forces on the wheel at hub sinkage Z [m] (0 < Z <= r) and slip I in [-1, 1]\n"
    "(default 0): vertical load, drawbar pull, shear torque, thrust, compaction\n"
    "resistance, the contact angles and, with the pneumatic stage, the substitute radius.\n"
    "\n";

enum { OPT_SINKAGE = 1 };
static const cli_option own_rows[] = {
    {"--sinkage", "Z", CLI_NUMBER, 1e-12, 100.0, 0, CLI_NO_TABLE, NULL, "hub sinkage [m]", OPT_SINKAGE},
    CLI_WHEEL_SLIP_ROWS,
    CLI_WHEEL_PLACE_ROWS(";\nthe sinkage is then below the rut's surface"),
};

typedef struct options {
    double sinkage;
    int has_sinkage;
    cli_wheel wheel;
} options;

static int own_option(void *ctx, const cli_option *opt, const cli_value *v)
{
    options *o = ctx;
    const int taken = cli_wheel_option(&o->wheel, opt, v);
    if (taken != 0)
        return taken > 0 ? 0 : -1;
    o->has_sinkage = 1;
    o->sinkage = v->number;
    return 0;
}

int cmd_contact(int argc, char **argv, int dry_run)
{
    options o;
    memset(&o, 0, sizeof o);
    cli c;
    memset(&c, 0, sizeof c);
    c.command = "contact";
    const cli_spec spec = {synopsis, 0, 0, own_rows, sizeof own_rows / sizeof own_rows[0], own_option, &o};
    int rc = cli_parse(&c, argc, argv, &spec);
    if (rc != EXIT_OK || c.help) {
        cli_free(&c);
        return rc;
    }
    if (!o.has_sinkage) {
        cli_error("contact needs --sinkage Z (hub sinkage in m); see --help");
        cli_free(&c);
        return EXIT_USAGE;
    }
    c.lateral = o.wheel.has_slip_angle;
    if (dry_run) {
        cli_free(&c);
        return EXIT_OK;
    }
    tt_contact res;
    tt_error err;
    const tt_kinematics kin = cli_wheel_kinematics(&o.wheel, o.sinkage);
    const tt_status st = tt_contact_evaluate(&c.terrains[0].soil, &c.tyre, &c.models[0], &kin, &res, &err);
    if (st < 0) {
        cli_error("%s", err.message);
        cli_free(&c);
        return st == TT_ERR_NONFINITE ? EXIT_MODEL : EXIT_USAGE;
    }
    double lateral[CLI_LATERAL_VALUES];
    cli_lateral_values(o.wheel.slip_angle_deg, &res, lateral);
    const cli_row row = {c.terrains[0].name, c.model_labels[0], cli_status_word(st), res.W,
                         o.wheel.slip, o.sinkage, &res, 1, res.W,
                         o.wheel.has_slip_angle ? lateral : NULL, o.wheel.has_slip_angle ? CLI_LATERAL_VALUES : 0,
                         o.wheel.has_slip_angle ? CLI_LATERAL_COLUMNS : NULL};
    rc = cli_emit_result(&c, &row, "forces at a given hub sinkage", st);
    cli_free(&c);
    return rc;
}
