/* Internal: the applied torque of the quarter car's torque input
 * (constant, ramp, series, slip-limiting PI controller). */
#ifndef TT_CORE_TORQUE_INPUT_H
#define TT_CORE_TORQUE_INPUT_H

#include "terratyre/quarter_car.h"

tt_status tt_torque_validate(const tt_torque_input *in, tt_error *err);

/* The controller's torque before clamping [N m], from the integral of the
 * slip error [s] and the slip [-]. */
double tt_torque_demand(const tt_torque_input *in, double slip_integral, double slip);

/* The longest step [s] from t [s] that samples a torque series: a quarter
 * of its shortest segment near t while the series runs, no further than
 * that past its start before; INFINITY for the other kinds. */
double tt_torque_step_limit(const tt_torque_input *in, double t);

/* The applied torque at time t [s] [N m]. */
double tt_torque_value(const tt_torque_input *in, double t, double slip_integral, double slip);

#endif
