/* The mobility maps' cell loops (terratyre/map_cell.h): a tile's cells as
 * arrays in, band values out, looped in C with the GIL released.  Each
 * cell's soil is a base terrain with the values of the given keys
 * replaced by that cell's. */
#include "_native_map.h"

/* Inside a loop that runs without the GIL: every 8 cells (a cell is up to
 * tens of ms with its gradeability) take it back and let Python handle a
 * pending signal (Ctrl-C, and the map tool's SIGTERM and SIGHUP); a
 * handler that raised stops the loop with its exception set. */
#define CHECK_SIGNALS_EVERY(i, interrupted)                                                        \
    if (((i) & 7) == 7) {                                                                          \
        Py_BLOCK_THREADS                                                                           \
        (interrupted) = PyErr_CheckSignals() != 0;                                                 \
        Py_UNBLOCK_THREADS                                                                         \
        if (interrupted)                                                                           \
            break;                                                                                 \
    }

#include <stdint.h>
#include <stdlib.h>


/* The terrain table's entries for keys; -1 with an error for an unknown key
 * or one the base terrain's law does not read. */
static int find_keys(PyObject *keys, const tt_terrain *base, const tt_param_info **info, Py_ssize_t *count)
{
    size_t n;
    const tt_param_info *table = tt_terrain_params(&n);
    PyObject *seq = PySequence_Fast(keys, "keys must be a sequence of terrain value names");
    if (!seq)
        return -1;
    *count = PySequence_Fast_GET_SIZE(seq);
    for (Py_ssize_t j = 0; j < *count && j < TT_TERRAIN_PARAM_MAX; ++j) {
        const char *key = PyUnicode_AsUTF8(PySequence_Fast_GET_ITEM(seq, j));
        info[j] = key ? tt_param_find(table, n, key) : NULL;
        if (!info[j] || !tt_terrain_param_applies(base->law, info[j])) {
            Py_DECREF(seq);
            if (key)
                raise_input("'%s' is not a value of a %s terrain", key, tt_pressure_law_name(base->law));
            return -1;
        }
    }
    Py_DECREF(seq);
    if (*count > TT_TERRAIN_PARAM_MAX) {
        raise_input("%zd terrain values: at most %d", *count, TT_TERRAIN_PARAM_MAX);
        return -1;
    }
    return 0;
}

/* obj as a C-contiguous double array of n rows (any number when n < 0)
 * and cols columns (one dimension when cols < 0). */
static PyArrayObject *rows_of(PyObject *obj, npy_intp n, npy_intp cols, const char *what)
{
    PyArrayObject *a = (PyArrayObject *)PyArray_FROMANY(obj, NPY_DOUBLE, cols >= 0 ? 2 : 1, cols >= 0 ? 2 : 1,
                                                        NPY_ARRAY_IN_ARRAY);
    if (!a)
        return NULL;
    if ((n >= 0 && PyArray_DIM(a, 0) != n) || (cols >= 0 && PyArray_DIM(a, 1) != cols)) {
        Py_DECREF(a);
        raise_input("%s must have %zd rows%s", what, (Py_ssize_t)n, cols >= 0 ? " of one column per key" : "");
        return NULL;
    }
    return a;
}

static void cell_soil(const tt_terrain *base, const tt_param_info **info, Py_ssize_t nk, const double *values,
                      tt_terrain *soil)
{
    *soil = *base;
    for (Py_ssize_t j = 0; j < nk; ++j)
        tt_param_set(info[j], soil, values[j]);
}

/* map_cells(terrain, tyre, model, keys, values[n, k], slope[n] (rad), weight, slip, slip_max, gradeability)
 * -> dict of reason, carried, sinkage_m, dp_over_w, max_dp_over_w, gradeability_rad, evaluations */
PyObject *map_cells(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m, *keys, *values_obj, *slope_obj;
    tt_cell_vehicle v;
    int with_grade;
    if (!PyArg_ParseTuple(args, "OOOOOOdddp", &t, &y, &m, &keys, &values_obj, &slope_obj, &v.weight, &v.slip,
                          &v.slip_max, &with_grade))
        return NULL;
    inputs in;
    const tt_param_info *info[TT_TERRAIN_PARAM_MAX];
    Py_ssize_t nk;
    if (unpack_inputs(t, y, m, &in) != 0 || find_keys(keys, &in.soil, info, &nk) != 0)
        return NULL;
    PyArrayObject *slope = rows_of(slope_obj, -1, -1, "slope"), *values = NULL;
    if (!slope)
        return NULL;
    const npy_intp n = PyArray_DIM(slope, 0);
    values = rows_of(values_obj, n, nk, "values");
    PyArrayObject *reason = values ? (PyArrayObject *)PyArray_SimpleNew(1, &n, NPY_INT32) : NULL;
    PyArrayObject *carried = reason ? (PyArrayObject *)PyArray_SimpleNew(1, &n, NPY_INT32) : NULL;
    PyArrayObject *evals = carried ? (PyArrayObject *)PyArray_SimpleNew(1, &n, NPY_INT32) : NULL;
    PyArrayObject *out[4] = {NULL};
    for (int k = 0; evals && k < 4; ++k)
        if (!(out[k] = (PyArrayObject *)PyArray_SimpleNew(1, &n, NPY_DOUBLE)))
            break;
    PyObject *result = NULL;
    if (out[3]) {
        const double *val = PyArray_DATA(values), *sl = PyArray_DATA(slope);
        int32_t *r = PyArray_DATA(reason), *c = PyArray_DATA(carried), *e = PyArray_DATA(evals);
        double *z = PyArray_DATA(out[0]), *dp = PyArray_DATA(out[1]), *mx = PyArray_DATA(out[2]),
               *g = PyArray_DATA(out[3]);
        npy_intp failed = -1;
        int interrupted = 0;
        tt_error err;
        Py_BEGIN_ALLOW_THREADS
        for (npy_intp i = 0; i < n && failed < 0; ++i) {
            CHECK_SIGNALS_EVERY(i, interrupted);
            tt_terrain soil;
            tt_cell cell;
            cell_soil(&in.soil, info, nk, val + i * nk, &soil);
            if (tt_cell_eval(&soil, &in.tyre, &in.model, &v, sl[i], with_grade, &cell, &err) != TT_OK) {
                failed = i;
                break;
            }
            r[i] = cell.reason, c[i] = cell.carried, e[i] = cell.evaluations;
            z[i] = cell.sinkage, dp[i] = cell.dp_over_w, mx[i] = cell.max_dp_over_w, g[i] = cell.gradeability;
        }
        Py_END_ALLOW_THREADS
        if (failed >= 0)
            raise_input("cell %zd (slope %g rad): %s", (Py_ssize_t)failed, sl[failed], err.message);
        else if (!interrupted)
            result = Py_BuildValue("{s:O,s:O,s:O,s:O,s:O,s:O,s:O}", "reason", reason, "carried", carried,
                                   "sinkage_m", out[0], "dp_over_w", out[1], "max_dp_over_w", out[2],
                                   "gradeability_rad", out[3], "evaluations", evals);
    } else if (!PyErr_Occurred()) {
        PyErr_NoMemory();
    }
    for (int k = 0; k < 4; ++k)
        Py_XDECREF(out[k]);
    Py_XDECREF(reason);
    Py_XDECREF(carried);
    Py_XDECREF(evals);
    Py_XDECREF(values);
    Py_DECREF(slope);
    return result;
}

/* The samples of one cell: each drawn soil (a draw out of range: reason
 * TT_CELL_BAD_SOIL) through the go rule without the gradeability. */
static tt_status cell_samples(const tt_terrain *soil, const inputs *in, const tt_cell_vehicle *v, double slope,
                              const tt_cell_spread *spread, npy_intp samples, int32_t *reason, double *z,
                              double *dp, tt_error *err)
{
    for (npy_intp k = 0; k < samples; ++k) {
        tt_terrain drawn;
        tt_cell cell = {TT_CELL_BAD_SOIL, 0, 0.0, 0.0, 0.0, 0.0, 0};
        if (tt_cell_draw(soil, spread, (uint64_t)k, &drawn, NULL) == TT_OK) {
            const tt_status st = tt_cell_eval(&drawn, &in->tyre, &in->model, v, slope, 0, &cell, err);
            if (st != TT_OK)
                return st;
        }
        reason[k] = cell.reason, z[k] = cell.sinkage, dp[k] = cell.dp_over_w;
    }
    return TT_OK;
}

/* map_samples(terrain, tyre, model, keys, values[n, k], cv[n, k], slope[n] (rad), cell[n] (index in the
 * raster), weight, slip, slip_max, samples, seed, lognormal) -> dict of reason, sinkage_m, dp_over_w,
 * each [n, samples] */
PyObject *map_samples(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m, *keys, *values_obj, *cv_obj, *slope_obj, *cell_obj;
    tt_cell_vehicle v;
    Py_ssize_t samples;
    unsigned long long seed;
    int lognormal;
    if (!PyArg_ParseTuple(args, "OOOOOOOOdddnKp", &t, &y, &m, &keys, &values_obj, &cv_obj, &slope_obj, &cell_obj,
                          &v.weight, &v.slip, &v.slip_max, &samples, &seed, &lognormal))
        return NULL;
    if (samples < 1 || samples > 100000)
        return raise_input("samples = %zd: 1 to 100000 per cell", samples);
    inputs in;
    const tt_param_info *info[TT_TERRAIN_PARAM_MAX];
    Py_ssize_t nk;
    if (unpack_inputs(t, y, m, &in) != 0 || find_keys(keys, &in.soil, info, &nk) != 0)
        return NULL;
    PyArrayObject *slope = rows_of(slope_obj, -1, -1, "slope");
    if (!slope)
        return NULL;
    const npy_intp n = PyArray_DIM(slope, 0), dims[2] = {n, samples};
    PyArrayObject *values = rows_of(values_obj, n, nk, "values");
    PyArrayObject *cv = values ? rows_of(cv_obj, n, nk, "cv") : NULL;
    PyArrayObject *cells = cv ? rows_of(cell_obj, n, -1, "cell") : NULL;
    PyArrayObject *reason = cells ? (PyArrayObject *)PyArray_SimpleNew(2, dims, NPY_INT32) : NULL;
    PyArrayObject *z = reason ? (PyArrayObject *)PyArray_SimpleNew(2, dims, NPY_DOUBLE) : NULL;
    PyArrayObject *dp = z ? (PyArrayObject *)PyArray_SimpleNew(2, dims, NPY_DOUBLE) : NULL;
    PyObject *result = NULL;
    for (npy_intp i = 0; dp && i < n * nk; ++i) {
        const double c = ((const double *)PyArray_DATA(cv))[i];
        if (!(c >= 0.0 && c <= 10.0)) {
            raise_input("cell %zd: the coefficient of variation of %s is %g: allowed 0 to 10", (Py_ssize_t)(i / nk),
                        info[i % nk]->key, c);
            Py_CLEAR(dp);
        }
    }
    if (dp) {
        size_t count;
        const tt_param_info *table = tt_terrain_params(&count);
        const double *val = PyArray_DATA(values), *c = PyArray_DATA(cv), *sl = PyArray_DATA(slope),
                     *id = PyArray_DATA(cells);
        npy_intp failed = -1;
        int interrupted = 0;
        tt_error err;
        Py_BEGIN_ALLOW_THREADS
        for (npy_intp i = 0; i < n; ++i) {
            CHECK_SIGNALS_EVERY(i, interrupted);
            double full[TT_TERRAIN_PARAM_MAX] = {0};
            for (Py_ssize_t j = 0; j < nk; ++j)
                full[info[j] - table] = c[i * nk + j];
            const tt_cell_spread spread = {full, lognormal, (uint64_t)seed, (uint64_t)id[i]};
            tt_terrain soil;
            cell_soil(&in.soil, info, nk, val + i * nk, &soil);
            if (cell_samples(&soil, &in, &v, sl[i], &spread, samples, (int32_t *)PyArray_DATA(reason) + i * samples,
                             (double *)PyArray_DATA(z) + i * samples, (double *)PyArray_DATA(dp) + i * samples,
                             &err) != TT_OK) {
                failed = i;
                break;
            }
        }
        Py_END_ALLOW_THREADS
        if (failed >= 0)
            raise_input("cell %zd (slope %g rad): %s", (Py_ssize_t)failed, sl[failed], err.message);
        else if (!interrupted)
            result = Py_BuildValue("{s:O,s:O,s:O}", "reason", reason, "sinkage_m", z, "dp_over_w", dp);
    } else if (!PyErr_Occurred()) {
        PyErr_NoMemory();
    }
    Py_XDECREF(reason);
    Py_XDECREF(z);
    Py_XDECREF(dp);
    Py_XDECREF(cells);
    Py_XDECREF(cv);
    Py_XDECREF(values);
    Py_DECREF(slope);
    return result;
}
