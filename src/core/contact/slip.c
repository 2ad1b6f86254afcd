/* Slip conventions (MODEL.md 4) and the slip a slip-dependent sinkage
 * exponent reads (docs/steering.md). */
#include "contact/slip.h"

#include <math.h>

double tt_slip_speed_ratio(double slip)
{
    return slip >= 0.0 ? 1.0 - slip : 1.0 / (1.0 + slip);
}

double tt_slip_from_skid(double skid)
{
    return -skid / (1.0 + skid);
}

double tt_exponent_slip(const tt_model *model, const tt_kinematics *kin)
{
    if (model->slip_sinkage != TT_SLIP_SINKAGE_TOTAL || (kin->slip_angle == 0.0 && !kin->has_lateral_slip))
        return kin->slip;
    if (kin->slip <= -1.0)
        return -1.0; /* locked: |v| / (r omega) is infinite */
    const double kappa = tt_slip_speed_ratio(kin->slip);
    const double q = hypot(kappa, kin->has_lateral_slip ? kin->lateral_slip : kappa * tan(kin->slip_angle));
    return q <= 1.0 ? 1.0 - q : 1.0 / q - 1.0;
}

double tt_lateral_slip_ratio(const tt_kinematics *kin)
{
    if (kin->slip_angle == 0.0 && !kin->has_lateral_slip)
        return 0.0;
    if (kin->slip <= -1.0)
        return fabs(sin(kin->slip_angle));
    const double kappa = tt_slip_speed_ratio(kin->slip);
    const double lateral = kin->has_lateral_slip ? kin->lateral_slip : kappa * tan(kin->slip_angle);
    return fabs(lateral) / fmax(1.0, hypot(kappa, lateral));
}
