/* Pneumatic tyre: the substitute circle (MODEL.md section 8).
 *
 * The loaded tyre is a circle of radius r* >= r through the rigid entry and
 * exit points.  r* follows from the load through the deflection f0 = W/k_t
 * (S 19); the load follows from r*.  G(r*) = r (sqrt(1+q) + sqrt(q))^2 with
 * q = W(r*) / (k_t z0) is decreasing in r* (a flatter profile sinks less),
 * so F(x) = G(x) - x has exactly one root, bracketed by [r, G(r)]:
 * F(r) >= 0 and F(G(r)) = G(G(r)) - G(r) <= 0.  A cold solve then steps
 * to the circles a model of W(x) through the passes so far predicts
 * (log W polynomial in log x), inside that bracket, and falls back to
 * Brent's method on it: ~4 passes where plain substitution (the report's
 * loop) converges linearly and Brent alone takes ~4.8.
 *
 * A warm start (the quarter car, the load balance) also carries the slope
 * F'(r*) of the previous answer: a Newton step with it and a secant or two
 * reach the root in fewer passes than the substitution step and Brent. */
#include <math.h>

#include "contact/pneumatic.h"
#include "numerics/roots.h"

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
    int residuals;     /* residuals evaluated, and the last two: x[1], f[1] the newest */
    double x[2], f[2];
    int logs;          /* the newest three passes' log x and log W, [2] the newest */
    double log_x[3], log_w[3];
    double slope_guess; /* F' of the warm start's answer [-], 0 for none */
} fixed_point;

double tt_pneumatic_radius(double r, double stiffness, double W, double z0)
{
    const double q = fmax(W, 0.0) / (stiffness * z0);
    const double root = sqrt(1.0 + q) + sqrt(q);
    return r * root * root;
}

static double substitute_radius(const fixed_point *fp, double W)
{
    return tt_pneumatic_radius(fp->s->r, fp->stiffness, W, fp->s->z0);
}

/* One pass: the load on the circle of radius x. */
static void pass_at(fixed_point *fp, double x)
{
    set_circle(fp->s, x);
    tt_shape_integrate(fp->s, &fp->last);
    fp->last_x = x;
    fp->passes++;
}

static void remember(fixed_point *fp, double x, double f, double W)
{
    fp->x[0] = fp->x[1];
    fp->f[0] = fp->f[1];
    fp->x[1] = x;
    fp->f[1] = f;
    fp->residuals++;
    for (int i = 0; i < 2; ++i) {
        fp->log_x[i] = fp->log_x[i + 1];
        fp->log_w[i] = fp->log_w[i + 1];
    }
    fp->log_x[2] = log(x);
    fp->log_w[2] = W > 0.0 ? log(W) : NAN;
    fp->logs++;
}

static double residual(double x, void *ctx)
{
    fixed_point *fp = ctx;
    pass_at(fp, x);
    const double W = fp->s->b * fp->last.W;
    const double f = substitute_radius(fp, W) - x;
    remember(fp, x, f, W);
    return f;
}

/* The circle a model of the load predicts: log W as a polynomial in
 * log x through the newest passes (a power law through two, a parabola
 * through three), and the root of h(x) = G(W(x)) - x by Newton.  W falls
 * as the circle flattens, nearly as a power of x (exponents 0.1-0.5 over
 * the library), so the first such step lands ~3x closer than the secant
 * of F through the same two passes.  NaN when the passes give no model
 * with W falling, or Newton leaves the tyre. */
static double load_model_root(const fixed_point *fp)
{
    const int n = fp->logs >= 3 ? 3 : 2;
    const double *L = fp->log_x + 3 - n, *Y = fp->log_w + 3 - n;
    if (fp->logs < 2 || L[n - 1] == L[n - 2] || (n == 3 && (L[0] == L[1] || L[0] == L[2])))
        return NAN;
    /* Newton's divided differences about the newest point */
    const double d1 = (Y[n - 1] - Y[n - 2]) / (L[n - 1] - L[n - 2]);
    const double d2 = n == 3 ? (d1 - (Y[1] - Y[0]) / (L[1] - L[0])) / (L[2] - L[0]) : 0.0;
    const double r = fp->s->r, kz = fp->stiffness * fp->s->z0;
    if (!(d1 < 0.0) || !isfinite(d2))
        return NAN;
    double x = exp(L[n - 1]);
    for (int k = 0; k < 8; ++k) {
        const double lx = log(x), dl = lx - L[n - 1];
        const double slope = d1 + d2 * (2.0 * lx - L[n - 1] - L[n - 2]); /* d log W / d log x */
        const double q = exp(Y[n - 1] + dl * (d1 + d2 * (lx - L[n - 2]))) / kz;
        const double sq = sqrt(q), s1 = sqrt(1.0 + q), G = r * (s1 + sq) * (s1 + sq);
        const double dh = G / (sq * s1) * q * slope / x - 1.0; /* dG/dq = G / sqrt(q (1 + q)) */
        const double step = (G - x) / dh;
        x -= step;
        if (!(x > r) || !isfinite(x) || !(dh < 0.0))
            return NAN;
        if (fabs(step) <= 1e-15 * x)
            break;
    }
    return x;
}

/* A cold solve's steps after the rigid pass and G(r): load-model roots
 * while they fall inside the bracket [lo, hi] the residuals' signs keep.  1 when
 * |F| <= tol; 0, the bracket left for Brent, when a step leaves it or after
 * MODEL_STEPS. */
#define MODEL_STEPS 6
static int load_model_steps(fixed_point *fp, double *lo, double *f_lo, double *hi, double *f_hi, double tol)
{
    for (int k = 0; k < MODEL_STEPS; ++k) {
        const double x = load_model_root(fp);
        if (!(x > *lo && x < *hi))
            return 0;
        const double f = residual(x, fp);
        if (fabs(f) <= tol)
            return 1;
        if (f > 0.0) {
            *lo = x;
            *f_lo = f;
        } else {
            *hi = x;
            *f_hi = f;
        }
    }
    return 0;
}

/* F' from the last two residuals (secant), else the slope the call was given:
 * the next warm start's.  F' <= -1 while G decreases; anything else is not
 * a slope worth a Newton step. */
static double newest_slope(const fixed_point *fp, double given)
{
    if (fp->residuals >= 2 && fp->x[1] != fp->x[0]) {
        const double d = (fp->f[1] - fp->f[0]) / (fp->x[1] - fp->x[0]);
        if (d < -0.5 && isfinite(d))
            return d;
    }
    return given;
}

static tt_status finish(const fixed_point *fp, tt_resultants *out, tt_pneumatic_answer *answer, int ok)
{
    *out = fp->last;
    answer->passes = fp->passes;
    answer->converged = ok;
    answer->slope = newest_slope(fp, fp->slope_guess);
    /* a Newton step from the final pass, when its residual is known: the
     * answer stands (within the tolerance), the next guess improves */
    const double x = fp->last_x, f = fp->f[1];
    const double root = answer->slope < 0.0 ? x - f / answer->slope : x;
    answer->root = fp->residuals > 0 && fp->x[1] == x && root > fp->s->r ? root : fp->s->r_star;
    return ok ? TT_OK : TT_NOT_CONVERGED;
}

static int opposite(double a, double b)
{
    return (a <= 0.0 && b >= 0.0) || (a >= 0.0 && b <= 0.0);
}

/* The root from (x0, f0) and (x1, f1), |f1| > tol: widen to a bracket if
 * they do not hold one, then Brent. */
static tt_root_result bracket_and_solve(fixed_point *fp, double x0, double f0, double x1, double f1,
                                        double tol)
{
    const tt_shape *s = fp->s;
    const tt_model *m = s->model;
    /* G is not monotone when braking shear lifts a flatter profile: widen
     * the bracket.  F(r) >= 0 always, and F < 0 for large r* (W is
     * bounded), so the search ends. */
    double x = x1, f = f1;
    while (!opposite(f0, f) && fp->passes < m->pneumatic_max_passes) {
        x0 = x;
        f0 = f;
        x = f > 0.0 ? 2.0 * x + f : s->r + 0.5 * (x - s->r);
        f = residual(x, fp);
    }
    x1 = x;
    f1 = f;
    if (!opposite(f0, f1))
        return (tt_root_result){x1, f1, 0, 0};
    const double lo = fmin(x0, x1), hi = fmax(x0, x1);
    /* F' = G' - 1 <= -1, so |F(x)| <= tol already puts x within tol of
     * the root: a residual test, not only a bracket width */
    return tt_root_brent(residual, fp, lo, hi, lo == x0 ? f0 : f1, lo == x0 ? f1 : f0, tol, tol,
                         m->pneumatic_max_passes - fp->passes);
}

/* A warm start with a slope: a Newton step from (x0, f0), then secants
 * through the newest two points until |F| <= tight.  The caller's tight is
 * a tenth of the tolerance: Brent's last step overshoots its tolerance by
 * far, and stopping just inside it would leave warm answers less converged
 * than cold ones.  Gives up after SECANT_STEPS, its last two points left
 * for the bracket. */
#define SECANT_STEPS 2
static int newton_then_secant(fixed_point *fp, double *x0, double *f0, double *x1, double *f1,
                              double tight)
{
    const double r = fp->s->r;
    *x1 = fmax(r, *x0 - *f0 / fp->slope_guess);
    *f1 = residual(*x1, fp);
    for (int k = 0;; ++k) {
        if (fabs(*f1) <= tight)
            return 1;
        if (k == SECANT_STEPS || *f1 == *f0)
            return 0;
        const double x2 = fmax(r, *x1 - *f1 * (*x1 - *x0) / (*f1 - *f0));
        *x0 = *x1;
        *f0 = *f1;
        *x1 = x2;
        *f1 = residual(x2, fp);
    }
}

tt_status tt_pneumatic_solve(tt_shape *s, double stiffness, double guess, double slope_guess,
                             tt_resultants *out, tt_pneumatic_answer *answer)
{
    fixed_point fp = {.s = s, .stiffness = stiffness, .last_x = s->r, .slope_guess = slope_guess};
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
        remember(&fp, x0, f0, s->b * fp.last.W);
    }
    const tt_resultants at_x0 = fp.last;

    if (m->pneumatic_passes > 0) { /* the report's loop: a fixed number of substitutions */
        double x = x0 + f0;
        for (int i = 0; i < m->pneumatic_passes; ++i) {
            pass_at(&fp, x);
            x = substitute_radius(&fp, s->b * fp.last.W);
        }
        finish(&fp, out, answer, fabs(x - fp.last_x) <= tol);
        return TT_OK; /* a fixed count of passes is the answer asked for, converged or not */
    }
    if (fabs(f0) <= tol) { /* x0 is the answer (on the rigid wheel: too little load to deflect) */
        if (!warm)
            set_circle(s, s->r);
        fp.last = at_x0;
        return finish(&fp, out, answer, 1);
    }
    double x1, f1;
    int done;
    if (warm && slope_guess < 0.0) {
        done = newton_then_secant(&fp, &x0, &f0, &x1, &f1, 0.1 * tol);
    } else { /* G is decreasing, so x0 and G(x0) = x0 + F(x0) bracket the root */
        x1 = fmax(s->r, x0 + f0);
        f1 = residual(x1, &fp);
        done = fabs(f1) <= tol;
        if (!done && !warm && f0 > 0.0 && f1 < 0.0) {
            double lo = x0, f_lo = f0, hi = x1, f_hi = f1;
            done = load_model_steps(&fp, &lo, &f_lo, &hi, &f_hi, tol);
            if (done) {
                x1 = fp.x[1];
                f1 = fp.f[1];
            } else {
                x0 = lo;
                f0 = f_lo;
                x1 = hi;
                f1 = f_hi;
            }
        }
    }
    tt_root_result root = {x1, f1, 0, 1};
    if (!done)
        root = bracket_and_solve(&fp, x0, f0, x1, f1, tol);
    if (fp.last_x != root.x)
        pass_at(&fp, root.x);
    return finish(&fp, out, answer, root.converged);
}
