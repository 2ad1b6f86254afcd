/* Resampling a fit: the bootstrap over rows and leave-one-group-out
 * cross-validation (terratyre/fit.h). */
#include "terratyre/fit.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "base/error.h"
#include "fit/fit_setup.h"
#include "numerics/random_stream.h"

tt_status tt_fit_bootstrap(const tt_fit_problem *problem, const tt_fit_result *fit, int samples,
                           double std_error[TT_FIT_MAX_PARAMS], int *failed, tt_error *err)
{
    if (samples < 2 || samples > 100000) {
        tt_error_set(err, "%d bootstrap samples; between 2 and 100000 are allowed", samples);
        return TT_ERR_INVALID;
    }
    const int count = (int)problem->row_count, n = problem->param_count;
    int *rows = malloc(sizeof(int) * (size_t)(count > 0 ? count : 1));
    if (!rows) {
        tt_error_set(err, "out of memory");
        return TT_ERR_CAPACITY;
    }
    uint64_t rng = problem->seed ^ 0x5DEECE66Dull;
    double sum[P_MAX] = {0}, sum2[P_MAX] = {0};
    int good = 0;
    *failed = 0;
    tt_status st = TT_OK;
    for (int b = 0; b < samples; ++b) {
        for (int i = 0; i < count; ++i)
            rows[i] = (int)(tt_random_uniform(&rng) * count) % count;
        tt_fit_result one;
        tt_error e;
        const tt_status s = tt_fit_subset(problem, rows, count, fit->value, 1, &rng, &one, &e);
        if (s == TT_ERR_INVALID && good == 0 && b == 0) { /* the problem itself is wrong */
            tt_error_set(err, "%s", e.message);
            st = s;
            break;
        }
        if (s != TT_OK) { /* a resample that cannot identify the parameters */
            ++*failed;
            continue;
        }
        ++good;
        for (int j = 0; j < n; ++j) {
            sum[j] += one.value[j];
            sum2[j] += one.value[j] * one.value[j];
        }
    }
    free(rows);
    if (st != TT_OK)
        return st;
    if (good < 2) {
        tt_error_set(err, "only %d of %d bootstrap refits converged", good, samples);
        return TT_ERR_DOMAIN;
    }
    for (int j = 0; j < n; ++j) {
        const double mean = sum[j] / good;
        std_error[j] = sqrt(fmax(sum2[j] / good - mean * mean, 0.0) * good / (good - 1.0));
    }
    return TT_OK;
}

tt_status tt_fit_cross_validate(const tt_fit_problem *problem, const tt_fit_result *fit,
                                double *prediction, double rmse[TT_TARGET_COUNT], int *unpredicted,
                                tt_error *err)
{
    *unpredicted = 0;
    const size_t count = problem->row_count;
    int *rows = malloc(sizeof(int) * (count ? count : 1));
    unsigned char *done = calloc(count ? count : 1, 1);
    if (!rows || !done) {
        free(rows);
        free(done);
        tt_error_set(err, "out of memory");
        return TT_ERR_CAPACITY;
    }
    double sum[TT_TARGET_COUNT] = {0};
    int hits[TT_TARGET_COUNT] = {0};
    tt_status st = TT_OK;
    for (size_t g = 0; g < count && st == TT_OK; ++g) {
        if (done[g])
            continue;
        const int group = problem->rows[g].group;
        int kept = 0;
        for (size_t i = 0; i < count; ++i) {
            if (problem->rows[i].group == group)
                done[i] = 1;
            else
                rows[kept++] = (int)i;
        }
        tt_fit_result one;
        uint64_t rng = problem->seed;
        st = kept > 0 ? tt_fit_subset(problem, rows, kept, fit->value, 1, &rng, &one, err) : TT_ERR_INVALID;
        if (kept == 0)
            tt_error_set(err, "cross-validation needs at least two groups (conditions); every row is in "
                              "group %d",
                         group);
        if (st == TT_NOT_CONVERGED)
            st = TT_OK; /* the best point still predicts */
        for (size_t i = 0; i < count && st == TT_OK; ++i) {
            if (problem->rows[i].group != group)
                continue;
            double pred[TT_TARGET_COUNT];
            if (tt_fit_predict(problem, &one.soil, &problem->rows[i], pred, NULL) != TT_OK) {
                ++*unpredicted;
                for (int t = 0; t < TT_TARGET_COUNT; ++t)
                    pred[t] = NAN;
            }
            for (int t = 0; t < TT_TARGET_COUNT; ++t) {
                const double v = isnan(problem->rows[i].measured[t]) ? NAN : pred[t];
                prediction[i * TT_TARGET_COUNT + t] = v;
                if (!isnan(v)) {
                    sum[t] += (v - problem->rows[i].measured[t]) * (v - problem->rows[i].measured[t]);
                    ++hits[t];
                }
            }
        }
    }
    free(rows);
    free(done);
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        rmse[t] = hits[t] ? sqrt(sum[t] / hits[t]) : 0.0;
    return st;
}
