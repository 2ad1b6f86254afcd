/* Writes modelDescription.xml for fmu_this_model from its variable table
 * and the start values of a default instance.  Run at build time.
 * Usage: <identifier>_describe OUTPUT.xml */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_support.h"
#include "terratyre/terratyre.h"

static const struct {
    const char *name;
    int kg, m, s, rad;
    double factor;
} units[] = {
    {"m", 0, 1, 0, 0, 1},       {"m/s", 0, 1, -1, 0, 1},    {"rad/s", 0, 0, -1, 1, 1},
    {"rad", 0, 0, 0, 1, 1},     {"deg", 0, 0, 0, 1, 0.017453292519943295},
    {"N", 1, 1, -2, 0, 1},      {"N.m", 1, 2, -2, 0, 1},    {"N/m", 1, 0, -2, 0, 1},
    {"N.s/m", 1, 0, -1, 0, 1},  {"kg", 1, 0, 0, 0, 1},      {"kg.m2", 1, 2, 0, 0, 1},
    {"kg/m3", 1, -3, 0, 0, 1},  {"m2", 0, 2, 0, 0, 1},      {"m/s2", 0, 1, -2, 0, 1},
    {"Pa", 1, -1, -2, 0, 1},    {"Pa/m", 1, -2, -2, 0, 1},  {"Pa/m2", 1, -3, -2, 0, 1},
    {"s", 0, 0, 1, 0, 1},       {"N/m3", 1, -2, -2, 0, 1},
};

static void xml_text(FILE *f, const char *s)
{
    for (; *s; ++s) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fputc(*s, f);
        }
    }
}

static void no_log(fmi2ComponentEnvironment e, fmi2String n, fmi2Status s, fmi2String c, fmi2String m, ...)
{
    (void)e, (void)n, (void)s, (void)c, (void)m;
}

static void write_units(FILE *f, const fmu_model *model)
{
    fprintf(f, "  <UnitDefinitions>\n");
    for (size_t u = 0; u < sizeof units / sizeof units[0]; ++u) {
        int used = 0;
        for (size_t i = 0; i < model->count; ++i)
            used |= model->variables[i].unit && strcmp(model->variables[i].unit, units[u].name) == 0;
        if (!used)
            continue;
        fprintf(f, "    <Unit name=\"%s\"><BaseUnit", units[u].name);
        const int angle = strcmp(units[u].name, "rad") == 0;
        if (units[u].kg)
            fprintf(f, " kg=\"%d\"", units[u].kg);
        if (units[u].m)
            fprintf(f, " m=\"%d\"", units[u].m);
        if (units[u].s)
            fprintf(f, " s=\"%d\"", units[u].s);
        if (units[u].rad)
            fprintf(f, " rad=\"%d\"", units[u].rad);
        if (units[u].factor != 1)
            fprintf(f, " factor=\"%.17g\"", units[u].factor);
        fprintf(f, angle ? "/><DisplayUnit name=\"deg\" factor=\"57.295779513082323\"/></Unit>\n" : "/></Unit>\n");
    }
    fprintf(f, "  </UnitDefinitions>\n");
}

/* start="..." of a parameter or input: the instance's value after instantiation */
static void write_start(FILE *f, fmu_instance *inst, const fmu_variable *v, fmi2ValueReference vr)
{
    if (v->type == FMU_REAL) {
        double value;
        fmi2GetReal(inst, &vr, 1, &value);
        fprintf(f, " start=\"%.17g\"", value);
    } else if (v->type == FMU_INTEGER) {
        fmi2Integer value;
        fmi2GetInteger(inst, &vr, 1, &value);
        fprintf(f, " start=\"%d\"", value);
    } else if (v->type == FMU_BOOLEAN) {
        fmi2Boolean value;
        fmi2GetBoolean(inst, &vr, 1, &value);
        fprintf(f, " start=\"%s\"", value ? "true" : "false");
    } else {
        fmi2String value;
        fmi2GetString(inst, &vr, 1, &value);
        fprintf(f, " start=\"");
        xml_text(f, value);
        fprintf(f, "\"");
    }
}

/* The shown value nearest to shown, moving toward the inside, that the
 * parameter's check accepts: an open bound, or one the unit conversion
 * (deg to rad) rounds outside. */
static double accepted_inside(const tt_param_info *info, double shown, double toward)
{
    double x = shown, step = fmax(fabs(shown) * DBL_EPSILON, DBL_TRUE_MIN);
    tt_error err;
    for (int k = 0; k < 2200 && tt_param_check(info, tt_param_from_shown(info, x), &err) != TT_OK; ++k) {
        x = shown + copysign(step, toward);
        step *= 2.0;
    }
    return x;
}

/* min="..." max="..." as fmi2SetReal and fmi2SetInteger enforce them: an
 * instance slot's [lo, hi], or the parameter table's range in the shown
 * unit (each the value nearest the bound that is accepted). */
static void write_range(FILE *f, fmu_instance *inst, const fmu_variable *v)
{
    double lo = -INFINITY, hi = INFINITY;
    if (v->place == FMU_AT_REAL) {
        lo = v->lo;
        hi = v->hi;
    } else if (v->type == FMU_REAL || v->type == FMU_INTEGER) {
        void *object = NULL;
        const tt_param_info *info = fmu_param(v, &object, inst);
        if (!info)
            return;
        lo = isfinite(info->lo) ? tt_param_to_shown(info, info->lo) : -INFINITY;
        hi = isfinite(info->hi) ? tt_param_to_shown(info, info->hi) : INFINITY;
        if (v->type == FMU_INTEGER) {
            lo = info->flags & TT_PARAM_LO_OPEN ? floor(lo) + 1.0 : lo;
            hi = info->flags & TT_PARAM_HI_OPEN ? ceil(hi) - 1.0 : hi;
        } else {
            lo = isfinite(lo) ? accepted_inside(info, lo, 1.0) : lo;
            hi = isfinite(hi) ? accepted_inside(info, hi, -1.0) : hi;
        }
    }
    if (isfinite(lo))
        fprintf(f, v->type == FMU_INTEGER ? " min=\"%.0f\"" : " min=\"%.17g\"", lo);
    if (isfinite(hi))
        fprintf(f, v->type == FMU_INTEGER ? " max=\"%.0f\"" : " max=\"%.17g\"", hi);
}

static void write_variables(FILE *f, const fmu_model *model, fmu_instance *inst)
{
    static const char *const type_names[] = {"Real", "Integer", "Boolean", "String"};
    static const char *const causalities[] = {"parameter", "input", "output"};
    fprintf(f, "  <ModelVariables>\n");
    for (size_t i = 0; i < model->count; ++i) {
        const fmu_variable *v = &model->variables[i];
        fprintf(f, "    <!-- %zu --><ScalarVariable name=\"%s\" valueReference=\"%zu\" causality=\"%s\" variability=\"%s\"",
                i + 1, v->name, i, causalities[v->causality],
                v->causality == FMU_PARAMETER ? "fixed" : "continuous");
        if (v->causality == FMU_PARAMETER)
            fprintf(f, " initial=\"exact\"");
        else if (v->causality == FMU_OUTPUT)
            fprintf(f, " initial=\"calculated\"");
        fprintf(f, " description=\"");
        xml_text(f, v->description);
        fprintf(f, "\">\n      <%s", type_names[v->type]);
        if (v->causality != FMU_OUTPUT) {
            write_start(f, inst, v, (fmi2ValueReference)i);
            write_range(f, inst, v);
        }
        if (v->type == FMU_REAL && v->unit)
            fprintf(f, " unit=\"%s\"%s", v->unit, strcmp(v->unit, "rad") == 0 ? " displayUnit=\"deg\"" : "");
        fprintf(f, "/>\n    </ScalarVariable>\n");
    }
    /* Outputs: direct feedthrough lists the inputs; otherwise none (an empty
     * list: the output depends on no input within the step).  The initial
     * unknowns keep the default, a dependence on every known. */
    fprintf(f, "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    for (size_t i = 0; i < model->count; ++i) {
        if (model->variables[i].causality != FMU_OUTPUT)
            continue;
        fprintf(f, "      <Unknown index=\"%zu\" dependencies=\"", i + 1);
        const char *sep = "";
        for (size_t j = 0; j < model->count && model->direct_feedthrough; ++j)
            if (model->variables[j].causality == FMU_INPUT) {
                fprintf(f, "%s%zu", sep, j + 1);
                sep = " ";
            }
        fprintf(f, "\"/>\n");
    }
    fprintf(f, "    </Outputs>\n    <InitialUnknowns>\n");
    for (size_t i = 0; i < model->count; ++i)
        if (model->variables[i].causality == FMU_OUTPUT)
            fprintf(f, "      <Unknown index=\"%zu\"/>\n", i + 1);
    fprintf(f, "    </InitialUnknowns>\n  </ModelStructure>\n");
}

/* documentation/index.html beside modelDescription.xml (FMI 2.0 2.4):
 * what the FMU is, its variables, and how to build it from sources/. */
static int write_index(const char *xml_path, const fmu_model *model, const char *guid)
{
    char path[4096];
    const char *slash = strrchr(xml_path, '/');
    snprintf(path, sizeof path, "%.*sdocumentation/index.html", slash ? (int)(slash - xml_path + 1) : 0, xml_path);
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        return 1;
    }
    fprintf(f, "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>%s</title></head><body>\n<h1>%s</h1>\n<p>",
            model->identifier, model->identifier);
    xml_text(f, model->description);
    fprintf(f, "</p>\n<p>terratyre %s, GUID %s. FMI 2.0 Co-Simulation; binaries for linux64 and win64, and the C "
               "sources (<code>sources/</code>, with a CMakeLists.txt). Every force and moment output is the soil's "
               "action on the wheel in ISO 8855 wheel axes (x forward, y left, z up). An importer that compiles "
               "<code>sources/</code> itself puts that folder on the include path and links the C maths library "
               "(<code>-lm</code>); FMI2_FUNCTION_PREFIX prefixes the function names for static linking.</p>\n",
            TERRATYRE_VERSION, guid);
    fprintf(f, "<table border=\"1\"><tr><th>name</th><th>causality</th><th>unit</th><th>description</th></tr>\n");
    static const char *const causalities[] = {"parameter", "input", "output"};
    for (size_t i = 0; i < model->count; ++i) {
        const fmu_variable *v = &model->variables[i];
        fprintf(f, "<tr><td>%s</td><td>%s</td><td>%s</td><td>", v->name, causalities[v->causality],
                v->unit ? v->unit : "");
        xml_text(f, v->description);
        fprintf(f, "</td></tr>\n");
    }
    fprintf(f, "</table>\n<p>Licence: see LICENSE.txt beside this file.</p>\n</body></html>\n");
    return fclose(f) == 0 ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTPUT.xml [SOURCE.c ...]\n", argv[0]);
        return 2;
    }
    const fmu_model *model = &fmu_this_model;
    const fmi2CallbackFunctions cb = {no_log, calloc, free, NULL, NULL};
    char guid[FMU_GUID_SIZE];
    fmu_guid(model, guid);
    fmu_instance *inst = fmi2Instantiate("describe", fmi2CoSimulation, guid, "", &cb, fmi2False, fmi2False);
    if (!inst) {
        fprintf(stderr, "cannot instantiate %s\n", model->identifier);
        return 1;
    }
    FILE *f = fopen(argv[1], "w");
    if (!f) {
        perror(argv[1]);
        return 1;
    }
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fprintf(f, "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"%s\" guid=\"%s\" description=\"", model->identifier,
            guid);
    xml_text(f, model->description);
    fprintf(f, "\" author=\"terratyre\" copyright=\"Copyright (c) 2026 the terratyre authors\" "
               "license=\"MIT (documentation/LICENSE.txt)\" version=\"%s\" generationTool=\"terratyre %s\" "
               "variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">\n",
            TERRATYRE_VERSION, TERRATYRE_VERSION);
    fprintf(f, "  <CoSimulation modelIdentifier=\"%s\" needsExecutionTool=\"false\" "
               "canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" "
               "maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" "
               "canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" "
               "canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" "
               "providesDirectionalDerivative=\"false\"",
            model->identifier);
    if (argc > 2) { /* the FMI 2.0 source list: every C file in sources/ */
        fprintf(f, ">\n    <SourceFiles>\n");
        for (int i = 2; i < argc; ++i) {
            fprintf(f, "      <File name=\"");
            xml_text(f, argv[i]);
            fprintf(f, "\"/>\n");
        }
        fprintf(f, "    </SourceFiles>\n  </CoSimulation>\n");
    } else {
        fprintf(f, "/>\n");
    }
    write_units(f, model);
    fprintf(f, "  <LogCategories>\n"
               "    <Category name=\"logStatusError\" description=\"errors: bad parameters, failed steps\"/>\n"
               "    <Category name=\"logEvents\" description=\"instantiation, immobilisation\"/>\n"
               "    <Category name=\"logStatusWarning\" description=\"results not to be trusted: RK4 "
               "sub-steps beyond their stability limit\"/>\n"
               "  </LogCategories>\n");
    fprintf(f, "  <DefaultExperiment startTime=\"0\" stopTime=\"%g\" stepSize=\"%g\"/>\n", model->stop_time,
            model->step_size);
    write_variables(f, model, inst);
    fprintf(f, "</fmiModelDescription>\n");
    fmi2FreeInstance(inst);
    const int failed = fclose(f) != 0;
    return failed || write_index(argv[1], model, guid) != 0 ? 1 : 0;
}
