/* The quarter car: a scenario's run as columns, and the QuarterCar type
 * for co-simulation (_native_simulate.c). */
#ifndef TERRATYRE_PY_NATIVE_SIMULATE_H
#define TERRATYRE_PY_NATIVE_SIMULATE_H

#include "_native_common.h"

PyObject *simulate(PyObject *self, PyObject *args);
PyObject *check_scenario(PyObject *self, PyObject *args);

/* The QuarterCar type, ready; NULL with an error set. */
PyTypeObject *native_quarter_car_type(void);

#endif
