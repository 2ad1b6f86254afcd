/* The contact and the load balance over broadcast arrays, the stress
 * distribution, the gradeability and the largest drawbar pull
 * (_native_contact.c). */
#ifndef TERRATYRE_PY_NATIVE_CONTACT_H
#define TERRATYRE_PY_NATIVE_CONTACT_H

#include "_native_common.h"

/* Interns the column names; -1 with an error set (at import). */
int native_contact_init(void);

PyObject *contact(PyObject *self, PyObject *args);
PyObject *sinkage(PyObject *self, PyObject *args);
PyObject *distribution(PyObject *self, PyObject *args);
PyObject *gradeability(PyObject *self, PyObject *args);
PyObject *max_drawbar_pull(PyObject *self, PyObject *args);
PyObject *c_loop_seconds(PyObject *self, PyObject *args);

#endif
