/* The rows read, finished for the fit: each target's sigma where the data
 * gives none, by the library's rule (tt_fit_fill_sigmas). */
#include "fit_data.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

int fit_data_finish(fit_data *d, const fit_data_request *req)
{
    tt_error err;
    if (tt_fit_fill_sigmas(d->rows, d->count, d->groups.count, req->sigma, d->sigma_origin, &err) != TT_OK) {
        cli_error("%s", err.message);
        return -1;
    }
    return 0;
}

void fit_data_free(fit_data *d)
{
    free(d->rows);
    free(d->row_file);
    fit_groups_free(&d->groups);
    memset(d, 0, sizeof *d);
}
