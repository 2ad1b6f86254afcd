/* Every choice list of the core in one table, in tt_choice_id order: the
 * command line, the readers, the FMUs and the help text look them up here.
 * The only unit that sees every layer's lists, so it sits above them. */
#include "terratyre/choice.h"

#include "contact/model_choices.h"
#include "fit/fit_choices.h"
#include "numerics/vector_math.h"
#include "soil/pressure_law.h"
#include "vehicle/vehicle_choices.h"

static const tt_choice_info *const table[TT_CHOICE_COUNT] = {
    [TT_CHOICE_PRESSURE] = &tt_choice_pressure,
    [TT_CHOICE_EXIT] = &tt_choice_exit,
    [TT_CHOICE_THETA_M] = &tt_choice_theta_m,
    [TT_CHOICE_BASE_SHEAR] = &tt_choice_base_shear,
    [TT_CHOICE_STAGE] = &tt_choice_stage,
    [TT_CHOICE_LAW] = &tt_choice_law,
    [TT_CHOICE_QC_MODE] = &tt_choice_qc_mode,
    [TT_CHOICE_TORQUE_KIND] = &tt_choice_torque_kind,
    [TT_CHOICE_WHEEL_TORQUE] = &tt_choice_wheel_torque,
    [TT_CHOICE_INTEGRATOR] = &tt_choice_integrator,
    [TT_CHOICE_MATH] = &tt_choice_math,
    [TT_CHOICE_BRAKING] = &tt_choice_braking,
    [TT_CHOICE_FIT_KIND] = &tt_choice_fit_kind,
    [TT_CHOICE_FIT_LOSS] = &tt_choice_fit_loss,
    [TT_CHOICE_FIT_TARGET] = &tt_choice_fit_target,
    [TT_CHOICE_PROFILE] = &tt_choice_profile,
    [TT_CHOICE_LATERAL_SHEAR] = &tt_choice_lateral_shear,
    [TT_CHOICE_BULLDOZING] = &tt_choice_bulldozing,
    [TT_CHOICE_SLIP_SINKAGE] = &tt_choice_slip_sinkage,
    [TT_CHOICE_WALL_FRICTION] = &tt_choice_wall_friction,
};

const tt_choice_info *const *tt_choices(size_t *count)
{
    if (count)
        *count = TT_CHOICE_COUNT;
    return table;
}

const tt_choice_info *tt_choice(tt_choice_id id)
{
    return (unsigned)id < TT_CHOICE_COUNT ? table[id] : NULL;
}
