/* terratyre fit: the RMSE lines of the report; --cross-validate-by
 * slip_angle: leave one slip angle out
 * (rows within 2.5 deg of an angle's first row are that angle: measured
 * angles scatter about the commanded one), refit on the others, and report
 * the RMSE of each left-out angle. */
#include "fit_rmse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

enum { MAX_ANGLES = 64 };

void print_rmse(FILE *f, const char *what, const double *rmse, const int *used)
{
    fprintf(f, "%s", what);
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        if (used[t]) {
            static const char *const unit[TT_TARGET_COUNT] = {"N", "N m", "m", "N", "Pa", "Pa", "N"};
            fprintf(f, "  %s %.4g %s", tt_fit_target_name((tt_fit_target)t), rmse[t], unit[t]);
        }
    fprintf(f, "\n");
}

int fit_cross_validate_by_angle(FILE *rep, const tt_fit_problem *problem, const tt_fit_result *res, double *cv)
{
    tt_fit_row *rows = malloc(sizeof *rows * problem->row_count);
    if (!rows) {
        cli_error("cross-validation: out of memory");
        return -1;
    }
    double angle[MAX_ANGLES], angle_sum[MAX_ANGLES] = {0};
    int count = 0, members[MAX_ANGLES] = {0};
    for (size_t i = 0; i < problem->row_count; ++i) {
        rows[i] = problem->rows[i];
        const double deg = rows[i].slip_angle * 180.0 / M_PI;
        int k = 0;
        while (k < count && !(fabs(angle[k] - deg) <= 2.5))
            ++k;
        if (k == count) {
            if (count == MAX_ANGLES) {
                free(rows);
                cli_error("--cross-validate-by slip_angle: more than %d slip angles", MAX_ANGLES);
                return -1;
            }
            angle[count++] = deg;
        }
        rows[i].group = k;
        angle_sum[k] += deg;
        ++members[k];
    }
    tt_fit_problem by_angle = *problem;
    by_angle.rows = rows;
    double rmse[TT_TARGET_COUNT];
    int unpredicted = 0;
    tt_error err;
    const tt_status st = tt_fit_cross_validate(&by_angle, res, cv, rmse, &unpredicted, &err);
    if (st != TT_OK) {
        free(rows);
        cli_error("cross-validation by slip angle: %s", err.message);
        return -1;
    }
    char what[96];
    snprintf(what, sizeof what, "RMSE leaving each of %d slip angles out:", count);
    print_rmse(rep, what, rmse, res->target_rows);
    for (int k = 0; k < count; ++k) {
        double sum[TT_TARGET_COUNT] = {0};
        int n[TT_TARGET_COUNT] = {0};
        for (size_t i = 0; i < problem->row_count; ++i)
            for (int t = 0; t < TT_TARGET_COUNT; ++t) {
                const double d = cv[i * TT_TARGET_COUNT + t] - rows[i].measured[t];
                if (rows[i].group == k && isfinite(d)) {
                    sum[t] += d * d;
                    ++n[t];
                }
            }
        double by[TT_TARGET_COUNT];
        int used[TT_TARGET_COUNT];
        for (int t = 0; t < TT_TARGET_COUNT; ++t) {
            used[t] = n[t] > 0;
            by[t] = n[t] ? sqrt(sum[t] / n[t]) : NAN;
        }
        const double mean = angle_sum[k] / members[k];
        snprintf(what, sizeof what, "  left out %5.1f deg (%3d rows):", fabs(mean) < 0.05 ? 0.0 : mean, members[k]);
        print_rmse(rep, what, by, used);
    }
    if (unpredicted)
        fprintf(rep, "  (%d left-out rows not predicted: the refit without them immobilises the wheel there)\n",
                unpredicted);
    free(rows);
    return 0;
}
