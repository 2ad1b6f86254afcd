/* What the integrators share: counted right-hand-side calls, the scaled
 * error norm, and the finite-difference Jacobian with its spectral radius
 * (for the implicit method and for the stiffness probe). */
#include <math.h>
#include <string.h>

#include "base/error.h"
#include "numerics/ode_common.h"

#define N_MAX TT_ODE_MAX_STATES

tt_status tt_ode_eval(const tt_ode_problem *p, double t, const double *y, double *dy, tt_error *err)
{
    (*p->evaluations)++;
    return p->rhs(p->ctx, t, y, dy, err);
}

int tt_ode_budget_spent(const tt_ode_problem *p, double t, tt_error *err)
{
    if (p->evaluation_limit > 0 && *p->evaluations >= p->evaluation_limit) {
        tt_error_set(err, "the run reached its limit of %ld force evaluations at t = %g s",
                     p->evaluation_limit, t);
        return 1;
    }
    return 0;
}

double tt_ode_capped_step(const tt_ode_problem *p, double t, const double *y, double h)
{
    if (!p->max_step)
        return h;
    const double cap = p->max_step(p->ctx, t, y);
    return cap > 0.0 && cap < h ? cap : h;
}

double tt_ode_error_norm(int n, const double *e, const double *y, const double *next, double rtol,
                         double atol)
{
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double scaled = e[i] / (atol + rtol * fmax(fabs(y[i]), fabs(next[i])));
        sum += scaled * scaled;
    }
    return sqrt(sum / n);
}

/* |lambda_max| of J by power iteration (a complex pair makes single ratios
 * oscillate; the growth over many products does not). */
static double spectral_radius(int n, double J[N_MAX][N_MAX])
{
    double v[N_MAX], w[N_MAX], log_growth = 0.0;
    for (int i = 0; i < n; ++i)
        v[i] = 1.0 + 0.1 * i;
    const int rounds = 24;
    for (int r = 0; r < rounds; ++r) {
        double norm = 0.0;
        for (int i = 0; i < n; ++i) {
            w[i] = 0.0;
            for (int j = 0; j < n; ++j)
                w[i] += J[i][j] * v[j];
            norm += w[i] * w[i];
        }
        norm = sqrt(norm);
        if (!(norm > 0.0))
            return 0.0;
        if (r >= rounds / 2)
            log_growth += log(norm);
        for (int i = 0; i < n; ++i)
            v[i] = w[i] / norm;
    }
    return exp(log_growth / (rounds - rounds / 2));
}

/* Forward differences on the columns the rhs depends on, about (t, y)
 * where the rhs is f0. */
tt_status tt_ode_jacobian_at(const tt_ode_problem *p, double t, const double *y, const double *f0,
                               tt_ode_jacobian *jac, tt_error *err)
{
    memset(jac->J, 0, sizeof jac->J);
    memset(jac->ft, 0, sizeof jac->ft);
    double yp[N_MAX], fp[N_MAX];
    memcpy(yp, y, (size_t)p->n * sizeof y[0]);
    for (int j = 0; j < p->n; ++j) {
        if (!(p->jacobian_columns >> j & 1u))
            continue;
        /* well above the rhs's own noise (the pneumatic tolerance) */
        const double d = 1e-7 * fmax(fabs(y[j]), 1.0);
        yp[j] = y[j] + d;
        const tt_status st = tt_ode_eval(p, t, yp, fp, err);
        yp[j] = y[j];
        if (st != TT_OK)
            return st;
        for (int i = 0; i < p->n; ++i)
            jac->J[i][j] = (fp[i] - f0[i]) / d;
    }
    if (p->time_dependent) {
        const double d = 1e-7 * fmax(fabs(t), 1.0);
        const tt_status st = tt_ode_eval(p, t + d, y, fp, err);
        if (st != TT_OK)
            return st;
        for (int i = 0; i < p->n; ++i)
            jac->ft[i] = (fp[i] - f0[i]) / d;
    }
    jac->age = 0;
    jac->radius = spectral_radius(p->n, jac->J);
    if (p->stats)
        p->stats->jacobians++;
    return TT_OK;
}

tt_status tt_ode_jacobian_radius(const tt_ode_problem *p, double t, const double *y, const double *f0,
                                 double *radius, tt_error *err)
{
    tt_ode_jacobian jac;
    const tt_status st = tt_ode_jacobian_at(p, t, y, f0, &jac, err);
    *radius = jac.radius;
    return st;
}

#define EVENT_TIME_TOL 1e-6 /* [s] */

int tt_ode_locate_event(const tt_ode_problem *p, const double *y, double *step, double *next,
                        tt_ode_step_fn fn, void *method)
{
    if (!p->event)
        return 0;
    double g_lo = p->event(p->ctx, y), g_hi = p->event(p->ctx, next);
    if (!(g_lo <= 0.0 && g_hi > 0.0))
        return 0;
    double s_lo = 0.0, s_hi = *step, trial[N_MAX];
    int side = 0;
    for (int it = 0; it < 60 && s_hi - s_lo > EVENT_TIME_TOL; ++it) {
        double s = s_hi - g_hi * (s_hi - s_lo) / (g_hi - g_lo);
        if (!(s > s_lo && s < s_hi))
            s = 0.5 * (s_lo + s_hi);
        if (!fn(method, s, trial))
            break;
        const double g = p->event(p->ctx, trial);
        if (g > 0.0) {
            s_hi = s;
            g_hi = g;
            memcpy(next, trial, (size_t)p->n * sizeof next[0]);
            if (side == 1) /* Illinois: halve the stale end's weight */
                g_lo *= 0.5;
            side = 1;
        } else {
            s_lo = s;
            g_lo = g;
            if (side == -1)
                g_hi *= 0.5;
            side = -1;
        }
    }
    *step = s_hi;
    return 1;
}

tt_status tt_ode_stopped(double t, tt_error *err)
{
    tt_error_set(err, "the run was stopped by its output at t = %g s", t);
    return TT_ERR_INVALID;
}

void tt_ode_samples_init(tt_ode_samples *s, double t0, double every, double end)
{
    s->t0 = t0;
    s->every = every;
    s->end = end;
    s->k = 1;
    s->count = (long)fmax(1.0, ceil((end - t0) / every - 1e-9));
}

static double sample_time(const tt_ode_samples *s, long k)
{
    return k >= s->count ? s->end : s->t0 + (double)k * s->every;
}

int tt_ode_emit(tt_ode_samples *s, int n, double t0, double t1, const double *y1,
                tt_ode_interpolant at, const void *step)
{
    double y[N_MAX];
    while (s->k <= s->count) {
        const double tk = sample_time(s, s->k);
        if (tk > t1)
            break;
        if (tk == t1)
            memcpy(y, y1, (size_t)n * sizeof y[0]);
        else
            at(step, (tk - t0) / (t1 - t0), y);
        s->k++;
        if (s->fn(s->ctx, tk, y) != 0)
            return 0;
    }
    return 1;
}
