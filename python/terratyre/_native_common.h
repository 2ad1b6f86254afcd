/* What the extension's files share: the Python and NumPy set-up, the
 * packed inputs, the package's exception types and argument helpers
 * (_native_common.c, which holds NumPy's C API table: it defines
 * TT_NATIVE_IMPORTS_ARRAY before including this). */
#ifndef TERRATYRE_PY_NATIVE_COMMON_H
#define TERRATYRE_PY_NATIVE_COMMON_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL terratyre_ARRAY_API
#ifndef TT_NATIVE_IMPORTS_ARRAY
#define NO_IMPORT_ARRAY
#endif
#include <numpy/arrayobject.h>

#include "terratyre/terratyre.h"

#define DEG (180.0 / M_PI)

typedef struct inputs {
    tt_terrain soil;
    tt_tyre tyre;
    tt_model model;
} inputs;

/* Imports NumPy's C API (once, at the module's import); -1 with an error set. */
int native_import_numpy(void);

/* Raises terratyre.InputError with a formatted message; returns NULL. */
PyObject *raise_input(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

/* Raises terratyre.ModelError (the model could not answer); returns NULL. */
PyObject *raise_model(const char *message);

/* malloc of count items of each bytes (at least one item); NULL with
 * MemoryError naming what and the size when the product overflows or
 * malloc refuses. */
void *native_alloc(size_t count, size_t each, const char *what);

/* A C string from a file or a message as Python text: bytes that are not
 * UTF-8 kept as \xNN escapes (a new reference, or NULL). */
PyObject *native_text(const char *s);

/* Rows of width doubles, grown as they come (no GIL needed). */
typedef struct native_rows {
    int width;
    double *data;
    size_t count, capacity;
} native_rows;

/* Appends one row of width values; -1 when out of memory. */
int native_rows_add(native_rows *r, const double *values);

/* The rows as a dict of NumPy columns under names[0..width); frees the rows
 * (a new reference, or NULL with an error set). */
PyObject *native_rows_columns(native_rows *r, const char *const *names);

/* set_errors(Error, InputError, ModelError): the package's exception types. */
PyObject *set_errors(PyObject *self, PyObject *args);

/* A Python or NumPy number as a double; -1 with InputError naming key. */
int to_double(PyObject *v, const char *key, double *out);

/* Sets the fields a dict names from a parameter table, in SI, each checked. */
int set_params(PyObject *values, const tt_param_info *table, size_t count, void *object, const char *what);

/* The value of a choice a string names; -1 with the names said. */
int lookup_choice(tt_choice_id id, PyObject *name, int *out);

/* The structs back from their bytes (terratyre.Terrain, Tyre, Model); -1 with an error set. */
int unpack_inputs(PyObject *terrain, PyObject *tyre, PyObject *model, inputs *in);

#endif
