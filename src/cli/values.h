/* Option values: strict numbers, lists, choices, the rut (values.c). */
#ifndef TT_CLI_VALUES_H
#define TT_CLI_VALUES_H

#include "terratyre/choice.h"
#include "terratyre/contact.h"
#include "terratyre/terrain_library.h"

/* v must name a value of choice id: *out gets it, or the names are said. */
int cli_choice(const char *option, const char *v, tt_choice_id id, int *out);

/* Strict number from an option value; prints the error. */
int cli_number(const char *option, const char *text, double lo, double hi, double *out);

/* Comma-separated numbers ("100,500,1e3"); returns the count or -1. */
int cli_number_list(const char *option, const char *text, double lo, double hi, double *out,
                    int max);

/* --rut ZU,PU: a soil a wheel has passed over (terratyre/contact.h). */
#define CLI_RUT_HELP                                                                          \
    "a rutted soil: loaded to depth ZU [m] below the original surface at pressure PU\n"    \
    "[Pa] by a wheel before (terratyre multipass gives both), reloading along Wong's line"
int cli_rut(const char *text, tt_terrain_state *state);

/* The command line and its files give angles in degrees: a terrain whose
 * phi is below 1.6 deg (a value given in radians?) is warned of on stderr. */
void cli_warn_angle_units(const tt_terrain_entry *e);

/* Each comma-separated item of list (or list whole when !split), in turn,
 * to fn; an empty item is an error.  0, or -1 (said). */
int cli_for_each_item(const char *option, const char *list, int split, int (*fn)(void *, const char *),
                      void *ctx);

#endif
