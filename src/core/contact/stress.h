/* Internal: the integrand over the nodes of the contact: normal stress
 * from the pressure distribution (front, return, Wong-Reece), shear from
 * the Janosi factor, and the lug tips' stresses (MODEL.md sections 5-7).
 * Evaluated as arrays, a quadrature piece at a time, so the
 * transcendentals run through the vector kernels. */
#ifndef TT_CORE_STRESS_H
#define TT_CORE_STRESS_H

#include "contact/nodes.h"

/* The stresses at q->theta[0 .. n-1] [rad], 1 <= n <= TT_STRESS_CAP. */
void tt_stress_nodes(const tt_shape *s, int n, tt_nodes *q);

/* The stresses at angle theta [rad] (the same arithmetic as the arrays). */
void tt_stress_at(const tt_shape *s, double theta, tt_point *pt);

/* The depths the pressure law reads at theta (the Wong-Reece rear region's
 * equivalent angle included), of the rim and of the lug tips [m]. */
void tt_stress_law_depths_at(const tt_shape *s, double theta, double *zb, double *zl);

#endif
