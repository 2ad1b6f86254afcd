/* The commented header of every table (run_header.c). */
#ifndef TT_CLI_RUN_HEADER_H
#define TT_CLI_RUN_HEADER_H

#include "cli.h"

/* The commented CSV header: tool, command, units, terrain, tyre, model. */
void cli_write_header(FILE *f, const cli *c, const char *what);

/* One-line description of a model's settings. */
void cli_model_summary(const tt_model *m, char *buf, size_t size);

/* One terrain as a '#' line: law, values (SI, phi in deg) and provenance. */
void cli_write_terrain(FILE *f, const tt_terrain_entry *e);

/* A scenario's settings as '#' lines: terrain, tyre, model, vehicle, torque, run. */
struct tt_scenario;
void cli_write_scenario(FILE *f, const struct tt_scenario *sc);

#endif
