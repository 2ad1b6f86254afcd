/* The quarter car (and the single-track vehicle) run to the end of a
 * scenario, and QuarterCar handles stepped from a MATLAB loop. */
#include "gateway.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* The rows of a run, grown as they come (the library calls back; the
 * callback never raises, it stops the run). */
typedef struct rows {
    int columns;
    double *data;
    size_t count, capacity;
    const tt_quarter_car *qc;
    const tt_st_setup *st;
    tt_status failed;
    tt_error err;
} rows;

static int add_values(rows *r, const double *v)
{
    if (r->count == r->capacity) {
        const size_t capacity = r->capacity ? 2 * r->capacity : 256;
        double *data = realloc(r->data, capacity * (size_t)r->columns * sizeof *data);
        if (!data) {
            r->failed = TT_ERR_CAPACITY;
            snprintf(r->err.message, sizeof r->err.message, "out of memory for %zu rows", capacity);
            return 1;
        }
        r->data = data;
        r->capacity = capacity;
    }
    memcpy(r->data + r->count++ * (size_t)r->columns, v, (size_t)r->columns * sizeof *v);
    return 0;
}

static int on_qc_row(void *ctx, const tt_qc_state *s)
{
    rows *r = ctx;
    double v[TT_QC_COLUMNS];
    r->failed = tt_qc_row_values(r->qc, s, v, &r->err);
    return r->failed != TT_OK || add_values(r, v);
}

static int on_st_row(void *ctx, const tt_st_state *s)
{
    rows *r = ctx;
    tt_st_report o;
    r->failed = tt_st_report_at(r->st, s, &o, &r->err);
    if (r->failed != TT_OK)
        return 1;
    double v[TT_ST_COLUMNS];
    tt_st_row_values(s, &o, v);
    return add_values(r, v);
}

/* A scenario from a file name, scenario text (it has a newline or a '['),
 * or nothing (the built-in default); an error is raised with nothing held. */
static void read_scenario(int nrhs, const mxArray **prhs, tt_scenario *sc)
{
    tt_error err;
    tt_status st;
    if (nrhs == 0) {
        st = tt_scenario_default(sc, &err);
    } else {
        char *text = gw_text(prhs[0], "the scenario (a file name or scenario text)");
        st = strchr(text, '\n') || strchr(text, '[') ? tt_scenario_parse(text, "<scenario text>", "", sc, &err)
                                                     : tt_scenario_load(text, sc, &err);
        mxFree(text);
    }
    if (st == TT_OK && (st = tt_scenario_validate(sc, &err)) != TT_OK)
        tt_scenario_free(sc);
    if (st != TT_OK)
        gw_input_error("%s", err.message);
}

static mxArray *columns_struct(const rows *r, const char *const *names, tt_status st, const char *message,
                               long evaluations)
{
    mxArray *out = mxCreateStructMatrix(1, 1, 0, NULL);
    for (int k = 0; k < r->columns; ++k) {
        mxArray *a = mxCreateDoubleMatrix((mwSize)r->count, 1, mxREAL);
        double *d = mxGetPr(a);
        for (size_t i = 0; i < r->count; ++i)
            d[i] = r->data[i * (size_t)r->columns + (size_t)k];
        mxAddField(out, names[k]);
        mxSetField(out, 0, names[k], a);
    }
    mxAddField(out, "status");
    mxSetField(out, 0, "status", mxCreateString(gw_status_word(st)));
    mxAddField(out, "message");
    mxSetField(out, 0, "message", mxCreateString(message));
    mxAddField(out, "evaluations");
    mxSetField(out, 0, "evaluations", mxCreateDoubleScalar((double)evaluations));
    return out;
}

void gw_simulate(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    if (nrhs > 1)
        gw_input_error("terratyre.simulate takes one scenario (a file name or scenario text), or none");
    tt_scenario sc;
    read_scenario(nrhs, prhs, &sc);
    tt_error err = {""};
    tt_status st;
    long evaluations = 0;
    rows r = {0};
    if (sc.has_single_track) {
        tt_st_setup setup;
        tt_st_state state;
        tt_scenario_single_track(&sc, &setup, &state);
        r.columns = TT_ST_COLUMNS;
        r.st = &setup;
        st = tt_st_run(&setup, &state, sc.end_time, sc.output_interval, sc.rtol, on_st_row, &r, &evaluations, &err);
        if (r.failed == TT_OK && st == TT_IMMOBILISED)
            on_st_row(&r, &state);
    } else {
        tt_quarter_car qc;
        tt_scenario_quarter_car(&sc, &qc);
        tt_qc_state state;
        tt_qc_init(&state, sc.speed0, sc.omega0);
        r.columns = TT_QC_COLUMNS;
        r.qc = &qc;
        const tt_qc_integrator integrator = {sc.adaptive, sc.step, sc.rtol, sc.atol};
        double h = sc.step;
        st = on_qc_row(&r, &state) ? r.failed
                                   : tt_qc_run_rows(&qc, &state, sc.end_time, sc.output_interval, &integrator, &h,
                                                    on_qc_row, &r, &err);
        if (r.failed == TT_OK && (st == TT_IMMOBILISED || st == TT_NOT_CONVERGED))
            on_qc_row(&r, &state);
        evaluations = state.evaluations;
    }
    if (r.failed != TT_OK) {
        st = r.failed;
        err = r.err;
    }
    tt_scenario_free(&sc);
    if (st < 0) {
        free(r.data);
        gw_model_error("%s", err.message);
    }
    mxArray *out = columns_struct(&r, r.columns == TT_QC_COLUMNS ? tt_qc_column_names() : tt_st_column_names(), st,
                                  st == TT_OK ? "end time reached" : err.message, evaluations);
    free(r.data);
    plhs[0] = out;
}

/* --- QuarterCar handles -------------------------------------------------- */

/* The live cars by id: a handle is a number, checked against this list,
 * so a deleted or forged handle is an error, never a stray pointer.  The
 * gateway's only state; the library keeps none. */
typedef struct car {
    struct car *next;
    uint64_t id;
    tt_scenario sc;
    tt_quarter_car qc;
    tt_qc_state state;
    tt_qc_integrator integrator;
    double h;
    int ended;
} car;
static car *cars;
static uint64_t last_id;

void gw_free_cars(void)
{
    while (cars) {
        car *next = cars->next;
        tt_scenario_free(&cars->sc);
        free(cars);
        cars = next;
    }
}

void gw_qc_new(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    (void)nlhs;
    if (nrhs > 1)
        gw_input_error("terratyre.QuarterCar takes one scenario (a file name or scenario text), or none");
    tt_scenario sc;
    read_scenario(nrhs, prhs, &sc);
    if (sc.has_single_track) {
        tt_scenario_free(&sc);
        gw_input_error("the scenario has a [single_track] section: QuarterCar steps the quarter car; "
                       "terratyre.simulate runs the single-track vehicle");
    }
    car *c = calloc(1, sizeof *c);
    if (!c) {
        tt_scenario_free(&sc);
        gw_model_error("out of memory for a QuarterCar");
    }
    c->sc = sc;
    tt_scenario_quarter_car(&c->sc, &c->qc);
    tt_qc_init(&c->state, sc.speed0, sc.omega0);
    c->integrator = (tt_qc_integrator){sc.adaptive, sc.step, sc.rtol, sc.atol};
    c->h = sc.step;
    c->id = ++last_id;
    mexAtExit(gw_free_state);
    c->next = cars;
    cars = c;
    plhs[0] = mxCreateNumericMatrix(1, 1, mxUINT64_CLASS, mxREAL);
    *(uint64_t *)mxGetData(plhs[0]) = c->id;
}

static car **find_car(const mxArray *handle)
{
    if (!handle || !mxIsUint64(handle) || mxGetNumberOfElements(handle) != 1)
        gw_input_error("not a QuarterCar handle");
    const uint64_t id = *(const uint64_t *)mxGetData(handle);
    for (car **c = &cars; *c; c = &(*c)->next)
        if ((*c)->id == id)
            return c;
    gw_input_error("this QuarterCar has been deleted (or its MEX file cleared): make a new one");
    return NULL;
}

static void step(car *c, int nlhs, mxArray **plhs, double dt)
{
    if (!(dt > 0.0 && dt <= 1e6))
        gw_input_error("QuarterCar.step: dt = %g s must be in (0, 1e6]", dt);
    if (c->ended)
        gw_input_error("QuarterCar.step: the run has ended (immobilised or failed) at t = %g s", c->state.t);
    tt_error err = {""};
    const tt_status st = tt_qc_run(&c->qc, &c->state, c->state.t + dt, &c->integrator, &c->h, &err);
    c->ended = st < 0 || st == TT_IMMOBILISED;
    if (st < 0)
        gw_model_error("QuarterCar.step: %s", err.message);
    plhs[0] = mxCreateString(gw_status_word(st));
    if (nlhs > 1)
        plhs[1] = mxCreateString(st == TT_OK ? "" : err.message);
}

static void outputs(const car *c, mxArray **plhs)
{
    double v[TT_QC_COLUMNS];
    tt_error err;
    if (tt_qc_row_values(&c->qc, &c->state, v, &err) != TT_OK)
        gw_model_error("QuarterCar.outputs: %s", err.message);
    const char *const *names = tt_qc_column_names();
    mxArray *out = mxCreateStructMatrix(1, 1, TT_QC_COLUMNS, (const char **)names);
    for (int k = 0; k < TT_QC_COLUMNS; ++k)
        mxSetFieldByNumber(out, 0, k, mxCreateDoubleScalar(v[k]));
    plhs[0] = out;
}

void gw_qc_call(const char *what, int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs)
{
    car **slot = find_car(nrhs > 0 ? prhs[0] : NULL), *c = *slot;
    if (strcmp(what, "delete") == 0) {
        *slot = c->next;
        tt_scenario_free(&c->sc);
        free(c);
    } else if (strcmp(what, "step") == 0) {
        step(c, nlhs, plhs, gw_scalar(nrhs > 1 ? prhs[1] : NULL, "dt [s]"));
    } else if (strcmp(what, "outputs") == 0) {
        outputs(c, plhs);
    } else if (strcmp(what, "set_torque") == 0) {
        const double torque = gw_scalar(nrhs > 1 ? prhs[1] : NULL, "torque [N m]");
        if (fabs(torque) > 1e9)
            gw_input_error("QuarterCar.setTorque: torque = %g N m must be within +-1e9", torque);
        c->qc.torque = (tt_torque_input){.kind = TT_TORQUE_CONSTANT, .value = torque};
    } else if (strcmp(what, "time") == 0) {
        plhs[0] = mxCreateDoubleScalar(c->state.t);
    } else {
        gw_input_error("terratyre_mex: unknown QuarterCar call '%s'", what);
    }
}
