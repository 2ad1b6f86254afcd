/* Model configuration: which of the report's stages are switched on, and
 * the numerical settings (MODEL.md sections 5-10). */
#ifndef TERRATYRE_MODEL_H
#define TERRATYRE_MODEL_H

#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/param.h"
#include "terratyre/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum tt_pressure_distribution {
    TT_PRESSURE_BEKKER_FRONT = 0,  /* p(z) on [0, theta_f], nothing behind BDC */
    TT_PRESSURE_BEKKER_RETURN = 1, /* plus elastic unloading behind BDC */
    TT_PRESSURE_WONG_REECE = 2     /* shifted maximum at theta_m (S 6-9) */
} tt_pressure_distribution;

typedef enum tt_exit_angle {
    TT_EXIT_NONE = 0,   /* theta_r = 0 */
    TT_EXIT_RETURN = 1, /* closed form from k0/Au elastic return */
    TT_EXIT_LAMBDA = 2  /* theta_r = acos(1 - lambda z0 / r) */
} tt_exit_angle;

typedef enum tt_theta_m_reference {
    TT_THETA_M_TOTAL = 0, /* (c1 + c2 i)(theta_f + theta_r) - theta_r (the report) */
    TT_THETA_M_ENTRY = 1  /* (c1 + c2 i) theta_f (classic Wong-Reece) */
} tt_theta_m_reference;

typedef enum tt_base_shear {
    TT_BASE_SHEAR_JANOSI = 0, /* soil-on-soil with the Janosi factor */
    TT_BASE_SHEAR_LITERAL = 1 /* the report's S 16: c + p tan(phi), no factor */
} tt_base_shear;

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
} tt_model;

/* The report's stages, cumulative. */
typedef enum tt_stage {
    TT_STAGE_FRONT = 0,     /* Bekker front only, rigid, no tread */
    TT_STAGE_RETURN = 1,    /* Bekker with elastic return */
    TT_STAGE_WONG_REECE = 2,/* Wong-Reece shifted maximum, return exit */
    TT_STAGE_TREAD = 3,     /* + lugs (Harnisch) */
    TT_STAGE_PNEUMATIC = 4  /* + pneumatic substitute circle: the full model */
} tt_stage;
#define TT_STAGE_COUNT 5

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

/* Numeric fields of tt_model with ranges (enums and switches are not in it). */
TT_API const tt_param_info *tt_model_params(size_t *count);

TT_API tt_status tt_model_validate(const tt_model *model, tt_error *err);

/* Most quadrature nodes per segment the library supports. */
#define TT_MAX_NODES 64

#ifdef __cplusplus
}
#endif
#endif
