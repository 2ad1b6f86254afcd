/* The single-track vehicle over time: the adaptive integrator (Dormand-
 * Prince, ROS34PW2 when stiff) with rows from its continuous extension. */
#include <math.h>
#include <string.h>

#include "base/error.h"
#include "numerics/ode_adaptive.h"
#include "vehicle/single_track_model.h"

_Static_assert(offsetof(tt_st_state, dissipated) - offsetof(tt_st_state, x) == (TT_ST_STATES - 1) * sizeof(double),
               "tt_st_state holds the integrated states in order after t");

typedef struct system {
    const tt_st_setup *setup;
    double guesses[2]; /* the axles' last sinkages: warm starts */
    tt_st_row_fn row;
    void *ctx;
} system;

static tt_status rhs(void *ctx, double t, const double *y, double *dy, tt_error *err)
{
    system *sys = ctx;
    return tt_st_rhs(sys->setup, t, y, dy, sys->guesses, NULL, err);
}

/* The slip law and the lateral kinematics are for forward motion: a car
 * that reverses past the regularisation speed is stopped, not driven on
 * with forces of the wrong sign. */
static tt_status accept(void *ctx, double t, const double *y, tt_error *err)
{
    const system *sys = ctx;
    const double crawl = sys->setup->vehicle->slip_speed;
    if (y[TT_ST_U] < -crawl) {
        tt_error_set(err, "the car reverses at t = %.6g s (u = %.6g m/s, below -slip_speed = %g m/s): the "
                          "single-track vehicle models forward motion only",
                     t, y[TT_ST_U], -crawl);
        return TT_ERR_DOMAIN;
    }
    return TT_OK;
}

/* The longest step that samples the steer manoeuvre: an eighth of its
 * period while it runs, no further than that past its start before. */
static double steer_step_limit(void *ctx, double t, const double *y)
{
    (void)y;
    const tt_single_track *st = ((const system *)ctx)->setup->vehicle;
    const double end = st->steer_start + st->steer_period;
    if (!(st->steer_period > 0.0 && st->steer_amplitude != 0.0) || t >= end)
        return INFINITY;
    return fmax(0.0, st->steer_start - t) + 0.125 * st->steer_period;
}

static int row_at(void *ctx, double t, const double *y)
{
    const system *sys = ctx;
    tt_st_state s;
    s.t = t;
    memcpy(&s.x, y, TT_ST_STATES * sizeof *y);
    return sys->row(sys->ctx, &s);
}

static tt_status check(const tt_st_setup *s, tt_error *err)
{
    tt_status st = tt_single_track_validate(s->vehicle, err);
    if (st == TT_OK)
        st = tt_terrain_validate(s->soil, err);
    if (st == TT_OK)
        st = tt_tyre_validate(s->tyre, err);
    if (st == TT_OK)
        st = tt_model_validate(s->model, err);
    return st;
}

tt_status tt_st_report_at(const tt_st_setup *setup, const tt_st_state *state, tt_st_report *out, tt_error *err)
{
    const tt_status st = check(setup, err);
    if (st != TT_OK)
        return st;
    double dy[TT_ST_STATES], guesses[2] = {0.0, 0.0};
    return tt_st_rhs(setup, state->t, &state->x, dy, guesses, out, err);
}

#define BIT(i) (1u << (i))

tt_status tt_st_run(const tt_st_setup *setup, tt_st_state *state, double t_end, double every, double rtol,
                    tt_st_row_fn row, void *ctx, long *evaluations, tt_error *err)
{
    tt_status st = check(setup, err);
    if (st != TT_OK)
        return st;
    if (!(rtol >= 1e-13 && rtol <= 0.1) || !(t_end >= state->t) || !isfinite(t_end) || !(every > 0.0)) {
        tt_error_set(err, "a single-track run needs 1e-13 <= rtol = %g <= 0.1, an end time %g s at or after the "
                          "start %g s and a row interval %g s > 0",
                     rtol, t_end, state->t, every);
        return TT_ERR_INVALID;
    }
    system sys = {setup, {0.0, 0.0}, row, ctx};
    long counted = 0;
    tt_ode_samples rows;
    tt_ode_samples_init(&rows, state->t, every, t_end);
    rows.fn = row_at;
    rows.ctx = &sys;
    const unsigned forces = BIT(TT_ST_PSI) | BIT(TT_ST_U) | BIT(TT_ST_V) | BIT(TT_ST_R) | BIT(TT_ST_WF) |
                            BIT(TT_ST_WR);
    const tt_ode_problem p = {TT_ST_STATES, rhs, accept, &sys, &counted, 0, TT_ST_U, TT_ST_WR, forces,
                              setup->vehicle->steer_period > 0.0, NULL, NULL, row ? &rows : NULL, steer_step_limit};
    if (row && row(ctx, state))
        return tt_ode_stopped(state->t, err);
    double h = 1e-3, y[TT_ST_STATES];
    memcpy(y, &state->x, sizeof y);
    int stiff = 0;
    st = tt_ode_auto_advance(&p, &state->t, y, t_end, rtol, rtol, &h, &stiff, err);
    memcpy(&state->x, y, sizeof y);
    if (evaluations)
        *evaluations = counted;
    return st;
}
