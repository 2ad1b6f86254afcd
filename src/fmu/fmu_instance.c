/* The FMI 2.0 Co-Simulation functions, generic over fmu_this_model: the
 * instance's life (instantiate, initialise, step, terminate, free) and
 * what these FMUs do not offer.  Every instance is self-contained (no
 * globals): two instances with different parameters run side by side.
 * Getting and setting variables: fmu_values.c. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_support.h"

static fmu_instance *as_instance(fmi2Component c)
{
    return (fmu_instance *)c;
}

const char *fmi2GetTypesPlatform(void)
{
    return fmi2TypesPlatform;
}

const char *fmi2GetVersion(void)
{
    return fmi2Version;
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    (void)nCategories;
    (void)categories;
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    inst->logging = loggingOn != fmi2False;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)fmuResourceLocation;
    (void)visible;
    /* canNotUseMemoryManagementFunctions: the core allocates with malloc, so
     * the instance and its states do too; the host's allocator is not used */
    if (!functions)
        return NULL;
    fmu_instance probe;
    memset(&probe, 0, sizeof probe);
    probe.cb = *functions;
    probe.model = &fmu_this_model;
    snprintf(probe.name, sizeof probe.name, "%s", instanceName ? instanceName : "?");
    if (fmuType != fmi2CoSimulation) {
        fmu_log(&probe, fmi2Error, CATEGORY_ERROR, "%s is a Co-Simulation FMU only", fmu_this_model.identifier);
        return NULL;
    }
    char guid[FMU_GUID_SIZE];
    fmu_guid(&fmu_this_model, guid);
    if (!fmuGUID || strcmp(fmuGUID, guid) != 0) {
        fmu_log(&probe, fmi2Error, CATEGORY_ERROR, "GUID %s does not match %s", fmuGUID ? fmuGUID : "(null)",
                guid);
        return NULL;
    }
    fmu_instance *inst = calloc(1, sizeof *inst);
    if (!inst)
        return NULL;
    memset(inst, 0, sizeof *inst);
    *inst = probe;
    inst->logging = loggingOn != fmi2False;
    tt_error err;
    if (tt_terrain_library_builtin(&inst->library, &err) != TT_OK) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "%s", err.message);
        free(inst);
        return NULL;
    }
    fmu_instance_defaults(inst);
    inst->phase = FMU_INSTANTIATED;
    fmu_log(inst, fmi2OK, CATEGORY_EVENTS, "instantiated %s", fmu_this_model.identifier);
    return inst;
}

void fmi2FreeInstance(fmi2Component c)
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return;
    tt_terrain_library_free(&inst->library);
    free(inst);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    (void)toleranceDefined;
    (void)tolerance;
    fmu_instance *inst = as_instance(c);
    if (!inst || inst->phase != FMU_INSTANTIATED)
        return fmi2Error;
    if (!isfinite(startTime) || (stopTimeDefined && !(isfinite(stopTime) && stopTime >= startTime))) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR,
                "fmi2SetupExperiment: start time %g s and stop time %g s must be finite, start <= stop",
                startTime, stopTimeDefined ? stopTime : startTime);
        return fmi2Error;
    }
    inst->time = startTime;
    inst->stop_time = stopTimeDefined ? stopTime : INFINITY;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    fmu_instance *inst = as_instance(c);
    if (!inst || inst->phase != FMU_INSTANTIATED)
        return fmi2Error;
    inst->phase = FMU_INITIALIZATION;
    inst->dirty = 1; /* the initial unknowns are computed when first read */
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    fmu_instance *inst = as_instance(c);
    if (!inst || inst->phase != FMU_INITIALIZATION)
        return fmi2Error;
    fmi2Status st = fmu_resolve(inst);
    if (st == fmi2OK)
        st = inst->model->initialize(inst);
    if (st != fmi2OK) {
        inst->phase = FMU_FAILED;
        return st;
    }
    inst->phase = FMU_STEPPING;
    inst->dirty = 0;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    inst->phase = FMU_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    fmu_instance_defaults(inst);
    inst->phase = FMU_INSTANTIATED;
    return fmi2OK;
}

static fmi2Status unsupported(fmi2Component c, const char *what)
{
    fmu_log(as_instance(c), fmi2Error, CATEGORY_ERROR, "%s is not supported by this FMU", what);
    return fmi2Error;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference k[], size_t nk, const fmi2Real dk[],
                                        fmi2Real du[])
{
    (void)u;
    (void)nu;
    (void)k;
    (void)nk;
    (void)dk;
    (void)du;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives (canInterpolateInputs is false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder is 0)");
}

/* ---- co-simulation ---- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    fmu_instance *inst = as_instance(c);
    if (!inst)
        return fmi2Error;
    if (inst->phase != FMU_STEPPING) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "fmi2DoStep outside the stepping mode");
        return fmi2Error;
    }
    if (inst->terminated) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "the run has ended (the wheel is immobilised)");
        return fmi2Error;
    }
    if (!(communicationStepSize > 0.0) || !isfinite(communicationStepSize) || !isfinite(currentCommunicationPoint)) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "communication step %g s at t = %g s is not a positive time",
                communicationStepSize, currentCommunicationPoint);
        return fmi2Error;
    }
    /* FMI 2.0: each step starts where the last one ended; the slack is
     * relative to the step (and a few ulps of the time), so a far start
     * time cannot hide a gap */
    const double slack = fmax(1e-6 * communicationStepSize, 64.0 * DBL_EPSILON * fmax(1.0, fabs(inst->time)));
    if (fabs(currentCommunicationPoint - inst->time) > slack) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR,
                "communication point t = %.17g s is not the current time %.17g s (steps must follow "
                "each other without gaps or going back)", currentCommunicationPoint, inst->time);
        return fmi2Error;
    }
    const double end = currentCommunicationPoint + communicationStepSize;
    if (end > inst->stop_time + slack) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR,
                "a step to t = %.17g s goes past the stop time %.17g s given to fmi2SetupExperiment", end,
                inst->stop_time);
        return fmi2Error;
    }
    const fmi2Status st = inst->model->step(inst, currentCommunicationPoint, communicationStepSize);
    if (st == fmi2OK || st == fmi2Warning || st == fmi2Discard) {
        /* after a discard the state is from the time the model stopped: that is
         * fmi2LastSuccessfulTime, not the end of the step asked for */
        inst->time = st == fmi2Discard ? inst->ended_at : currentCommunicationPoint + communicationStepSize;
        inst->dirty = 0;
    }
    if (st == fmi2Error)
        inst->phase = FMU_FAILED;
    return st;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    return unsupported(c, "fmi2CancelStep (steps are never asynchronous)");
}

/* A status kind this FMU does not provide: fmi2Discard (FMI 2.0, 2.1.7). */
static fmi2Status no_status(fmi2Component c, const char *what)
{
    fmu_log(as_instance(c), fmi2Discard, CATEGORY_EVENTS, "%s: this status kind is not provided", what);
    return fmi2Discard;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    (void)s;
    (void)value;
    return c ? no_status(c, "fmi2GetStatus") : fmi2Error;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    fmu_instance *inst = as_instance(c);
    if (!inst || !value)
        return fmi2Error;
    if (s != fmi2LastSuccessfulTime)
        return no_status(c, "fmi2GetRealStatus");
    *value = inst->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)s;
    (void)value;
    return c ? no_status(c, "fmi2GetIntegerStatus") : fmi2Error;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    fmu_instance *inst = as_instance(c);
    if (!inst || !value)
        return fmi2Error;
    if (s != fmi2Terminated)
        return no_status(c, "fmi2GetBooleanStatus");
    *value = inst->terminated ? fmi2True : fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)s;
    (void)value;
    return c ? no_status(c, "fmi2GetStringStatus") : fmi2Error;
}
