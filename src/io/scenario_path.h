/* Internal: a scenario's [path] section (scenario_path.c). */
#ifndef TT_IO_SCENARIO_PATH_H
#define TT_IO_SCENARIO_PATH_H

#include "terratyre/config_file.h"
#include "terratyre/scenario.h"

/* Reads [path] into sc: slope, profile (a shape, or file = "x,height CSV"
 * relative to base_dir), interpolation, soils and soil_starts. */
tt_status tt_scenario_read_path(const tt_config *config, tt_config_table *table, tt_scenario *sc,
                                const char *base_dir, tt_error *err);
#endif
