/* terratyre: the command-line tool. */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "output_format.h"
#include "plot.h"

static const char usage[] =
    "terratyre " TERRATYRE_VERSION " - off-road tyre on soft terrain (terramechanics)\n"
    "\n"
    "usage: terratyre COMMAND [options]    (terratyre COMMAND --help for its options)\n"
    "\n"
    "commands:\n"
    "  terrains      list the terrain library with the provenance of every value\n"
    "  contact       forces at a given hub sinkage and slip\n"
    "  sinkage       the hub sinkage that carries a load at a slip (load balance)\n"
    "  sweep         slip sweeps over terrains, loads or sinkages and model stages (CSV)\n"
    "  distribution  normal and shear stress along the contact (CSV)\n"
    "  simulate      the quarter car over time: a scenario file or the report's set-up (CSV)\n"
    "  check         validate terrain and scenario files and print what they say\n"
    "  fit           fit terrain values to wheel, plate or shear-box measurements\n"
    "  gradeability  the steepest slope climbed at steady speed, per terrain (CSV)\n"
    "  multipass     wheels one behind another in one rut, pass by pass (CSV)\n"
    "\n"
    "every command also takes --quiet (-q: no progress or run summary on stderr; errors and\n"
    "warnings stay there), --version and --help, and for its CSV tables --format csv|tsv|json\n"
    "(json: one object per row, JSON lines) and --header comment|none|sidecar (the '#'\n"
    "metadata lines; sidecar: FILE.json beside -o FILE), and for --plot --figure-size\n"
    "screen|paper|slide|WxH (screen 15 x 10 in; paper 7 x 4.5 in at 8 pt; slide 13.33 x 7.5 in\n"
    "at 18 pt; WxH in inches at 9 pt).  Data goes to stdout or -o FILE, every message to\n"
    "stderr.\n"
    "\n"
    "exit status: 0 ok, 1 the model could not answer (immobilised, not converged),\n"
    "             2 usage or input error\n";

/* --format X, --format=X (the same for --header): the value, else NULL. */
static const char *flag_value(const char *flag, int argc, char **argv, int *i)
{
    const size_t n = strlen(flag);
    if (strncmp(argv[*i], flag, n) != 0)
        return NULL;
    if (argv[*i][n] == '=')
        return argv[*i] + n + 1;
    if (argv[*i][n] == '\0' && *i + 1 < argc)
        return argv[++*i];
    return NULL;
}

/* Takes the options every command shares out of its arguments: --quiet,
 * --format, --header.  1 when --version is among them, -1 on a bad value. */
static int take_global_flags(int *argc, char **argv)
{
    int version = 0, n = 1;
    for (int i = 1; i < *argc; ++i) {
        static const char *const valued[] = {"--format", "--header", "--figure-size"};
        for (int k = 0; k < 3; ++k)
            if (strcmp(argv[i], valued[k]) == 0 && i + 1 >= *argc) {
                cli_error("%s needs a value (see terratyre --help)", valued[k]);
                return -1;
            }
        const char *format = flag_value("--format", *argc, argv, &i);
        const char *header = format ? NULL : flag_value("--header", *argc, argv, &i);
        const char *size = format || header ? NULL : flag_value("--figure-size", *argc, argv, &i);
        if (format || header) {
            if (cli_set_table_format(format, header) != 0)
                return -1;
            continue;
        }
        if (size) {
            if (plot_set_figure_size(size) != 0)
                return -1;
            continue;
        }
        if (strcmp(argv[i], "--quiet") == 0 || strcmp(argv[i], "-q") == 0) {
            cli_set_quiet(1);
            continue;
        }
        version |= strcmp(argv[i], "--version") == 0;
        argv[n++] = argv[i];
    }
    *argc = n;
    argv[n] = NULL;
    return version;
}

int main(int argc, char **argv)
{
    int rc;
    if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
        strcmp(argv[1], "help") == 0) {
        fputs(usage, argc < 2 ? stderr : stdout);
        rc = argc < 2 ? EXIT_USAGE : EXIT_OK;
    } else if ((rc = take_global_flags(&argc, argv)) != 0) { /* --version, or a bad --format/--header */
        if (rc > 0)
            puts("terratyre " TERRATYRE_VERSION);
        rc = rc > 0 ? EXIT_OK : EXIT_USAGE;
    } else if (argc < 2) { /* only the shared options */
        fputs(usage, stderr);
        rc = EXIT_USAGE;
    } else {
        rc = cli_dispatch(argc - 1, argv + 1, 0);
    }
    /* data that never reached stdout (a full disk, a closed pipe) is an error */
    if ((fflush(stdout) != 0 || ferror(stdout)) && rc == EXIT_OK) { /* else said already */
        cli_error("writing to standard output failed: %s", strerror(errno));
        rc = EXIT_USAGE;
    }
    return rc;
}
