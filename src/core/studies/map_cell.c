/* One cell of a mobility map (terratyre/map_cell.h): the go rule at the
 * cell's slope, and the cell's soil drawn from its scatter. */
#include "terratyre/map_cell.h"
#include "base/constants.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "base/error.h"
#include "numerics/random_stream.h"

#define SLOPE_LIMIT (89.9 * TT_PI / 180.0)
#define DRAWS_PER_VALUE 64

static tt_status check_vehicle(const tt_cell_vehicle *v, double slope, tt_error *err)
{
    if (!(v->weight > 0.0) || !isfinite(v->weight)) {
        tt_error_set(err, "weight = %g N must be positive and finite", v->weight);
        return TT_ERR_INVALID;
    }
    if (!(v->slip_max > 0.0 && v->slip_max < 1.0) || !(v->slip >= 0.0 && v->slip <= v->slip_max)) {
        tt_error_set(err, "slip = %g and slip_max = %g: need 0 <= slip <= slip_max < 1", v->slip, v->slip_max);
        return TT_ERR_INVALID;
    }
    if (!(fabs(slope) < SLOPE_LIMIT)) {
        tt_error_set(err, "slope = %g rad is outside (-89.9, 89.9) deg", slope);
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

/* A soil the contact cannot resolve: no-go for that reason (err says why). */
static tt_status bad_soil(tt_cell *out)
{
    memset(out, 0, sizeof *out);
    out->reason = TT_CELL_BAD_SOIL;
    return TT_OK;
}

/* Steps 2 and 3 of the rule for a wheel carried at the stated slip. */
static tt_status pull_reason(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                             const tt_cell_vehicle *v, double slope, double pull, tt_cell *out, tt_error *err)
{
    const double grade = v->weight * sin(slope);
    if (pull > 0.0 && pull >= grade) {
        out->reason = TT_CELL_GO;
        return TT_OK;
    }
    /* enough: the grade resistance, and some pull (the smallest positive) on level or downhill ground */
    const double enough = fmax(grade, DBL_MIN);
    double best;
    int evaluations = 0, reaches = 0;
    const tt_status st = tt_drawbar_pull_reaches(soil, tyre, model, v->weight * cos(slope), v->slip_max, enough,
                                                 &reaches, &best, &evaluations, err);
    out->evaluations += evaluations;
    if (st < 0)
        return bad_soil(out);
    if (st != TT_OK || !(best > 0.0))
        out->reason = TT_CELL_NO_PULL;
    else
        out->reason = reaches ? TT_CELL_GO : TT_CELL_TOO_STEEP;
    return TT_OK;
}

tt_status tt_cell_eval(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                       const tt_cell_vehicle *vehicle, double slope, int gradeability, tt_cell *out, tt_error *err)
{
    memset(out, 0, sizeof *out);
    tt_status st = check_vehicle(vehicle, slope, err);
    if (st != TT_OK)
        return st;
    if ((st = tt_tyre_validate(tyre, err)) != TT_OK || (st = tt_model_validate(model, err)) != TT_OK)
        return st;
    if (tt_terrain_validate(soil, err) != TT_OK) {
        out->reason = TT_CELL_BAD_SOIL;
        return TT_OK;
    }
    /* vehicle, tyre and model are valid: what fails from here is this
     * cell's soil (values in range that the contact cannot resolve, as a
     * soil so stiff that the load sinks less than 4e-10 m) */
    tt_sinkage s;
    st = tt_sinkage_solve(soil, tyre, model, vehicle->weight * cos(slope), vehicle->slip, 0.0, &s, err);
    if (st < 0)
        return bad_soil(out);
    out->evaluations = s.evaluations;
    out->carried = st == TT_OK;
    if (out->carried) {
        out->sinkage = s.z0;
        out->dp_over_w = s.contact.DP / vehicle->weight;
    }
    if (!gradeability) {
        if (!out->carried) {
            out->reason = TT_CELL_IMMOBILISED;
            return TT_OK;
        }
        return pull_reason(soil, tyre, model, vehicle, slope, s.contact.DP, out, err);
    }
    tt_gradeability g;
    st = tt_gradeability_solve(soil, tyre, model, vehicle->weight, vehicle->slip_max, &g, err);
    if (st < 0)
        return bad_soil(out);
    out->evaluations += g.evaluations;
    out->gradeability = g.slope;
    out->max_dp_over_w = g.level_pull / vehicle->weight;
    out->reason = !out->carried ? TT_CELL_IMMOBILISED : st != TT_OK ? TT_CELL_NO_PULL
                  : slope > g.slope ? TT_CELL_TOO_STEEP : TT_CELL_GO;
    return TT_OK;
}

tt_status tt_cell_draw(const tt_terrain *soil, const tt_cell_spread *spread, uint64_t k, tt_terrain *out,
                       tt_error *err)
{
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    uint64_t state = tt_random_stream(spread->seed, spread->cell, k);
    *out = *soil;
    for (size_t i = 0; i < count; ++i) {
        const double cv = spread->cv[i], mean = tt_param_get(&p[i], soil);
        if (!(cv >= 0.0) || !isfinite(cv)) {
            tt_error_set(err, "the coefficient of variation of %s is %g: it must be >= 0", p[i].key, cv);
            return TT_ERR_INVALID;
        }
        if (cv == 0.0 || !isfinite(mean) || !tt_terrain_param_applies(soil->law, &p[i]))
            continue;
        /* lognormal: sigma^2 = ln(1 + cv^2) and a mean of the value */
        const double sigma = sqrt(log1p(cv * cv));
        int drawn = 0;
        for (int d = 0; d < DRAWS_PER_VALUE && !drawn; ++d) {
            const double z = tt_random_normal(&state);
            const double v = spread->lognormal ? mean * exp(sigma * z - 0.5 * sigma * sigma) : mean * (1.0 + cv * z);
            if (tt_param_check(&p[i], v, NULL) == TT_OK) {
                tt_param_set(&p[i], out, v);
                drawn = 1;
            }
        }
        if (!drawn) {
            tt_error_set(err, "%s = %g with a coefficient of variation of %g: %d draws in a row fell outside its "
                              "range", p[i].key, mean, cv, DRAWS_PER_VALUE);
            return TT_ERR_INVALID;
        }
    }
    return tt_terrain_validate(out, err);
}
