/* Side-wall bulldozing under a slip angle (docs/steering.md).
 *
 * The wheel moving sideways pushes its leading side wall into the soil.
 * Each strip of the wall at the rim point theta is a vertical blade of
 * depth h = z(theta) (the rim's depth below the surface) and horizontal
 * width dx = d(R sin theta); Hegedus' bulldozing resistance per unit blade
 * width, as Ishigami et al. (2007) use it, is
 *   R_b(h) = D1 (c h + D2 gamma h^2 / 2),
 *   D1 = cot X_c + tan(X_c + phi),  D2 = cot X_c + cot^2 X_c / cot phi,
 *   X_c = pi/4 - phi/2 (the failure angle of the soil wedge).
 * Ishigami et al. apply it in full at any beta != 0 over the weight
 * (r - h cos theta) dtheta (bulldozing = full, their published integral),
 * so F_y jumps at beta = 0; full-horizontal applies it in full over the
 * strips' horizontal width.  A passive resistance needs the wall to move before it
 * is mobilised: bulldozing = mobilised scales each strip by 1 - exp(-|j_y| /
 * K_b) of its lateral displacement on the rim, with the lateral shear's
 * modulus K_b (K isotropic, Ky independent); that is continuous through
 * beta = 0 and Ishigami's at large beta. */
#include <math.h>
#include "base/constants.h"

#include "base/error.h"
#include "contact/side_wall.h"
#include "contact/janosi.h"

tt_status tt_side_wall_setup(tt_shape *s, const tt_terrain *soil, tt_error *err)
{
    if (s->side_wall == TT_BULLDOZING_NONE)
        return TT_OK;
    if (!(soil->gamma > 0.0) || !isfinite(soil->gamma)) {
        tt_error_set(err, "side-wall bulldozing reads the soil unit weight gamma (N/m^3), which the terrain "
                          "gives as %g: give gamma > 0, or bulldozing = none", soil->gamma);
        return TT_ERR_INVALID;
    }
    const double xc = TT_PI / 4 - soil->phi / 2, cot_xc = 1.0 / tan(xc);
    const double d1 = cot_xc + tan(xc + soil->phi);
    const double d2 = cot_xc + cot_xc * cot_xc * tan(soil->phi);
    s->bd_c = d1 * soil->c;
    s->bd_g = 0.5 * d1 * d2 * soil->gamma;
    return TT_OK;
}

/* d(R sin theta)/dtheta: R cos theta on the rigid rim; on the substitute
 * circle R' = R (cx cos + cy sin) / (R - e), e = cx sin - cy cos, from
 * |R u - C| = r* (u = (sin, -cos)); the rim's cap R = r has R' = 0. */
static double strip_width(const tt_shape *s, double R, double sn, double cs)
{
    if (!s->deformed || !(R < s->r))
        return R * cs;
    const double ec = sn * s->cx - cs * s->cy;
    return R * (s->cx * cs + s->cy * sn) / (R - ec) * sn + R * cs;
}

void tt_side_wall_nodes(const tt_shape *s, int n, tt_nodes *q)
{
    if (n < 1)
        return;
    if (s->side_wall == TT_BULLDOZING_NONE) {
        for (int i = 0; i < n; ++i)
            q->side[i] = 0.0;
        return;
    }
    double m[TT_STRESS_CAP], ay[TT_STRESS_CAP];
    if (s->side_wall == TT_BULLDOZING_WALL_TRAVEL) {
        /* the soil at the strip met the wheel's front r sin theta_f - R sin
         * theta ago along the heading; the wall has moved into it by that
         * times v_y / v_x since, whether the wheel rolls or is locked (v_x
         * = 0 while sliding: without end, in full) */
        const double lateral_per_advance = s->lateral_given ? s->lateral_rate / s->kappa : s->tan_beta;
        const double front = s->r * sin(s->theta_f), modulus = s->isotropic ? s->K : s->Ky;
        for (int i = 0; i < n; ++i) {
            const double travel = fabs((front - q->R[i] * q->sn[i]) * lateral_per_advance);
            m[i] = isnan(travel) ? 0.0 : isfinite(travel) ? -expm1(-travel / modulus) : 1.0;
        }
    } else {
        for (int i = 0; i < n; ++i) {
            m[i] = 1.0;
            ay[i] = s->locked          ? 0.0 /* the lateral arc */
                    : s->lateral_given ? (s->theta_f - q->theta[i]) * s->lateral_rate
                                       : s->kappa * (s->theta_f - q->theta[i]) * s->tan_beta;
        }
        if (s->side_wall == TT_BULLDOZING_MOBILISED)
            tt_janosi_factors(s, ay, s->isotropic ? s->K : s->Ky, m, NULL, n); /* the lateral shear's; 1 when locked */
    }
    const int published = s->side_wall == TT_BULLDOZING_FULL;
    for (int i = 0; i < n; ++i) {
        const double h = q->z[i] > 0.0 ? q->z[i] : 0.0;
        /* Ishigami's weight on the loaded radius R (r on the rigid rim) */
        const double width = published ? q->R[i] - h * q->cs[i] : strip_width(s, q->R[i], q->sn[i], q->cs[i]);
        q->side[i] = m[i] * h * (s->bd_c + s->bd_g * h) * width;
    }
}
