/* Internal: the [torque] section's values and the torque series
 * (torque_series.c; the series readers are public in terratyre/scenario.h). */
#ifndef TT_IO_TORQUE_SERIES_H
#define TT_IO_TORQUE_SERIES_H

#include "terratyre/scenario.h"

/* The [torque] keys: value, rate, limit, target_slip, kp, ki (the first's
 * range bounds a series' torques too). */
const tt_param_info *tt_scenario_torque_params(size_t *count);
/* Frees the torque series of sc (the rest of sc stays). */
void tt_scenario_free_series(tt_scenario *sc);

#endif
