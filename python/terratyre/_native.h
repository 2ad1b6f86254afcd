/* What the extension's files share: the packed inputs and the error helper. */
#ifndef TERRATYRE_PY_NATIVE_H
#define TERRATYRE_PY_NATIVE_H

#include "terratyre/terratyre.h"

typedef struct inputs {
    tt_terrain soil;
    tt_tyre tyre;
    tt_model model;
} inputs;

/* Raises terratyre.InputError with a formatted message; returns NULL. */
PyObject *raise_input(const char *fmt, ...);

/* The structs back from their bytes (terratyre.Terrain, Tyre, Model); -1 with an error set. */
int unpack_inputs(PyObject *terrain, PyObject *tyre, PyObject *model, inputs *in);

/* The map functions of _native_map.c. */
PyObject *map_cells(PyObject *self, PyObject *args);
PyObject *map_samples(PyObject *self, PyObject *args);

#endif
