/* Internal: a fit problem resolved for the optimiser: the parameters'
 * descriptions and bounds, the rows in use and the residual layout. */
#ifndef TT_CORE_FIT_SETUP_H
#define TT_CORE_FIT_SETUP_H

#include "terratyre/fit.h"

#include <stdint.h>

#include "numerics/least_squares.h"

#define P_MAX TT_FIT_MAX_PARAMS

/* The problem resolved: parameter descriptions, bounds, residual layout. */
typedef struct fit_setup {
    const tt_fit_problem *problem;
    const tt_param_info *info[P_MAX];
    double lo[P_MAX], hi[P_MAX], typical[P_MAX], x0[P_MAX];
    const int *rows;   /* indices of the rows in use (repeats allowed) */
    int row_count;
    int *pair_row;     /* residual k: row rows[pair_row[k]] ... */
    int *pair_target;  /* ... and its target */
    int m;
} fit_setup;

/* Checks the problem (parameters, bounds, rows, tyre, model) into s. */
tt_status tt_fit_setup(const tt_fit_problem *p, fit_setup *s, tt_error *err);

/* The residual layout of the rows in use (indices, repeats allowed); -1
 * out of memory.  tt_fit_release frees it. */
int tt_fit_layout(fit_setup *s, const int *rows, int row_count);
void tt_fit_release(fit_setup *s);

/* The start's terrain with the values x. */
void tt_fit_apply(const fit_setup *s, const double *x, tt_terrain *soil);

/* The least-squares problem of the rows in use. */
tt_ls_problem tt_fit_ls_problem(const fit_setup *s);

/* Fits the rows in use from x0 (NULL: the start) and starts - 1 scattered
 * points (fit.c). */
tt_status tt_fit_subset(const tt_fit_problem *problem, const int *rows, int row_count, const double *x0,
                        int starts, uint64_t *rng, tt_fit_result *out, tt_error *err);

#endif
