#include "numerics/roots.h"

#include <float.h>
#include <math.h>

tt_root_result tt_root_brent(tt_root_fn f, void *ctx, double a, double b, double fa, double fb,
                             double xtol, double ftol, int max_evals)
{
    tt_root_result res = {b, fb, 0, 0};
    if (fa == 0.0) {
        res.x = a;
        res.fx = fa;
        res.converged = 1;
        return res;
    }
    if (fb == 0.0) {
        res.converged = 1;
        return res;
    }
    double c = a, fc = fa, d = b - a, e = d;
    for (;;) {
        if ((fb > 0.0) == (fc > 0.0)) {
            c = a;
            fc = fa;
            d = e = b - a;
        }
        if (fabs(fc) < fabs(fb)) {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        const double tol = 2.0 * DBL_EPSILON * fabs(b) + 0.5 * xtol;
        const double m = 0.5 * (c - b);
        if (fabs(m) <= tol || fabs(fb) <= ftol || fb == 0.0) {
            res.converged = 1;
            break;
        }
        if (res.evaluations >= max_evals)
            break;
        if (fabs(e) >= tol && fabs(fa) > fabs(fb)) {
            /* inverse quadratic interpolation, or secant when a == c */
            const double s = fb / fa;
            double p, q;
            if (a == c) {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                const double qa = fa / fc, r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if (p > 0.0)
                q = -q;
            else
                p = -p;
            if (2.0 * p < fmin(3.0 * m * q - fabs(tol * q), fabs(e * q))) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += fabs(d) > tol ? d : (m > 0.0 ? tol : -tol);
        fb = f(b, ctx);
        res.evaluations++;
    }
    res.x = b;
    res.fx = fb;
    return res;
}

/* Brent's minimiser: a parabola through the three best points when it
 * falls inside the bracket and shrinks the step, otherwise a golden
 * section step. */
tt_min_result tt_min_brent(tt_root_fn f, void *ctx, double a, double b, double xtol, int max_evals)
{
    const double golden = 0.5 * (3.0 - sqrt(5.0));
    double x = a + golden * (b - a), w = x, v = x;
    double fx = f(x, ctx), fw = fx, fv = fx;
    double d = 0.0, e = 0.0;
    tt_min_result res = {x, fx, 1, 0};
    while (isfinite(fx) && res.evaluations < max_evals) {
        const double mid = 0.5 * (a + b), tol1 = 0.5 * xtol + 4.0 * DBL_EPSILON * fabs(x), tol2 = 2.0 * tol1;
        if (fabs(x - mid) <= tol2 - 0.5 * (b - a)) {
            res.converged = 1;
            break;
        }
        int parabolic = 0;
        if (fabs(e) > tol1) {
            double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if (q > 0.0)
                p = -p;
            q = fabs(q);
            const double e_old = e;
            e = d;
            if (fabs(p) < fabs(0.5 * q * e_old) && p > q * (a - x) && p < q * (b - x)) {
                d = p / q;
                const double u = x + d;
                if (u - a < tol2 || b - u < tol2)
                    d = mid >= x ? tol1 : -tol1;
                parabolic = 1;
            }
        }
        if (!parabolic) {
            e = (x >= mid ? a : b) - x;
            d = golden * e;
        }
        const double u = fabs(d) >= tol1 ? x + d : x + (d > 0.0 ? tol1 : -tol1);
        const double fu = f(u, ctx);
        res.evaluations++;
        if (!isfinite(fu)) {
            fx = fu;
            break;
        }
        if (fu <= fx) {
            if (u >= x)
                a = x;
            else
                b = x;
            v = w, fv = fw;
            w = x, fw = fx;
            x = u, fx = fu;
        } else {
            if (u < x)
                a = u;
            else
                b = u;
            if (fu <= fw || w == x) {
                v = w, fv = fw;
                w = u, fw = fu;
            } else if (fu <= fv || v == x || v == w) {
                v = u, fv = fu;
            }
        }
    }
    res.x = x;
    res.fx = fx;
    return res;
}
