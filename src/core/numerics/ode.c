/* Explicit Runge-Kutta integrators: the classical RK4 step, and the
 * adaptive Dormand-Prince 5(4) pair with FSAL, its stiffness test, its
 * continuous extension for output and event location. */
#include "numerics/ode.h"

#include <math.h>
#include <string.h>

#include "base/error.h"

tt_status tt_ode_rk4_step(const tt_ode_problem *p, double t, const double *y, double dt, double *next,
                          double *h_lambda, tt_error *err)
{
    static const double c[4] = {0.0, 0.5, 0.5, 1.0};
    double k[4][TT_ODE_MAX_STATES], tmp[TT_ODE_MAX_STATES];
    for (int stage = 0; stage < 4; ++stage) {
        const double *in = y;
        if (stage > 0) {
            for (int i = 0; i < p->n; ++i)
                tmp[i] = y[i] + c[stage] * dt * k[stage - 1][i];
            in = tmp;
        }
        const tt_status st = tt_ode_eval(p, t + c[stage] * dt, in, k[stage], err);
        if (st != TT_OK)
            return st;
    }
    /* lambda ~ |k3 - k2| / |y3 - y2|, y3 - y2 = dt/2 (k2 - k1) */
    double num = 0.0, den = 0.0;
    for (int i = p->stiff_lo; i <= p->stiff_hi; ++i) {
        const double a = k[2][i] - k[1][i], b = 0.5 * dt * (k[1][i] - k[0][i]);
        num += a * a;
        den += b * b;
    }
    *h_lambda = dt * (den > 0.0 ? sqrt(num / den) : 0.0);
    for (int i = 0; i < p->n; ++i)
        next[i] = y[i] + dt / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    return TT_OK;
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
/* 5th minus 4th order weights */
static const double dp_e[7] = {71.0 / 57600, 0.0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200,
                               22.0 / 525, -1.0 / 40};

/* The scaled error norm of a step whose stages are k. */
static double step_error(const tt_ode_problem *p, double k[7][TT_ODE_MAX_STATES], const double *y,
                         const double *next, double step, double rtol, double atol)
{
    double e[TT_ODE_MAX_STATES];
    for (int i = 0; i < p->n; ++i) {
        double acc = 0.0;
        for (int j = 0; j < 7; ++j)
            acc += dp_e[j] * k[j][i];
        e[i] = step * acc;
    }
    return tt_ode_error_norm(p->n, e, y, next, rtol, atol);
}

/* Hairer's stiffness test: stages 6 and 7 are both at c = 1, so
 * |k7 - k6| / |y7 - y6| estimates the dominant eigenvalue; beyond 3.25 the
 * step is at the method's stability boundary. */
static double step_lambda(const tt_ode_problem *p, double k[7][TT_ODE_MAX_STATES], const double *y6,
                          const double *y7, double step)
{
    double num = 0.0, den = 0.0;
    for (int i = 0; i < p->n; ++i) {
        num += (k[6][i] - k[5][i]) * (k[6][i] - k[5][i]);
        den += (y7[i] - y6[i]) * (y7[i] - y6[i]);
    }
    return den > 0.0 ? step * sqrt(num / den) : 0.0;
}

#define DP5_STABILITY 3.25
#define REGIME_STEPS 15
#define PROBE_STEPS 100

/* Is the accepted step at the stability boundary by the Jacobian? */
static int probe_says_stiff(const tt_ode_problem *p, double t, const double *y, const double *f,
                            double step)
{
    double radius;
    return tt_ode_jacobian_radius(p, t, y, f, &radius, NULL) == TT_OK &&
           step * radius > 1.0;
}

/* The stages of a step of length step from (t, y), where k[0] = f(t, y):
 * k[1..6], the new point next (the 7th stage's argument) and the 6th
 * stage's argument y6.  Returns the first failing stage's status. */
static tt_status dp5_stages(const tt_ode_problem *p, double t, const double *y, double step,
                            double k[7][TT_ODE_MAX_STATES], double *next, double *y6)
{
    tt_status st = TT_OK;
    for (int s = 1; s < 7 && st == TT_OK; ++s) {
        for (int i = 0; i < p->n; ++i) {
            double acc = 0.0;
            for (int j = 0; j < s; ++j)
                acc += dp_a[s][j] * k[j][i];
            next[i] = y[i] + step * acc;
        }
        if (s == 5)
            memcpy(y6, next, (size_t)p->n * sizeof y6[0]);
        st = tt_ode_eval(p, t + dp_c[s] * step, next, k[s], NULL);
    }
    return st;
}

/* Dormand-Prince's continuous extension of order 4 (Hairer, Norsett and
 * Wanner, Solving ODEs I, II.6), over a step of h from y0 to y1 with
 * stages k; scale maps the reported interval (shortened by an event) onto
 * the step. */
static const double dp_d[7] = {-12715105075.0 / 11282082432.0, 0.0, 87487479700.0 / 32700410799.0,
                               -10690763975.0 / 1880347072.0, 701980252875.0 / 199316789632.0,
                               -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0};

typedef struct dp5_dense {
    int n;
    double h, scale;
    const double *y0, *y1;
    double (*k)[TT_ODE_MAX_STATES];
} dp5_dense;

static void dp5_at(const void *step, double theta, double *y)
{
    const dp5_dense *d = step;
    const double th = theta * d->scale, th1 = 1.0 - th;
    for (int i = 0; i < d->n; ++i) {
        const double diff = d->y1[i] - d->y0[i], bspl = d->h * d->k[0][i] - diff;
        double r5 = 0.0;
        for (int j = 0; j < 7; ++j)
            r5 += dp_d[j] * d->k[j][i];
        r5 *= d->h;
        y[i] = d->y0[i] + th * (diff + th1 * (bspl + th * (diff - d->h * d->k[6][i] - bspl + th1 * r5)));
    }
}

/* A Dormand-Prince step for the event search (scratch stages). */
typedef struct dp5_method {
    const tt_ode_problem *p;
    double t;
    const double *y, *f0;
} dp5_method;

static int dp5_trial(void *method, double s, double *next)
{
    const dp5_method *m = method;
    double k[7][TT_ODE_MAX_STATES], y6[TT_ODE_MAX_STATES];
    memcpy(k[0], m->f0, (size_t)m->p->n * sizeof k[0][0]);
    return dp5_stages(m->p, m->t, m->y, s, k, next, y6) == TT_OK;
}

tt_status tt_ode_dp5_advance(const tt_ode_problem *p, double *t, double *y, double t_end, double rtol,
                             double atol, double *h, int watch, int *switched, tt_error *err)
{
    double k[7][TT_ODE_MAX_STATES], tmp[TT_ODE_MAX_STATES], y6[TT_ODE_MAX_STATES];
    int stiff_steps = 0, calm_steps = 0, rejected = 0;
    long accepted = 0;
    *switched = 0;
    tt_status st = tt_ode_eval(p, *t, y, k[0], err);
    if (st != TT_OK)
        return st;
    while (*t < t_end) {
        if (tt_ode_budget_spent(p, *t, err))
            return TT_NOT_CONVERGED;
        *h = tt_ode_capped_step(p, *t, y, *h);
        const double remaining = t_end - *t;
        const int last = *h >= remaining;
        double step = last ? remaining : *h;
        const tt_status stage_st = dp5_stages(p, *t, y, step, k, tmp, y6);
        const double error = stage_st == TT_OK ? step_error(p, k, y, tmp, step, rtol, atol) : INFINITY;
        if (!(error <= 1.0)) { /* reject: a stage left the domain or the error is too large */
            if (p->stats)
                p->stats->rejected++;
            *h = step * (isfinite(error) ? fmax(0.2, 0.9 * pow(error, -0.2)) : 0.25);
            rejected = 1;
            if (*h < 1e-12 * fmax(1.0, fabs(*t))) {
                if (stage_st == TT_OK || stage_st == TT_IMMOBILISED) {
                    tt_error_set(err, "immobilised at t = %.6g s: the hub sinkage runs past the "
                                      "tyre radius (step size collapsed)", *t);
                    return TT_IMMOBILISED;
                }
                tt_error_set(err, "the adaptive step collapsed at t = %g s", *t);
                return TT_ERR_NONFINITE;
            }
            continue;
        }
        const double h_lambda = step_lambda(p, k, y6, tmp, step);
        double full_end[TT_ODE_MAX_STATES];
        memcpy(full_end, tmp, sizeof full_end);
        const double full_step = step;
        dp5_method trial = {p, *t, y, k[0]};
        const int event = tt_ode_locate_event(p, y, &step, tmp, dp5_trial, &trial);
        const double t_new = last && !event ? t_end : *t + step;
        if (p->samples) {
            const dp5_dense dense = {p->n, full_step, step / full_step, y, full_end, k};
            if (!tt_ode_emit(p->samples, p->n, *t, t_new, tmp, dp5_at, &dense))
                return tt_ode_stopped(*t, err);
        }
        /* accept; the 7th stage is the derivative at the new point (FSAL;
         * after an event the run ends there, so it is not needed) */
        memcpy(y, tmp, (size_t)p->n * sizeof y[0]);
        memcpy(k[0], k[6], sizeof k[0]);
        *t = t_new;
        /* no growth right after a rejection (Hairer): it would be rejected again */
        const double grow = fmin(rejected ? 1.0 : 5.0, error > 0.0 ? 0.9 * pow(error, -0.2) : 5.0);
        rejected = 0;
        if (!last)
            *h = step * grow;
        if (p->stats)
            p->stats->explicit_steps++;
        st = p->accept(p->ctx, *t, y, err);
        if (st != TT_OK)
            return st;
        if (h_lambda > DP5_STABILITY) {
            calm_steps = 0;
            ++stiff_steps;
        } else if (++calm_steps >= 6) {
            stiff_steps = 0;
        }
        if (watch && *t < t_end &&
            (stiff_steps >= REGIME_STEPS ||
             (++accepted % PROBE_STEPS == 0 && probe_says_stiff(p, *t, y, k[0], step)))) {
            *switched = 1;
            return TT_OK;
        }
    }
    return TT_OK;
}
