/* The table of model choices, made from the lists in the headers. */
#include "terratyre/choice.h"

#include <stdio.h>
#include <string.h>

#include "terratyre/fit.h"
#include "terratyre/model.h"
#include "terratyre/path.h"
#include "terratyre/quarter_car.h"
#include "terratyre/terrain.h"

#define CHOICE_NAME(name, text, description) text,
#define CHOICE_DESCRIPTION(name, text, description) description,
#define NAMES(list, stem)                                                                      \
    static const char *const stem##_names[] = {list(CHOICE_NAME)};                             \
    static const char *const stem##_descriptions[] = {list(CHOICE_DESCRIPTION)};

NAMES(TT_PRESSURE_LIST, pressure)
NAMES(TT_EXIT_LIST, exit)
NAMES(TT_THETA_M_LIST, theta_m)
NAMES(TT_BASE_SHEAR_LIST, base_shear)
NAMES(TT_STAGE_LIST, stage)
NAMES(TT_LAW_LIST, law)
NAMES(TT_QC_MODE_LIST, mode)
NAMES(TT_TORQUE_KIND_LIST, kind)
NAMES(TT_WHEEL_TORQUE_LIST, wheel_torque)
NAMES(TT_INTEGRATOR_LIST, integrator)
NAMES(TT_MATH_LIST, math)
NAMES(TT_BRAKING_LIST, braking)
NAMES(TT_FIT_KIND_LIST, fit_kind)
NAMES(TT_FIT_LOSS_LIST, fit_loss)
NAMES(TT_FIT_TARGET_LIST, fit_target)
NAMES(TT_PROFILE_LIST, profile)
NAMES(TT_LATERAL_SHEAR_LIST, lateral_shear)
NAMES(TT_BULLDOZING_LIST, bulldozing)

#define ROW(key, what, stem, count) {key, what, count, stem##_names, stem##_descriptions}
static const tt_choice_info table[TT_CHOICE_COUNT] = {
    ROW("pressure", "pressure distribution around the wheel", pressure, TT_PRESSURE_COUNT),
    ROW("exit", "exit (rear contact) angle", exit, TT_EXIT_COUNT),
    ROW("theta_m", "reference of the angle of maximum stress", theta_m, TT_THETA_M_COUNT),
    ROW("base_shear", "shear on the tread base", base_shear, TT_BASE_SHEAR_COUNT),
    ROW("stage", "the report's model stage", stage, TT_STAGE_COUNT),
    ROW("law", "pressure-sinkage law", law, TT_LAW_COUNT),
    ROW("mode", "quarter-car run mode", mode, TT_QC_MODE_COUNT),
    ROW("kind", "torque input", kind, TT_TORQUE_KIND_COUNT),
    ROW("wheel_torque", "resisting torque on the wheel", wheel_torque, TT_WHEEL_TORQUE_COUNT),
    ROW("integrator", "quarter-car integrator", integrator, TT_INTEGRATOR_COUNT),
    ROW("math", "kernels of exp, log, expm1, sincos over the nodes", math, TT_MATH_COUNT),
    ROW("braking", "negative slip with the Wong-Reece distribution", braking, TT_BRAKING_COUNT),
    ROW("data_kind", "kind of measured data a fit reads", fit_kind, TT_FIT_KIND_COUNT),
    ROW("loss", "loss of a fit on the standardised residuals", fit_loss, TT_FIT_LOSS_COUNT),
    ROW("target", "measured quantity a fit matches", fit_target, TT_TARGET_COUNT),
    ROW("profile", "ground profile along the path", profile, TT_PROFILE_COUNT),
    ROW("lateral_shear", "shear under combined slip (slip angle)", lateral_shear, TT_LATERAL_SHEAR_COUNT),
    ROW("bulldozing", "side-wall bulldozing under a slip angle", bulldozing, TT_BULLDOZING_COUNT),
};

const tt_choice_info *tt_choices(size_t *count)
{
    if (count)
        *count = TT_CHOICE_COUNT;
    return table;
}

const tt_choice_info *tt_choice(tt_choice_id id)
{
    return (unsigned)id < TT_CHOICE_COUNT ? &table[id] : NULL;
}

int tt_choice_lookup(const tt_choice_info *choice, const char *name)
{
    for (int i = 0; i < choice->count; ++i)
        if (strcmp(choice->names[i], name) == 0)
            return i;
    return -1;
}

const char *tt_choice_name(const tt_choice_info *choice, int value)
{
    return value >= 0 && value < choice->count ? choice->names[value] : "unknown";
}

size_t tt_choice_names(const tt_choice_info *choice, const char *sep, char *buf, size_t size)
{
    size_t need = 0;
    if (size)
        buf[0] = '\0';
    for (int i = 0; i < choice->count; ++i) {
        const int n = snprintf(buf ? buf + (need < size ? need : size) : NULL,
                               need < size ? size - need : 0, "%s%s", i ? sep : "", choice->names[i]);
        need += n > 0 ? (size_t)n : 0;
    }
    return need;
}
