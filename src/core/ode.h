/* Internal: explicit integrators over a right-hand-side callback. */
#ifndef TT_CORE_ODE_H
#define TT_CORE_ODE_H

#include "terratyre/status.h"

#define TT_ODE_MAX_STATES 16

/* dy/dt at (t, y); a status < 0 (or TT_IMMOBILISED) stops the step. */
typedef tt_status (*tt_ode_rhs)(void *ctx, double t, const double *y, double *dy, tt_error *err);

/* After an accepted adaptive step: commit side state, judge the new state. */
typedef tt_status (*tt_ode_accept)(void *ctx, double t, const double *y, tt_error *err);

typedef struct tt_ode_problem {
    int n;                 /* states, at most TT_ODE_MAX_STATES */
    tt_ode_rhs rhs;
    tt_ode_accept accept;  /* adaptive only */
    void *ctx;
    long *evaluations;     /* counted for every rhs call */
    long evaluation_limit; /* adaptive: stop with TT_NOT_CONVERGED at this many (0: none) */
    int stiff_lo, stiff_hi; /* the components the stiffness estimate reads */
} tt_ode_problem;

/* One classical Runge-Kutta 4 step of dt from (t, y) into next; *h_lambda
 * = dt x the stiffness estimate |k3 - k2| / |y3 - y2| over the components
 * [stiff_lo, stiff_hi].  Returns the first failing rhs status. */
tt_status tt_ode_rk4_step(const tt_ode_problem *p, double t, const double *y, double dt, double *next,
                          double *h_lambda, tt_error *err);

/* Dormand-Prince 5(4) with error control from (*t, y) to t_end; *h is the
 * step to try and is updated.  A step that collapses below 1e-12 t ends
 * with TT_IMMOBILISED (its stages left the domain) or TT_ERR_NONFINITE. */
tt_status tt_ode_dp5_advance(const tt_ode_problem *p, double *t, double *y, double t_end, double rtol,
                             double atol, double *h, tt_error *err);

#endif
