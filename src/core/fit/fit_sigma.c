/* Each target's sigma where the rows give none (tt_fit_fill_sigmas): the
 * one rule of `terratyre fit` and terratyre.fit. */
#include "terratyre/fit.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "base/error.h"

/* The pooled standard deviation of target t within groups of repeats
 * (groups numbered 0 .. group_count - 1); NaN when no group has two
 * rows.  -1 in *failed when out of memory. */
static double pooled_scatter(const tt_fit_row *rows, size_t count, int group_count, int t, int *repeats,
                             int *failed)
{
    double *sum = calloc((size_t)group_count + 1, 2 * sizeof(double));
    int *n = calloc((size_t)group_count + 1, sizeof(int));
    *repeats = 0;
    *failed = !sum || !n;
    double ss = 0.0;
    int dof = 0;
    for (size_t i = 0; !*failed && i < count; ++i)
        if (!isnan(rows[i].measured[t]) && rows[i].group >= 0 && rows[i].group < group_count) {
            const int g = rows[i].group;
            sum[2 * g] += rows[i].measured[t];
            sum[2 * g + 1] += rows[i].measured[t] * rows[i].measured[t];
            ++n[g];
        }
    for (int g = 0; !*failed && g < group_count; ++g)
        if (n[g] >= 2) {
            ss += fmax(sum[2 * g + 1] - sum[2 * g] * sum[2 * g] / n[g], 0.0);
            dof += n[g] - 1;
            ++*repeats;
        }
    free(sum);
    free(n);
    return dof > 0 && ss > 0.0 ? sqrt(ss / dof) : NAN;
}

tt_status tt_fit_fill_sigmas(tt_fit_row *rows, size_t count, int group_count, const double asked[TT_TARGET_COUNT],
                             char origin[TT_TARGET_COUNT][96], tt_error *err)
{
    int used[TT_TARGET_COUNT] = {0}, targets = 0;
    for (size_t i = 0; i < count; ++i)
        for (int t = 0; t < TT_TARGET_COUNT; ++t)
            used[t] |= !isnan(rows[i].measured[t]);
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        targets += used[t];
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        origin[t][0] = '\0';
        if (!used[t])
            continue;
        const char *name = tt_fit_target_name((tt_fit_target)t);
        double sigma = asked ? asked[t] : NAN;
        int missing = 0, repeats = 0, failed = 0;
        for (size_t i = 0; i < count; ++i)
            missing += !isnan(rows[i].measured[t]) && isnan(rows[i].sigma[t]);
        if (!isnan(sigma)) { /* asked for: over any _std column */
            snprintf(origin[t], 96, "sigma %s=%g as asked", name, sigma);
            missing = (int)count;
        } else if (missing == 0) {
            snprintf(origin[t], 96, "the %s_std column", name);
            continue;
        } else if (!isnan(sigma = pooled_scatter(rows, count, group_count, t, &repeats, &failed))) {
            snprintf(origin[t], 96, "the scatter of repeats, %.4g (%d repeated conditions)", sigma, repeats);
        } else if (failed) {
            tt_error_set(err, "out of memory for the scatter of %d conditions", group_count);
            return TT_ERR_CAPACITY;
        } else if (targets == 1) {
            sigma = 1.0;
            snprintf(origin[t], 96, "unit weights");
        } else {
            tt_error_set(err, "%s has no %s_std column, no sigma given for it and no repeated conditions to "
                              "estimate its scatter from: with several targets each needs a standard deviation "
                              "(their units differ)",
                         name, name);
            return TT_ERR_INVALID;
        }
        for (size_t i = 0; i < count; ++i)
            if (!isnan(rows[i].measured[t]) && (missing == (int)count || isnan(rows[i].sigma[t])))
                rows[i].sigma[t] = sigma;
    }
    return TT_OK;
}
