/* The contact and the load balance: a scalar call returns floats; array
 * calls copy their broadcast inputs to contiguous doubles, release the
 * GIL, loop in C and return the CLI's CSV columns as numpy arrays.  Also
 * the stress distribution and the questions asked of the contact
 * (gradeability, the largest drawbar pull). */
#include "_native_contact.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* The CLI's CSV columns (terratyre/contact_row.h). */
#define COL_COUNT TT_CONTACT_COLUMNS
#define COL_FLAGS TT_CONTACT_COLUMN_FLAGS
#define COL_PASSES TT_CONTACT_COLUMN_PASSES
#define COL_EVALS TT_CONTACT_COLUMN_EVALUATIONS

/* The column names and status words as interned strings, made once at
 * import: a scalar call builds its dict without making new strings. */
static PyObject *column_keys[COL_COUNT], *status_key, *status_words[3], *flag_words[4];

int native_contact_init(void)
{
    const char *const *column_names = tt_contact_column_names();
    for (int k = 0; k < COL_COUNT; ++k)
        if (!(column_keys[k] = PyUnicode_InternFromString(column_names[k])))
            return -1;
    static const char *const words[3] = {"ok", "immobilised", "not-converged"};
    for (int k = 0; k < 3; ++k)
        if (!(status_words[k] = PyUnicode_InternFromString(words[k])))
            return -1;
    for (unsigned k = 0; k < 4; ++k)
        if (!(flag_words[k] = PyUnicode_InternFromString(tt_contact_flags_text(k))))
            return -1;
    return (status_key = PyUnicode_InternFromString("status")) ? 0 : -1;
}

static PyObject *status_object(tt_status st)
{
    return status_words[st == TT_OK ? 0 : st == TT_IMMOBILISED ? 1 : 2];
}

/* The flags column's text (COL_FLAGS holds tt_contact_flags). */
static PyObject *flags_object(double flags)
{
    return flag_words[(unsigned)flags & 3u];
}

typedef enum { CALL_CONTACT, CALL_SINKAGE } call_kind;

/* One element: contact at (sinkage, slip) or the load balance at (load,
 * slip), at slip angle beta [rad]. */
static tt_status evaluate_one(const inputs *in, call_kind kind, double a, double slip, double beta, double *row,
                              tt_error *err)
{
    return tt_contact_row(&in->soil, &in->tyre, &in->model, kind == CALL_SINKAGE, a, slip, beta, row, err);
}

static PyObject *scalar_result(const double *row, tt_status st)
{
    PyObject *d = _PyDict_NewPresized(COL_COUNT + 1);
    for (int k = 0; d && k < COL_COUNT; ++k) {
        PyObject *v = k == COL_FLAGS                         ? (Py_INCREF(flags_object(row[k])), flags_object(row[k]))
                      : k == COL_PASSES || k == COL_EVALS ? PyLong_FromLong((long)row[k])
                                                          : PyFloat_FromDouble(row[k]);
        if (!v || PyDict_SetItem(d, column_keys[k], v) != 0)
            Py_CLEAR(d);
        Py_XDECREF(v);
    }
    if (d && PyDict_SetItem(d, status_key, status_object(st)) != 0)
        Py_CLEAR(d);
    return d;
}

/* The inputs of an array call broadcast together and copied to contiguous
 * doubles (a: the first input, then slip and slip angle), with the
 * broadcast shape. */
typedef struct broadcast {
    double *a, *slip, *beta;
    npy_intp n, dims[NPY_MAXDIMS];
    int nd;
} broadcast;

static int broadcast_inputs(PyObject *a_obj, PyObject *slip_obj, PyObject *beta_obj, const char *a_name,
                            broadcast *b)
{
    PyObject *objs[3] = {a_obj, slip_obj, beta_obj};
    const char *names[3] = {a_name, "slip", "slip_angle"};
    PyArrayObject *x[3] = {NULL, NULL, NULL};
    for (int k = 0; k < 3; ++k) {
        /* numbers only: numpy would read "0.05" and True as doubles */
        PyArrayObject *raw = (PyArrayObject *)PyArray_FROM_O(objs[k]);
        const char kind = raw ? PyArray_DESCR(raw)->kind : 0;
        if (raw && kind != 'i' && kind != 'u' && kind != 'f') {
            Py_DECREF(raw);
            for (int j = 0; j < k; ++j)
                Py_DECREF(x[j]);
            raise_input("%s must be numbers or arrays of numbers, not of kind '%c' (bool, text or objects)",
                        names[k], kind);
            return -1;
        }
        x[k] = raw ? (PyArrayObject *)PyArray_FROMANY((PyObject *)raw, NPY_DOUBLE, 0, 0, NPY_ARRAY_DEFAULT) : NULL;
        Py_XDECREF(raw);
        if (!x[k]) {
            for (int j = 0; j < k; ++j)
                Py_DECREF(x[j]);
            if (PyErr_ExceptionMatches(PyExc_ValueError) || PyErr_ExceptionMatches(PyExc_TypeError)) {
                PyErr_Clear();
                raise_input("%s, slip and slip_angle must be numbers or arrays of numbers", a_name);
            }
            return -1;
        }
    }
    PyArrayMultiIterObject *it = (PyArrayMultiIterObject *)PyArray_MultiIterNew(3, x[0], x[1], x[2]);
    for (int k = 0; k < 3; ++k)
        Py_DECREF(x[k]);
    if (!it) {
        PyErr_Clear();
        raise_input("%s, slip and slip_angle have shapes that do not broadcast together", a_name);
        return -1;
    }
    b->n = it->size;
    b->nd = it->nd;
    memcpy(b->dims, it->dimensions, sizeof(npy_intp) * (size_t)b->nd);
    b->a = native_alloc((size_t)b->n, 3 * sizeof(double), "the broadcast inputs");
    if (!b->a) {
        Py_DECREF(it);
        return -1;
    }
    b->slip = b->a + b->n;
    b->beta = b->slip + b->n;
    for (npy_intp i = 0; i < b->n; ++i) {
        b->a[i] = *(double *)PyArray_MultiIter_DATA(it, 0);
        b->slip[i] = *(double *)PyArray_MultiIter_DATA(it, 1);
        b->beta[i] = *(double *)PyArray_MultiIter_DATA(it, 2);
        PyArray_MultiIter_NEXT(it);
    }
    Py_DECREF(it);
    return 0;
}

/* The result's columns, to be filled in place: rows of one block (one
 * allocation, which malloc keeps for the next call instead of handing
 * fresh pages back to the system each time; 0-d inputs: arrays of their
 * own, as a row would be a numpy scalar). */
static int make_columns(const broadcast *b, PyArrayObject **cols, double **data)
{
    npy_intp block_dims[NPY_MAXDIMS + 1];
    block_dims[0] = COL_COUNT;
    memcpy(block_dims + 1, b->dims, sizeof(npy_intp) * (size_t)b->nd);
    PyArrayObject *block = (PyArrayObject *)PyArray_SimpleNew(b->nd + 1, block_dims, NPY_DOUBLE);
    int ok = block != NULL;
    for (int k = 0; ok && k < COL_COUNT; ++k) {
        cols[k] = b->nd ? (PyArrayObject *)PySequence_GetItem((PyObject *)block, k)
                        : (PyArrayObject *)PyArray_SimpleNew(0, b->dims, NPY_DOUBLE);
        ok = cols[k] != NULL;
        if (ok)
            data[k] = PyArray_DATA(cols[k]);
    }
    Py_XDECREF(block); /* the views keep it */
    return ok ? 0 : -1;
}

/* The columns and the status array as the result dict (a new reference, or NULL). */
static PyObject *result_dict(PyArrayObject **cols, const tt_status *st, const broadcast *b)
{
    PyObject *result = _PyDict_NewPresized(COL_COUNT + 1);
    for (int k = 0; result && k < COL_FLAGS; ++k)
        if (PyDict_SetItem(result, column_keys[k], (PyObject *)cols[k]) != 0)
            Py_CLEAR(result);
    PyArrayObject *flags = result ? (PyArrayObject *)PyArray_SimpleNew(b->nd, b->dims, NPY_OBJECT) : NULL;
    if (flags) {
        PyObject **dst = PyArray_DATA(flags);
        const double *bits = PyArray_DATA(cols[COL_FLAGS]);
        for (npy_intp i = 0; i < b->n; ++i) {
            dst[i] = flags_object(bits[i]);
            Py_INCREF(dst[i]);
        }
    }
    if (result && (!flags || PyDict_SetItem(result, column_keys[COL_FLAGS], (PyObject *)flags) != 0))
        Py_CLEAR(result);
    Py_XDECREF(flags);
    PyArrayObject *status = result ? (PyArrayObject *)PyArray_SimpleNew(b->nd, b->dims, NPY_OBJECT) : NULL;
    if (status) {
        PyObject **dst = PyArray_DATA(status);
        for (npy_intp i = 0; i < b->n; ++i) {
            dst[i] = status_object(st[i]);
            Py_INCREF(dst[i]);
        }
    }
    if (result && (!status || PyDict_SetItem(result, status_key, (PyObject *)status) != 0))
        Py_CLEAR(result);
    Py_XDECREF(status);
    return result;
}

static int is_number(PyObject *o)
{
    return (PyFloat_Check(o) || PyLong_Check(o)) && !PyBool_Check(o);
}

/* The shared body of contact() and sinkage(): a scalar call returns floats;
 * arrays broadcast, and the loop runs without the GIL; the first input
 * error raises with its index. */
static PyObject *evaluate_many(PyObject *args, call_kind kind)
{
    PyObject *t, *y, *m, *a_obj, *slip_obj, *beta_obj = NULL; /* slip angle [rad] */
    if (!PyArg_ParseTuple(args, "OOOOO|O", &t, &y, &m, &a_obj, &slip_obj, &beta_obj))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    PyObject *zero = beta_obj ? NULL : PyFloat_FromDouble(0.0);
    if (!beta_obj && !(beta_obj = zero))
        return NULL;
    const char *a_name = kind == CALL_CONTACT ? "sinkage" : "load";
    double row[COL_COUNT];
    tt_error err;
    if (is_number(a_obj) && is_number(slip_obj) && is_number(beta_obj)) {
        const double a = PyFloat_AsDouble(a_obj), slip = PyFloat_AsDouble(slip_obj), beta = PyFloat_AsDouble(beta_obj);
        Py_XDECREF(zero);
        if (PyErr_Occurred()) {
            PyErr_Clear();
            return raise_input("%s, slip and slip_angle must each fit a double (at most about 1.8e308)", a_name);
        }
        const tt_status st = evaluate_one(&in, kind, a, slip, beta, row, &err);
        if (st < 0)
            return raise_input("%s = %g, slip = %g, slip angle = %g rad: %s", a_name, a, slip, beta, err.message);
        return scalar_result(row, st);
    }
    broadcast b;
    const int bad = broadcast_inputs(a_obj, slip_obj, beta_obj, a_name, &b);
    Py_XDECREF(zero);
    if (bad)
        return NULL;
    PyArrayObject *cols[COL_COUNT] = {NULL};
    double *col_data[COL_COUNT];
    tt_status *st = native_alloc((size_t)b.n, sizeof(tt_status), "the statuses");
    PyObject *result = NULL;
    if (!st || make_columns(&b, cols, col_data) != 0) {
        if (!PyErr_Occurred())
            PyErr_NoMemory();
        goto done;
    }
    npy_intp failed = -1;
    Py_BEGIN_ALLOW_THREADS
    for (npy_intp i = 0; i < b.n; ++i) {
        st[i] = evaluate_one(&in, kind, b.a[i], b.slip[i], b.beta[i], row, &err);
        if (st[i] < 0) {
            failed = i;
            break;
        }
        for (int k = 0; k < COL_COUNT; ++k)
            col_data[k][i] = row[k];
    }
    Py_END_ALLOW_THREADS
    if (failed >= 0)
        raise_input("element %zd (%s = %g, slip = %g, slip angle = %g rad): %s", (Py_ssize_t)failed, a_name,
                    b.a[failed], b.slip[failed], b.beta[failed], err.message);
    else
        result = result_dict(cols, st, &b);
done:
    for (int k = 0; k < COL_COUNT; ++k)
        Py_XDECREF(cols[k]);
    free(b.a);
    free(st);
    return result;
}

PyObject *contact(PyObject *self, PyObject *args)
{
    (void)self;
    return evaluate_many(args, CALL_CONTACT);
}

PyObject *sinkage(PyObject *self, PyObject *args)
{
    (void)self;
    return evaluate_many(args, CALL_SINKAGE);
}

/* distribution(terrain, tyre, model, sinkage, slip, points) -> (columns, forces) */
PyObject *distribution(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m;
    double z0, slip;
    Py_ssize_t points;
    if (!PyArg_ParseTuple(args, "OOOddn", &t, &y, &m, &z0, &slip, &points))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    if (points < 2 || points > 1000000)
        return raise_input("points = %zd is outside [2, 1000000]", points);
    tt_stress_sample *samples = native_alloc((size_t)points, sizeof *samples, "the distribution's samples");
    if (!samples)
        return NULL;
    tt_contact c;
    tt_error err;
    tt_status st;
    Py_BEGIN_ALLOW_THREADS
    st = tt_contact_distribution(&in.soil, &in.tyre, &in.model, z0, slip, (size_t)points, samples, &c, &err);
    Py_END_ALLOW_THREADS
    if (st < 0) {
        free(samples);
        return raise_input("sinkage = %g, slip = %g: %s", z0, slip, err.message);
    }
    static const char *const names[] = {"theta_deg", "radius_m", "depth_m", "pressure_Pa", "shear_Pa",
                                        "lug_pressure_Pa", "lug_shear_Pa"};
    PyObject *cols = PyDict_New();
    npy_intp dims[1] = {points};
    for (int k = 0; cols && k < 7; ++k) {
        PyArrayObject *col = (PyArrayObject *)PyArray_SimpleNew(1, dims, NPY_DOUBLE);
        if (!col) {
            Py_CLEAR(cols);
            break;
        }
        double *d = PyArray_DATA(col);
        for (Py_ssize_t i = 0; i < points; ++i) {
            const tt_stress_sample *q = &samples[i];
            const double v[7] = {q->theta * DEG, q->radius, q->depth, q->pressure, q->shear, q->lug_pressure,
                                 q->lug_shear};
            d[i] = v[k];
        }
        if (PyDict_SetItemString(cols, names[k], (PyObject *)col) != 0)
            Py_CLEAR(cols);
        Py_DECREF(col);
    }
    free(samples);
    if (!cols)
        return NULL;
    double row[COL_COUNT];
    tt_contact_row_values(&c, c.W, slip, 0.0, z0, 1, c.W, in.tyre.radius, row);
    PyObject *forces = scalar_result(row, st);
    if (!forces) {
        Py_DECREF(cols);
        return NULL;
    }
    return Py_BuildValue("NN", cols, forces);
}

/* _c_loop_seconds(terrain, tyre, model, sinkage, slip, n): wall time of n
 * contact evaluations in a plain C loop, the benchmark's reference for the
 * Python calls' overhead. */
PyObject *c_loop_seconds(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m;
    double z0, slip;
    Py_ssize_t n;
    if (!PyArg_ParseTuple(args, "OOOddn", &t, &y, &m, &z0, &slip, &n))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    struct timespec a, b;
    double sink = 0.0;
    Py_BEGIN_ALLOW_THREADS
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (Py_ssize_t i = 0; i < n; ++i) {
        tt_contact c;
        if (tt_contact_eval(&in.soil, &in.tyre, &in.model, z0, slip, &c, NULL) >= 0)
            sink += c.W;
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    Py_END_ALLOW_THREADS
    (void)sink;
    return PyFloat_FromDouble((double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec));
}

/* gradeability(terrain, tyre, model, weight, slip_max) -> dict */
PyObject *gradeability(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m;
    double weight, slip_max;
    if (!PyArg_ParseTuple(args, "OOOdd", &t, &y, &m, &weight, &slip_max))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    tt_gradeability g;
    tt_error err;
    tt_status st;
    Py_BEGIN_ALLOW_THREADS
    st = tt_gradeability_solve(&in.soil, &in.tyre, &in.model, weight, slip_max, &g, &err);
    Py_END_ALLOW_THREADS
    if (st < 0)
        return raise_input("gradeability: %s", err.message);
    return Py_BuildValue("{s:s,s:d,s:d,s:d,s:d,s:d,s:d,s:d,s:d,s:i}", "status", st == TT_OK ? "ok" : "immobilised",
                         "slope_deg", g.slope * DEG, "grade_pct", 100.0 * tan(g.slope), "slip", g.slip,
                         "normal_load_N", g.normal_load, "DP_N", g.pull, "z0_m", g.sinkage.z0, "level_DP_N",
                         g.level_pull, "level_slip", g.level_slip, "evaluations", g.evaluations);
}

/* max_drawbar_pull(terrain, tyre, model, load, slip_max) -> dict */
PyObject *max_drawbar_pull(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m;
    double load, slip_max;
    if (!PyArg_ParseTuple(args, "OOOdd", &t, &y, &m, &load, &slip_max))
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    double pull = 0.0, slip = 0.0;
    tt_sinkage s = {0};
    int evaluations = 0;
    tt_error err;
    tt_status st;
    Py_BEGIN_ALLOW_THREADS
    st = tt_max_drawbar_pull(&in.soil, &in.tyre, &in.model, load, slip_max, &pull, &slip, &s, &evaluations, &err);
    Py_END_ALLOW_THREADS
    if (st < 0)
        return raise_input("max_drawbar_pull: %s", err.message);
    return Py_BuildValue("{s:s,s:d,s:d,s:d,s:i}", "status", st == TT_OK ? "ok" : "immobilised", "DP_N", pull, "slip",
                         slip, "z0_m", s.z0, "evaluations", evaluations);
}
