/* The multipass effect: wheels one behind another in the same rut, each
 * reloading the soil the ones before it left (Wong 2008, repetitive
 * loading; the reload law of terratyre/contact.h, tt_terrain_state). */
#ifndef TERRATYRE_MULTIPASS_H
#define TERRATYRE_MULTIPASS_H

#include "terratyre/export.h"

#include "terratyre/sinkage.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One pass.  Depths are below the original surface. */
typedef struct tt_pass {
    double hub_sinkage;     /* the hub's depth [m] */
    double extra_sinkage;   /* how much deeper the soil was loaded than before [m] */
    double loaded_depth;    /* z_u after the pass: the deepest loaded point so far [m] */
    double loaded_pressure; /* p_u there [Pa] */
    double rut_depth;       /* the rut's surface after the soil springs back [m] */
    tt_sinkage sinkage;     /* the load balance on the rut (its z0 from the rut's surface) */
} tt_pass;

/* passes (1 to 1000) wheels of this tyre and model, each carrying load [N]
 * at slip, in one rut starting from state (NULL: virgin soil).  Needs the
 * terrain's k0 and Au.  TT_IMMOBILISED at the first pass that cannot carry
 * the load (the passes before it filled in, *done says how many). */
TT_API tt_status tt_multipass(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model, double load,
                              double slip, int passes, const tt_terrain_state *state, tt_pass *out, int *done,
                              tt_error *err);

#ifdef __cplusplus
}
#endif
#endif
