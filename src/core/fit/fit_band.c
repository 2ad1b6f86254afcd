/* The uncertainty of a prediction from the covariance of fitted terrain
 * values: linearised (delta method) or by sampling (terratyre/fit.h). */
#include "terratyre/fit.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "numerics/random_stream.h"
#include "numerics/symmetric_matrix.h"

#define P_MAX TT_FIT_MAX_PARAMS

static int compare(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The p-quantile of sorted values, linear between order statistics. */
static double quantile(const double *v, int n, double p)
{
    const double h = (n - 1) * p;
    const int i = (int)floor(h);
    return i + 1 < n ? v[i] + (h - i) * (v[i + 1] - v[i]) : v[n - 1];
}

typedef struct band_setup {
    tt_fit_problem problem; /* soil, tyre and model for tt_fit_predict */
    const tt_param_info *info[P_MAX];
    int count;
} band_setup;

static tt_status predict_at(const band_setup *b, const double *x, const tt_fit_row *row,
                            double pred[TT_TARGET_COUNT])
{
    tt_terrain soil = b->problem.start;
    for (int j = 0; j < b->count; ++j)
        tt_param_set(b->info[j], &soil, x[j]);
    if (tt_terrain_validate(&soil, NULL) != TT_OK)
        return TT_ERR_INVALID;
    return tt_fit_predict(&b->problem, &soil, row, pred, NULL);
}

/* The delta method: var = g C g^T, g by differences over a thousandth of
 * each standard deviation. */
static tt_status linear_band(const band_setup *b, const double *x0, const double *sd, const double *covariance,
                             const tt_fit_row *row, const double *base, tt_fit_band *out, tt_error *err)
{
    const int count = b->count;
    double g[P_MAX][TT_TARGET_COUNT];
    for (int j = 0; j < count; ++j) {
        double x[P_MAX], pred[TT_TARGET_COUNT];
        memcpy(x, x0, sizeof x);
        double h = 1e-3 * sd[j];
        if (h == 0.0) {
            for (int t = 0; t < TT_TARGET_COUNT; ++t)
                g[j][t] = 0.0;
            continue;
        }
        x[j] = x0[j] + h;
        if (predict_at(b, x, row, pred) != TT_OK) { /* at a range's edge: the other side */
            h = -h;
            x[j] = x0[j] + h;
            if (predict_at(b, x, row, pred) != TT_OK) {
                tt_error_set(err, "the model cannot be evaluated within a thousandth of a standard "
                                  "deviation of %s", b->info[j]->key);
                return TT_ERR_DOMAIN;
            }
        }
        for (int t = 0; t < TT_TARGET_COUNT; ++t)
            g[j][t] = isnan(base[t]) ? 0.0 : (pred[t] - base[t]) / h;
    }
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        if (isnan(base[t]))
            continue;
        double var = 0.0;
        for (int j = 0; j < count; ++j)
            for (int k = 0; k < count; ++k)
                var += g[j][t] * covariance[j * count + k] * g[k][t];
        out->std[t] = sqrt(fmax(var, 0.0));
        out->lower[t] = base[t] - 1.959963984540054 * out->std[t];
        out->upper[t] = base[t] + 1.959963984540054 * out->std[t];
    }
    return TT_OK;
}

/* Draws x = x0 + L z with L L^T = C (through the eigenvectors, so a
 * singular covariance of unidentified values still samples). */
static tt_status sampled_band(const band_setup *b, const double *x0, const double *covariance,
                              const tt_fit_row *row, const double *base, int samples, unsigned long long seed,
                              tt_fit_band *out, tt_error *err)
{
    const int count = b->count;
    double w[P_MAX], v[P_MAX * P_MAX], l[P_MAX * P_MAX];
    tt_sym_eigen(count, covariance, w, v);
    for (int i = 0; i < count; ++i)
        for (int k = 0; k < count; ++k)
            l[i * count + k] = v[i * count + k] * sqrt(fmax(w[k], 0.0));
    double *values = malloc(sizeof(double) * (size_t)samples * TT_TARGET_COUNT);
    if (!values) {
        tt_error_set(err, "out of memory");
        return TT_ERR_CAPACITY;
    }
    uint64_t rng = seed;
    int good = 0;
    for (int s = 0; s < samples; ++s) {
        double z[P_MAX], x[P_MAX], pred[TT_TARGET_COUNT];
        for (int k = 0; k < count; ++k)
            z[k] = tt_random_normal(&rng);
        for (int i = 0; i < count; ++i) {
            x[i] = x0[i];
            for (int k = 0; k < count; ++k)
                x[i] += l[i * count + k] * z[k];
        }
        if (predict_at(b, x, row, pred) != TT_OK) {
            ++out->failed;
            continue;
        }
        for (int t = 0; t < TT_TARGET_COUNT; ++t)
            values[(size_t)t * samples + good] = pred[t];
        ++good;
    }
    out->samples = good;
    if (good < 2) {
        free(values);
        tt_error_set(err, "%d of %d draws could be evaluated; the covariance reaches outside where the model "
                          "runs", good, samples);
        return TT_ERR_DOMAIN;
    }
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        if (isnan(base[t]))
            continue;
        double *col = values + (size_t)t * samples, mean = 0.0, ss = 0.0;
        for (int s = 0; s < good; ++s)
            mean += col[s] / good;
        for (int s = 0; s < good; ++s)
            ss += (col[s] - mean) * (col[s] - mean);
        out->std[t] = sqrt(ss / (good - 1));
        qsort(col, (size_t)good, sizeof *col, compare);
        out->lower[t] = quantile(col, good, 0.025);
        out->upper[t] = quantile(col, good, 0.975);
    }
    free(values);
    return TT_OK;
}

tt_status tt_fit_band_predict(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                              const char *const *params, int count, const double *covariance,
                              const tt_fit_row *row, int samples, unsigned long long seed, tt_fit_band *out,
                              tt_error *err)
{
    band_setup b;
    memset(&b, 0, sizeof b);
    b.problem = tt_fit_problem_default();
    b.problem.start = *soil;
    b.problem.tyre = *tyre;
    b.problem.model = *model;
    b.count = count;
    if (count < 1 || count > P_MAX || samples < 0 || samples > 1000000) {
        tt_error_set(err, "%d values with %d samples: 1 to %d values and 0 to 1000000 samples are allowed", count,
                     samples, P_MAX);
        return TT_ERR_INVALID;
    }
    size_t table_count;
    const tt_param_info *table = tt_terrain_params(&table_count);
    double x0[P_MAX], sd[P_MAX];
    for (int j = 0; j < count; ++j) {
        b.info[j] = params[j] ? tt_param_find(table, table_count, params[j]) : NULL;
        if (!b.info[j]) {
            tt_error_set(err, "'%s' is not a terrain value", params[j] ? params[j] : "(null)");
            return TT_ERR_INVALID;
        }
        x0[j] = tt_param_get(b.info[j], soil);
        sd[j] = sqrt(fmax(covariance[j * count + j], 0.0));
        if (!isfinite(x0[j]) || !isfinite(covariance[j * count + j])) {
            tt_error_set(err, "%s = %g with variance %g: both must be finite", params[j], x0[j],
                         covariance[j * count + j]);
            return TT_ERR_INVALID;
        }
    }
    tt_status st = tt_fit_row_check(row, err);
    if (st != TT_OK)
        return st;
    memset(out, 0, sizeof *out);
    double base[TT_TARGET_COUNT];
    st = tt_fit_predict(&b.problem, soil, row, base, err);
    if (st != TT_OK)
        return st;
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        out->value[t] = out->lower[t] = out->upper[t] = base[t];
        out->std[t] = isnan(base[t]) ? NAN : 0.0;
    }
    return samples == 0 ? linear_band(&b, x0, sd, covariance, row, base, out, err)
                        : sampled_band(&b, x0, covariance, row, base, samples, seed, out, err);
}
