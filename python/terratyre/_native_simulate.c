/* The quarter car: a scenario run to its time series, and QuarterCar,
 * stepped from Python for co-simulation. */
#include "_native_simulate.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "terratyre/scenario.h"

#include "_native_single_track.h"


#define SIM_COLUMNS TT_QC_COLUMNS

typedef struct sim_rows {
    const tt_quarter_car *qc;
    native_rows rows;
    tt_status failed;
    tt_error err;
} sim_rows;

static int add_sim_row(sim_rows *r, const tt_qc_state *s)
{
    double v[SIM_COLUMNS];
    r->failed = tt_qc_row_values(r->qc, s, v, &r->err);
    if (r->failed != TT_OK)
        return 1;
    if (native_rows_add(&r->rows, v) != 0) {
        r->failed = TT_ERR_CAPACITY;
        snprintf(r->err.message, sizeof r->err.message, "out of memory for the rows");
        return 1;
    }
    return 0;
}

static int on_sim_row(void *ctx, const tt_qc_state *row)
{
    return add_sim_row(ctx, row);
}

/* A scenario from its text (empty: the built-in default), validated; -1
 * with InputError raised.  sc is safe to pass to tt_scenario_free either way. */
static int read_scenario(const char *text, const char *name, const char *base_dir, tt_scenario *sc)
{
    tt_error err;
    tt_status st = text[0] ? tt_scenario_parse(text, name, base_dir, sc, &err) : tt_scenario_default(sc, &err);
    if (st == TT_OK)
        st = tt_scenario_validate(sc, &err);
    if (st != TT_OK) {
        raise_input("%s", err.message);
        return -1;
    }
    return 0;
}

/* check_scenario(text, name, base_dir) -> None: the scenario read and
 * validated as `terratyre check` does (InputError at file:line). */
PyObject *check_scenario(PyObject *self, PyObject *args)
{
    (void)self;
    const char *text, *name, *base_dir;
    if (!PyArg_ParseTuple(args, "ssz", &text, &name, &base_dir))
        return NULL;
    tt_scenario sc;
    const int bad = read_scenario(text, name, base_dir, &sc);
    tt_scenario_free(&sc);
    if (bad)
        return NULL;
    Py_RETURN_NONE;
}

/* simulate(text, name, base_dir) -> (columns, status, message, evaluations):
 * the scenario (empty text: the built-in default) run to its end time. */
PyObject *simulate(PyObject *self, PyObject *args)
{
    (void)self;
    const char *text, *name, *base_dir;
    if (!PyArg_ParseTuple(args, "ssz", &text, &name, &base_dir))
        return NULL;
    tt_scenario sc;
    if (read_scenario(text, name, base_dir, &sc) != 0) {
        tt_scenario_free(&sc);
        return NULL;
    }
    if (sc.has_single_track)
        return simulate_single_track(&sc);
    tt_error err;
    tt_status st;
    tt_quarter_car qc;
    tt_scenario_quarter_car(&sc, &qc);
    tt_qc_state state;
    tt_qc_init(&state, sc.speed0, sc.omega0);
    sim_rows rows = {&qc, {SIM_COLUMNS, NULL, 0, 0}, TT_OK, {""}};
    const tt_qc_integrator integrator = {sc.adaptive, sc.step, sc.rtol, sc.atol};
    double h = sc.step;
    Py_BEGIN_ALLOW_THREADS
    st = add_sim_row(&rows, &state) ? rows.failed
                                    : tt_qc_run_rows(&qc, &state, sc.end_time, sc.output_interval, &integrator, &h,
                                                     on_sim_row, &rows, &err);
    if (rows.failed != TT_OK) {
        st = rows.failed;
        err = rows.err;
    } else if (st == TT_IMMOBILISED || st == TT_NOT_CONVERGED) {
        add_sim_row(&rows, &state);
    }
    Py_END_ALLOW_THREADS
    tt_scenario_free(&sc);
    if (st < 0) {
        free(rows.rows.data);
        raise_model(err.message);
        return NULL;
    }
    PyObject *cols = native_rows_columns(&rows.rows, tt_qc_column_names());
    if (!cols)
        return NULL;
    const char *word = st == TT_OK ? "ok" : st == TT_IMMOBILISED ? "immobilised" : "not-converged";
    return Py_BuildValue("NsNL", cols, word, native_text(st == TT_OK ? "end time reached" : err.message),
                         (long long)state.evaluations);
}

/* QuarterCar(text, name, base_dir): the scenario's quarter car, advanced
 * step by step for co-simulation.  step(dt) integrates with the scenario's
 * integrator; set_torque(T) replaces the torque input by a constant T.
 *
 * An object is either initialised whole (ready) or refuses every call: a
 * QuarterCar made by __new__ alone, a subclass that skips __init__, or one
 * whose __init__ failed.  Each object serialises its own calls with a lock
 * of its own (step releases the GIL while it integrates): two threads
 * stepping one car take turns, and an __init__ waits for a step to end. */
typedef struct {
    PyObject_HEAD
    PyThread_type_lock lock;
    int ready;
    tt_scenario sc;
    tt_quarter_car qc;
    tt_qc_state state;
    tt_qc_integrator integrator;
    double h;
    int ended; /* an immobilised or failed run does not step on */
} qc_object;

static PyObject *qc_new(PyTypeObject *type, PyObject *args, PyObject *kwargs)
{
    qc_object *self = (qc_object *)PyType_GenericNew(type, args, kwargs); /* zeroed: not ready */
    if (self && !(self->lock = PyThread_allocate_lock())) {
        Py_DECREF(self);
        return PyErr_NoMemory();
    }
    return (PyObject *)self;
}

static void qc_dealloc(qc_object *self)
{
    tt_scenario_free(&self->sc);
    if (self->lock)
        PyThread_free_lock(self->lock);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

/* Takes the object's lock (waiting without the GIL) and checks it is
 * initialised; 0, or -1 with the error set and the lock not held. */
static int qc_enter(qc_object *self, int need_ready)
{
    if (!self->lock) {
        PyErr_SetString(PyExc_TypeError, "QuarterCar was not created by its type");
        return -1;
    }
    if (!PyThread_acquire_lock(self->lock, NOWAIT_LOCK)) {
        Py_BEGIN_ALLOW_THREADS
        PyThread_acquire_lock(self->lock, WAIT_LOCK);
        Py_END_ALLOW_THREADS
    }
    if (need_ready && !self->ready) {
        PyThread_release_lock(self->lock);
        raise_input("this QuarterCar is not initialised (its __init__ did not run or failed): "
                    "make one with terratyre.QuarterCar(scenario)");
        return -1;
    }
    return 0;
}

static void qc_leave(qc_object *self)
{
    PyThread_release_lock(self->lock);
}

static int qc_init(qc_object *self, PyObject *args, PyObject *kwargs)
{
    (void)kwargs;
    const char *text, *name, *base_dir;
    if (!PyArg_ParseTuple(args, "ssz", &text, &name, &base_dir) || qc_enter(self, 0) != 0)
        return -1;
    /* the old car goes whatever happens: a failed __init__ leaves none */
    self->ready = 0;
    tt_scenario_free(&self->sc);
    memset(&self->sc, 0, sizeof self->sc);
    int bad = read_scenario(text, name, base_dir, &self->sc) != 0; /* sc stays safe to free */
    if (!bad && self->sc.has_single_track) {
        raise_input("%s has a [single_track] section: QuarterCar steps the quarter car; terratyre.simulate runs "
                    "the single-track vehicle", name);
        bad = 1;
    }
    if (!bad) {
        tt_scenario_quarter_car(&self->sc, &self->qc);
        tt_qc_init(&self->state, self->sc.speed0, self->sc.omega0);
        self->integrator = (tt_qc_integrator){self->sc.adaptive, self->sc.step, self->sc.rtol, self->sc.atol};
        self->h = self->sc.step;
        self->ended = 0;
        self->ready = 1;
    }
    qc_leave(self);
    return bad ? -1 : 0;
}

static PyObject *qc_outputs(qc_object *self, PyObject *noargs)
{
    (void)noargs;
    if (qc_enter(self, 1) != 0)
        return NULL;
    sim_rows rows = {&self->qc, {SIM_COLUMNS, NULL, 0, 0}, TT_OK, {""}};
    const int failed = add_sim_row(&rows, &self->state);
    qc_leave(self);
    if (failed) {
        free(rows.rows.data);
        raise_model(rows.err.message);
        return NULL;
    }
    PyObject *d = PyDict_New();
    for (int k = 0; d && k < SIM_COLUMNS; ++k) {
        PyObject *v = PyFloat_FromDouble(rows.rows.data[k]);
        if (!v || PyDict_SetItemString(d, tt_qc_column_names()[k], v) != 0)
            Py_CLEAR(d);
        Py_XDECREF(v);
    }
    free(rows.rows.data);
    return d;
}

static PyObject *qc_step(qc_object *self, PyObject *args)
{
    double dt;
    if (!PyArg_ParseTuple(args, "d", &dt))
        return NULL;
    if (!(dt > 0.0) || !isfinite(dt) || dt > 1e6)
        return raise_input("dt = %g s must be in (0, 1e6]", dt);
    if (qc_enter(self, 1) != 0)
        return NULL;
    if (self->ended) {
        const double t = self->state.t;
        qc_leave(self);
        return raise_input("the run has ended (immobilised or failed) at t = %g s", t);
    }
    tt_error err;
    tt_status st;
    const double t_end = self->state.t + dt;
    Py_BEGIN_ALLOW_THREADS
    st = tt_qc_run(&self->qc, &self->state, t_end, &self->integrator, &self->h, &err);
    Py_END_ALLOW_THREADS
    self->ended = st < 0 || st == TT_IMMOBILISED;
    qc_leave(self);
    if (st < 0) {
        raise_model(err.message);
        return NULL;
    }
    return Py_BuildValue("sN", st == TT_OK ? "ok" : st == TT_IMMOBILISED ? "immobilised" : "not-converged",
                         native_text(st == TT_OK ? "" : err.message));
}

static PyObject *qc_set_torque(qc_object *self, PyObject *args)
{
    double torque;
    if (!PyArg_ParseTuple(args, "d", &torque))
        return NULL;
    if (!isfinite(torque) || fabs(torque) > 1e9)
        return raise_input("torque = %g N m must be finite, |T| <= 1e9", torque);
    if (qc_enter(self, 1) != 0)
        return NULL;
    self->qc.torque = (tt_torque_input){.kind = TT_TORQUE_CONSTANT, .value = torque};
    qc_leave(self);
    Py_RETURN_NONE;
}

static PyObject *qc_time(qc_object *self, void *closure)
{
    (void)closure;
    if (qc_enter(self, 1) != 0)
        return NULL;
    const double t = self->state.t;
    qc_leave(self);
    return PyFloat_FromDouble(t);
}

static PyMethodDef qc_methods[] = {
    {"step", (PyCFunction)qc_step, METH_VARARGS, "step(dt) -> (status, message): advance dt seconds"},
    {"outputs", (PyCFunction)qc_outputs, METH_NOARGS, "outputs() -> the simulate columns at the current state"},
    {"set_torque", (PyCFunction)qc_set_torque, METH_VARARGS, "set_torque(T): a constant drive torque [N m] from now"},
    {NULL, NULL, 0, NULL},
};

static PyGetSetDef qc_getset[] = {
    {"t", (getter)qc_time, NULL, "time [s]", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyTypeObject qc_type = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "terratyre._native.QuarterCar",
    .tp_basicsize = sizeof(qc_object),
    .tp_dealloc = (destructor)qc_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE,
    .tp_doc = "QuarterCar(text, name, base_dir): a scenario's quarter car, stepped for co-simulation",
    .tp_methods = qc_methods,
    .tp_getset = qc_getset,
    .tp_init = (initproc)qc_init,
    .tp_new = qc_new,
};

PyTypeObject *native_quarter_car_type(void)
{
    return PyType_Ready(&qc_type) < 0 ? NULL : &qc_type;
}
