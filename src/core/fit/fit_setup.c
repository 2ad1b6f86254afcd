/* A fit problem resolved for the optimiser: parameters, bounds, rows and
 * the residuals through the library's own model (fit_setup.h). */
#include "fit/fit_setup.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"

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

void tt_fit_apply(const fit_setup *s, const double *x, tt_terrain *soil)
{
    *soil = s->problem->start;
    for (int j = 0; j < s->problem->param_count; ++j)
        tt_param_set(s->info[j], soil, x[j]);
}

static int residuals(void *ctx, const double *x, double *r)
{
    const fit_setup *s = ctx;
    tt_terrain soil;
    tt_fit_apply(s, x, &soil);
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
int tt_fit_layout(fit_setup *s, const int *rows, int row_count)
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

void tt_fit_release(fit_setup *s)
{
    free(s->pair_row);
    free(s->pair_target);
    s->pair_row = s->pair_target = NULL;
}

/* The fit's losses are the solver's, in the same order. */
_Static_assert((int)TT_FIT_LOSS_LINEAR == (int)TT_LS_LINEAR && (int)TT_FIT_LOSS_HUBER == (int)TT_LS_HUBER &&
                   (int)TT_FIT_LOSS_SOFT_L1 == (int)TT_LS_SOFT_L1 && (int)TT_FIT_LOSS_CAUCHY == (int)TT_LS_CAUCHY &&
                   TT_FIT_LOSS_COUNT == 4,
               "tt_fit_loss and tt_ls_loss differ");
_Static_assert(TT_FIT_MAX_PARAMS <= TT_LS_MAX_PARAMS, "the solver takes fewer parameters than a fit");

tt_ls_problem tt_fit_ls_problem(const fit_setup *s)
{
    const tt_fit_problem *p = s->problem;
    tt_ls_problem ls = {p->param_count, s->m, s->lo, s->hi, s->typical, residuals, (void *)s,
                        p->max_iterations, (tt_ls_loss)p->loss, p->loss_scale};
    return ls;
}

tt_status tt_fit_setup(const tt_fit_problem *p, fit_setup *s, tt_error *err)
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
