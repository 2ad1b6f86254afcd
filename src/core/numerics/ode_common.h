/* Internal: what the integrators share: the problem over a right-hand-side
 * callback, sampled output, event location, the finite-difference
 * Jacobian, the error norm and the counted rhs call (ode_common.c).  The
 * methods: ode.h (RK4, Dormand-Prince), rosenbrock.h, ode_adaptive.h. */
#ifndef TT_CORE_ODE_COMMON_H
#define TT_CORE_ODE_COMMON_H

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
    /* The longest error-controlled step from (t, y) [s] (NULL: none):
     * error control cannot see forcing that a step jumps over entirely. */
    double (*max_step)(void *ctx, double t, const double *y);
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

/* The scaled RMS norm of an error vector against y and next. */
double tt_ode_error_norm(int n, const double *e, const double *y, const double *next, double rtol,
                         double atol);

/* 1 (and the message) when the problem's evaluation limit is reached. */
int tt_ode_budget_spent(const tt_ode_problem *p, double t, tt_error *err);

/* The step to try from (t, y): h, no longer than the problem's max_step. */
double tt_ode_capped_step(const tt_ode_problem *p, double t, const double *y, double h);

/* One counted rhs call. */
tt_status tt_ode_eval(const tt_ode_problem *p, double t, const double *y, double *dy, tt_error *err);

#endif
