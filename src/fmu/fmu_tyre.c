/* The tyre FMU: forces at the hub sinkage and speeds it is given.
 * Stateless between steps apart from the pneumatic warm start, so any
 * communication step works; outputs follow the inputs directly. */
#include <math.h>

#include "fmu_common_variables.h"
#include "fmu_support.h"

enum {
    HUB_SINKAGE, HUB_HEIGHT, SPEED, OMEGA, FZ, FX, MY, SLIP, SOIL_SINKAGE, THETA_F, THETA_R, R_STAR, THRUST,
    FY, MZ, SLIP_ANGLE, LATERAL_SPEED, SLIP_ANGLE_OUT
};

#define BETA_MAX TT_SLIP_ANGLE_MAX_RAD

static const fmu_variable variables[] = {
    FMU_TERRAIN_TYRE_STAGE_VARIABLES,
    {"use_hub_height", FMU_BOOLEAN, FMU_PARAMETER, FMU_AT_FLAG, NULL, FMU_FLAG_USE_HEIGHT, NULL,
     "true: the input is hub_height above the undisturbed surface (z0 = r - height); false: hub_sinkage", 0, 0},
    FMU_IN("hub_sinkage", HUB_SINKAGE, "m", -10.0, 10.0, "hub sinkage z0 below the undisturbed surface (<= 0: no contact)"),
    FMU_IN("hub_height", HUB_HEIGHT, "m", -10.0, 20.0, "hub height above the undisturbed surface (with use_hub_height)"),
    FMU_IN("speed", SPEED, "m/s", -1e3, 1e3, "forward speed of the hub v"),
    FMU_IN("omega", OMEGA, "rad/s", -1e4, 1e4, "wheel angular speed"),
    FMU_OUT("Fz", FZ, "N", "force of the soil on the wheel, ISO 8855 z (up): the load carried"),
    FMU_OUT("Fx", FX, "N", "force of the soil on the wheel, ISO 8855 x (forward): the drawbar pull"),
    FMU_OUT("My", MY, "N.m", "moment of the soil on the wheel about its axle, ISO 8855 y (left): -M, negative "
                             "against a wheel spinning forward"),
    FMU_OUT("slip", SLIP, NULL, "slip ratio [-]"),
    FMU_OUT("soil_sinkage", SOIL_SINKAGE, "m", "rut depth: deepest point of the loaded profile"),
    FMU_OUT("theta_f", THETA_F, "rad", "entry angle"),
    FMU_OUT("theta_r", THETA_R, "rad", "exit angle"),
    FMU_OUT("r_star", R_STAR, "m", "substitute-circle radius of the pneumatic tyre (r when rigid)"),
    FMU_OUT("thrust", THRUST, "N", "gross thrust"),
    /* steering (docs/steering.md), ISO 8855 wheel axes: x heading, y left, z up */
    FMU_IN("slip_angle", SLIP_ANGLE, "rad", -BETA_MAX, BETA_MAX,
           "slip angle beta from the wheel's heading to the hub's velocity, > 0 moving left"),
    {"use_lateral_speed", FMU_BOOLEAN, FMU_PARAMETER, FMU_AT_FLAG, NULL, FMU_FLAG_USE_LATERAL_SPEED, NULL,
     "true: the slip angle is atan(lateral_speed / |speed|) (speed at least the vehicle's slip speed); "
     "false: the input slip_angle", 0, 0},
    FMU_IN("lateral_speed", LATERAL_SPEED, "m/s", -1e3, 1e3, "lateral speed of the hub v_y, left positive (with use_lateral_speed)"),
    FMU_OUT("Fy", FY, "N", "force of the soil on the wheel, ISO 8855 y (left): lateral shear and side-wall "
                           "bulldozing"),
    FMU_OUT("Mz", MZ, "N.m", "moment of the soil on the wheel, ISO 8855 z (up), about the vertical through the "
                             "hub's foot: the aligning moment"),
    FMU_OUT("slip_angle_used", SLIP_ANGLE_OUT, "rad", "the slip angle the forces were computed at"),
    FMU_PAR("soil.gamma", FMU_AT_SOIL, "gamma", "N/m3", "soil unit weight (side-wall bulldozing)"),
};

static void defaults(fmu_instance *inst)
{
    inst->real[HUB_SINKAGE] = 0.05;
    inst->real[HUB_HEIGHT] = 0.35;
    inst->real[SPEED] = 1.0;
    inst->real[OMEGA] = 2.5;
}

/* The contact at the inputs of a wheel rolling forward (speed >= 0 or
 * omega >= 0); *sign is -1 when the inputs were mirrored from a wheel
 * rolling backward (both negative): turned by 180 degrees about the
 * vertical, its speeds and spin change sign, and so do F_x, F_y and M_y,
 * while F_z and M_z stay. */
static fmi2Status forward_contact(fmu_instance *inst, double z0, tt_contact *c, double *slip, double *beta,
                                  double *sign)
{
    const double r = inst->tyre.radius, slip_speed = tt_vehicle_default().slip_speed;
    *sign = inst->real[SPEED] < 0.0 && inst->real[OMEGA] < 0.0 ? -1.0 : 1.0;
    const double v = *sign * inst->real[SPEED], omega = *sign * inst->real[OMEGA];
    const double vy = *sign * inst->real[LATERAL_SPEED];
    *slip = tt_slip_from_speeds(v, omega, r, slip_speed);
    tt_kinematics kin = tt_kinematics_at(z0, *slip);
    if (inst->flag[FMU_FLAG_USE_LATERAL_SPEED]) {
        /* the angle held within the contact's range; the sliding rate from
         * the speeds themselves, so a spinning wheel sliding sideways at
         * standstill still slides (kappa tan(beta) would be 0 there) */
        *beta = fmax(-BETA_MAX, fmin(BETA_MAX, atan(vy / fmax(fabs(v), slip_speed))));
        kin.has_lateral_slip = fabs(r * omega) > 0.0;
        kin.lateral_slip = kin.has_lateral_slip ? vy / (r * omega) : 0.0;
    } else {
        *beta = inst->real[SLIP_ANGLE];
    }
    kin.slip_angle = *beta;
    kin.r_star_guess = inst->r_star;
    kin.r_star_slope = inst->r_star > 0.0 ? inst->r_star_slope : 0.0;
    tt_error err;
    const tt_status st = tt_contact_evaluate(&inst->terrain.soil, &inst->tyre, &inst->tmodel, &kin, c, &err);
    if (st < 0) {
        fmu_log(inst, fmi2Error, "logStatusError", "%s", err.message);
        return fmi2Error;
    }
    return fmi2OK;
}

static fmi2Status outputs(fmu_instance *inst)
{
    const double r = inst->tyre.radius;
    const double z0 = inst->flag[FMU_FLAG_USE_HEIGHT] ? r - inst->real[HUB_HEIGHT] : inst->real[HUB_SINKAGE];
    for (int k = FZ; k <= THRUST; ++k)
        inst->real[k] = 0.0;
    inst->real[FY] = inst->real[MZ] = 0.0;
    inst->real[R_STAR] = r;
    inst->real[SLIP] = tt_slip_from_speeds(inst->real[SPEED], inst->real[OMEGA], r, tt_vehicle_default().slip_speed);
    inst->real[SLIP_ANGLE_OUT] = inst->flag[FMU_FLAG_USE_LATERAL_SPEED] ? 0.0 : inst->real[SLIP_ANGLE];
    if (!(z0 > 0.0))
        return fmi2OK; /* in the air */
    if (z0 > r) {
        fmu_log(inst, fmi2Error, "logStatusError", "hub sinkage %g m is deeper than the tyre radius %g m", z0, r);
        return fmi2Error;
    }
    tt_contact c;
    double slip, beta, sign;
    if (forward_contact(inst, z0, &c, &slip, &beta, &sign) != fmi2OK)
        return fmi2Error;
    if (c.r_star > r) {
        inst->r_star = c.r_star;
        inst->r_star_slope = c.r_star_slope;
    }
    inst->real[SLIP] = slip;
    inst->real[SLIP_ANGLE_OUT] = beta;
    inst->real[FZ] = c.W;
    inst->real[FX] = sign * c.DP;
    inst->real[MY] = -sign * c.M; /* ISO 8855, as every output: M_y = -M (docs/steering.md) */
    inst->real[SOIL_SINKAGE] = c.soil_sinkage;
    inst->real[THETA_F] = c.theta_f;
    inst->real[THETA_R] = c.theta_r;
    inst->real[R_STAR] = c.r_star;
    inst->real[THRUST] = sign * c.thrust;
    inst->real[FY] = sign * c.Fy;
    inst->real[MZ] = c.Mz;
    return fmi2OK;
}

static fmi2Status initialize(fmu_instance *inst)
{
    inst->r_star = inst->r_star_slope = 0.0;
    return outputs(inst);
}

static fmi2Status step(fmu_instance *inst, double t, double h)
{
    (void)t;
    (void)h;
    return outputs(inst);
}

const fmu_model fmu_this_model = {
    "terratyre_tyre",
    "terratyre off-road tyre on soft terrain: forces at a given hub sinkage and wheel speeds (MODEL.md 2-10)",
    variables,
    sizeof variables / sizeof variables[0],
    1.0,
    0.01,
    defaults,
    initialize,
    step,
    outputs,
    1, /* stateless: the forces follow the inputs without a step */
};
