/* The options that place one wheel: slip or skid, a rut, a slip angle. */
#include "wheel_options.h"

#include <math.h>

int cli_wheel_option(cli_wheel *w, const cli_option *opt, const cli_value *v)
{
    switch (opt->id) {
    case CLI_WHEEL_SLIP:
    case CLI_WHEEL_SKID:
        if (w->given && w->given != opt->id) {
            cli_error("give --slip (a driven wheel) or --skid (a towed one), not both");
            return -1;
        }
        w->given = opt->id;
        w->slip = opt->id == CLI_WHEEL_SLIP ? v->number : tt_slip_from_skid(v->number);
        return 1;
    case CLI_WHEEL_RUT:
        w->has_rut = 1;
        return cli_rut(v->text, &w->rut) == 0 ? 1 : -1;
    case CLI_WHEEL_SLIP_ANGLE:
        w->has_slip_angle = 1;
        w->slip_angle_deg = v->number;
        return 1;
    default:
        return 0;
    }
}

tt_kinematics cli_wheel_kinematics(const cli_wheel *w, double z0)
{
    tt_kinematics kin = tt_kinematics_at(z0, w->slip);
    kin.terrain_state = w->has_rut ? &w->rut : NULL;
    kin.slip_angle = w->slip_angle_deg * M_PI / 180.0;
    return kin;
}
