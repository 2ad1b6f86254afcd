/* Tyre geometry and stiffness (MODEL.md section 3). */
#ifndef TERRATYRE_TYRE_H
#define TERRATYRE_TYRE_H

#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/param.h"
#include "terratyre/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tt_tyre {
    double radius;        /* undeformed radius r [m] */
    double width;         /* width b [m] */
    double lug_height;    /* lug (tread) height t [m] */
    double lug_fraction;  /* fraction a of the contact under lug tips [-] */
    double lug_friction;  /* rubber-soil friction coefficient mu [-] */
    double stiffness;     /* vertical stiffness k_t [N/m], pneumatic stage */
} tt_tyre;

/* The report's tyre (Figure 17): r 0.4 m, b 0.3 m, t 0.03 m, a 0.4,
 * mu 0.5, and k_t = 350 kN/m (the report gives none; typical of an
 * off-road tyre this size, inside the 326-411 kN/m of public HMMWV data). */
TT_API tt_tyre tt_tyre_default(void);

TT_API const tt_param_info *tt_tyre_params(size_t *count);

TT_API tt_status tt_tyre_validate(const tt_tyre *tyre, tt_error *err);

#ifdef __cplusplus
}
#endif
#endif
