/* The applied torque of the quarter car (MODEL.md section 11). */
#include <math.h>

#include "base/error.h"
#include "vehicle/torque_input.h"

tt_status tt_torque_validate(const tt_torque_input *in, tt_error *err)
{
    if (!isfinite(in->value) || !isfinite(in->rate) || !isfinite(in->target_slip) ||
        !isfinite(in->kp) || !isfinite(in->ki)) {
        tt_error_set(err, "torque input values must be finite numbers");
        return TT_ERR_INVALID;
    }
    switch (in->kind) {
    case TT_TORQUE_CONSTANT:
        return TT_OK;
    case TT_TORQUE_RAMP:
    case TT_TORQUE_TRACTION:
        if (!(in->limit > 0.0) || !isfinite(in->limit)) {
            tt_error_set(err, "torque limit = %g N m must be a positive finite torque", in->limit);
            return TT_ERR_INVALID;
        }
        if (in->kind == TT_TORQUE_TRACTION && !(in->target_slip > -1.0 && in->target_slip < 1.0)) {
            tt_error_set(err, "target slip = %g is outside (-1, 1)", in->target_slip);
            return TT_ERR_INVALID;
        }
        return TT_OK;
    case TT_TORQUE_SERIES:
        if (in->count < 1 || !in->times || !in->torques) {
            tt_error_set(err, "a torque series needs at least one (time, torque) point");
            return TT_ERR_INVALID;
        }
        for (size_t i = 0; i < in->count; ++i) {
            if (!isfinite(in->times[i]) || !isfinite(in->torques[i])) {
                tt_error_set(err, "torque series point %zu is not finite", i + 1);
                return TT_ERR_INVALID;
            }
            if (i > 0 && !(in->times[i] > in->times[i - 1])) {
                tt_error_set(err, "torque series times must increase: point %zu (t = %g s) follows t = %g s",
                             i + 1, in->times[i], in->times[i - 1]);
                return TT_ERR_INVALID;
            }
        }
        return TT_OK;
    }
    tt_error_set(err, "torque kind %d is not constant, ramp, series or traction", (int)in->kind);
    return TT_ERR_INVALID;
}

/* The series' segment [times[lo], times[lo + 1]] holding t (count >= 2;
 * the first or last beyond the ends). */
static size_t series_segment(const tt_torque_input *in, double t)
{
    size_t lo = 0, hi = in->count - 1;
    while (hi - lo > 1) {
        const size_t mid = (lo + hi) / 2;
        if (in->times[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

static double series_torque(const tt_torque_input *in, double t)
{
    if (t <= in->times[0])
        return in->torques[0];
    if (t >= in->times[in->count - 1])
        return in->torques[in->count - 1];
    const size_t lo = series_segment(in, t), hi = lo + 1;
    const double f = (t - in->times[lo]) / (in->times[hi] - in->times[lo]);
    return in->torques[lo] + f * (in->torques[hi] - in->torques[lo]);
}

double tt_torque_step_limit(const tt_torque_input *in, double t)
{
    const size_t n = in->count;
    if (in->kind != TT_TORQUE_SERIES || n < 2 || t >= in->times[n - 1])
        return INFINITY;
    const size_t lo = series_segment(in, t);
    double scale = in->times[lo + 1] - in->times[lo];
    if (lo > 0)
        scale = fmin(scale, in->times[lo] - in->times[lo - 1]);
    if (lo + 2 < n)
        scale = fmin(scale, in->times[lo + 2] - in->times[lo + 1]);
    return fmax(0.0, in->times[0] - t) + 0.25 * scale;
}

double tt_torque_demand(const tt_torque_input *in, double slip_integral, double slip)
{
    return in->kp * (in->target_slip - slip) + in->ki * slip_integral;
}

double tt_torque_value(const tt_torque_input *in, double t, double slip_integral, double slip)
{
    switch (in->kind) {
    case TT_TORQUE_CONSTANT:
        return in->value;
    case TT_TORQUE_RAMP:
        return fmin(in->value + in->rate * t, in->limit);
    case TT_TORQUE_SERIES:
        return series_torque(in, t);
    case TT_TORQUE_TRACTION:
        return fmin(fmax(tt_torque_demand(in, slip_integral, slip), 0.0), in->limit);
    }
    return 0.0;
}
