/* The MATLAB/Octave gateway over the public C API: one MEX function,
 * terratyre_mex(COMMAND, ...), that the +terratyre functions call.  Only
 * the MEX API MATLAB documents is used, so the same sources build with
 * Octave's mkoctfile --mex and MATLAB's mex.
 *
 * Memory: every allocation of the gateway's own is mxMalloc'd (freed by
 * MATLAB/Octave when an error unwinds the call); what the library
 * allocates (a scenario's series) is freed before any error is raised. */
#ifndef TT_MATLAB_GATEWAY_H
#define TT_MATLAB_GATEWAY_H

#include <stddef.h>
#include <stdio.h>

#include "mex.h"
#include "terratyre/scenario.h"
#include "terratyre/terratyre.h"

#define GW_DEG (180.0 / 3.14159265358979323846)

/* Raise terratyre:InputError or terratyre:ModelError (does not return). */
void gw_input_error(const char *format, ...);
void gw_model_error(const char *format, ...);

/* A char row vector as text (mxMalloc'd), or an InputError naming what. */
char *gw_text(const mxArray *a, const char *what);
/* A real double scalar that is finite, or an InputError naming what. */
double gw_scalar(const mxArray *a, const char *what);

/* Name-value arguments args[0..count): each name one of names (case
 * ignored); values[k] is the value given for names[k], or NULL. */
void gw_name_values(const char *command, int count, const mxArray *const *args, const char *const *names,
                    int name_count, const mxArray **values);

/* The set-up every model call takes: a terrain (name or struct), tyre and
 * model structs (absent: the defaults). */
typedef struct gw_setup {
    tt_terrain soil;
    tt_tyre tyre;
    tt_model model;
} gw_setup;
void gw_terrain_of(const mxArray *a, tt_terrain *soil);
void gw_tyre_of(const mxArray *a, tt_tyre *tyre);
void gw_model_of(const mxArray *a, tt_model *model);

/* One parameter of a table from a struct field (its shown unit: degrees
 * for angles) into object, checked; an angle equal to its exact value in
 * angles_rad (a struct, or NULL) takes that double. */
void gw_set_param(const char *what, const tt_param_info *info, const mxArray *v, void *object,
                  const mxArray *angles, int allow_nan);
/* Adds angles_rad: the table's angles of object in radians, exactly. */
void gw_add_angles(mxArray *s, const tt_param_info *p, size_t count, const void *object);

/* The structs MATLAB sees. */
mxArray *gw_terrain_struct(const tt_terrain_entry *e);
mxArray *gw_tyre_struct(const tt_tyre *tyre);
mxArray *gw_model_struct(const tt_model *model, const char *stage);
/* A cellstr of the given shape filled by word(k). */
mxArray *gw_cellstr(mwSize nd, const mwSize *dims, size_t n, const char *(*word)(const void *ctx, size_t k),
                    const void *ctx);
const char *gw_status_word(tt_status st);

/* The gateway's state, freed when the MEX file is cleared (mexAtExit): the
 * built-in library parsed once (gw_objects.c) and the live QuarterCars
 * (gw_simulate.c). */
void gw_free_builtin(void);
void gw_free_cars(void);
void gw_free_state(void);

/* The commands (gw_objects.c, gw_contact.c, gw_simulate.c). */
void gw_terrains(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_terrain(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_tyre(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_model(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_fitted(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_contact(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_sinkage(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_distribution(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_gradeability(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_simulate(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_qc_new(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_qc_call(const char *what, int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
void gw_bench(int nlhs, mxArray **plhs, int nrhs, const mxArray **prhs);
#endif
