/* Calibration: the package's row table to tt_fit rows, the fit with its
 * starts, bootstrap and cross-validation, and the result as a dict. */
#include "_native_fit.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


/* The columns of fit()'s row table, in order (terratyre/__init__.py). */
enum { FIT_KIND, FIT_GROUP, FIT_SLIP, FIT_LOAD, FIT_SINKAGE, FIT_WIDTH, FIT_UNLOAD, FIT_NORMAL, FIT_DISP,
       FIT_SLIP_ANGLE, FIT_TRAVEL_SPEED, FIT_RIM_SPEED, FIT_MEASURED,
       FIT_SIGMA = FIT_MEASURED + TT_TARGET_COUNT, FIT_COLUMNS = FIT_SIGMA + TT_TARGET_COUNT };

static PyObject *doubles(const double *v, npy_intp n, npy_intp m)
{
    npy_intp dims[2] = {n, m};
    PyObject *a = PyArray_SimpleNew(m ? 2 : 1, dims, NPY_DOUBLE);
    if (a)
        memcpy(PyArray_DATA((PyArrayObject *)a), v, sizeof(double) * (size_t)n * (size_t)(m ? m : 1));
    return a;
}

static PyObject *target_dict(const double *v, const int *used)
{
    PyObject *d = PyDict_New();
    for (int t = 0; d && t < TT_TARGET_COUNT; ++t)
        if (!used || used[t]) {
            PyObject *x = PyFloat_FromDouble(v[t]);
            PyDict_SetItemString(d, tt_fit_target_name((tt_fit_target)t), x);
            Py_XDECREF(x);
        }
    return d;
}

/* Rows from the (n, FIT_COLUMNS) table; -1 with the error set. */
static int fit_rows_of(PyObject *table, tt_fit_row **rows, size_t *count)
{
    PyArrayObject *a = (PyArrayObject *)PyArray_FROMANY(table, NPY_DOUBLE, 2, 2, NPY_ARRAY_CARRAY_RO);
    if (!a)
        return -1;
    if (PyArray_DIM(a, 1) != FIT_COLUMNS || PyArray_DIM(a, 0) < 1) {
        Py_DECREF(a);
        raise_input("the row table must have %d columns and at least one row", FIT_COLUMNS);
        return -1;
    }
    const npy_intp n = PyArray_DIM(a, 0);
    const double *v = PyArray_DATA(a);
    *rows = native_alloc((size_t)n, sizeof **rows, "the fit's rows");
    if (!*rows) {
        Py_DECREF(a);
        return -1;
    }
    for (npy_intp i = 0; i < n; ++i) {
        const double *r = v + i * FIT_COLUMNS;
        tt_fit_row *row = &(*rows)[i];
        if (!(r[FIT_KIND] >= 0 && r[FIT_KIND] < TT_FIT_KIND_COUNT) || !(r[FIT_GROUP] >= 0 && r[FIT_GROUP] < 1e9)) {
            Py_DECREF(a);
            free(*rows);
            raise_input("row %zd: kind %g and group %g are not valid", (Py_ssize_t)i, r[FIT_KIND], r[FIT_GROUP]);
            return -1;
        }
        *row = tt_fit_row_empty((tt_fit_kind)(int)r[FIT_KIND]);
        row->group = (int)r[FIT_GROUP];
        row->line = (int)i + 1;
        row->slip = r[FIT_SLIP];
        row->load = r[FIT_LOAD];
        row->sinkage = r[FIT_SINKAGE];
        row->width = r[FIT_WIDTH];
        row->unload_from = r[FIT_UNLOAD];
        row->normal = r[FIT_NORMAL];
        row->displacement = r[FIT_DISP];
        /* the slip angle in degrees as in the data (NaN: none); with both
         * speeds, the wheel-frame slip from them, as the CLI forms it */
        if (!isnan(r[FIT_SLIP_ANGLE])) {
            row->slip_angle = tt_fit_slip_angle_rad(r[FIT_SLIP_ANGLE]);
            if (isfinite(r[FIT_TRAVEL_SPEED]) && isfinite(r[FIT_RIM_SPEED])) {
                if (!(r[FIT_TRAVEL_SPEED] > 0.0) || !(r[FIT_RIM_SPEED] >= 0.0)) {
                    Py_DECREF(a);
                    free(*rows);
                    raise_input("row %zd: travel speed %g m/s and rim speed %g m/s: the travel speed must be "
                                "positive and the rim speed >= 0", (Py_ssize_t)i, r[FIT_TRAVEL_SPEED],
                                r[FIT_RIM_SPEED]);
                    return -1;
                }
                row->slip = tt_fit_wheel_frame_slip(r[FIT_TRAVEL_SPEED], r[FIT_RIM_SPEED], row->slip_angle);
            }
        }
        for (int t = 0; t < TT_TARGET_COUNT; ++t) {
            row->measured[t] = r[FIT_MEASURED + t];
            row->sigma[t] = r[FIT_SIGMA + t];
        }
    }
    *count = (size_t)n;
    Py_DECREF(a);
    return 0;
}

/* The fit's result as the dict FitResult reads: pred holds the fit's
 * predictions and (cross_validate) the left-out ones after them. */
static PyObject *fit_result_dict(const tt_fit_problem *p, const tt_fit_result *r, const double *pred,
                                 const double *boot, int bootstrap, int cross_validate, const double *cv_rmse,
                                 int unpredicted)
{
    const int n = p->param_count;
    PyObject *out = Py_BuildValue(
        "{s:N,s:N,s:N,s:N,s:d,s:d,s:i,s:i,s:N,s:d,s:i,s:l,s:i,s:i,s:O,s:N,s:N}", "values", doubles(r->value, n, 0),
        "std_errors", doubles(r->std_error, n, 0), "covariance", doubles(r->covariance, n, n), "correlation",
        doubles(r->correlation, n, n), "chi2", r->chi2, "cost", r->cost, "dof", r->dof, "residual_count",
        r->residual_count, "rmse", target_dict(r->rmse, r->target_rows), "condition", r->condition, "iterations",
        r->iterations, "evaluations", r->evaluations, "starts_run", r->starts_run, "starts_agreeing",
        r->starts_agreeing, "converged", r->converged ? Py_True : Py_False, "message", native_text(r->message), "predictions",
        doubles(pred, (npy_intp)p->row_count, TT_TARGET_COUNT));
    if (out && bootstrap > 0) {
        PyObject *b = doubles(boot, n, 0);
        PyDict_SetItemString(out, "bootstrap_std", b);
        Py_XDECREF(b);
    }
    if (out && cross_validate) {
        PyObject *c = doubles(pred + p->row_count * TT_TARGET_COUNT, (npy_intp)p->row_count, TT_TARGET_COUNT);
        PyObject *cr = target_dict(cv_rmse, r->target_rows), *u = PyLong_FromLong(unpredicted);
        PyDict_SetItemString(out, "cv_predictions", c);
        PyDict_SetItemString(out, "cv_rmse", cr);
        PyDict_SetItemString(out, "cv_unpredicted", u);
        Py_XDECREF(c);
        Py_XDECREF(cr);
        Py_XDECREF(u);
    }
    return out;
}

/* fit_columns() -> [(key, aliases), ...]: the data columns fit reads and
 * the header names a file may give each (TT_FIT_COLUMN_LIST). */
PyObject *fit_columns(PyObject *self, PyObject *noargs)
{
    (void)self, (void)noargs;
    size_t n;
    const tt_fit_column *c = tt_fit_columns(&n);
    PyObject *out = PyList_New((Py_ssize_t)n);
    for (size_t i = 0; out && i < n; ++i) {
        PyObject *item = Py_BuildValue("(ss)", c[i].key, c[i].aliases);
        if (!item) {
            Py_CLEAR(out);
            break;
        }
        PyList_SET_ITEM(out, (Py_ssize_t)i, item);
    }
    return out;
}

/* The warnings and how each target's sigma was set, into the result. */
static int add_quality(PyObject *out, const tt_fit_problem *p, const tt_fit_result *r,
                       char origin[TT_TARGET_COUNT][96])
{
    char text[4096];
    const int lines = tt_fit_warnings_text(p, r, text, sizeof text);
    PyObject *warnings = PyList_New(0), *origins = PyDict_New();
    int bad = !warnings || !origins;
    char *line = text;
    for (int k = 0; !bad && k < lines; ++k) {
        char *end = strchr(line, '\n');
        if (end)
            *end = '\0';
        PyObject *s = native_text(line);
        bad = !s || PyList_Append(warnings, s) != 0;
        Py_XDECREF(s);
        line = end ? end + 1 : line + strlen(line);
    }
    for (int t = 0; !bad && t < TT_TARGET_COUNT; ++t)
        if (origin[t][0]) {
            PyObject *s = native_text(origin[t]);
            bad = !s || PyDict_SetItemString(origins, tt_fit_target_name((tt_fit_target)t), s) != 0;
            Py_XDECREF(s);
        }
    bad = bad || PyDict_SetItemString(out, "warnings", warnings) != 0 ||
          PyDict_SetItemString(out, "sigma_origin", origins) != 0;
    Py_XDECREF(warnings);
    Py_XDECREF(origins);
    return bad ? -1 : 0;
}

/* The sigma argument: a value per target; -1 with an error set. */
static int asked_sigmas(PyObject *list, double asked[TT_TARGET_COUNT])
{
    if (!PyList_Check(list) || PyList_Size(list) != TT_TARGET_COUNT) {
        raise_input("sigma must list %d values, one per target", TT_TARGET_COUNT);
        return -1;
    }
    for (int k = 0; k < TT_TARGET_COUNT; ++k)
        if (to_double(PyList_GetItem(list, k), "sigma", &asked[k]) != 0)
            return -1;
    return 0;
}

/* The rows' missing sigmas by the CLI's rule; -1 with InputError (rows freed). */
static int fill_sigmas(tt_fit_row *rows, size_t count, const double *asked, char origin[TT_TARGET_COUNT][96])
{
    int groups = 0;
    for (size_t i = 0; i < count; ++i)
        groups = rows[i].group >= groups ? rows[i].group + 1 : groups;
    tt_error err;
    if (tt_fit_fill_sigmas(rows, count, groups, asked, origin, &err) == TT_OK)
        return 0;
    free(rows);
    raise_input("%s", err.message);
    return -1;
}

/* fit(terrain, tyre, model, rows, params, loss, loss_scale, starts, seed,
 *     max_iterations, absolute_sigma, bootstrap, cross_validate, sigma) -> dict;
 * sigma lists a value per target (NaN: by the rows' _std, else the rule of
 * tt_fit_fill_sigmas). */
PyObject *fit(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *t, *y, *m, *table, *names, *asked_list;
    const char *loss;
    double loss_scale;
    int starts, max_iterations, absolute_sigma, bootstrap, cross_validate;
    unsigned long long seed;
    if (!PyArg_ParseTuple(args, "OOOOOsdiKiiiiO", &t, &y, &m, &table, &names, &loss, &loss_scale, &starts, &seed,
                          &max_iterations, &absolute_sigma, &bootstrap, &cross_validate, &asked_list))
        return NULL;
    double asked[TT_TARGET_COUNT];
    if (asked_sigmas(asked_list, asked) != 0)
        return NULL;
    inputs in;
    if (unpack_inputs(t, y, m, &in) != 0)
        return NULL;
    tt_fit_problem p = tt_fit_problem_default();
    p.start = in.soil;
    p.tyre = in.tyre;
    p.model = in.model;
    const int loss_id = tt_choice_lookup(tt_choice(TT_CHOICE_FIT_LOSS), loss);
    if (loss_id < 0)
        return raise_input("loss %s is not linear, huber, soft-l1 or cauchy", loss);
    p.loss = (tt_fit_loss)loss_id;
    p.loss_scale = loss_scale;
    p.starts = starts;
    p.seed = seed;
    p.max_iterations = max_iterations;
    p.absolute_sigma = absolute_sigma;
    if (!PyList_Check(names) || PyList_Size(names) < 1 || PyList_Size(names) > TT_FIT_MAX_PARAMS)
        return raise_input("fit must list 1 to %d terrain values", TT_FIT_MAX_PARAMS);
    p.param_count = (int)PyList_Size(names);
    for (int j = 0; j < p.param_count; ++j)
        if (!(p.params[j] = PyUnicode_AsUTF8(PyList_GetItem(names, j))))
            return NULL;
    tt_fit_row *rows;
    if (fit_rows_of(table, &rows, &p.row_count) != 0)
        return NULL;
    p.rows = rows;
    char origin[TT_TARGET_COUNT][96];
    if (fill_sigmas(rows, p.row_count, asked, origin) != 0)
        return NULL;
    tt_fit_result r;
    tt_error err;
    double boot[TT_FIT_MAX_PARAMS], cv_rmse[TT_TARGET_COUNT];
    double *pred = native_alloc(p.row_count, sizeof(double) * TT_TARGET_COUNT * 2, "the fit's predictions");
    int boot_failed = 0, unpredicted = 0;
    tt_status st, st_boot = TT_OK, st_cv = TT_OK;
    if (!pred) {
        free(rows);
        return NULL;
    }
    Py_BEGIN_ALLOW_THREADS
    st = tt_fit_run(&p, &r, &err);
    for (size_t i = 0; st >= 0 && i < p.row_count; ++i)
        if (tt_fit_predict(&p, &r.soil, &rows[i], pred + i * TT_TARGET_COUNT, NULL) != TT_OK)
            for (int k = 0; k < TT_TARGET_COUNT; ++k)
                pred[i * TT_TARGET_COUNT + k] = NAN;
    if (st >= 0 && bootstrap > 0)
        st_boot = tt_fit_bootstrap(&p, &r, bootstrap, boot, &boot_failed, &err);
    if (st >= 0 && st_boot == TT_OK && cross_validate)
        st_cv = tt_fit_cross_validate(&p, &r, pred + p.row_count * TT_TARGET_COUNT, cv_rmse, &unpredicted, &err);
    Py_END_ALLOW_THREADS
    free(rows);
    if (st < 0 || st_boot != TT_OK || st_cv != TT_OK) {
        free(pred);
        (void)(st == TT_ERR_INVALID ? raise_input("%s", err.message) : raise_model(err.message));
        return NULL;
    }
    PyObject *out = fit_result_dict(&p, &r, pred, boot, bootstrap, cross_validate, cv_rmse, unpredicted);
    free(pred);
    if (out && add_quality(out, &p, &r, origin) != 0)
        Py_CLEAR(out);
    return out;
}
