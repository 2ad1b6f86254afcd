/* Load-balanced sinkage: the hub sinkage that carries a load (MODEL.md 10). */
#ifndef TERRATYRE_SINKAGE_H
#define TERRATYRE_SINKAGE_H

#include "terratyre/export.h"

#include "terratyre/contact.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tt_sinkage {
    double z0;          /* hub sinkage carrying the load [m] */
    tt_contact contact; /* forces at z0 */
    int evaluations;    /* contact evaluations used */
    double max_load;    /* largest W found within the sinkage limit [N] */
    double max_load_sinkage; /* hub sinkage where max_load was found [m] */
} tt_sinkage;

/* An immobilised answer's values that do not exist made NaN: z0 and the
 * contact's forces, angles and lengths at the limit (the limit itself is
 * the model's setting, not an answer); evaluations, max_load and
 * max_load_sinkage stay.  For tables and bindings that report one. */
TT_API void tt_sinkage_unanswered(tt_sinkage *s);

/* Smallest hub sinkage z0 with W(z0, slip) = load [N].
 *
 * Returns TT_OK with out->z0; or TT_IMMOBILISED when no z0 up to the
 * sinkage limit carries the load (out->z0 is then the limit, out->contact
 * the forces there, and out->max_load the largest load carried).
 * guess [m] is a warm start (a previous answer), or 0 for none. */
TT_API tt_status tt_sinkage_solve(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                           double load, double slip, double guess, tt_sinkage *out,
                           tt_error *err);

/* The same on a rutted soil (state NULL: virgin): z0 is then below the
 * rut's surface (terratyre/contact.h, tt_terrain_state). */
TT_API tt_status tt_sinkage_solve_on(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                                     const tt_terrain_state *state, double load, double slip, double guess,
                                     tt_sinkage *out, tt_error *err);

/* The same for the motion kin: its slip, slip angle and terrain state
 * (its hub sinkage and r* guess are not read). */
TT_API tt_status tt_sinkage_solve_kin(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                                      const tt_kinematics *kin, double load, double guess, tt_sinkage *out,
                                      tt_error *err);

#ifdef __cplusplus
}
#endif
#endif
