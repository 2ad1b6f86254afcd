/* Internal: the shear under a slip angle (stress_combined.c). */
#ifndef TT_CORE_STRESS_COMBINED_H
#define TT_CORE_STRESS_COMBINED_H

#include "contact/nodes.h"

/* Shear under combined slip (s->lateral): tau, tau_lug, cross and their
 * lateral parts, from q->p and q->p_lug (stress_combined.c). */
void tt_shear_combined(const tt_shape *s, int n, tt_nodes *q);

#endif
