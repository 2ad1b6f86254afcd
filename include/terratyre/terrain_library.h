/* Terrain library: named terrains with the provenance of every value,
 * read from terrain files (data/terrains.toml is the built-in one, compiled
 * into the library) and overridable value by value. */
#ifndef TERRATYRE_TERRAIN_LIBRARY_H
#define TERRATYRE_TERRAIN_LIBRARY_H

#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/config_file.h"
#include "terratyre/terrain.h"

#ifdef __cplusplus
extern "C" {
#endif


typedef enum tt_provenance {
    TT_PROVENANCE_MEASURED = 0, /* given in the terrain's record, from its source */
    TT_PROVENANCE_ASSUMED = 1,  /* a documented assumption ([assumed] or assumed = [...]) */
    TT_PROVENANCE_OVERRIDE = 2, /* set by the user for this run */
    TT_PROVENANCE_UNUSED = 3,   /* not read by this terrain's pressure law */
    TT_PROVENANCE_MISSING = 4,  /* not given (NaN): only a model that reads it refuses */
    TT_PROVENANCE_FITTED = 5    /* fitted to measurements (terratyre fit): fitted = [...] */
} tt_provenance;

#define TT_TERRAIN_FIT_MAX 16 /* fitted values a record's covariance may cover */

typedef struct tt_terrain_entry {
    char name[64];
    char source[384];          /* source of the measured values */
    char assumed_source[384];  /* what the assumed values rest on */
    char units[16];            /* unit system of the record in its file */
    int has_moisture;
    double moisture;           /* moisture content [%] (when has_moisture) */
    tt_terrain soil;           /* SI */
    tt_provenance provenance[TT_TERRAIN_PARAM_MAX]; /* by tt_terrain_params() index */
    char fitted_source[384];   /* "fitted to FILE, DATE" (fitted_source in the file) */
    /* The covariance of the fitted values (covariance = [...], row-major, SI
     * with phi in rad), in the order of fitted_param (tt_terrain_params()
     * indices); fitted_count 0 when the record has none. */
    int fitted_count;
    int fitted_param[TT_TERRAIN_FIT_MAX];
    double covariance[TT_TERRAIN_FIT_MAX * TT_TERRAIN_FIT_MAX];
    char fit_warnings[1024];   /* what the fit warned of (fit_warnings = [...]), "; " between; "" none */
} tt_terrain_entry;

typedef struct tt_terrain_library {
    tt_terrain_entry *entries;
    size_t count;
} tt_terrain_library;

/* The 23 built-in terrains (21 of the report's Figure 16, 2 of its Table 1). */
TT_API tt_status tt_terrain_library_builtin(tt_terrain_library *lib, tt_error *err);

/* Reads a terrain file; errors carry file:line:column. */
TT_API tt_status tt_terrain_library_load(const char *path, tt_terrain_library *lib, tt_error *err);

/* Parses terrain-file text; name labels it in messages. */
TT_API tt_status tt_terrain_library_parse(const char *text, const char *name, tt_terrain_library *lib,
                                   tt_error *err);

TT_API void tt_terrain_library_free(tt_terrain_library *lib);

/* Finds a terrain by name, ignoring case, spaces, '-' and '_'. */
TT_API const tt_terrain_entry *tt_terrain_library_find(const tt_terrain_library *lib, const char *name);

/* Sets one value, "key=value" in SI units (phi in degrees), marks it
 * overridden and validates it.  "law=NAME" changes the pressure law: the
 * values the new law reads and the entry lacks become missing, to be set
 * by later overrides (tt_terrain_entry_check says which). */
TT_API tt_status tt_terrain_entry_override(tt_terrain_entry *entry, const char *assignment,
                                    tt_error *err);

/* TT_OK when the entry has every value its law needs (after overrides);
 * otherwise names the first one missing. */
TT_API tt_status tt_terrain_entry_check(const tt_terrain_entry *entry, tt_error *err);

/* The unit of a terrain value in a file's unit system ("SI", "kN-kPa",
 * "lb-in") and the factor to SI: SI = value * factor.  The imperial
 * moduli depend on the exponent n.  -1 for an unknown system. */
TT_API int tt_terrain_file_unit(const char *system, const tt_param_info *info, double n,
                                double *factor, const char **unit);

/* Fills a terrain from a config table (a [[terrain]] record or a
 * scenario's [terrain] section), taking defaults from [assumed] if given. */
TT_API tt_status tt_terrain_entry_from_table(const tt_config *config, tt_config_table *table,
                                      tt_config_table *assumed, tt_terrain_entry *entry,
                                      tt_error *err);

TT_API const char *tt_provenance_name(tt_provenance p);

#ifdef __cplusplus
}
#endif
#endif
