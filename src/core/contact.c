/* Contact evaluation: angles, stresses and their resultants over the
 * contact (MODEL.md sections 4-9).
 *
 * Quadrature: the contact is cut at every kink of the integrand (BDC for
 * the return distribution, theta_m, the zero of the shear displacement when
 * braking, and where the lug shear switches between rubber friction and soil
 * strength).  Each piece gets a Gauss-Legendre rule; at the ends where the
 * pressure vanishes like (distance)^n the nodes are graded as u^beta,
 * which turns the endpoint singularity into a smooth integrand. */
#include <math.h>
#include <string.h>

#include "contact_internal.h"
#include "error.h"
#include "quadrature.h"
#include "roots.h"

#define MAX_CROSSINGS 4

typedef struct point {
    double theta, cs, sn;
    double R, z, p, tau;             /* base (or plain rim) */
    double R_lug, z_lug, p_lug, tau_lug;
    double cross;                    /* mu p_lug - soil strength of the lug shear */
} point;

double tt_slip_speed_ratio(double slip)
{
    return slip >= 0.0 ? 1.0 - slip : 1.0 / (1.0 + slip);
}

static double pressure_at_depth(const tt_shape *s, double z)
{
    return z > 0.0 ? s->k * exp(s->n * log(z)) : 0.0;
}

/* Radius along the ray (sin, -cos) to the substitute circle; the hub is
 * inside it so there is one root.  The two forms avoid cancellation. */
static double ray_radius(const tt_shape *s, double sn, double cs)
{
    if (!s->deformed)
        return s->r;
    const double ec = sn * s->cx - cs * s->cy;
    const double root = sqrt(ec * ec - s->cc);
    const double rho = ec <= 0.0 ? -s->cc / (root - ec) : ec + root;
    return rho < s->r ? rho : s->r;
}

double tt_shape_radius(const tt_shape *s, double theta)
{
    return ray_radius(s, sin(theta), cos(theta));
}

static double depth_base(const tt_shape *s, double R, double cs)
{
    return s->deformed ? R * cs - s->r * s->cos_f : s->r * (cs - s->cos_f);
}

static double depth_lug(const tt_shape *s, double R, double cs)
{
    return (R + s->t) * cs - (s->r + s->t) * s->cos_f;
}

void tt_shape_update_return(tt_shape *s)
{
    const double R0 = ray_radius(s, 0.0, 1.0);
    const double sr = sin(-s->theta_r), cr = cos(s->theta_r);
    const double Rx = ray_radius(s, sr, cr);
    s->ret_zu = depth_base(s, R0, 1.0);
    s->ret_zx = depth_base(s, Rx, cr);
    s->ret_pu = pressure_at_depth(s, s->ret_zu);
    s->ret_zu_lug = depth_lug(s, R0, 1.0);
    s->ret_zx_lug = depth_lug(s, Rx, cr);
    s->ret_pu_lug = pressure_at_depth(s, s->ret_zu_lug);
}

/* Unloading line through (zu, pu) and (zx, 0): the rim leaves the soil at
 * the exit angle.  For the rigid wheel with elastic return it is exactly
 * p = pu - k_u (zu - z). */
static double unloading(double z, double zu, double zx, double pu)
{
    if (!(zu > zx))
        return 0.0;
    const double p = pu * (z - zx) / (zu - zx);
    return p > 0.0 ? p : 0.0;
}

/* Shear displacement per unit radius: (theta_f - theta) - kappa (sin theta_f - sin theta). */
static double slip_arc(const tt_shape *s, double theta, double sn)
{
    return (s->theta_f - theta) - s->kappa * (s->sin_f - sn);
}

static double janosi_factor(const tt_shape *s, double j)
{
    return s->locked ? 1.0 : -expm1(-fabs(j) / s->K);
}

static void point_eval(const tt_shape *s, double theta, point *pt)
{
    const double cs = cos(theta), sn = sin(theta);
    pt->theta = theta;
    pt->cs = cs;
    pt->sn = sn;
    pt->R = ray_radius(s, sn, cs);
    pt->R_lug = pt->R + s->t;
    pt->z = depth_base(s, pt->R, cs);
    pt->z_lug = depth_lug(s, pt->R, cs);

    /* On the rigid wheel the lug depth is the base depth times (r+t)/r, so
     * every distribution gives p_lug = p ((r+t)/r)^n: one power, not two. */
    const int lug_separate = s->tread && s->deformed;
    pt->p_lug = 0.0;
    switch (s->model->pressure) {
    case TT_PRESSURE_BEKKER_FRONT:
        pt->p = pressure_at_depth(s, pt->z);
        if (lug_separate)
            pt->p_lug = pressure_at_depth(s, pt->z_lug);
        break;
    case TT_PRESSURE_BEKKER_RETURN:
        if (theta >= 0.0) {
            pt->p = pressure_at_depth(s, pt->z);
            if (lug_separate)
                pt->p_lug = pressure_at_depth(s, pt->z_lug);
        } else {
            pt->p = unloading(pt->z, s->ret_zu, s->ret_zx, s->ret_pu);
            if (lug_separate)
                pt->p_lug = unloading(pt->z_lug, s->ret_zu_lug, s->ret_zx_lug, s->ret_pu_lug);
        }
        break;
    case TT_PRESSURE_WONG_REECE:
        if (theta >= s->theta_m) {
            pt->p = pressure_at_depth(s, pt->z);
            if (lug_separate)
                pt->p_lug = pressure_at_depth(s, pt->z_lug);
        } else {
            /* equivalent angle: maps [-theta_r, theta_m] onto [theta_f, theta_m] */
            const double span = s->theta_m + s->theta_r;
            const double te =
                s->theta_f - (theta + s->theta_r) / span * (s->theta_f - s->theta_m);
            const double ce = cos(te);
            const double Re = s->deformed ? ray_radius(s, sin(te), ce) : s->r;
            pt->p = pressure_at_depth(s, depth_base(s, Re, ce));
            if (lug_separate)
                pt->p_lug = pressure_at_depth(s, depth_lug(s, Re, ce));
        }
        break;
    }
    if (s->tread && !s->deformed)
        pt->p_lug = pt->p * s->lug_pressure_factor;

    const double arc = slip_arc(s, theta, sn);
    const double sign = (s->locked || arc < 0.0) ? -1.0 : 1.0;
    const double strength = s->c + pt->p * s->tan_phi;
    if (s->tread && s->model->base_shear == TT_BASE_SHEAR_LITERAL)
        pt->tau = sign * strength;
    else
        pt->tau = sign * strength * janosi_factor(s, s->r * arc);

    if (s->tread) {
        const double rubber = s->mu * pt->p_lug;
        const double soil =
            (s->c + pt->p_lug * s->tan_phi) * janosi_factor(s, (s->r + s->t) * arc);
        pt->cross = rubber - soil;
        pt->tau_lug = sign * (rubber < soil ? rubber : soil);
    } else {
        pt->tau_lug = pt->cross = 0.0;
    }
}

static void accumulate(const tt_shape *s, const point *pt, double w, tt_resultants *acc)
{
    const double wb = s->tread ? (1.0 - s->a) * w : w;
    const double wl = s->tread ? s->a * w : 0.0;
    const double Rb = pt->R, Rl = pt->R_lug;
    const double cs = pt->cs, sn = pt->sn;
    acc->W += wb * Rb * (pt->p * cs + pt->tau * sn) + wl * Rl * (pt->p_lug * cs + pt->tau_lug * sn);
    acc->DP += wb * Rb * (pt->tau * cs - pt->p * sn) + wl * Rl * (pt->tau_lug * cs - pt->p_lug * sn);
    acc->M += wb * Rb * Rb * pt->tau + wl * Rl * Rl * pt->tau_lug;
    acc->thrust += wb * Rb * pt->tau * cs + wl * Rl * pt->tau_lug * cs;
    acc->compaction += wb * Rb * pt->p * sn + wl * Rl * pt->p_lug * sn;
    acc->area += w * Rb;
}

static void add_resultants(tt_resultants *acc, const tt_resultants *part)
{
    acc->W += part->W;
    acc->DP += part->DP;
    acc->M += part->M;
    acc->thrust += part->thrust;
    acc->compaction += part->compaction;
    acc->area += part->area;
}

/* A segment of the contact, parametrised by u in [0, 1]: linearly, or
 * graded as u^beta toward an end where the pressure vanishes like a
 * power (its integrand is then smooth in u).  Cuts inside a segment are
 * made in u, so a piece next to such an end keeps the grading. */
typedef enum map_kind { MAP_LINEAR, MAP_GRADED_LO, MAP_GRADED_HI } map_kind;

typedef struct segment {
    double a, b;
    map_kind kind;
} segment;

static double segment_theta(const tt_shape *s, const segment *g, double u, double *dtheta_du)
{
    const double h = g->b - g->a;
    if (g->kind == MAP_LINEAR) {
        *dtheta_du = h;
        return g->a + h * u;
    }
    double ub1 = u * u; /* u^(beta-1), beta = 3 or 4 */
    if (s->grading == 4)
        ub1 *= u;
    *dtheta_du = s->grading * h * ub1;
    const double ub = ub1 * u;
    return g->kind == MAP_GRADED_LO ? g->a + h * ub : g->b - h * ub;
}

static double segment_u(const tt_shape *s, const segment *g, double theta)
{
    const double t = (theta - g->a) / (g->b - g->a);
    if (g->kind == MAP_LINEAR)
        return t;
    return pow(g->kind == MAP_GRADED_LO ? t : 1.0 - t, 1.0 / s->grading);
}

/* Sign of the lug-shear branch indicator at u, for crossing detection.  At
 * a graded end both branches vanish, so the limit is read just inside. */
static double cross_sample(const tt_shape *s, const segment *g, double u)
{
    if (g->kind != MAP_LINEAR && u == 0.0)
        u = 1e-4;
    double dtheta;
    point pt;
    point_eval(s, segment_theta(s, g, u, &dtheta), &pt);
    return pt.cross;
}

static int sign_change(double a, double b)
{
    return (a > 0.0 && b < 0.0) || (a < 0.0 && b > 0.0);
}

static void add_bracket(double (*crossings)[2], int *found, int max, double lo, double hi)
{
    if (*found < max) {
        crossings[*found][0] = lo;
        crossings[*found][1] = hi;
        ++*found;
    }
}

/* Gauss-Legendre over [u0, u1] of a segment.  Records up to max_crossings
 * u-brackets where the lug shear changes branch; returns how many.  A sign
 * change between samples (the ends and the nodes) is a bracket; so is a
 * pair of crossings hiding between three samples, found where the parabola
 * through them dips across zero and the indicator does there too. */
static int integrate_piece(const tt_shape *s, const segment *g, double u0, double u1,
                           tt_resultants *acc, double (*crossings)[2], int max_crossings)
{
    const int nodes = s->model->nodes;
    const double *x = tt_gauss_rule_nodes(nodes);
    const double *w = tt_gauss_rule_weights(nodes);
    const double du = u1 - u0;
    double su[TT_MAX_NODES + 2], sc[TT_MAX_NODES + 2];
    for (int i = 0; i < nodes; ++i) {
        const double u = u0 + du * x[i];
        double dtheta;
        const double theta = segment_theta(s, g, u, &dtheta);
        point pt;
        point_eval(s, theta, &pt);
        accumulate(s, &pt, w[i] * du * dtheta, acc);
        su[i + 1] = u;
        sc[i + 1] = pt.cross;
    }
    if (max_crossings <= 0)
        return 0;
    const int m = nodes + 2;
    su[0] = u0;
    sc[0] = cross_sample(s, g, u0);
    su[m - 1] = u1;
    sc[m - 1] = cross_sample(s, g, u1);
    int found = 0;
    for (int i = 0; i + 1 < m; ++i) {
        if (sign_change(sc[i], sc[i + 1])) {
            add_bracket(crossings, &found, max_crossings, su[i], su[i + 1]);
            continue;
        }
        if (i + 2 >= m || sign_change(sc[i + 1], sc[i + 2]))
            continue;
        /* vertex of the parabola through samples i, i+1, i+2 */
        const double h1 = su[i + 1] - su[i], h2 = su[i + 2] - su[i + 1];
        const double d1 = (sc[i + 1] - sc[i]) / h1, d2 = (sc[i + 2] - sc[i + 1]) / h2;
        const double curv = (d2 - d1) / (h1 + h2);
        if (curv == 0.0 || (curv > 0.0) != (sc[i + 1] > 0.0))
            continue;
        const double uv = 0.5 * (su[i] + su[i + 1]) - d1 / (2.0 * curv);
        if (!(uv > su[i] && uv < su[i + 2]))
            continue;
        const double pv = sc[i + 1] + (uv - su[i + 1]) * (d1 + curv * (uv - su[i]));
        if (!sign_change(pv, sc[i + 1]) && pv != 0.0)
            continue;
        const double cv = cross_sample(s, g, uv);
        if (sign_change(cv, sc[i + 1])) {
            const int k = uv < su[i + 1] ? i : i + 1;
            add_bracket(crossings, &found, max_crossings, su[k], uv);
            add_bracket(crossings, &found, max_crossings, uv, su[k + 1]);
        }
    }
    return found;
}

typedef struct crossing_ctx {
    const tt_shape *s;
    const segment *g;
} crossing_ctx;

static double cross_at(double u, void *ctx)
{
    const crossing_ctx *c = ctx;
    return cross_sample(c->s, c->g, u);
}

static void sort_small(double *v, int n)
{
    for (int i = 1; i < n; ++i)
        for (int j = i; j > 0 && v[j - 1] > v[j]; --j) {
            const double t = v[j];
            v[j] = v[j - 1];
            v[j - 1] = t;
        }
}

/* [u0, u1] of a segment, cut again where the lug shear changes branch. */
static void integrate_range(const tt_shape *s, const segment *g, double u0, double u1,
                            tt_resultants *acc)
{
    tt_resultants part = {0};
    double brackets[MAX_CROSSINGS][2];
    const int found =
        integrate_piece(s, g, u0, u1, &part, brackets, s->tread ? MAX_CROSSINGS : 0);
    if (found == 0) {
        add_resultants(acc, &part);
        return;
    }
    crossing_ctx ctx = {s, g};
    double cuts[MAX_CROSSINGS + 2];
    int n = 0;
    cuts[n++] = u0;
    for (int i = 0; i < found; ++i) {
        const double lo = brackets[i][0], hi = brackets[i][1];
        cuts[n++] = tt_root_brent(cross_at, &ctx, lo, hi, cross_at(lo, &ctx), cross_at(hi, &ctx),
                                  1e-10, 0.0, 60)
                        .x;
    }
    sort_small(cuts + 1, found);
    cuts[n++] = u1;
    for (int i = 0; i + 1 < n; ++i)
        if (cuts[i + 1] > cuts[i])
            integrate_piece(s, g, cuts[i], cuts[i + 1], acc, NULL, 0);
}

/* Angles where the shear displacement changes sign inside the contact
 * (only when braking, kappa > 1).  slip_arc is monotone between -theta_c,
 * theta_c = acos(1/kappa), so each monotone piece holds at most one root;
 * the piece ending at theta_f (where the arc is 0) holds none inside. */
static double arc_at(double theta, void *ctx)
{
    return slip_arc((const tt_shape *)ctx, theta, sin(theta));
}

static int shear_reversals(const tt_shape *s, double *roots)
{
    if (s->locked || !(s->kappa > 1.0))
        return 0;
    const double tc = acos(1.0 / s->kappa);
    double ends[4];
    int n = 0;
    ends[n++] = s->lo;
    if (-tc > s->lo && -tc < s->theta_f)
        ends[n++] = -tc;
    if (tc > s->lo && tc < s->theta_f)
        ends[n++] = tc;
    ends[n++] = s->theta_f;
    int found = 0;
    for (int i = 0; i + 2 < n; ++i) { /* every piece but the one ending at theta_f */
        const double u = ends[i], v = ends[i + 1];
        const double fu = arc_at(u, (void *)s), fv = arc_at(v, (void *)s);
        if ((fu < 0.0 && fv > 0.0) || (fu > 0.0 && fv < 0.0))
            roots[found++] = tt_root_brent(arc_at, (void *)s, u, v, fu, fv, 1e-15, 0.0, 80).x;
    }
    return found;
}

/* The segments between the kinks known in advance: BDC (return
 * distribution) and theta_m (Wong-Reece).  p vanishes like a power at
 * theta_f and at the rear end of the Wong-Reece rear region, whose
 * equivalent angle is theta_f there. */
static int contact_segments(const tt_shape *s, segment *seg)
{
    int n = 0;
    switch (s->model->pressure) {
    case TT_PRESSURE_BEKKER_FRONT:
        break;
    case TT_PRESSURE_BEKKER_RETURN:
        if (s->lo < 0.0)
            seg[n++] = (segment){s->lo, 0.0, MAP_LINEAR};
        seg[n++] = (segment){0.0, s->theta_f, MAP_GRADED_HI};
        return n;
    case TT_PRESSURE_WONG_REECE:
        if (s->theta_m > s->lo)
            seg[n++] = (segment){s->lo, s->theta_m, MAP_GRADED_LO};
        if (s->theta_m < s->theta_f)
            seg[n++] = (segment){s->theta_m, s->theta_f, MAP_GRADED_HI};
        return n;
    }
    seg[n++] = (segment){s->lo, s->theta_f, MAP_GRADED_HI};
    return n;
}

void tt_shape_integrate(const tt_shape *s, tt_resultants *out)
{
    segment seg[2];
    const int count = contact_segments(s, seg);
    double reversals[2];
    const int nrev = shear_reversals(s, reversals);
    memset(out, 0, sizeof *out);
    for (int k = 0; k < count; ++k) {
        double cuts[4];
        int n = 0;
        cuts[n++] = 0.0;
        for (int i = 0; i < nrev; ++i)
            if (reversals[i] > seg[k].a && reversals[i] < seg[k].b)
                cuts[n++] = segment_u(s, &seg[k], reversals[i]);
        sort_small(cuts + 1, n - 1);
        cuts[n++] = 1.0;
        for (int i = 0; i + 1 < n; ++i)
            if (cuts[i + 1] > cuts[i])
                integrate_range(s, &seg[k], cuts[i], cuts[i + 1], out);
    }
}

void tt_shape_profile_metrics(const tt_shape *s, double *soil_sinkage, double *contact_length)
{
    if (!s->deformed) {
        *soil_sinkage = s->z0;
        *contact_length = s->r * (s->theta_f - s->lo);
        return;
    }
    const double ex = s->r * s->sin_f, ey = -s->r * s->cos_f;
    const double xx = -s->r * sin(s->theta_r), xy = -s->r * cos(s->theta_r);
    const double chord = hypot(ex - xx, ey - xy);
    *contact_length = 2.0 * s->r_star * asin(fmin(1.0, chord / (2.0 * s->r_star)));
    if (s->cx >= xx && s->cx <= ex)
        *soil_sinkage = -(s->cy - s->r_star) - s->r * s->cos_f;
    else
        *soil_sinkage = fmax(0.0, -xy - s->r * s->cos_f);
}

static tt_status check_inputs(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                              double z0, double slip, tt_error *err)
{
    tt_status st = tt_terrain_validate(soil, err);
    if (st == TT_OK)
        st = tt_tyre_validate(tyre, err);
    if (st == TT_OK)
        st = tt_model_validate(model, err);
    if (st != TT_OK)
        return st;
    if (!(z0 > 0.0 && z0 <= tyre->radius)) {
        tt_error_set(err, "hub sinkage z0 = %g m is outside (0, %g] m (0 < z0 <= radius)", z0,
                     tyre->radius);
        return TT_ERR_DOMAIN;
    }
    if (!(slip >= -1.0 && slip <= 1.0)) {
        tt_error_set(err, "slip = %g is outside [-1, 1]", slip);
        return TT_ERR_DOMAIN;
    }
    return TT_OK;
}

static tt_status shape_setup(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                             double z0, double slip, tt_shape *s, tt_error *err)
{
    tt_status st = check_inputs(soil, tyre, model, z0, slip, err);
    if (st != TT_OK)
        return st;
    memset(s, 0, sizeof *s);
    st = tt_terrain_pressure_coefficient(soil, tyre->width, &s->k, err);
    if (st != TT_OK)
        return st;
    s->model = model;
    s->n = soil->n;
    s->c = soil->c;
    s->tan_phi = tan(soil->phi);
    s->K = soil->K;
    s->r = tyre->radius;
    s->b = tyre->width;
    s->tread = model->tread;
    s->t = model->tread ? tyre->lug_height : 0.0;
    s->a = tyre->lug_fraction;
    s->mu = tyre->lug_friction;
    s->lug_pressure_factor = pow((s->r + s->t) / s->r, s->n);
    /* node grading u^beta at an edge where p ~ x^n: the integrand then
     * behaves like u^(beta (n+1) - 1); beta = 4 keeps that smooth for the
     * small exponents of the clays */
    s->grading = s->n < 0.45 ? 4 : 3;
    s->locked = slip <= -1.0;
    s->kappa = s->locked ? INFINITY : tt_slip_speed_ratio(slip);
    s->z0 = z0;
    s->cos_f = 1.0 - z0 / s->r;
    s->sin_f = sqrt(z0 / s->r * (2.0 - z0 / s->r));
    s->theta_f = acos(s->cos_f);
    s->r_star = s->r;

    double theta_r = 0.0;
    if (model->pressure != TT_PRESSURE_BEKKER_FRONT) {
        if (model->exit == TT_EXIT_LAMBDA) {
            theta_r = acos(1.0 - model->lambda * z0 / s->r);
        } else if (model->exit == TT_EXIT_RETURN) {
            const double pu = pressure_at_depth(s, z0);
            const double ku = soil->k0 + soil->Au * z0;
            const double ze = ku > 0.0 ? fmax(0.0, z0 - pu / ku) : 0.0;
            const double cr = s->cos_f + ze / s->r;
            theta_r = cr >= 1.0 ? 0.0 : acos(cr);
        }
        theta_r = fmin(theta_r, s->theta_f);
    }
    s->theta_r = theta_r;
    s->lo = -theta_r;
    if (model->pressure == TT_PRESSURE_WONG_REECE) {
        const double shift = soil->c1 + soil->c2 * slip;
        const double tm = model->theta_m == TT_THETA_M_TOTAL
                              ? shift * (s->theta_f + theta_r) - theta_r
                              : shift * s->theta_f;
        s->theta_m = fmin(fmax(tm, -theta_r), s->theta_f);
    }
    tt_shape_update_return(s);
    return TT_OK;
}

static tt_status evaluate(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                          double z0, double slip, double r_star_guess, tt_shape *s,
                          tt_contact *out, tt_error *err)
{
    if (!(r_star_guess >= 0.0) || !isfinite(r_star_guess)) {
        tt_error_set(err, "r* guess = %g m must be 0 (none) or a finite radius", r_star_guess);
        return TT_ERR_INVALID;
    }
    tt_status st = shape_setup(soil, tyre, model, z0, slip, s, err);
    if (st != TT_OK)
        return st;
    tt_resultants res;
    int passes = 0, converged = 1;
    if (model->pneumatic)
        st = tt_pneumatic_solve(s, tyre->stiffness, r_star_guess, &res, &passes, &converged);
    else
        tt_shape_integrate(s, &res);
    if (st < 0) {
        tt_error_set(err, "the pneumatic iteration lost its bracket at z0 = %g m, slip = %g", z0, slip);
        return st;
    }
    tt_contact c;
    c.W = s->b * res.W;
    c.DP = s->b * res.DP;
    c.M = s->b * res.M;
    c.thrust = s->b * res.thrust;
    c.compaction = s->b * res.compaction;
    c.contact_area = s->b * res.area;
    c.theta_f = s->theta_f;
    c.theta_r = s->theta_r;
    c.theta_m = s->theta_m;
    c.r_star = s->r_star;
    c.passes = passes;
    c.converged = converged;
    c.deflection = model->pneumatic ? fmax(c.W, 0.0) / tyre->stiffness : 0.0;
    tt_shape_profile_metrics(s, &c.soil_sinkage, &c.contact_length);
    const double check[] = {c.W, c.DP, c.M, c.thrust, c.compaction, c.contact_area, c.r_star,
                            c.soil_sinkage, c.contact_length};
    for (size_t i = 0; i < sizeof check / sizeof check[0]; ++i) {
        if (!isfinite(check[i])) {
            tt_error_set(err, "non-finite result at z0 = %g m, slip = %g", z0, slip);
            return TT_ERR_NONFINITE;
        }
    }
    *out = c;
    return st;
}

tt_kinematics tt_kinematics_at(double z0, double slip)
{
    const tt_kinematics kin = {z0, slip, 0.0, 0.0, 0.0, NULL};
    return kin;
}

tt_status tt_contact_evaluate(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                              const tt_kinematics *kin, tt_contact *out, tt_error *err)
{
    if (kin->slip_angle != 0.0 || kin->ground_slope != 0.0 || kin->terrain_state) {
        tt_error_set(err, "slip angle %g rad, ground slope %g rad and a pre-loaded terrain state "
                          "are not modelled yet: they must be 0, 0 and NULL",
                     kin->slip_angle, kin->ground_slope);
        return TT_ERR_INVALID;
    }
    tt_shape s;
    return evaluate(soil, tyre, model, kin->hub_sinkage, kin->slip, kin->r_star_guess, &s, out, err);
}

tt_status tt_contact_eval(const tt_terrain *soil, const tt_tyre *tyre, const tt_model *model,
                          double z0, double slip, tt_contact *out, tt_error *err)
{
    const tt_kinematics kin = tt_kinematics_at(z0, slip);
    return tt_contact_evaluate(soil, tyre, model, &kin, out, err);
}

tt_status tt_contact_eval_warm(const tt_terrain *soil, const tt_tyre *tyre,
                               const tt_model *model, double z0, double slip,
                               double r_star_guess, tt_contact *out, tt_error *err)
{
    tt_kinematics kin = tt_kinematics_at(z0, slip);
    kin.r_star_guess = r_star_guess;
    return tt_contact_evaluate(soil, tyre, model, &kin, out, err);
}

tt_status tt_contact_distribution(const tt_terrain *soil, const tt_tyre *tyre,
                                  const tt_model *model, double z0, double slip, size_t count,
                                  tt_stress_sample *samples, tt_contact *out, tt_error *err)
{
    if (count < 2 || !samples) {
        tt_error_set(err, "a distribution needs at least 2 sample points (got %zu)", count);
        return TT_ERR_CAPACITY;
    }
    tt_shape s;
    tt_contact c;
    const tt_status st = evaluate(soil, tyre, model, z0, slip, 0.0, &s, &c, err);
    if (st < 0)
        return st;
    for (size_t i = 0; i < count; ++i) {
        const double theta =
            i + 1 == count ? s.theta_f : s.lo + (s.theta_f - s.lo) * (double)i / (double)(count - 1);
        point pt;
        point_eval(&s, theta, &pt);
        tt_stress_sample *x = &samples[i];
        x->theta = theta;
        x->radius = pt.R;
        x->depth = fmax(0.0, pt.z);
        x->pressure = pt.p;
        x->shear = pt.tau;
        x->lug_pressure = pt.p_lug;
        x->lug_shear = pt.tau_lug;
        const double values[] = {x->radius, x->depth, x->pressure, x->shear, x->lug_pressure, x->lug_shear};
        for (size_t k = 0; k < sizeof values / sizeof values[0]; ++k)
            if (!isfinite(values[k])) {
                tt_error_set(err, "the stress at theta = %.6g deg is not finite (the terrain's values "
                                  "give pressures beyond double precision)", theta * 180.0 / M_PI);
                return TT_ERR_NONFINITE;
            }
    }
    *out = c;
    return st;
}

double tt_tractive_efficiency(const tt_contact *contact, double slip, double radius)
{
    if (!(contact->M > 0.0) || slip < 0.0)
        return 0.0;
    return contact->DP * (1.0 - slip) * radius / contact->M;
}
