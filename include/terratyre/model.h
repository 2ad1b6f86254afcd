/* Model configuration: which of the report's stages are switched on, and
 * the numerical settings (MODEL.md sections 5-10). */
#ifndef TERRATYRE_MODEL_H
#define TERRATYRE_MODEL_H

#include "terratyre/choice.h"
#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/math_path.h"
#include "terratyre/param.h"
#include "terratyre/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Each model choice is one list: name, the name files and the command line
 * use, and a description.  The enum, its count, the names and the lookup
 * all come from it (terratyre/choice.h). */
#define TT_PRESSURE_LIST(X)                                                                  \
    X(TT_PRESSURE_BEKKER_FRONT, "bekker-front", "Bekker p(z) on [0, theta_f], nothing behind BDC") \
    X(TT_PRESSURE_BEKKER_RETURN, "bekker-return", "Bekker plus elastic unloading behind BDC")     \
    X(TT_PRESSURE_WONG_REECE, "wong-reece", "shifted maximum at theta_m (S 6-9)")

#define TT_EXIT_LIST(X)                                                                      \
    X(TT_EXIT_NONE, "none", "theta_r = 0")                                                   \
    X(TT_EXIT_RETURN, "return", "closed form from the k0/Au elastic return")                 \
    X(TT_EXIT_LAMBDA, "lambda", "theta_r = acos(1 - lambda z0 / r)")                         \
    X(TT_EXIT_ANGLE, "angle", "a fixed theta_r (exit_angle), capped at theta_f")

#define TT_THETA_M_LIST(X)                                                                   \
    X(TT_THETA_M_TOTAL, "total", "(c1 + c2 i)(theta_f + theta_r) - theta_r (the report)")    \
    X(TT_THETA_M_ENTRY, "entry", "(c1 + c2 i) theta_f (classic Wong-Reece)")                 \
    X(TT_THETA_M_FIXED, "fixed", "a fixed theta_m (max_stress_angle), clamped to [-theta_r, theta_f]")

/* Negative slip (braking, towed) with the Wong-Reece distribution. */
#define TT_BRAKING_LIST(X)                                                                   \
    X(TT_BRAKING_SLIP_LAW, "slip-law", "Part I's theta_m and shear kinematics at i < 0")     \
    X(TT_BRAKING_TOWED, "towed", "Wong & Reece 1967 Part II: theta_m from the passive zone, own kinematics")

#define TT_BASE_SHEAR_LIST(X)                                                                \
    X(TT_BASE_SHEAR_JANOSI, "janosi", "soil-on-soil with the Janosi factor")                 \
    X(TT_BASE_SHEAR_LITERAL, "literal", "the report's S 16: c + p tan(phi), no factor")

/* Shear under combined slip (slip angle beta != 0, docs/steering.md). */
#define TT_LATERAL_SHEAR_LIST(X)                                                             \
    X(TT_LATERAL_SHEAR_ISOTROPIC, "isotropic", "Janosi on |j|, stress along j: never beyond c + p tan(phi)") \
    X(TT_LATERAL_SHEAR_INDEPENDENT, "independent", "Janosi on j_x (K) and j_y (Ky) apart (Ishigami et al. 2007)")

/* Hegedus' bulldozing resistance on the side wall pushed into the soil. */
#define TT_BULLDOZING_LIST(X)                                                                \
    X(TT_BULLDOZING_MOBILISED, "mobilised", "Hegedus on the side wall, mobilised with the lateral displacement") \
    X(TT_BULLDOZING_FULL, "full", "Ishigami et al. 2007 as published: R_b(h) (r - h cos theta) dtheta in full at any beta != 0") \
    X(TT_BULLDOZING_NONE, "none", "no side-wall bulldozing")                                    \
    X(TT_BULLDOZING_FULL_HORIZONTAL, "full-horizontal", "Hegedus in full over the strips' horizontal width R cos theta dtheta") \
    X(TT_BULLDOZING_WALL_TRAVEL, "wall-travel", "Hegedus on the side wall, mobilised by the wall's travel into the soil ahead")

/* The slip that drives a slip-dependent sinkage exponent (bekker-slip)
 * under a slip angle (docs/steering.md). */
#define TT_SLIP_SINKAGE_LIST(X)                                                              \
    X(TT_SLIP_SINKAGE_LONGITUDINAL, "longitudinal", "the slip along the heading alone")     \
    X(TT_SLIP_SINKAGE_TOTAL, "total", "the slip of the hub's whole velocity against the rim (Pavlov & Johnson)")

/* Friction on the side wall as it bulldozes (docs/steering.md). */
#define TT_WALL_FRICTION_LIST(X)                                                             \
    X(TT_WALL_FRICTION_NONE, "none", "the bulldozing force is normal to the wall")          \
    X(TT_WALL_FRICTION_SOIL, "soil", "the soil wedge slides along the wall with tan(phi): tan(phi) F_b against the travel")

/* The report's stages, cumulative. */
#define TT_STAGE_LIST(X)                                                                     \
    X(TT_STAGE_FRONT, "front", "Bekker, front only")                                         \
    X(TT_STAGE_RETURN, "return", "Bekker with elastic return")                               \
    X(TT_STAGE_WONG_REECE, "wong-reece", "Wong-Reece shifted maximum")                       \
    X(TT_STAGE_TREAD, "tread", "Wong-Reece + lugs (rigid)")                                  \
    X(TT_STAGE_PNEUMATIC, "full", "full model (pneumatic, lugs)")

typedef enum tt_pressure_distribution { TT_PRESSURE_LIST(TT_CHOICE_ENUM) } tt_pressure_distribution;
#define TT_PRESSURE_COUNT TT_CHOICE_COUNT_OF(TT_PRESSURE_LIST)
typedef enum tt_exit_angle { TT_EXIT_LIST(TT_CHOICE_ENUM) } tt_exit_angle;
#define TT_EXIT_COUNT TT_CHOICE_COUNT_OF(TT_EXIT_LIST)
typedef enum tt_theta_m_reference { TT_THETA_M_LIST(TT_CHOICE_ENUM) } tt_theta_m_reference;
#define TT_THETA_M_COUNT TT_CHOICE_COUNT_OF(TT_THETA_M_LIST)
typedef enum tt_base_shear { TT_BASE_SHEAR_LIST(TT_CHOICE_ENUM) } tt_base_shear;
typedef enum tt_braking { TT_BRAKING_LIST(TT_CHOICE_ENUM) } tt_braking;
#define TT_BRAKING_COUNT TT_CHOICE_COUNT_OF(TT_BRAKING_LIST)
#define TT_BASE_SHEAR_COUNT TT_CHOICE_COUNT_OF(TT_BASE_SHEAR_LIST)
typedef enum tt_stage { TT_STAGE_LIST(TT_CHOICE_ENUM) } tt_stage;
typedef enum tt_lateral_shear { TT_LATERAL_SHEAR_LIST(TT_CHOICE_ENUM) } tt_lateral_shear;
#define TT_LATERAL_SHEAR_COUNT TT_CHOICE_COUNT_OF(TT_LATERAL_SHEAR_LIST)
typedef enum tt_bulldozing { TT_BULLDOZING_LIST(TT_CHOICE_ENUM) } tt_bulldozing;
#define TT_BULLDOZING_COUNT TT_CHOICE_COUNT_OF(TT_BULLDOZING_LIST)
typedef enum tt_slip_sinkage { TT_SLIP_SINKAGE_LIST(TT_CHOICE_ENUM) } tt_slip_sinkage;
typedef enum tt_wall_friction { TT_WALL_FRICTION_LIST(TT_CHOICE_ENUM) } tt_wall_friction;
#define TT_WALL_FRICTION_COUNT TT_CHOICE_COUNT_OF(TT_WALL_FRICTION_LIST)
#define TT_SLIP_SINKAGE_COUNT TT_CHOICE_COUNT_OF(TT_SLIP_SINKAGE_LIST)
#define TT_STAGE_COUNT TT_CHOICE_COUNT_OF(TT_STAGE_LIST)

typedef struct tt_model {
    tt_pressure_distribution pressure;
    tt_exit_angle exit;
    tt_theta_m_reference theta_m;
    tt_base_shear base_shear;
    int tread;               /* 1: lug tips and base (Harnisch), 0: plain rim */
    int pneumatic;           /* 1: substitute-circle pneumatic tyre */
    int pneumatic_passes;    /* 0: iterate to convergence; N: the report's fixed N passes */
    double lambda;           /* rear sinkage ratio [-] for TT_EXIT_LAMBDA, [0, 1] */
    double pneumatic_tol;    /* convergence of r* [-], relative to r */
    int pneumatic_max_passes; /* cap on passes when converging [-] */
    int nodes;               /* Gauss-Legendre nodes per contact segment [-] */
    double sinkage_limit;    /* largest hub sinkage, as a fraction of r [-] */
    double sinkage_tol;      /* load balance: relative tolerance on W [-] */
    tt_math math;            /* kernels over the nodes; results do not depend on it */
    tt_braking braking;      /* negative slip with pressure = wong-reece */
    double exit_angle;       /* theta_r [rad] for TT_EXIT_ANGLE, [0, pi/2] */
    double max_stress_angle; /* theta_m [rad] for TT_THETA_M_FIXED, [-pi/2, pi/2] */
    tt_lateral_shear lateral_shear; /* shear under combined slip (read when beta != 0) */
    tt_bulldozing bulldozing;       /* side-wall bulldozing (read when beta != 0) */
    tt_slip_sinkage slip_sinkage;   /* the slip of a slip-dependent exponent (read when beta != 0) */
    tt_wall_friction wall_friction; /* friction on the bulldozing side wall (read when beta != 0) */
} tt_model;


/* The full model (TT_STAGE_PNEUMATIC) with default numerics. */
TT_API tt_model tt_model_default(void);

/* The model of one stage with default numerics. */
TT_API tt_model tt_model_stage(tt_stage stage);
TT_API const char *tt_stage_name(tt_stage stage);
TT_API int tt_stage_from_name(const char *name); /* -1 if unknown */

TT_API const char *tt_pressure_distribution_name(tt_pressure_distribution d);
TT_API const char *tt_exit_angle_name(tt_exit_angle e);
TT_API const char *tt_theta_m_reference_name(tt_theta_m_reference m);
TT_API const char *tt_base_shear_name(tt_base_shear s);
TT_API const char *tt_braking_name(tt_braking b);
TT_API const char *tt_lateral_shear_name(tt_lateral_shear s);
TT_API const char *tt_bulldozing_name(tt_bulldozing b);
TT_API const char *tt_slip_sinkage_name(tt_slip_sinkage s);
TT_API const char *tt_wall_friction_name(tt_wall_friction f);

/* Numeric fields of tt_model with ranges (enums and switches are not in it). */
TT_API const tt_param_info *tt_model_params(size_t *count);

/* The named switches of tt_model (pressure, exit, theta_m, base_shear,
 * braking, math, lateral_shear, bulldozing, slip_sinkage, wall_friction): each an int-sized enum at
 * offset, named by tt_choice(id); tread and pneumatic are the two flags. */
typedef struct tt_model_switch {
    tt_choice_id id;
    size_t offset;
} tt_model_switch;
TT_API const tt_model_switch *tt_model_switches(size_t *count);

/* Sets the switches a setting implies when the switch itself was not
 * given (exit_given, theta_m_given: 0): lambda != 0 gives exit = lambda,
 * exit_angle != 0 exit = angle, max_stress_angle != 0 theta_m = fixed, and
 * pressure = bekker-front exit = none.  The command line and scenario
 * files call it before tt_model_validate. */
TT_API void tt_model_settle_implied(tt_model *model, int exit_given, int theta_m_given);

/* Checks every value and every combination: a setting the chosen model
 * would not read (lambda without exit = lambda, an exit angle with
 * pressure = bekker-front, ...) is an error that names the conflict. */
TT_API tt_status tt_model_validate(const tt_model *model, tt_error *err);

/* Most quadrature nodes per segment the library supports. */
#define TT_MAX_NODES 64

#ifdef __cplusplus
}
#endif
#endif
