/* terratyre fit: the fitted terrain as a record. */
#ifndef TT_CLI_FIT_RECORD_H
#define TT_CLI_FIT_RECORD_H

#include "fit_options.h"

/* The fitted terrain as a terrain-file record (fit_record.c). */
void fit_record_write(FILE *f, const fit_options *o, const cli *c, const tt_fit_problem *problem,
                      const tt_fit_result *result);

#endif
