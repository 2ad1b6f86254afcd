/* What the FMI functions, the models and the describer share: the log,
 * a variable's place in the core's parameter tables, the defaults and the
 * resolution of the instance's settings into the core's structs. */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "fmu_support.h"
#include "terratyre/version.h"

void fmu_log(fmu_instance *inst, fmi2Status status, const char *category, const char *fmt, ...)
{
    if (!inst || !inst->cb.logger)
        return;
    if (!inst->logging && status < fmi2Error)
        return;
    char text[600], escaped[1200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    /* the host formats the message: double any '%' */
    size_t n = 0;
    for (const char *p = text; *p && n + 2 < sizeof escaped; ++p) {
        if (*p == '%')
            escaped[n++] = '%';
        escaped[n++] = *p;
    }
    escaped[n] = '\0';
    inst->cb.logger(inst->cb.componentEnvironment, inst->name, status, category, escaped);
}

const tt_param_info *fmu_param(const fmu_variable *v, void **object, fmu_instance *inst)
{
    size_t count = 0;
    const tt_param_info *table = NULL;
    switch (v->place) {
    case FMU_AT_TYRE:
        table = tt_tyre_params(&count);
        *object = &inst->tyre;
        break;
    case FMU_AT_VEHICLE:
        table = tt_vehicle_params(&count);
        *object = &inst->vehicle;
        break;
    case FMU_AT_SOIL: { /* the values in use: the library terrain's when one is chosen */
        const tt_terrain_entry *e = inst->flag[FMU_FLAG_FROM_LIBRARY]
                                        ? tt_terrain_library_find(&inst->library, inst->text[FMU_TEXT_TERRAIN])
                                        : NULL;
        table = tt_terrain_params(&count);
        *object = e ? (void *)&e->soil : (void *)&inst->soil;
        break;
    }
    case FMU_AT_MODEL:
        table = tt_model_params(&count);
        *object = &inst->tmodel;
        break;
    default:
        return NULL;
    }
    return tt_param_find(table, count, v->key);
}

void fmu_instance_defaults(fmu_instance *inst)
{
    const tt_terrain_entry *lete = tt_terrain_library_find(&inst->library, "LETE sand");
    inst->soil = lete->soil;
    inst->soil.law = TT_LAW_BEKKER;
    inst->tyre = tt_tyre_default();
    inst->tmodel = tt_model_default();
    inst->vehicle = tt_vehicle_default();
    memset(inst->real, 0, sizeof inst->real);
    memset(inst->flag, 0, sizeof inst->flag);
    memset(inst->text, 0, sizeof inst->text);
    snprintf(inst->text[FMU_TEXT_TERRAIN], FMU_TEXT_SIZE, "LETE sand");
    snprintf(inst->text[FMU_TEXT_STAGE], FMU_TEXT_SIZE, "full");
    snprintf(inst->text[FMU_TEXT_WHEEL_TORQUE], FMU_TEXT_SIZE, "shear");
    inst->flag[FMU_FLAG_FROM_LIBRARY] = 1;
    inst->time = 0.0;
    inst->stop_time = INFINITY;
    inst->terminated = 0;
    inst->ended_at = 0.0;
    inst->dirty = 1;
    inst->soil_given[0] = '\0';
    inst->r_star = inst->r_star_slope = 0.0;
    inst->model->defaults(inst);
}

fmi2Status fmu_resolve(fmu_instance *inst)
{
    tt_error err;
    if (inst->flag[FMU_FLAG_FROM_LIBRARY] && inst->soil_given[0]) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR,
                "%s was set, but terrain_from_library is true: the library terrain '%s' gives every soil value; "
                "set terrain_from_library = false to give them explicitly", inst->soil_given,
                inst->text[FMU_TEXT_TERRAIN]);
        return fmi2Error;
    }
    if (inst->flag[FMU_FLAG_FROM_LIBRARY]) {
        const tt_terrain_entry *e = tt_terrain_library_find(&inst->library, inst->text[FMU_TEXT_TERRAIN]);
        if (!e) {
            fmu_log(inst, fmi2Error, CATEGORY_ERROR, "unknown terrain '%s'", inst->text[FMU_TEXT_TERRAIN]);
            return fmi2Error;
        }
        inst->terrain = *e;
    } else {
        memset(&inst->terrain, 0, sizeof inst->terrain);
        snprintf(inst->terrain.name, sizeof inst->terrain.name, "explicit terrain");
        inst->terrain.soil = inst->soil;
    }
    if (tt_terrain_validate(&inst->terrain.soil, &err) != TT_OK || tt_tyre_validate(&inst->tyre, &err) != TT_OK ||
        tt_model_validate(&inst->tmodel, &err) != TT_OK || tt_vehicle_validate(&inst->vehicle, &err) != TT_OK) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "%s", err.message);
        return fmi2Error;
    }
    double k;
    if (tt_terrain_pressure_coefficient(&inst->terrain.soil, inst->tyre.width, &k, &err) != TT_OK) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "%s", err.message);
        return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmu_get_real(fmu_instance *inst, const fmu_variable *v, double *out)
{
    if (v->place == FMU_AT_REAL) {
        *out = inst->real[v->slot];
        return fmi2OK;
    }
    void *object = NULL;
    const tt_param_info *info = fmu_param(v, &object, inst);
    if (!info)
        return fmi2Error;
    *out = tt_param_to_shown(info, tt_param_get(info, object));
    return fmi2OK;
}

static uint64_t fnv(uint64_t h, const char *text)
{
    for (const unsigned char *p = (const unsigned char *)text; *p; ++p)
        h = (h ^ *p) * 1099511628211ull;
    return (h ^ 0xffu) * 1099511628211ull; /* a field separator */
}

void fmu_guid(const fmu_model *model, char guid[FMU_GUID_SIZE])
{
    uint64_t a = 1469598103934665603ull, b = 0x84222325cbf29ce4ull;
    char field[512];
    snprintf(field, sizeof field, "%s|%s|%d", model->identifier, TERRATYRE_VERSION, model->direct_feedthrough);
    a = fnv(a, field);
    b = fnv(b, field);
    for (size_t i = 0; i < model->count; ++i) {
        const fmu_variable *v = &model->variables[i];
        snprintf(field, sizeof field, "%s|%d|%d|%d|%s|%d|%s|%.17g|%.17g", v->name, (int)v->type, (int)v->causality,
                 (int)v->place, v->key ? v->key : "", v->slot, v->unit ? v->unit : "", v->lo, v->hi);
        a = fnv(a, field);
        b = fnv(b, field);
    }
    b = (b & ~0xc000000000000000ull) | 0x8000000000000000ull; /* RFC 9562 variant */
    a = (a & ~0xf000ull) | 0x8000ull;                           /* version 8 */
    snprintf(guid, FMU_GUID_SIZE, "{%08x-%04x-%04x-%04x-%012llx}", (unsigned)(a >> 32), (unsigned)((a >> 16) & 0xffffu),
             (unsigned)(a & 0xffffu), (unsigned)(b >> 48), (unsigned long long)(b & 0xffffffffffffull));
}
