/* The quarter car's integration: RK4 steps with their stability watch,
 * the error-controlled methods (src/core/ode*.c, rosenbrock.c) and the runs
 * to a time, with output rows from the methods' continuous extensions. */
#include "terratyre/quarter_car.h"
#include "terratyre/path.h"

#include <math.h>
#include <string.h>

#include "base/error.h"
#include "numerics/ode.h"
#include "numerics/rosenbrock.h"
#include "numerics/ode_adaptive.h"
#include "vehicle/quarter_car_model.h"
#include "vehicle/torque_input.h"

_Static_assert(TT_QC_STATES <= TT_ODE_MAX_STATES, "the integrators hold every state");

/* The integrators' view of the car: the warm start travels with the calls.
 * In an RK4 step, stage counts its evaluations, each started from
 * predicted[stage] when that is a radius, and found[stage] keeps the
 * answer (0: rigid or in the air). */
typedef struct qc_system {
    const tt_quarter_car *qc;
    tt_qc_state *state;
    tt_qc_warm warm;
    tt_qc_forces f;
    int rk4, stage;
    double predicted[4], found[4];
} qc_system;

static tt_status system_rhs(void *ctx, double t, const double *y, double *dy, tt_error *err)
{
    qc_system *sys = ctx;
    const int stage = sys->rk4 && sys->stage < 4 ? sys->stage++ : -1;
    if (stage >= 0 && sys->predicted[stage] > 0.0)
        sys->warm.r_star = sys->predicted[stage];
    const tt_status st = tt_qc_derivatives(sys->qc, t, y, &sys->warm, dy, &sys->f, &sys->state->counters, err);
    if (stage >= 0)
        sys->found[stage] = sys->f.in_contact && sys->f.contact.r_star > sys->qc->tyre->radius ? sys->warm.r_star : 0.0;
    return st;
}

/* Whether the history's steps were of dt and the last one ended at t. */
static int continues(const tt_qc_stage_history *h, double t, double dt)
{
    return h->count > 0 && h->count <= TT_QC_STAGE_HISTORY && fabs(h->dt - dt) <= 1e-12 * dt &&
           fabs(h->t_end - t) <= 1e-9 * dt;
}

/* Each stage's r* extrapolated from its last steps (as many as held, up to
 * a cubic) when they continue into this step; 0 (no prediction) otherwise. */
static void predict_stages(const tt_qc_stage_history *h, double t, double dt, double *predicted)
{
    static const double weights[TT_QC_STAGE_HISTORY][TT_QC_STAGE_HISTORY] = {
        {1.0}, {2.0, -1.0}, {3.0, -3.0, 1.0}, {4.0, -6.0, 4.0, -1.0}};
    const int usable = continues(h, t, dt);
    for (int k = 0; k < 4; ++k) {
        double p = 0.0;
        for (int j = 0; usable && j < h->count; ++j)
            p = h->r_star[k][j] > 0.0 ? p + weights[h->count - 1][j] * h->r_star[k][j] : -INFINITY;
        predicted[k] = p > 0.0 ? p : 0.0;
    }
}

/* The answers of the step of dt from t become the newest of the history. */
static void remember_stages(tt_qc_stage_history *h, const double *found, double t, double dt)
{
    if (!continues(h, t, dt))
        h->count = 0; /* a different step, or a gap: start again */
    for (int k = 0; k < 4; ++k) {
        memmove(&h->r_star[k][1], &h->r_star[k][0], (TT_QC_STAGE_HISTORY - 1) * sizeof h->r_star[k][0]);
        h->r_star[k][0] = found[k];
    }
    h->count = h->count < TT_QC_STAGE_HISTORY ? h->count + 1 : TT_QC_STAGE_HISTORY;
    h->dt = dt;
    h->t_end = t + dt;
}

static tt_status system_accept(void *ctx, double t, const double *y, tt_error *err)
{
    (void)t;
    (void)y; /* the state's own arrays, already updated */
    qc_system *sys = ctx;
    sys->state->r_star = sys->warm.r_star;
    sys->state->r_star_slope = sys->warm.slope;
    return tt_qc_check_immobilised(sys->qc, sys->state, err);
}

/* The states the forces depend on (the distance and the energies feed
 * nothing back on homogeneous ground). */
#define BIT(i) (1u << (i))
static const unsigned force_states = BIT(TT_QC_V) | BIT(TT_QC_OMEGA) | BIT(TT_QC_XW) | BIT(TT_QC_VW) |
                                     BIT(TT_QC_XQ) | BIT(TT_QC_VQ) | BIT(TT_QC_SLIP_INTEGRAL);

/* Immobilisation: the hub sinkage reaching the limit. */
static double sinkage_event(void *ctx, const double *y)
{
    const qc_system *sys = ctx;
    const tt_quarter_car *qc = sys->qc;
    return qc->mode == TT_QC_HORIZONTAL ? -1.0
                                        : tt_qc_hub_depth(qc, y, NULL, NULL) -
                                              qc->model->sinkage_limit * qc->tyre->radius;
}

/* The longest step that samples the path's features (tt_path_travel_limit,
 * the tyre's radius taken as the contact's reach) and a torque series. */
static double input_step_limit(void *ctx, double t, const double *y)
{
    const qc_system *sys = ctx;
    const tt_quarter_car *qc = sys->qc;
    const double speed = fabs(y[TT_QC_V]), torque = tt_torque_step_limit(&qc->torque, t);
    if (!qc->path || !(speed > 0.0))
        return torque;
    return fmin(torque, tt_path_travel_limit(qc->path, y[TT_QC_X], qc->tyre->radius) / speed);
}

static tt_ode_problem problem_of(qc_system *sys, tt_ode_stats *stats, tt_ode_samples *samples)
{
    const tt_torque_kind kind = sys->qc->torque.kind;
    const tt_ode_problem p = {TT_QC_STATES, system_rhs, system_accept, sys, &sys->state->evaluations,
                              sys->state->evaluation_limit, TT_QC_V, TT_QC_VQ, force_states,
                              kind == TT_TORQUE_RAMP || kind == TT_TORQUE_SERIES, stats, sinkage_event,
                              samples, input_step_limit};
    return p;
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
    qc_system sys = {.qc = qc, .state = state, .warm = {state->r_star, state->r_star_slope, NULL}, .rk4 = 1};
    const tt_ode_problem p = problem_of(&sys, NULL, NULL);
    const double t = state->t;
    predict_stages(&state->stages, t, dt, sys.predicted);
    double y[TT_QC_STATES], h_lambda;
    tt_status st = tt_ode_rk4_step(&p, t, state->y, dt, y, &h_lambda, err);
    if (st != TT_OK)
        return st == TT_IMMOBILISED || st == TT_ERR_NONFINITE ? diverged_or(st, state, dt, t, err) : st;
    tt_qc_state next = *state;
    memcpy(next.y, y, sizeof y);
    next.steps++;
    if (h_lambda > next.max_h_lambda)
        next.max_h_lambda = h_lambda;
    const int over = h_lambda > TT_QC_RK4_STABILITY;
    next.unstable_run = over ? next.unstable_run + 1 : 0;
    if (over)
        next.last_over_step = next.steps;
    if (next.unstable_run >= TT_QC_UNSTABLE_RUN)
        next.unstable_steps++;
    if (!tt_qc_finite_state(next.y)) {
        tt_error_set(err, "the state became non-finite in the step from t = %g s", t);
        return diverged_or(TT_ERR_NONFINITE, &next, dt, t, err);
    }
    next.t = t + dt;
    remember_stages(&next.stages, sys.found, t, dt);
    next.r_star = sys.warm.r_star;
    next.r_star_slope = sys.warm.slope;
    st = tt_qc_check_immobilised(qc, &next, err);
    if (st == TT_IMMOBILISED && diverged_or(st, &next, dt, t, err) == TT_ERR_DIVERGED) {
        state->unstable_steps = next.unstable_steps;
        state->last_over_step = next.last_over_step;
        state->max_h_lambda = next.max_h_lambda;
        return TT_ERR_DIVERGED; /* the state stays at the last good one */
    }
    *state = next;
    return st;
}

/* A row of tt_qc_run_rows: the state at a sample time, handed on. */
typedef struct row_sink {
    qc_system *sys;
    tt_qc_row_fn fn;
    void *ctx;
} row_sink;

static int row_at(void *ctx, double t, const double *y)
{
    const row_sink *sink = ctx;
    tt_qc_state row = *sink->sys->state;
    row.t = t;
    memcpy(row.y, y, sizeof row.y);
    row.r_star = sink->sys->warm.r_star;
    row.r_star_slope = sink->sys->warm.slope;
    return sink->fn(sink->ctx, &row);
}

/* An error-controlled run to t_end; with on_row, rows every interval from
 * the method's continuous extension. */
static tt_status advance_with(const tt_quarter_car *qc, tt_qc_state *state, tt_integrator method,
                              double t_end, double rtol, double atol, double *h, double interval,
                              tt_qc_row_fn on_row, void *ctx, tt_error *err)
{
    if (!(rtol > 0.0) || !(atol > 0.0) || !(*h > 0.0) || !isfinite(t_end)) {
        tt_error_set(err, "adaptive integration needs rtol = %g > 0, atol = %g > 0, step %g s > 0",
                     rtol, atol, *h);
        return TT_ERR_INVALID;
    }
    qc_system sys = {.qc = qc, .state = state, .warm = {state->r_star, state->r_star_slope, &state->recent}};
    tt_ode_stats stats = {0, 0, 0, 0, 0, 0};
    row_sink sink = {&sys, on_row, ctx};
    tt_ode_samples rows;
    if (on_row) {
        tt_ode_samples_init(&rows, state->t, interval, t_end);
        rows.fn = row_at;
        rows.ctx = &sink;
    }
    const tt_ode_problem p = problem_of(&sys, &stats, on_row ? &rows : NULL);
    int switched;
    tt_status st;
    if (method == TT_INTEGRATOR_DP5)
        st = tt_ode_dp5_advance(&p, &state->t, state->y, t_end, rtol, atol, h, 0, &switched, err);
    else if (method == TT_INTEGRATOR_ROSENBROCK)
        st = tt_ode_ros_advance(&p, &state->t, state->y, t_end, rtol, atol, h, 0, &switched, err);
    else
        st = tt_ode_auto_advance(&p, &state->t, state->y, t_end, rtol, atol, h, &state->stiff, err);
    tt_qc_work *w = &state->work;
    w->explicit_steps += stats.explicit_steps;
    w->implicit_steps += stats.implicit_steps;
    w->rejected_steps += stats.rejected;
    w->jacobians += stats.jacobians;
    w->to_implicit += stats.to_implicit;
    w->to_explicit += stats.to_explicit;
    return st;
}

tt_status tt_qc_advance(const tt_quarter_car *qc, tt_qc_state *state, double t_end, double rtol,
                        double atol, double *h, tt_error *err)
{
    return advance_with(qc, state, TT_INTEGRATOR_ADAPTIVE, t_end, rtol, atol, h, 0.0, NULL, NULL, err);
}

static tt_status check_run(const tt_qc_state *state, double t_end, const tt_qc_integrator *integrator,
                           tt_error *err)
{
    if (!(t_end >= state->t) || !isfinite(t_end)) {
        tt_error_set(err, "the run's end t = %g s is before its state's time %g s", t_end, state->t);
        return TT_ERR_INVALID;
    }
    if ((unsigned)integrator->adaptive >= TT_INTEGRATOR_COUNT) {
        tt_error_set(err, "integrator = %d is not one of the %d integrators", integrator->adaptive,
                     TT_INTEGRATOR_COUNT);
        return TT_ERR_INVALID;
    }
    if (integrator->adaptive == TT_INTEGRATOR_RK4 && !(integrator->step > 0.0)) {
        tt_error_set(err, "step = %g s must be a positive time", integrator->step);
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

tt_status tt_qc_run(const tt_quarter_car *qc, tt_qc_state *state, double t_end,
                    const tt_qc_integrator *integrator, double *h, tt_error *err)
{
    const tt_status checked = check_run(state, t_end, integrator, err);
    if (checked != TT_OK)
        return checked;
    if (integrator->adaptive != TT_INTEGRATOR_RK4)
        return advance_with(qc, state, (tt_integrator)integrator->adaptive, t_end, integrator->rtol,
                            integrator->atol, h, 0.0, NULL, NULL, err);
    /* equal sub-steps no longer than step; time t0 + j dt, the end exactly */
    const double t0 = state->t, span = t_end - t0;
    const long n = (long)fmax(1.0, ceil(span / integrator->step - 1e-9));
    const double dt = span / (double)n;
    tt_status st = TT_OK;
    for (long j = 1; j <= n && st == TT_OK && span > 0.0; ++j) {
        st = tt_qc_step(qc, state, dt, err);
        if (st >= 0)
            state->t = j == n ? t_end : t0 + (double)j * dt;
    }
    return st;
}

tt_status tt_qc_run_rows(const tt_quarter_car *qc, tt_qc_state *state, double t_end, double interval,
                         const tt_qc_integrator *integrator, double *h, tt_qc_row_fn on_row, void *ctx,
                         tt_error *err)
{
    tt_status st = check_run(state, t_end, integrator, err);
    if (st != TT_OK)
        return st;
    if (!(interval > 0.0) || !isfinite(interval)) {
        tt_error_set(err, "the output interval %g s must be a positive time", interval);
        return TT_ERR_INVALID;
    }
    if (integrator->adaptive != TT_INTEGRATOR_RK4)
        return advance_with(qc, state, (tt_integrator)integrator->adaptive, t_end, integrator->rtol,
                            integrator->atol, h, interval, on_row, ctx, err);
    tt_ode_samples rows; /* RK4: the same row times, each a sub-step's end */
    tt_ode_samples_init(&rows, state->t, interval, t_end);
    const double t0 = state->t;
    for (long k = 1; k <= rows.count && st == TT_OK; ++k) {
        const double t_row = k == rows.count ? t_end : t0 + (double)k * interval;
        st = tt_qc_run(qc, state, t_row, integrator, h, err);
        if (st == TT_OK && on_row(ctx, state) != 0) {
            tt_error_set(err, "the run was stopped by its output at t = %g s", state->t);
            st = TT_ERR_INVALID;
        }
    }
    return st;
}
