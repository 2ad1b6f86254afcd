/* Internal: the linearly implicit ROS34PW2 with error control
 * (rosenbrock.c); its arguments and early return as tt_ode_dp5_advance's
 * (numerics/ode.h). */
#ifndef TT_CORE_ROSENBROCK_H
#define TT_CORE_ROSENBROCK_H

#include "numerics/ode_common.h"

tt_status tt_ode_ros_advance(const tt_ode_problem *p, double *t, double *y, double t_end, double rtol,
                             double atol, double *h, int watch, int *switched, tt_error *err);

#endif
