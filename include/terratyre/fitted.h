/* Fitted records (terratyre fit -o): the fitted terrain with the tyre and
 * model it was fitted with, so that a prediction repeats the fit's set-up.
 *
 * A record is a terrain file with one [[terrain]] record and two more
 * sections, read by terrain files too (which ignore them):
 *   [tyre]   every tyre value, SI (tt_tyre_params)
 *   [model]  stage, every switch by name, every numeric setting (SI, the
 *            angles in degrees as in scenarios: tt_model_params)
 * Records written before they carried a set-up are refused by name. */
#ifndef TERRATYRE_FITTED_H
#define TERRATYRE_FITTED_H

#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/model.h"
#include "terratyre/terrain_library.h"
#include "terratyre/tyre.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tt_fitted {
    tt_terrain_entry terrain; /* the record's terrain, provenance "fitted" where fitted */
    tt_tyre tyre;             /* the tyre of the fit's wheel rows */
    tt_model model;           /* the model of the fit's wheel rows, validated */
    char stage[16];           /* the stage the model starts from ("full", ...) */
} tt_fitted;

/* Reads a fitted record; errors carry file:line:column. */
TT_API tt_status tt_fitted_load(const char *path, tt_fitted *fitted, tt_error *err);

/* Parses fitted-record text; name labels it in messages. */
TT_API tt_status tt_fitted_parse(const char *text, const char *name, tt_fitted *fitted, tt_error *err);

/* The [tyre] and [model] sections of a record as TOML text, every number
 * with 17 significant digits; returns the length the whole text needs (as
 * snprintf), writing at most size bytes. */
TT_API size_t tt_fitted_setup_text(const tt_tyre *tyre, const tt_model *model, const char *stage, char *buf,
                                   size_t size);

#ifdef __cplusplus
}
#endif
#endif
