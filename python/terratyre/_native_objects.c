/* Terrain, tyre and model packed once into the library's own structs
 * (bytes objects, validated by the library's parameter tables and
 * tt_model_validate), the terrain library with provenance, and the tables
 * the package builds its classes from. */
#include "_native_objects.h"

#include <stdio.h>
#include <string.h>

#include "terratyre/fitted.h"
#include "terratyre/terrain_library.h"

/* pack_terrain(law, values) -> bytes: values in SI (phi in rad); NaN or
 * absent k0, Au, c1, c2 mean "not given". */
PyObject *pack_terrain(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *law, *values;
    if (!PyArg_ParseTuple(args, "OO!", &law, &PyDict_Type, &values))
        return NULL;
    tt_terrain soil;
    memset(&soil, 0, sizeof soil);
    int law_id;
    if (lookup_choice(TT_CHOICE_LAW, law, &law_id) != 0)
        return NULL;
    soil.law = (tt_pressure_law)law_id;
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    for (size_t i = 0; i < count; ++i)
        if (p[i].flags & TT_PARAM_OPTIONAL)
            tt_param_set(&p[i], &soil, NAN);
    if (set_params(values, p, count, &soil, "terrain") != 0)
        return NULL;
    for (size_t i = 0; i < count; ++i) {
        if (!tt_terrain_param_applies(soil.law, &p[i]) || (p[i].flags & TT_PARAM_OPTIONAL) ||
            strcmp(p[i].key, "n1") == 0 || strcmp(p[i].key, "gamma") == 0)
            continue;
        if (!PyDict_GetItemString(values, p[i].key))
            return raise_input("terrain: the %s law needs %s (%s, %s)", tt_pressure_law_name(soil.law),
                               p[i].key, p[i].description, p[i].unit);
    }
    tt_error err;
    if (tt_terrain_validate(&soil, &err) != TT_OK)
        return raise_input("terrain: %s", err.message);
    return PyBytes_FromStringAndSize((const char *)&soil, sizeof soil);
}

/* pack_tyre(values) -> bytes: the default tyre with these values (SI). */
PyObject *pack_tyre(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *values;
    if (!PyArg_ParseTuple(args, "O!", &PyDict_Type, &values))
        return NULL;
    tt_tyre tyre = tt_tyre_default();
    size_t count;
    const tt_param_info *p = tt_tyre_params(&count);
    if (set_params(values, p, count, &tyre, "tyre") != 0)
        return NULL;
    tt_error err;
    if (tt_tyre_validate(&tyre, &err) != TT_OK)
        return raise_input("tyre: %s", err.message);
    return PyBytes_FromStringAndSize((const char *)&tyre, sizeof tyre);
}

/* pack_model(stage, switches, settings) -> bytes.  switches: pressure,
 * exit, theta_m, base_shear, braking, math, lateral_shear, bulldozing (names), tread, pneumatic
 * (bools); settings: the numeric model settings in SI. */
PyObject *pack_model(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *stage, *switches, *settings;
    if (!PyArg_ParseTuple(args, "OO!O!", &stage, &PyDict_Type, &switches, &PyDict_Type, &settings))
        return NULL;
    int stage_id;
    if (lookup_choice(TT_CHOICE_STAGE, stage, &stage_id) != 0)
        return NULL;
    tt_model m = tt_model_stage((tt_stage)stage_id);
    size_t switch_count;
    const tt_model_switch *sw = tt_model_switches(&switch_count);
    PyObject *key, *value;
    Py_ssize_t pos = 0;
    while (PyDict_Next(switches, &pos, &key, &value)) {
        const char *k = PyUnicode_AsUTF8(key);
        if (!k)
            return NULL;
        if (strcmp(k, "tread") == 0 || strcmp(k, "pneumatic") == 0) {
            if (!PyBool_Check(value))
                return raise_input("%s must be True or False", k);
            *(strcmp(k, "tread") == 0 ? &m.tread : &m.pneumatic) = value == Py_True;
            continue;
        }
        size_t i = 0;
        while (i < switch_count && strcmp(tt_choice(sw[i].id)->key, k) != 0)
            ++i;
        if (i == switch_count)
            return raise_input("model has no switch '%s' (known: pressure, exit, theta_m, base_shear, "
                               "braking, math, lateral_shear, bulldozing, tread, pneumatic)", k);
        int v;
        if (lookup_choice(sw[i].id, value, &v) != 0)
            return NULL;
        memcpy((char *)&m + sw[i].offset, &v, sizeof v); /* the enums are ints */
    }
    size_t count;
    const tt_param_info *p = tt_model_params(&count);
    if (set_params(settings, p, count, &m, "model") != 0)
        return NULL;
    tt_model_settle_implied(&m, PyDict_GetItemString(switches, "exit") != NULL,
                            PyDict_GetItemString(switches, "theta_m") != NULL);
    tt_error err;
    if (tt_model_validate(&m, &err) != TT_OK)
        return raise_input("model: %s", err.message);
    return PyBytes_FromStringAndSize((const char *)&m, sizeof m);
}

/* The structs back from their bytes, checked for size (a bytes object from
 * anywhere else is refused). */


static PyObject *entry_dict(const tt_terrain_entry *e)
{
    size_t count;
    const tt_param_info *p = tt_terrain_params(&count);
    PyObject *values = PyDict_New(), *prov = PyDict_New();
    if (!values || !prov)
        goto fail;
    for (size_t i = 0; i < count; ++i) {
        if (e->provenance[i] == TT_PROVENANCE_UNUSED)
            continue;
        PyObject *v = PyFloat_FromDouble(tt_param_get(&p[i], &e->soil));
        PyObject *s = PyUnicode_FromString(tt_provenance_name(e->provenance[i]));
        const int bad = !v || !s || PyDict_SetItemString(values, p[i].key, v) || PyDict_SetItemString(prov, p[i].key, s);
        Py_XDECREF(v);
        Py_XDECREF(s);
        if (bad)
            goto fail;
    }
    PyObject *d = Py_BuildValue("{s:N,s:s,s:N,s:N,s:N,s:O,s:N,s:N,s:y#}", "name", native_text(e->name), "law",
                                tt_pressure_law_name(e->soil.law), "source", native_text(e->source),
                                "assumed_source", native_text(e->assumed_source), "units", native_text(e->units),
                                "moisture",
                                e->has_moisture ? PyFloat_FromDouble(e->moisture) : Py_None, "values", values,
                                "provenance", prov, "packed", (const char *)&e->soil, (Py_ssize_t)sizeof e->soil);
    return d;
fail:
    Py_XDECREF(values);
    Py_XDECREF(prov);
    return NULL;
}

/* library(path=None) -> list of terrain records (the built-in library or a file). */
PyObject *library(PyObject *self, PyObject *args)
{
    (void)self;
    const char *path = NULL;
    if (!PyArg_ParseTuple(args, "|z", &path))
        return NULL;
    tt_terrain_library lib;
    tt_error err;
    tt_status st;
    Py_BEGIN_ALLOW_THREADS
    st = path ? tt_terrain_library_load(path, &lib, &err) : tt_terrain_library_builtin(&lib, &err);
    Py_END_ALLOW_THREADS
    if (st != TT_OK)
        return raise_input("%s", err.message);
    PyObject *list = PyList_New((Py_ssize_t)lib.count);
    for (size_t i = 0; list && i < lib.count; ++i) {
        PyObject *d = entry_dict(&lib.entries[i]);
        if (!d) {
            Py_CLEAR(list);
            break;
        }
        PyList_SET_ITEM(list, (Py_ssize_t)i, d);
    }
    tt_terrain_library_free(&lib);
    return list;
}

/* tables() -> the parameter tables and choice names the C library uses. */
static PyObject *param_list(const tt_param_info *p, size_t count)
{
    PyObject *list = PyList_New((Py_ssize_t)count);
    for (size_t i = 0; list && i < count; ++i) {
        PyObject *d = Py_BuildValue("{s:s,s:s,s:d,s:d,s:s,s:O}", "key", p[i].key, "unit", p[i].unit, "lo", p[i].lo,
                                    "hi", p[i].hi, "description", p[i].description, "optional",
                                    (p[i].flags & TT_PARAM_OPTIONAL) ? Py_True : Py_False);
        if (!d) {
            Py_CLEAR(list);
            break;
        }
        PyList_SET_ITEM(list, (Py_ssize_t)i, d);
    }
    return list;
}

PyObject *tables(PyObject *self, PyObject *noargs)
{
    (void)self;
    (void)noargs;
    size_t nt, ny, nm, nc;
    const tt_param_info *pt = tt_terrain_params(&nt), *py = tt_tyre_params(&ny), *pm = tt_model_params(&nm);
    const tt_choice_info *const *c = tt_choices(&nc);
    PyObject *choices = PyDict_New();
    for (size_t i = 0; choices && i < nc; ++i) {
        PyObject *names = PyTuple_New(c[i]->count);
        for (int k = 0; names && k < c[i]->count; ++k)
            PyTuple_SET_ITEM(names, k, PyUnicode_FromString(c[i]->names[k]));
        if (!names || PyDict_SetItemString(choices, c[i]->key, names) != 0)
            Py_CLEAR(choices);
        Py_XDECREF(names);
    }
    if (!choices)
        return NULL;
    return Py_BuildValue("{s:N,s:N,s:N,s:N,s:s}", "terrain", param_list(pt, nt), "tyre", param_list(py, ny), "model",
                         param_list(pm, nm), "choices", choices, "version", tt_version());
}

/* A parameter table's values of object as {key: SI value}. */
static PyObject *value_dict(const tt_param_info *p, size_t count, const void *object)
{
    PyObject *d = PyDict_New();
    for (size_t i = 0; d && i < count; ++i) {
        PyObject *v = PyFloat_FromDouble(tt_param_get(&p[i], object));
        if (!v || PyDict_SetItemString(d, p[i].key, v) != 0)
            Py_CLEAR(d);
        Py_XDECREF(v);
    }
    return d;
}

/* fitted(path) -> {terrain: record, tyre: {key: SI}, stage, switches:
 * {name: choice or bool}, settings: {key: SI}} of a fitted record. */
PyObject *fitted(PyObject *self, PyObject *args)
{
    (void)self;
    const char *path;
    if (!PyArg_ParseTuple(args, "s", &path))
        return NULL;
    tt_fitted *f = PyMem_Malloc(sizeof *f); /* a terrain entry is large for the stack */
    if (!f)
        return PyErr_NoMemory();
    tt_error err;
    tt_status st;
    Py_BEGIN_ALLOW_THREADS
    st = tt_fitted_load(path, f, &err);
    Py_END_ALLOW_THREADS
    if (st != TT_OK) {
        PyMem_Free(f);
        return raise_input("%s", err.message);
    }
    size_t count;
    const tt_model_switch *sw = tt_model_switches(&count);
    PyObject *switches = PyDict_New();
    for (size_t i = 0; switches && i < count; ++i) {
        int v;
        memcpy(&v, (const char *)&f->model + sw[i].offset, sizeof v);
        const tt_choice_info *c = tt_choice(sw[i].id);
        PyObject *name = PyUnicode_FromString(tt_choice_name(c, v));
        if (!name || PyDict_SetItemString(switches, c->key, name) != 0)
            Py_CLEAR(switches);
        Py_XDECREF(name);
    }
    if (switches && (PyDict_SetItemString(switches, "tread", f->model.tread ? Py_True : Py_False) != 0 ||
                     PyDict_SetItemString(switches, "pneumatic", f->model.pneumatic ? Py_True : Py_False) != 0))
        Py_CLEAR(switches);
    size_t ny, nm;
    const tt_param_info *py = tt_tyre_params(&ny), *pm = tt_model_params(&nm);
    PyObject *out = switches ? Py_BuildValue("{s:N,s:N,s:s,s:N,s:N}", "terrain", entry_dict(&f->terrain), "tyre",
                                             value_dict(py, ny, &f->tyre), "stage", f->stage, "switches", switches,
                                             "settings", value_dict(pm, nm, &f->model))
                             : NULL;
    PyMem_Free(f);
    return out;
}
