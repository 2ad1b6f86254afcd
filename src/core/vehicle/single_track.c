/* The single-track vehicle: parameters, the axles' forces, the equations
 * of motion (terratyre/single_track.h). */
#include "vehicle/single_track_model.h"
#include "base/constants.h"

#include <math.h>
#include <stddef.h>

#include "base/error.h"
#include "terratyre/quarter_car.h"
#include "terratyre/sinkage.h"

#define FIELD(name) offsetof(tt_single_track, name)
static const tt_param_info params[] = {
    {"mass", "kg", FIELD(mass), 0.0, 1e7, TT_PARAM_LO_OPEN, "total mass", NULL, 0},
    {"yaw_inertia", "kg m^2", FIELD(yaw_inertia), 0.0, 1e9, TT_PARAM_LO_OPEN, "yaw inertia about the centre of mass",
     NULL, 0},
    {"cg_to_front", "m", FIELD(cg_to_front), 0.0, 100.0, TT_PARAM_LO_OPEN, "centre of mass to the front axle", NULL,
     0},
    {"cg_to_rear", "m", FIELD(cg_to_rear), 0.0, 100.0, TT_PARAM_LO_OPEN, "centre of mass to the rear axle", NULL, 0},
    {"wheel_inertia", "kg m^2", FIELD(wheel_inertia), 0.0, 1e6, TT_PARAM_LO_OPEN, "one wheel's spin inertia", NULL,
     0},
    {"tyres_per_axle", "-", FIELD(tyres_per_axle), 1, 16, TT_PARAM_INTEGER, "tyres on each axle", NULL, 0},
    {"gravity", "m/s^2", FIELD(gravity), 0.0, 100.0, TT_PARAM_LO_OPEN, "gravitational acceleration", NULL, 0},
    {"slip_speed", "m/s", FIELD(slip_speed), 0.0, 10.0, TT_PARAM_LO_OPEN,
     "regularisation speed of slip and slip angle near standstill", NULL, 0},
    {"torque_front", "N m", FIELD(torque_front), -1e7, 1e7, 0, "drive torque on the front axle", NULL, 0},
    {"torque_rear", "N m", FIELD(torque_rear), -1e7, 1e7, 0, "drive torque on the rear axle", NULL, 0},
    {"steer", "rad", FIELD(steer), -1.2, 1.2, 0, "steering angle of the front wheels, left positive", "deg",
     180.0 / TT_PI},
    {"steer_amplitude", "rad", FIELD(steer_amplitude), -1.2, 1.2, 0,
     "lane change: amplitude of one sine period of steer", "deg", 180.0 / TT_PI},
    {"steer_start", "s", FIELD(steer_start), 0.0, 1e9, 0, "lane change: its start", NULL, 0},
    {"steer_period", "s", FIELD(steer_period), 0.0, 1e9, 0, "lane change: its period (0: none)", NULL, 0},
};

tt_single_track tt_single_track_default(void)
{
    const tt_single_track st = {1600.0, 2500.0, 1.2, 1.4, 1.2, 2, 9.81, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    return st;
}

const tt_param_info *tt_single_track_params(size_t *count)
{
    if (count)
        *count = sizeof params / sizeof params[0];
    return params;
}

tt_status tt_single_track_validate(const tt_single_track *st, tt_error *err)
{
    const tt_status s = tt_param_check_all(params, sizeof params / sizeof params[0], st, err);
    if (s != TT_OK)
        return s;
    if (fabs(st->steer) + fabs(st->steer_amplitude) > 1.2) {
        tt_error_set(err, "steer %g deg and steer_amplitude %g deg together reach beyond 68.75 deg",
                     st->steer * 180.0 / TT_PI, st->steer_amplitude * 180.0 / TT_PI);
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

double tt_single_track_steer(const tt_single_track *st, double t)
{
    const double into = t - st->steer_start;
    if (!(st->steer_period > 0.0) || into < 0.0 || into > st->steer_period)
        return st->steer;
    return st->steer + st->steer_amplitude * sin(2.0 * TT_PI * into / st->steer_period);
}

/* One axle at wheel-frame speeds (vx, vy) and spin omega: the load balance
 * of one tyre at the axle's share, times the tyres.  *guess warm-starts
 * the sinkage (0: none) and is updated. */
tt_status tt_st_axle_forces(const tt_st_setup *s, double load, double vx, double vy, double omega, double *guess,
                            tt_st_axle *out, tt_error *err)
{
    const tt_single_track *st = s->vehicle;
    const int n = st->tyres_per_axle;
    const double slip = tt_slip_from_speeds(vx, omega, s->tyre->radius, st->slip_speed);
    const double beta = atan(vy / fmax(fabs(vx), st->slip_speed));
    tt_kinematics kin = tt_kinematics_at(0.0, slip);
    kin.slip_angle = beta;
    tt_sinkage sink;
    const tt_status status = tt_sinkage_solve_kin(s->soil, s->tyre, s->model, &kin, load / n, *guess, &sink, err);
    /* the pneumatic iteration leaves W with ~1e-10 of noise, so a warm
     * start can stop just outside the balance's 1e-10: near enough here */
    const int near = status == TT_NOT_CONVERGED && sink.contact.converged &&
                     fabs(sink.contact.W - load / n) <= 1e-8 * load / n;
    if (status != TT_OK && !near)
        return status;
    *guess = sink.z0;
    /* the compaction resistance resists motion: it fades to zero at
     * standstill below slip_speed, as on the quarter car, so a car at rest
     * is not pushed backwards by it */
    const double moving = fmin(1.0, fmax(-1.0, vx / st->slip_speed));
    const double fx = sink.contact.thrust - sink.contact.compaction * moving;
    *out = (tt_st_axle){vx, vy, slip, beta, sink.z0, n * fx, n * sink.contact.Fy, n * sink.contact.Mz,
                        n * sink.contact.M};
    return TT_OK;
}

tt_status tt_st_forces(const tt_st_setup *s, double t, const double *y, double *guesses, tt_st_axle *front,
                       tt_st_axle *rear, double *steer, tt_error *err)
{
    const tt_single_track *st = s->vehicle;
    const double L = st->cg_to_front + st->cg_to_rear, weight = st->mass * st->gravity;
    const double d = tt_single_track_steer(st, t), cd = cos(d), sd = sin(d);
    const double u = y[TT_ST_U], vf = y[TT_ST_V] + st->cg_to_front * y[TT_ST_R];
    *steer = d;
    tt_status status = tt_st_axle_forces(s, weight * st->cg_to_rear / L, u * cd + vf * sd, -u * sd + vf * cd,
                                         y[TT_ST_WF], &guesses[0], front, err);
    if (status == TT_OK)
        status = tt_st_axle_forces(s, weight * st->cg_to_front / L, u, y[TT_ST_V] - st->cg_to_rear * y[TT_ST_R],
                                   y[TT_ST_WR], &guesses[1], rear, err);
    return status;
}

tt_status tt_st_rhs(const tt_st_setup *s, double t, const double *y, double *dy, double *guesses, tt_st_report *rep,
                    tt_error *err)
{
    const tt_single_track *st = s->vehicle;
    tt_st_axle f, b;
    double d;
    const tt_status status = tt_st_forces(s, t, y, guesses, &f, &b, &d, err);
    if (status != TT_OK)
        return status;
    const double cd = cos(d), sd = sin(d), m = st->mass, iw = st->tyres_per_axle * st->wheel_inertia;
    const double fx = f.Fx * cd - f.Fy * sd + b.Fx, fy = f.Fx * sd + f.Fy * cd + b.Fy;
    const double u = y[TT_ST_U], v = y[TT_ST_V], r = y[TT_ST_R], psi = y[TT_ST_PSI];
    dy[TT_ST_X] = u * cos(psi) - v * sin(psi);
    dy[TT_ST_Y] = u * sin(psi) + v * cos(psi);
    dy[TT_ST_PSI] = r;
    dy[TT_ST_U] = fx / m + v * r;
    dy[TT_ST_V] = fy / m - u * r;
    dy[TT_ST_R] = (st->cg_to_front * (f.Fx * sd + f.Fy * cd) - st->cg_to_rear * b.Fy + f.Mz + b.Mz) / st->yaw_inertia;
    dy[TT_ST_WF] = (st->torque_front - f.M) / iw;
    dy[TT_ST_WR] = (st->torque_rear - b.M) / iw;
    dy[TT_ST_WORK] = st->torque_front * y[TT_ST_WF] + st->torque_rear * y[TT_ST_WR];
    /* the soil's share: what its torque takes from the spin less what its
     * forces and moments give the motion (each in the axle's own frame) */
    dy[TT_ST_SOIL] = f.M * y[TT_ST_WF] - f.Fx * f.vx - f.Fy * f.vy - f.Mz * r + b.M * y[TT_ST_WR] - b.Fx * b.vx -
                     b.Fy * b.vy - b.Mz * r;
    if (rep) {
        rep->steer = d;
        rep->front = f;
        rep->rear = b;
        rep->lateral_acceleration = fy / m;
        rep->kinetic_energy = 0.5 * m * (u * u + v * v) + 0.5 * st->yaw_inertia * r * r +
                              0.5 * iw * (y[TT_ST_WF] * y[TT_ST_WF] + y[TT_ST_WR] * y[TT_ST_WR]);
    }
    return TT_OK;
}

static const char *const column_names[TT_ST_COLUMNS] = {
    "t_s", "X_m", "Y_m", "psi_deg", "u_mps", "v_mps", "r_radps", "steer_deg", "ay_mps2", "omega_front_radps",
    "omega_rear_radps", "slip_front", "slip_rear", "beta_front_deg", "beta_rear_deg", "z0_front_m", "z0_rear_m",
    "Fx_front_N", "Fx_rear_N", "Fy_front_N", "Fy_rear_N", "Mz_front_Nm", "Mz_rear_Nm", "W_torque_J", "kinetic_J",
    "E_soil_J"};

const char *const *tt_st_column_names(void)
{
    return column_names;
}

void tt_st_row_values(const tt_st_state *s, const tt_st_report *r, double values[TT_ST_COLUMNS])
{
    const double deg = 180.0 / TT_PI;
    const double v[TT_ST_COLUMNS] = {
        s->t, s->x, s->y, s->psi * deg, s->u, s->v, s->r, r->steer * deg, r->lateral_acceleration, s->omega_front,
        s->omega_rear, r->front.slip, r->rear.slip, r->front.slip_angle * deg, r->rear.slip_angle * deg,
        r->front.z0, r->rear.z0, r->front.Fx, r->rear.Fx, r->front.Fy, r->rear.Fy, r->front.Mz, r->rear.Mz,
        s->work_in, r->kinetic_energy, s->dissipated};
    for (int k = 0; k < TT_ST_COLUMNS; ++k)
        values[k] = v[k];
}
