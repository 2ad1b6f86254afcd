/* The kinks of the integrand known before integrating, and the segments
 * between them (see contact_segments.h). */
#include "contact/contact_segments.h"

#include <math.h>

#include "numerics/roots.h"
#include "contact/stress.h"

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

static int reload_kinks(const tt_shape *s, double *roots)
{
    if (!s->rutted)
        return 0;
    segment seg[2];
    const int count = tt_contact_segments(s, seg);
    int found = 0;
    for (int k = 0; k < count; ++k) {
        if (s->model->pressure == TT_PRESSURE_BEKKER_RETURN && seg[k].b <= 0.0)
            continue; /* behind BDC the return's unloading line rules */
        for (int lug = 0; lug <= s->tread; ++lug) {
            reload_ctx ctx = {s, lug};
            const double fa = reload_at(seg[k].a, &ctx), fb = reload_at(seg[k].b, &ctx);
            if (tt_sign_change(fa, fb))
                roots[found++] = tt_root_brent(reload_at, &ctx, seg[k].a, seg[k].b, fa, fb, 1e-15, 0.0, 80).x;
        }
    }
    return found;
}

/* The segments between the kinks known in advance: BDC (return
 * distribution) and theta_m (Wong-Reece).  p vanishes like a power at
 * theta_f and at the rear end of the Wong-Reece rear region, whose
 * equivalent angle is theta_f there. */
int tt_contact_segments(const tt_shape *s, segment *seg)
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

int tt_contact_kinks(const tt_shape *s, double *kinks)
{
    int n = shear_reversals(s, kinks);
    n += unloading_zeros(s, kinks + n);
    n += reload_kinks(s, kinks + n);
    return n;
}
