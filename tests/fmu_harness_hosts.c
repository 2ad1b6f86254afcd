/* What real co-simulation hosts do that the FMI checkers do not (issue
 * 31), included by fmu_harness.c: outputs read in Initialization Mode,
 * rollback by state save and restore (and through a serialised buffer
 * into a new instance), refused foreign or corrupted states, and soil
 * values that do not apply. */

/* Every output read between enter and exit of Initialization Mode is the
 * one after exit, and the named ones are not 0 there (they were 0 before). */
static void outputs_in_initialization(const api *f, const description *d, const char *const *names, int count)
{
    host_log log = {0};
    fmi2Component c = instantiate(f, d, "init", &log);
    CHECK(f->SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0) == fmi2OK, "setup experiment");
    CHECK(f->EnterInitializationMode(c) == fmi2OK, "enter initialisation");
    double during[128];
    for (int i = 0; i < d->count; ++i)
        if (strcmp(d->vars[i].causality, "output") == 0)
            during[i] = get_real(f, c, d, d->vars[i].name);
    CHECK(f->ExitInitializationMode(c) == fmi2OK, "exit initialisation: %s", log.last);
    for (int i = 0; i < d->count; ++i)
        if (strcmp(d->vars[i].causality, "output") == 0) {
            const double after = get_real(f, c, d, d->vars[i].name);
            CHECK(memcmp(&during[i], &after, sizeof after) == 0, "%s read in Initialization Mode is %.17g, after "
                  "it %.17g", d->vars[i].name, during[i], after);
        }
    for (int k = 0; k < count; ++k)
        CHECK(get_real(f, c, d, names[k]) != 0.0, "%s is not 0 at t = 0", names[k]);
    f->Terminate(c);
    f->FreeInstance(c);
}

static void run_for(const api *f, fmi2Component c, double *t, double seconds, double h)
{
    for (int k = 0; k < (int)(seconds / h + 0.5); ++k, *t += h)
        CHECK(f->DoStep(c, *t, h, fmi2True) == fmi2OK, "step at t = %g", *t);
}

static int same_outputs(const api *f, fmi2Component a, fmi2Component b, const description *d)
{
    for (int i = 0; i < d->count; ++i) {
        if (strcmp(d->vars[i].causality, "output") != 0)
            continue;
        double x = NAN, y = NAN;
        const fmi2ValueReference vr = d->vars[i].vr;
        if (f->GetReal(a, &vr, 1, &x) != fmi2OK || f->GetReal(b, &vr, 1, &y) != fmi2OK ||
            memcmp(&x, &y, sizeof x) != 0) {
            printf("  %s: %.17g against %.17g\n", d->vars[i].name, x, y);
            return 0;
        }
    }
    return 1;
}

/* Run 5 s, save, run 1 s, restore, run 1 s again: the same bits; through
 * a serialised buffer into a fresh instance: the same bits as a run that
 * never stopped.  Foreign, truncated and corrupted buffers are refused. */
static void rollback(const api *f, const description *d)
{
    host_log log = {0}, log2 = {0}, log3 = {0};
    const double h = 0.01;
    fmi2Component c = instantiate(f, d, "rollback", &log), straight = instantiate(f, d, "straight", &log2);
    initialise(f, c, &log);
    initialise(f, straight, &log2);
    double t = 0.0, t2 = 0.0;
    run_for(f, c, &t, 5.0, h);
    run_for(f, straight, &t2, 6.0, h);
    fmi2FMUstate saved = NULL;
    CHECK(f->GetFMUstate(c, &saved) == fmi2OK && saved, "fmi2GetFMUstate: %s", log.last);
    const double t_saved = t;
    run_for(f, c, &t, 1.0, h);
    CHECK(same_outputs(f, c, straight, d), "a saved run goes on as an uninterrupted one");
    CHECK(f->SetFMUstate(c, saved) == fmi2OK, "fmi2SetFMUstate: %s", log.last);
    t = t_saved;
    run_for(f, c, &t, 1.0, h);
    CHECK(same_outputs(f, c, straight, d), "restored at 5 s and run 1 s: the same bits as the first time");
    size_t size = 0;
    CHECK(f->SerializedFMUstateSize(c, saved, &size) == fmi2OK && size > 0, "serialised size");
    fmi2Byte *bytes = malloc(size);
    CHECK(f->SerializeFMUstate(c, saved, bytes, size) == fmi2OK, "serialise: %s", log.last);
    f->FreeFMUstate(c, &saved);
    CHECK(saved == NULL, "fmi2FreeFMUstate clears the handle");
    f->Terminate(c);
    f->FreeInstance(c);
    fmi2Component fresh = instantiate(f, d, "fresh", &log3);
    initialise(f, fresh, &log3);
    fmi2FMUstate back = NULL;
    CHECK(f->DeSerializeFMUstate(fresh, bytes, size, &back) == fmi2OK && back, "deserialise: %s", log3.last);
    CHECK(f->SetFMUstate(fresh, back) == fmi2OK, "set the deserialised state: %s", log3.last);
    double t3 = t_saved;
    run_for(f, fresh, &t3, 1.0, h);
    CHECK(same_outputs(f, fresh, straight, d), "a state serialised, freed and restored into a new instance "
                                               "continues bit for bit");
    fmi2FMUstate refused = NULL;
    log3.errors = 0;
    CHECK(f->DeSerializeFMUstate(fresh, bytes, size - 1, &refused) == fmi2Error && !refused &&
              strstr(log3.last, "truncated"),
          "a truncated buffer is refused: %s", log3.last);
    bytes[size / 2] ^= 0x40;
    CHECK(f->DeSerializeFMUstate(fresh, bytes, size, &refused) == fmi2Error && !refused &&
              strstr(log3.last, "corrupted"),
          "a corrupted buffer is refused: %s", log3.last);
    bytes[size / 2] ^= 0x40;
    memcpy(bytes, "notours", 7);
    CHECK(f->DeSerializeFMUstate(fresh, bytes, size, &refused) == fmi2Error && !refused,
          "a foreign buffer is refused: %s", log3.last);
    free(bytes);
    f->FreeFMUstate(fresh, &back);
    f->Terminate(fresh);
    f->FreeInstance(fresh);
    f->Terminate(straight);
    f->FreeInstance(straight);
}

/* With a library terrain the soil.* values read back are the terrain's,
 * and one set to another value is refused at initialisation, not
 * ignored (setting the value in use, as a host writing every start value
 * does, is accepted). */
static void soil_values_that_do_not_apply(const api *f, const description *d)
{
    host_log log = {0};
    fmi2Component c = instantiate(f, d, "soil", &log);
    set_string(f, c, d, "terrain", "Dry sand");
    CHECK(get_real(f, c, d, "soil.c") == 1040.0 && get_real(f, c, d, "soil.phi") == 28.0,
          "Dry sand's c and phi are read back (%g Pa, %g deg), not LETE sand's", get_real(f, c, d, "soil.c"),
          get_real(f, c, d, "soil.phi"));
    set_real(f, c, d, "soil.c", 1500.0);
    CHECK(f->SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0) == fmi2OK, "setup experiment");
    CHECK(f->EnterInitializationMode(c) == fmi2OK, "enter initialisation");
    CHECK(f->ExitInitializationMode(c) == fmi2Error && strstr(log.last, "soil.c was set"),
          "soil.c set with a library terrain is refused: %s", log.last);
    f->FreeInstance(c);
}

/* Every numeric input and parameter declares min and max, and they are
 * the ranges enforced: each bound is accepted, the next value out refused. */
static void declared_ranges(const api *f, const description *d)
{
    for (int i = 0; i < d->count; ++i) {
        const var *v = &d->vars[i];
        if (strcmp(v->causality, "output") == 0 || strcmp(v->type, "Real") != 0)
            continue;
        CHECK(isfinite(v->min) || isfinite(v->max), "%s declares its range", v->name);
        for (int side = 0; side < 2; ++side) {
            const double bound = side ? v->max : v->min;
            if (!isfinite(bound))
                continue;
            host_log log = {0};
            fmi2Component c = instantiate(f, d, "range", &log);
            /* beyond by a hair (a unit's conversion makes the last few
             * shown values round alike) */
            const double beyond = bound + (side ? 1.0 : -1.0) * fmax(fabs(bound) * 1e-12, 1e-300);
            CHECK(f->SetReal(c, &v->vr, 1, &bound) == fmi2OK, "%s = its declared %s %.17g is accepted: %s",
                  v->name, side ? "max" : "min", bound, log.last);
            CHECK(f->SetReal(c, &v->vr, 1, &beyond) == fmi2Error, "%s = %.17g, beyond its declared %s, is refused",
                  v->name, beyond, side ? "max" : "min");
            f->FreeInstance(c);
        }
    }
}

/* The GUID is a UUID; unknown status kinds are fmi2Discard; a stop time is
 * honoured; a gap between steps is refused however far the start time. */
static void conformance(const api *f, const description *d)
{
    unsigned a, b, c4, e;
    unsigned long long tail;
    CHECK(sscanf(d->guid, "{%8x-%4x-%4x-%4x-%12llx}", &a, &b, &c4, &e, &tail) == 5 && (c4 >> 12) == 8 &&
              strlen(d->guid) == 38,
          "the GUID %s is a UUID (version 8, hashed from the interface)", d->guid);
    host_log log = {0};
    fmi2Component c = instantiate(f, d, "status", &log);
    fmi2Status status;
    fmi2Integer count;
    CHECK(f->GetStatus(c, fmi2DoStepStatus, &status) == fmi2Discard, "fmi2GetStatus: fmi2Discard");
    CHECK(f->GetIntegerStatus(c, fmi2DoStepStatus, &count) == fmi2Discard, "fmi2GetIntegerStatus: fmi2Discard");
    CHECK(f->SetupExperiment(c, fmi2False, 0, 1.7e9, fmi2True, 1.7e9 + 0.05) == fmi2OK, "a far start time");
    CHECK(f->EnterInitializationMode(c) == fmi2OK && f->ExitInitializationMode(c) == fmi2OK, "initialised");
    CHECK(f->DoStep(c, 1.7e9 + 0.9, 0.01, fmi2True) == fmi2Error && strstr(log.last, "is not the current time"),
          "from t = 1.7e9 s a step that skips 0.9 s is refused: %s", log.last);
    CHECK(f->DoStep(c, 1.7e9, 0.01, fmi2True) == fmi2OK, "a step from the current time: %s", log.last);
    CHECK(f->DoStep(c, 1.7e9 + 0.01, 0.1, fmi2True) == fmi2Error && strstr(log.last, "stop time"),
          "a step past the stop time is refused: %s", log.last);
    f->FreeInstance(c);
}

static double tyre_at(const api *f, fmi2Component c, const description *d, double v, double omega, double vy,
                      const char *output)
{
    set_real(f, c, d, "speed", v);
    set_real(f, c, d, "omega", omega);
    set_real(f, c, d, "lateral_speed", vy);
    return get_real(f, c, d, output);
}

/* A wheel rolling backward is the forward one turned by 180 degrees: F_x,
 * F_y and M_y change sign, F_z and M_z do not.  A spinning wheel sliding
 * sideways through v = 0: forces bounded and continuous (F_y was 0 at
 * v = 0 and -4 279 N at 0.01 m/s: kappa tan(beta) vanished with v). */
static void low_speed_and_reversing(const api *f, const description *d)
{
    host_log log = {0};
    fmi2Component c = instantiate(f, d, "reversing", &log);
    const fmi2ValueReference lat = vr_of(d, "use_lateral_speed");
    const fmi2Boolean on = fmi2True;
    CHECK(f->SetBoolean(c, &lat, 1, &on) == fmi2OK, "lateral-speed mode");
    initialise(f, c, &log);
    set_real(f, c, d, "hub_sinkage", 0.04);
    static const char *const odd[] = {"Fx", "Fy", "My"}, *const even[] = {"Fz", "Mz"};
    for (int k = 0; k < 3; ++k) {
        const double fwd = tyre_at(f, c, d, 1.0, 2.5, 0.2, odd[k]), back = tyre_at(f, c, d, -1.0, -2.5, -0.2, odd[k]);
        CHECK(fwd != 0.0 && close_to(back, -fwd, 1e-9), "backward %s = %.12g, forward %.12g: mirrored", odd[k], back,
              fwd);
    }
    for (int k = 0; k < 2; ++k) {
        const double fwd = tyre_at(f, c, d, 1.0, 2.5, 0.2, even[k]), back = tyre_at(f, c, d, -1.0, -2.5, -0.2, even[k]);
        CHECK(close_to(back, fwd, 1e-9), "backward %s = %.12g, forward %.12g: the same", even[k], back, fwd);
    }
    double last = NAN, largest = 0.0, jump = 0.0, at0 = NAN;
    for (int i = -20; i <= 20; ++i) {
        const double fy = tyre_at(f, c, d, 0.001 * i, 2.5, 0.1, "Fy");
        largest = fmax(largest, fabs(fy));
        if (!isnan(last))
            jump = fmax(jump, fabs(fy - last));
        if (i == 0)
            at0 = fy;
        last = fy;
        CHECK(isfinite(fy), "F_y finite at v = %g", 0.001 * i);
    }
    printf("  spinning at 2.5 rad/s, sliding sideways at 0.1 m/s: F_y %.6g N at v = 0, largest %.6g N, largest "
           "change per 1 mm/s %.4g N\n", at0, largest, jump);
    CHECK(fabs(at0) > 0.2 * largest && jump < 0.1 * largest,
          "F_y through v = 0 is continuous and not 0 at standstill (%.6g N there, steps up to %.4g N of %.6g)", at0,
          jump, largest);
    f->FreeInstance(c);
}

static void host_checks(const api *f, const description *d, int tyre)
{
    static const char *const tyre_outputs[] = {"Fz", "Fx", "r_star"};
    static const char *const car_outputs[] = {"v", "omega", "applied_torque"};
    if (tyre)
        outputs_in_initialization(f, d, tyre_outputs, 3);
    else
        outputs_in_initialization(f, d, car_outputs, 3);
    if (!tyre)
        rollback(f, d);
    soil_values_that_do_not_apply(f, d);
    declared_ranges(f, d);
    conformance(f, d);
    if (tyre)
        low_speed_and_reversing(f, d);
}
