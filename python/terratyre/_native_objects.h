/* Terrain, tyre and model packed into the library's structs, the terrain
 * library, the parameter tables (_native_objects.c). */
#ifndef TERRATYRE_PY_NATIVE_OBJECTS_H
#define TERRATYRE_PY_NATIVE_OBJECTS_H

#include "_native_common.h"

PyObject *pack_terrain(PyObject *self, PyObject *args);
PyObject *pack_tyre(PyObject *self, PyObject *args);
PyObject *pack_model(PyObject *self, PyObject *args);
PyObject *library(PyObject *self, PyObject *args);
PyObject *tables(PyObject *self, PyObject *noargs);
PyObject *fitted(PyObject *self, PyObject *args);

#endif
