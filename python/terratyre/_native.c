/* The CPython extension over terratyre's public C API.
 *
 * Terrain, tyre and model are packed once into the library's own structs
 * (bytes objects, validated by the library's parameter tables and
 * tt_model_validate), so a call only copies them.  Array calls copy their
 * broadcast inputs to contiguous doubles, release the GIL, loop in C and
 * return the CLI's CSV columns as numpy arrays; a scalar call returns
 * Python floats.  The library has no global state, so threads may call in
 * parallel. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL terratyre_ARRAY_API
#include <numpy/arrayobject.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "terratyre/scenario.h"
#include "terratyre/terratyre.h"
#include "terratyre/terrain_library.h"

#include "_native.h"

#define DEG (180.0 / M_PI)

static PyObject *error_type;        /* terratyre.Error, set by the package */
static PyObject *input_error_type;  /* terratyre.InputError (also a ValueError) */
static PyObject *model_error_type;  /* terratyre.ModelError: the model could not answer */

PyObject *raise_input(const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    PyErr_SetString(input_error_type ? input_error_type : PyExc_ValueError, msg);
    return NULL;
}

/* ---- packing the inputs ------------------------------------------------ */

static int to_double(PyObject *v, const char *key, double *out)
{
    if (!PyFloat_Check(v) && !PyLong_Check(v) && !PyArray_IsScalar(v, Number)) {
        raise_input("%s must be a number, not %s", key, Py_TYPE(v)->tp_name);
        return -1;
    }
    *out = PyFloat_AsDouble(v);
    return *out == -1.0 && PyErr_Occurred() ? -1 : 0;
}

/* Sets the fields a dict names from a parameter table, in SI, each checked. */
static int set_params(PyObject *values, const tt_param_info *table, size_t count, void *object,
                      const char *what)
{
    PyObject *key, *value;
    Py_ssize_t pos = 0;
    while (PyDict_Next(values, &pos, &key, &value)) {
        const char *k = PyUnicode_AsUTF8(key);
        if (!k)
            return -1;
        const tt_param_info *info = tt_param_find(table, count, k);
        if (!info) {
            char known[512] = "";
            size_t used = 0;
            for (size_t i = 0; i < count && used < sizeof known; ++i)
                used += (size_t)snprintf(known + used, sizeof known - used, "%s%s", i ? ", " : "", table[i].key);
            raise_input("%s has no value '%s' (known: %s)", what, k, known);
            return -1;
        }
        double v;
        if (to_double(value, k, &v) != 0)
            return -1;
        tt_error err;
        if (tt_param_check(info, v, &err) != TT_OK) {
            raise_input("%s: %s (SI units%s)", what, err.message,
                        info->shown_unit ? "; this value in radians" : "");
            return -1;
        }
        tt_param_set(info, object, v);
    }
    return 0;
}

static int lookup_choice(tt_choice_id id, PyObject *name, int *out)
{
    const tt_choice_info *c = tt_choice(id);
    const char *text = PyUnicode_Check(name) ? PyUnicode_AsUTF8(name) : NULL;
    const int v = text ? tt_choice_lookup(c, text) : -1;
    if (v >= 0) {
        *out = v;
        return 0;
    }
    char names[256];
    tt_choice_names(c, ", ", names, sizeof names);
    PyObject *repr = PyObject_Repr(name);
    raise_input("%s = %s is not one of: %s", c->key, repr ? PyUnicode_AsUTF8(repr) : "?", names);
    Py_XDECREF(repr);
    return -1;
}

/* pack_terrain(law, values) -> bytes: values in SI (phi in rad); NaN or
 * absent k0, Au, c1, c2 mean "not given". */
static PyObject *pack_terrain(PyObject *self, PyObject *args)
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
static PyObject *pack_tyre(PyObject *self, PyObject *args)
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
static PyObject *pack_model(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *stage, *switches, *settings;
    if (!PyArg_ParseTuple(args, "OO!O!", &stage, &PyDict_Type, &switches, &PyDict_Type, &settings))
        return NULL;
    int stage_id;
    if (lookup_choice(TT_CHOICE_STAGE, stage, &stage_id) != 0)
        return NULL;
    tt_model m = tt_model_stage((tt_stage)stage_id);
    static const struct {
        const char *key;
        tt_choice_id id;
        size_t offset;
    } choices[] = {
        {"pressure", TT_CHOICE_PRESSURE, offsetof(tt_model, pressure)},
        {"exit", TT_CHOICE_EXIT, offsetof(tt_model, exit)},
        {"theta_m", TT_CHOICE_THETA_M, offsetof(tt_model, theta_m)},
        {"base_shear", TT_CHOICE_BASE_SHEAR, offsetof(tt_model, base_shear)},
        {"braking", TT_CHOICE_BRAKING, offsetof(tt_model, braking)},
        {"math", TT_CHOICE_MATH, offsetof(tt_model, math)},
        {"lateral_shear", TT_CHOICE_LATERAL_SHEAR, offsetof(tt_model, lateral_shear)},
        {"bulldozing", TT_CHOICE_BULLDOZING, offsetof(tt_model, bulldozing)},
    };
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
        while (i < sizeof choices / sizeof choices[0] && strcmp(choices[i].key, k) != 0)
            ++i;
        if (i == sizeof choices / sizeof choices[0])
            return raise_input("model has no switch '%s' (known: pressure, exit, theta_m, base_shear, "
                               "braking, math, lateral_shear, bulldozing, tread, pneumatic)", k);
        int v;
        if (lookup_choice(choices[i].id, value, &v) != 0)
            return NULL;
        memcpy((char *)&m + choices[i].offset, &v, sizeof v); /* the enums are ints */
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
static int unpack(PyObject *b, void *out, size_t size, const char *what)
{
    if (!PyBytes_Check(b) || (size_t)PyBytes_GET_SIZE(b) != size) {
        raise_input("%s must come from terratyre.%s (got %s)", what,
                    strcmp(what, "terrain") == 0 ? "Terrain" : strcmp(what, "tyre") == 0 ? "Tyre" : "Model",
                    Py_TYPE(b)->tp_name);
        return -1;
    }
    memcpy(out, PyBytes_AS_STRING(b), size);
    return 0;
}

int unpack_inputs(PyObject *t, PyObject *y, PyObject *m, inputs *in)
{
    return unpack(t, &in->soil, sizeof in->soil, "terrain") || unpack(y, &in->tyre, sizeof in->tyre, "tyre") ||
           unpack(m, &in->model, sizeof in->model, "model");
}

/* ---- the library --------------------------------------------------------- */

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
    PyObject *d = Py_BuildValue("{s:s,s:s,s:s,s:s,s:s,s:O,s:N,s:N,s:y#}", "name", e->name, "law",
                                tt_pressure_law_name(e->soil.law), "source", e->source, "assumed_source",
                                e->assumed_source, "units", e->units, "moisture",
                                e->has_moisture ? PyFloat_FromDouble(e->moisture) : Py_None, "values", values,
                                "provenance", prov, "packed", (const char *)&e->soil, (Py_ssize_t)sizeof e->soil);
    return d;
fail:
    Py_XDECREF(values);
    Py_XDECREF(prov);
    return NULL;
}

/* library(path=None) -> list of terrain records (the built-in library or a file). */
static PyObject *library(PyObject *self, PyObject *args)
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

/* ---- result rows: the CLI's CSV columns ---------------------------------- */

enum { COL_LOAD, COL_SLIP, COL_Z0, COL_SOIL, COL_W, COL_DP, COL_M, COL_H, COL_RC, COL_EFF, COL_TF, COL_TR,
       COL_TM, COL_RSTAR, COL_DEFL, COL_LEN, COL_AREA, COL_PASSES, COL_EVALS, COL_MAXLOAD, COL_FY, COL_MZ,
       COL_BULLDOZING, COL_BETA, COL_COUNT };
static const char *const column_names[COL_COUNT] = {
    "load_N", "slip", "z0_m", "soil_sinkage_m", "W_N", "DP_N", "M_Nm", "thrust_N", "compaction_N",
    "efficiency", "theta_f_deg", "theta_r_deg", "theta_m_deg", "r_star_m", "deflection_m",
    "contact_length_m", "contact_area_m2", "passes", "evaluations", "max_load_N", "Fy_N", "Mz_Nm",
    "bulldozing_N", "slip_angle_deg"};

/* The column names and status words as interned strings, made once at
 * import: a scalar call builds its dict without making new strings. */
static PyObject *column_keys[COL_COUNT], *status_key, *status_words[3];

static int make_keys(void)
{
    for (int k = 0; k < COL_COUNT; ++k)
        if (!(column_keys[k] = PyUnicode_InternFromString(column_names[k])))
            return -1;
    static const char *const words[3] = {"ok", "immobilised", "not-converged"};
    for (int k = 0; k < 3; ++k)
        if (!(status_words[k] = PyUnicode_InternFromString(words[k])))
            return -1;
    return (status_key = PyUnicode_InternFromString("status")) ? 0 : -1;
}

static PyObject *status_object(tt_status st)
{
    return status_words[st == TT_OK ? 0 : st == TT_IMMOBILISED ? 1 : 2];
}

static void fill_row(double *row, double load, double slip, double beta, double z0, const tt_contact *c, int evals,
                     double max_load, double radius)
{
    const double v[COL_COUNT] = {load, slip, z0, c->soil_sinkage, c->W, c->DP, c->M, c->thrust, c->compaction,
                                 tt_tractive_efficiency(c, slip, radius), c->theta_f * DEG, c->theta_r * DEG,
                                 c->theta_m * DEG, c->r_star, c->deflection, c->contact_length, c->contact_area,
                                 c->passes, evals, max_load, c->Fy, c->Mz, c->bulldozing, beta * DEG};
    memcpy(row, v, sizeof v);
}

typedef enum { CALL_CONTACT, CALL_SINKAGE } call_kind;

/* One element: contact at (sinkage, slip) or the load balance at (load,
 * slip), at slip angle beta [rad]. */
static tt_status evaluate_one(const inputs *in, call_kind kind, double a, double slip, double beta, double *row,
                              tt_error *err)
{
    tt_kinematics kin = tt_kinematics_at(kind == CALL_CONTACT ? a : 0.0, slip);
    kin.slip_angle = beta;
    if (kind == CALL_CONTACT) {
        tt_contact c;
        const tt_status st = tt_contact_evaluate(&in->soil, &in->tyre, &in->model, &kin, &c, err);
        if (st >= 0)
            fill_row(row, c.W, slip, beta, a, &c, 1, c.W, in->tyre.radius);
        return st;
    }
    tt_sinkage s;
    const tt_status st = tt_sinkage_solve_kin(&in->soil, &in->tyre, &in->model, &kin, a, 0.0, &s, err);
    if (st >= 0)
        fill_row(row, a, slip, beta, s.z0, &s.contact, s.evaluations, s.max_load, in->tyre.radius);
    return st;
}

static PyObject *scalar_result(const double *row, tt_status st)
{
    PyObject *d = _PyDict_NewPresized(COL_COUNT + 1);
    for (int k = 0; d && k < COL_COUNT; ++k) {
        PyObject *v = k == COL_PASSES || k == COL_EVALS ? PyLong_FromLong((long)row[k]) : PyFloat_FromDouble(row[k]);
        if (!v || PyDict_SetItem(d, column_keys[k], v) != 0)
            Py_CLEAR(d);
        Py_XDECREF(v);
    }
    if (d && PyDict_SetItem(d, status_key, status_object(st)) != 0)
        Py_CLEAR(d);
    return d;
}

/* The inputs of an array call broadcast together and copied to contiguous
 * doubles (a: the first input, then slip and slip angle), with the
 * broadcast shape. */
typedef struct broadcast {
    double *a, *slip, *beta;
    npy_intp n, dims[NPY_MAXDIMS];
    int nd;
} broadcast;

static int broadcast_inputs(PyObject *a_obj, PyObject *slip_obj, PyObject *beta_obj, const char *a_name,
                            broadcast *b)
{
    PyObject *objs[3] = {a_obj, slip_obj, beta_obj};
    PyArrayObject *x[3] = {NULL, NULL, NULL};
    for (int k = 0; k < 3; ++k) {
        x[k] = (PyArrayObject *)PyArray_FROMANY(objs[k], NPY_DOUBLE, 0, 0, NPY_ARRAY_DEFAULT);
        if (!x[k]) {
            for (int j = 0; j < k; ++j)
                Py_DECREF(x[j]);
            if (PyErr_ExceptionMatches(PyExc_ValueError) || PyErr_ExceptionMatches(PyExc_TypeError)) {
                PyErr_Clear();
                raise_input("%s, slip and slip_angle must be numbers or arrays of numbers", a_name);
            }
            return -1;
        }
    }
    PyArrayMultiIterObject *it = (PyArrayMultiIterObject *)PyArray_MultiIterNew(3, x[0], x[1], x[2]);
    for (int k = 0; k < 3; ++k)
        Py_DECREF(x[k]);
    if (!it) {
        PyErr_Clear();
        raise_input("%s, slip and slip_angle have shapes that do not broadcast together", a_name);
        return -1;
    }
    b->n = it->size;
    b->nd = it->nd;
    memcpy(b->dims, it->dimensions, sizeof(npy_intp) * (size_t)b->nd);
    b->a = malloc(sizeof(double) * (size_t)(b->n ? b->n : 1) * 3);
    if (!b->a) {
        Py_DECREF(it);
        PyErr_NoMemory();
        return -1;
    }
    b->slip = b->a + b->n;
    b->beta = b->slip + b->n;
    for (npy_intp i = 0; i < b->n; ++i) {
        b->a[i] = *(double *)PyArray_MultiIter_DATA(it, 0);
        b->slip[i] = *(double *)PyArray_MultiIter_DATA(it, 1);
        b->beta[i] = *(double *)PyArray_MultiIter_DATA(it, 2);
        PyArray_MultiIter_NEXT(it);
    }
    Py_DECREF(it);
    return 0;
}

/* The result's columns, to be filled in place: rows of one block (one
 * allocation, which malloc keeps for the next call instead of handing
 * fresh pages back to the system each time; 0-d inputs: arrays of their
 * own, as a row would be a numpy scalar). */
static int make_columns(const broadcast *b, PyArrayObject **cols, double **data)
{
    npy_intp block_dims[NPY_MAXDIMS + 1];
    block_dims[0] = COL_COUNT;
    memcpy(block_dims + 1, b->dims, sizeof(npy_intp) * (size_t)b->nd);
    PyArrayObject *block = (PyArrayObject *)PyArray_SimpleNew(b->nd + 1, block_dims, NPY_DOUBLE);
    int ok = block != NULL;
    for (int k = 0; ok && k < COL_COUNT; ++k) {
        cols[k] = b->nd ? (PyArrayObject *)PySequence_GetItem((PyObject *)block, k)
                        : (PyArrayObject *)PyArray_SimpleNew(0, b->dims, NPY_DOUBLE);
        ok = cols[k] != NULL;
        if (ok)
            data[k] = PyArray_DATA(cols[k]);
    }
    Py_XDECREF(block); /* the views keep it */
    return ok ? 0 : -1;
}

/* The columns and the status array as the result dict (a new reference, or NULL). */
static PyObject *result_dict(PyArrayObject **cols, const tt_status *st, const broadcast *b)
{
    PyObject *result = _PyDict_NewPresized(COL_COUNT + 1);
    for (int k = 0; result && k < COL_COUNT; ++k)
        if (PyDict_SetItem(result, column_keys[k], (PyObject *)cols[k]) != 0)
            Py_CLEAR(result);
    PyArrayObject *status = result ? (PyArrayObject *)PyArray_SimpleNew(b->nd, b->dims, NPY_OBJECT) : NULL;
    if (status) {
        PyObject **dst = PyArray_DATA(status);
        for (npy_intp i = 0; i < b->n; ++i) {
            dst[i] = status_object(st[i]);
            Py_INCREF(dst[i]);
        }
    }
    if (result && (!status || PyDict_SetItem(result, status_key, (PyObject *)status) != 0))
        Py_CLEAR(result);
    Py_XDECREF(status);
    return result;
}

static int is_number(PyObject *o)
{
    return PyFloat_Check(o) || PyLong_Check(o);
}

/* The shared body of contact() and sinkage(): a scalar call returns floats;
 * arrays broadcast, and the loop runs without the GIL; the first input
 * error raises with its index. */
static PyObject *evaluate_many(PyObject *args, call_kind kind)
{
    PyObject *t, *y, *m, *a_obj, *slip_obj, *beta_obj = NULL; /* slip angle [rad] */
    if (!PyArg_ParseTuple(args, "OOOOO|O", &t, &y, &m, &a_obj, &slip_obj, &beta_obj))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    PyObject *zero = beta_obj ? NULL : PyFloat_FromDouble(0.0);
    if (!beta_obj && !(beta_obj = zero))
        return NULL;
    const char *a_name = kind == CALL_CONTACT ? "sinkage" : "load";
    double row[COL_COUNT];
    tt_error err;
    if (is_number(a_obj) && is_number(slip_obj) && is_number(beta_obj)) {
        const double a = PyFloat_AsDouble(a_obj), slip = PyFloat_AsDouble(slip_obj), beta = PyFloat_AsDouble(beta_obj);
        Py_XDECREF(zero);
        if (PyErr_Occurred())
            return NULL;
        const tt_status st = evaluate_one(&in, kind, a, slip, beta, row, &err);
        if (st < 0)
            return raise_input("%s = %g, slip = %g, slip angle = %g rad: %s", a_name, a, slip, beta, err.message);
        return scalar_result(row, st);
    }
    broadcast b;
    const int bad = broadcast_inputs(a_obj, slip_obj, beta_obj, a_name, &b);
    Py_XDECREF(zero);
    if (bad)
        return NULL;
    PyArrayObject *cols[COL_COUNT] = {NULL};
    double *col_data[COL_COUNT];
    tt_status *st = malloc(sizeof(tt_status) * (size_t)(b.n ? b.n : 1));
    PyObject *result = NULL;
    if (!st || make_columns(&b, cols, col_data) != 0) {
        if (!PyErr_Occurred())
            PyErr_NoMemory();
        goto done;
    }
    npy_intp failed = -1;
    Py_BEGIN_ALLOW_THREADS
    for (npy_intp i = 0; i < b.n; ++i) {
        st[i] = evaluate_one(&in, kind, b.a[i], b.slip[i], b.beta[i], row, &err);
        if (st[i] < 0) {
            failed = i;
            break;
        }
        for (int k = 0; k < COL_COUNT; ++k)
            col_data[k][i] = row[k];
    }
    Py_END_ALLOW_THREADS
    if (failed >= 0)
        raise_input("element %zd (%s = %g, slip = %g, slip angle = %g rad): %s", (Py_ssize_t)failed, a_name,
                    b.a[failed], b.slip[failed], b.beta[failed], err.message);
    else
        result = result_dict(cols, st, &b);
done:
    for (int k = 0; k < COL_COUNT; ++k)
        Py_XDECREF(cols[k]);
    free(b.a);
    free(st);
    return result;
}

static PyObject *contact(PyObject *self, PyObject *args)
{
    (void)self;
    return evaluate_many(args, CALL_CONTACT);
}

static PyObject *sinkage(PyObject *self, PyObject *args)
{
    (void)self;
    return evaluate_many(args, CALL_SINKAGE);
}

/* distribution(terrain, tyre, model, sinkage, slip, points) -> (columns, forces) */
static PyObject *distribution(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m;
    double z0, slip;
    Py_ssize_t points;
    if (!PyArg_ParseTuple(args, "OOOddn", &t, &y, &m, &z0, &slip, &points))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    if (points < 2 || points > 1000000)
        return raise_input("points = %zd is outside [2, 1000000]", points);
    tt_stress_sample *samples = malloc(sizeof *samples * (size_t)points);
    if (!samples)
        return PyErr_NoMemory();
    tt_contact c;
    tt_error err;
    tt_status st;
    Py_BEGIN_ALLOW_THREADS
    st = tt_contact_distribution(&in.soil, &in.tyre, &in.model, z0, slip, (size_t)points, samples, &c, &err);
    Py_END_ALLOW_THREADS
    if (st < 0) {
        free(samples);
        return raise_input("sinkage = %g, slip = %g: %s", z0, slip, err.message);
    }
    static const char *const names[] = {"theta_deg", "radius_m", "depth_m", "pressure_Pa", "shear_Pa",
                                        "lug_pressure_Pa", "lug_shear_Pa"};
    PyObject *cols = PyDict_New();
    npy_intp dims[1] = {points};
    for (int k = 0; cols && k < 7; ++k) {
        PyArrayObject *col = (PyArrayObject *)PyArray_SimpleNew(1, dims, NPY_DOUBLE);
        if (!col) {
            Py_CLEAR(cols);
            break;
        }
        double *d = PyArray_DATA(col);
        for (Py_ssize_t i = 0; i < points; ++i) {
            const tt_stress_sample *q = &samples[i];
            const double v[7] = {q->theta * DEG, q->radius, q->depth, q->pressure, q->shear, q->lug_pressure,
                                 q->lug_shear};
            d[i] = v[k];
        }
        if (PyDict_SetItemString(cols, names[k], (PyObject *)col) != 0)
            Py_CLEAR(cols);
        Py_DECREF(col);
    }
    free(samples);
    if (!cols)
        return NULL;
    double row[COL_COUNT];
    fill_row(row, c.W, slip, 0.0, z0, &c, 1, c.W, in.tyre.radius);
    PyObject *forces = scalar_result(row, st);
    if (!forces) {
        Py_DECREF(cols);
        return NULL;
    }
    return Py_BuildValue("NN", cols, forces);
}

/* ---- the quarter car ------------------------------------------------------ */

enum { SIM_COLUMNS = 22 };
static const char *const sim_names[SIM_COLUMNS] = {
    "t_s", "x_m", "v_mps", "omega_radps", "slip", "hub_sinkage_m", "soil_sinkage_m", "body_position_m",
    "Fz_N", "Fx_N", "My_Nm", "torque_Nm", "theta_f_deg", "theta_r_deg", "efficiency", "W_torque_J",
    "W_gravity_J", "kinetic_J", "spring_J", "E_drag_J", "E_damper_J", "E_soil_J"};

typedef struct sim_rows {
    const tt_quarter_car *qc;
    double *data;
    size_t count, capacity;
    tt_status failed;
    tt_error err;
} sim_rows;

static int add_sim_row(sim_rows *r, const tt_qc_state *s)
{
    tt_qc_output o;
    r->failed = tt_qc_output_at(r->qc, s, &o, &r->err);
    if (r->failed != TT_OK)
        return 1;
    if (r->count == r->capacity) {
        const size_t cap = r->capacity ? 2 * r->capacity : 1024;
        double *p = realloc(r->data, sizeof(double) * SIM_COLUMNS * cap);
        if (!p) {
            r->failed = TT_ERR_CAPACITY;
            snprintf(r->err.message, sizeof r->err.message, "out of memory for the rows");
            return 1;
        }
        r->data = p;
        r->capacity = cap;
    }
    const double v[SIM_COLUMNS] = {o.t, o.x, o.v, o.omega, o.slip, o.hub_sinkage, o.soil_sinkage, o.body_position,
                                   o.Fz, o.Fx, o.My, o.torque, o.theta_f * DEG, o.theta_r * DEG, o.efficiency,
                                   s->y[TT_QC_W_TORQUE], s->y[TT_QC_W_GRAVITY], o.kinetic, o.spring,
                                   s->y[TT_QC_E_DRAG], s->y[TT_QC_E_DAMPER], s->y[TT_QC_E_SOIL]};
    memcpy(r->data + r->count++ * SIM_COLUMNS, v, sizeof v);
    return 0;
}

static int on_sim_row(void *ctx, const tt_qc_state *row)
{
    return add_sim_row(ctx, row);
}

/* A scenario from its text (empty: the built-in default), validated; -1
 * with InputError raised.  sc is safe to pass to tt_scenario_free either way. */
static int read_scenario(const char *text, const char *name, const char *base_dir, tt_scenario *sc)
{
    tt_error err;
    tt_status st = text[0] ? tt_scenario_parse(text, name, base_dir, sc, &err) : tt_scenario_default(sc, &err);
    if (st == TT_OK)
        st = tt_scenario_validate(sc, &err);
    if (st != TT_OK) {
        raise_input("%s", err.message);
        return -1;
    }
    return 0;
}

/* simulate(text, name, base_dir) -> (columns, status, message, evaluations):
 * the scenario (empty text: the built-in default) run to its end time. */
static PyObject *simulate(PyObject *self, PyObject *args)
{
    (void)self;
    const char *text, *name, *base_dir;
    if (!PyArg_ParseTuple(args, "ssz", &text, &name, &base_dir))
        return NULL;
    tt_scenario sc;
    if (read_scenario(text, name, base_dir, &sc) != 0) {
        tt_scenario_free(&sc);
        return NULL;
    }
    tt_error err;
    tt_status st;
    tt_quarter_car qc;
    tt_scenario_quarter_car(&sc, &qc);
    tt_qc_state state;
    tt_qc_init(&state, sc.speed0, sc.omega0);
    sim_rows rows = {&qc, NULL, 0, 0, TT_OK, {""}};
    const tt_qc_integrator integrator = {sc.adaptive, sc.step, sc.rtol, sc.atol};
    double h = sc.step;
    Py_BEGIN_ALLOW_THREADS
    st = add_sim_row(&rows, &state) ? rows.failed
                                    : tt_qc_run_rows(&qc, &state, sc.end_time, sc.output_interval, &integrator, &h,
                                                     on_sim_row, &rows, &err);
    if (rows.failed != TT_OK) {
        st = rows.failed;
        err = rows.err;
    } else if (st == TT_IMMOBILISED || st == TT_NOT_CONVERGED) {
        add_sim_row(&rows, &state);
    }
    Py_END_ALLOW_THREADS
    tt_scenario_free(&sc);
    if (st < 0) {
        free(rows.data);
        PyErr_SetString(model_error_type ? model_error_type : PyExc_RuntimeError, err.message);
        return NULL;
    }
    PyObject *cols = PyDict_New();
    npy_intp dims[1] = {(npy_intp)rows.count};
    for (int k = 0; cols && k < SIM_COLUMNS; ++k) {
        PyArrayObject *col = (PyArrayObject *)PyArray_SimpleNew(1, dims, NPY_DOUBLE);
        if (!col) {
            Py_CLEAR(cols);
            break;
        }
        double *d = PyArray_DATA(col);
        for (size_t i = 0; i < rows.count; ++i)
            d[i] = rows.data[i * SIM_COLUMNS + (size_t)k];
        if (PyDict_SetItemString(cols, sim_names[k], (PyObject *)col) != 0)
            Py_CLEAR(cols);
        Py_DECREF(col);
    }
    free(rows.data);
    if (!cols)
        return NULL;
    const char *word = st == TT_OK ? "ok" : st == TT_IMMOBILISED ? "immobilised" : "not-converged";
    return Py_BuildValue("NssL", cols, word, st == TT_OK ? "end time reached" : err.message,
                         (long long)state.evaluations);
}

/* QuarterCar(text, name, base_dir): the scenario's quarter car, advanced
 * step by step for co-simulation.  step(dt) integrates with the scenario's
 * integrator; set_torque(T) replaces the torque input by a constant T. */
typedef struct {
    PyObject_HEAD
    tt_scenario sc;
    tt_quarter_car qc;
    tt_qc_state state;
    tt_qc_integrator integrator;
    double h;
    int ended; /* an immobilised or failed run does not step on */
} qc_object;

static void qc_dealloc(qc_object *self)
{
    tt_scenario_free(&self->sc);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int qc_init(qc_object *self, PyObject *args, PyObject *kwargs)
{
    (void)kwargs;
    const char *text, *name, *base_dir;
    if (!PyArg_ParseTuple(args, "ssz", &text, &name, &base_dir))
        return -1;
    tt_scenario_free(&self->sc);
    if (read_scenario(text, name, base_dir, &self->sc) != 0)
        return -1; /* sc stays safe to free */
    tt_scenario_quarter_car(&self->sc, &self->qc);
    tt_qc_init(&self->state, self->sc.speed0, self->sc.omega0);
    self->integrator = (tt_qc_integrator){self->sc.adaptive, self->sc.step, self->sc.rtol, self->sc.atol};
    self->h = self->sc.step;
    self->ended = 0;
    return 0;
}

static PyObject *qc_outputs(qc_object *self, PyObject *noargs)
{
    (void)noargs;
    sim_rows rows = {&self->qc, NULL, 0, 0, TT_OK, {""}};
    if (add_sim_row(&rows, &self->state) != 0) {
        free(rows.data);
        PyErr_SetString(model_error_type ? model_error_type : PyExc_RuntimeError, rows.err.message);
        return NULL;
    }
    PyObject *d = PyDict_New();
    for (int k = 0; d && k < SIM_COLUMNS; ++k) {
        PyObject *v = PyFloat_FromDouble(rows.data[k]);
        if (!v || PyDict_SetItemString(d, sim_names[k], v) != 0)
            Py_CLEAR(d);
        Py_XDECREF(v);
    }
    free(rows.data);
    return d;
}

static PyObject *qc_step(qc_object *self, PyObject *args)
{
    double dt;
    if (!PyArg_ParseTuple(args, "d", &dt))
        return NULL;
    if (!(dt > 0.0) || !isfinite(dt) || dt > 1e6)
        return raise_input("dt = %g s must be in (0, 1e6]", dt);
    if (self->ended)
        return raise_input("the run has ended (immobilised or failed) at t = %g s", self->state.t);
    tt_error err;
    tt_status st;
    const double t_end = self->state.t + dt;
    Py_BEGIN_ALLOW_THREADS
    st = tt_qc_run(&self->qc, &self->state, t_end, &self->integrator, &self->h, &err);
    Py_END_ALLOW_THREADS
    if (st < 0) {
        self->ended = 1;
        PyErr_SetString(model_error_type ? model_error_type : PyExc_RuntimeError, err.message);
        return NULL;
    }
    self->ended = st == TT_IMMOBILISED;
    return Py_BuildValue("ss", st == TT_OK ? "ok" : st == TT_IMMOBILISED ? "immobilised" : "not-converged",
                         st == TT_OK ? "" : err.message);
}

static PyObject *qc_set_torque(qc_object *self, PyObject *args)
{
    double torque;
    if (!PyArg_ParseTuple(args, "d", &torque))
        return NULL;
    if (!isfinite(torque) || fabs(torque) > 1e9)
        return raise_input("torque = %g N m must be finite, |T| <= 1e9", torque);
    self->qc.torque = (tt_torque_input){.kind = TT_TORQUE_CONSTANT, .value = torque};
    Py_RETURN_NONE;
}

static PyObject *qc_time(qc_object *self, void *closure)
{
    (void)closure;
    return PyFloat_FromDouble(self->state.t);
}

static PyMethodDef qc_methods[] = {
    {"step", (PyCFunction)qc_step, METH_VARARGS, "step(dt) -> (status, message): advance dt seconds"},
    {"outputs", (PyCFunction)qc_outputs, METH_NOARGS, "outputs() -> the simulate columns at the current state"},
    {"set_torque", (PyCFunction)qc_set_torque, METH_VARARGS, "set_torque(T): a constant drive torque [N m] from now"},
    {NULL, NULL, 0, NULL},
};

static PyGetSetDef qc_getset[] = {
    {"t", (getter)qc_time, NULL, "time [s]", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyTypeObject qc_type = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "terratyre._native.QuarterCar",
    .tp_basicsize = sizeof(qc_object),
    .tp_dealloc = (destructor)qc_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE,
    .tp_doc = "QuarterCar(text, name, base_dir): a scenario's quarter car, stepped for co-simulation",
    .tp_methods = qc_methods,
    .tp_getset = qc_getset,
    .tp_init = (initproc)qc_init,
    .tp_new = PyType_GenericNew,
};

/* _c_loop_seconds(terrain, tyre, model, sinkage, slip, n): wall time of n
 * contact evaluations in a plain C loop, the benchmark's reference for the
 * Python calls' overhead. */
static PyObject *c_loop_seconds(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m;
    double z0, slip;
    Py_ssize_t n;
    if (!PyArg_ParseTuple(args, "OOOddn", &t, &y, &m, &z0, &slip, &n))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    struct timespec a, b;
    double sink = 0.0;
    Py_BEGIN_ALLOW_THREADS
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (Py_ssize_t i = 0; i < n; ++i) {
        tt_contact c;
        if (tt_contact_eval(&in.soil, &in.tyre, &in.model, z0, slip, &c, NULL) >= 0)
            sink += c.W;
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    Py_END_ALLOW_THREADS
    (void)sink;
    return PyFloat_FromDouble((double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec));
}

/* set_errors(Error, InputError, ModelError): the package's exception types. */
static PyObject *set_errors(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *e, *i, *m;
    if (!PyArg_ParseTuple(args, "OOO", &e, &i, &m))
        return NULL;
    Py_XSETREF(error_type, Py_NewRef(e));
    Py_XSETREF(input_error_type, Py_NewRef(i));
    Py_XSETREF(model_error_type, Py_NewRef(m));
    Py_RETURN_NONE;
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

static PyObject *tables(PyObject *self, PyObject *noargs)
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

/* ---- calibration ---------------------------------------------------- */

/* The columns of fit()'s row table, in order (terratyre/__init__.py). */
enum { FIT_KIND, FIT_GROUP, FIT_SLIP, FIT_LOAD, FIT_SINKAGE, FIT_WIDTH, FIT_UNLOAD, FIT_NORMAL, FIT_DISP,
       FIT_MEASURED, FIT_SIGMA = FIT_MEASURED + TT_TARGET_COUNT, FIT_COLUMNS = FIT_SIGMA + TT_TARGET_COUNT };

static PyObject *doubles(const double *v, npy_intp n, npy_intp m)
{
    npy_intp dims[2] = {n, m};
    PyObject *a = PyArray_SimpleNew(m ? 2 : 1, dims, NPY_DOUBLE);
    if (a)
        memcpy(PyArray_DATA((PyArrayObject *)a), v, sizeof(double) * (size_t)n * (size_t)(m ? m : 1));
    return a;
}

static PyObject *target_dict(const double *v, const int *used)
{
    PyObject *d = PyDict_New();
    for (int t = 0; d && t < TT_TARGET_COUNT; ++t)
        if (!used || used[t]) {
            PyObject *x = PyFloat_FromDouble(v[t]);
            PyDict_SetItemString(d, tt_fit_target_name((tt_fit_target)t), x);
            Py_XDECREF(x);
        }
    return d;
}

/* Rows from the (n, FIT_COLUMNS) table; -1 with the error set. */
static int fit_rows_of(PyObject *table, tt_fit_row **rows, size_t *count)
{
    PyArrayObject *a = (PyArrayObject *)PyArray_FROMANY(table, NPY_DOUBLE, 2, 2, NPY_ARRAY_CARRAY_RO);
    if (!a)
        return -1;
    if (PyArray_DIM(a, 1) != FIT_COLUMNS || PyArray_DIM(a, 0) < 1) {
        Py_DECREF(a);
        raise_input("the row table must have %d columns and at least one row", FIT_COLUMNS);
        return -1;
    }
    const npy_intp n = PyArray_DIM(a, 0);
    const double *v = PyArray_DATA(a);
    *rows = malloc(sizeof **rows * (size_t)n);
    if (!*rows) {
        Py_DECREF(a);
        PyErr_NoMemory();
        return -1;
    }
    for (npy_intp i = 0; i < n; ++i) {
        const double *r = v + i * FIT_COLUMNS;
        tt_fit_row *row = &(*rows)[i];
        if (!(r[FIT_KIND] >= 0 && r[FIT_KIND] < TT_FIT_KIND_COUNT) || !(r[FIT_GROUP] >= 0 && r[FIT_GROUP] < 1e9)) {
            Py_DECREF(a);
            free(*rows);
            raise_input("row %zd: kind %g and group %g are not valid", (Py_ssize_t)i, r[FIT_KIND], r[FIT_GROUP]);
            return -1;
        }
        *row = tt_fit_row_empty((tt_fit_kind)(int)r[FIT_KIND]);
        row->group = (int)r[FIT_GROUP];
        row->line = (int)i + 1;
        row->slip = r[FIT_SLIP];
        row->load = r[FIT_LOAD];
        row->sinkage = r[FIT_SINKAGE];
        row->width = r[FIT_WIDTH];
        row->unload_from = r[FIT_UNLOAD];
        row->normal = r[FIT_NORMAL];
        row->displacement = r[FIT_DISP];
        for (int t = 0; t < TT_TARGET_COUNT; ++t) {
            row->measured[t] = r[FIT_MEASURED + t];
            row->sigma[t] = r[FIT_SIGMA + t];
        }
    }
    *count = (size_t)n;
    Py_DECREF(a);
    return 0;
}

/* The fit's result as the dict FitResult reads: pred holds the fit's
 * predictions and (cross_validate) the left-out ones after them. */
static PyObject *fit_result_dict(const tt_fit_problem *p, const tt_fit_result *r, const double *pred,
                                 const double *boot, int bootstrap, int cross_validate, const double *cv_rmse,
                                 int unpredicted)
{
    const int n = p->param_count;
    PyObject *out = Py_BuildValue(
        "{s:N,s:N,s:N,s:N,s:d,s:d,s:i,s:i,s:N,s:d,s:i,s:l,s:i,s:i,s:O,s:s,s:N}", "values", doubles(r->value, n, 0),
        "std_errors", doubles(r->std_error, n, 0), "covariance", doubles(r->covariance, n, n), "correlation",
        doubles(r->correlation, n, n), "chi2", r->chi2, "cost", r->cost, "dof", r->dof, "residual_count",
        r->residual_count, "rmse", target_dict(r->rmse, r->target_rows), "condition", r->condition, "iterations",
        r->iterations, "evaluations", r->evaluations, "starts_run", r->starts_run, "starts_agreeing",
        r->starts_agreeing, "converged", r->converged ? Py_True : Py_False, "message", r->message, "predictions",
        doubles(pred, (npy_intp)p->row_count, TT_TARGET_COUNT));
    if (out && bootstrap > 0) {
        PyObject *b = doubles(boot, n, 0);
        PyDict_SetItemString(out, "bootstrap_std", b);
        Py_XDECREF(b);
    }
    if (out && cross_validate) {
        PyObject *c = doubles(pred + p->row_count * TT_TARGET_COUNT, (npy_intp)p->row_count, TT_TARGET_COUNT);
        PyObject *cr = target_dict(cv_rmse, r->target_rows), *u = PyLong_FromLong(unpredicted);
        PyDict_SetItemString(out, "cv_predictions", c);
        PyDict_SetItemString(out, "cv_rmse", cr);
        PyDict_SetItemString(out, "cv_unpredicted", u);
        Py_XDECREF(c);
        Py_XDECREF(cr);
        Py_XDECREF(u);
    }
    return out;
}

/* fit(terrain, tyre, model, rows, params, loss, loss_scale, starts, seed,
 *     max_iterations, absolute_sigma, bootstrap, cross_validate) -> dict */
static PyObject *fit(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m, *table, *names;
    const char *loss;
    double loss_scale;
    int starts, max_iterations, absolute_sigma, bootstrap, cross_validate;
    unsigned long long seed;
    if (!PyArg_ParseTuple(args, "OOOOOsdiKiiii", &t, &y, &m, &table, &names, &loss, &loss_scale, &starts, &seed,
                          &max_iterations, &absolute_sigma, &bootstrap, &cross_validate))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    tt_fit_problem p = tt_fit_problem_default();
    p.start = in.soil;
    p.tyre = in.tyre;
    p.model = in.model;
    const int loss_id = tt_choice_lookup(tt_choice(TT_CHOICE_FIT_LOSS), loss);
    if (loss_id < 0)
        return raise_input("loss %s is not linear, huber, soft-l1 or cauchy", loss);
    p.loss = (tt_fit_loss)loss_id;
    p.loss_scale = loss_scale;
    p.starts = starts;
    p.seed = seed;
    p.max_iterations = max_iterations;
    p.absolute_sigma = absolute_sigma;
    if (!PyList_Check(names) || PyList_Size(names) < 1 || PyList_Size(names) > TT_FIT_MAX_PARAMS)
        return raise_input("fit must list 1 to %d terrain values", TT_FIT_MAX_PARAMS);
    p.param_count = (int)PyList_Size(names);
    for (int j = 0; j < p.param_count; ++j)
        if (!(p.params[j] = PyUnicode_AsUTF8(PyList_GetItem(names, j))))
            return NULL;
    tt_fit_row *rows;
    if (fit_rows_of(table, &rows, &p.row_count) != 0)
        return NULL;
    p.rows = rows;
    tt_fit_result r;
    tt_error err;
    double boot[TT_FIT_MAX_PARAMS], cv_rmse[TT_TARGET_COUNT];
    double *pred = malloc(sizeof(double) * p.row_count * TT_TARGET_COUNT * 2);
    int boot_failed = 0, unpredicted = 0;
    tt_status st, st_boot = TT_OK, st_cv = TT_OK;
    if (!pred) {
        free(rows);
        return PyErr_NoMemory();
    }
    Py_BEGIN_ALLOW_THREADS
    st = tt_fit_run(&p, &r, &err);
    for (size_t i = 0; st >= 0 && i < p.row_count; ++i)
        if (tt_fit_predict(&p, &r.soil, &rows[i], pred + i * TT_TARGET_COUNT, NULL) != TT_OK)
            for (int k = 0; k < TT_TARGET_COUNT; ++k)
                pred[i * TT_TARGET_COUNT + k] = NAN;
    if (st >= 0 && bootstrap > 0)
        st_boot = tt_fit_bootstrap(&p, &r, bootstrap, boot, &boot_failed, &err);
    if (st >= 0 && st_boot == TT_OK && cross_validate)
        st_cv = tt_fit_cross_validate(&p, &r, pred + p.row_count * TT_TARGET_COUNT, cv_rmse, &unpredicted, &err);
    Py_END_ALLOW_THREADS
    free(rows);
    if (st < 0 || st_boot != TT_OK || st_cv != TT_OK) {
        free(pred);
        PyErr_SetString(st == TT_ERR_INVALID ? input_error_type : model_error_type, err.message);
        return NULL;
    }
    PyObject *out = fit_result_dict(&p, &r, pred, boot, bootstrap, cross_validate, cv_rmse, unpredicted);
    free(pred);
    return out;
}

/* gradeability(terrain, tyre, model, weight, slip_max) -> dict */
static PyObject *gradeability(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m;
    double weight, slip_max;
    if (!PyArg_ParseTuple(args, "OOOdd", &t, &y, &m, &weight, &slip_max))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    tt_gradeability g;
    tt_error err;
    tt_status st;
    Py_BEGIN_ALLOW_THREADS
    st = tt_gradeability_solve(&in.soil, &in.tyre, &in.model, weight, slip_max, &g, &err);
    Py_END_ALLOW_THREADS
    if (st < 0)
        return raise_input("gradeability: %s", err.message);
    return Py_BuildValue("{s:s,s:d,s:d,s:d,s:d,s:d,s:d,s:d,s:d,s:i}", "status", st == TT_OK ? "ok" : "immobilised",
                         "slope_deg", g.slope * DEG, "grade_pct", 100.0 * tan(g.slope), "slip", g.slip,
                         "normal_load_N", g.normal_load, "DP_N", g.pull, "z0_m", g.sinkage.z0, "level_DP_N",
                         g.level_pull, "level_slip", g.level_slip, "evaluations", g.evaluations);
}

/* max_drawbar_pull(terrain, tyre, model, load, slip_max) -> dict */
static PyObject *max_drawbar_pull(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m;
    double load, slip_max;
    if (!PyArg_ParseTuple(args, "OOOdd", &t, &y, &m, &load, &slip_max))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    double pull = 0.0, slip = 0.0;
    tt_sinkage s = {0};
    int evaluations = 0;
    tt_error err;
    tt_status st;
    Py_BEGIN_ALLOW_THREADS
    st = tt_max_drawbar_pull(&in.soil, &in.tyre, &in.model, load, slip_max, &pull, &slip, &s, &evaluations, &err);
    Py_END_ALLOW_THREADS
    if (st < 0)
        return raise_input("max_drawbar_pull: %s", err.message);
    return Py_BuildValue("{s:s,s:d,s:d,s:d,s:i}", "status", st == TT_OK ? "ok" : "immobilised", "DP_N", pull, "slip",
                         slip, "z0_m", s.z0, "evaluations", evaluations);
}

static PyMethodDef methods[] = {
    {"max_drawbar_pull", max_drawbar_pull, METH_VARARGS, "max_drawbar_pull(terrain, tyre, model, load, slip_max)"},
    {"map_cells", map_cells, METH_VARARGS, "map_cells(terrain, tyre, model, keys, values, slope, weight, slip, "
                                           "slip_max, gradeability) -> dict of arrays"},
    {"map_samples", map_samples, METH_VARARGS, "map_samples(terrain, tyre, model, keys, values, cv, slope, cell, "
                                               "weight, slip, slip_max, samples, seed, lognormal) -> dict"},
    {"gradeability", gradeability, METH_VARARGS, "gradeability(terrain, tyre, model, weight, slip_max) -> dict"},
    {"fit", fit, METH_VARARGS, "fit(terrain, tyre, model, rows, params, loss, ...) -> dict"},
    {"pack_terrain", pack_terrain, METH_VARARGS, "pack_terrain(law, values) -> bytes"},
    {"pack_tyre", pack_tyre, METH_VARARGS, "pack_tyre(values) -> bytes"},
    {"pack_model", pack_model, METH_VARARGS, "pack_model(stage, switches, settings) -> bytes"},
    {"library", library, METH_VARARGS, "library(path=None) -> list of terrain records"},
    {"contact", contact, METH_VARARGS, "contact(terrain, tyre, model, sinkage, slip) -> columns"},
    {"sinkage", sinkage, METH_VARARGS, "sinkage(terrain, tyre, model, load, slip) -> columns"},
    {"distribution", distribution, METH_VARARGS, "distribution(terrain, tyre, model, sinkage, slip, points)"},
    {"simulate", simulate, METH_VARARGS, "simulate(text, name, base_dir) -> (columns, status, message, evaluations)"},
    {"set_errors", set_errors, METH_VARARGS, "set_errors(Error, InputError, ModelError)"},
    {"tables", tables, METH_NOARGS, "tables() -> parameter tables and choices"},
    {"_c_loop_seconds", c_loop_seconds, METH_VARARGS, "benchmark reference: n contact evaluations in C"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_native", "terratyre's C library", -1, methods,
                                    NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__native(void)
{
    import_array();
    if (PyType_Ready(&qc_type) < 0 || make_keys() != 0)
        return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m && PyModule_AddObjectRef(m, "QuarterCar", (PyObject *)&qc_type) < 0)
        Py_CLEAR(m);
    return m;
}
