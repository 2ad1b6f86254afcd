/* The angle of maximum stress of the Wong-Reece distribution (MODEL.md 6;
 * under a slip angle, docs/steering.md). */
#include "contact/max_stress_angle.h"

#include <math.h>

#include "base/constants.h"

/* Wong & Reece 1967 Part II: at theta_m the absolute velocity of the rim
 * leans from the rim's normal by the angle of the passive failure plane,
 * pi/4 - phi/2: tan(pi/4 - phi/2) = (cos theta_m - 1/kappa) / sin theta_m,
 * whose root is acos(cos(d) / kappa) - d with d = pi/4 - phi/2. */
double tt_towed_theta_m(double phi, double kappa)
{
    const double d = TT_PI / 4 - phi / 2;
    return acos(cos(d) / kappa) - d;
}

/* c1 + c2 i, with the coefficients linear in |beta| under a slip angle
 * (the source authors fit them so; c1b, c2b not given: constant) */
static double coefficient(const tt_terrain *soil, double slip, double beta)
{
    double c1 = soil->c1, c2 = soil->c2;
    if (beta != 0.0) {
        if (!isnan(soil->c1b))
            c1 += soil->c1b * fabs(beta);
        if (!isnan(soil->c2b))
            c2 += soil->c2b * fabs(beta);
    }
    return c1 + c2 * slip;
}

void tt_shape_set_theta_m(tt_shape *s, const tt_terrain *soil, const tt_model *model, double slip, double beta)
{
    const double theta_r = s->theta_r;
    s->towed = model->braking == TT_BRAKING_TOWED && slip < 0.0;
    double tm;
    if (model->theta_m == TT_THETA_M_FIXED)
        tm = model->max_stress_angle;
    else if (s->towed)
        tm = tt_towed_theta_m(soil->phi, s->kappa);
    else if (model->theta_m == TT_THETA_M_TOTAL)
        tm = coefficient(soil, slip, beta) * (s->theta_f + theta_r) - theta_r;
    else
        tm = coefficient(soil, slip, beta) * s->theta_f;
    s->theta_m = fmin(fmax(tm, -theta_r), s->theta_f);
    s->sin_m = sin(s->theta_m);
    /* Part II's front region: the soil wedge moves with the rim so that
     * the slip vanishes at the entry and at theta_m */
    const double span = s->theta_f - s->theta_m;
    s->towed_rate = span > 1e-12 ? (s->sin_f - s->sin_m) / span : cos(s->theta_f);
}
