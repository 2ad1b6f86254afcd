/* The single-track vehicle of a scenario's [single_track], run to its
 * time series for terratyre.simulate (_native_single_track.c). */
#ifndef TERRATYRE_PY_NATIVE_SINGLE_TRACK_H
#define TERRATYRE_PY_NATIVE_SINGLE_TRACK_H

#include "_native_common.h"

#include "terratyre/scenario.h"

/* (columns, status, message, evaluations) as simulate() returns them, with
 * the columns of `terratyre simulate`'s single-track CSV; frees sc. */
PyObject *simulate_single_track(tt_scenario *sc);

#endif
