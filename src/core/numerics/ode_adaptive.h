/* Internal: the adaptive driver that switches between Dormand-Prince and
 * ROS34PW2 when the problem turns stiff and back (ode_adaptive.c). */
#ifndef TT_CORE_ODE_ADAPTIVE_H
#define TT_CORE_ODE_ADAPTIVE_H

#include "numerics/ode_common.h"

/* The adaptive default: Dormand-Prince while the problem is not stiff,
 * ROS34PW2 while it is; *stiff carries the regime between calls. */
tt_status tt_ode_auto_advance(const tt_ode_problem *p, double *t, double *y, double t_end, double rtol,
                              double atol, double *h, int *stiff, tt_error *err);

#endif
