/* Internal: the Janosi-Hanamoto factor over the nodes (janosi.c). */
#ifndef TT_CORE_JANOSI_H
#define TT_CORE_JANOSI_H

#include "contact/shape.h"

/* Janosi factors 1 - exp(-|radius a| / modulus) of the slip arcs a at the
 * nodes, at the rim's radius into rim and at the lug tips' into lug (either
 * may be NULL); 1 on a locked wheel (janosi.c). */
void tt_janosi_factors(const tt_shape *s, const double *arc, double modulus, double *rim, double *lug, int n);

#endif
