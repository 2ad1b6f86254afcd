/* Internal: bounded nonlinear least squares by Levenberg-Marquardt (More
 * 1978 scaling, an active set at the bounds, forward-difference Jacobian),
 * with the robust losses by iteratively reweighted least squares. */
#ifndef TT_CORE_LEAST_SQUARES_H
#define TT_CORE_LEAST_SQUARES_H

#include "numerics/symmetric_matrix.h"

/* Largest number of parameters. */
#define TT_LS_MAX_PARAMS TT_SYM_MAX

/* The loss on the residuals (rho of r at scale s). */
typedef enum tt_ls_loss {
    TT_LS_LINEAR,  /* r^2 */
    TT_LS_HUBER,   /* r^2 within s, linear beyond */
    TT_LS_SOFT_L1, /* 2 s^2 (sqrt(1 + (r/s)^2) - 1) */
    TT_LS_CAUCHY   /* s^2 log(1 + (r/s)^2) */
} tt_ls_loss;

/* Residuals at x into r; 0, or -1 when the model cannot be evaluated
 * there (the step is then rejected). */
typedef int (*tt_ls_residuals)(void *ctx, const double *x, double *r);

typedef struct tt_ls_problem {
    int n;                 /* parameters, <= TT_LS_MAX_PARAMS */
    int m;                 /* residuals */
    const double *lo, *hi; /* closed bounds the iterates keep to (+-INFINITY: none) */
    const double *typical; /* magnitudes for the difference steps, > 0 */
    tt_ls_residuals f;
    void *ctx;
    int max_iterations;
    tt_ls_loss loss;
    double loss_scale;
} tt_ls_problem;

typedef struct tt_ls_state {
    double x[TT_LS_MAX_PARAMS];
    double cost;       /* the loss at x: sum rho(r_i) (r^2 for the linear loss) */
    double chi2;       /* sum r_i^2 at x */
    double *r;         /* m residuals at x (owned by the caller, m entries) */
    double *weight;    /* m IRLS weights at x (1 for the linear loss) */
    int iterations;
    long evaluations;  /* residual vectors computed */
    int converged;
    char message[224];
} tt_ls_state;

/* Minimises from x0 (moved inside the bounds).  r and weight of out must
 * hold m doubles.  -1 if x0 itself cannot be evaluated. */
int tt_ls_solve(const tt_ls_problem *p, const double *x0, tt_ls_state *out);

/* Forward-difference Jacobian (m x n, row-major) of the weighted residuals
 * sqrt(w) r at x, where f(x) = r is known.  -1 if a column cannot be
 * evaluated on either side. */
int tt_ls_jacobian(const tt_ls_problem *p, const double *x, const double *r, const double *weight,
                   double *jacobian, long *evaluations);

#endif
