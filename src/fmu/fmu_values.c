/* Getting and setting an FMU's variables (fmi2Get/Set Real, Integer,
 * Boolean, String): each checked against its type, causality and phase;
 * outputs recomputed from the inputs when they are read. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fmu_support.h"

static fmu_instance *as_instance(fmi2Component c)
{
    return (fmu_instance *)c;
}

static const fmu_variable *variable(fmu_instance *inst, fmi2ValueReference vr, fmu_type type)
{
    if (vr >= inst->model->count) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "value reference %u does not exist", vr);
        return NULL;
    }
    const fmu_variable *v = &inst->model->variables[vr];
    if (v->type != type) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "value reference %u (%s) is not of the type asked for", vr,
                v->name);
        return NULL;
    }
    return v;
}

/* may this variable be set now? */
static int settable(fmu_instance *inst, const fmu_variable *v)
{
    if (v->causality == FMU_OUTPUT) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "%s is an output and cannot be set", v->name);
        return 0;
    }
    if (v->causality == FMU_PARAMETER && inst->phase != FMU_INSTANTIATED && inst->phase != FMU_INITIALIZATION) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "%s is a fixed parameter: set it before initialisation ends",
                v->name);
        return 0;
    }
    if (inst->phase == FMU_TERMINATED || inst->phase == FMU_FAILED) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "cannot set %s after the run ended", v->name);
        return 0;
    }
    return 1;
}

/* Outputs follow the inputs (direct feedthrough for the tyre).  In
 * Initialization Mode they are the initial unknowns: computed from the
 * parameters and inputs as they stand, as fmi2ExitInitializationMode
 * will (a master reads the forces at t = 0 there). */
static fmi2Status refresh(fmu_instance *inst)
{
    if (inst->dirty && (inst->phase == FMU_STEPPING || inst->phase == FMU_INITIALIZATION)) {
        fmi2Status st = inst->phase == FMU_INITIALIZATION ? fmu_resolve(inst) : fmi2OK;
        if (st == fmi2OK)
            st = inst->phase == FMU_INITIALIZATION ? inst->model->initialize(inst) : inst->model->outputs(inst);
        if (st != fmi2OK)
            return st;
        inst->dirty = 0;
    }
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    if (refresh(inst) != fmi2OK)
        return fmi2Error;
    for (size_t i = 0; i < nvr; ++i) {
        const fmu_variable *v = variable(inst, vr[i], FMU_REAL);
        if (!v || fmu_get_real(inst, v, &value[i]) != fmi2OK)
            return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    for (size_t i = 0; i < nvr; ++i) {
        const fmu_variable *v = variable(inst, vr[i], FMU_REAL);
        if (!v || !settable(inst, v))
            return fmi2Error;
        if (v->place == FMU_AT_REAL) {
            if (!(value[i] >= v->lo && value[i] <= v->hi)) {
                fmu_log(inst, fmi2Error, CATEGORY_ERROR, "%s = %g %s is outside [%g, %g]", v->name, value[i],
                        v->unit ? v->unit : "", v->lo, v->hi);
                return fmi2Error;
            }
            inst->real[v->slot] = value[i];
        } else {
            void *object = NULL;
            const tt_param_info *info = fmu_param(v, &object, inst);
            tt_error err;
            const double si = tt_param_from_shown(info, value[i]);
            if (tt_param_check(info, si, &err) != TT_OK) {
                fmu_log(inst, fmi2Error, CATEGORY_ERROR, "%s: %s", v->name, err.message);
                return fmi2Error;
            }
            if (v->place == FMU_AT_SOIL) { /* the explicit values; reading back gives those in use */
                if (inst->flag[FMU_FLAG_FROM_LIBRARY] && tt_param_get(info, object) != si)
                    snprintf(inst->soil_given, sizeof inst->soil_given, "%s", v->name);
                object = &inst->soil;
            }
            tt_param_set(info, object, si);
        }
        if (v->causality == FMU_INPUT || inst->phase == FMU_INITIALIZATION)
            inst->dirty = 1;
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    for (size_t i = 0; i < nvr; ++i) {
        const fmu_variable *v = variable(inst, vr[i], FMU_INTEGER);
        void *object = NULL;
        const tt_param_info *info = v ? fmu_param(v, &object, inst) : NULL;
        if (!info)
            return fmi2Error;
        value[i] = (fmi2Integer)tt_param_get(info, object);
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    for (size_t i = 0; i < nvr; ++i) {
        const fmu_variable *v = variable(inst, vr[i], FMU_INTEGER);
        if (!v || !settable(inst, v))
            return fmi2Error;
        void *object = NULL;
        const tt_param_info *info = fmu_param(v, &object, inst);
        tt_error err;
        if (!info || tt_param_check(info, value[i], &err) != TT_OK) {
            fmu_log(inst, fmi2Error, CATEGORY_ERROR, "%s: %s", v->name, info ? err.message : "no such setting");
            return fmi2Error;
        }
        tt_param_set(info, object, value[i]);
        inst->dirty = 1;
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    for (size_t i = 0; i < nvr; ++i) {
        const fmu_variable *v = variable(inst, vr[i], FMU_BOOLEAN);
        if (!v)
            return fmi2Error;
        value[i] = inst->flag[v->slot] ? fmi2True : fmi2False;
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    for (size_t i = 0; i < nvr; ++i) {
        const fmu_variable *v = variable(inst, vr[i], FMU_BOOLEAN);
        if (!v || !settable(inst, v))
            return fmi2Error;
        inst->flag[v->slot] = value[i] != fmi2False;
        inst->dirty = 1;
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    for (size_t i = 0; i < nvr; ++i) {
        const fmu_variable *v = variable(inst, vr[i], FMU_STRING);
        if (!v)
            return fmi2Error;
        value[i] = inst->text[v->slot];
    }
    return fmi2OK;
}

/* Logs a string parameter that is not one of its choice's names; 0. */
static int choice_refused(fmu_instance *inst, const fmu_variable *v, const char *text, tt_choice_id id)
{
    char names[256];
    tt_choice_names(tt_choice(id), ", ", names, sizeof names);
    fmu_log(inst, fmi2Error, CATEGORY_ERROR, "%s: '%s' is not one of %s", v->name, text, names);
    return 0;
}

static int set_text(fmu_instance *inst, const fmu_variable *v, const char *text)
{
    if (!text || strlen(text) >= FMU_TEXT_SIZE) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "%s: the text is missing or longer than %d characters",
                v->name, FMU_TEXT_SIZE - 1);
        return 0;
    }
    switch (v->slot) {
    case FMU_TEXT_TERRAIN:
        if (!tt_terrain_library_find(&inst->library, text)) {
            fmu_log(inst, fmi2Error, CATEGORY_ERROR,
                    "%s: unknown terrain '%s' (the library has %zu, e.g. 'LETE sand', 'Dry sand', "
                    "'Sandy loam 4', 'Compact sand')",
                    v->name, text, inst->library.count);
            return 0;
        }
        break;
    case FMU_TEXT_STAGE: {
        const int stage = tt_choice_lookup(tt_choice(TT_CHOICE_STAGE), text);
        if (stage < 0)
            return choice_refused(inst, v, text, TT_CHOICE_STAGE);
        /* the stage sets the switches; the numeric settings stay */
        const tt_model m = tt_model_stage((tt_stage)stage);
        inst->tmodel.pressure = m.pressure;
        inst->tmodel.exit = m.exit;
        inst->tmodel.theta_m = m.theta_m;
        inst->tmodel.base_shear = m.base_shear;
        inst->tmodel.tread = m.tread;
        inst->tmodel.pneumatic = m.pneumatic;
        break;
    }
    case FMU_TEXT_WHEEL_TORQUE:
        if (tt_choice_lookup(tt_choice(TT_CHOICE_WHEEL_TORQUE), text) < 0)
            return choice_refused(inst, v, text, TT_CHOICE_WHEEL_TORQUE);
        break;
    }
    snprintf(inst->text[v->slot], FMU_TEXT_SIZE, "%s", text);
    return 1;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    for (size_t i = 0; i < nvr; ++i) {
        const fmu_variable *v = variable(inst, vr[i], FMU_STRING);
        if (!v || !settable(inst, v) || !set_text(inst, v, value[i]))
            return fmi2Error;
        inst->dirty = 1;
    }
    return fmi2OK;
}

/* ---- what these FMUs do not offer (modelDescription.xml says so) ---- */

