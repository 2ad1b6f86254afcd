/* Internal: integrators over a right-hand-side callback: the classical
 * RK4 step, the explicit Dormand-Prince 5(4) and the linearly implicit
 * ROS34PW2 with error control, and the adaptive driver that switches
 * between the last two when the problem turns stiff and back. */
#ifndef TT_CORE_ODE_H
#define TT_CORE_ODE_H

#include "terratyre/status.h"

#define TT_ODE_MAX_STATES 16

/* dy/dt at (t, y); a status < 0 (or TT_IMMOBILISED) stops the step. */
typedef tt_status (*tt_ode_rhs)(void *ctx, double t, const double *y, double *dy, tt_error *err);

/* After an accepted adaptive step: commit side state, judge the new state. */
typedef tt_status (*tt_ode_accept)(void *ctx, double t, const double *y, tt_error *err);

/* Evenly spaced output times inside an error-controlled run: after each
 * accepted step the methods hand fn the state at every due time up to the
 * step's end, from their continuous extension, so the output does not cut
 * the steps. */
typedef struct tt_ode_samples {
    double t0, every, end; /* t0 + k every for k = 1 .. K-1, then end (K: as many as fit) */
    long k, count;         /* the next k; K */
    int (*fn)(void *ctx, double t, const double *y); /* non-zero stops the run */
    void *ctx;
} tt_ode_samples;

/* The times of a sampling: K = ceil((end - t0) / every), the last at end. */
void tt_ode_samples_init(tt_ode_samples *s, double t0, double every, double end);

/* y at t0 + theta (t1 - t0) of the step being reported. */
typedef void (*tt_ode_interpolant)(const void *step, double theta, double *y);

/* Hands the due samples in (t0, t1] to s->fn, the one at t1 being y1;
 * returns 0 when fn asked to stop. */
int tt_ode_emit(tt_ode_samples *s, int n, double t0, double t1, const double *y1,
                tt_ode_interpolant at, const void *step);

/* The status of a run whose sample callback asked it to stop. */
tt_status tt_ode_stopped(double t, tt_error *err);

/* Work done, for the caller's report. */
typedef struct tt_ode_stats {
    long explicit_steps, implicit_steps, rejected, jacobians;
    long to_implicit, to_explicit; /* switches of the adaptive driver */
} tt_ode_stats;

typedef struct tt_ode_problem {
    int n;                 /* states, at most TT_ODE_MAX_STATES */
    tt_ode_rhs rhs;
    tt_ode_accept accept;  /* adaptive only */
    void *ctx;
    long *evaluations;     /* counted for every rhs call */
    long evaluation_limit; /* adaptive: stop with TT_NOT_CONVERGED at this many (0: none) */
    int stiff_lo, stiff_hi; /* the components the stiffness estimate reads */
    unsigned jacobian_columns; /* bit j: the rhs depends on y[j] (finite differences there) */
    int time_dependent;        /* 1: the rhs depends on t directly (f_t by differences) */
    tt_ode_stats *stats;       /* may be NULL */
    /* Terminal event g(y): an error-controlled step that takes g from <= 0
     * to > 0 is shortened to end just past the crossing (NULL: none). */
    double (*event)(void *ctx, const double *y);
    tt_ode_samples *samples; /* NULL: none */
    /* The longest error-controlled step from y [s] (NULL: none): error
     * control cannot see forcing that a step jumps over entirely. */
    double (*max_step)(void *ctx, const double *y);
} tt_ode_problem;

/* One step of length s of a method from the point it holds, into next;
 * 0 when a stage failed. */
typedef int (*tt_ode_step_fn)(void *method, double s, double *next);

/* For an accepted step of *step from y to next: when it crosses the
 * problem's event, *step and next become the first point found past the
 * crossing, within 1e-6 s of it (regula falsi, Illinois, on the step
 * length).  Returns 1 when it crossed. */
int tt_ode_locate_event(const tt_ode_problem *p, const double *y, double *step, double *next,
                        tt_ode_step_fn fn, void *method);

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
tt_status tt_ode_ros_advance(const tt_ode_problem *p, double *t, double *y, double t_end, double rtol,
                             double atol, double *h, int watch, int *switched, tt_error *err);

/* A finite-difference Jacobian: one rhs call per column the problem
 * marks, and one for df/dt when it is time-dependent. */
typedef struct tt_ode_jacobian {
    double J[TT_ODE_MAX_STATES][TT_ODE_MAX_STATES];
    double ft[TT_ODE_MAX_STATES]; /* df/dt */
    int age;                      /* accepted steps since it was made; -1: none */
    double radius;                /* spectral radius (power iteration) */
} tt_ode_jacobian;

/* The Jacobian at (t, y), where the rhs is f0. */
tt_status tt_ode_jacobian_at(const tt_ode_problem *p, double t, const double *y, const double *f0,
                             tt_ode_jacobian *jac, tt_error *err);

/* The spectral radius of the finite-difference Jacobian at (t, y), where
 * the rhs is f0 (power iteration). */
tt_status tt_ode_jacobian_radius(const tt_ode_problem *p, double t, const double *y, const double *f0,
                                 double *radius, tt_error *err);

/* The adaptive default: Dormand-Prince while the problem is not stiff,
 * ROS34PW2 while it is; *stiff carries the regime between calls. */
tt_status tt_ode_auto_advance(const tt_ode_problem *p, double *t, double *y, double t_end, double rtol,
                              double atol, double *h, int *stiff, tt_error *err);

/* The scaled RMS norm of an error vector against y and next. */
double tt_ode_error_norm(int n, const double *e, const double *y, const double *next, double rtol,
                         double atol);

/* 1 (and the message) when the problem's evaluation limit is reached. */
int tt_ode_budget_spent(const tt_ode_problem *p, double t, tt_error *err);

/* The step to try from y: h, no longer than the problem's max_step. */
double tt_ode_capped_step(const tt_ode_problem *p, const double *y, double h);

/* One counted rhs call. */
tt_status tt_ode_eval(const tt_ode_problem *p, double t, const double *y, double *dy, tt_error *err);

#endif
