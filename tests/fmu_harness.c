/* An FMI 2.0 Co-Simulation importer, as a host tool would be: parses
 * modelDescription.xml (expat), dlopens the binary, resolves every
 * function, and checks the FMU against the library it wraps.
 *
 * Usage: fmu_harness UNZIPPED_DIR [REFERENCE.csv] [--quick]
 * REFERENCE.csv (quarter car): `terratyre simulate` of the default scenario. */
#include <dlfcn.h>
#include <expat.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/fmu/fmi2.h"
#include "terratyre/terratyre.h"
#include "terratyre/terrain_library.h"

static int passed, failed;

#define CHECK(cond, ...)                                 \
    do {                                                 \
        if (cond) {                                      \
            passed++;                                    \
        } else {                                         \
            failed++;                                    \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);  \
            printf(__VA_ARGS__);                         \
            printf("\n");                                \
        }                                                \
    } while (0)

/* ---- modelDescription.xml ---- */

typedef struct var {
    char name[64], causality[16], variability[16], type[16], start[128];
    unsigned vr;
    int has_start;
    double min, max; /* -inf, inf when not declared */
} var;

typedef struct description {
    char fmi_version[16], guid[128], identifier[64];
    var vars[128];
    int count, outputs_listed, depth, well_formed;
    int in_outputs;             /* inside <Outputs> */
    char output_deps[128][256]; /* dependencies of each Unknown in Outputs */
    int output_deps_count, deps_absent;
} description;

static void on_start(void *data, const XML_Char *el, const XML_Char **attr)
{
    description *d = data;
    const char *a;
    if (strcmp(el, "fmiModelDescription") == 0) {
        for (int i = 0; attr[i]; i += 2) {
            if (strcmp(attr[i], "fmiVersion") == 0)
                snprintf(d->fmi_version, sizeof d->fmi_version, "%s", attr[i + 1]);
            if (strcmp(attr[i], "guid") == 0)
                snprintf(d->guid, sizeof d->guid, "%s", attr[i + 1]);
        }
    } else if (strcmp(el, "CoSimulation") == 0) {
        for (int i = 0; attr[i]; i += 2)
            if (strcmp(attr[i], "modelIdentifier") == 0)
                snprintf(d->identifier, sizeof d->identifier, "%s", attr[i + 1]);
    } else if (strcmp(el, "ScalarVariable") == 0 && d->count < 128) {
        var *v = &d->vars[d->count++];
        memset(v, 0, sizeof *v);
        for (int i = 0; attr[i]; i += 2) {
            a = attr[i];
            if (strcmp(a, "name") == 0)
                snprintf(v->name, sizeof v->name, "%s", attr[i + 1]);
            else if (strcmp(a, "valueReference") == 0)
                v->vr = (unsigned)strtoul(attr[i + 1], NULL, 10);
            else if (strcmp(a, "causality") == 0)
                snprintf(v->causality, sizeof v->causality, "%s", attr[i + 1]);
            else if (strcmp(a, "variability") == 0)
                snprintf(v->variability, sizeof v->variability, "%s", attr[i + 1]);
        }
    } else if (d->count > 0 && (strcmp(el, "Real") == 0 || strcmp(el, "Integer") == 0 ||
                                strcmp(el, "Boolean") == 0 || strcmp(el, "String") == 0)) {
        var *v = &d->vars[d->count - 1];
        snprintf(v->type, sizeof v->type, "%s", el);
        v->min = -INFINITY;
        v->max = INFINITY;
        for (int i = 0; attr[i]; i += 2)
            if (strcmp(attr[i], "start") == 0) {
                v->has_start = 1;
                snprintf(v->start, sizeof v->start, "%s", attr[i + 1]);
            } else if (strcmp(attr[i], "min") == 0) {
                v->min = strtod(attr[i + 1], NULL);
            } else if (strcmp(attr[i], "max") == 0) {
                v->max = strtod(attr[i + 1], NULL);
            }
    } else if (strcmp(el, "Outputs") == 0) {
        d->in_outputs = 1;
    } else if (strcmp(el, "Unknown") == 0) {
        d->outputs_listed++;
        if (d->in_outputs && d->output_deps_count < 128) {
            char *deps = d->output_deps[d->output_deps_count++];
            int found = 0;
            for (int i = 0; attr[i]; i += 2)
                if (strcmp(attr[i], "dependencies") == 0) {
                    snprintf(deps, 256, "%s", attr[i + 1]);
                    found = 1;
                }
            d->deps_absent += !found;
        }
    }
}

static void on_end(void *data, const XML_Char *el)
{
    description *d = data;
    if (strcmp(el, "Outputs") == 0)
        d->in_outputs = 0;
}

static int parse_description(const char *path, description *d)
{
    memset(d, 0, sizeof *d);
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    static char buf[1 << 20];
    const size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    XML_Parser p = XML_ParserCreate("UTF-8");
    XML_SetUserData(p, d);
    XML_SetElementHandler(p, on_start, on_end);
    d->well_formed = XML_Parse(p, buf, (int)n, 1) != XML_STATUS_ERROR;
    if (!d->well_formed)
        printf("modelDescription.xml: %s at line %lu\n", XML_ErrorString(XML_GetErrorCode(p)),
               (unsigned long)XML_GetCurrentLineNumber(p));
    XML_ParserFree(p);
    return 1;
}

static const var *find_var(const description *d, const char *name)
{
    for (int i = 0; i < d->count; ++i)
        if (strcmp(d->vars[i].name, name) == 0)
            return &d->vars[i];
    return NULL;
}

/* ---- the binary ---- */

typedef struct api {
    void *handle;
#define FMI_FUNCTIONS(X)                                                                               \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance)               \
    X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate) X(Reset)     \
    X(GetReal) X(GetInteger) X(GetBoolean) X(GetString) X(SetReal) X(SetInteger) X(SetBoolean)        \
    X(SetString) X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate) X(SerializedFMUstateSize)              \
    X(SerializeFMUstate) X(DeSerializeFMUstate) X(GetDirectionalDerivative)                           \
    X(SetRealInputDerivatives) X(GetRealOutputDerivatives) X(DoStep) X(CancelStep) X(GetStatus)       \
    X(GetRealStatus) X(GetIntegerStatus) X(GetBooleanStatus) X(GetStringStatus)
#define FIELD(name) __typeof__(&fmi2##name) name;
    FMI_FUNCTIONS(FIELD)
#undef FIELD
} api;

static int load(api *f, const char *so)
{
    memset(f, 0, sizeof *f);
    f->handle = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!f->handle) {
        printf("dlopen %s: %s\n", so, dlerror());
        return 0;
    }
    int ok = 1;
#define RESOLVE(name)                                                    \
    *(void **)&f->name = dlsym(f->handle, "fmi2" #name);                 \
    if (!f->name) {                                                      \
        printf("missing fmi2" #name "\n");                               \
        ok = 0;                                                          \
    }
    FMI_FUNCTIONS(RESOLVE)
#undef RESOLVE
    return ok;
}

/* ---- the host's callbacks ---- */

typedef struct host_log {
    int messages, errors, warnings;
    char last[1024];
} host_log;

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    host_log *log = env;
    va_list ap;
    va_start(ap, message);
    vsnprintf(log->last, sizeof log->last, message, ap);
    va_end(ap);
    log->messages++;
    if (status >= fmi2Error)
        log->errors++;
    if (status == fmi2Warning && strcmp(category, "logStatusWarning") == 0)
        log->warnings++;
    (void)instance;
}

static fmi2Component instantiate(const api *f, const description *d, const char *name, host_log *log)
{
    const fmi2CallbackFunctions cb = {logger, calloc, free, NULL, log};
    /* the struct may be gone after fmi2Instantiate returns: the FMU copies it */
    return f->Instantiate(name, fmi2CoSimulation, d->guid, "file:///nonexistent", &cb, fmi2False, fmi2True);
}

static fmi2ValueReference vr_of(const description *d, const char *name)
{
    const var *v = find_var(d, name);
    if (!v) {
        printf("FAIL: no variable %s\n", name);
        exit(1);
    }
    return v->vr;
}

static double get_real(const api *f, fmi2Component c, const description *d, const char *name)
{
    const fmi2ValueReference vr = vr_of(d, name);
    double value = NAN;
    CHECK(f->GetReal(c, &vr, 1, &value) == fmi2OK, "get %s", name);
    return value;
}

static void set_real(const api *f, fmi2Component c, const description *d, const char *name, double value)
{
    const fmi2ValueReference vr = vr_of(d, name);
    CHECK(f->SetReal(c, &vr, 1, &value) == fmi2OK, "set %s = %g", name, value);
}

static void set_string(const api *f, fmi2Component c, const description *d, const char *name, const char *value)
{
    const fmi2ValueReference vr = vr_of(d, name);
    CHECK(f->SetString(c, &vr, 1, &value) == fmi2OK, "set %s = %s", name, value);
}

static int close_to(double a, double b, double rel)
{
    return fabs(a - b) <= rel * fmax(fabs(b), 1e-300) || a == b;
}

/* every declared variable is readable and settable as declared */
static void walk_variables(const api *f, const description *d)
{
    host_log log = {0};
    fmi2Component c = instantiate(f, d, "walk", &log);
    CHECK(c != NULL, "instantiate for the walk");
    if (!c)
        return;
    for (int pass = 0; pass < 2; ++pass) {
        for (int i = 0; i < d->count; ++i) {
            const var *v = &d->vars[i];
            const fmi2ValueReference vr = v->vr;
            const int settable = strcmp(v->causality, "output") != 0;
            if (pass == 0 && settable) { /* set the declared start, then read it back */
                CHECK(v->has_start, "%s has no start value", v->name);
                if (strcmp(v->type, "Real") == 0) {
                    const double s = strtod(v->start, NULL);
                    double back = NAN;
                    CHECK(f->SetReal(c, &vr, 1, &s) == fmi2OK && f->GetReal(c, &vr, 1, &back) == fmi2OK &&
                              close_to(back, s, 1e-15),
                          "%s: set start %s, read %.17g", v->name, v->start, back);
                } else if (strcmp(v->type, "Integer") == 0) {
                    const fmi2Integer s = atoi(v->start);
                    fmi2Integer back = -1;
                    CHECK(f->SetInteger(c, &vr, 1, &s) == fmi2OK && f->GetInteger(c, &vr, 1, &back) == fmi2OK &&
                              back == s,
                          "%s integer", v->name);
                } else if (strcmp(v->type, "Boolean") == 0) {
                    const fmi2Boolean s = strcmp(v->start, "true") == 0;
                    fmi2Boolean back = -1;
                    CHECK(f->SetBoolean(c, &vr, 1, &s) == fmi2OK && f->GetBoolean(c, &vr, 1, &back) == fmi2OK &&
                              back == s,
                          "%s boolean", v->name);
                } else {
                    const fmi2String s = v->start;
                    fmi2String back = NULL;
                    CHECK(f->SetString(c, &vr, 1, &s) == fmi2OK && f->GetString(c, &vr, 1, &back) == fmi2OK &&
                              back && strcmp(back, s) == 0,
                          "%s string", v->name);
                }
            }
            if (pass == 1) { /* after initialisation: everything readable, outputs finite */
                if (strcmp(v->type, "Real") == 0) {
                    double x = NAN;
                    CHECK(f->GetReal(c, &vr, 1, &x) == fmi2OK && isfinite(x), "read %s after init", v->name);
                }
                if (strcmp(v->causality, "output") == 0) {
                    const double one = 1.0;
                    CHECK(f->SetReal(c, &vr, 1, &one) == fmi2Error, "an output (%s) must not be settable", v->name);
                }
                if (strcmp(v->causality, "parameter") == 0 && strcmp(v->type, "Real") == 0) {
                    double x;
                    f->GetReal(c, &vr, 1, &x);
                    CHECK(f->SetReal(c, &vr, 1, &x) == fmi2Error, "a fixed parameter (%s) must not be settable now",
                          v->name);
                }
            }
        }
        if (pass == 0) {
            CHECK(f->SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0) == fmi2OK, "setup experiment");
            CHECK(f->EnterInitializationMode(c) == fmi2OK, "enter initialisation");
            CHECK(f->ExitInitializationMode(c) == fmi2OK, "exit initialisation: %s", log.last);
        }
    }
    f->Terminate(c);
    f->FreeInstance(c);
}

static void initialise(const api *f, fmi2Component c, host_log *log)
{
    CHECK(f->SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0) == fmi2OK, "setup experiment");
    CHECK(f->EnterInitializationMode(c) == fmi2OK, "enter initialisation");
    CHECK(f->ExitInitializationMode(c) == fmi2OK, "exit initialisation: %s", log->last);
}

/* direct library call with the same inputs and the same warm start
 * (the r* and its slope of the instance's previous evaluation) */
static tt_contact direct_tyre(const char *terrain, double width, double z0, double v, double omega,
                              double warm[2])
{
    tt_terrain_library lib;
    tt_terrain_library_builtin(&lib, NULL);
    const tt_terrain soil = tt_terrain_library_find(&lib, terrain)->soil;
    tt_terrain_library_free(&lib);
    tt_tyre tyre = tt_tyre_default();
    tyre.width = width;
    const tt_model model = tt_model_default();
    const double slip = tt_slip_from_speeds(v, omega, tyre.radius, tt_vehicle_default().slip_speed);
    tt_kinematics kin = tt_kinematics_at(z0, slip);
    kin.r_star_guess = warm[0];
    kin.r_star_slope = warm[1];
    tt_contact c;
    tt_contact_evaluate(&soil, &tyre, &model, &kin, &c, NULL);
    if (c.r_star > tyre.radius) {
        warm[0] = c.r_star;
        warm[1] = c.r_star_slope;
    }
    return c;
}

static void tyre_checks(const api *f, const description *d)
{
    host_log la = {0}, lb = {0};
    fmi2Component a = instantiate(f, d, "tyre A", &la), b = instantiate(f, d, "tyre B", &lb);
    CHECK(a && b && a != b, "two instances at once");
    CHECK(la.messages > 0, "the logger hears the FMU (%d messages)", la.messages);
    set_string(f, b, d, "terrain", "Dry sand");
    set_real(f, b, d, "tyre.width", 0.25);
    initialise(f, a, &la);
    initialise(f, b, &lb);
    const double inputs[3][3] = {{0.04, 1.0, 3.0}, {0.06, 2.0, 6.5}, {0.02, 1.5, 3.0}};
    double warm[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
    for (int which = 0; which < 2; ++which) /* initialisation evaluated the defaults: 0.05 m, 1 m/s, 2.5 rad/s */
        direct_tyre(which ? "Dry sand" : "LETE sand", which ? 0.25 : 0.3, 0.05, 1.0, 2.5, warm[which]);
    for (int k = 0; k < 3; ++k) {
        for (int which = 0; which < 2; ++which) {
            fmi2Component c = which ? b : a;
            set_real(f, c, d, "hub_sinkage", inputs[k][0]);
            set_real(f, c, d, "speed", inputs[k][1]);
            set_real(f, c, d, "omega", inputs[k][2]);
            CHECK(f->DoStep(c, 0.01 * k, 0.01, fmi2True) == fmi2OK, "do step");
            const tt_contact ref =
                direct_tyre(which ? "Dry sand" : "LETE sand", which ? 0.25 : 0.3, inputs[k][0], inputs[k][1],
                            inputs[k][2], warm[which]);
            const double fz = get_real(f, c, d, "Fz"), fx = get_real(f, c, d, "Fx"), my = get_real(f, c, d, "My");
            /* My in ISO 8855 axes: -M */
            CHECK(close_to(fz, ref.W, 1e-12) && close_to(fx, ref.DP, 1e-12) && close_to(my, -ref.M, 1e-12),
                  "instance %c step %d: Fz %.12g vs %.12g, Fx %.12g vs %.12g, My %.12g vs -%.12g", 'A' + which, k,
                  fz, ref.W, fx, ref.DP, my, ref.M);
            CHECK(close_to(get_real(f, c, d, "theta_f"), ref.theta_f, 1e-12), "theta_f");
        }
    }
    /* the rigid stage has no iteration: equal to 1e-12 */
    host_log lr = {0};
    fmi2Component r = instantiate(f, d, "rigid", &lr);
    set_string(f, r, d, "stage", "tread");
    initialise(f, r, &lr);
    set_real(f, r, d, "hub_sinkage", 0.05);
    set_real(f, r, d, "omega", 3.0);
    CHECK(f->DoStep(r, 0.0, 0.01, fmi2True) == fmi2OK, "rigid step");
    {
        tt_terrain_library lib;
        tt_terrain_library_builtin(&lib, NULL);
        const tt_tyre tyre = tt_tyre_default();
        const tt_model model = tt_model_stage(TT_STAGE_TREAD);
        tt_contact ref;
        tt_contact_eval(&tt_terrain_library_find(&lib, "LETE sand")->soil, &tyre, &model, 0.05,
                        tt_slip_from_speeds(1.0, 3.0, 0.4, 0.01), &ref, NULL);
        tt_terrain_library_free(&lib);
        const double fz = get_real(f, r, d, "Fz"), fx = get_real(f, r, d, "Fx");
        CHECK(close_to(fz, ref.W, 1e-12) && close_to(fx, ref.DP, 1e-12), "rigid: Fz %.17g vs %.17g", fz, ref.W);
        printf("  tyre FMU, rigid stage: Fz %.12g N, library %.12g N\n", fz, ref.W);
    }
    /* height input: z0 = r - height */
    const fmi2ValueReference use = vr_of(d, "use_hub_height");
    host_log lh = {0};
    fmi2Component h = instantiate(f, d, "height", &lh);
    const fmi2Boolean yes = fmi2True;
    CHECK(f->SetBoolean(h, &use, 1, &yes) == fmi2OK, "use_hub_height");
    initialise(f, h, &lh);
    set_real(f, h, d, "hub_height", 0.4 - 0.04);
    set_real(f, h, d, "omega", 3.0);
    f->DoStep(h, 0.0, 0.01, fmi2True);
    set_real(f, a, d, "hub_sinkage", 0.04);
    set_real(f, a, d, "speed", 1.0);
    set_real(f, a, d, "omega", 3.0);
    CHECK(close_to(get_real(f, h, d, "Fz"), get_real(f, a, d, "Fz"), 1e-8), "hub height input");
    /* steering: the slip angle, or the lateral speed, gives the library's Fy and Mz */
    {
        set_real(f, a, d, "slip_angle", 0.2); /* outputs follow the inputs without a step */
        tt_terrain_library lib;
        tt_terrain_library_builtin(&lib, NULL);
        const tt_tyre tyre = tt_tyre_default();
        const tt_model model = tt_model_default();
        tt_kinematics kin = tt_kinematics_at(0.04, tt_slip_from_speeds(1.0, 3.0, 0.4, 0.01));
        kin.slip_angle = 0.2;
        tt_contact ref;
        CHECK(tt_contact_evaluate(&tt_terrain_library_find(&lib, "LETE sand")->soil, &tyre, &model, &kin, &ref,
                                  NULL) == TT_OK, "library contact under a slip angle");
        tt_terrain_library_free(&lib);
        const double fy = get_real(f, a, d, "Fy"), mz = get_real(f, a, d, "Mz");
        CHECK(ref.Fy < 0.0 && close_to(fy, ref.Fy, 1e-8) && close_to(mz, ref.Mz, 1e-8),
              "slip angle 0.2 rad: Fy %.12g vs %.12g, Mz %.12g vs %.12g", fy, ref.Fy, mz, ref.Mz);
        printf("  tyre FMU, slip angle 0.2 rad: Fy %.8g N, Mz %.8g N m (library %.8g, %.8g)\n", fy, mz, ref.Fy,
               ref.Mz);
        host_log ll = {0};
        fmi2Component l = instantiate(f, d, "lateral speed", &ll);
        const fmi2ValueReference lateral = vr_of(d, "use_lateral_speed");
        CHECK(f->SetBoolean(l, &lateral, 1, &yes) == fmi2OK, "use_lateral_speed");
        initialise(f, l, &ll);
        set_real(f, l, d, "hub_sinkage", 0.04);
        set_real(f, l, d, "speed", 1.0);
        set_real(f, l, d, "omega", 3.0);
        set_real(f, l, d, "lateral_speed", tan(0.2));
        CHECK(f->DoStep(l, 0.0, 0.01, fmi2True) == fmi2OK, "step with a lateral speed");
        CHECK(close_to(get_real(f, l, d, "slip_angle_used"), 0.2, 1e-14) && close_to(get_real(f, l, d, "Fy"), fy, 1e-8),
              "lateral speed tan(0.2) m/s at 1 m/s: the slip angle 0.2 rad");
        f->FreeInstance(l);
        set_real(f, a, d, "slip_angle", 0.0);
    }
    /* reset and run again: the same answer */
    const double before = get_real(f, a, d, "Fz");
    CHECK(f->Reset(a) == fmi2OK, "reset");
    initialise(f, a, &la);
    set_real(f, a, d, "hub_sinkage", 0.04);
    set_real(f, a, d, "speed", 1.0);
    set_real(f, a, d, "omega", 3.0);
    CHECK(f->DoStep(a, 0.0, 0.01, fmi2True) == fmi2OK, "step after reset");
    CHECK(close_to(get_real(f, a, d, "Fz"), before, 1e-8), "the same after reset");
    f->FreeInstance(a);
    f->FreeInstance(b);
    f->FreeInstance(r);
    f->FreeInstance(h);
}

static void bad_times(const api *f, const description *d);

static void bad_parameters(const api *f, const description *d)
{
    host_log log = {0};
    fmi2Component c = instantiate(f, d, "bad", &log);
    const fmi2ValueReference width = vr_of(d, "tyre.width"), terrain = vr_of(d, "terrain");
    const double negative = -0.3;
    const int before = log.errors;
    CHECK(f->SetReal(c, &width, 1, &negative) == fmi2Error, "negative width refused");
    CHECK(log.errors == before + 1 && strstr(log.last, "width = -0.3 m"), "logged: %s", log.last);
    const fmi2String moon = "moon dust";
    CHECK(f->SetString(c, &terrain, 1, &moon) == fmi2Error, "unknown terrain refused");
    CHECK(strstr(log.last, "unknown terrain 'moon dust'") != NULL, "logged: %s", log.last);
    /* the string parameters take exactly their choice's names */
    const struct {
        const char *variable;
        tt_choice_id id;
    } strings[] = {{"stage", TT_CHOICE_STAGE}, {"wheel_torque", TT_CHOICE_WHEEL_TORQUE}};
    for (size_t k = 0; k < sizeof strings / sizeof strings[0]; ++k) {
        int found = 0;
        for (int i = 0; i < d->count; ++i)
            found |= strcmp(d->vars[i].name, strings[k].variable) == 0;
        if (!found)
            continue; /* wheel_torque is the quarter car's */
        const fmi2ValueReference ref = vr_of(d, strings[k].variable);
        const tt_choice_info *ch = tt_choice(strings[k].id);
        for (int i = 0; i < ch->count; ++i) {
            const fmi2String name = ch->names[i];
            CHECK(f->SetString(c, &ref, 1, &name) == fmi2OK, "%s = %s accepted", strings[k].variable, name);
        }
        const fmi2String wrong = "not-a-name";
        CHECK(f->SetString(c, &ref, 1, &wrong) == fmi2Error, "%s = not-a-name refused", strings[k].variable);
        const fmi2String back = ch->names[strings[k].id == TT_CHOICE_STAGE ? TT_STAGE_PNEUMATIC : 0];
        f->SetString(c, &ref, 1, &back);
    }
    const double nan_value = NAN;
    CHECK(f->SetReal(c, &width, 1, &nan_value) == fmi2Error, "NaN refused: %s", log.last);
    const fmi2ValueReference bogus = 9999;
    double x;
    CHECK(f->GetReal(c, &bogus, 1, &x) == fmi2Error, "unknown value reference");
    CHECK(f->DoStep(c, 0.0, 0.01, fmi2True) == fmi2Error, "step before initialisation");
    const fmi2CallbackFunctions cb = {logger, calloc, free, NULL, &log};
    CHECK(f->Instantiate("wrong guid", fmi2CoSimulation, "{not-this-one}", "", &cb, 0, 1) == NULL, "wrong GUID");
    CHECK(f->Instantiate("wrong type", fmi2ModelExchange, d->guid, "", &cb, 0, 1) == NULL, "Model Exchange refused");
    f->FreeInstance(c);
    bad_times(f, d);
}

/* the time contract: finite start and stop, steps that follow each other,
 * and a step too long to sub-step refused instead of silently skipped */
static void bad_times(const api *f, const description *d)
{
    host_log log = {0};
    fmi2Component c = instantiate(f, d, "times", &log);
    CHECK(f->SetupExperiment(c, fmi2False, 0, NAN, fmi2False, 0) == fmi2Error, "NaN start time refused");
    CHECK(strstr(log.last, "must be finite") != NULL, "logged: %s", log.last);
    CHECK(f->SetupExperiment(c, fmi2False, 0, 1.0, fmi2True, 0.5) == fmi2Error, "stop before start refused");
    initialise(f, c, &log);
    CHECK(f->DoStep(c, 0.0, 0.01, fmi2True) == fmi2OK, "a first step: %s", log.last);
    CHECK(f->DoStep(c, 0.0, 0.01, fmi2True) == fmi2Error, "a step that goes back refused");
    CHECK(strstr(log.last, "is not the current time") != NULL, "logged: %s", log.last);
    f->FreeInstance(c);
    if (strcmp(d->identifier, "terratyre_quarter_car") != 0)
        return;
    c = instantiate(f, d, "huge step", &log);
    initialise(f, c, &log);
    const double v0 = get_real(f, c, d, "v");
    CHECK(f->DoStep(c, 0.0, 1e20, fmi2True) == fmi2Error, "a 1e20 s step refused");
    CHECK(strstr(log.last, "sub-steps") != NULL && get_real(f, c, d, "v") == v0, "logged, state kept: %s",
          log.last);
    f->FreeInstance(c);
}

/* the quarter car FMU against `terratyre simulate` of the default scenario */
static void quarter_car_checks(const api *f, const description *d, const char *reference, int quick)
{
    host_log la = {0}, lb = {0};
    fmi2Component a = instantiate(f, d, "car A", &la), b = instantiate(f, d, "car B", &lb);
    CHECK(a && b, "two instances");
    set_string(f, b, d, "terrain", "Sandy loam 4");
    set_real(f, b, d, "vehicle.body_mass", 400.0);
    initialise(f, a, &la);
    initialise(f, b, &lb);
    /* instance B mirrored by direct library calls */
    tt_terrain_library lib;
    tt_terrain_library_builtin(&lib, NULL);
    const tt_tyre tyre = tt_tyre_default();
    const tt_model model = tt_model_default();
    tt_quarter_car qc;
    memset(&qc, 0, sizeof qc);
    qc.soil = &tt_terrain_library_find(&lib, "Sandy loam 4")->soil;
    qc.tyre = &tyre;
    qc.model = &model;
    qc.vehicle = tt_vehicle_default();
    qc.vehicle.body_mass = 400.0;
    qc.torque.kind = TT_TORQUE_CONSTANT;
    qc.torque.value = 600.0;
    tt_qc_state mirror;
    tt_qc_init(&mirror, 1.0, 2.5);
    double worst_direct = 0.0;
    FILE *ref = reference ? fopen(reference, "r") : NULL;
    CHECK(!reference || ref, "open %s", reference ? reference : "");
    char line[4096];
    int header = 0, compared = 0;
    double worst = 0.0;
    const double h = 0.01;
    const int steps = quick ? 100 : 1000;
    for (int k = 0; k <= steps; ++k) {
        const double t = k * h;
        if (k > 0) {
            set_real(f, a, d, "torque", 1000.0);
            set_real(f, b, d, "torque", 600.0);
            CHECK(f->DoStep(a, (k - 1) * h, h, fmi2True) == fmi2OK, "step %d: %s", k, la.last);
            CHECK(f->DoStep(b, (k - 1) * h, h, fmi2True) == fmi2OK, "step B %d", k);
            /* 10 ms in 1 ms RK4 sub-steps to the same end time, as the FMU runs it: the
             * same inputs to the last bit, so the same warm starts and passes */
            const tt_qc_integrator rk4 = {0, h / 10.0, 0.0, 0.0};
            double unused = 0.0;
            tt_qc_run(&qc, &mirror, (k - 1) * h + h, &rk4, &unused, NULL);
            tt_qc_output o;
            tt_qc_output_at(&qc, &mirror, &o, NULL);
            const double pairs[][2] = {{get_real(f, b, d, "v"), o.v}, {get_real(f, b, d, "omega"), o.omega},
                                       {get_real(f, b, d, "hub_sinkage"), o.hub_sinkage}, {get_real(f, b, d, "Fz"), o.Fz},
                                       {get_real(f, b, d, "Fx"), o.Fx}, {-get_real(f, b, d, "My"), o.My}};
            for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; ++i) {
                worst_direct = fmax(worst_direct, fabs(pairs[i][0] - pairs[i][1]) / fmax(fabs(pairs[i][1]), 1e-300));
                CHECK(close_to(pairs[i][0], pairs[i][1], 1e-12), "B vs library at t = %g: %.17g vs %.17g", t,
                      pairs[i][0], pairs[i][1]);
            }
        }
        if (!ref)
            continue;
        /* the matching CSV row */
        double row[32] = {0};
        while (fgets(line, sizeof line, ref)) {
            if (line[0] == '#')
                continue;
            if (!header) {
                header = 1;
                continue;
            }
            int n = 0;
            for (char *p = strtok(line, ","); p && n < 32; p = strtok(NULL, ","))
                row[n++] = strtod(p, NULL);
            break;
        }
        CHECK(fabs(row[0] - t) < 1e-9, "reference row for t = %g (got %g)", t, row[0]);
        const struct {
            const char *name;
            int column;
        } cols[] = {{"v", 2}, {"omega", 3}, {"slip", 4}, {"hub_sinkage", 5}, {"body_position", 7},
                    {"Fz", 8}, {"Fx", 9}, {"My", 10}};
        for (size_t i = 0; i < sizeof cols / sizeof cols[0]; ++i) {
            /* My: ISO 8855 in the FMU, the resisting torque in the CLI's CSV */
            const double sign = strcmp(cols[i].name, "My") == 0 ? -1.0 : 1.0;
            const double got = sign * get_real(f, a, d, cols[i].name), want = row[cols[i].column];
            const double e = fabs(got - want) / fmax(fabs(want), 1e-6);
            worst = fmax(worst, e);
            CHECK(e <= 1e-6, "t = %g %s: FMU %.12g, simulate %.12g", t, cols[i].name, got, want);
        }
        ++compared;
    }
    tt_terrain_library_free(&lib);
    printf("  quarter-car FMU vs direct tt_qc_step: worst relative difference %.3g\n", worst_direct);
    if (ref) {
        fclose(ref);
        printf("  quarter-car FMU vs terratyre simulate: %d communication points (10 ms), worst relative "
               "difference %.3g\n", compared, worst);
    }
    CHECK(fabs(get_real(f, a, d, "v") - get_real(f, b, d, "v")) > 0.1, "the two instances differ");
    /* reset, run again, same state */
    const double v_before = get_real(f, a, d, "v");
    CHECK(f->Reset(a) == fmi2OK, "reset");
    initialise(f, a, &la);
    for (int k = 1; k <= steps; ++k) {
        set_real(f, a, d, "torque", 1000.0);
        f->DoStep(a, (k - 1) * h, h, fmi2True);
    }
    CHECK(close_to(get_real(f, a, d, "v"), v_before, 1e-9), "the same after reset");
    /* a weak terrain: discard, terminated, a logged message */
    host_log lw = {0};
    fmi2Component w = instantiate(f, d, "weak", &lw);
    set_string(f, w, d, "terrain", "Sandy loam 6");
    initialise(f, w, &lw);
    fmi2Status st = fmi2OK;
    int k = 0;
    while (st == fmi2OK && k < 200) {
        st = f->DoStep(w, k * h, h, fmi2True);
        ++k;
    }
    fmi2Boolean terminated = fmi2False;
    f->GetBooleanStatus(w, fmi2Terminated, &terminated);
    CHECK(st == fmi2Discard && terminated && strstr(lw.last, "immobilised"), "immobilised: status %d, %s", st,
          lw.last);
    /* fmi2LastSuccessfulTime is the time of the state: the RK4 sub-step
     * (1 ms) where the sinkage passed the limit, inside the discarded step */
    double last_time = NAN;
    CHECK(f->GetRealStatus(w, fmi2LastSuccessfulTime, &last_time) == fmi2OK, "last successful time");
    const double step_start = (k - 1) * h;
    CHECK(last_time > step_start && last_time <= step_start + h &&
              fabs(last_time * 1e3 - round(last_time * 1e3)) < 1e-9,
          "last successful time %.17g s: a 1 ms sub-step inside the discarded step from %g s", last_time,
          step_start);
    /* a stiff stall (wheel-spin stiffness ~1e5 1/s) at 1 ms sub-steps: RK4 is
     * beyond its stability limit, and the host hears it */
    host_log ls = {0};
    fmi2Component s = instantiate(f, d, "stiff", &ls);
    set_string(f, s, d, "terrain", "Upland sandy loam");
    initialise(f, s, &ls);
    int warned = 0, after = 0;
    for (k = 0; k < 400 && after < 5; ++k) { /* and steps on after a warning */
        set_real(f, s, d, "torque", 500.0);
        st = f->DoStep(s, k * h, h, fmi2True);
        CHECK(st == fmi2OK || st == fmi2Warning, "stiff stall step %d: status %d, %s", k, st, ls.last);
        warned |= st == fmi2Warning;
        after += warned;
    }
    CHECK(warned && after == 5 && ls.warnings > 0 && strstr(ls.last, "beyond the stability limit"),
          "a stiff stall at 1 ms warns: status %d, %d warnings, %s", st, ls.warnings, ls.last);
    f->FreeInstance(a);
    f->FreeInstance(b);
    f->FreeInstance(w);
    f->FreeInstance(s);
}

#include "fmu_harness_hosts.c"

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: fmu_harness UNZIPPED_DIR [REFERENCE.csv] [--quick]\n");
        return 2;
    }
    const char *dir = argv[1];
    const char *reference = NULL;
    int quick = 0;
    for (int i = 2; i < argc; ++i) {
        if (strcmp(argv[i], "--quick") == 0)
            quick = 1;
        else
            reference = argv[i];
    }
    char path[2048];
    description d;
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    CHECK(parse_description(path, &d), "read %s", path);
    CHECK(d.well_formed, "modelDescription.xml is well-formed");
    CHECK(strcmp(d.fmi_version, "2.0") == 0, "fmiVersion 2.0");
    CHECK(d.identifier[0] && d.count > 0, "a model identifier and variables");
    int outputs = 0;
    for (int i = 0; i < d.count; ++i) {
        outputs += strcmp(d.vars[i].causality, "output") == 0;
        CHECK(d.vars[i].vr == (unsigned)i, "value references in order");
        CHECK(d.vars[i].type[0], "%s has a type", d.vars[i].name);
    }
    CHECK(d.outputs_listed == 2 * outputs, "every output in Outputs and InitialUnknowns");
    /* direct feedthrough: the tyre's outputs list exactly its inputs (1-based
     * indices); the quarter car's list none (they act through a step) */
    char inputs[256] = "";
    for (int i = 0; i < d.count; ++i)
        if (strcmp(d.vars[i].causality, "input") == 0)
            snprintf(inputs + strlen(inputs), sizeof inputs - strlen(inputs), "%s%d", inputs[0] ? " " : "", i + 1);
    const int tyre = strcmp(d.identifier, "terratyre_tyre") == 0;
    CHECK(d.output_deps_count == outputs && d.deps_absent == 0, "every output declares its dependencies");
    for (int i = 0; i < d.output_deps_count; ++i)
        CHECK(strcmp(d.output_deps[i], tyre ? inputs : "") == 0, "output %d depends on '%s', expected '%s'", i,
              d.output_deps[i], tyre ? inputs : "");
    snprintf(path, sizeof path, "%s/documentation/index.html", dir);
    FILE *index = fopen(path, "r");
    CHECK(index != NULL, "documentation/index.html is in the FMU");
    if (index)
        fclose(index);
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dir, d.identifier);
    api f;
    if (!load(&f, path)) {
        printf("0 passed, 1 failed\n");
        return 1;
    }
    CHECK(strcmp(f.GetVersion(), "2.0") == 0 && strcmp(f.GetTypesPlatform(), "default") == 0, "version, platform");
    walk_variables(&f, &d);
    bad_parameters(&f, &d);
    host_checks(&f, &d, tyre);
    if (strcmp(d.identifier, "terratyre_tyre") == 0)
        tyre_checks(&f, &d);
    else
        quarter_car_checks(&f, &d, reference, quick);
    dlclose(f.handle);
    printf("%s: %d passed, %d failed\n", d.identifier, passed, failed);
    return failed ? 1 : 0;
}
