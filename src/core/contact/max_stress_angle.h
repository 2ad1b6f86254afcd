/* Internal: the Wong-Reece angle of maximum stress of a contact
 * (max_stress_angle.c). */
#ifndef TT_CORE_MAX_STRESS_ANGLE_H
#define TT_CORE_MAX_STRESS_ANGLE_H

#include "contact/shape.h"

/* theta_m (and sin_m, towed, towed_rate) of s, whose theta_f, theta_r and
 * kappa are set: fixed, Part II's towed wheel, or (c1 + c2 i) times the
 * total or entry angle; under a slip angle beta [rad] c1 and c2 grow by
 * c1b |beta| and c2b |beta| when the terrain gives them. */
void tt_shape_set_theta_m(tt_shape *s, const tt_terrain *soil, const tt_model *model, double slip, double beta);

#endif
