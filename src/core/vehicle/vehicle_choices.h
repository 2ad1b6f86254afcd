/* Internal: the tables of the vehicles' choice lists (terratyre/quarter_car.h
 * and terratyre/path.h have the lists; vehicle.c and path.c the tables). */
#ifndef TT_CORE_VEHICLE_CHOICES_H
#define TT_CORE_VEHICLE_CHOICES_H

#include "terratyre/path.h"
#include "terratyre/quarter_car.h"

extern const tt_choice_info tt_choice_qc_mode, tt_choice_torque_kind, tt_choice_wheel_torque,
    tt_choice_integrator, tt_choice_profile;

#endif
