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

#include "contact/contact_quadrature.h"
#include "contact/contact_segments.h"
#include "numerics/quadrature.h"
#include "numerics/roots.h"
#include "contact/stress.h"

#define MAX_CROSSINGS 4     /* of one indicator */
#define MAX_CROSSINGS_ALL 6 /* of both (independent shear) */

/* The weighted sums over the nodes, in node order.  Each node's terms are
 * formed first, in loops the compiler vectorises, then added one node after
 * another: the same operations in the same order as a single loop. */
static void accumulate(const tt_shape *s, const tt_nodes *q, const double *w, int n,
                       tt_resultants *acc)
{
    double tW[TT_MAX_NODES], tDP[TT_MAX_NODES], tM[TT_MAX_NODES], tH[TT_MAX_NODES],
        tRc[TT_MAX_NODES], tA[TT_MAX_NODES];
    /* 1 * w is w: no branch in the loop, so it vectorises */
    const double base = s->tread ? 1.0 - s->a : 1.0, lug = s->tread ? s->a : 0.0;
    for (int i = 0; i < n; ++i) {
        const double wb = base * w[i];
        const double wl = lug * w[i];
        const double Rb = q->R[i], Rl = q->R_lug[i];
        const double cs = q->cs[i], sn = q->sn[i];
        const double p = q->p[i], tau = q->tau[i], pl = q->p_lug[i], tl = q->tau_lug[i];
        tW[i] = wb * Rb * (p * cs + tau * sn) + wl * Rl * (pl * cs + tl * sn);
        tDP[i] = wb * Rb * (tau * cs - p * sn) + wl * Rl * (tl * cs - pl * sn);
        tM[i] = wb * Rb * Rb * tau + wl * Rl * Rl * tl;
        tH[i] = wb * Rb * tau * cs + wl * Rl * tl * cs;
        tRc[i] = wb * Rb * p * sn + wl * Rl * pl * sn;
        tA[i] = w[i] * Rb;
    }
    for (int i = 0; i < n; ++i) {
        acc->W += tW[i];
        acc->DP += tDP[i];
        acc->M += tM[i];
        acc->thrust += tH[i];
        acc->compaction += tRc[i];
        acc->area += tA[i];
    }
    if (!s->lateral)
        return;
    for (int i = 0; i < n; ++i) {
        const double wb = base * w[i];
        const double wl = lug * w[i];
        const double Rb = q->R[i], Rl = q->R_lug[i], sn = q->sn[i];
        const double fb = wb * Rb * q->tau_y[i], fl = wl * Rl * q->tau_lug_y[i];
        acc->Fy += fb + fl;
        acc->Mz += fb * Rb * sn + fl * Rl * sn; /* lever arm x = R sin(theta) */
        acc->side_F += w[i] * q->side[i];
        acc->side_M += w[i] * q->side[i] * Rb * sn;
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
    acc->Fy += part->Fy;
    acc->Mz += part->Mz;
    acc->side_F += part->side_F;
    acc->side_M += part->side_M;
}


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

/* The lug-shear branch indicator at u (which: 0 along the wheel, 1 across
 * it under independent shear), for crossing detection, and the lug depth
 * there. */
static double cross_sample(const tt_shape *s, const segment *g, double u, int which, double *z_lug)
{
    double dtheta;
    tt_point pt;
    tt_stress_at(s, segment_theta(s, g, u, &dtheta), &pt);
    *z_lug = pt.z_lug;
    return which ? pt.cross_y : pt.cross;
}

/* Where the indicator at an end of a piece is read.  At a graded end both
 * branches vanish, so the limit is read just inside. */
static double end_u(const segment *g, double u)
{
    return g->kind == MAP_LINEAR || u != 0.0 ? u : 1e-4;
}

/* Whether the indicator read at an end counts: not when the lug depth
 * there is below what the subtraction resolves (the rubber branch is then
 * 0 by rounding, not by physics, and a bisection toward it would chase
 * that jump). */
static int end_resolved(const tt_shape *s, const segment *g, double u, double z_lug)
{
    return end_u(g, u) == u || z_lug > 1024.0 * DBL_EPSILON * (s->r + s->t);
}

/* u-interval holding one change of branch, with the indicator at its ends */
typedef struct bracket {
    double lo, hi, f_lo, f_hi;
    int which;
} bracket;

typedef struct bracket_list {
    bracket *b;
    int found, max;
} bracket_list;

static void add_bracket(bracket_list *list, double lo, double hi, double f_lo, double f_hi, int which)
{
    if (list->found < list->max)
        list->b[list->found++] = (bracket){lo, hi, f_lo, f_hi, which};
}

/* Brackets of indicator which over the samples su, sc [first, last].  A
 * sign change between samples is a bracket; so is a pair of crossings
 * hiding between three samples, found where the parabola through them
 * dips across zero and the indicator does there too. */
static void scan_indicator(const tt_shape *s, const segment *g, const double *su, const double *sc,
                           int first, int last, int which, bracket_list *list)
{
    for (int i = first; i < last; ++i) {
        if (tt_sign_change(sc[i], sc[i + 1])) {
            add_bracket(list, su[i], su[i + 1], sc[i], sc[i + 1], which);
            continue;
        }
        if (i + 2 > last || tt_sign_change(sc[i + 1], sc[i + 2]))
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
        if (!tt_sign_change(pv, sc[i + 1]) && pv != 0.0)
            continue;
        double z_lug;
        const double cv = cross_sample(s, g, uv, which, &z_lug);
        if (tt_sign_change(cv, sc[i + 1])) {
            const int k = uv < su[i + 1] ? i : i + 1;
            add_bracket(list, su[k], uv, sc[k], cv, which);
            add_bracket(list, uv, su[k + 1], cv, sc[k + 1], which);
        }
    }
}

/* Gauss-Legendre over [u0, u1] of a segment.  Records up to max_crossings
 * u-brackets where the lug shear changes branch; returns how many.  The
 * ends' indicators ride along with the nodes (elements nodes and
 * nodes + 1), so the search costs no separate evaluations. */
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
    const int search = max_crossings > 0;
    if (search) {
        double dtheta;
        q.theta[nodes] = segment_theta(s, g, end_u(g, u0), &dtheta);
        q.theta[nodes + 1] = segment_theta(s, g, end_u(g, u1), &dtheta);
    }
    tt_stress_nodes(s, search ? nodes + 2 : nodes, &q);
    accumulate(s, &q, weight, nodes, acc);
    if (!search)
        return 0;
    /* samples first..last: the ends (unless unresolved) and the nodes */
    const int m = nodes + 2;
    su[0] = u0;
    su[m - 1] = u1;
    bracket_list list = {crossings, 0, max_crossings};
    const int indicators = s->lateral && !s->isotropic ? 2 : 1;
    const int first = end_resolved(s, g, u0, q.z_lug[nodes]) ? 0 : 1;
    const int last = end_resolved(s, g, u1, q.z_lug[nodes + 1]) ? m - 1 : m - 2;
    for (int which = 0; which < indicators; ++which) {
        const double *cross = which ? q.cross_y : q.cross;
        for (int i = 0; i < nodes; ++i)
            sc[i + 1] = cross[i];
        sc[0] = cross[nodes];
        sc[m - 1] = cross[nodes + 1];
        scan_indicator(s, g, su, sc, first, last, which, &list);
    }
    return list.found;
}

typedef struct crossing_ctx {
    const tt_shape *s;
    const segment *g;
    int which;
} crossing_ctx;

static double cross_at(double u, void *ctx)
{
    const crossing_ctx *c = ctx;
    double z_lug;
    return cross_sample(c->s, c->g, u, c->which, &z_lug);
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
    bracket brackets[MAX_CROSSINGS_ALL];
    const int max = !s->tread ? 0 : s->lateral && !s->isotropic ? MAX_CROSSINGS_ALL : MAX_CROSSINGS;
    const int found = integrate_piece(s, g, u0, u1, &part, brackets, max);
    if (found == 0) {
        add_resultants(acc, &part);
        return;
    }
    double cuts[MAX_CROSSINGS_ALL + 2];
    int n = 0;
    cuts[n++] = u0;
    for (int i = 0; i < found; ++i) {
        const bracket *b = &brackets[i];
        crossing_ctx ctx = {s, g, b->which};
        cuts[n++] = tt_root_brent(cross_at, &ctx, b->lo, b->hi, b->f_lo, b->f_hi, 1e-10, 0.0, 60).x;
    }
    sort_small(cuts + 1, found);
    cuts[n++] = u1;
    for (int i = 0; i + 1 < n; ++i)
        if (cuts[i + 1] > cuts[i])
            integrate_piece(s, g, cuts[i], cuts[i + 1], acc, NULL, 0);
}


void tt_shape_integrate(const tt_shape *s, tt_resultants *out)
{
    segment seg[2];
    const int count = tt_contact_segments(s, seg);
    double kinks[8];
    const int nkinks = tt_contact_kinks(s, kinks);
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

