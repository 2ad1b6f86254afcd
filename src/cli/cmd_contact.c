/* terratyre contact: forces at a given hub sinkage and slip. */
#include <math.h>
#include <string.h>

#include "cli.h"
#include "help.h"

static const char usage[] =
    "usage: terratyre contact --sinkage Z [--slip I] [options] [--csv] [-o FILE]\n"
    "\n"
    "Forces on the wheel at hub sinkage Z [m] (0 < Z <= r) and slip I in [-1, 1]\n"
    "(default 0): vertical load, drawbar pull, shear torque, thrust, compaction\n"
    "resistance, the contact angles and, with the pneumatic stage, the substitute radius.\n"
    "\n" CLI_COMMON_HELP
    "output:\n"
    "  --csv                 CSV with a commented header instead of the readable block\n"
    "  -o FILE               write to FILE (complete or not at all)\n";

typedef struct options {
    double sinkage, slip;
    int has_sinkage;
} options;

static int own_option(void *ctx, const char *name, const char *value)
{
    options *o = ctx;
    if (strcmp(name, "--sinkage") == 0) {
        o->has_sinkage = 1;
        return cli_number(name, value, 1e-12, 100.0, &o->sinkage) == 0 ? 1 : -1;
    }
    if (strcmp(name, "--slip") == 0)
        return cli_number(name, value, -1.0, 1.0, &o->slip) == 0 ? 1 : -1;
    return 0;
}

int cmd_contact(int argc, char **argv, int dry_run)
{
    options o = {0.0, 0.0, 0};
    cli c;
    memset(&c, 0, sizeof c);
    c.command = "contact";
    const cli_spec spec = {usage, 0, 0, "--sinkage --slip", own_option, &o};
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
    if (dry_run) {
        cli_free(&c);
        return EXIT_OK;
    }
    tt_contact res;
    tt_error err;
    const tt_status st =
        tt_contact_eval(&c.terrains[0].soil, &c.tyre, &c.models[0], o.sinkage, o.slip, &res, &err);
    if (st < 0) {
        cli_error("%s", err.message);
        cli_free(&c);
        return st == TT_ERR_NONFINITE ? EXIT_MODEL : EXIT_USAGE;
    }
    const cli_row row = {c.terrains[0].name, c.model_labels[0], cli_status_word(st), res.W,
                         o.slip, o.sinkage, &res, 1, res.W};
    rc = cli_emit_result(&c, &row, "forces at a given hub sinkage", st);
    cli_free(&c);
    return rc;
}
