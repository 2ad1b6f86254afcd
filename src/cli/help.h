/* The --help text of the options every model command shares, made from
 * the choice and parameter tables so that names and defaults are the
 * library's own. */
#ifndef TT_CLI_HELP_H
#define TT_CLI_HELP_H

#include <stdio.h>

/* Where a command's usage text takes the shared block. */
#define CLI_COMMON_HELP "\001"

/* The usage text, with the shared block generated at CLI_COMMON_HELP. */
void cli_print_usage(FILE *f, const char *usage);

#endif
