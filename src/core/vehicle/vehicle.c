/* The quarter car's vehicle parameters (MODEL.md section 11). */
#include <stddef.h>

#include "terratyre/quarter_car.h"

#include "base/choice_table.h"
#include "vehicle/vehicle_choices.h"

TT_CHOICE_TABLE(tt_choice_qc_mode, TT_QC_MODE_LIST, "mode", "quarter-car run mode")
TT_CHOICE_TABLE(tt_choice_torque_kind, TT_TORQUE_KIND_LIST, "kind", "torque input")
TT_CHOICE_TABLE(tt_choice_wheel_torque, TT_WHEEL_TORQUE_LIST, "wheel_torque", "resisting torque on the wheel")
TT_CHOICE_TABLE(tt_choice_integrator, TT_INTEGRATOR_LIST, "integrator", "quarter-car integrator")

#define FIELD(name) offsetof(tt_vehicle, name)

static const tt_param_info params[] = {
    {"body_mass", "kg", FIELD(body_mass), 0.0, 1e6, TT_PARAM_LO_OPEN, "quarter-car body mass M_q", NULL, 0},
    {"wheel_mass", "kg", FIELD(wheel_mass), 0.0, 1e6, TT_PARAM_LO_OPEN, "wheel mass M_w", NULL, 0},
    {"spring", "N/m", FIELD(spring), 0.0, 1e9, TT_PARAM_LO_OPEN, "suspension stiffness K_z", NULL, 0},
    {"damper", "N s/m", FIELD(damper), 0.0, 1e8, 0, "suspension damping C_z", NULL, 0},
    {"inertia", "kg m^2", FIELD(inertia), 0.0, 1e4, TT_PARAM_LO_OPEN, "wheel spin inertia I", NULL, 0},
    {"air_density", "kg/m^3", FIELD(air_density), 0.0, 100.0, 0, "air density", NULL, 0},
    {"frontal_area", "m^2", FIELD(frontal_area), 0.0, 100.0, 0, "frontal area A", NULL, 0},
    {"drag_coefficient", "-", FIELD(drag_coefficient), 0.0, 10.0, 0, "drag coefficient C_d", NULL, 0},
    {"gravity", "m/s^2", FIELD(gravity), 0.0, 100.0, 0, "gravitational acceleration", NULL, 0},
    {"slip_speed", "m/s", FIELD(slip_speed), 0.0, 10.0, TT_PARAM_LO_OPEN,
     "speed below which the slip is regularised", NULL, 0},
};

tt_vehicle tt_vehicle_default(void)
{
    const tt_vehicle v = {
        .body_mass = 500.0,
        .wheel_mass = 60.0,
        .spring = 30e3,
        .damper = 2.5e3,
        .inertia = 1.0,
        .air_density = 1.225,
        .frontal_area = 0.7,
        .drag_coefficient = 0.4,
        .gravity = 9.81,
        .slip_speed = 0.01,
    };
    return v;
}

const tt_param_info *tt_vehicle_params(size_t *count)
{
    if (count)
        *count = sizeof params / sizeof params[0];
    return params;
}

tt_status tt_vehicle_validate(const tt_vehicle *vehicle, tt_error *err)
{
    return tt_param_check_all(params, sizeof params / sizeof params[0], vehicle, err);
}
