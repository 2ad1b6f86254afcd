/* Quarter car on the tyre model (MODEL.md section 11): coupled vertical
 * (wheel and body masses, suspension spring and damper, soil reaction) and
 * horizontal (vehicle speed with drag, wheel spin with applied torque)
 * dynamics.  The car description is const; the state is the caller's; a
 * step allocates nothing.  Vertical positions are measured downwards. */
#ifndef TERRATYRE_QUARTER_CAR_H
#define TERRATYRE_QUARTER_CAR_H

#include "terratyre/choice.h"
#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/contact.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tt_vehicle {
    double body_mass;        /* quarter-car body M_q [kg] */
    double wheel_mass;       /* wheel M_w [kg] */
    double spring;           /* suspension stiffness K_z [N/m] */
    double damper;           /* suspension damping C_z [N s/m] */
    double inertia;          /* wheel spin inertia I [kg m^2] */
    double air_density;      /* rho_air [kg/m^3] */
    double frontal_area;     /* A [m^2] */
    double drag_coefficient; /* C_d [-] */
    double gravity;          /* g [m/s^2] */
    double slip_speed;       /* regularisation speed of the slip near standstill [m/s] */
} tt_vehicle;

/* The report's Figure 17 and section 3.5.1: 500 kg, 60 kg, 30 kN/m,
 * 2.5 kN s/m, 1 kg m^2, 1.225 kg/m^3, 0.7 m^2, 0.4, 9.81 m/s^2; slip_speed
 * 0.01 m/s. */
TT_API tt_vehicle tt_vehicle_default(void);
TT_API const tt_param_info *tt_vehicle_params(size_t *count);
TT_API tt_status tt_vehicle_validate(const tt_vehicle *vehicle, tt_error *err);

#define TT_TORQUE_KIND_LIST(X) \
    X(TT_TORQUE_CONSTANT, "constant", "T = value") \
    X(TT_TORQUE_RAMP, "ramp", "T = value + rate t, capped at limit") \
    X(TT_TORQUE_SERIES, "series", "piecewise linear through (times, torques), held outside") \
    X(TT_TORQUE_TRACTION, "traction", "PI on slip: T = kp e + ki integral(e), e = target - slip, in [0, limit]")

typedef enum tt_torque_kind {
    TT_TORQUE_KIND_LIST(TT_CHOICE_ENUM)
} tt_torque_kind;
#define TT_TORQUE_KIND_COUNT TT_CHOICE_COUNT_OF(TT_TORQUE_KIND_LIST)

typedef struct tt_torque_input {
    tt_torque_kind kind;
    double value;          /* constant torque, or the ramp's start [N m] */
    double rate;           /* ramp slope [N m/s] */
    double limit;          /* ramp cap / controller's largest torque [N m] */
    const double *times;   /* series: ascending times [s] (caller-owned) */
    const double *torques; /* series: torques [N m] */
    size_t count;          /* series length, >= 1 */
    double target_slip;    /* controller target [-] */
    double kp;             /* controller proportional gain [N m] per unit slip */
    double ki;             /* controller integral gain [N m/s] per unit slip */
} tt_torque_input;

#define TT_QC_MODE_LIST(X) \
    X(TT_QC_COUPLED, "coupled", "the full model") \
    X(TT_QC_VERTICAL, "vertical", "vertical loop only: slip 0, no forward motion") \
    X(TT_QC_HORIZONTAL, "horizontal", "horizontal loop only: F_x = gain * slip, M_y = F_x r")

typedef enum tt_qc_mode {
    TT_QC_MODE_LIST(TT_CHOICE_ENUM)
} tt_qc_mode;
#define TT_QC_MODE_COUNT TT_CHOICE_COUNT_OF(TT_QC_MODE_LIST)

#define TT_WHEEL_TORQUE_LIST(X) \
    X(TT_WHEEL_TORQUE_SHEAR, "shear", "M_y = the shear torque M (default)") \
    X(TT_WHEEL_TORQUE_FX_R, "fx-r", "M_y = F_x r, the report's eq. 33")

typedef enum tt_wheel_torque {
    TT_WHEEL_TORQUE_LIST(TT_CHOICE_ENUM)
} tt_wheel_torque;
#define TT_WHEEL_TORQUE_COUNT TT_CHOICE_COUNT_OF(TT_WHEEL_TORQUE_LIST)

typedef struct tt_quarter_car {
    const tt_terrain *soil;
    const tt_tyre *tyre;
    const tt_model *model;
    tt_vehicle vehicle;
    tt_torque_input torque;
    tt_qc_mode mode;
    tt_wheel_torque wheel_torque;
    double horizontal_gain;    /* TT_QC_HORIZONTAL: F_x per unit slip [N] */
    double horizontal_sinkage; /* TT_QC_HORIZONTAL: the fixed hub sinkage reported [m] */
    double ground_slope;       /* alpha [rad], uphill positive, |alpha| < pi/2: x runs along the
                                * ground, the hub and body move normal to it, gravity pulls
                                * g sin(alpha) back and g cos(alpha) into the ground */
    const struct tt_path *path; /* the ground's profile and soil patches (terratyre/path.h), or
                                 * NULL for level ground of the car's own soil.  The contact is
                                 * evaluated against the local surface: the hub's depth normal
                                 * to it and the forces turned by its slope.  With a path the
                                 * vertical mode rolls at its initial speed. */
} tt_quarter_car;

#define TT_QC_RK4_STABILITY 2.785 /* RK4's stability limit on the negative real axis */
#define TT_QC_DIVERGENCE_WINDOW 50L
#define TT_QC_UNSTABLE_RUN 3L

/* State vector components. */
enum {
    TT_QC_X = 0,        /* distance travelled [m] */
    TT_QC_V,            /* forward speed [m/s] */
    TT_QC_OMEGA,        /* wheel angular speed [rad/s] */
    TT_QC_XW,           /* wheel hub position, down, = hub sinkage [m] */
    TT_QC_VW,           /* its rate [m/s] */
    TT_QC_XQ,           /* body position, down [m] */
    TT_QC_VQ,           /* its rate [m/s] */
    TT_QC_SLIP_INTEGRAL,/* integral of the controller's slip error [s] */
    TT_QC_W_TORQUE,     /* work of the applied torque [J] */
    TT_QC_W_GRAVITY,    /* work of gravity [J] */
    TT_QC_E_DRAG,       /* energy lost to drag [J] */
    TT_QC_E_DAMPER,     /* energy lost in the damper [J] */
    TT_QC_E_SOIL,       /* energy lost to the soil, M_y omega - F_x v + F_z x_w' [J] */
    TT_QC_STATES
};

/* What a run met that it could not make exact, counted instead of dropped. */
typedef struct tt_qc_counters {
    long contact_not_converged; /* contact evaluations that returned TT_NOT_CONVERGED */
    long pass_limit;            /* ... that used the model's pneumatic_max_passes */
    long passes;                /* pneumatic passes of all contact evaluations (the work) */
} tt_qc_counters;

/* Work of the error-controlled integrators, for reports. */
typedef struct tt_qc_work {
    long explicit_steps;           /* accepted Dormand-Prince steps */
    long implicit_steps;           /* accepted ROS34PW2 steps */
    long rejected_steps;           /* steps of either, rejected */
    long jacobians;                /* finite-difference Jacobians (a force evaluation per column) */
    long to_implicit, to_explicit; /* regime switches of the adaptive integrator */
} tt_qc_work;

/* r* at each of the four RK4 stages of the last steps, newest first: each
 * stage's next warm start is extrapolated from its own history, which
 * lies on a smooth curve in time where the chain from the stage before
 * does not (kept by tt_qc_step; cleared by tt_qc_init). */
#define TT_QC_STAGE_HISTORY 4
typedef struct tt_qc_stage_history {
    double r_star[4][TT_QC_STAGE_HISTORY]; /* [stage][0: the last step] [m] */
    int count;                             /* steps held, up to TT_QC_STAGE_HISTORY */
    double dt, t_end;                      /* their step [s] and the last one's end [s] */
} tt_qc_stage_history;

/* The last contact evaluations of the error-controlled integrators: hub
 * sinkage [m], slip [-] and r* [m], a ring of TT_QC_RECENT, for a warm start
 * from a local fit (warm_predictor.c; cleared by tt_qc_init). */
#define TT_QC_RECENT 12
typedef struct tt_qc_recent {
    double z[TT_QC_RECENT], slip[TT_QC_RECENT], r_star[TT_QC_RECENT];
    int count, next;
} tt_qc_recent;

typedef struct tt_qc_state {
    double t;                 /* time [s] */
    double y[TT_QC_STATES];
    double r_star;            /* warm start of the pneumatic iteration [m] */
    double r_star_slope;      /* ... and its slope (tt_contact.r_star_slope) [-] */
    long evaluations;         /* force evaluations so far */
    long evaluation_limit;    /* tt_qc_advance stops at this many (0: no limit) */
    long unstable_steps;      /* RK4 steps whose h*lambda passed the stability limit */
    long last_over_step;      /* latest step with h*lambda above the limit (from 1; 0 none) */
    long steps;               /* RK4 steps so far */
    long unstable_run;        /* consecutive steps with h*lambda above the limit */
    double max_h_lambda;      /* largest step x stiffness estimate seen [-] */
    tt_qc_counters counters;
    int stiff;                /* adaptive integrator's regime: 1 while the implicit method runs */
    tt_qc_work work;
    tt_qc_stage_history stages;
    tt_qc_recent recent;
} tt_qc_state;

/* Forces and derived values at a state. */
typedef struct tt_qc_output {
    double t, x, v, omega, slip;
    double hub_sinkage, soil_sinkage, body_position;
    double Fz, Fx, My, torque;   /* [N], [N], [N m], [N m] */
    double theta_f, theta_r;     /* [rad] */
    double efficiency;           /* DP v / (M omega) [-] */
    double kinetic, spring;      /* energies [J] */
    int in_contact;
    double ground;               /* the ground's height under the hub [m] (path) */
    double rut;                  /* depth of the rut the wheel leaves below it [m] */
    int patch;                   /* the soil patch under the hub (-1: the car's own soil) */
} tt_qc_output;

/* The hub's depth [m] below the local ground at state y: the contact's
 * hub sinkage, x_w on level ground, r minus the hub's clearance
 * (tt_path_clearance) on a path.  cos_a and sin_a (each may be NULL)
 * receive the cosine and sine of the ground's slope a at the nearest
 * ground point, by which the soil's forces are turned. */
TT_API double tt_qc_hub_depth(const tt_quarter_car *qc, const double *y, double *cos_a, double *sin_a);

TT_API tt_status tt_quarter_car_validate(const tt_quarter_car *qc, tt_error *err);

/* State at t = 0: speed v0 [m/s], wheel speed omega0 [rad/s], both masses at
 * zero with the spring at its free length (the report's initial values). */
TT_API void tt_qc_init(tt_qc_state *state, double v0, double omega0);

/* Slip [-] from speed v [m/s] and wheel speed omega [rad/s] on a wheel of
 * radius [m]: (r omega - v) / max(|r omega|, |v|, slip_speed), in [-1, 1]. */
TT_API double tt_slip_from_speeds(double v, double omega, double radius, double slip_speed);

/* The same for the car's tyre and regularisation speed. */
TT_API double tt_qc_slip(const tt_quarter_car *qc, double v, double omega);

/* The applied torque at time t [N m] for the state. */
TT_API double tt_qc_torque(const tt_quarter_car *qc, double t, const double *y);

/* One fixed step of dt [s] (classical Runge-Kutta 4).  Returns TT_OK;
 * TT_IMMOBILISED when the hub sinkage passes the limit (the state is the
 * step's end); TT_ERR_NONFINITE with the state left at the last good one.
 * Each step estimates the stiffness lambda from its stages (|k3 - k2| over
 * |y3 - y2|); a step with h lambda above RK4's real-axis stability limit
 * 2.785 for TT_QC_UNSTABLE_RUN steps in a row (one step's estimate is
 * unreliable where the forces have a kink, as at touch-down) is counted in
 * unstable_steps.  When any step above the limit precedes a sinkage past
 * the limit or a non-finite state (within TT_QC_DIVERGENCE_WINDOW steps),
 * the verdict is numerical, not physical: TT_ERR_DIVERGED, with the state
 * left at the last good one. */
TT_API tt_status tt_qc_step(const tt_quarter_car *qc, tt_qc_state *state, double dt, tt_error *err);

/* Advances to t_end with the adaptive integrator under relative and
 * absolute tolerances: Dormand-Prince 5(4) while the run is not stiff,
 * the linearly implicit ROS34PW2 (L-stable, finite-difference Jacobian)
 * while it is, switching by the stiffness each one measures; *h is the
 * step size to try and is updated.  Statuses as tt_qc_step, and
 * TT_NOT_CONVERGED (the state valid at its own time, before t_end) when
 * state->evaluation_limit is reached. */
TT_API tt_status tt_qc_advance(const tt_quarter_car *qc, tt_qc_state *state, double t_end, double rtol,
                        double atol, double *h, tt_error *err);

#define TT_INTEGRATOR_LIST(X)                                                                \
    X(TT_INTEGRATOR_RK4, "rk4", "classical Runge-Kutta 4 at a fixed step")                   \
    X(TT_INTEGRATOR_ADAPTIVE, "adaptive", "error control; Dormand-Prince 5(4), ROS34PW2 when stiff") \
    X(TT_INTEGRATOR_DP5, "dp5", "Dormand-Prince 5(4) only (explicit)")                         \
    X(TT_INTEGRATOR_ROSENBROCK, "rosenbrock", "ROS34PW2 only (linearly implicit, L-stable)")

typedef enum tt_integrator {
    TT_INTEGRATOR_LIST(TT_CHOICE_ENUM)
} tt_integrator;
#define TT_INTEGRATOR_COUNT TT_CHOICE_COUNT_OF(TT_INTEGRATOR_LIST)

/* How tt_qc_run integrates: RK4 with sub-steps no longer than step [s],
 * or an error-controlled method under rtol [-] and atol [state units]. */
typedef struct tt_qc_integrator {
    int adaptive; /* a tt_integrator (the name is historic) */
    double step, rtol, atol;
} tt_qc_integrator;

/* Advances the state from its time to t_end [s]; the library owns the time
 * (RK4: equal sub-steps, t0 + j dt, the end exactly).  *h is the adaptive
 * step to try (updated; unused by RK4).  Statuses as tt_qc_step and
 * tt_qc_advance. */
TT_API tt_status tt_qc_run(const tt_quarter_car *qc, tt_qc_state *state, double t_end,
                           const tt_qc_integrator *integrator, double *h, tt_error *err);

/* A row of output: the state at an output time; non-zero stops the run. */
typedef int (*tt_qc_row_fn)(void *ctx, const tt_qc_state *row);

/* tt_qc_run to t_end, handing on_row the state at t0 + k interval
 * (k = 1, 2, ...; the last row at t_end exactly, t0 the state's time).  The
 * error-controlled integrators give those states from their continuous
 * extensions (Dormand-Prince's of order 4, a cubic Hermite for ROS34PW2),
 * so the rows do not cut their steps; RK4 ends a sub-step on each row.
 * When the run stops early (immobilised) the rows before that time have
 * been handed on and the state is where it stopped.  [s] */
TT_API tt_status tt_qc_run_rows(const tt_quarter_car *qc, tt_qc_state *state, double t_end, double interval,
                                const tt_qc_integrator *integrator, double *h, tt_qc_row_fn on_row, void *ctx,
                                tt_error *err);

/* Forces and outputs at the current state. */
TT_API tt_status tt_qc_output_at(const tt_quarter_car *qc, const tt_qc_state *state, tt_qc_output *out,
                          tt_error *err);

/* One row of simulate's time series at the current state, for the
 * bindings: the CSV's columns (tt_qc_column_names: t_s, x_m, v_mps,
 * omega_radps, slip, hub_sinkage_m, soil_sinkage_m, body_position_m, Fz_N,
 * Fx_N, My_Nm, torque_Nm, theta_f_deg, theta_r_deg, efficiency, W_torque_J,
 * W_gravity_J, kinetic_J, spring_J, E_drag_J, E_damper_J, E_soil_J). */
enum { TT_QC_COLUMNS = 22 };
TT_API const char *const *tt_qc_column_names(void);
TT_API tt_status tt_qc_row_values(const tt_quarter_car *qc, const tt_qc_state *state, double values[TT_QC_COLUMNS],
                                  tt_error *err);

#ifdef __cplusplus
}
#endif
#endif
