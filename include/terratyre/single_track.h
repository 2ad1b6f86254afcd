/* A steering vehicle: the planar single-track (bicycle) model with two
 * axles on the tyre model (docs/steering.md).
 *
 * Axes (ISO 8855): the body's x forward, y left, z up; psi the yaw angle
 * from the ground's X to the body's x, counter-clockwise seen from above.
 * States: position X, Y [m], yaw psi [rad], body speeds u (forward) and v
 * (left) [m/s], yaw rate r [rad/s], wheel speeds omega_front, omega_rear
 * [rad/s].  Each axle carries its static share of the weight (no load
 * transfer, no vertical dynamics: the tyres' sinkage is the load balance at
 * that share and the axle's slip and slip angle); its tyres_per_axle tyres
 * act alike.  The front axle steers by delta(t); the steering is ideal
 * (the aligning moment reaches the body through it).
 *
 *   m (du/dt - v r) = F_xf cos d - F_yf sin d + F_xr
 *   m (dv/dt + u r) = F_xf sin d + F_yf cos d + F_yr
 *   I_z dr/dt       = a (F_xf sin d + F_yf cos d) - b F_yr + M_zf + M_zr
 *   n I_w domega/dt = T - M   (each axle; M the soil's resisting torque)
 *
 * with each axle's forces in its wheel axes at its slip (from omega and
 * the speed along the wheel) and slip angle atan(v_y / |v_x|). */
#ifndef TERRATYRE_SINGLE_TRACK_H
#define TERRATYRE_SINGLE_TRACK_H

#include "terratyre/export.h"

#include <stddef.h>

#include "terratyre/contact.h"
#include "terratyre/param.h"
#include "terratyre/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tt_single_track {
    /* the vehicle */
    double mass;           /* total [kg] */
    double yaw_inertia;    /* I_z about the vertical through the centre of mass [kg m^2] */
    double cg_to_front;    /* a: centre of mass to the front axle [m] */
    double cg_to_rear;     /* b: centre of mass to the rear axle [m] */
    double wheel_inertia;  /* I_w, one wheel's spin inertia [kg m^2] */
    int tyres_per_axle;    /* n [-] */
    double gravity;        /* [m/s^2] */
    double slip_speed;     /* regularisation speed of slip and slip angle near standstill [m/s] */
    /* the inputs */
    double torque_front;   /* drive torque on the front axle [N m] */
    double torque_rear;    /* drive torque on the rear axle [N m] */
    double steer;          /* steering angle delta of the front wheels [rad], left positive */
    double steer_amplitude; /* a lane change: delta + A sin(2 pi (t - start) / period) ... [rad] */
    double steer_start;     /* ... for start <= t <= start + period [s] */
    double steer_period;    /* [s] (0 with no lane change) */
} tt_single_track;

/* A 1.6 t off-road car: a = 1.2 m, b = 1.4 m, I_z = 2500 kg m^2, two
 * tyres per axle of 1.2 kg m^2, 9.81 m/s^2, slip speed 0.01 m/s, no torque,
 * no steer. */
TT_API tt_single_track tt_single_track_default(void);

/* The numeric fields with units and ranges. */
TT_API const tt_param_info *tt_single_track_params(size_t *count);

TT_API tt_status tt_single_track_validate(const tt_single_track *st, tt_error *err);

/* The steering angle at time t [s]. */
TT_API double tt_single_track_steer(const tt_single_track *st, double t);

typedef struct tt_st_state {
    double t;                         /* [s] */
    double x, y, psi;                 /* [m], [m], [rad] */
    double u, v, r;                   /* [m/s], [m/s], [rad/s] */
    double omega_front, omega_rear;   /* [rad/s] */
    double work_in;                   /* the drive torques' work [J] */
    double dissipated;                /* the work the soil absorbed [J] */
} tt_st_state;

/* An axle at a state: its kinematics and its forces (axle totals, wheel axes). */
typedef struct tt_st_axle {
    double vx, vy;            /* the hub's speed along and across the wheel [m/s] */
    double slip, slip_angle;  /* [-], [rad] */
    double z0;                /* hub sinkage [m] */
    double Fx, Fy, Mz, M;     /* [N], [N], [N m], [N m] (M resists the spin) */
} tt_st_axle;

typedef struct tt_st_report {
    double steer;                 /* [rad] */
    tt_st_axle front, rear;
    double lateral_acceleration;  /* dv/dt + u r [m/s^2] */
    double kinetic_energy;        /* body and wheels [J] */
} tt_st_report;

/* What one run needs besides the vehicle. */
typedef struct tt_st_setup {
    const tt_terrain *soil;
    const tt_tyre *tyre;
    const tt_model *model;
    const tt_single_track *vehicle;
} tt_st_setup;

/* The axles' forces and the report at a state. */
TT_API tt_status tt_st_report_at(const tt_st_setup *setup, const tt_st_state *state, tt_st_report *out,
                                 tt_error *err);

/* Called at every output time with the state; non-zero stops the run. */
typedef int (*tt_st_row_fn)(void *ctx, const tt_st_state *state);

/* Integrates from *state to t_end [s] with the adaptive integrator at rtol
 * (atol = rtol in the states' units), handing row the state every `every`
 * seconds (from the continuous extension) and at the end.  *state ends at
 * the last time reached.  TT_IMMOBILISED when an axle cannot carry its load
 * within the sinkage limit.  evaluations (may be NULL) counts the
 * right-hand sides. */
/* One row of a single-track run, as `terratyre simulate` writes it and
 * terratyre.simulate returns it: the column names (TT_ST_COLUMNS of them,
 * units in the names, angles in degrees) and the values of state s with
 * its report r (tt_st_report_at). */
#define TT_ST_COLUMNS 26
TT_API const char *const *tt_st_column_names(void);
TT_API void tt_st_row_values(const tt_st_state *s, const tt_st_report *r, double values[TT_ST_COLUMNS]);

TT_API tt_status tt_st_run(const tt_st_setup *setup, tt_st_state *state, double t_end, double every, double rtol,
                           tt_st_row_fn row, void *ctx, long *evaluations, tt_error *err);

#ifdef __cplusplus
}
#endif
#endif
