/* terratyre_mex(COMMAND, ...): the dispatcher, the errors and the
 * argument readers every command shares. */
#include "gateway.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static void raise(const char *id, const char *format, va_list ap)
{
    char message[2048];
    vsnprintf(message, sizeof message, format, ap);
    mexErrMsgIdAndTxt(id, "%s", message);
}

void gw_input_error(const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    raise("terratyre:InputError", format, ap);
    va_end(ap);
}

void gw_model_error(const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    raise("terratyre:ModelError", format, ap);
    va_end(ap);
}

char *gw_text(const mxArray *a, const char *what)
{
    if (!a || !mxIsChar(a) || (mxGetM(a) != 1 && mxGetNumberOfElements(a) != 0))
        gw_input_error("%s must be a character vector ('...')", what);
    char *text = mxArrayToString(a);
    if (!text)
        gw_input_error("%s could not be read as text", what);
    return text;
}

double gw_scalar(const mxArray *a, const char *what)
{
    if (!a || !mxIsDouble(a) || mxIsComplex(a) || mxIsSparse(a) || mxGetNumberOfElements(a) != 1)
        gw_input_error("%s must be a real double scalar", what);
    const double v = mxGetScalar(a);
    if (!isfinite(v))
        gw_input_error("%s = %g must be finite", what, v);
    return v;
}

static int same_name(const char *a, const char *b)
{
    for (; *a && *b; ++a, ++b)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b))
            return 0;
    return *a == *b;
}

void gw_name_values(const char *command, int count, const mxArray *const *args, const char *const *names,
                    int name_count, const mxArray **values)
{
    for (int k = 0; k < name_count; ++k)
        values[k] = NULL;
    if (count % 2 != 0)
        gw_input_error("terratyre.%s: name-value arguments come in pairs (%d given)", command, count);
    for (int i = 0; i < count; i += 2) {
        char *name = gw_text(args[i], "a name of a name-value argument");
        int k = 0;
        while (k < name_count && !same_name(name, names[k]))
            ++k;
        if (k == name_count) {
            char known[512] = "";
            for (int j = 0; j < name_count; ++j)
                snprintf(known + strlen(known), sizeof known - strlen(known), "%s'%s'", j ? ", " : "", names[j]);
            gw_input_error("terratyre.%s: unknown argument '%s' (allowed: %s)", command, name, known);
        }
        if (values[k])
            gw_input_error("terratyre.%s: '%s' is given twice", command, names[k]);
        values[k] = args[i + 1];
        mxFree(name);
    }
}

const char *gw_status_word(tt_status st)
{
    return st == TT_OK ? "ok" : st == TT_IMMOBILISED ? "immobilised" : "not-converged";
}

mxArray *gw_cellstr(mwSize nd, const mwSize *dims, size_t n, const char *(*word)(const void *ctx, size_t k),
                    const void *ctx)
{
    mxArray *cell = mxCreateCellArray(nd, dims);
    for (size_t k = 0; k < n; ++k)
        mxSetCell(cell, (mwIndex)k, mxCreateString(word(ctx, k)));
    return cell;
}

void gw_free_state(void)
{
    gw_free_builtin();
    gw_free_cars();
}

static const struct {
    const char *name;
    void (*run)(int, mxArray **, int, const mxArray **);
} commands[] = {
    {"terrains", gw_terrains}, {"terrain", gw_terrain},         {"tyre", gw_tyre},
    {"model", gw_model},       {"fitted", gw_fitted},           {"contact", gw_contact},
    {"sinkage", gw_sinkage},   {"distribution", gw_distribution}, {"gradeability", gw_gradeability},
    {"simulate", gw_simulate}, {"qc_new", gw_qc_new},           {"bench", gw_bench},
};

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    if (nrhs < 1)
        gw_input_error("terratyre_mex needs a command; call the functions of +terratyre instead");
    char *command = gw_text(prhs[0], "the command");
    if (strncmp(command, "qc_", 3) == 0 && strcmp(command, "qc_new") != 0) {
        gw_qc_call(command + 3, nlhs, plhs, nrhs - 1, prhs + 1);
        mxFree(command);
        return;
    }
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; ++i)
        if (strcmp(command, commands[i].name) == 0) {
            mxFree(command);
            commands[i].run(nlhs, plhs, nrhs - 1, prhs + 1);
            return;
        }
    gw_input_error("terratyre_mex: unknown command '%s'", command);
}
