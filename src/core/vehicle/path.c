/* The ground along the path (terratyre/path.h). */
#include "terratyre/path.h"
#include "base/constants.h"

#include <math.h>
#include <stdio.h>

#include "base/choice_table.h"
#include "base/error.h"
#include "vehicle/vehicle_choices.h"

TT_CHOICE_TABLE(tt_choice_profile, TT_PROFILE_LIST, "profile", "ground profile along the path")

const char *tt_profile_kind_name(tt_profile_kind kind)
{
    return tt_choice_name(&tt_choice_profile, (int)kind);
}

void tt_path_spline(const double *x, const double *h, size_t count, double *m, double *work)
{
    /* natural spline (m = 0 at both ends): the tridiagonal system by the
     * Thomas algorithm, the sweep's factors in work */
    m[0] = m[count - 1] = 0.0;
    for (size_t i = 1; i + 1 < count; ++i) {
        const double a = x[i] - x[i - 1], b = x[i + 1] - x[i];
        const double rhs = 6.0 * ((h[i + 1] - h[i]) / b - (h[i] - h[i - 1]) / a);
        const double diag = 2.0 * (a + b) - (i > 1 ? a * work[i - 1] : 0.0);
        work[i] = b / diag;
        m[i] = (rhs - (i > 1 ? a * m[i - 1] : 0.0)) / diag;
    }
    for (size_t i = count - 2; i >= 1; --i) {
        m[i] -= work[i] * m[i + 1];
        if (i == 1)
            break;
    }
}

/* The table's segment [x[lo], x[lo + 1]] holding x (the first or last
 * beyond the ends). */
static size_t table_segment(const tt_path *p, double x)
{
    size_t lo = 0, hi = p->count - 1; /* x[lo] <= x < x[hi] */
    while (hi - lo > 1) {
        const size_t mid = lo + (hi - lo) / 2;
        if (p->x[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* The table at x: linear, or the natural cubic spline; level beyond the ends. */
static void table_height(const tt_path *p, double x, double *h, double *dh)
{
    const size_t n = p->count;
    if (x <= p->x[0] || x >= p->x[n - 1]) {
        *h = x <= p->x[0] ? p->h[0] : p->h[n - 1];
        *dh = 0.0;
        return;
    }
    const size_t lo = table_segment(p, x), hi = lo + 1;
    const double L = p->x[hi] - p->x[lo], t = (x - p->x[lo]) / L;
    if (!p->cubic) {
        *h = p->h[lo] + t * (p->h[hi] - p->h[lo]);
        *dh = (p->h[hi] - p->h[lo]) / L;
        return;
    }
    const double a = 1.0 - t, ml = p->m[lo], mh = p->m[hi];
    *h = a * p->h[lo] + t * p->h[hi] + L * L / 6.0 * ((a * a * a - a) * ml + (t * t * t - t) * mh);
    *dh = (p->h[hi] - p->h[lo]) / L + L / 6.0 * ((1.0 - 3.0 * a * a) * ml + (3.0 * t * t - 1.0) * mh);
}

/* How far x is from [a, b]: 0 inside. */
static double distance_to(double x, double a, double b)
{
    return x < a ? a - x : x > b ? x - b : 0.0;
}

/* A table's features are its segments: the shorter of the one under x and
 * its neighbours. */
static double table_scale(const tt_path *p, double x)
{
    const size_t lo = table_segment(p, x);
    double L = p->x[lo + 1] - p->x[lo];
    if (lo > 0)
        L = fmin(L, p->x[lo] - p->x[lo - 1]);
    if (lo + 2 < p->count)
        L = fmin(L, p->x[lo + 2] - p->x[lo + 1]);
    return L;
}

double tt_path_travel_limit(const tt_path *p, double x, double reach)
{
    double limit = INFINITY;
    if (p->kind == TT_PROFILE_TABLE && p->x && p->count >= 2)
        limit = distance_to(x, p->x[0] - reach, p->x[p->count - 1] + reach) + 0.25 * table_scale(p, x);
    else if (p->kind == TT_PROFILE_SINE)
        limit = distance_to(x, p->start - reach, INFINITY) + 0.25 * p->length;
    else if (p->kind != TT_PROFILE_FLAT)
        limit = distance_to(x, p->start - reach, p->start + p->length + reach) + 0.25 * p->length;
    /* a soil boundary changes the forces while the contact crosses it */
    for (int k = 0; k < p->soil_count; ++k)
        limit = fmin(limit, distance_to(x, p->soil_start[k] - reach, p->soil_start[k] + reach) + 0.25 * reach);
    return limit;
}

void tt_path_height(const tt_path *p, double x, double *h, double *dh)
{
    const double u = (x - p->start) / p->length, H = p->height;
    *h = *dh = 0.0;
    switch (p->kind) {
    case TT_PROFILE_FLAT:
        return;
    case TT_PROFILE_TABLE:
        table_height(p, x, h, dh);
        return;
    case TT_PROFILE_SINE:
        if (u >= 0.0) {
            *h = H * sin(2.0 * TT_PI * u);
            *dh = H * 2.0 * TT_PI / p->length * cos(2.0 * TT_PI * u);
        }
        return;
    default:
        break;
    }
    if (u <= 0.0)
        return;
    if (u >= 1.0) { /* past the shape: a step and a ramp stay up */
        *h = p->kind == TT_PROFILE_STEP || p->kind == TT_PROFILE_RAMP ? H : 0.0;
        return;
    }
    switch (p->kind) {
    case TT_PROFILE_BUMP:
    case TT_PROFILE_RUT: {
        const double sign = p->kind == TT_PROFILE_RUT ? -1.0 : 1.0;
        *h = sign * 0.5 * H * (1.0 - cos(2.0 * TT_PI * u));
        *dh = sign * 0.5 * H * 2.0 * TT_PI / p->length * sin(2.0 * TT_PI * u);
        return;
    }
    case TT_PROFILE_STEP:
        *h = 0.5 * H * (1.0 - cos(TT_PI * u));
        *dh = 0.5 * H * TT_PI / p->length * sin(TT_PI * u);
        return;
    case TT_PROFILE_RAMP:
        *h = H * u;
        *dh = H / p->length;
        return;
    default:
        return;
    }
}

/* The steepest slope on the table's segment i (the linear one's own; the
 * spline's derivative is quadratic there, steepest at an end or at its
 * vertex), and where it is. */
static double table_steepest(const tt_path *p, size_t i, double *where)
{
    const double L = p->x[i + 1] - p->x[i];
    double best = (p->h[i + 1] - p->h[i]) / L;
    *where = p->x[i];
    if (!p->cubic)
        return best;
    const double ml = p->m[i], mh = p->m[i + 1];
    double t[3] = {0.0, 1.0, ml != mh ? ml / (ml - mh) : 0.0};
    for (int k = 0; k < 3; ++k) {
        if (!(t[k] >= 0.0 && t[k] <= 1.0))
            continue;
        const double a = 1.0 - t[k];
        const double dh = (p->h[i + 1] - p->h[i]) / L +
                          L / 6.0 * ((1.0 - 3.0 * a * a) * ml + (3.0 * t[k] * t[k] - 1.0) * mh);
        if (k == 0 || fabs(dh) > fabs(best)) {
            best = dh;
            *where = p->x[i] + t[k] * L;
        }
    }
    return best;
}

int tt_path_patch(const tt_path *p, double x)
{
    int k = -1;
    for (int i = 0; i < p->soil_count; ++i)
        if (x >= p->soil_start[i])
            k = i;
    return k;
}

tt_status tt_path_validate(const tt_path *p, double max_slope, tt_error *err)
{
    if ((unsigned)p->kind >= TT_PROFILE_COUNT) {
        tt_error_set(err, "unknown ground profile %d", (int)p->kind);
        return TT_ERR_INVALID;
    }
    if (p->kind != TT_PROFILE_FLAT && p->kind != TT_PROFILE_TABLE &&
        (!(p->length > 0.0 && p->length < 1e7) || !isfinite(p->start) || !(fabs(p->height) < 1e3))) {
        tt_error_set(err, "profile %s: start %g m, length %g m and height %g m must be finite, the length > 0",
                     tt_profile_kind_name(p->kind), p->start, p->length, p->height);
        return TT_ERR_INVALID;
    }
    if (p->kind == TT_PROFILE_TABLE) {
        if (!p->x || !p->h || p->count < 2 || (p->cubic && !p->m)) {
            tt_error_set(err, "a profile table needs at least 2 points");
            return TT_ERR_INVALID;
        }
        for (size_t i = 0; i < p->count; ++i)
            if (!isfinite(p->x[i]) || !isfinite(p->h[i]) || (i > 0 && !(p->x[i] > p->x[i - 1]))) {
                tt_error_set(err, "profile point %zu (x = %g m, height = %g m) must be finite and x increasing",
                             i + 1, p->x[i], p->h[i]);
                return TT_ERR_INVALID;
            }
    }
    /* no stretch steeper than the wheel meets as a local slope: a table's
     * interpolant segment by segment, a shape sampled finely */
    const size_t samples = p->kind == TT_PROFILE_TABLE ? p->count - 1 : p->kind == TT_PROFILE_FLAT ? 0 : 2001;
    for (size_t i = 0; i < samples; ++i) {
        double x, dh;
        if (p->kind == TT_PROFILE_TABLE) {
            dh = table_steepest(p, i, &x);
        } else {
            double h;
            x = p->start + 2.0 * p->length * (double)i / 2000.0;
            tt_path_height(p, x, &h, &dh);
        }
        if (!(fabs(dh) <= max_slope)) {
            tt_error_set(err, "the profile is %.3g deg steep at x = %g m; the wheel meets the ground as a local "
                              "slope only up to %.3g deg",
                         atan(fabs(dh)) * 180.0 / TT_PI, x, atan(max_slope) * 180.0 / TT_PI);
            return TT_ERR_DOMAIN;
        }
    }
    for (int i = 0; i < p->soil_count; ++i) {
        if (!isfinite(p->soil_start[i]) || (i > 0 && !(p->soil_start[i] > p->soil_start[i - 1]))) {
            tt_error_set(err, "soil patch %d starts at %g m: the starts must increase", i + 1, p->soil_start[i]);
            return TT_ERR_INVALID;
        }
        tt_status st = tt_terrain_validate(&p->soils[i], err);
        if (st != TT_OK)
            return st;
    }
    return TT_OK;
}
