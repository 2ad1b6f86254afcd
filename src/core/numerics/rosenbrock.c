/* The linearly implicit integrator for stiff runs: ROS34PW2 (Rang and
 * Angermann, BIT 45 (2005) 761-787), a Rosenbrock-W method of order 3 with
 * an embedded order-2 solution, L-stable and stiffly accurate.  As a
 * W-method it keeps its order with an approximate Jacobian, so the
 * finite-difference Jacobian is reused over several steps.  Per step: four
 * right-hand sides and one 13 x 13 LU factorisation; a Jacobian costs one
 * right-hand side per column the rhs depends on (and one for f_t). */
#include <math.h>
#include <string.h>

#include "base/error.h"
#include "numerics/rosenbrock.h"

#define N_MAX TT_ODE_MAX_STATES
#define STAGES 4
#define JACOBIAN_AGE 6 /* accepted steps a Jacobian serves */

static const double G = 0.435866521508459;
static const double ros_a[STAGES][STAGES - 1] = {
    {0.0, 0.0, 0.0},
    {0.87173304301691801, 0.0, 0.0},
    {0.84457060015369423, -0.11299064236484185, 0.0},
    {0.0, 0.0, 1.0},
};
static const double ros_g[STAGES][STAGES - 1] = {
    {0.0, 0.0, 0.0},
    {-0.87173304301691801, 0.0, 0.0},
    {-0.90338057013044082, 0.054180672388095326, 0.0},
    {0.24212380706095346, -1.2232505839045147, 0.54526025533510214},
};
static const double ros_b[STAGES] = {0.24212380706095346, -1.2232505839045147,
                                     1.5452602553351020, 0.435866521508459};
static const double ros_bhat[STAGES] = {0.37810903145819369, -0.096042292212423178, 0.5,
                                        0.2179332607542295};
/* row sums: the stage times alpha_i and the f_t weights gamma_i */
static const double ros_alpha[STAGES] = {0.0, 0.87173304301691801, 0.73157995778885238, 1.0};
static const double ros_gamma[STAGES] = {0.435866521508459, -0.435866521508459,
                                         -0.41333337623388650, 0.0};

/* LU with partial pivoting in place; 0 when singular. */
static int lu_factor(int n, double A[N_MAX][N_MAX], int *perm)
{
    for (int k = 0; k < n; ++k) {
        int pivot = k;
        for (int i = k + 1; i < n; ++i)
            if (fabs(A[i][k]) > fabs(A[pivot][k]))
                pivot = i;
        if (!(fabs(A[pivot][k]) > 0.0))
            return 0;
        perm[k] = pivot;
        if (pivot != k)
            for (int j = 0; j < n; ++j) {
                const double t = A[k][j];
                A[k][j] = A[pivot][j];
                A[pivot][j] = t;
            }
        for (int i = k + 1; i < n; ++i) {
            const double f = A[i][k] / A[k][k];
            A[i][k] = f;
            for (int j = k + 1; j < n; ++j)
                A[i][j] -= f * A[k][j];
        }
    }
    return 1;
}

static void lu_solve(int n, double A[N_MAX][N_MAX], const int *perm, double *x)
{
    for (int k = 0; k < n; ++k) { /* the row swaps first: L's rows moved with them */
        const double t = x[k];
        x[k] = x[perm[k]];
        x[perm[k]] = t;
    }
    for (int k = 0; k < n; ++k)
        for (int i = k + 1; i < n; ++i)
            x[i] -= A[i][k] * x[k];
    for (int i = n - 1; i >= 0; --i) {
        for (int j = i + 1; j < n; ++j)
            x[i] -= A[i][j] * x[j];
        x[i] /= A[i][i];
    }
}

/* One ROS34PW2 step of h from (t, y), whose rhs is f0: next and the scaled
 * error, or INFINITY when a stage left the domain or W is singular. */
static double ros_step(const tt_ode_problem *p, double t, const double *y, const double *f0,
                       const tt_ode_jacobian *jac, double h, double rtol, double atol, double *next)
{
    const int n = p->n;
    double W[N_MAX][N_MAX], k[STAGES][N_MAX], yi[N_MAX], fi[N_MAX], gk[N_MAX];
    int perm[N_MAX];
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            W[i][j] = (i == j ? 1.0 : 0.0) - h * G * jac->J[i][j];
    if (!lu_factor(n, W, perm))
        return INFINITY;
    for (int s = 0; s < STAGES; ++s) {
        for (int i = 0; i < n; ++i) {
            yi[i] = y[i];
            gk[i] = 0.0;
            for (int j = 0; j < s; ++j) {
                yi[i] += ros_a[s][j] * k[j][i];
                gk[i] += ros_g[s][j] * k[j][i];
            }
        }
        if (s == 0)
            memcpy(fi, f0, (size_t)n * sizeof fi[0]);
        else if (tt_ode_eval(p, t + ros_alpha[s] * h, yi, fi, NULL) != TT_OK)
            return INFINITY;
        for (int i = 0; i < n; ++i) {
            double Jg = 0.0;
            for (int j = 0; j < n; ++j)
                Jg += jac->J[i][j] * gk[j];
            k[s][i] = h * fi[i] + h * Jg + h * h * ros_gamma[s] * jac->ft[i];
        }
        lu_solve(n, W, perm, k[s]);
    }
    double e[N_MAX];
    for (int i = 0; i < n; ++i) {
        next[i] = y[i];
        e[i] = 0.0;
        for (int s = 0; s < STAGES; ++s) {
            next[i] += ros_b[s] * k[s][i];
            e[i] += (ros_b[s] - ros_bhat[s]) * k[s][i];
        }
        if (!isfinite(next[i]))
            return INFINITY;
    }
    return tt_ode_error_norm(n, e, y, next, rtol, atol);
}

/* Output inside a step: the cubic Hermite through (y0, f0) and (y1, f1),
 * of the method's own order 3. */
typedef struct hermite {
    int n;
    double h;
    const double *y0, *y1, *f0, *f1;
} hermite;

static void hermite_at(const void *step, double theta, double *y)
{
    const hermite *s = step;
    const double t2 = theta * theta, t3 = t2 * theta;
    const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h10 = t3 - 2.0 * t2 + theta;
    const double h01 = 3.0 * t2 - 2.0 * t3, h11 = t3 - t2;
    for (int i = 0; i < s->n; ++i)
        y[i] = h00 * s->y0[i] + h10 * s->h * s->f0[i] + h01 * s->y1[i] + h11 * s->h * s->f1[i];
}

/* A ROS34PW2 step for the event search. */
typedef struct ros_method {
    const tt_ode_problem *p;
    double t, rtol, atol;
    const double *y, *f0;
    const tt_ode_jacobian *jac;
} ros_method;

static int ros_trial(void *method, double s, double *next)
{
    const ros_method *m = method;
    return isfinite(ros_step(m->p, m->t, m->y, m->f0, m->jac, s, m->rtol, m->atol, next));
}

#define EXPLICIT_STABILITY 1.0 /* h rho below which Dormand-Prince is not held back (its probe: above) */

tt_status tt_ode_ros_advance(const tt_ode_problem *p, double *t, double *y, double t_end, double rtol,
                             double atol, double *h, int watch, int *switched, tt_error *err)
{
    double f0[N_MAX], next[N_MAX];
    tt_ode_jacobian jac;
    jac.age = -1;
    int calm_steps = 0, rejected = 0;
    *switched = 0;
    tt_status st = tt_ode_eval(p, *t, y, f0, err);
    if (st != TT_OK)
        return st;
    while (*t < t_end) {
        if (tt_ode_budget_spent(p, *t, err))
            return TT_NOT_CONVERGED;
        if (jac.age < 0 || jac.age >= JACOBIAN_AGE) {
            st = tt_ode_jacobian_at(p, *t, y, f0, &jac, err);
            if (st != TT_OK)
                return st;
        }
        *h = tt_ode_capped_step(p, *t, y, *h);
        const double remaining = t_end - *t;
        const int last = *h >= remaining;
        double step = last ? remaining : *h;
        const double error = ros_step(p, *t, y, f0, &jac, step, rtol, atol, next);
        if (!(error <= 1.0)) {
            if (p->stats)
                p->stats->rejected++;
            *h = step * (isfinite(error) ? fmax(0.2, 0.9 * pow(error, -1.0 / 3.0)) : 0.25);
            rejected = 1;
            if (jac.age > 0) /* an old Jacobian may be why */
                jac.age = -1;
            if (*h < 1e-12 * fmax(1.0, fabs(*t))) {
                tt_error_set(err, "immobilised at t = %.6g s: the hub sinkage runs past the tyre "
                                  "radius (step size collapsed)", *t);
                return TT_IMMOBILISED;
            }
            continue;
        }
        ros_method trial = {p, *t, rtol, atol, y, f0, &jac};
        const int event = tt_ode_locate_event(p, y, &step, next, ros_trial, &trial);
        const double t_new = last && !event ? t_end : *t + step;
        double f1[N_MAX];
        st = tt_ode_eval(p, t_new, next, f1, err); /* the next step's f0, and the output's slope */
        if (st != TT_OK)
            return st;
        if (p->samples) {
            const hermite dense = {p->n, t_new - *t, y, next, f0, f1};
            if (!tt_ode_emit(p->samples, p->n, *t, t_new, next, hermite_at, &dense))
                return tt_ode_stopped(*t, err);
        }
        memcpy(y, next, (size_t)p->n * sizeof y[0]);
        memcpy(f0, f1, sizeof f0);
        *t = t_new;
        if (!last)
            *h = step * fmin(rejected ? 1.0 : 5.0, error > 0.0 ? 0.9 * pow(error, -1.0 / 3.0) : 5.0);
        rejected = 0;
        jac.age++;
        if (p->stats)
            p->stats->implicit_steps++;
        st = p->accept(p->ctx, *t, y, err);
        if (st != TT_OK)
            return st;
        calm_steps = step * jac.radius < EXPLICIT_STABILITY ? calm_steps + 1 : 0;
        if (watch && calm_steps >= 15 && *t < t_end) {
            *switched = 1;
            return TT_OK;
        }
    }
    return TT_OK;
}
