/* terratyre fit: the RMSE lines of the report, and leave-one-slip-angle-out
 * cross-validation (fit_rmse.c). */
#ifndef TT_CLI_FIT_RMSE_H
#define TT_CLI_FIT_RMSE_H

#include <stdio.h>

#include "terratyre/fit.h"

/* "what  DP 1.2 N  sinkage 0.003 m ..." for the targets used. */
void print_rmse(FILE *f, const char *what, const double *rmse, const int *used);

/* Leave-one-slip-angle-out: cv gets each row's prediction from the refit
 * without its angle (row_count x TT_TARGET_COUNT); the RMSE overall and by
 * left-out angle to rep.  -1 (said). */
int fit_cross_validate_by_angle(FILE *rep, const tt_fit_problem *problem, const tt_fit_result *res, double *cv);

#endif
