/* Terrains and tyres as MATLAB structs, and back.  Values are in SI with
 * the angles in degrees (phi; the model's exit_angle and
 * max_stress_angle), as the CLI shows them.  A struct made here also
 * carries its angles in radians (the field angles_rad), so that a degree
 * value read back is the very double the library had: an unchanged angle
 * keeps it, a changed one is converted. */
#include "gateway.h"

#include <math.h>
#include <string.h>

/* --- the struct fields of a parameter table ------------------------------ */

void gw_add_angles(mxArray *s, const tt_param_info *p, size_t count, const void *object)
{
    mxArray *angles = mxCreateStructMatrix(1, 1, 0, NULL);
    for (size_t i = 0; i < count; ++i)
        if (p[i].shown_unit) {
            mxAddField(angles, p[i].key);
            mxSetField(angles, 0, p[i].key, mxCreateDoubleScalar(tt_param_get(&p[i], object)));
        }
    mxAddField(s, "angles_rad");
    mxSetField(s, 0, "angles_rad", angles);
}

static const tt_param_info *find_param(const tt_param_info *p, size_t count, const char *key)
{
    for (size_t i = 0; i < count; ++i)
        if (strcmp(p[i].key, key) == 0)
            return &p[i];
    return NULL;
}

void gw_set_param(const char *what, const tt_param_info *info, const mxArray *v, void *object,
                  const mxArray *angles, int allow_nan)
{
    if (!v || !mxIsDouble(v) || mxIsComplex(v) || mxGetNumberOfElements(v) != 1)
        gw_input_error("%s.%s must be a real double scalar [%s]", what, info->key,
                       info->shown_unit ? info->shown_unit : info->unit);
    const double shown = mxGetScalar(v);
    if (isnan(shown) && allow_nan) {
        tt_param_set(info, object, NAN);
        return;
    }
    if (!isfinite(shown))
        gw_input_error("%s.%s = %g must be finite", what, info->key, shown);
    const mxArray *exact = info->shown_unit && angles && mxIsStruct(angles) ? mxGetField(angles, 0, info->key) : NULL;
    if (exact && mxIsDouble(exact) && mxGetNumberOfElements(exact) == 1 &&
        tt_param_to_shown(info, mxGetScalar(exact)) == shown) {
        tt_param_set(info, object, mxGetScalar(exact));
        return;
    }
    const double si = tt_param_from_shown(info, shown);
    tt_error err;
    if (tt_param_check(info, si, &err) != TT_OK)
        gw_input_error("%s.%s: %s", what, info->key, err.message);
    tt_param_set(info, object, si);
}

/* --- terrain ------------------------------------------------------------- */

mxArray *gw_terrain_struct(const tt_terrain_entry *e)
{
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    const char *names[3 + TT_TERRAIN_PARAM_MAX + 1];
    int n = 0;
    names[n++] = "name";
    names[n++] = "law";
    names[n++] = "source";
    for (size_t i = 0; i < count; ++i)
        if (e->provenance[i] != TT_PROVENANCE_UNUSED)
            names[n++] = p[i].key;
    names[n++] = "provenance";
    mxArray *s = mxCreateStructMatrix(1, 1, n, names);
    mxArray *prov = mxCreateStructMatrix(1, 1, n - 4, names + 3);
    mxSetField(s, 0, "name", mxCreateString(e->name));
    mxSetField(s, 0, "law", mxCreateString(tt_pressure_law_name(e->soil.law)));
    mxSetField(s, 0, "source", mxCreateString(e->source));
    for (size_t i = 0; i < count; ++i)
        if (e->provenance[i] != TT_PROVENANCE_UNUSED) {
            mxSetField(s, 0, p[i].key, mxCreateDoubleScalar(tt_param_to_shown(&p[i], tt_param_get(&p[i], &e->soil))));
            mxSetField(prov, 0, p[i].key, mxCreateString(tt_provenance_name(e->provenance[i])));
        }
    mxSetField(s, 0, "provenance", prov);
    gw_add_angles(s, p, count, &e->soil);
    return s;
}

/* The built-in library, parsed once per load of the MEX file (a scalar
 * call by name would otherwise parse it each time); freed at unload. */
static tt_terrain_library builtin;

void gw_free_builtin(void)
{
    tt_terrain_library_free(&builtin);
}

static const tt_terrain_library *builtin_library(void)
{
    if (!builtin.entries) {
        tt_error err;
        if (tt_terrain_library_builtin(&builtin, &err) != TT_OK)
            gw_model_error("the built-in terrain library: %s", err.message);
        mexAtExit(gw_free_state);
    }
    return &builtin;
}

static void library_terrain(const char *name, const char *file, tt_terrain_entry *out)
{
    tt_terrain_library lib;
    tt_error err;
    if (file && tt_terrain_library_load(file, &lib, &err) != TT_OK)
        gw_input_error("%s", err.message);
    const tt_terrain_library *from = file ? &lib : builtin_library();
    const tt_terrain_entry *e = tt_terrain_library_find(from, name);
    if (e)
        *out = *e;
    const size_t n = from->count;
    if (file)
        tt_terrain_library_free(&lib);
    if (!e)
        gw_input_error("unknown terrain '%s'; terratyre.terrains(%s) lists the %zu names", name, file ? "file" : "",
                       n);
}

static void terrain_from_struct(const mxArray *s, tt_terrain *soil)
{
    if (mxGetNumberOfElements(s) != 1)
        gw_input_error("terrain must be one struct, not a struct array of %zu", (size_t)mxGetNumberOfElements(s));
    const mxArray *angles = mxGetField(s, 0, "angles_rad");
    const mxArray *law_field = mxGetField(s, 0, "law");
    char *law_name = law_field ? gw_text(law_field, "terrain.law") : NULL;
    const int law = law_name ? tt_choice_lookup(tt_choice(TT_CHOICE_LAW), law_name) : (int)TT_LAW_BEKKER;
    if (law < 0) {
        char names[256];
        tt_choice_names(tt_choice(TT_CHOICE_LAW), "', '", names, sizeof names);
        gw_input_error("terrain.law '%s' is not a pressure law (allowed: '%s')", law_name, names);
    }
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    memset(soil, 0, sizeof *soil);
    soil->law = (tt_pressure_law)law;
    for (size_t i = 0; i < count; ++i)
        tt_param_set(&p[i], soil, NAN);
    const int fields = mxGetNumberOfFields(s);
    for (int f = 0; f < fields; ++f) {
        const char *key = mxGetFieldNameByNumber(s, f);
        if (!strcmp(key, "name") || !strcmp(key, "law") || !strcmp(key, "source") || !strcmp(key, "provenance") ||
            !strcmp(key, "angles_rad"))
            continue;
        const tt_param_info *info = find_param(p, count, key);
        if (!info)
            gw_input_error("terrain has no value '%s' (see terratyre.terrain('LETE sand') for the names)", key);
        gw_set_param("terrain", info, mxGetFieldByNumber(s, 0, f), soil, angles, 1);
    }
    for (size_t i = 0; i < count; ++i) {
        const int optional = (p[i].flags & TT_PARAM_OPTIONAL) || !strcmp(p[i].key, "n1") || !strcmp(p[i].key, "gamma");
        if (!isnan(tt_param_get(&p[i], soil)) || !tt_terrain_param_applies(soil->law, &p[i]))
            continue;
        if (!optional)
            gw_input_error("terrain: the %s law needs %s (%s [%s])", tt_pressure_law_name(soil->law), p[i].key,
                           p[i].description, p[i].shown_unit ? p[i].shown_unit : p[i].unit);
        if (!(p[i].flags & TT_PARAM_OPTIONAL))
            tt_param_set(&p[i], soil, strcmp(p[i].key, "n1") == 0 ? 0.0 : NAN);
    }
    tt_error err;
    if (tt_terrain_validate(soil, &err) != TT_OK)
        gw_input_error("terrain: %s", err.message);
}

void gw_terrain_of(const mxArray *a, tt_terrain *soil)
{
    if (a && mxIsChar(a)) {
        char *name = gw_text(a, "terrain");
        tt_terrain_entry e;
        library_terrain(name, NULL, &e);
        *soil = e.soil;
        return;
    }
    if (!a || !mxIsStruct(a))
        gw_input_error("terrain must be a terrain name ('LETE sand') or a struct from terratyre.terrain");
    terrain_from_struct(a, soil);
}

void gw_terrains(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    char *file = nrhs > 0 ? gw_text(prhs[0], "the terrain file") : NULL;
    tt_terrain_library lib;
    tt_error err;
    if (file && tt_terrain_library_load(file, &lib, &err) != TT_OK)
        gw_input_error("%s", err.message);
    const tt_terrain_library *from = file ? &lib : builtin_library();
    mxArray *cell = mxCreateCellMatrix((mwSize)from->count, 1);
    for (size_t i = 0; i < from->count; ++i)
        mxSetCell(cell, (mwIndex)i, gw_terrain_struct(&from->entries[i]));
    if (file)
        tt_terrain_library_free(&lib);
    plhs[0] = cell;
}

void gw_terrain(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    if (nrhs < 1 || nrhs > 2)
        gw_input_error("terratyre.terrain takes a name (and a terrain file) or a struct");
    if (mxIsChar(prhs[0])) {
        char *name = gw_text(prhs[0], "terrain"), *file = nrhs > 1 ? gw_text(prhs[1], "the terrain file") : NULL;
        tt_terrain_entry e;
        library_terrain(name, file, &e);
        plhs[0] = gw_terrain_struct(&e);
        return;
    }
    if (!mxIsStruct(prhs[0]) || nrhs > 1)
        gw_input_error("terratyre.terrain takes a name (and a terrain file) or one struct of values");
    tt_terrain_entry e;
    memset(&e, 0, sizeof e);
    terrain_from_struct(prhs[0], &e.soil);
    const mxArray *name = mxGetField(prhs[0], 0, "name"), *source = mxGetField(prhs[0], 0, "source");
    snprintf(e.name, sizeof e.name, "%s", name && mxIsChar(name) ? gw_text(name, "terrain.name") : "custom");
    snprintf(e.source, sizeof e.source, "%s", source && mxIsChar(source) ? gw_text(source, "terrain.source")
                                                                         : "a MATLAB struct");
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    for (size_t i = 0; i < count; ++i)
        e.provenance[i] = !tt_terrain_param_applies(e.soil.law, &p[i]) ? TT_PROVENANCE_UNUSED
                          : isnan(tt_param_get(&p[i], &e.soil))        ? TT_PROVENANCE_MISSING
                                                                       : TT_PROVENANCE_OVERRIDE;
    plhs[0] = gw_terrain_struct(&e);
}

/* --- tyre ------------------------------------------------------------------ */

mxArray *gw_tyre_struct(const tt_tyre *tyre)
{
    size_t count;
    const tt_param_info *p = tt_tyre_params(&count);
    mxArray *s = mxCreateStructMatrix(1, 1, 0, NULL);
    for (size_t i = 0; i < count; ++i) {
        mxAddField(s, p[i].key);
        mxSetField(s, 0, p[i].key, mxCreateDoubleScalar(tt_param_get(&p[i], tyre)));
    }
    return s;
}

void gw_tyre_of(const mxArray *a, tt_tyre *tyre)
{
    *tyre = tt_tyre_default();
    if (!a)
        return;
    if (!mxIsStruct(a) || mxGetNumberOfElements(a) != 1)
        gw_input_error("tyre must be a struct from terratyre.tyre");
    size_t count;
    const tt_param_info *p = tt_tyre_params(&count);
    for (int f = 0; f < mxGetNumberOfFields(a); ++f) {
        const tt_param_info *info = find_param(p, count, mxGetFieldNameByNumber(a, f));
        if (!info)
            gw_input_error("tyre has no value '%s' (allowed: radius, width, lug_height, lug_fraction, "
                           "lug_friction, stiffness)", mxGetFieldNameByNumber(a, f));
        gw_set_param("tyre", info, mxGetFieldByNumber(a, 0, f), tyre, NULL, 0);
    }
    tt_error err;
    if (tt_tyre_validate(tyre, &err) != TT_OK)
        gw_input_error("tyre: %s", err.message);
}

void gw_tyre(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    size_t count;
    const tt_param_info *p = tt_tyre_params(&count);
    const char *names[16];
    const mxArray *values[16];
    for (size_t i = 0; i < count; ++i)
        names[i] = p[i].key;
    gw_name_values("tyre", nrhs, prhs, names, (int)count, values);
    tt_tyre tyre = tt_tyre_default();
    for (size_t i = 0; i < count; ++i)
        if (values[i])
            gw_set_param("tyre", &p[i], values[i], &tyre, NULL, 0);
    tt_error err;
    if (tt_tyre_validate(&tyre, &err) != TT_OK)
        gw_input_error("tyre: %s", err.message);
    plhs[0] = gw_tyre_struct(&tyre);
}
