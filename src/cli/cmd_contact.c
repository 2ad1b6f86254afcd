/* terratyre contact: forces at a given hub sinkage and slip. */
#include <math.h>
#include <string.h>

#include "cli.h"

static const char synopsis[] =
    "usage: terratyre contact --sinkage Z [--slip I] [options] [--csv] [-o FILE]\n"
    "\n"
    "Forces on the wheel at hub sinkage Z [m] (0 < Z <= r) and slip I in [-1, 1]\n"
    "(default 0): vertical load, drawbar pull, shear torque, thrust, compaction\n"
    "resistance, the contact angles and, with the pneumatic stage, the substitute radius.\n"
    "\n";

enum { OPT_SINKAGE = 1, OPT_SLIP, OPT_SKID, OPT_RUT, OPT_SLIP_ANGLE };
static const cli_option own_rows[] = {
    {"--sinkage", "Z", CLI_NUMBER, 1e-12, 100.0, 0, CLI_NO_TABLE, NULL, "hub sinkage [m]", OPT_SINKAGE},
    {"--slip", "I", CLI_NUMBER, -1.0, 1.0, 0, CLI_NO_TABLE, NULL, CLI_SLIP_HELP, OPT_SLIP},
    {"--skid", "S", CLI_NUMBER, 0.0, 1e6, 0, CLI_NO_TABLE, NULL, CLI_SKID_HELP, OPT_SKID},
    {"--rut", "ZU,PU", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, CLI_RUT_HELP ";\nthe sinkage is then below the rut's surface", OPT_RUT},
    {"--slip-angle", "DEG", CLI_NUMBER, -CLI_SLIP_ANGLE_MAX, CLI_SLIP_ANGLE_MAX, 0, CLI_NO_TABLE, NULL,
     CLI_SLIP_ANGLE_HELP, OPT_SLIP_ANGLE},
};

typedef struct options {
    double sinkage, slip, slip_angle;
    int has_sinkage, has_rut, has_slip_angle;
    tt_terrain_state rut;
} options;

static int own_option(void *ctx, const cli_option *opt, const cli_value *v)
{
    options *o = ctx;
    if (opt->id == OPT_SINKAGE) {
        o->has_sinkage = 1;
        o->sinkage = v->number;
    } else if (opt->id == OPT_RUT) {
        o->has_rut = 1;
        return cli_rut(v->text, &o->rut);
    } else if (opt->id == OPT_SLIP_ANGLE) {
        o->has_slip_angle = 1;
        o->slip_angle = v->number;
    } else {
        o->slip = opt->id == OPT_SKID ? tt_slip_from_skid(v->number) : v->number;
    }
    return 0;
}

int cmd_contact(int argc, char **argv, int dry_run)
{
    options o = {0.0, 0.0, 0.0, 0, 0, 0, {0.0, 0.0}};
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
    c.lateral = o.has_slip_angle;
    if (dry_run) {
        cli_free(&c);
        return EXIT_OK;
    }
    tt_contact res;
    tt_error err;
    tt_kinematics kin = tt_kinematics_at(o.sinkage, o.slip);
    kin.terrain_state = o.has_rut ? &o.rut : NULL;
    kin.slip_angle = o.slip_angle * M_PI / 180.0;
    const tt_status st = tt_contact_evaluate(&c.terrains[0].soil, &c.tyre, &c.models[0], &kin, &res, &err);
    if (st < 0) {
        cli_error("%s", err.message);
        cli_free(&c);
        return st == TT_ERR_NONFINITE ? EXIT_MODEL : EXIT_USAGE;
    }
    double lateral[CLI_LATERAL_VALUES];
    cli_lateral_values(o.slip_angle, &res, lateral);
    const cli_row row = {c.terrains[0].name, c.model_labels[0], cli_status_word(st), res.W,
                         o.slip, o.sinkage, &res, 1, res.W,
                         o.has_slip_angle ? lateral : NULL, o.has_slip_angle ? CLI_LATERAL_VALUES : 0,
                         o.has_slip_angle ? CLI_LATERAL_COLUMNS : NULL};
    rc = cli_emit_result(&c, &row, "forces at a given hub sinkage", st);
    cli_free(&c);
    return rc;
}
