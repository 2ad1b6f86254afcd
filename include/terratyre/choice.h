/* Model choices: every enum a user picks by name (pressure distribution,
 * exit angle, stage, pressure-sinkage law, quarter-car mode, ...) is one
 * X-macro list, X(ENUM, "name", "description"), in its header.  From the
 * list come the enum and its count there, and here one table of names and
 * descriptions that the command line, the scenario reader, the FMUs and
 * the help text all read. */
#ifndef TERRATYRE_CHOICE_H
#define TERRATYRE_CHOICE_H

#include <stddef.h>

#include "terratyre/export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The enum entry of one list item, and the count of a list's items
 * (TT_CHOICE_COUNT_OF(TT_EXIT_LIST) is 3). */
#define TT_CHOICE_ENUM(name, text, description) name,
#define TT_CHOICE_ONE(name, text, description) +1
#define TT_CHOICE_COUNT_OF(list) (0 list(TT_CHOICE_ONE))

typedef enum tt_choice_id {
    TT_CHOICE_PRESSURE,     /* tt_pressure_distribution, "pressure" */
    TT_CHOICE_EXIT,         /* tt_exit_angle, "exit" */
    TT_CHOICE_THETA_M,      /* tt_theta_m_reference, "theta_m" */
    TT_CHOICE_BASE_SHEAR,   /* tt_base_shear, "base_shear" */
    TT_CHOICE_STAGE,        /* tt_stage, "stage" */
    TT_CHOICE_LAW,          /* tt_pressure_law, "law" */
    TT_CHOICE_QC_MODE,      /* tt_qc_mode, "mode" */
    TT_CHOICE_TORQUE_KIND,  /* tt_torque_kind, "kind" */
    TT_CHOICE_WHEEL_TORQUE, /* tt_wheel_torque, "wheel_torque" */
    TT_CHOICE_INTEGRATOR,   /* tt_integrator, "integrator" */
    TT_CHOICE_MATH,         /* tt_math, "math" */
    TT_CHOICE_BRAKING,      /* tt_braking, "braking" */
    TT_CHOICE_FIT_KIND,     /* tt_fit_kind, "kind" of a fit's data */
    TT_CHOICE_FIT_LOSS,     /* tt_fit_loss, "loss" */
    TT_CHOICE_FIT_TARGET,   /* tt_fit_target, a fit's measured quantity */
    TT_CHOICE_PROFILE,      /* tt_profile_kind, "profile" of a path */
    TT_CHOICE_LATERAL_SHEAR, /* tt_lateral_shear, "lateral_shear" */
    TT_CHOICE_BULLDOZING,   /* tt_bulldozing, "bulldozing" */
    TT_CHOICE_SLIP_SINKAGE, /* tt_slip_sinkage, "slip_sinkage" */
    TT_CHOICE_WALL_FRICTION, /* tt_wall_friction, "wall_friction" */
    TT_CHOICE_COUNT
} tt_choice_id;

typedef struct tt_choice_info {
    const char *key;                 /* the setting's key in files ("pressure", "exit", ...) */
    const char *description;         /* what is chosen */
    int count;                       /* values 0 .. count-1 */
    const char *const *names;        /* by value */
    const char *const *descriptions; /* by value */
} tt_choice_info;

/* Every choice, in tt_choice_id order (tt_choices(&n)[id] is tt_choice(id)). */
TT_API const tt_choice_info *const *tt_choices(size_t *count);

/* One choice; NULL for an id out of range. */
TT_API const tt_choice_info *tt_choice(tt_choice_id id);

/* The value named name, or -1. */
TT_API int tt_choice_lookup(const tt_choice_info *choice, const char *name);

/* The name of value ("unknown" when out of range). */
TT_API const char *tt_choice_name(const tt_choice_info *choice, int value);

/* The names joined by sep, e.g. "none | return | lambda", into buf
 * (always terminated; returns the length it needed). */
TT_API size_t tt_choice_names(const tt_choice_info *choice, const char *sep, char *buf, size_t size);

#ifdef __cplusplus
}
#endif
#endif
