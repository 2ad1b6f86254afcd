/* The mobility maps' cell loops (_native_map.c). */
#ifndef TERRATYRE_PY_NATIVE_MAP_H
#define TERRATYRE_PY_NATIVE_MAP_H

#include "_native_common.h"

PyObject *map_cells(PyObject *self, PyObject *args);
PyObject *map_samples(PyObject *self, PyObject *args);

#endif
