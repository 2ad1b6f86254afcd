/* The resultants of the stresses over the contact.
 *
 * Quadrature: the contact is cut at every kink of the integrand (BDC for
 * the return distribution and the zeros of its unloading lines, theta_m,
 * the zero of the shear displacement when braking, and where the lug shear
 * switches between rubber friction and soil strength).  Each piece gets a Gauss-Legendre rule; at the ends where the
 * pressure vanishes like (distance)^n the nodes are graded as u^beta,
 * which turns the endpoint singularity into a smooth integrand. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "contact_quadrature.h"
#include "quadrature.h"
#include "roots.h"
#include "stress.h"

#define MAX_CROSSINGS 4

/* The weighted sums over the nodes, in node order. */
static void accumulate(const tt_shape *s, const tt_nodes *q, const double *w, int n,
                       tt_resultants *acc)
{
    for (int i = 0; i < n; ++i) {
        const double wb = s->tread ? (1.0 - s->a) * w[i] : w[i];
        const double wl = s->tread ? s->a * w[i] : 0.0;
        const double Rb = q->R[i], Rl = q->R_lug[i];
        const double cs = q->cs[i], sn = q->sn[i];
        const double p = q->p[i], tau = q->tau[i], pl = q->p_lug[i], tl = q->tau_lug[i];
        acc->W += wb * Rb * (p * cs + tau * sn) + wl * Rl * (pl * cs + tl * sn);
        acc->DP += wb * Rb * (tau * cs - p * sn) + wl * Rl * (tl * cs - pl * sn);
        acc->M += wb * Rb * Rb * tau + wl * Rl * Rl * tl;
        acc->thrust += wb * Rb * tau * cs + wl * Rl * tl * cs;
        acc->compaction += wb * Rb * p * sn + wl * Rl * pl * sn;
        acc->area += w[i] * Rb;
    }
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

/* The lug-shear branch indicator at u, for crossing detection, and the lug
 * depth there. */
static double cross_sample(const tt_shape *s, const segment *g, double u, double *z_lug)
{
    double dtheta;
    tt_point pt;
    tt_stress_at(s, segment_theta(s, g, u, &dtheta), &pt);
    *z_lug = pt.z_lug;
    return pt.cross;
}

/* The indicator at an end of a piece.  At a graded end both branches
 * vanish, so the limit is read just inside; returns 0 when the lug depth
 * there is below what the subtraction resolves (the rubber branch is then
 * 0 by rounding, not by physics, and a bisection toward it would chase
 * that jump). */
static int end_sample(const tt_shape *s, const segment *g, double u, double *cross)
{
    double z_lug;
    if (g->kind == MAP_LINEAR || u != 0.0) {
        *cross = cross_sample(s, g, u, &z_lug);
        return 1;
    }
    *cross = cross_sample(s, g, 1e-4, &z_lug);
    return z_lug > 1024.0 * DBL_EPSILON * (s->r + s->t);
}

static int sign_change(double a, double b)
{
    return (a > 0.0 && b < 0.0) || (a < 0.0 && b > 0.0);
}

/* u-interval holding one change of branch, with the indicator at its ends */
typedef struct bracket {
    double lo, hi, f_lo, f_hi;
} bracket;

static void add_bracket(bracket *crossings, int *found, int max, double lo, double hi,
                        double f_lo, double f_hi)
{
    if (*found < max)
        crossings[(*found)++] = (bracket){lo, hi, f_lo, f_hi};
}

/* Gauss-Legendre over [u0, u1] of a segment.  Records up to max_crossings
 * u-brackets where the lug shear changes branch; returns how many.  A sign
 * change between samples (the ends and the nodes) is a bracket; so is a
 * pair of crossings hiding between three samples, found where the parabola
 * through them dips across zero and the indicator does there too. */
static int integrate_piece(const tt_shape *s, const segment *g, double u0, double u1,
                           tt_resultants *acc, bracket *crossings, int max_crossings)
{
    const int nodes = s->model->nodes;
    const double *x = tt_gauss_rule_nodes(nodes);
    const double *w = tt_gauss_rule_weights(nodes);
    const double du = u1 - u0;
    double su[TT_MAX_NODES + 2], sc[TT_MAX_NODES + 2], weight[TT_MAX_NODES];
    tt_nodes q;
    for (int i = 0; i < nodes; ++i) {
        const double u = u0 + du * x[i];
        double dtheta;
        q.theta[i] = segment_theta(s, g, u, &dtheta);
        weight[i] = w[i] * du * dtheta;
        su[i + 1] = u;
    }
    tt_stress_nodes(s, nodes, &q);
    accumulate(s, &q, weight, nodes, acc);
    for (int i = 0; i < nodes; ++i)
        sc[i + 1] = q.cross[i];
    if (max_crossings <= 0)
        return 0;
    /* samples first..last: the ends (unless unresolved) and the nodes */
    const int m = nodes + 2;
    su[0] = u0;
    su[m - 1] = u1;
    const int first = end_sample(s, g, u0, &sc[0]) ? 0 : 1;
    const int last = end_sample(s, g, u1, &sc[m - 1]) ? m - 1 : m - 2;
    int found = 0;
    for (int i = first; i < last; ++i) {
        if (sign_change(sc[i], sc[i + 1])) {
            add_bracket(crossings, &found, max_crossings, su[i], su[i + 1], sc[i], sc[i + 1]);
            continue;
        }
        if (i + 2 > last || sign_change(sc[i + 1], sc[i + 2]))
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
        double z_lug;
        const double cv = cross_sample(s, g, uv, &z_lug);
        if (sign_change(cv, sc[i + 1])) {
            const int k = uv < su[i + 1] ? i : i + 1;
            add_bracket(crossings, &found, max_crossings, su[k], uv, sc[k], cv);
            add_bracket(crossings, &found, max_crossings, uv, su[k + 1], cv, sc[k + 1]);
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
    double z_lug;
    return cross_sample(c->s, c->g, u, &z_lug);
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
    bracket brackets[MAX_CROSSINGS];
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
        const bracket *b = &brackets[i];
        cuts[n++] = tt_root_brent(cross_at, &ctx, b->lo, b->hi, b->f_lo, b->f_hi, 1e-10, 0.0, 60).x;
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
 * the piece ending at theta_f (where the arc is 0) holds none inside.  The
 * towed wheel's arc is >= 0 in front of theta_m and starts from 0 there, so
 * the search runs behind theta_m. */
static double arc_at(double theta, void *ctx)
{
    return tt_slip_arc((const tt_shape *)ctx, theta, sin(theta));
}

static int shear_reversals(const tt_shape *s, double *roots)
{
    if (s->locked || !(s->kappa > 1.0))
        return 0;
    const double tc = acos(1.0 / s->kappa), hi = s->towed ? s->theta_m : s->theta_f;
    double ends[4];
    int n = 0;
    ends[n++] = s->lo;
    if (-tc > s->lo && -tc < hi)
        ends[n++] = -tc;
    if (tc > s->lo && tc < hi)
        ends[n++] = tc;
    ends[n++] = hi;
    int found = 0;
    for (int i = 0; i + 2 < n; ++i) { /* every piece but the one ending at hi */
        const double u = ends[i], v = ends[i + 1];
        const double fu = arc_at(u, (void *)s), fv = arc_at(v, (void *)s);
        if ((fu < 0.0 && fv > 0.0) || (fu > 0.0 && fv < 0.0))
            roots[found++] = tt_root_brent(arc_at, (void *)s, u, v, fu, fv, 1e-15, 0.0, 80).x;
    }
    return found;
}

/* Where Wong's unloading line of the rim or of the lug tips reaches zero
 * inside the rear contact (Bekker with return): the pressure has a kink
 * there.  The line falls monotonically from p_u at BDC toward the exit. */
typedef struct unloading_ctx {
    const tt_shape *s;
    int lug;
} unloading_ctx;

static double unloading_at(double theta, void *ctx)
{
    const unloading_ctx *c = ctx;
    tt_point pt;
    tt_stress_at(c->s, theta, &pt);
    const tt_shape *s = c->s;
    return c->lug ? s->ret_pu_lug - s->ret_ku_lug * (s->ret_zu_lug - pt.z_lug)
                  : s->ret_pu - s->ret_ku * (s->ret_zu - pt.z);
}

static int unloading_zeros(const tt_shape *s, double *roots)
{
    if (s->model->pressure != TT_PRESSURE_BEKKER_RETURN || !(s->lo < 0.0))
        return 0;
    int found = 0;
    for (int lug = 0; lug <= s->tread; ++lug) {
        unloading_ctx ctx = {s, lug};
        const double f0 = lug ? s->ret_pu_lug : s->ret_pu, flo = unloading_at(s->lo, &ctx);
        if (f0 > 0.0 && flo < -1e-12 * f0)
            roots[found++] = tt_root_brent(unloading_at, &ctx, s->lo, 0.0, flo, f0, 1e-15, 0.0, 80).x;
    }
    return found;
}

/* Where a rutted soil's reload line meets the loading curve (the law's
 * depth equals the reload depth): a kink of the pressure.  The law's depth
 * is monotone along each segment, so each holds at most one. */
typedef struct reload_ctx {
    const tt_shape *s;
    int lug;
} reload_ctx;

static double reload_at(double theta, void *ctx)
{
    const reload_ctx *c = ctx;
    double zb, zl;
    tt_stress_law_depths_at(c->s, theta, &zb, &zl);
    return (c->lug ? zl : zb) - c->s->reload_depth;
}

static int contact_segments(const tt_shape *s, segment *seg);

static int reload_kinks(const tt_shape *s, double *roots)
{
    if (!s->rutted)
        return 0;
    segment seg[2];
    const int count = contact_segments(s, seg);
    int found = 0;
    for (int k = 0; k < count; ++k) {
        if (s->model->pressure == TT_PRESSURE_BEKKER_RETURN && seg[k].b <= 0.0)
            continue; /* behind BDC the return's unloading line rules */
        for (int lug = 0; lug <= s->tread; ++lug) {
            reload_ctx ctx = {s, lug};
            const double fa = reload_at(seg[k].a, &ctx), fb = reload_at(seg[k].b, &ctx);
            if (sign_change(fa, fb))
                roots[found++] = tt_root_brent(reload_at, &ctx, seg[k].a, seg[k].b, fa, fb, 1e-15, 0.0, 80).x;
        }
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
    double kinks[8];
    int nkinks = shear_reversals(s, kinks);
    nkinks += unloading_zeros(s, kinks + nkinks);
    nkinks += reload_kinks(s, kinks + nkinks);
    memset(out, 0, sizeof *out);
    for (int k = 0; k < count; ++k) {
        double cuts[10];
        int n = 0;
        cuts[n++] = 0.0;
        for (int i = 0; i < nkinks; ++i)
            if (kinks[i] > seg[k].a && kinks[i] < seg[k].b)
                cuts[n++] = segment_u(s, &seg[k], kinks[i]);
        sort_small(cuts + 1, n - 1);
        cuts[n++] = 1.0;
        for (int i = 0; i + 1 < n; ++i)
            if (cuts[i + 1] > cuts[i])
                integrate_range(s, &seg[k], cuts[i], cuts[i + 1], out);
    }
}

