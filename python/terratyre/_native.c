/* The CPython extension over terratyre's public C API: the module and
 * its method table.  One file per part of the library it wraps:
 * _native_objects.c (terrain, tyre, model, the library), _native_contact.c
 * (contact, sinkage, distribution, gradeability), _native_simulate.c (the
 * quarter car), _native_fit.c (calibration), _native_map.c (map cells);
 * _native_common.c has what they share.  The library has no global state,
 * so threads may call in parallel. */
#include "_native_common.h"
#include "_native_contact.h"
#include "_native_fit.h"
#include "_native_map.h"
#include "_native_objects.h"
#include "_native_simulate.h"

static PyMethodDef methods[] = {
    {"max_drawbar_pull", max_drawbar_pull, METH_VARARGS, "max_drawbar_pull(terrain, tyre, model, load, slip_max)"},
    {"map_cells", map_cells, METH_VARARGS, "map_cells(terrain, tyre, model, keys, values, slope, weight, slip, "
                                           "slip_max, gradeability) -> dict of arrays"},
    {"map_samples", map_samples, METH_VARARGS, "map_samples(terrain, tyre, model, keys, values, cv, slope, cell, "
                                               "weight, slip, slip_max, samples, seed, lognormal) -> dict"},
    {"gradeability", gradeability, METH_VARARGS, "gradeability(terrain, tyre, model, weight, slip_max) -> dict"},
    {"fit", fit, METH_VARARGS, "fit(terrain, tyre, model, rows, params, loss, ...) -> dict"},
    {"fit_columns", fit_columns, METH_NOARGS, "fit_columns() -> [(key, header aliases)]"},
    {"pack_terrain", pack_terrain, METH_VARARGS, "pack_terrain(law, values) -> bytes"},
    {"pack_tyre", pack_tyre, METH_VARARGS, "pack_tyre(values) -> bytes"},
    {"pack_model", pack_model, METH_VARARGS, "pack_model(stage, switches, settings) -> bytes"},
    {"library", library, METH_VARARGS, "library(path=None) -> list of terrain records"},
    {"fitted", fitted, METH_VARARGS, "fitted(path) -> the terrain, tyre and model of a fitted record"},
    {"contact", contact, METH_VARARGS, "contact(terrain, tyre, model, sinkage, slip) -> columns"},
    {"sinkage", sinkage, METH_VARARGS, "sinkage(terrain, tyre, model, load, slip) -> columns"},
    {"distribution", distribution, METH_VARARGS, "distribution(terrain, tyre, model, sinkage, slip, points)"},
    {"simulate", simulate, METH_VARARGS, "simulate(text, name, base_dir) -> (columns, status, message, evaluations)"},
    {"check_scenario", check_scenario, METH_VARARGS, "check_scenario(text, name, base_dir): InputError at file:line"},
    {"set_errors", set_errors, METH_VARARGS, "set_errors(Error, InputError, ModelError)"},
    {"tables", tables, METH_NOARGS, "tables() -> parameter tables and choices"},
    {"_c_loop_seconds", c_loop_seconds, METH_VARARGS, "benchmark reference: n contact evaluations in C"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_native", "terratyre's C library", -1, methods,
                                    NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__native(void)
{
    if (native_import_numpy() != 0)
        return NULL;
    PyTypeObject *quarter_car = native_quarter_car_type();
    if (!quarter_car || native_contact_init() != 0)
        return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m && PyModule_AddObjectRef(m, "QuarterCar", (PyObject *)quarter_car) < 0)
        Py_CLEAR(m);
    return m;
}
