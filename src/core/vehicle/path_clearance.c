/* The hub's clearance above the ground: its distance to the nearest ground
 * point, and the ground's normal there (terratyre/path.h).  A wheel meets
 * the ground where the ground comes closest to its hub, so the contact is
 * evaluated normal to that direction: on a straight slope this is the
 * tangent line's distance, on a corner the corner's. */
#include "terratyre/path.h"

#include <math.h>

/* The nearest point to (px, pz) on the segment (ax, az)-(bx, bz): its
 * squared distance, and the point in (gx, gz). */
static double segment_nearest(double px, double pz, double ax, double az, double bx, double bz, double *gx,
                              double *gz)
{
    const double ux = bx - ax, uz = bz - az, len2 = ux * ux + uz * uz;
    double t = len2 > 0.0 ? ((px - ax) * ux + (pz - az) * uz) / len2 : 0.0;
    t = fmin(1.0, fmax(0.0, t));
    *gx = ax + t * ux;
    *gz = az + t * uz;
    return (px - *gx) * (px - *gx) + (pz - *gz) * (pz - *gz);
}

/* A polyline's vertex k (0 <= k < n): the table's points, or the ramp's
 * foot and top. */
static void vertex(const tt_path *p, size_t k, double *x, double *h)
{
    if (p->kind == TT_PROFILE_TABLE) {
        *x = p->x[k];
        *h = p->h[k];
    } else {
        *x = p->start + (k ? p->length : 0.0);
        *h = k ? p->height : 0.0;
    }
}

/* Piecewise-linear ground, held level beyond its ends: the nearest point
 * over the segments within reach of the hub. */
static void polyline_nearest(const tt_path *p, double px, double pz, double reach, double *gx, double *gz)
{
    const size_t n = p->kind == TT_PROFILE_TABLE ? p->count : 2;
    double x0, h0, xn, hn;
    vertex(p, 0, &x0, &h0);
    vertex(p, n - 1, &xn, &hn);
    /* the level stretches beyond the ends, cut to the reach */
    double best = INFINITY, qx, qz;
    if (px - reach < x0) {
        best = segment_nearest(px, pz, fmin(px - reach, x0), h0, x0, h0, gx, gz);
    }
    if (px + reach > xn) {
        const double d = segment_nearest(px, pz, xn, hn, fmax(px + reach, xn), hn, &qx, &qz);
        if (d < best) {
            best = d;
            *gx = qx;
            *gz = qz;
        }
    }
    for (size_t k = 0; k + 1 < n; ++k) {
        double ax, az, bx, bz;
        vertex(p, k, &ax, &az);
        vertex(p, k + 1, &bx, &bz);
        if (bx < px - reach || ax > px + reach)
            continue;
        const double d = segment_nearest(px, pz, ax, az, bx, bz, &qx, &qz);
        if (d < best) {
            best = d;
            *gx = qx;
            *gz = qz;
        }
    }
    if (!isfinite(best)) { /* nothing within reach: the ground under the hub */
        *gx = px;
        tt_path_height(p, px, gz, &qz);
    }
}

/* Smooth ground: the foot of the perpendicular from the hub onto the
 * tangent line, moved along the ground until it stops (a fixed point,
 * contracting by about the clearance times the curvature); golden-section
 * search over the reach where that does not settle. */
static void smooth_nearest(const tt_path *p, double px, double pz, double reach, double *gx, double *gz)
{
    double x = px, h, dh;
    for (int i = 0; i < 60; ++i) {
        tt_path_height(p, x, &h, &dh);
        const double c2 = 1.0 / (1.0 + dh * dh);
        const double next = x + ((px - x) + (pz - h) * dh) * c2; /* foot on the tangent line at x */
        const double step = next - x;
        x = next;
        if (fabs(step) <= 1e-14 * (1.0 + fabs(px)) + 1e-15) {
            tt_path_height(p, x, gz, &dh);
            *gx = x;
            return;
        }
    }
    double a = px - reach, b = px + reach;
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    for (int i = 0; i < 200 && b - a > 1e-13 * (1.0 + fabs(px)); ++i) {
        const double c = b - g * (b - a), d = a + g * (b - a);
        double hc, hd;
        tt_path_height(p, c, &hc, &dh);
        tt_path_height(p, d, &hd, &dh);
        if ((c - px) * (c - px) + (pz - hc) * (pz - hc) < (d - px) * (d - px) + (pz - hd) * (pz - hd))
            b = d;
        else
            a = c;
    }
    *gx = 0.5 * (a + b);
    tt_path_height(p, *gx, gz, &dh);
}

double tt_path_clearance(const tt_path *p, double x, double hub_height, double reach, double *sin_a,
                         double *cos_a)
{
    double h, dh;
    tt_path_height(p, x, &h, &dh);
    if (!(hub_height > h) || p->kind == TT_PROFILE_FLAT) { /* at or below the ground under it */
        *cos_a = 1.0 / sqrt(1.0 + dh * dh);
        *sin_a = dh * *cos_a;
        return (hub_height - h) * *cos_a;
    }
    double gx = x, gz = h;
    if (p->kind == TT_PROFILE_RAMP || (p->kind == TT_PROFILE_TABLE && !p->cubic))
        polyline_nearest(p, x, hub_height, reach, &gx, &gz);
    else
        smooth_nearest(p, x, hub_height, fmin(reach, hub_height - h), &gx, &gz);
    const double ux = x - gx, uz = hub_height - gz, d = sqrt(ux * ux + uz * uz);
    if (!(d > 0.0)) {
        *cos_a = 1.0 / sqrt(1.0 + dh * dh);
        *sin_a = dh * *cos_a;
        return 0.0;
    }
    *sin_a = -ux / d; /* the normal from the ground to the hub is (-sin a, cos a) */
    *cos_a = uz / d;
    return d;
}
