/* The measured rows of a fit: their checks and the model's prediction of
 * each (terratyre/fit.h). */
#include "terratyre/fit.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "terratyre/contact.h"
#include "terratyre/sinkage.h"

#include "base/choice_table.h"
#include "base/constants.h"
#include "base/error.h"
#include "fit/fit_choices.h"

TT_CHOICE_TABLE(tt_choice_fit_kind, TT_FIT_KIND_LIST, "data_kind", "kind of measured data a fit reads")
TT_CHOICE_TABLE(tt_choice_fit_loss, TT_FIT_LOSS_LIST, "loss", "loss of a fit on the standardised residuals")
TT_CHOICE_TABLE(tt_choice_fit_target, TT_FIT_TARGET_LIST, "target", "measured quantity a fit matches")

const char *tt_fit_kind_name(tt_fit_kind kind)
{
    return tt_choice_name(&tt_choice_fit_kind, (int)kind);
}

const char *tt_fit_loss_name(tt_fit_loss loss)
{
    return tt_choice_name(&tt_choice_fit_loss, (int)loss);
}

const char *tt_fit_target_name(tt_fit_target target)
{
    return tt_choice_name(&tt_choice_fit_target, (int)target);
}

tt_fit_row tt_fit_row_empty(tt_fit_kind kind)
{
    tt_fit_row row;
    memset(&row, 0, sizeof row);
    row.kind = kind;
    row.slip = row.load = row.sinkage = row.width = row.unload_from = NAN;
    row.slip_angle = 0.0;
    row.normal = row.displacement = NAN;
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        row.measured[t] = NAN;
        row.sigma[t] = 1.0;
    }
    return row;
}

int tt_fit_row_has_target(const tt_fit_row *row, tt_fit_target t)
{
    switch (row->kind) {
    case TT_FIT_WHEEL:
        return t == TT_TARGET_DP || t == TT_TARGET_TORQUE || t == TT_TARGET_FY ||
               (t == TT_TARGET_SINKAGE && isfinite(row->load)) ||
               (t == TT_TARGET_LOAD && !isfinite(row->load));
    case TT_FIT_PLATE:
        return t == TT_TARGET_PRESSURE;
    case TT_FIT_SHEAR:
        return t == TT_TARGET_SHEAR;
    }
    return 0;
}

static tt_status row_error(tt_error *err, const char *what)
{
    tt_error_set(err, "%s", what);
    return TT_ERR_INVALID;
}

tt_status tt_fit_row_check(const tt_fit_row *row, tt_error *err)
{
    char what[256];
    if ((unsigned)row->kind >= TT_FIT_KIND_COUNT)
        return row_error(err, "unknown kind of row");
    if (row->group < 0)
        return row_error(err, "the group must be >= 0");
    switch (row->kind) {
    case TT_FIT_WHEEL:
        if (!(row->slip >= -1.0 && row->slip <= 1.0)) {
            snprintf(what, sizeof what, "slip = %g is outside [-1, 1]", row->slip);
            return row_error(err, what);
        }
        if (!(fabs(row->slip_angle) <= TT_SLIP_ANGLE_MAX_RAD)) {
            snprintf(what, sizeof what, "slip angle = %g deg is outside [-%g, %g] deg",
                     row->slip_angle * 180.0 / TT_PI, TT_SLIP_ANGLE_MAX_DEG, TT_SLIP_ANGLE_MAX_DEG);
            return row_error(err, what);
        }
        if (isfinite(row->load) == isfinite(row->sinkage))
            return row_error(err, "a wheel row needs either a load or a hub sinkage as its input, not both");
        if (isfinite(row->load) ? !(row->load > 0.0) : !(row->sinkage > 0.0)) {
            snprintf(what, sizeof what, "%s = %g must be positive", isfinite(row->load) ? "load" : "sinkage",
                     isfinite(row->load) ? row->load : row->sinkage);
            return row_error(err, what);
        }
        break;
    case TT_FIT_PLATE:
        if (!(row->width > 0.0 && isfinite(row->width))) {
            snprintf(what, sizeof what, "plate width = %g m must be positive", row->width);
            return row_error(err, what);
        }
        if (!(row->sinkage >= 0.0 && isfinite(row->sinkage))) {
            snprintf(what, sizeof what, "sinkage = %g m must be >= 0", row->sinkage);
            return row_error(err, what);
        }
        if (!isnan(row->unload_from) && !(row->unload_from >= row->sinkage && isfinite(row->unload_from))) {
            snprintf(what, sizeof what, "unloading from z_u = %g m, below the sinkage %g m", row->unload_from,
                     row->sinkage);
            return row_error(err, what);
        }
        break;
    case TT_FIT_SHEAR:
        if (!(row->normal >= 0.0 && isfinite(row->normal)) ||
            !(row->displacement >= 0.0 && isfinite(row->displacement))) {
            snprintf(what, sizeof what, "normal stress %g Pa and displacement %g m must be finite and >= 0",
                     row->normal, row->displacement);
            return row_error(err, what);
        }
        break;
    }
    for (int t = 0; t < TT_TARGET_COUNT; ++t) {
        if (isnan(row->measured[t]))
            continue;
        if (!tt_fit_row_has_target(row, (tt_fit_target)t)) {
            snprintf(what, sizeof what, "a %s row cannot be fitted to %s", tt_fit_kind_name(row->kind),
                     tt_fit_target_name((tt_fit_target)t));
            return row_error(err, what);
        }
        if (!isfinite(row->measured[t]) || !(row->sigma[t] > 0.0 && isfinite(row->sigma[t]))) {
            snprintf(what, sizeof what, "%s = %g with sigma %g: the value must be finite and sigma positive",
                     tt_fit_target_name((tt_fit_target)t), row->measured[t], row->sigma[t]);
            return row_error(err, what);
        }
    }
    return TT_OK;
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
        tt_kinematics kin = tt_kinematics_at(isfinite(row->load) ? 0.0 : row->sinkage, row->slip);
        kin.slip_angle = row->slip_angle;
        if (isfinite(row->load)) {
            tt_sinkage sink;
            st = tt_sinkage_solve_kin(soil, &problem->tyre, &problem->model, &kin, row->load, 0.0, &sink, err);
            if (st == TT_IMMOBILISED) {
                tt_error_set(err, "the wheel is immobilised: %.4g N is more than the %.4g N the soil carries "
                                  "within the sinkage limit",
                             row->load, sink.max_load);
                return TT_ERR_DOMAIN;
            }
            contact = sink.contact;
            prediction[TT_TARGET_SINKAGE] = sink.z0;
        } else {
            st = tt_contact_evaluate(soil, &problem->tyre, &problem->model, &kin, &contact, err);
            prediction[TT_TARGET_LOAD] = contact.W;
        }
        if (st < 0)
            return st;
        prediction[TT_TARGET_DP] = contact.DP;
        prediction[TT_TARGET_TORQUE] = contact.M;
        prediction[TT_TARGET_FY] = contact.Fy;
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

double tt_fit_wheel_frame_slip(double travel_speed, double rim_speed, double slip_angle)
{
    const double along = travel_speed * cos(slip_angle);
    if (rim_speed >= along)
        return rim_speed > 0.0 ? 1.0 - along / rim_speed : 0.0;
    return rim_speed / along - 1.0;
}

double tt_fit_slip_angle_rad(double degrees)
{
    return degrees * TT_PI / 180.0; /* the CLI's --slip-angle conversion */
}

#define COLUMN_ENTRY(name, key, aliases) {key, aliases},
static const tt_fit_column columns[] = {TT_FIT_COLUMN_LIST(COLUMN_ENTRY)};

const tt_fit_column *tt_fit_columns(size_t *count)
{
    *count = sizeof columns / sizeof columns[0];
    return columns;
}
