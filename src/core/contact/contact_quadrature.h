/* Internal: the stresses integrated over the contact of a shape. */
#ifndef TT_CORE_CONTACT_QUADRATURE_H
#define TT_CORE_CONTACT_QUADRATURE_H

#include "contact/shape.h"

/* Integrated resultants of one shape, before multiplying by the width. */
typedef struct tt_resultants {
    double W, DP, M, thrust, compaction, area;
    double Fy, Mz;             /* lateral shear's force and moment (per width) */
    double side_F, side_M;     /* the side wall's bulldozing, a magnitude [N, N m] (not per width) */
} tt_resultants;

/* Integrates the stresses over the contact of the current profile. */
void tt_shape_integrate(const tt_shape *s, tt_resultants *out);

#endif
