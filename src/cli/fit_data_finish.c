/* The rows read, finished for the fit: each target's sigma from the
 * repeats' pooled scatter where the data gives none (fit_data.h). */
#include "fit_data.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* The pooled standard deviation of target t within groups of repeats;
 * NaN when no group has two rows. */
static double pooled_scatter(const fit_data *d, int t, int *repeats, int *failed)
{
    /* one pass over the rows into each group's sums (in row order, as the
     * group-by-group loop added them) */
    double *sum = calloc((size_t)d->groups.count + 1, 2 * sizeof(double));
    int *n = calloc((size_t)d->groups.count + 1, sizeof(int));
    *repeats = 0;
    *failed = !sum || !n;
    double ss = 0.0;
    int dof = 0;
    for (size_t i = 0; !*failed && i < d->count; ++i)
        if (!isnan(d->rows[i].measured[t])) {
            const int g = d->rows[i].group;
            sum[2 * g] += d->rows[i].measured[t];
            sum[2 * g + 1] += d->rows[i].measured[t] * d->rows[i].measured[t];
            ++n[g];
        }
    for (int g = 0; !*failed && g < d->groups.count; ++g)
        if (n[g] >= 2) {
            ss += fmax(sum[2 * g + 1] - sum[2 * g] * sum[2 * g] / n[g], 0.0);
            dof += n[g] - 1;
            ++*repeats;
        }
    free(sum);
    free(n);
    return dof > 0 && ss > 0.0 ? sqrt(ss / dof) : NAN;
}

int fit_data_finish(fit_data *d, const fit_data_request *req)
{
    int used = 0;
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        used += d->target_used[t];
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        if (!d->target_used[t])
            continue;
        int missing = 0;
        for (size_t i = 0; i < d->count; ++i)
            missing += !isnan(d->rows[i].measured[t]) && isnan(d->rows[i].sigma[t]);
        const char *name = tt_fit_target_name((tt_fit_target)t);
        double sigma = NAN;
        int repeats = 0;
        if (!isnan(req->sigma[t])) { /* asked for: over any _std column */
            sigma = req->sigma[t];
            snprintf(d->sigma_origin[t], sizeof d->sigma_origin[t], "--sigma %s=%g", name, sigma);
            for (size_t i = 0; i < d->count; ++i)
                if (!isnan(d->rows[i].measured[t]))
                    d->rows[i].sigma[t] = sigma;
            continue;
        }
        if (missing == 0) {
            snprintf(d->sigma_origin[t], sizeof d->sigma_origin[t], "the %s_std column", name);
            continue;
        }
        int failed;
        sigma = pooled_scatter(d, t, &repeats, &failed);
        if (failed) {
            cli_error("out of memory for the scatter of %d conditions", d->groups.count);
            return -1;
        }
        if (!isnan(sigma)) {
            snprintf(d->sigma_origin[t], sizeof d->sigma_origin[t],
                     "the scatter of repeats, %.4g (%d repeated conditions)", sigma, repeats);
        } else if (used == 1) {
            sigma = 1.0;
            snprintf(d->sigma_origin[t], sizeof d->sigma_origin[t], "unit weights");
        } else {
            cli_error("%s has no %s_std column, no --sigma %s=VALUE and no repeated conditions to estimate "
                      "its scatter from: with several targets each needs a standard deviation",
                      name, name, name);
            return -1;
        }
        for (size_t i = 0; i < d->count; ++i)
            if (!isnan(d->rows[i].measured[t]) && isnan(d->rows[i].sigma[t]))
                d->rows[i].sigma[t] = sigma;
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
