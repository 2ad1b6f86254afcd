/* terratyre sinkage: the hub sinkage that carries a load (load balance). */
#include <string.h>

#include "cli.h"
#include "help.h"

static const char usage[] =
    "usage: terratyre sinkage --load W [--slip I] [options] [--csv] [-o FILE]\n"
    "\n"
    "The smallest hub sinkage that carries the vertical load W [N] at slip I (default 0),\n"
    "and the forces there.  If no sinkage up to the sinkage limit carries the load the\n"
    "wheel is immobilised: the answer says so, gives the largest load carried within the\n"
    "limit, and the exit status is 1.\n"
    "\n" CLI_COMMON_HELP
    "output:\n"
    "  --csv                 CSV with a commented header instead of the readable block\n"
    "  -o FILE               write to FILE (complete or not at all)\n";

typedef struct options {
    double load, slip;
    int has_load;
} options;

static int own_option(void *ctx, const char *name, const char *value)
{
    options *o = ctx;
    if (strcmp(name, "--load") == 0) {
        o->has_load = 1;
        return cli_number(name, value, 1e-6, 1e9, &o->load) == 0 ? 1 : -1;
    }
    if (strcmp(name, "--slip") == 0)
        return cli_number(name, value, -1.0, 1.0, &o->slip) == 0 ? 1 : -1;
    return 0;
}

int cmd_sinkage(int argc, char **argv, int dry_run)
{
    options o = {0.0, 0.0, 0};
    cli c;
    memset(&c, 0, sizeof c);
    c.command = "sinkage";
    const cli_spec spec = {usage, 0, 0, "--load --slip", own_option, &o};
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
    if (dry_run) {
        cli_free(&c);
        return EXIT_OK;
    }
    tt_sinkage res;
    tt_error err;
    const tt_status st = tt_sinkage_solve(&c.terrains[0].soil, &c.tyre, &c.models[0], o.load,
                                          o.slip, 0.0, &res, &err);
    if (st < 0) {
        cli_error("%s", err.message);
        cli_free(&c);
        return st == TT_ERR_NONFINITE ? EXIT_MODEL : EXIT_USAGE;
    }
    const cli_row row = {c.terrains[0].name, c.model_labels[0], cli_status_word(st), o.load,
                         o.slip, res.z0, &res.contact, res.evaluations, res.max_load};
    if (st != TT_OK)
        cli_error("%s", err.message);
    rc = cli_emit_result(&c, &row, "load-balanced sinkage", st);
    cli_free(&c);
    return rc;
}
