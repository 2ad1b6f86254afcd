#include "roots.h"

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
