/* Internal: what the FMI functions, the models and the describer share
 * (fmu_support.c). */
#ifndef TT_FMU_SUPPORT_H
#define TT_FMU_SUPPORT_H

#include "fmu_model.h"

#define CATEGORY_ERROR "logStatusError"
#define CATEGORY_EVENTS "logEvents"

void fmu_log(fmu_instance *inst, fmi2Status status, const char *category, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
void fmu_instance_defaults(fmu_instance *inst);
fmi2Status fmu_resolve(fmu_instance *inst); /* terrain, stage, wheel torque -> core structs */
fmi2Status fmu_get_real(fmu_instance *inst, const fmu_variable *v, double *out);
/* The model's GUID, "{8-4-4-4-12}": a UUID (version 8) hashed from its
 * interface (identifier, version, every variable's name, type, causality,
 * unit, place and range), so it changes whenever the interface does. */
#define FMU_GUID_SIZE 40
void fmu_guid(const fmu_model *model, char guid[FMU_GUID_SIZE]);

const tt_param_info *fmu_param(const fmu_variable *v, void **object, fmu_instance *inst);

#endif
