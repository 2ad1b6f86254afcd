/* Calibration of terrain parameters (terratyre/fit.h, docs/calibration.md):
 * a multistart bounded Levenberg-Marquardt over the residuals of
 * fit_setup.c, and the covariance from the Jacobian at the optimum. */
#include "terratyre/fit.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "fit/fit_setup.h"
#include "numerics/least_squares.h"
#include "numerics/random_stream.h"
#include "numerics/symmetric_matrix.h"

#define AGREE_REL 1e-6 /* starts whose cost is this close to the best agree */

/* An extra start: within a factor 10 of the start for a positive value
 * with no upper bound, else a quarter of the allowed span either side. */
static void scatter(const fit_setup *s, uint64_t *rng, double *x)
{
    for (int j = 0; j < s->problem->param_count; ++j) {
        const double u = 2.0 * tt_random_uniform(rng) - 1.0;
        if (isinf(s->hi[j]) && s->lo[j] >= 0.0) {
            const double centre = s->x0[j] > 0.0 ? s->x0[j] : s->typical[j];
            x[j] = centre * pow(10.0, u);
        } else {
            const double span = isinf(s->hi[j]) || isinf(s->lo[j]) ? 4.0 * s->typical[j] : s->hi[j] - s->lo[j];
            x[j] = s->x0[j] + 0.25 * span * u;
        }
        x[j] = fmin(fmax(x[j], s->lo[j]), s->hi[j]);
    }
}

static double weighted_sum(const tt_ls_state *st, int m)
{
    double sum = 0.0;
    for (int i = 0; i < m; ++i)
        sum += st->weight[i] * st->r[i] * st->r[i];
    return sum;
}

/* The free parameters (idx) that take part in an eigenvector of the scaled
 * normal matrix a whose eigenvalue the cutoff drops. */
static void mark_unidentified(int nf, const double *a, const int *idx, tt_fit_result *out)
{
    double w[P_MAX], v[P_MAX * P_MAX], top = 0.0;
    tt_sym_eigen(nf, a, w, v);
    for (int k = 0; k < nf; ++k)
        top = fmax(top, w[k]);
    for (int k = 0; k < nf; ++k)
        for (int u = 0; u < nf && !(w[k] > TT_FIT_RANK_CUTOFF * top); ++u)
            if (fabs(v[u * nf + k]) > 0.01)
                out->unidentified[idx[u]] = 1;
}

static void flag_warnings(const fit_setup *s, tt_fit_result *out)
{
    out->warnings = out->dof > 0 && out->chi2 / out->dof > TT_FIT_CHI2_WARN ? TT_FIT_WARN_CHI2 : 0u;
    for (int j = 0; j < s->problem->param_count; ++j) {
        out->warnings |= out->at_bound[j] ? TT_FIT_WARN_AT_BOUND : 0u;
        out->warnings |= out->unidentified[j] ? TT_FIT_WARN_UNIDENTIFIED : 0u;
        out->warnings |= !out->at_bound[j] && !out->unidentified[j] &&
                                 out->std_error[j] > 0.5 * fabs(out->value[j])
                             ? TT_FIT_WARN_POOR
                             : 0u;
    }
}

/* Covariance, correlations and standard errors of a finished fit. */
static tt_status summarise(const fit_setup *s, const tt_ls_state *best, tt_fit_result *out, tt_error *err)
{
    const tt_fit_problem *p = s->problem;
    const int n = p->param_count, m = s->m;
    tt_ls_problem ls = tt_fit_ls_problem(s);
    double *jac = malloc(sizeof(double) * (size_t)(m * n));
    if (!jac) {
        tt_error_set(err, "out of memory");
        return TT_ERR_CAPACITY;
    }
    long evaluations = 0;
    if (tt_ls_jacobian(&ls, best->x, best->r, best->weight, jac, &evaluations) != 0) {
        free(jac);
        tt_error_set(err, "the model cannot be evaluated next to the optimum");
        return TT_ERR_DOMAIN;
    }
    out->evaluations += evaluations * s->row_count;
    /* free parameters: the ones not at a bound */
    int idx[P_MAX], nf = 0;
    for (int j = 0; j < n; ++j) {
        const double tol = 1e-9 * fmax(fabs(best->x[j]), s->typical[j]);
        out->at_bound[j] = best->x[j] <= s->lo[j] + tol ? -1 : best->x[j] >= s->hi[j] - tol ? 1 : 0;
        if (!out->at_bound[j])
            idx[nf++] = j;
    }
    double a[P_MAX * P_MAX], d[P_MAX], inv[P_MAX * P_MAX];
    for (int u = 0; u < nf; ++u)
        for (int v = 0; v < nf; ++v) {
            double sum = 0.0;
            for (int i = 0; i < m; ++i)
                sum += jac[i * n + idx[u]] * jac[i * n + idx[v]];
            a[u * nf + v] = sum;
        }
    free(jac);
    for (int u = 0; u < nf; ++u)
        d[u] = a[u * nf + u] > 0.0 ? 1.0 / sqrt(a[u * nf + u]) : 0.0;
    for (int u = 0; u < nf; ++u)
        for (int v = 0; v < nf; ++v)
            a[u * nf + v] *= d[u] * d[v];
    out->condition = 1.0;
    if (nf > 0) {
        tt_sym_pseudo_inverse(nf, a, TT_FIT_RANK_CUTOFF, inv, &out->condition);
        mark_unidentified(nf, a, idx, out);
    }
    const double weighted = weighted_sum(best, m);
    const double factor = p->absolute_sigma || out->dof <= 0 ? 1.0 : weighted / out->dof;
    memset(out->covariance, 0, sizeof out->covariance);
    memset(out->correlation, 0, sizeof out->correlation);
    for (int u = 0; u < nf; ++u)
        for (int v = 0; v < nf; ++v)
            out->covariance[idx[u] * n + idx[v]] = factor * d[u] * d[v] * inv[u * nf + v];
    for (int j = 0; j < n; ++j)
        out->std_error[j] = sqrt(fmax(out->covariance[j * n + j], 0.0));
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
            out->correlation[j * n + k] = j == k ? 1.0
                                          : out->std_error[j] > 0.0 && out->std_error[k] > 0.0
                                              ? out->covariance[j * n + k] / (out->std_error[j] * out->std_error[k])
                                              : 0.0;
    /* the pseudo-inverse gives an unfixed direction no variance: its
     * values' errors are infinite instead (the correlations stay) */
    for (int j = 0; j < n; ++j)
        if (out->unidentified[j])
            out->std_error[j] = out->covariance[j * n + j] = INFINITY;
    flag_warnings(s, out);
    return TT_OK;
}

/* The RMSE per target of soil over the rows in use. */
static void target_rmse(const fit_setup *s, const double *r, double rmse[TT_TARGET_COUNT],
                        int count[TT_TARGET_COUNT])
{
    double sum[TT_TARGET_COUNT] = {0};
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        count[t] = 0;
    for (int k = 0; k < s->m; ++k) {
        const int t = s->pair_target[k];
        const double e = r[k] * s->problem->rows[s->rows[s->pair_row[k]]].sigma[t];
        sum[t] += e * e;
        ++count[t];
    }
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        rmse[t] = count[t] ? sqrt(sum[t] / count[t]) : 0.0;
}

/* Least squares over the rows in use from `starts` points (x0 first);
 * best gets the lowest cost.  -1 when no start could be evaluated. */
static int best_of_starts(const fit_setup *s, const double *x0, int starts, uint64_t *rng,
                          tt_ls_state *best, tt_fit_result *out)
{
    const tt_ls_problem ls = tt_fit_ls_problem(s);
    tt_ls_state trial;
    trial.r = malloc(sizeof(double) * (size_t)s->m);
    trial.weight = malloc(sizeof(double) * (size_t)s->m);
    double *costs = malloc(sizeof(double) * (size_t)starts);
    int found = 0;
    if (!trial.r || !trial.weight || !costs)
        goto done;
    for (int k = 0; k < starts; ++k) {
        double x[P_MAX];
        const int n = s->problem->param_count;
        memcpy(x, x0, sizeof(double) * (size_t)n);
        if (k > 0)
            scatter(s, rng, x);
        int rc = tt_ls_solve(&ls, x, &trial);
        /* a scattered start where some row cannot be evaluated (a wheel
         * immobilised): pulled halfway back to the start, up to 6 times */
        for (int pull = 0; rc != 0 && k > 0 && pull < 6; ++pull) {
            for (int j = 0; j < n; ++j)
                x[j] = 0.5 * (x[j] + x0[j]);
            out->evaluations += trial.evaluations * s->row_count;
            rc = tt_ls_solve(&ls, x, &trial);
        }
        out->evaluations += trial.evaluations * s->row_count;
        costs[k] = rc == 0 ? trial.cost : INFINITY;
        if (rc != 0)
            continue;
        /* a converged start beats an unconverged one of lower cost only
         * when that one is no better than the model's rounding */
        if (!found || trial.cost < best->cost * (1.0 - 1e-12)) {
            memcpy(best->x, trial.x, sizeof best->x);
            memcpy(best->r, trial.r, sizeof(double) * (size_t)s->m);
            memcpy(best->weight, trial.weight, sizeof(double) * (size_t)s->m);
            best->cost = trial.cost;
            best->chi2 = trial.chi2;
            best->iterations = trial.iterations;
            best->converged = trial.converged;
            memcpy(best->message, trial.message, sizeof best->message);
            found = 1;
        }
    }
    out->starts_run = starts;
    out->starts_agreeing = 0;
    for (int k = 0; k < starts && found; ++k)
        out->starts_agreeing += costs[k] <= best->cost * (1.0 + AGREE_REL) + 1e-300;
done:
    free(trial.r);
    free(trial.weight);
    free(costs);
    return found ? 0 : -1;
}

tt_status tt_fit_subset(const tt_fit_problem *problem, const int *rows, int row_count, const double *x0,
                          int starts, uint64_t *rng, tt_fit_result *out, tt_error *err)
{
    fit_setup s;
    tt_status st = tt_fit_setup(problem, &s, err);
    if (st != TT_OK)
        return st;
    if (tt_fit_layout(&s, rows, row_count) != 0) {
        tt_fit_release(&s);
        tt_error_set(err, "out of memory");
        return TT_ERR_CAPACITY;
    }
    const int n = problem->param_count;
    memset(out, 0, sizeof *out);
    out->residual_count = s.m;
    out->dof = s.m - n;
    if (out->dof < 1) {
        tt_fit_release(&s);
        tt_error_set(err, "%d measured values for %d parameters: a fit needs more values than parameters "
                          "(give more rows or fit fewer parameters)",
                     s.m, n);
        return TT_ERR_INVALID;
    }
    tt_ls_state best;
    best.r = malloc(sizeof(double) * (size_t)s.m);
    best.weight = malloc(sizeof(double) * (size_t)s.m);
    if (!best.r || !best.weight) {
        st = TT_ERR_CAPACITY;
        tt_error_set(err, "out of memory");
    } else if (best_of_starts(&s, x0 ? x0 : s.x0, starts, rng, &best, out) != 0) {
        st = TT_ERR_DOMAIN;
        tt_error_set(err, "the model cannot be evaluated at any of the %d starts (check the start "
                          "terrain, the tyre and the model against the data)",
                     starts);
    } else {
        if (!isfinite(best.chi2) || !isfinite(best.cost)) {
            free(best.r);
            free(best.weight);
            tt_fit_release(&s);
            tt_error_set(err, "the chi-square is %g at the optimum: the standardised residuals (model - measured) / "
                              "sigma overflow; check the sigmas (none may be tiny) and the measured values "
                              "(none may be huge) against their units",
                         best.chi2);
            return TT_ERR_NONFINITE;
        }
        memcpy(out->value, best.x, sizeof(double) * (size_t)n);
        tt_fit_apply(&s, best.x, &out->soil);
        out->chi2 = best.chi2;
        out->cost = best.cost;
        out->iterations = best.iterations;
        out->converged = best.converged;
        snprintf(out->message, sizeof out->message, "%s", best.message);
        target_rmse(&s, best.r, out->rmse, out->target_rows);
        st = summarise(&s, &best, out, err);
        if (st == TT_OK && !out->converged)
            st = TT_NOT_CONVERGED;
    }
    free(best.r);
    free(best.weight);
    tt_fit_release(&s);
    return st;
}

static int *all_rows(size_t count)
{
    int *rows = malloc(sizeof(int) * (count ? count : 1));
    for (size_t i = 0; rows && i < count; ++i)
        rows[i] = (int)i;
    return rows;
}

tt_status tt_fit_run(const tt_fit_problem *problem, tt_fit_result *out, tt_error *err)
{
    if (!problem || !out) {
        tt_error_set(err, "tt_fit_run needs a problem and a result");
        return TT_ERR_INVALID;
    }
    int *rows = all_rows(problem->row_count);
    if (!rows) {
        tt_error_set(err, "out of memory");
        return TT_ERR_CAPACITY;
    }
    uint64_t rng = problem->seed;
    tt_fit_result result;
    const tt_status st = tt_fit_subset(problem, rows, (int)problem->row_count, NULL, problem->starts, &rng,
                                  &result, err);
    free(rows);
    if (st >= 0)
        *out = result;
    return st;
}
