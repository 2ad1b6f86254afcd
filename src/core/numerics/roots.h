/* Internal: a bracketed, safeguarded scalar root finder and minimiser (Brent 1973). */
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

typedef struct tt_min_result {
    double x;        /* the smallest f found */
    double fx;       /* f at x (not finite when f failed: the search stopped there) */
    int evaluations; /* calls of f */
    int converged;   /* 1 when x is known to within xtol */
} tt_min_result;

/* Minimum of f in [a, b] (Brent 1973: parabolic steps, golden section when
 * they do not shrink), to xtol in x.  Stops at the first non-finite f. */
tt_min_result tt_min_brent(tt_root_fn f, void *ctx, double a, double b, double xtol, int max_evals);

/* 1 when a and b have strictly opposite signs (a zero is neither). */
static inline int tt_sign_change(double a, double b)
{
    return (a > 0.0 && b < 0.0) || (a < 0.0 && b > 0.0);
}

#endif
