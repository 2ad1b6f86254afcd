/* The single-track vehicle's run of terratyre simulate. */
#ifndef TT_CLI_SIMULATE_SINGLE_TRACK_H
#define TT_CLI_SIMULATE_SINGLE_TRACK_H

#include "terratyre/scenario.h"

/* Runs sc's [single_track] vehicle, writes its rows to output (NULL:
 * stdout) and its figure to plot_path (NULL: none); the exit status. */
int cli_simulate_single_track(const tt_scenario *sc, const char *output, const char *plot_path);

#endif
