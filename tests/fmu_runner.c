/* A minimal FMI 2.0 Co-Simulation host that builds for Linux and, with
 * mingw-w64, for Windows: it loads an FMU binary (dlopen or LoadLibrary),
 * reads commands from stdin and prints every value it gets with %.17g, so
 * the same script run against the linux64 .so and, under wine64,
 * the win64 .dll can be compared (tests/fmu_windows.py).
 *
 * Commands, one a line: instantiate GUID | setr VR VALUE | sets VR TEXT |
 * setb VR 0|1 | init START | step T H | getr VR | free
 * Usage: fmu_runner BINARY < SCRIPT */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#endif

#include "../src/fmu/fmi2.h"

static void *open_binary(const char *path)
{
#ifdef _WIN32
    return (void *)LoadLibraryA(path);
#else
    return dlopen(path, RTLD_NOW | RTLD_LOCAL);
#endif
}

static void *symbol(void *lib, const char *name)
{
#ifdef _WIN32
    return (void *)GetProcAddress((HMODULE)lib, name);
#else
    return dlsym(lib, name);
#endif
}

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    (void)env, (void)instance, (void)status, (void)category, (void)message;
}

#define FUNCTIONS(X)                                                                                    \
    X(Instantiate) X(FreeInstance) X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) \
    X(GetReal) X(SetReal) X(SetString) X(SetBoolean) X(DoStep)

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: fmu_runner BINARY < SCRIPT\n");
        return 2;
    }
    void *lib = open_binary(argv[1]);
    if (!lib) {
        fprintf(stderr, "cannot load %s\n", argv[1]);
        return 1;
    }
#define DECLARE(name) __typeof__(&fmi2##name) name = NULL;
    FUNCTIONS(DECLARE)
#define RESOLVE(name)                                                   \
    *(void **)&name = symbol(lib, "fmi2" #name);                        \
    if (!name) {                                                        \
        fprintf(stderr, "missing fmi2" #name " in %s\n", argv[1]);      \
        return 1;                                                       \
    }
    FUNCTIONS(RESOLVE)
    const fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = NULL;
    char line[1024], word[32], text[512];
    while (fgets(line, sizeof line, stdin)) {
        unsigned vr;
        double a, b;
        int status = fmi2OK;
        if (sscanf(line, "%31s", word) != 1)
            continue;
        if (strcmp(word, "instantiate") == 0 && sscanf(line, "%*s %511s", text) == 1) {
            c = Instantiate("runner", fmi2CoSimulation, text, "", &cb, fmi2False, fmi2False);
            status = c ? fmi2OK : fmi2Error;
        } else if (strcmp(word, "setr") == 0 && sscanf(line, "%*s %u %lf", &vr, &a) == 2) {
            status = SetReal(c, &vr, 1, &a);
        } else if (strcmp(word, "sets") == 0 && sscanf(line, "%*s %u %511[^\n]", &vr, text) == 2) {
            const char *value = text;
            status = SetString(c, &vr, 1, &value);
        } else if (strcmp(word, "setb") == 0 && sscanf(line, "%*s %u %lf", &vr, &a) == 2) {
            const fmi2Boolean value = a != 0.0;
            status = SetBoolean(c, &vr, 1, &value);
        } else if (strcmp(word, "init") == 0 && sscanf(line, "%*s %lf", &a) == 1) {
            status = SetupExperiment(c, fmi2False, 0.0, a, fmi2False, 0.0);
            if (status == fmi2OK)
                status = EnterInitializationMode(c);
            if (status == fmi2OK)
                status = ExitInitializationMode(c);
        } else if (strcmp(word, "step") == 0 && sscanf(line, "%*s %lf %lf", &a, &b) == 2) {
            status = DoStep(c, a, b, fmi2True);
        } else if (strcmp(word, "getr") == 0 && sscanf(line, "%*s %u", &vr) == 1) {
            double value = 0.0;
            status = GetReal(c, &vr, 1, &value);
            printf("%u %.17g\n", vr, value);
        } else if (strcmp(word, "free") == 0) {
            FreeInstance(c);
            c = NULL;
        } else {
            fprintf(stderr, "bad command: %s", line);
            return 2;
        }
        if (status != fmi2OK) {
            printf("status %d at: %s", status, line);
        }
    }
    return 0;
}
