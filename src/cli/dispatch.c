/* The command table: terratyre COMMAND ... to its function. */
#include <string.h>

#include "cli.h"
#include "read_files.h"

int cli_dispatch(int argc, char **argv, int dry_run)
{
    static const struct {
        const char *name;
        int (*run)(int, char **, int);
    } commands[] = {{"terrains", cmd_terrains},
                    {"contact", cmd_contact},
                    {"sinkage", cmd_sinkage},
                    {"sweep", cmd_sweep},
                    {"distribution", cmd_distribution},
                    {"simulate", cmd_simulate},
                    {"check", cmd_check},
                    {"fit", cmd_fit},
                    {"gradeability", cmd_gradeability},
                    {"multipass", cmd_multipass}};
    cli_inputs_clear();
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; ++i)
        if (strcmp(argv[0], commands[i].name) == 0)
            return commands[i].run(argc - 1, argv + 1, dry_run);
    cli_error("unknown command '%s' (commands: terrains, contact, sinkage, sweep, distribution, simulate, check, fit, gradeability, multipass)",
              argv[0]);
    return EXIT_USAGE;
}

