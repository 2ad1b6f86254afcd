/* Calibration: least-squares fit of terrain parameters to measurements
 * (single-wheel runs, plate pressure-sinkage curves, shear-box curves),
 * with standard errors, correlations, bootstrap and cross-validation.
 * docs/calibration.md gives the formulation. */
#ifndef TERRATYRE_FIT_H
#define TERRATYRE_FIT_H

#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/model.h"
#include "terratyre/status.h"
#include "terratyre/terrain.h"
#include "terratyre/tyre.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a measured row is. */
#define TT_FIT_KIND_LIST(X)                                                                  \
    X(TT_FIT_WHEEL, "wheel", "single-wheel run: slip with load or hub sinkage")              \
    X(TT_FIT_PLATE, "plate", "plate test: pressure against sinkage (loading or unloading)")  \
    X(TT_FIT_SHEAR, "shear", "shear box: shear stress against displacement at a normal stress")

/* The loss on the standardised residuals r = (model - measured) / sigma. */
#define TT_FIT_LOSS_LIST(X)                                                                  \
    X(TT_FIT_LOSS_LINEAR, "linear", "sum r^2 (least squares)")                               \
    X(TT_FIT_LOSS_HUBER, "huber", "r^2 within the loss scale, linear beyond")               \
    X(TT_FIT_LOSS_SOFT_L1, "soft-l1", "2 s^2 (sqrt(1 + (r/s)^2) - 1), smooth Huber")         \
    X(TT_FIT_LOSS_CAUCHY, "cauchy", "s^2 log(1 + (r/s)^2), strong outlier rejection")

typedef enum tt_fit_kind { TT_FIT_KIND_LIST(TT_CHOICE_ENUM) } tt_fit_kind;
#define TT_FIT_KIND_COUNT TT_CHOICE_COUNT_OF(TT_FIT_KIND_LIST)
typedef enum tt_fit_loss { TT_FIT_LOSS_LIST(TT_CHOICE_ENUM) } tt_fit_loss;
#define TT_FIT_LOSS_COUNT TT_CHOICE_COUNT_OF(TT_FIT_LOSS_LIST)

/* The quantities a row can be fitted to. */
#define TT_FIT_TARGET_LIST(X)                                                                \
    X(TT_TARGET_DP, "DP", "drawbar pull [N] (wheel)")                                        \
    X(TT_TARGET_TORQUE, "torque", "driving torque M [N m] (wheel)")                          \
    X(TT_TARGET_SINKAGE, "sinkage", "hub sinkage z0 [m] (wheel rows with a load)")           \
    X(TT_TARGET_LOAD, "load", "vertical load W [N] (wheel rows with a sinkage)")             \
    X(TT_TARGET_PRESSURE, "pressure", "plate pressure p [Pa] (plate)")                       \
    X(TT_TARGET_SHEAR, "shear", "shear stress tau [Pa] (shear box)")                         \
    X(TT_TARGET_FY, "Fy", "lateral force F_y [N] (wheel, ISO 8855: left positive)")

typedef enum tt_fit_target { TT_FIT_TARGET_LIST(TT_CHOICE_ENUM) } tt_fit_target;
#define TT_TARGET_COUNT TT_CHOICE_COUNT_OF(TT_FIT_TARGET_LIST)

#define TT_FIT_MAX_PARAMS 16

/* One measured row.  Inputs by kind:
 *   wheel: slip and slip angle, and load (sinkage solved) or, with load
 *          NaN, sinkage
 *   plate: width and sinkage; unload_from NaN on the loading curve, else
 *          the sinkage z_u [m] where unloading began (Wong's line
 *          p = k z_u^n - (k0 + Au z_u)(z_u - z))
 *   shear: normal stress and displacement
 * measured[t] is NaN for a quantity that is not a target; sigma[t] > 0 is
 * its standard deviation (the residual is divided by it). */
typedef struct tt_fit_row {
    tt_fit_kind kind;
    int group;           /* test condition, >= 0: cross-validation leaves one group out */
    int line;            /* line in its data file, for messages (0: none) */
    double slip;         /* [-], wheel, in [-1, 1]: of the velocity's part along the heading */
    double slip_angle;   /* beta [rad], wheel (ISO 8855, terratyre/contact.h); 0 straight ahead */
    double load;         /* [N], wheel */
    double sinkage;      /* [m], wheel (when load is NaN) and plate */
    double width;        /* plate width b [m] */
    double unload_from;  /* z_u [m], plate unloading rows */
    double normal;       /* normal stress sigma [Pa], shear */
    double displacement; /* shear displacement j [m], shear */
    double measured[TT_TARGET_COUNT];
    double sigma[TT_TARGET_COUNT];
} tt_fit_row;

/* A row with every input and target NaN (the slip angle 0) and every sigma 1. */
TT_API tt_fit_row tt_fit_row_empty(tt_fit_kind kind);

/* The wheel-frame slip of a run under slip angle beta [rad] from its
 * measured speeds: the hub's travel speed V [m/s] (the carriage's, along
 * its travel) and the rim speed r omega [m/s].  Along the heading the hub
 * moves at V cos(beta): driving 1 - V cos(beta) / (r omega) when r omega >=
 * V cos(beta), else braking r omega / (V cos(beta)) - 1 (-1 locked); the
 * same as a slip column formed from V itself (the total speed) only at
 * beta = 0 (docs/steering.md). */
TT_API double tt_fit_wheel_frame_slip(double travel_speed, double rim_speed, double slip_angle);

/* A data file's slip angle [deg] as a row's slip angle [rad]. */
TT_API double tt_fit_slip_angle_rad(double degrees);

/* The columns a fit reads from a data file: the enum name, the key (as in
 * the CLI's --columns KEY=HEADER and terratyre.fit's columns=) and the
 * header names a file may use for it, comma-separated. */
#define TT_FIT_COLUMN_LIST(X)                                                                    \
    X(COL_SLIP, "slip", "slip")                                                               \
    X(COL_LOAD, "load", "load_N,load,W_N")                                                    \
    X(COL_SINKAGE, "sinkage", "sinkage_m,sinkage,z0_m,z_m")                                   \
    X(COL_WIDTH, "width", "width_m,plate_width_m,width")                                      \
    X(COL_UNLOAD_FROM, "unload_from", "unload_from_m,z_u_m,unload_from")                      \
    X(COL_NORMAL, "normal", "normal_stress_Pa,sigma_Pa,normal")                               \
    X(COL_DISPLACEMENT, "displacement", "displacement_m,j_m,displacement")                    \
    X(COL_GROUP, "group", "condition,group")                                                  \
    X(COL_SLIP_ANGLE, "slip_angle", "slip_angle_deg,slip_angle")                              \
    X(COL_TRAVEL_SPEED, "travel_speed", "carriage_speed_m_s,travel_speed_m_s,travel_speed")   \
    X(COL_RIM_SPEED, "rim_speed", "rim_speed_m_s,rim_speed")                                  \
    X(COL_DP, "DP", "drawbar_pull_N,DP_N,Fx_N,DP")                                            \
    X(COL_TORQUE, "torque", "torque_Nm,M_Nm,torque")                                          \
    X(COL_PRESSURE, "pressure", "pressure_Pa,p_Pa,pressure")                                  \
    X(COL_SHEAR, "shear", "shear_stress_Pa,tau_Pa,shear")                                     \
    X(COL_FY, "Fy", "Fy_N,lateral_force_N,Fy")                                                \
    X(COL_DP_STD, "DP_std", "drawbar_pull_std_N,DP_std_N,Fx_std_N,DP_std")                    \
    X(COL_TORQUE_STD, "torque_std", "torque_std_Nm,M_std_Nm,torque_std")                      \
    X(COL_SINKAGE_STD, "sinkage_std", "sinkage_std_m,sinkage_std")                            \
    X(COL_LOAD_STD, "load_std", "load_std_N,load_std")                                        \
    X(COL_PRESSURE_STD, "pressure_std", "pressure_std_Pa,pressure_std")                       \
    X(COL_SHEAR_STD, "shear_std", "shear_stress_std_Pa,tau_std_Pa,shear_std")                 \
    X(COL_FY_STD, "Fy_std", "Fy_std_N,Fy_std")


/* The table above, for bindings: count entries of key and aliases. */
typedef struct tt_fit_column {
    const char *key, *aliases;
} tt_fit_column;
TT_API const tt_fit_column *tt_fit_columns(size_t *count);

/* Each target's sigma where rows give none (sigma NaN): asked[t] over every
 * row when not NaN (asked may be NULL), else the pooled scatter of repeated
 * conditions (rows of one group, groups 0 .. group_count - 1), else 1 when
 * it is the only target.  TT_ERR_INVALID (said) when several targets leave
 * one without a way to be weighed, since their units differ.  origin[t]
 * says how each target's sigma was set ("" for targets no row gives). */
TT_API tt_status tt_fit_fill_sigmas(tt_fit_row *rows, size_t count, int group_count,
                                    const double asked[TT_TARGET_COUNT], char origin[TT_TARGET_COUNT][96],
                                    tt_error *err);

/* 1 if a row of this kind (and input) predicts target t. */
TT_API int tt_fit_row_has_target(const tt_fit_row *row, tt_fit_target t);

/* Checks a row's inputs and the targets it gives (with their sigmas); the
 * message names the value.  (tt_fit_run also wants at least one target.) */
TT_API tt_status tt_fit_row_check(const tt_fit_row *row, tt_error *err);

typedef struct tt_fit_problem {
    const tt_fit_row *rows;
    size_t row_count;
    tt_terrain start;   /* starting values; fields not fitted are held at these */
    tt_tyre tyre;       /* the wheel of wheel rows */
    tt_model model;     /* the model of wheel rows */
    const char *params[TT_FIT_MAX_PARAMS]; /* keys of tt_terrain_params() to fit */
    int param_count;
    double lower[TT_FIT_MAX_PARAMS]; /* bounds [SI]; NaN: the parameter table's */
    double upper[TT_FIT_MAX_PARAMS];
    tt_fit_loss loss;
    double loss_scale;  /* s of the robust losses, in standardised residuals [-] */
    int starts;         /* 1: the start only; N: also N - 1 quasi-random starts */
    unsigned long long seed; /* of the starts and of the bootstrap */
    int max_iterations; /* Levenberg-Marquardt iterations per start */
    int absolute_sigma; /* 1: the sigmas are true standard deviations; 0: scale the
                         * covariance by the reduced chi-square */
} tt_fit_problem;

/* Defaults: linear loss, scale 1, 8 starts, seed 1, 200 iterations,
 * relative sigma.  rows, start, tyre, model and params are to be set. */
TT_API tt_fit_problem tt_fit_problem_default(void);

/* What a converged fit may still say about itself (tt_fit_result.warnings). */
enum {
    TT_FIT_WARN_CHI2 = 1u << 0,         /* reduced chi-square above TT_FIT_CHI2_WARN */
    TT_FIT_WARN_AT_BOUND = 1u << 1,     /* a value held at a bound of its range */
    TT_FIT_WARN_UNIDENTIFIED = 1u << 2, /* the Jacobian is rank deficient: some values unidentified */
    TT_FIT_WARN_POOR = 1u << 3          /* a value's standard error above half the value */
};
#define TT_FIT_CHI2_WARN 10.0    /* reduced chi-square "far above 1" */
#define TT_FIT_RANK_CUTOFF 1e-12 /* eigenvalues of the scaled normal matrix below this times the
                                  * largest are directions the data do not fix */

typedef struct tt_fit_result {
    tt_terrain soil;                    /* start with the fitted values in */
    double value[TT_FIT_MAX_PARAMS];    /* fitted values [SI] in problem order */
    double std_error[TT_FIT_MAX_PARAMS];
    double covariance[TT_FIT_MAX_PARAMS * TT_FIT_MAX_PARAMS]; /* row-major, SI */
    double correlation[TT_FIT_MAX_PARAMS * TT_FIT_MAX_PARAMS];
    int at_bound[TT_FIT_MAX_PARAMS];    /* -1 lower, +1 upper, 0 inside */
    double chi2;            /* sum of squared standardised residuals */
    double cost;            /* the loss at the optimum */
    int residual_count;     /* targets fitted (rows x targets given) */
    int dof;                /* residual_count - param_count */
    double rmse[TT_TARGET_COUNT];  /* of model - measured, in the target's unit */
    int target_rows[TT_TARGET_COUNT];
    double condition;       /* of the scaled normal matrix: large = poorly identified */
    int iterations;         /* of the winning start */
    long evaluations;       /* model evaluations (rows) over every start */
    int starts_run, starts_agreeing; /* starts within 1e-6 of the best cost */
    int converged;          /* 1: the winning start met the tolerances */
    char message[256];      /* how the winning start stopped */
    unsigned warnings;      /* TT_FIT_WARN_* */
    int unidentified[TT_FIT_MAX_PARAMS]; /* 1: in a direction the data do not fix; its standard
                                          * error is INFINITY */
} tt_fit_result;

/* The fit's warnings as text, one line each ('\n' between), into buf of
 * size bytes ("" when there are none); returns how many there are. */
TT_API int tt_fit_warnings_text(const tt_fit_problem *problem, const tt_fit_result *result, char *buf,
                                size_t size);

/* Fits.  TT_OK when converged; TT_NOT_CONVERGED with the best point found
 * (out filled, message says why); an error when the problem is invalid (a
 * row or parameter named) or no start could be evaluated. */
TT_API tt_status tt_fit_run(const tt_fit_problem *problem, tt_fit_result *out, tt_error *err);

/* The model's value of every target of row for soil (NaN where the row
 * has no such quantity).  The same evaluation the fit uses. */
TT_API tt_status tt_fit_predict(const tt_fit_problem *problem, const tt_terrain *soil,
                                const tt_fit_row *row, double prediction[TT_TARGET_COUNT],
                                tt_error *err);

/* Bootstrap over rows: samples refits on rows drawn with replacement,
 * each from the optimum.  std_error[j] is the spread of parameter j;
 * *failed counts refits that did not converge (left out). */
TT_API tt_status tt_fit_bootstrap(const tt_fit_problem *problem, const tt_fit_result *fit,
                                  int samples, double std_error[TT_FIT_MAX_PARAMS], int *failed,
                                  tt_error *err);

/* Leave-one-group-out: for each group, refits without its rows (from the
 * optimum) and predicts them.  prediction has row_count * TT_TARGET_COUNT
 * entries; rmse[t] is the prediction error per target over the rows
 * predicted.  A left-out row the refit cannot evaluate (a wheel it
 * predicts immobilised) gets NaN and is counted in *unpredicted. */
TT_API tt_status tt_fit_cross_validate(const tt_fit_problem *problem, const tt_fit_result *fit,
                                       double *prediction, double rmse[TT_TARGET_COUNT],
                                       int *unpredicted, tt_error *err);

/* A prediction with its uncertainty from the covariance of fitted values. */
typedef struct tt_fit_band {
    double value[TT_TARGET_COUNT]; /* at the fitted values (NaN: not predicted) */
    double std[TT_TARGET_COUNT];   /* standard deviation */
    double lower[TT_TARGET_COUNT]; /* 95 % band: value -+ 1.96 std (linearised), */
    double upper[TT_TARGET_COUNT]; /* or the 2.5 and 97.5 percentiles (sampled) */
    int samples;                   /* draws evaluated (0 when linearised) */
    int failed;                    /* draws the model could not evaluate (outside a
                                    * parameter's range, or a wheel immobilised) */
} tt_fit_band;

/* The band of row's predictions (wheel, plate or shear) when the values
 * params[0..count-1] of soil (SI) carry covariance (count x count,
 * row-major, SI): linearised by differences over a thousandth of each
 * standard deviation when samples is 0, else from samples draws of the
 * multivariate normal (seeded, so the same every run). */
TT_API tt_status tt_fit_band_predict(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                                     const char *const *params, int count, const double *covariance,
                                     const tt_fit_row *row, int samples, unsigned long long seed,
                                     tt_fit_band *out, tt_error *err);

TT_API const char *tt_fit_kind_name(tt_fit_kind kind);
TT_API const char *tt_fit_loss_name(tt_fit_loss loss);
TT_API const char *tt_fit_target_name(tt_fit_target target);

#ifdef __cplusplus
}
#endif
#endif
