/* The single-track vehicle over time for terratyre.simulate: the same
 * scenario reading, state and integration as `terratyre simulate`. */
#include "_native_single_track.h"

#include <stdio.h>
#include <stdlib.h>

typedef struct st_rows {
    const tt_st_setup *setup;
    native_rows rows;
    tt_status failed;
    tt_error err;
} st_rows;

static int add_row(void *ctx, const tt_st_state *s)
{
    st_rows *r = ctx;
    tt_st_report o;
    r->failed = tt_st_report_at(r->setup, s, &o, &r->err);
    if (r->failed != TT_OK)
        return 1;
    double v[TT_ST_COLUMNS];
    tt_st_row_values(s, &o, v);
    if (native_rows_add(&r->rows, v) != 0) {
        r->failed = TT_ERR_CAPACITY;
        snprintf(r->err.message, sizeof r->err.message, "out of memory for the rows");
        return 1;
    }
    return 0;
}

PyObject *simulate_single_track(tt_scenario *sc)
{
    tt_st_setup setup;
    tt_st_state state;
    tt_scenario_single_track(sc, &setup, &state);
    st_rows rows = {&setup, {TT_ST_COLUMNS, NULL, 0, 0}, TT_OK, {""}};
    tt_error err;
    tt_status st;
    long evaluations = 0;
    Py_BEGIN_ALLOW_THREADS
    st = tt_st_run(&setup, &state, sc->end_time, sc->output_interval, sc->rtol, add_row, &rows, &evaluations, &err);
    if (rows.failed != TT_OK) {
        st = rows.failed;
        err = rows.err;
    } else if (st == TT_IMMOBILISED) {
        add_row(&rows, &state);
    }
    Py_END_ALLOW_THREADS
    tt_scenario_free(sc);
    if (st < 0) {
        free(rows.rows.data);
        raise_model(err.message);
        return NULL;
    }
    PyObject *cols = native_rows_columns(&rows.rows, tt_st_column_names());
    if (!cols)
        return NULL;
    const char *word = st == TT_OK ? "ok" : st == TT_IMMOBILISED ? "immobilised" : "not-converged";
    return Py_BuildValue("NsNL", cols, word,
                         native_text(st == TT_OK ? "end time reached" : err.message), (long long)evaluations);
}
