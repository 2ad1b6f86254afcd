/* Internal: the explicit integrators: the classical RK4 step and
 * Dormand-Prince 5(4) with error control (ode.c). */
#ifndef TT_CORE_ODE_H
#define TT_CORE_ODE_H

#include "numerics/ode_common.h"

/* One classical Runge-Kutta 4 step of dt from (t, y) into next; *h_lambda
 * = dt x the stiffness estimate |k3 - k2| / |y3 - y2| over the components
 * [stiff_lo, stiff_hi].  Returns the first failing rhs status. */
tt_status tt_ode_rk4_step(const tt_ode_problem *p, double t, const double *y, double dt, double *next,
                          double *h_lambda, tt_error *err);

/* Error-controlled methods from (*t, y) to t_end under rtol, atol; *h is
 * the step to try and is updated.  A step that collapses below 1e-12 t
 * ends with TT_IMMOBILISED (its stages left the domain) or
 * TT_ERR_NONFINITE.  With watch set, a method also returns TT_OK early,
 * *switched = 1, when the problem leaves its regime: Dormand-Prince when
 * its stages show h lambda beyond its stability boundary for 15 accepted
 * steps (Hairer's test), or every 100 accepted steps when its step times
 * the Jacobian's spectral radius is at that boundary (Hairer's test misses
 * a stiff component whose error is held small at tight tolerances);
 * ROS34PW2 when its steps would be stable for Dormand-Prince for 15
 * accepted steps. */
tt_status tt_ode_dp5_advance(const tt_ode_problem *p, double *t, double *y, double t_end, double rtol,
                             double atol, double *h, int watch, int *switched, tt_error *err);

#endif
