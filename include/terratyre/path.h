/* The ground along the quarter car's path: a height profile (built-in
 * shapes or a table of x, height) and soil patches that change the
 * terrain at given distances.  Heights are normal to the ground plane
 * (inclined by the quarter car's ground_slope), distances along it. */
#ifndef TERRATYRE_PATH_H
#define TERRATYRE_PATH_H

#include "terratyre/choice.h"
#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/contact.h"
#include "terratyre/status.h"
#include "terratyre/terrain.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TT_PROFILE_LIST(X)                                                                   \
    X(TT_PROFILE_FLAT, "flat", "level ground")                                               \
    X(TT_PROFILE_BUMP, "bump", "raised cosine of height over length, from start")             \
    X(TT_PROFILE_STEP, "step", "smooth step up by height over length (negative: down)")        \
    X(TT_PROFILE_RAMP, "ramp", "straight rise by height over length, then level")              \
    X(TT_PROFILE_RUT, "rut", "a trough of depth height and width length (cosine section)")    \
    X(TT_PROFILE_SINE, "sine", "height sin(2 pi (x - start) / length) from start on")        \
    X(TT_PROFILE_TABLE, "table", "x, height points, linear or natural cubic")

typedef enum tt_profile_kind { TT_PROFILE_LIST(TT_CHOICE_ENUM) } tt_profile_kind;
#define TT_PROFILE_COUNT TT_CHOICE_COUNT_OF(TT_PROFILE_LIST)

#define TT_PATH_MAX_SOILS 16

typedef struct tt_path {
    tt_profile_kind kind;
    double start;  /* where the shape begins [m] */
    double length; /* its length (bump, step, ramp; rut width; sine wavelength) [m], > 0 */
    double height; /* its height (rut: depth; sine: amplitude) [m] */
    /* TT_PROFILE_TABLE: count points, x strictly increasing, held flat beyond the ends */
    const double *x, *h;
    size_t count;
    int cubic;          /* 1: natural cubic spline, 0: linear */
    const double *m;    /* the spline's second derivatives (tt_path_spline), count of them */
    /* a rut along the whole path, left by wheels before (tt_multipass's
     * loaded depth and pressure): the wheel rides in it and reloads it */
    int has_rut;
    tt_terrain_state rut;
    /* soil patches: soils[k] from soil_start[k] on (increasing); none: the car's own soil */
    int soil_count;
    tt_terrain soils[TT_PATH_MAX_SOILS];
    double soil_start[TT_PATH_MAX_SOILS];
} tt_path;

/* Height [m] and slope dh/dx [-] of the profile at x [m]. */
TT_API void tt_path_height(const tt_path *path, double x, double *height, double *slope);

/* The hub's clearance [m]: its distance from (x, hub_height) [m] to the
 * nearest ground point within reach [m] horizontally (beyond, the wheel
 * cannot touch it), and the sine and cosine of the ground's slope a there:
 * the normal from the ground to the hub is (-sin a, cos a).  On a straight
 * slope it is the tangent line's distance (hub_height - h) cos a; at a
 * corner of a ramp or a linear table the corner's.  A hub at or below the
 * ground under it gets (hub_height - h) cos a <= 0. */
TT_API double tt_path_clearance(const tt_path *path, double x, double hub_height, double reach, double *sin_a,
                                double *cos_a);

/* The patch at x: its index (-1 before the first patch or with none). */
TT_API int tt_path_patch(const tt_path *path, double x);

/* How far [m] the hub may travel from x [m] in one step of an
 * error-controlled integrator so that no feature of the path goes unseen:
 * a quarter of a feature's scale (its length; a table's segment; a soil
 * boundary's reach) while the contact, reaching reach [m] ahead of and
 * behind the hub, is on it, and no further than that past its near end
 * otherwise.  INFINITY on flat ground of one soil (and for a table of
 * fewer than two points, which tt_path_validate refuses). */
TT_API double tt_path_travel_limit(const tt_path *path, double x, double reach);

/* Second derivatives of the natural cubic spline through x, h (count >= 2)
 * into m; work holds count doubles. */
TT_API void tt_path_spline(const double *x, const double *h, size_t count, double *m, double *work);

/* Checks the shape, the table (sorted, finite, no segment steeper than
 * max_slope) and the patches. */
TT_API tt_status tt_path_validate(const tt_path *path, double max_slope, tt_error *err);

TT_API const char *tt_profile_kind_name(tt_profile_kind kind);

#ifdef __cplusplus
}
#endif
#endif
