/* Bounded Levenberg-Marquardt with robust losses (see least_squares.h). */
#include "numerics/least_squares.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numerics/symmetric_matrix.h"

#define N_MAX TT_LS_MAX_PARAMS
#define STEP_REL 1e-6   /* forward-difference step, relative to max(|x|, typical) */
#define FTOL 1e-10      /* relative change of the cost that ends an LM run */
#define XTOL 1e-9       /* relative step that ends an LM run */
#define REWEIGHTS 30    /* IRLS passes of a robust loss at most */

static double rho(tt_ls_loss loss, double s, double r)
{
    const double z = (r / s) * (r / s);
    switch (loss) {
    case TT_LS_HUBER:
        return fabs(r) <= s ? r * r : 2.0 * s * fabs(r) - s * s;
    case TT_LS_SOFT_L1:
        return 2.0 * s * s * (sqrt(1.0 + z) - 1.0);
    case TT_LS_CAUCHY:
        return s * s * log1p(z);
    default:
        return r * r;
    }
}

/* IRLS weight rho'(r) / (2 r): the quadratic that touches rho at r. */
static double irls_weight(tt_ls_loss loss, double s, double r)
{
    const double z = (r / s) * (r / s);
    switch (loss) {
    case TT_LS_HUBER:
        return fabs(r) <= s ? 1.0 : s / fabs(r);
    case TT_LS_SOFT_L1:
        return 1.0 / sqrt(1.0 + z);
    case TT_LS_CAUCHY:
        return 1.0 / (1.0 + z);
    default:
        return 1.0;
    }
}

static double clamp(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

static int evaluate(const tt_ls_problem *p, const double *x, double *r, long *evaluations)
{
    ++*evaluations;
    if (p->f(p->ctx, x, r) != 0)
        return -1;
    for (int i = 0; i < p->m; ++i)
        if (!isfinite(r[i]))
            return -1;
    return 0;
}

static double weighted_cost(const tt_ls_problem *p, const double *r, const double *w)
{
    double s = 0.0;
    for (int i = 0; i < p->m; ++i)
        s += w[i] * r[i] * r[i];
    return s;
}

static double loss_cost(const tt_ls_problem *p, const double *r)
{
    double s = 0.0;
    for (int i = 0; i < p->m; ++i)
        s += rho(p->loss, p->loss_scale, r[i]);
    return s;
}

int tt_ls_jacobian(const tt_ls_problem *p, const double *x, const double *r, const double *weight,
                   double *jacobian, long *evaluations)
{
    double *rh = malloc(sizeof(double) * (size_t)p->m);
    if (!rh)
        return -1;
    double xh[N_MAX];
    memcpy(xh, x, sizeof(double) * (size_t)p->n);
    int rc = 0;
    for (int j = 0; j < p->n && rc == 0; ++j) {
        double h = STEP_REL * fmax(fabs(x[j]), p->typical[j]);
        if (x[j] + h > p->hi[j])
            h = -h; /* at the upper bound: difference backwards */
        xh[j] = x[j] + h;
        if (evaluate(p, xh, rh, evaluations) != 0) {
            h = -h;
            xh[j] = x[j] + h;
            if (!(xh[j] >= p->lo[j] && xh[j] <= p->hi[j]) || evaluate(p, xh, rh, evaluations) != 0)
                rc = -1;
        }
        for (int i = 0; i < p->m && rc == 0; ++i)
            jacobian[i * p->n + j] = sqrt(weight[i]) * (rh[i] - r[i]) / h;
        xh[j] = x[j];
    }
    free(rh);
    return rc;
}

/* J^T J, J^T (sqrt(w) r) and More's running column scale. */
static void normal_equations(const tt_ls_problem *p, const double *jac, const tt_ls_state *s, double *a,
                             double *g, double *scale)
{
    const int n = p->n, m = p->m;
    for (int j = 0; j < n; ++j) {
        g[j] = 0.0;
        for (int i = 0; i < m; ++i)
            g[j] += jac[i * n + j] * sqrt(s->weight[i]) * s->r[i];
        for (int k = 0; k <= j; ++k) {
            double v = 0.0;
            for (int i = 0; i < m; ++i)
                v += jac[i * n + j] * jac[i * n + k];
            a[j * n + k] = a[k * n + j] = v;
        }
        scale[j] = fmax(scale[j], a[j * n + j]);
    }
}

/* What the damped steps of one iteration found. */
typedef struct step_search {
    double x[N_MAX];
    double cost;
    int accepted, small_step, unevaluable;
} step_search;

/* Raises the damping until a step of the free parameters lowers the cost,
 * the step falls below XTOL, or the damping runs out. */
static void search_step(const tt_ls_problem *p, const tt_ls_state *s, const double *a, const double *g,
                        const double *scale, const int *free_idx, int nf, double cost, double *lambda,
                        double *r_new, long *evaluations, step_search *out)
{
    const int n = p->n;
    out->accepted = out->small_step = out->unevaluable = 0;
    while (*lambda < 1e16) {
        double ar[N_MAX * N_MAX], br[N_MAX], dr[N_MAX];
        for (int u = 0; u < nf; ++u) {
            for (int v = 0; v < nf; ++v)
                ar[u * nf + v] = a[free_idx[u] * n + free_idx[v]];
            ar[u * nf + u] += *lambda * fmax(scale[free_idx[u]], 1e-300);
            br[u] = -g[free_idx[u]];
        }
        if (tt_sym_solve(nf, ar, br, dr) != 0) {
            *lambda *= 4.0;
            continue;
        }
        memcpy(out->x, s->x, sizeof(double) * (size_t)n);
        double step = 0.0, size = 0.0;
        for (int u = 0; u < nf; ++u) {
            const int j = free_idx[u];
            out->x[j] = clamp(s->x[j] + dr[u], p->lo[j], p->hi[j]);
            const double d = sqrt(scale[j]) * (out->x[j] - s->x[j]);
            const double xs = sqrt(scale[j]) * fmax(fabs(s->x[j]), p->typical[j]);
            step += d * d;
            size += xs * xs;
        }
        if (sqrt(step) <= XTOL * sqrt(size)) {
            out->small_step = 1;
            return;
        }
        if (evaluate(p, out->x, r_new, evaluations) == 0) {
            out->cost = weighted_cost(p, r_new, s->weight);
            if (out->cost < cost) {
                out->accepted = 1;
                *lambda = fmax(*lambda / 3.0, 1e-12);
                return;
            }
        } else {
            out->unevaluable = 1;
        }
        *lambda *= 4.0;
    }
}

/* One Levenberg-Marquardt run at fixed weights from s->x.  0 converged,
 * 1 iteration limit, -1 out of memory / no Jacobian. */
static int lm_run(const tt_ls_problem *p, tt_ls_state *s, int *iterations_left)
{
    const int n = p->n, m = p->m;
    double *jac = malloc(sizeof(double) * (size_t)(m * n));
    double *r_new = malloc(sizeof(double) * (size_t)m);
    if (!jac || !r_new) {
        free(jac);
        free(r_new);
        snprintf(s->message, sizeof s->message, "out of memory");
        return -1;
    }
    double lambda = 1e-3, scale[N_MAX] = {0};
    double cost = weighted_cost(p, s->r, s->weight);
    int rc = 1;
    while (*iterations_left > 0) {
        --*iterations_left;
        ++s->iterations;
        if (tt_ls_jacobian(p, s->x, s->r, s->weight, jac, &s->evaluations) != 0) {
            snprintf(s->message, sizeof s->message, "the model cannot be evaluated next to the current point");
            rc = -1;
            break;
        }
        double a[N_MAX * N_MAX], g[N_MAX];
        normal_equations(p, jac, s, a, g, scale);
        /* free parameters: not held at a bound by the gradient */
        int free_idx[N_MAX], nf = 0;
        double gmax = 0.0;
        for (int j = 0; j < n; ++j) {
            const int held = (s->x[j] <= p->lo[j] && g[j] > 0.0) || (s->x[j] >= p->hi[j] && g[j] < 0.0);
            if (!held) {
                free_idx[nf++] = j;
                if (scale[j] > 0.0)
                    gmax = fmax(gmax, fabs(g[j]) / sqrt(scale[j] * fmax(cost, 1e-300)));
            }
        }
        if (nf == 0 || gmax < 1e-10) {
            snprintf(s->message, sizeof s->message,
                     nf == 0 ? "every parameter is held at a bound" : "the gradient vanishes");
            rc = 0;
            break;
        }
        step_search found;
        search_step(p, s, a, g, scale, free_idx, nf, cost, &lambda, r_new, &s->evaluations, &found);
        if (!found.accepted) {
            snprintf(s->message, sizeof s->message, "%s%s",
                     found.small_step ? "the step fell below the parameter tolerance"
                                      : "no step lowers the cost (the model's own rounding)",
                     found.unevaluable ? ", at the edge of the region where the model carries every row "
                                         "(a step beyond it immobilises a wheel)"
                                       : "");
            rc = 0;
            break;
        }
        const double drop = (cost - found.cost) / fmax(cost, 1e-300);
        memcpy(s->x, found.x, sizeof(double) * (size_t)n);
        memcpy(s->r, r_new, sizeof(double) * (size_t)m);
        cost = found.cost;
        if (drop < FTOL) {
            snprintf(s->message, sizeof s->message, "the cost changed by less than %g", FTOL);
            rc = 0;
            break;
        }
    }
    if (rc == 1)
        snprintf(s->message, sizeof s->message, "the iteration limit was reached");
    free(jac);
    free(r_new);
    return rc;
}

int tt_ls_solve(const tt_ls_problem *p, const double *x0, tt_ls_state *s)
{
    s->iterations = 0;
    s->evaluations = 0;
    s->converged = 0;
    s->message[0] = '\0';
    for (int j = 0; j < p->n; ++j)
        s->x[j] = clamp(x0[j], p->lo[j], p->hi[j]);
    if (evaluate(p, s->x, s->r, &s->evaluations) != 0) {
        snprintf(s->message, sizeof s->message, "the model cannot be evaluated at the start");
        return -1;
    }
    for (int i = 0; i < p->m; ++i)
        s->weight[i] = irls_weight(p->loss, p->loss_scale, s->r[i]);
    int left = p->max_iterations, rc = 0;
    for (int pass = 0; pass < (p->loss == TT_LS_LINEAR ? 1 : REWEIGHTS); ++pass) {
        rc = lm_run(p, s, &left);
        if (rc != 0)
            break;
        double change = 0.0;
        for (int i = 0; i < p->m; ++i) {
            const double w = irls_weight(p->loss, p->loss_scale, s->r[i]);
            change = fmax(change, fabs(w - s->weight[i]));
            s->weight[i] = w;
        }
        if (change < 1e-6)
            break;
        if (pass == REWEIGHTS - 1) {
            snprintf(s->message, sizeof s->message,
                     "the robust weights still changed by %.2g after %d passes", change, REWEIGHTS);
            rc = 1;
        }
    }
    s->converged = rc == 0;
    s->cost = loss_cost(p, s->r);
    s->chi2 = 0.0;
    for (int i = 0; i < p->m; ++i)
        s->chi2 += s->r[i] * s->r[i];
    return 0;
}
