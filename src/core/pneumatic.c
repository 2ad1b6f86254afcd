/* Pneumatic tyre: the substitute circle (MODEL.md section 8).
 *
 * The loaded tyre is a circle of radius r* >= r through the rigid entry and
 * exit points.  r* follows from the load through the deflection f0 = W/k_t
 * (S 19); the load follows from r*.  G(r*) = r (sqrt(1+q) + sqrt(q))^2 with
 * q = W(r*) / (k_t z0) is decreasing in r* (a flatter profile sinks less),
 * so F(x) = G(x) - x has exactly one root, bracketed by [r, G(r)]:
 * F(r) >= 0 and F(G(r)) = G(G(r)) - G(r) <= 0.  Brent's method on that
 * bracket converges in a handful of passes where plain substitution (the
 * report's loop) converges linearly. */
#include <math.h>

#include "pneumatic.h"
#include "roots.h"

static void set_circle(tt_shape *s, double r_star)
{
    if (!(r_star > s->r)) {
        s->deformed = 0;
        s->r_star = s->r;
        tt_shape_update_return(s);
        return;
    }
    const double ex = s->r * s->sin_f, ey = -s->r * s->cos_f;
    const double xx = -s->r * sin(s->theta_r), xy = -s->r * cos(s->theta_r);
    const double mx = 0.5 * (ex + xx), my = 0.5 * (ey + xy);
    const double dx = ex - xx, dy = ey - xy;
    const double chord = hypot(dx, dy);
    double nx = -dy / chord, ny = dx / chord;
    if (nx * -mx + ny * -my < 0.0) { /* point the normal to the hub's side */
        nx = -nx;
        ny = -ny;
    }
    const double half = 0.5 * chord;
    const double h = sqrt((r_star - half) * (r_star + half));
    s->cx = mx + h * nx;
    s->cy = my + h * ny;
    s->r_star = r_star;
    /* |C|^2 - r*^2 = |M|^2 + 2 h (M.n) - (L/2)^2, free of r*^2 cancellation */
    s->cc = mx * mx + my * my + 2.0 * h * (mx * nx + my * ny) - half * half;
    s->deformed = 1;
    tt_shape_update_return(s);
}

typedef struct fixed_point {
    tt_shape *s;
    double stiffness;
    tt_resultants last;
    double last_x;
    int passes;
} fixed_point;

static double substitute_radius(const fixed_point *fp, double W)
{
    const tt_shape *s = fp->s;
    const double q = fmax(W, 0.0) / (fp->stiffness * s->z0);
    const double root = sqrt(1.0 + q) + sqrt(q);
    return s->r * root * root;
}

/* One pass: the load on the circle of radius x. */
static void pass_at(fixed_point *fp, double x)
{
    set_circle(fp->s, x);
    tt_shape_integrate(fp->s, &fp->last);
    fp->last_x = x;
    fp->passes++;
}

static double residual(double x, void *ctx)
{
    fixed_point *fp = ctx;
    pass_at(fp, x);
    return substitute_radius(fp, fp->s->b * fp->last.W) - x;
}

static int opposite(double a, double b)
{
    return (a <= 0.0 && b >= 0.0) || (a >= 0.0 && b <= 0.0);
}

tt_status tt_pneumatic_solve(tt_shape *s, double stiffness, double guess, tt_resultants *out,
                             int *passes, int *converged)
{
    fixed_point fp = {.s = s, .stiffness = stiffness, .last_x = s->r, .passes = 0};
    const tt_model *m = s->model;
    /* relative to r, and to the sinkage when that is tiny: r* then sets W to
     * within the load balance's tolerance however shallow the contact */
    const double tol = m->pneumatic_tol * fmin(s->r, 100.0 * s->z0);

    /* x0 and F(x0): a warm start's residual, or the rigid wheel's (r, G(r) - r) */
    double x0 = guess, f0 = 0.0;
    const int warm = m->pneumatic_passes == 0 && guess > s->r;
    if (warm) {
        f0 = residual(x0, &fp);
    } else {
        tt_shape_integrate(s, &fp.last); /* the rigid pass */
        x0 = s->r;
        f0 = substitute_radius(&fp, s->b * fp.last.W) - s->r;
    }
    const tt_resultants at_x0 = fp.last;

    if (m->pneumatic_passes > 0) { /* the report's loop: a fixed number of substitutions */
        double x = x0 + f0;
        for (int i = 0; i < m->pneumatic_passes; ++i) {
            pass_at(&fp, x);
            x = substitute_radius(&fp, s->b * fp.last.W);
        }
        *out = fp.last;
        *passes = fp.passes;
        *converged = fabs(x - fp.last_x) <= tol;
        return TT_OK;
    }
    if (fabs(f0) <= tol) { /* x0 is the answer (on the rigid wheel: too little load to deflect) */
        if (!warm)
            set_circle(s, s->r);
        *out = at_x0;
        *passes = fp.passes;
        *converged = 1;
        if (warm && fp.last_x != x0)
            pass_at(&fp, x0);
        return TT_OK;
    }
    /* G is decreasing, so x0 and G(x0) = x0 + F(x0) bracket the root */
    double x1 = fmax(s->r, x0 + f0);
    double f1 = residual(x1, &fp);
    tt_root_result root = {x1, f1, 0, 1};
    if (fabs(f1) > tol) {
        /* G is not monotone when braking shear lifts a flatter profile: widen
         * the bracket.  F(r) >= 0 always, and F < 0 for large r* (W is
         * bounded), so the search ends. */
        double x = x1, f = f1;
        while (!opposite(f0, f) && fp.passes < m->pneumatic_max_passes) {
            x0 = x;
            f0 = f;
            x = f > 0.0 ? 2.0 * x + f : s->r + 0.5 * (x - s->r);
            f = residual(x, &fp);
        }
        x1 = x;
        f1 = f;
        if (!opposite(f0, f1)) {
            *out = fp.last;
            *passes = fp.passes;
            *converged = 0;
            return TT_NOT_CONVERGED;
        }
        const double lo = fmin(x0, x1), hi = fmax(x0, x1);
        /* F' = G' - 1 <= -1, so |F(x)| <= tol already puts x within tol of
         * the root: a residual test, not only a bracket width */
        root = tt_root_brent(residual, &fp, lo, hi, lo == x0 ? f0 : f1, lo == x0 ? f1 : f0, tol,
                             tol, m->pneumatic_max_passes - fp.passes);
    }
    if (fp.last_x != root.x)
        pass_at(&fp, root.x);
    *out = fp.last;
    *passes = fp.passes;
    *converged = root.converged;
    return root.converged ? TT_OK : TT_NOT_CONVERGED;
}
