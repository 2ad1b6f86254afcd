/* The options that place one wheel on the soil, shared by contact and
 * sinkage: --slip or --skid, --rut, --slip-angle (wheel_options.c). */
#ifndef TT_CLI_WHEEL_OPTIONS_H
#define TT_CLI_WHEEL_OPTIONS_H

#include "cli.h"

/* Their ids, above any command's own. */
enum { CLI_WHEEL_SLIP = 100, CLI_WHEEL_SKID, CLI_WHEEL_RUT, CLI_WHEEL_SLIP_ANGLE };

/* The option rows: --slip and --skid, then --rut (rut_help ends its help
 * text) and --slip-angle. */
#define CLI_WHEEL_SLIP_ROWS                                                                            \
    {"--slip", "I", CLI_NUMBER, -1.0, 1.0, 0, CLI_NO_TABLE, NULL, CLI_SLIP_HELP, CLI_WHEEL_SLIP},     \
    {"--skid", "S", CLI_NUMBER, 0.0, 1e6, 0, CLI_NO_TABLE, NULL, CLI_SKID_HELP, CLI_WHEEL_SKID}
#define CLI_WHEEL_PLACE_ROWS(rut_help)                                                                 \
    {"--rut", "ZU,PU", CLI_TEXT, 0, 0, 0, CLI_NO_TABLE, NULL, CLI_RUT_HELP rut_help, CLI_WHEEL_RUT},  \
    {"--slip-angle", "DEG", CLI_NUMBER, -CLI_SLIP_ANGLE_MAX, CLI_SLIP_ANGLE_MAX, 0, CLI_NO_TABLE, NULL, \
     CLI_SLIP_ANGLE_HELP, CLI_WHEEL_SLIP_ANGLE}

typedef struct cli_wheel {
    double slip;           /* driving slip (a --skid converted) */
    double slip_angle_deg; /* [deg] */
    int has_rut, has_slip_angle;
    int given; /* CLI_WHEEL_SLIP or CLI_WHEEL_SKID when one was given */
    tt_terrain_state rut;
} cli_wheel;

/* Takes opt into w when it is one of these: 1 taken, -1 refused (said), 0
 * not one of them. */
int cli_wheel_option(cli_wheel *w, const cli_option *opt, const cli_value *v);

/* The kinematics at hub sinkage z0 [m] (0: the load balance finds it). */
tt_kinematics cli_wheel_kinematics(const cli_wheel *w, double z0);

#endif
