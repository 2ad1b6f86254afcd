/* Quarter car (MODEL.md section 11): equations of motion, the fixed-step
 * Runge-Kutta 4 step and the adaptive Dormand-Prince 5(4) integrator.
 * The work and loss integrals are carried as extra states, so the energy
 * books are closed by the same integrator that moves the car. */
#include "terratyre/quarter_car.h"

#include <math.h>
#include <string.h>

#include "error.h"

#define FIELD(name) offsetof(tt_vehicle, name)

static const tt_param_info params[] = {
    {"body_mass", "kg", FIELD(body_mass), 0.0, 1e6, TT_PARAM_LO_OPEN, "quarter-car body mass M_q", NULL, 0},
    {"wheel_mass", "kg", FIELD(wheel_mass), 0.0, 1e6, TT_PARAM_LO_OPEN, "wheel mass M_w", NULL, 0},
    {"spring", "N/m", FIELD(spring), 0.0, 1e9, TT_PARAM_LO_OPEN, "suspension stiffness K_z", NULL, 0},
    {"damper", "N s/m", FIELD(damper), 0.0, 1e8, 0, "suspension damping C_z", NULL, 0},
    {"inertia", "kg m^2", FIELD(inertia), 0.0, 1e4, TT_PARAM_LO_OPEN, "wheel spin inertia I", NULL, 0},
    {"air_density", "kg/m^3", FIELD(air_density), 0.0, 100.0, 0, "air density", NULL, 0},
    {"frontal_area", "m^2", FIELD(frontal_area), 0.0, 100.0, 0, "frontal area A", NULL, 0},
    {"drag_coefficient", "-", FIELD(drag_coefficient), 0.0, 10.0, 0, "drag coefficient C_d", NULL, 0},
    {"gravity", "m/s^2", FIELD(gravity), 0.0, 100.0, 0, "gravitational acceleration", NULL, 0},
    {"slip_speed", "m/s", FIELD(slip_speed), 0.0, 10.0, TT_PARAM_LO_OPEN,
     "speed below which the slip is regularised", NULL, 0},
};

tt_vehicle tt_vehicle_default(void)
{
    const tt_vehicle v = {
        .body_mass = 500.0,
        .wheel_mass = 60.0,
        .spring = 30e3,
        .damper = 2.5e3,
        .inertia = 1.0,
        .air_density = 1.225,
        .frontal_area = 0.7,
        .drag_coefficient = 0.4,
        .gravity = 9.81,
        .slip_speed = 0.01,
    };
    return v;
}

const tt_param_info *tt_vehicle_params(size_t *count)
{
    if (count)
        *count = sizeof params / sizeof params[0];
    return params;
}

tt_status tt_vehicle_validate(const tt_vehicle *vehicle, tt_error *err)
{
    return tt_param_check_all(params, sizeof params / sizeof params[0], vehicle, err);
}

static tt_status validate_torque(const tt_torque_input *in, tt_error *err)
{
    if (!isfinite(in->value) || !isfinite(in->rate) || !isfinite(in->target_slip) ||
        !isfinite(in->kp) || !isfinite(in->ki)) {
        tt_error_set(err, "torque input values must be finite numbers");
        return TT_ERR_INVALID;
    }
    switch (in->kind) {
    case TT_TORQUE_CONSTANT:
        return TT_OK;
    case TT_TORQUE_RAMP:
    case TT_TORQUE_TRACTION:
        if (!(in->limit > 0.0) || !isfinite(in->limit)) {
            tt_error_set(err, "torque limit = %g N m must be a positive finite torque", in->limit);
            return TT_ERR_INVALID;
        }
        if (in->kind == TT_TORQUE_TRACTION && !(in->target_slip > -1.0 && in->target_slip < 1.0)) {
            tt_error_set(err, "target slip = %g is outside (-1, 1)", in->target_slip);
            return TT_ERR_INVALID;
        }
        return TT_OK;
    case TT_TORQUE_SERIES:
        if (in->count < 1 || !in->times || !in->torques) {
            tt_error_set(err, "a torque series needs at least one (time, torque) point");
            return TT_ERR_INVALID;
        }
        for (size_t i = 0; i < in->count; ++i) {
            if (!isfinite(in->times[i]) || !isfinite(in->torques[i])) {
                tt_error_set(err, "torque series point %zu is not finite", i + 1);
                return TT_ERR_INVALID;
            }
            if (i > 0 && !(in->times[i] > in->times[i - 1])) {
                tt_error_set(err, "torque series times must increase: point %zu (t = %g s) follows t = %g s",
                             i + 1, in->times[i], in->times[i - 1]);
                return TT_ERR_INVALID;
            }
        }
        return TT_OK;
    }
    tt_error_set(err, "torque kind %d is not constant, ramp, series or traction", (int)in->kind);
    return TT_ERR_INVALID;
}

tt_status tt_quarter_car_validate(const tt_quarter_car *qc, tt_error *err)
{
    tt_status st = tt_terrain_validate(qc->soil, err);
    if (st == TT_OK)
        st = tt_tyre_validate(qc->tyre, err);
    if (st == TT_OK)
        st = tt_model_validate(qc->model, err);
    if (st == TT_OK)
        st = tt_vehicle_validate(&qc->vehicle, err);
    if (st == TT_OK)
        st = validate_torque(&qc->torque, err);
    if (st != TT_OK)
        return st;
    if ((unsigned)qc->mode > TT_QC_HORIZONTAL || (unsigned)qc->wheel_torque > TT_WHEEL_TORQUE_FX_R) {
        tt_error_set(err, "unknown quarter-car mode or wheel torque setting");
        return TT_ERR_INVALID;
    }
    if (!(qc->horizontal_gain >= 0.0) || !isfinite(qc->horizontal_gain) ||
        !(qc->horizontal_sinkage >= 0.0 && qc->horizontal_sinkage <= qc->tyre->radius)) {
        tt_error_set(err, "horizontal gain = %g N must be >= 0 and horizontal sinkage = %g m in [0, r]",
                     qc->horizontal_gain, qc->horizontal_sinkage);
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

void tt_qc_init(tt_qc_state *state, double v0, double omega0)
{
    memset(state, 0, sizeof *state);
    state->y[TT_QC_V] = v0;
    state->y[TT_QC_OMEGA] = omega0;
}

double tt_slip_from_speeds(double v, double omega, double radius, double slip_speed)
{
    /* (r omega - v) over the larger speed: 1 - v/(r omega) when driving,
     * r omega / v - 1 when braking (MODEL.md 4); never below slip_speed */
    const double rw = radius * omega;
    const double scale = fmax(fmax(fabs(rw), fabs(v)), slip_speed);
    const double slip = (rw - v) / scale;
    return fmin(1.0, fmax(-1.0, slip));
}

double tt_qc_slip(const tt_quarter_car *qc, double v, double omega)
{
    return tt_slip_from_speeds(v, omega, qc->tyre->radius, qc->vehicle.slip_speed);
}

static double series_torque(const tt_torque_input *in, double t)
{
    if (t <= in->times[0])
        return in->torques[0];
    if (t >= in->times[in->count - 1])
        return in->torques[in->count - 1];
    size_t lo = 0, hi = in->count - 1;
    while (hi - lo > 1) {
        const size_t mid = (lo + hi) / 2;
        if (in->times[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    const double f = (t - in->times[lo]) / (in->times[hi] - in->times[lo]);
    return in->torques[lo] + f * (in->torques[hi] - in->torques[lo]);
}

/* controller torque before clamping */
static double traction_demand(const tt_quarter_car *qc, const double *y, double slip)
{
    const tt_torque_input *in = &qc->torque;
    return in->kp * (in->target_slip - slip) + in->ki * y[TT_QC_SLIP_INTEGRAL];
}

static double torque_at(const tt_quarter_car *qc, double t, const double *y, double slip)
{
    const tt_torque_input *in = &qc->torque;
    switch (in->kind) {
    case TT_TORQUE_CONSTANT:
        return in->value;
    case TT_TORQUE_RAMP:
        return fmin(in->value + in->rate * t, in->limit);
    case TT_TORQUE_SERIES:
        return series_torque(in, t);
    case TT_TORQUE_TRACTION:
        return fmin(fmax(traction_demand(qc, y, slip), 0.0), in->limit);
    }
    return 0.0;
}

double tt_qc_torque(const tt_quarter_car *qc, double t, const double *y)
{
    return torque_at(qc, t, y, tt_qc_slip(qc, y[TT_QC_V], y[TT_QC_OMEGA]));
}

typedef struct forces {
    double slip, Fz, Fx, My, torque, drag;
    tt_contact contact;
    int in_contact;
} forces;

/* Right-hand side.  r_star is the warm start, updated. */
static tt_status derivatives(const tt_quarter_car *qc, double t, const double *y, double *r_star,
                             double *dy, forces *f, tt_error *err)
{
    const tt_vehicle *veh = &qc->vehicle;
    const double r = qc->tyre->radius;
    memset(f, 0, sizeof *f);
    f->slip = qc->mode == TT_QC_VERTICAL ? 0.0 : tt_qc_slip(qc, y[TT_QC_V], y[TT_QC_OMEGA]);
    const double xw = y[TT_QC_XW];
    if (qc->mode == TT_QC_HORIZONTAL) {
        f->Fx = qc->horizontal_gain * f->slip;
        f->My = f->Fx * r;
    } else if (xw > 0.0) {
        if (!(xw <= r)) {
            tt_error_set(err, "hub sinkage %g m passed the tyre radius at t = %g s", xw, t);
            return TT_IMMOBILISED;
        }
        const tt_status st = tt_contact_eval_warm(qc->soil, qc->tyre, qc->model, xw, f->slip,
                                                  *r_star, &f->contact, err);
        if (st < 0)
            return st;
        f->in_contact = 1;
        f->Fz = f->contact.W;
        /* The compaction resistance resists motion: below slip_speed it fades
         * to zero at standstill (and turns for backward motion), so a wheel
         * spinning with negative drawbar pull stalls the car instead of
         * driving it backwards.  DP = thrust - compaction above that. */
        const double v_now = y[TT_QC_V];
        const double moving = fmin(1.0, fmax(-1.0, v_now / qc->vehicle.slip_speed));
        f->Fx = f->contact.thrust - f->contact.compaction * moving;
        f->My = qc->wheel_torque == TT_WHEEL_TORQUE_SHEAR ? f->contact.M : f->contact.DP * r;
        if (f->contact.r_star > r)
            *r_star = f->contact.r_star;
    }
    const double v = y[TT_QC_V], w = y[TT_QC_OMEGA];
    const double vw = y[TT_QC_VW], vq = y[TT_QC_VQ];
    const double mass = veh->body_mass + veh->wheel_mass;
    f->drag = 0.5 * veh->air_density * veh->frontal_area * veh->drag_coefficient * v * fabs(v);
    f->torque = torque_at(qc, t, y, f->slip);

    memset(dy, 0, TT_QC_STATES * sizeof dy[0]);
    if (qc->mode != TT_QC_VERTICAL) {
        dy[TT_QC_X] = v;
        dy[TT_QC_V] = (f->Fx - f->drag) / mass;
        dy[TT_QC_OMEGA] = (f->torque - f->My) / veh->inertia;
    } else {
        f->torque = 0.0; /* no spin, no forward motion */
    }
    if (qc->mode != TT_QC_HORIZONTAL) {
        const double stretch = y[TT_QC_XW] - y[TT_QC_XQ];
        dy[TT_QC_XW] = vw;
        dy[TT_QC_VW] = (veh->wheel_mass * veh->gravity - f->Fz - veh->spring * stretch -
                        veh->damper * (vw - vq)) / veh->wheel_mass;
        dy[TT_QC_XQ] = vq;
        dy[TT_QC_VQ] = (veh->body_mass * veh->gravity + veh->spring * stretch -
                        veh->damper * (vq - vw)) / veh->body_mass;
    }
    if (qc->torque.kind == TT_TORQUE_TRACTION) {
        /* conditional integration: no wind-up while the torque is saturated */
        const double e = qc->torque.target_slip - f->slip;
        const double demand = traction_demand(qc, y, f->slip);
        const int saturated = (demand >= qc->torque.limit && e > 0.0) || (demand <= 0.0 && e < 0.0);
        dy[TT_QC_SLIP_INTEGRAL] = saturated ? 0.0 : e;
    }
    dy[TT_QC_W_TORQUE] = f->torque * (qc->mode == TT_QC_VERTICAL ? 0.0 : w);
    dy[TT_QC_W_GRAVITY] = veh->gravity * (veh->wheel_mass * dy[TT_QC_XW] + veh->body_mass * dy[TT_QC_XQ]);
    dy[TT_QC_E_DRAG] = f->drag * dy[TT_QC_X];
    dy[TT_QC_E_DAMPER] = veh->damper * (dy[TT_QC_XW] - dy[TT_QC_XQ]) * (dy[TT_QC_XW] - dy[TT_QC_XQ]);
    dy[TT_QC_E_SOIL] = qc->mode == TT_QC_VERTICAL ? f->Fz * vw
                                                  : f->My * w - f->Fx * v + f->Fz * dy[TT_QC_XW];
    for (int i = 0; i < TT_QC_STATES; ++i) {
        if (!isfinite(dy[i])) {
            tt_error_set(err, "the state derivative is not finite at t = %g s", t);
            return TT_ERR_NONFINITE;
        }
    }
    return TT_OK;
}

static int finite_state(const double *y)
{
    for (int i = 0; i < TT_QC_STATES; ++i)
        if (!isfinite(y[i]))
            return 0;
    return 1;
}

static tt_status check_immobilised(const tt_quarter_car *qc, const tt_qc_state *s, tt_error *err)
{
    const double limit = qc->model->sinkage_limit * qc->tyre->radius;
    if (qc->mode != TT_QC_HORIZONTAL && s->y[TT_QC_XW] > limit) {
        tt_error_set(err, "immobilised at t = %.6g s: hub sinkage %.6g m passed the limit %.6g m "
                          "(speed %.6g m/s)",
                     s->t, s->y[TT_QC_XW], limit, s->y[TT_QC_V]);
        return TT_IMMOBILISED;
    }
    return TT_OK;
}

/* lambda ~ |k3 - k2| / |y3 - y2| over the mechanical states, y3 - y2 = dt/2 (k2 - k1) */
static double stiffness_estimate(double k[4][TT_QC_STATES], double dt)
{
    double num = 0.0, den = 0.0;
    for (int i = TT_QC_V; i <= TT_QC_VQ; ++i) {
        const double a = k[2][i] - k[1][i], b = 0.5 * dt * (k[1][i] - k[0][i]);
        num += a * a;
        den += b * b;
    }
    return den > 0.0 ? sqrt(num / den) : 0.0;
}

/* A verdict after steps beyond the stability limit is the integrator's. */
static tt_status diverged_or(tt_status st, const tt_qc_state *s, double dt, double t, tt_error *err)
{
    if (s->last_over_step > 0 && s->steps + 1 - s->last_over_step <= TT_QC_DIVERGENCE_WINDOW) {
        tt_error_set(err, "the state diverged at t = %g s: the RK4 step %g s is beyond its stability "
                          "limit (step x stiffness up to %.3g, stable below %.3g); try a smaller step "
                          "(--dt) or the adaptive integrator",
                     t, dt, s->max_h_lambda, TT_QC_RK4_STABILITY);
        return TT_ERR_DIVERGED;
    }
    return st;
}

tt_status tt_qc_step(const tt_quarter_car *qc, tt_qc_state *state, double dt, tt_error *err)
{
    if (!(dt > 0.0) || !isfinite(dt)) {
        tt_error_set(err, "step dt = %g s must be a positive time", dt);
        return TT_ERR_INVALID;
    }
    double k[4][TT_QC_STATES], tmp[TT_QC_STATES];
    double r_star = state->r_star;
    const double *y = state->y;
    const double t = state->t;
    static const double c[4] = {0.0, 0.5, 0.5, 1.0};
    forces f;
    for (int stage = 0; stage < 4; ++stage) {
        const double *in = y;
        if (stage > 0) {
            for (int i = 0; i < TT_QC_STATES; ++i)
                tmp[i] = y[i] + c[stage] * dt * k[stage - 1][i];
            in = tmp;
        }
        const tt_status st = derivatives(qc, t + c[stage] * dt, in, &r_star, k[stage], &f, err);
        state->evaluations++;
        if (st != TT_OK)
            return st == TT_IMMOBILISED || st == TT_ERR_NONFINITE ? diverged_or(st, state, dt, t, err) : st;
    }
    const double h_lambda = dt * stiffness_estimate(k, dt);
    tt_qc_state next = *state;
    next.steps++;
    if (h_lambda > next.max_h_lambda)
        next.max_h_lambda = h_lambda;
    const int over = h_lambda > TT_QC_RK4_STABILITY;
    next.unstable_run = over ? next.unstable_run + 1 : 0;
    if (over)
        next.last_over_step = next.steps;
    if (next.unstable_run >= TT_QC_UNSTABLE_RUN)
        next.unstable_steps++;
    for (int i = 0; i < TT_QC_STATES; ++i)
        next.y[i] = y[i] + dt / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    if (!finite_state(next.y)) {
        tt_error_set(err, "the state became non-finite in the step from t = %g s", t);
        return diverged_or(TT_ERR_NONFINITE, &next, dt, t, err);
    }
    next.t = t + dt;
    next.r_star = r_star;
    const tt_status st = check_immobilised(qc, &next, err);
    if (st == TT_IMMOBILISED && diverged_or(st, &next, dt, t, err) == TT_ERR_DIVERGED) {
        state->unstable_steps = next.unstable_steps;
        state->last_over_step = next.last_over_step;
        state->max_h_lambda = next.max_h_lambda;
        return TT_ERR_DIVERGED; /* the state stays at the last good one */
    }
    *state = next;
    return st;
}

static const double dp_c[7] = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};
static const double dp_a[7][6] = {
    {0},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
    {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
};
/* fifth order minus embedded fourth order weights */
static const double dp_e[7] = {71.0 / 57600, 0.0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200,
                               22.0 / 525, -1.0 / 40};

tt_status tt_qc_advance(const tt_quarter_car *qc, tt_qc_state *state, double t_end, double rtol,
                        double atol, double *h, tt_error *err)
{
    if (!(rtol > 0.0) || !(atol > 0.0) || !(*h > 0.0) || !isfinite(t_end)) {
        tt_error_set(err, "adaptive integration needs rtol = %g > 0, atol = %g > 0, step %g s > 0",
                     rtol, atol, *h);
        return TT_ERR_INVALID;
    }
    double k[7][TT_QC_STATES], tmp[TT_QC_STATES];
    forces f;
    double r_star = state->r_star;
    tt_status st = derivatives(qc, state->t, state->y, &r_star, k[0], &f, err);
    state->evaluations++;
    if (st != TT_OK)
        return st;
    while (state->t < t_end) {
        if (state->evaluation_limit > 0 && state->evaluations >= state->evaluation_limit) {
            tt_error_set(err, "the run reached its limit of %ld force evaluations at t = %g s",
                         state->evaluation_limit, state->t);
            return TT_NOT_CONVERGED;
        }
        const double remaining = t_end - state->t;
        const int last = *h >= remaining;
        const double step = last ? remaining : *h;
        tt_status stage_st = TT_OK;
        for (int s = 1; s < 7 && stage_st == TT_OK; ++s) {
            for (int i = 0; i < TT_QC_STATES; ++i) {
                double acc = 0.0;
                for (int j = 0; j < s; ++j)
                    acc += dp_a[s][j] * k[j][i];
                tmp[i] = state->y[i] + step * acc;
            }
            stage_st = derivatives(qc, state->t + dp_c[s] * step, tmp, &r_star, k[s], &f, NULL);
            state->evaluations++;
        }
        double error = INFINITY;
        if (stage_st == TT_OK) {
            double sum = 0.0;
            for (int i = 0; i < TT_QC_STATES; ++i) {
                double e = 0.0;
                for (int j = 0; j < 7; ++j)
                    e += dp_e[j] * k[j][i];
                const double scale = atol + rtol * fmax(fabs(state->y[i]), fabs(tmp[i]));
                sum += (step * e / scale) * (step * e / scale);
            }
            error = sqrt(sum / TT_QC_STATES);
        }
        if (!(error <= 1.0)) { /* reject: a stage left the domain or the error is too large */
            *h = step * (isfinite(error) ? fmax(0.2, 0.9 * pow(error, -0.2)) : 0.25);
            if (*h < 1e-12 * fmax(1.0, fabs(state->t))) {
                if (stage_st == TT_OK || stage_st == TT_IMMOBILISED) {
                    tt_error_set(err, "immobilised at t = %.6g s: the hub sinkage runs past the "
                                      "tyre radius (step size collapsed)", state->t);
                    return TT_IMMOBILISED;
                }
                tt_error_set(err, "the adaptive step collapsed at t = %g s", state->t);
                return TT_ERR_NONFINITE;
            }
            continue;
        }
        /* accept; the 7th stage is the derivative at the new point (FSAL) */
        memcpy(state->y, tmp, sizeof tmp);
        memcpy(k[0], k[6], sizeof k[0]);
        state->t = last ? t_end : state->t + step;
        state->r_star = r_star;
        const double grow = error > 0.0 ? fmin(5.0, 0.9 * pow(error, -0.2)) : 5.0;
        if (!last)
            *h = step * grow;
        st = check_immobilised(qc, state, err);
        if (st != TT_OK)
            return st;
    }
    return TT_OK;
}

tt_status tt_qc_output_at(const tt_quarter_car *qc, const tt_qc_state *state, tt_qc_output *out,
                          tt_error *err)
{
    double dy[TT_QC_STATES];
    double r_star = state->r_star;
    forces f;
    const tt_status st = derivatives(qc, state->t, state->y, &r_star, dy, &f, err);
    if (st != TT_OK)
        return st;
    const double *y = state->y;
    const tt_vehicle *veh = &qc->vehicle;
    memset(out, 0, sizeof *out);
    out->t = state->t;
    out->x = y[TT_QC_X];
    out->v = y[TT_QC_V];
    out->omega = y[TT_QC_OMEGA];
    out->slip = f.slip;
    out->hub_sinkage = qc->mode == TT_QC_HORIZONTAL ? qc->horizontal_sinkage : y[TT_QC_XW];
    out->soil_sinkage = f.in_contact ? f.contact.soil_sinkage : 0.0;
    out->body_position = y[TT_QC_XQ];
    out->Fz = f.Fz;
    out->Fx = f.Fx;
    out->My = f.My;
    out->torque = f.torque;
    out->theta_f = f.contact.theta_f;
    out->theta_r = f.contact.theta_r;
    out->efficiency = f.in_contact ? tt_tractive_efficiency(&f.contact, f.slip, qc->tyre->radius) : 0.0;
    out->in_contact = f.in_contact;
    const double mass = veh->body_mass + veh->wheel_mass;
    out->kinetic = 0.5 * (mass * y[TT_QC_V] * y[TT_QC_V] + veh->inertia * y[TT_QC_OMEGA] * y[TT_QC_OMEGA] +
                          veh->wheel_mass * y[TT_QC_VW] * y[TT_QC_VW] + veh->body_mass * y[TT_QC_VQ] * y[TT_QC_VQ]);
    const double stretch = y[TT_QC_XW] - y[TT_QC_XQ];
    out->spring = 0.5 * veh->spring * stretch * stretch;
    return TT_OK;
}
