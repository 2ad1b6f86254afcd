/* Models as MATLAB structs: the stage, every switch by name, tread and
 * pneumatic as logicals, every numeric setting (angles in degrees). */
#include "gateway.h"

#include <math.h>
#include <string.h>

enum { MAX_MODEL_FIELDS = 40 };

mxArray *gw_model_struct(const tt_model *m, const char *stage)
{
    mxArray *s = mxCreateStructMatrix(1, 1, 0, NULL);
    mxAddField(s, "stage");
    mxSetField(s, 0, "stage", mxCreateString(stage));
    size_t count;
    const tt_model_switch *sw = tt_model_switches(&count);
    for (size_t i = 0; i < count; ++i) {
        const tt_choice_info *c = tt_choice(sw[i].id);
        int v;
        memcpy(&v, (const char *)m + sw[i].offset, sizeof v);
        mxAddField(s, c->key);
        mxSetField(s, 0, c->key, mxCreateString(tt_choice_name(c, v)));
    }
    mxAddField(s, "tread");
    mxSetField(s, 0, "tread", mxCreateLogicalScalar(m->tread != 0));
    mxAddField(s, "pneumatic");
    mxSetField(s, 0, "pneumatic", mxCreateLogicalScalar(m->pneumatic != 0));
    const tt_param_info *p = tt_model_params(&count);
    for (size_t i = 0; i < count; ++i) {
        mxAddField(s, p[i].key);
        mxSetField(s, 0, p[i].key, mxCreateDoubleScalar(tt_param_to_shown(&p[i], tt_param_get(&p[i], m))));
    }
    gw_add_angles(s, p, count, m);
    return s;
}

static int stage_of(const mxArray *a)
{
    char *name = gw_text(a, "the model's stage");
    const int stage = tt_stage_from_name(name);
    if (stage < 0) {
        char names[256];
        tt_choice_names(tt_choice(TT_CHOICE_STAGE), "', '", names, sizeof names);
        gw_input_error("unknown model stage '%s' (allowed: '%s')", name, names);
    }
    mxFree(name);
    return stage;
}

/* One model field by name into m: a switch, tread/pneumatic, or a setting
 * (an angle unchanged against angles_rad keeps that double). 0 when name
 * is none of them. */
static int set_model_field(const char *name, const mxArray *v, tt_model *m, const mxArray *angles)
{
    size_t count;
    const tt_model_switch *sw = tt_model_switches(&count);
    for (size_t i = 0; i < count; ++i) {
        const tt_choice_info *c = tt_choice(sw[i].id);
        if (strcmp(c->key, name) != 0)
            continue;
        char what[64], *text;
        snprintf(what, sizeof what, "model.%s", name);
        text = gw_text(v, what);
        const int value = tt_choice_lookup(c, text);
        if (value < 0) {
            char names[256];
            tt_choice_names(c, "', '", names, sizeof names);
            gw_input_error("model.%s '%s' is not allowed (allowed: '%s')", name, text, names);
        }
        memcpy((char *)m + sw[i].offset, &value, sizeof value);
        mxFree(text);
        return 1;
    }
    if (strcmp(name, "tread") == 0 || strcmp(name, "pneumatic") == 0) {
        if (!v || !(mxIsLogical(v) || mxIsDouble(v)) || mxGetNumberOfElements(v) != 1 ||
            !(mxGetScalar(v) == 0 || mxGetScalar(v) == 1))
            gw_input_error("model.%s must be true or false", name);
        *(strcmp(name, "tread") == 0 ? &m->tread : &m->pneumatic) = mxGetScalar(v) != 0;
        return 1;
    }
    const tt_param_info *p = tt_model_params(&count);
    for (size_t i = 0; i < count; ++i) {
        if (strcmp(p[i].key, name) != 0)
            continue;
        gw_set_param("model", &p[i], v, m, angles, 0);
        return 1;
    }
    return 0;
}

static void validate(const tt_model *m)
{
    tt_error err;
    if (tt_model_validate(m, &err) != TT_OK)
        gw_input_error("model: %s", err.message);
}

void gw_model_of(const mxArray *a, tt_model *m)
{
    if (!a) {
        *m = tt_model_default();
        return;
    }
    if (mxIsChar(a)) {
        *m = tt_model_stage((tt_stage)stage_of(a));
        return;
    }
    if (!mxIsStruct(a) || mxGetNumberOfElements(a) != 1)
        gw_input_error("model must be a stage name ('full') or a struct from terratyre.model");
    const mxArray *stage = mxGetField(a, 0, "stage");
    *m = tt_model_stage(stage ? (tt_stage)stage_of(stage) : TT_STAGE_PNEUMATIC);
    const mxArray *angles = mxGetField(a, 0, "angles_rad");
    for (int f = 0; f < mxGetNumberOfFields(a); ++f) {
        const char *name = mxGetFieldNameByNumber(a, f);
        if (strcmp(name, "stage") != 0 && strcmp(name, "angles_rad") != 0 &&
            !set_model_field(name, mxGetFieldByNumber(a, 0, f), m, angles))
            gw_input_error("model has no field '%s' (see terratyre.model() for the names)", name);
    }
    validate(m);
}

/* terratyre.model(stage, name, value, ...): the stage's model with
 * switches and settings changed; a setting implies its switch when the
 * switch is not given (lambda: exit 'lambda'), as on the command line. */
void gw_model(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    const int has_stage = nrhs % 2 == 1;
    const int stage = has_stage ? stage_of(prhs[0]) : (int)TT_STAGE_PNEUMATIC;
    tt_model m = tt_model_stage((tt_stage)stage);
    const char *names[MAX_MODEL_FIELDS];
    const mxArray *values[MAX_MODEL_FIELDS];
    int n = 0;
    size_t count;
    const tt_model_switch *sw = tt_model_switches(&count);
    for (size_t i = 0; i < count; ++i)
        names[n++] = tt_choice(sw[i].id)->key;
    names[n++] = "tread";
    names[n++] = "pneumatic";
    const tt_param_info *p = tt_model_params(&count);
    for (size_t i = 0; i < count && n < MAX_MODEL_FIELDS; ++i)
        names[n++] = p[i].key;
    gw_name_values("model", nrhs - has_stage, prhs + has_stage, names, n, values);
    int exit_given = 0, theta_m_given = 0;
    for (int k = 0; k < n; ++k)
        if (values[k]) {
            set_model_field(names[k], values[k], &m, NULL);
            exit_given |= strcmp(names[k], "exit") == 0;
            theta_m_given |= strcmp(names[k], "theta_m") == 0;
        }
    tt_model_settle_implied(&m, exit_given, theta_m_given);
    validate(&m);
    plhs[0] = gw_model_struct(&m, tt_stage_name((tt_stage)stage));
}

/* terratyre.fitted(FILE) -> {terrain, tyre, model} of a fitted record. */
void gw_fitted(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    if (nrhs != 1)
        gw_input_error("terratyre.fitted takes the file of a record written by terratyre fit -o");
    char *path = gw_text(prhs[0], "the fitted record");
    tt_fitted *f = mxMalloc(sizeof *f);
    tt_error err;
    if (tt_fitted_load(path, f, &err) != TT_OK)
        gw_input_error("%s", err.message);
    plhs[0] = mxCreateCellMatrix(1, 3);
    mxSetCell(plhs[0], 0, gw_terrain_struct(&f->terrain));
    mxSetCell(plhs[0], 1, gw_tyre_struct(&f->tyre));
    mxSetCell(plhs[0], 2, gw_model_struct(&f->model, f->stage));
    mxFree(f);
}
