/* Gradeability (terratyre/gradeability.h): the largest drawbar pull over
 * slip at a normal load, and the slope where it equals the grade
 * resistance. */
#include "terratyre/gradeability.h"

#include <math.h>
#include <string.h>

#include "error.h"
#include "roots.h"

#define GRID_STEP 0.05
#define SLIP_TOL 1e-7
#define SLOPE_MAX (89.9 * M_PI / 180.0)

typedef struct pull_at {
    const tt_terrain *soil;
    const tt_tyre *tyre;
    const tt_model *model;
    double load;
    int evaluations;
    tt_status failure;
    tt_error *err;
} pull_at;

/* DP at slip (the load balance at the normal load); NaN on failure. */
static double drawbar_pull(pull_at *p, double slip, tt_sinkage *out)
{
    tt_sinkage s;
    const tt_status st = tt_sinkage_solve(p->soil, p->tyre, p->model, p->load, slip, 0.0, &s,
                                          p->failure == TT_OK ? p->err : NULL);
    p->evaluations += s.evaluations;
    if (st == TT_IMMOBILISED || st < 0) {
        if (p->failure == TT_OK) {
            p->failure = st;
            if (st == TT_IMMOBILISED)
                tt_error_set(p->err, "immobilised at slip %g: %.6g N is more than the %.6g N the soil carries "
                                     "within the sinkage limit", slip, p->load, s.max_load);
        }
        return NAN;
    }
    if (out)
        *out = s;
    return s.contact.DP;
}

tt_status tt_max_drawbar_pull(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                              double normal_load, double slip_max, double *pull, double *slip, tt_sinkage *out,
                              int *evaluations, tt_error *err)
{
    if (!(slip_max > 0.0 && slip_max < 1.0) || !(normal_load > 0.0) || !isfinite(normal_load)) {
        tt_error_set(err, "slip_max = %g must be in (0, 1) and the normal load %g N positive", slip_max,
                     normal_load);
        return TT_ERR_INVALID;
    }
    pull_at p = {soil, tyre, model, normal_load, 0, TT_OK, err};
    const int steps = (int)ceil(slip_max / GRID_STEP - 1e-9);
    double best = -INFINITY, best_slip = 0.0;
    int best_k = 0;
    for (int k = 0; k <= steps; ++k) {
        const double i = fmin(slip_max, k * GRID_STEP);
        const double dp = drawbar_pull(&p, i, NULL);
        if (p.failure != TT_OK) {
            *evaluations = p.evaluations;
            return p.failure;
        }
        if (dp > best) {
            best = dp;
            best_slip = i;
            best_k = k;
        }
    }
    /* golden section on the grid cells either side of the best point */
    double a = fmax(0.0, (best_k - 1) * GRID_STEP), b = fmin(slip_max, (best_k + 1) * GRID_STEP);
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = drawbar_pull(&p, x1, NULL), f2 = drawbar_pull(&p, x2, NULL);
    while (b - a > SLIP_TOL && p.failure == TT_OK) {
        if (f1 > f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = drawbar_pull(&p, x1, NULL);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = drawbar_pull(&p, x2, NULL);
        }
    }
    if (p.failure != TT_OK) {
        *evaluations = p.evaluations;
        return p.failure;
    }
    const double mid = 0.5 * (a + b);
    tt_sinkage s;
    const double fm = drawbar_pull(&p, mid, &s);
    if (p.failure == TT_OK && fm > best) {
        best = fm;
        best_slip = mid;
    } else {
        drawbar_pull(&p, best_slip, &s); /* the grid point (an end of the range) stays the best */
    }
    *evaluations = p.evaluations;
    if (p.failure != TT_OK)
        return p.failure;
    *pull = best;
    *slip = best_slip;
    if (out)
        *out = s;
    return TT_OK;
}

typedef struct climb {
    const tt_terrain *soil;
    const tt_tyre *tyre;
    const tt_model *model;
    double weight, slip_max;
    int evaluations;
    tt_status failure;
    tt_error *err;
} climb;

/* max DP(W cos a) - W sin a: positive while the slope can be climbed */
static double surplus(double a, void *ctx)
{
    climb *c = ctx;
    double pull, slip;
    int evaluations = 0;
    const tt_status st = tt_max_drawbar_pull(c->soil, c->tyre, c->model, c->weight * cos(a), c->slip_max, &pull,
                                             &slip, NULL, &evaluations, c->failure == TT_OK ? c->err : NULL);
    c->evaluations += evaluations;
    if (st != TT_OK) {
        if (c->failure == TT_OK)
            c->failure = st;
        return NAN;
    }
    return pull - c->weight * sin(a);
}

tt_status tt_gradeability_solve(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model, double weight,
                                double slip_max, tt_gradeability *out, tt_error *err)
{
    if (!(weight > 0.0) || !isfinite(weight)) {
        tt_error_set(err, "weight = %g N must be positive and finite", weight);
        return TT_ERR_INVALID;
    }
    memset(out, 0, sizeof *out);
    int evaluations = 0;
    tt_status st = tt_max_drawbar_pull(soil, tyre, model, weight, slip_max, &out->level_pull, &out->level_slip,
                                       &out->sinkage, &evaluations, err);
    out->evaluations = evaluations;
    if (st == TT_IMMOBILISED)
        return st;
    if (st != TT_OK)
        return st;
    out->normal_load = weight;
    out->slip = out->level_slip;
    out->pull = out->level_pull;
    if (out->level_pull <= 0.0) { /* no pull on level ground: no slope */
        tt_error_set(err, "the largest drawbar pull on level ground is %.6g N at slip %.4g: the wheel cannot "
                          "climb", out->level_pull, out->level_slip);
        return TT_IMMOBILISED;
    }
    climb c = {soil, tyre, model, weight, slip_max, 0, TT_OK, err};
    const double f_top = surplus(SLOPE_MAX, &c);
    if (c.failure != TT_OK)
        return c.failure;
    double slope = SLOPE_MAX;
    if (f_top < 0.0) {
        const tt_root_result root = tt_root_brent(surplus, &c, 0.0, SLOPE_MAX, out->level_pull, f_top, 1e-12, 0.0,
                                                  200);
        if (c.failure != TT_OK)
            return c.failure;
        slope = root.x;
    }
    out->slope = slope;
    out->normal_load = weight * cos(slope);
    st = tt_max_drawbar_pull(soil, tyre, model, out->normal_load, slip_max, &out->pull, &out->slip, &out->sinkage,
                             &evaluations, err);
    out->evaluations += c.evaluations + evaluations;
    return st;
}
