/* Internal: the tables of the contact model's choice lists (defined in
 * model.c; terratyre/model.h has the lists). */
#ifndef TT_CORE_MODEL_CHOICES_H
#define TT_CORE_MODEL_CHOICES_H

#include "terratyre/model.h"

extern const tt_choice_info tt_choice_pressure, tt_choice_exit, tt_choice_theta_m, tt_choice_base_shear,
    tt_choice_stage, tt_choice_braking, tt_choice_lateral_shear, tt_choice_bulldozing, tt_choice_slip_sinkage,
    tt_choice_wall_friction;

#endif
