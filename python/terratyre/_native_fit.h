/* Calibration: terratyre.fit's rows to the library's fit (_native_fit.c). */
#ifndef TERRATYRE_PY_NATIVE_FIT_H
#define TERRATYRE_PY_NATIVE_FIT_H

#include "_native_common.h"

PyObject *fit(PyObject *self, PyObject *args);
PyObject *fit_columns(PyObject *self, PyObject *noargs);

#endif
