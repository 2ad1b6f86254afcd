/* The package's exception types and the argument helpers every call uses. */
#define TT_NATIVE_IMPORTS_ARRAY /* NumPy's C API table lives here */
#include "_native_common.h"

#include <stdarg.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

/* Set once by the package at import (set_errors); read-only afterwards. */
static PyObject *error_type;        /* terratyre.Error, set by the package */
static PyObject *input_error_type;  /* terratyre.InputError (also a ValueError) */
static PyObject *model_error_type;  /* terratyre.ModelError: the model could not answer */

/* The message with every control character shown as \xNN: it quotes what
 * the caller gave, and may be printed to a terminal. */
static void set_escaped(PyObject *type, const char *msg)
{
    char out[4 * 1024 + 1];
    size_t n = 0;
    for (const unsigned char *p = (const unsigned char *)msg; *p && n + 4 < sizeof out; ++p)
        n += (size_t)(*p < 0x20 || *p == 0x7f ? snprintf(out + n, sizeof out - n, "\\x%02x", *p)
                                               : (out[n] = (char)*p, 1));
    out[n] = '\0';
    /* bytes that are not UTF-8 (a name cut short, a Latin-1 file) as \xNN too */
    PyObject *text = PyUnicode_DecodeUTF8(out, (Py_ssize_t)n, "backslashreplace");
    if (text) {
        PyErr_SetObject(type, text);
        Py_DECREF(text);
    }
}

PyObject *raise_input(const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    set_escaped(input_error_type ? input_error_type : PyExc_ValueError, msg);
    return NULL;
}

PyObject *raise_model(const char *message)
{
    set_escaped(model_error_type ? model_error_type : PyExc_RuntimeError, message);
    return NULL;
}

/* set_errors(Error, InputError, ModelError): the package's exception types. */
PyObject *set_errors(PyObject *self, PyObject *args)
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


int to_double(PyObject *v, const char *key, double *out)
{
    if (PyBool_Check(v) || PyArray_IsScalar(v, Bool) ||
        (!PyFloat_Check(v) && !PyLong_Check(v) && !PyArray_IsScalar(v, Integer) && !PyArray_IsScalar(v, Floating))) {
        raise_input("%s must be a number, not %s", key, Py_TYPE(v)->tp_name);
        return -1;
    }
    *out = PyFloat_AsDouble(v);
    if (*out == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        raise_input("%s is too large for a double (at most about 1.8e308)", key);
        return -1;
    }
    return 0;
}

/* Sets the fields a dict names from a parameter table, in SI, each checked. */
int set_params(PyObject *values, const tt_param_info *table, size_t count, void *object,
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

int lookup_choice(tt_choice_id id, PyObject *name, int *out)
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

int native_import_numpy(void)
{
    return _import_array() < 0 ? -1 : 0;
}

void *native_alloc(size_t count, size_t each, const char *what)
{
    const size_t n = count ? count : 1;
    if (each == 0 || n > (size_t)PY_SSIZE_T_MAX / each) {
        PyErr_Format(PyExc_MemoryError, "%s: %zu items of %zu bytes are more than this machine can address", what,
                     count, each);
        return NULL;
    }
    void *p = malloc(n * each);
    if (!p)
        PyErr_Format(PyExc_MemoryError, "%s: out of memory for %zu items of %zu bytes", what, count, each);
    return p;
}

PyObject *native_text(const char *s)
{
    return PyUnicode_DecodeUTF8(s, (Py_ssize_t)strlen(s), "backslashreplace");
}

int native_rows_add(native_rows *r, const double *values)
{
    const size_t width = (size_t)r->width;
    if (r->count == r->capacity) {
        const size_t cap = r->capacity ? 2 * r->capacity : 1024;
        double *p = cap <= (size_t)PY_SSIZE_T_MAX / (sizeof(double) * width)
                        ? realloc(r->data, sizeof(double) * width * cap)
                        : NULL;
        if (!p)
            return -1;
        r->data = p;
        r->capacity = cap;
    }
    memcpy(r->data + r->count++ * width, values, width * sizeof *values);
    return 0;
}

PyObject *native_rows_columns(native_rows *r, const char *const *names)
{
    PyObject *cols = PyDict_New();
    npy_intp dims[1] = {(npy_intp)r->count};
    for (int k = 0; cols && k < r->width; ++k) {
        PyArrayObject *col = (PyArrayObject *)PyArray_SimpleNew(1, dims, NPY_DOUBLE);
        if (!col) {
            Py_CLEAR(cols);
            break;
        }
        double *d = PyArray_DATA(col);
        for (size_t i = 0; i < r->count; ++i)
            d[i] = r->data[i * (size_t)r->width + (size_t)k];
        if (PyDict_SetItemString(cols, names[k], (PyObject *)col) != 0)
            Py_CLEAR(cols);
        Py_DECREF(col);
    }
    free(r->data);
    r->data = NULL;
    r->count = r->capacity = 0;
    return cols;
}
