/* Calibration of terrain parameters (terratyre/fit.h, docs/calibration.md):
 * the residuals of measured rows through the library's own model, a
 * multistart bounded Levenberg-Marquardt, and the covariance from the
 * Jacobian at the optimum. */
#include "terratyre/fit.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "terratyre/choice.h"
#include "terratyre/contact.h"
#include "terratyre/sinkage.h"

#include "error.h"
#include "least_squares.h"
#include "random_stream.h"
#include "symmetric_matrix.h"

#define P_MAX TT_FIT_MAX_PARAMS
#define AGREE_REL 1e-6 /* starts whose cost is this close to the best agree */

const char *tt_fit_kind_name(tt_fit_kind kind)
{
    return tt_choice_name(tt_choice(TT_CHOICE_FIT_KIND), (int)kind);
}

const char *tt_fit_loss_name(tt_fit_loss loss)
{
    return tt_choice_name(tt_choice(TT_CHOICE_FIT_LOSS), (int)loss);
}

const char *tt_fit_target_name(tt_fit_target target)
{
    return tt_choice_name(tt_choice(TT_CHOICE_FIT_TARGET), (int)target);
}

tt_fit_row tt_fit_row_empty(tt_fit_kind kind)
{
    tt_fit_row row;
    memset(&row, 0, sizeof row);
    row.kind = kind;
    row.slip = row.load = row.sinkage = row.width = row.unload_from = NAN;
    row.normal = row.displacement = NAN;
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        row.measured[t] = NAN;
        row.sigma[t] = 1.0;
    }
    return row;
}

tt_fit_problem tt_fit_problem_default(void)
{
    tt_fit_problem p;
    memset(&p, 0, sizeof p);
    for (int j = 0; j < P_MAX; ++j)
        p.lower[j] = p.upper[j] = NAN;
    p.loss = TT_FIT_LOSS_LINEAR;
    p.loss_scale = 1.0;
    p.starts = 8;
    p.seed = 1;
    p.max_iterations = 200;
    return p;
}

/* Magnitudes of the fittable values: the difference step of a value that
 * starts at 0, and where the extra starts scatter. */
static double typical_magnitude(const char *key)
{
    static const struct {
        const char *key;
        double value;
    } table[] = {{"n", 1.0},      {"n1", 0.1},      {"n2", 0.1},      {"kc", 1e3},   {"kphi", 1e6},
                 {"k1", 1e4},     {"k2", 1e6},      {"kc_prime", 10}, {"kphi_prime", 10},
                 {"gamma", 1e4},  {"c", 1e3},       {"phi", 0.5},     {"K", 0.01},   {"k0", 1e6},
                 {"Au", 1e8},     {"c1", 0.4},      {"c2", 0.3}};
    for (size_t i = 0; i < sizeof table / sizeof table[0]; ++i)
        if (strcmp(table[i].key, key) == 0)
            return table[i].value;
    return 1.0;
}

/* The problem resolved: parameter descriptions, bounds, residual layout. */
typedef struct fit_setup {
    const tt_fit_problem *problem;
    const tt_param_info *info[P_MAX];
    double lo[P_MAX], hi[P_MAX], typical[P_MAX], x0[P_MAX];
    const int *rows;   /* indices of the rows in use (repeats allowed) */
    int row_count;
    int *pair_row;     /* residual k: row rows[pair_row[k]] ... */
    int *pair_target;  /* ... and its target */
    int m;
} fit_setup;

int tt_fit_row_has_target(const tt_fit_row *row, tt_fit_target t)
{
    switch (row->kind) {
    case TT_FIT_WHEEL:
        return t == TT_TARGET_DP || t == TT_TARGET_TORQUE ||
               (t == TT_TARGET_SINKAGE && isfinite(row->load)) ||
               (t == TT_TARGET_LOAD && !isfinite(row->load));
    case TT_FIT_PLATE:
        return t == TT_TARGET_PRESSURE;
    case TT_FIT_SHEAR:
        return t == TT_TARGET_SHEAR;
    }
    return 0;
}

static tt_status row_error(tt_error *err, const tt_fit_row *row, size_t index, const char *what)
{
    (void)row;
    (void)index;
    tt_error_set(err, "%s", what);
    return TT_ERR_INVALID;
}

tt_status tt_fit_row_check(const tt_fit_row *row, tt_error *err)
{
    const size_t index = 0;
    char what[256];
    if ((unsigned)row->kind >= TT_FIT_KIND_COUNT)
        return row_error(err, row, index, "unknown kind of row");
    if (row->group < 0)
        return row_error(err, row, index, "the group must be >= 0");
    switch (row->kind) {
    case TT_FIT_WHEEL:
        if (!(row->slip >= -1.0 && row->slip <= 1.0)) {
            snprintf(what, sizeof what, "slip = %g is outside [-1, 1]", row->slip);
            return row_error(err, row, index, what);
        }
        if (isfinite(row->load) == isfinite(row->sinkage))
            return row_error(err, row, index,
                             "a wheel row needs either a load or a hub sinkage as its input, not both");
        if (isfinite(row->load) ? !(row->load > 0.0) : !(row->sinkage > 0.0)) {
            snprintf(what, sizeof what, "%s = %g must be positive", isfinite(row->load) ? "load" : "sinkage",
                     isfinite(row->load) ? row->load : row->sinkage);
            return row_error(err, row, index, what);
        }
        break;
    case TT_FIT_PLATE:
        if (!(row->width > 0.0 && isfinite(row->width))) {
            snprintf(what, sizeof what, "plate width = %g m must be positive", row->width);
            return row_error(err, row, index, what);
        }
        if (!(row->sinkage >= 0.0 && isfinite(row->sinkage))) {
            snprintf(what, sizeof what, "sinkage = %g m must be >= 0", row->sinkage);
            return row_error(err, row, index, what);
        }
        if (!isnan(row->unload_from) && !(row->unload_from >= row->sinkage && isfinite(row->unload_from))) {
            snprintf(what, sizeof what, "unloading from z_u = %g m, below the sinkage %g m", row->unload_from,
                     row->sinkage);
            return row_error(err, row, index, what);
        }
        break;
    case TT_FIT_SHEAR:
        if (!(row->normal >= 0.0 && isfinite(row->normal)) ||
            !(row->displacement >= 0.0 && isfinite(row->displacement))) {
            snprintf(what, sizeof what, "normal stress %g Pa and displacement %g m must be finite and >= 0",
                     row->normal, row->displacement);
            return row_error(err, row, index, what);
        }
        break;
    }
    int targets = 0;
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        if (isnan(row->measured[t]))
            continue;
        if (!tt_fit_row_has_target(row, (tt_fit_target)t)) {
            snprintf(what, sizeof what, "a %s row cannot be fitted to %s", tt_fit_kind_name(row->kind),
                     tt_fit_target_name((tt_fit_target)t));
            return row_error(err, row, index, what);
        }
        if (!isfinite(row->measured[t]) || !(row->sigma[t] > 0.0 && isfinite(row->sigma[t]))) {
            snprintf(what, sizeof what, "%s = %g with sigma %g: the value must be finite and sigma positive",
                     tt_fit_target_name((tt_fit_target)t), row->measured[t], row->sigma[t]);
            return row_error(err, row, index, what);
        }
        ++targets;
    }
    (void)targets;
    return TT_OK;
}

static tt_status resolve_params(const tt_fit_problem *p, fit_setup *s, tt_error *err)
{
    size_t count;
    const tt_param_info *table = tt_terrain_params(&count);
    if (p->param_count < 1 || p->param_count > P_MAX) {
        tt_error_set(err, "%d parameters to fit; between 1 and %d are allowed", p->param_count, P_MAX);
        return TT_ERR_INVALID;
    }
    for (int j = 0; j < p->param_count; ++j) {
        const tt_param_info *info = p->params[j] ? tt_param_find(table, count, p->params[j]) : NULL;
        if (!info) {
            tt_error_set(err, "'%s' is not a terrain parameter (n, n1, n2, kc, kphi, k1, k2, kc_prime, "
                              "kphi_prime, gamma, c, phi, K, k0, Au, c1, c2)",
                         p->params[j] ? p->params[j] : "(null)");
            return TT_ERR_INVALID;
        }
        if (!tt_terrain_param_applies(p->start.law, info)) {
            tt_error_set(err, "the %s pressure law does not read %s; fit the law's own values",
                         tt_pressure_law_name(p->start.law), info->key);
            return TT_ERR_INVALID;
        }
        for (int k = 0; k < j; ++k)
            if (s->info[k] == info) {
                tt_error_set(err, "%s is listed twice among the parameters to fit", info->key);
                return TT_ERR_INVALID;
            }
        s->info[j] = info;
        /* closed bounds strictly inside the open ones of the table */
        double lo = info->lo, hi = info->hi;
        if (info->flags & TT_PARAM_LO_OPEN)
            lo += 1e-9 * fmax(1.0, fabs(lo));
        if (info->flags & TT_PARAM_HI_OPEN)
            hi -= 1e-9 * fmax(1.0, fabs(hi));
        if (!isnan(p->lower[j]))
            lo = fmax(lo, p->lower[j]);
        if (!isnan(p->upper[j]))
            hi = fmin(hi, p->upper[j]);
        if (!(lo < hi)) {
            tt_error_set(err, "the bounds of %s, [%g, %g] %s, leave no room", info->key, lo, hi, info->unit);
            return TT_ERR_INVALID;
        }
        s->lo[j] = lo;
        s->hi[j] = hi;
        s->typical[j] = typical_magnitude(info->key);
        const double v = tt_param_get(info, &p->start);
        s->x0[j] = isfinite(v) ? v : s->typical[j];
        if (s->x0[j] < lo || s->x0[j] > hi)
            s->x0[j] = fmin(fmax(s->x0[j], lo), hi);
    }
    return TT_OK;
}

static void apply(const fit_setup *s, const double *x, tt_terrain *soil)
{
    *soil = s->problem->start;
    for (int j = 0; j < s->problem->param_count; ++j)
        tt_param_set(s->info[j], soil, x[j]);
}

tt_status tt_fit_predict(const tt_fit_problem *problem, const tt_terrain *soil, const tt_fit_row *row,
                         double prediction[TT_TARGET_COUNT], tt_error *err)
{
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        prediction[t] = NAN;
    tt_status st = TT_OK;
    switch (row->kind) {
    case TT_FIT_WHEEL: {
        tt_contact contact;
        if (isfinite(row->load)) {
            tt_sinkage sink;
            st = tt_sinkage_solve(soil, &problem->tyre, &problem->model, row->load, row->slip, 0.0, &sink,
                                  err);
            if (st == TT_IMMOBILISED) {
                tt_error_set(err, "the wheel is immobilised: %.4g N is more than the %.4g N the soil carries "
                                  "within the sinkage limit",
                             row->load, sink.max_load);
                return TT_ERR_DOMAIN;
            }
            contact = sink.contact;
            prediction[TT_TARGET_SINKAGE] = sink.z0;
        } else {
            st = tt_contact_eval(soil, &problem->tyre, &problem->model, row->sinkage, row->slip, &contact,
                                 err);
            prediction[TT_TARGET_LOAD] = contact.W;
        }
        if (st < 0)
            return st;
        prediction[TT_TARGET_DP] = contact.DP;
        prediction[TT_TARGET_TORQUE] = contact.M;
        break;
    }
    case TT_FIT_PLATE: {
        double k;
        st = tt_terrain_pressure_coefficient(soil, row->width, &k, err);
        if (st != TT_OK)
            return st;
        const double n = tt_terrain_exponent(soil, 0.0);
        if (isnan(row->unload_from)) {
            prediction[TT_TARGET_PRESSURE] = k * pow(row->sinkage, n);
        } else { /* Wong's unloading line from the loaded state (z_u, p_u) */
            if (!isfinite(soil->k0) || !isfinite(soil->Au)) {
                tt_error_set(err, "unloading rows need k0 and Au; the terrain has none (fit them or give them)");
                return TT_ERR_INVALID;
            }
            const double zu = row->unload_from;
            const double p = k * pow(zu, n) - (soil->k0 + soil->Au * zu) * (zu - row->sinkage);
            prediction[TT_TARGET_PRESSURE] = fmax(p, 0.0);
        }
        break;
    }
    case TT_FIT_SHEAR:
        prediction[TT_TARGET_SHEAR] = tt_terrain_shear_strength(soil, row->normal) *
                                      -expm1(-row->displacement / soil->K);
        break;
    }
    for (int t = 0; t < TT_TARGET_COUNT; ++t)
        if (!isnan(prediction[t]) && !isfinite(prediction[t])) {
            tt_error_set(err, "the model gives a non-finite %s", tt_fit_target_name((tt_fit_target)t));
            return TT_ERR_NONFINITE;
        }
    return TT_OK;
}

static int residuals(void *ctx, const double *x, double *r)
{
    const fit_setup *s = ctx;
    tt_terrain soil;
    apply(s, x, &soil);
    if (tt_terrain_validate(&soil, NULL) != TT_OK)
        return -1;
    int k = 0;
    for (int i = 0; i < s->row_count; ++i) {
        const tt_fit_row *row = &s->problem->rows[s->rows[i]];
        double pred[TT_TARGET_COUNT];
        if (tt_fit_predict(s->problem, &soil, row, pred, NULL) != TT_OK)
            return -1;
        for (; k < s->m && s->pair_row[k] == i; ++k) {
            const int t = s->pair_target[k];
            r[k] = (pred[t] - row->measured[t]) / row->sigma[t];
        }
    }
    return 0;
}

/* The residual layout of the rows in use; -1 out of memory. */
static int layout(fit_setup *s, const int *rows, int row_count)
{
    s->rows = rows;
    s->row_count = row_count;
    int m = 0;
    for (int i = 0; i < row_count; ++i)
        for (int t = 0; t < TT_TARGET_COUNT; ++t)
            m += !isnan(s->problem->rows[rows[i]].measured[t]);
    s->pair_row = malloc(sizeof(int) * (size_t)(m > 0 ? m : 1));
    s->pair_target = malloc(sizeof(int) * (size_t)(m > 0 ? m : 1));
    if (!s->pair_row || !s->pair_target)
        return -1;
    s->m = 0;
    for (int i = 0; i < row_count; ++i)
        for (int t = 0; t < TT_TARGET_COUNT; ++t)
            if (!isnan(s->problem->rows[rows[i]].measured[t])) {
                s->pair_row[s->m] = i;
                s->pair_target[s->m++] = t;
            }
    return 0;
}

static void release(fit_setup *s)
{
    free(s->pair_row);
    free(s->pair_target);
    s->pair_row = s->pair_target = NULL;
}

static tt_ls_problem ls_problem_of(const fit_setup *s)
{
    const tt_fit_problem *p = s->problem;
    tt_ls_problem ls = {p->param_count, s->m, s->lo, s->hi, s->typical, residuals, (void *)s,
                        p->max_iterations, p->loss, p->loss_scale};
    return ls;
}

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

static tt_status setup(const tt_fit_problem *p, fit_setup *s, tt_error *err)
{
    memset(s, 0, sizeof *s);
    s->problem = p;
    if (!p->rows || p->row_count == 0) {
        tt_error_set(err, "no measured rows to fit");
        return TT_ERR_INVALID;
    }
    if (p->row_count > 10000000) {
        tt_error_set(err, "%zu rows; at most 10 000 000", p->row_count);
        return TT_ERR_INVALID;
    }
    if ((unsigned)p->loss >= TT_FIT_LOSS_COUNT || !(p->loss_scale > 0.0 && isfinite(p->loss_scale))) {
        tt_error_set(err, "loss %d with scale %g: the loss must be one of the list and the scale positive",
                     (int)p->loss, p->loss_scale);
        return TT_ERR_INVALID;
    }
    if (p->starts < 1 || p->starts > 10000 || p->max_iterations < 1 || p->max_iterations > 1000000) {
        tt_error_set(err, "starts = %d and max_iterations = %d must be in [1, 10000] and [1, 1000000]",
                     p->starts, p->max_iterations);
        return TT_ERR_INVALID;
    }
    tt_status st = resolve_params(p, s, err);
    if (st != TT_OK)
        return st;
    int wheel = 0;
    for (size_t i = 0; i < p->row_count; ++i) {
        tt_error why;
        int targets = 0;
        for (int t = 0; t < TT_TARGET_COUNT; ++t)
            targets += !isnan(p->rows[i].measured[t]);
        if (targets == 0) {
            st = TT_ERR_INVALID;
            tt_error_set(&why, "the row has no measured value to fit");
        } else {
            st = tt_fit_row_check(&p->rows[i], &why);
        }
        if (st != TT_OK) {
            if (p->rows[i].line > 0)
                tt_error_set(err, "line %d: %s", p->rows[i].line, why.message);
            else
                tt_error_set(err, "row %zu: %s", i + 1, why.message);
            return st;
        }
        wheel |= p->rows[i].kind == TT_FIT_WHEEL;
    }
    if (wheel && ((st = tt_tyre_validate(&p->tyre, err)) != TT_OK ||
                  (st = tt_model_validate(&p->model, err)) != TT_OK))
        return st;
    return TT_OK;
}

static double weighted_sum(const tt_ls_state *st, int m)
{
    double sum = 0.0;
    for (int i = 0; i < m; ++i)
        sum += st->weight[i] * st->r[i] * st->r[i];
    return sum;
}

/* Covariance, correlations and standard errors of a finished fit. */
static tt_status summarise(const fit_setup *s, const tt_ls_state *best, tt_fit_result *out, tt_error *err)
{
    const tt_fit_problem *p = s->problem;
    const int n = p->param_count, m = s->m;
    tt_ls_problem ls = ls_problem_of(s);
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
    if (nf > 0)
        tt_sym_pseudo_inverse(nf, a, 1e-14, inv, &out->condition);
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
    const tt_ls_problem ls = ls_problem_of(s);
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

static tt_status fit_rows(const tt_fit_problem *problem, const int *rows, int row_count, const double *x0,
                          int starts, uint64_t *rng, tt_fit_result *out, tt_error *err)
{
    fit_setup s;
    tt_status st = setup(problem, &s, err);
    if (st != TT_OK)
        return st;
    if (layout(&s, rows, row_count) != 0) {
        release(&s);
        tt_error_set(err, "out of memory");
        return TT_ERR_CAPACITY;
    }
    const int n = problem->param_count;
    memset(out, 0, sizeof *out);
    out->residual_count = s.m;
    out->dof = s.m - n;
    if (out->dof < 1) {
        release(&s);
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
        memcpy(out->value, best.x, sizeof(double) * (size_t)n);
        apply(&s, best.x, &out->soil);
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
    release(&s);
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
    const tt_status st = fit_rows(problem, rows, (int)problem->row_count, NULL, problem->starts, &rng,
                                  &result, err);
    free(rows);
    if (st >= 0)
        *out = result;
    return st;
}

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
        const tt_status s = fit_rows(problem, rows, count, fit->value, 1, &rng, &one, &e);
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
                                double *prediction, double rmse[TT_TARGET_COUNT], tt_error *err)
{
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
        st = kept > 0 ? fit_rows(problem, rows, kept, fit->value, 1, &rng, &one, err) : TT_ERR_INVALID;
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
            st = tt_fit_predict(problem, &one.soil, &problem->rows[i], pred, err);
            for (int t = 0; t < TT_TARGET_COUNT && st == TT_OK; ++t) {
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
