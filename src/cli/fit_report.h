/* terratyre fit: the run and what it gives back (report, record,
 * residual table, figure). */
#ifndef TT_CLI_FIT_REPORT_H
#define TT_CLI_FIT_REPORT_H

#include "fit_options.h"

/* Fits, reports on stdout (stderr when the record goes to stdout), writes
 * -o, --residuals and --plot.  Returns the exit status. */
int fit_report_run(const fit_options *o, const cli *c, const tt_fit_problem *problem);

#endif
