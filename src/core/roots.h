/* Internal: a bracketed, safeguarded scalar root finder (Brent 1973). */
#ifndef TT_CORE_ROOTS_H
#define TT_CORE_ROOTS_H

typedef double (*tt_root_fn)(double x, void *ctx);

typedef struct tt_root_result {
    double x;        /* best estimate of the root */
    double fx;       /* f at x */
    int evaluations; /* calls of f made by the solver */
    int converged;   /* 1 when the bracket shrank below xtol or |f| <= ftol */
} tt_root_result;

/* Root of f in [a, b] given fa = f(a), fb = f(b) of opposite signs (or one
 * of them zero).  Stops when the bracket is narrower than xtol, |f| <= ftol,
 * or after max_evals evaluations. */
tt_root_result tt_root_brent(tt_root_fn f, void *ctx, double a, double b, double fa, double fb,
                             double xtol, double ftol, int max_evals);

#endif
