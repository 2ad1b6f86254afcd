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
const tt_param_info *fmu_param(const fmu_variable *v, void **object, fmu_instance *inst);

#endif
