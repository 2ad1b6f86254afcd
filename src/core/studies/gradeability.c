/* Gradeability (terratyre/gradeability.h): the largest drawbar pull over
 * slip at a normal load, and the slope where it equals the grade
 * resistance. */
#include "terratyre/gradeability.h"
#include "base/constants.h"

#include <math.h>
#include <string.h>

#include "base/error.h"
#include "numerics/roots.h"

#define GRID_STEP 0.05
#define SLIP_TOL 1e-7 /* [-] */
#define SLOPE_MAX (89.9 * TT_PI / 180.0)

typedef struct pull_at {
    const tt_terrain *soil;
    const tt_tyre *tyre;
    const tt_model *model;
    double load;
    int evaluations;
    tt_status failure;
    tt_error *err;
    double best, best_slip; /* the largest drawbar pull met so far, and its slip */
    tt_sinkage best_state;  /* its load balance */
    double enough;          /* the search stops once the pull reaches this [N] */
    double last_z0;         /* the last load balance's sinkage [m] (0: none yet) */
    double max_load;        /* the most a slip that sank in carried [N] */
} pull_at;

/* DP at slip (the load balance at the normal load), kept when it is the
 * largest so far; NaN for a slip that sinks in (not an operating point: it
 * is skipped) or on failure. */
static double drawbar_pull(pull_at *p, double slip)
{
    tt_sinkage s;
    /* warm from the last slip's sinkage: the next slip sinks about as deep */
    const tt_status st = tt_sinkage_solve(p->soil, p->tyre, p->model, p->load, slip, p->last_z0, &s,
                                          p->failure == TT_OK ? p->err : NULL);
    p->evaluations += s.evaluations;
    if (st == TT_IMMOBILISED) {
        p->max_load = fmax(p->max_load, s.max_load);
        return NAN;
    }
    if (st < 0) {
        if (p->failure == TT_OK)
            p->failure = st;
        return NAN;
    }
    p->last_z0 = s.z0;
    if (s.contact.DP > p->best) {
        p->best = s.contact.DP;
        p->best_slip = slip;
        p->best_state = s;
    }
    return s.contact.DP;
}

/* -DP for the minimiser; NaN (which stops it) once the pull is enough or
 * where the slip sinks in */
static double negative_pull(double slip, void *ctx)
{
    pull_at *p = ctx;
    const double dp = drawbar_pull(p, slip);
    return p->best >= p->enough ? NAN : -dp;
}

/* The largest pull over slip, or the first that reaches enough. */
static tt_status search(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model, double normal_load,
                        double slip_max, double enough, double *pull, double *slip, tt_sinkage *out,
                        int *evaluations, tt_error *err)
{
    if (!(slip_max > 0.0 && slip_max < 1.0) || !(normal_load > 0.0) || !isfinite(normal_load)) {
        tt_error_set(err, "slip_max = %g must be in (0, 1) and the normal load %g N positive", slip_max,
                     normal_load);
        return TT_ERR_INVALID;
    }
    pull_at p = {.soil = soil, .tyre = tyre, .model = model, .load = normal_load, .failure = TT_OK, .err = err,
                 .best = -INFINITY, .enough = enough};
    const int steps = (int)ceil(slip_max / GRID_STEP - 1e-9);
    int best_k = 0;
    for (int k = 0; k <= steps && p.failure == TT_OK && p.best < enough; ++k) {
        const double before = p.best;
        drawbar_pull(&p, fmin(slip_max, k * GRID_STEP));
        if (p.best > before)
            best_k = k;
    }
    /* Brent's search on the grid cells either side of the best point (which
     * it takes to be unimodal).  At an end of the range, a probe SLIP_TOL
     * inside that pulls less already places the maximum at the end to
     * SLIP_TOL, where Brent would creep there in ~30 steps. */
    const double a = fmax(0.0, (best_k - 1) * GRID_STEP), b = fmin(slip_max, (best_k + 1) * GRID_STEP);
    const int refine = p.failure == TT_OK && p.best < enough && p.best > -INFINITY;
    int at_end = 0;
    if (refine && (best_k == 0 || best_k == steps)) {
        const double end = p.best_slip, inside = best_k == 0 ? end + SLIP_TOL : end - SLIP_TOL;
        const double at = p.best;
        at_end = drawbar_pull(&p, inside) < at;
    }
    if (refine && !at_end)
        tt_min_brent(negative_pull, &p, a, b, SLIP_TOL, 200);
    *evaluations = p.evaluations;
    if (p.failure != TT_OK)
        return p.failure;
    if (p.best == -INFINITY) {
        tt_error_set(err, "immobilised at every slip: %.6g N is more than the %.6g N the soil carries within the "
                          "sinkage limit", normal_load, p.max_load);
        return TT_IMMOBILISED;
    }
    *pull = p.best;
    *slip = p.best_slip;
    if (out)
        *out = p.best_state;
    return TT_OK;
}

tt_status tt_max_drawbar_pull(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                              double normal_load, double slip_max, double *pull, double *slip, tt_sinkage *out,
                              int *evaluations, tt_error *err)
{
    return search(soil, tyre, model, normal_load, slip_max, INFINITY, pull, slip, out, evaluations, err);
}

tt_status tt_drawbar_pull_reaches(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                                  double normal_load, double slip_max, double enough, int *reaches, double *pull,
                                  int *evaluations, tt_error *err)
{
    double slip;
    const tt_status st = search(soil, tyre, model, normal_load, slip_max, enough, pull, &slip, NULL, evaluations,
                                err);
    *reaches = st == TT_OK && *pull >= enough;
    return st;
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
