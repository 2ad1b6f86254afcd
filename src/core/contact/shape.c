/* The loaded shape's geometry (MODEL.md sections 5, 6 and 8). */
#include "contact/shape.h"

/* The soil under each surface is loaded to that surface's depth at BDC and
 * unloads with Wong's stiffness k_u = k0 + Au z_u.  The contact ends at
 * -theta_r (set by the rigid rim's return) whatever pressure is left: on a
 * capped exit, on the lug tips and on the deformed rim that pressure can be
 * positive; where the line reaches zero first the rest carries none. */
void tt_shape_update_return(tt_shape *s)
{
    const double R0 = tt_shape_ray_radius(s, 0.0, 1.0);
    s->ret_zu = tt_shape_depth_base(s, R0, 1.0);
    s->ret_pu = tt_shape_pressure_at_depth(s, s->ret_zu);
    s->ret_ku = s->k0 + s->Au * (s->ret_zu + s->rut_surface); /* k_u of the total depth */
    s->ret_zu_lug = tt_shape_depth_lug(s, R0, 1.0);
    s->ret_pu_lug = tt_shape_pressure_at_depth(s, s->ret_zu_lug);
    s->ret_ku_lug = s->k0 + s->Au * (s->ret_zu_lug + s->rut_surface);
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

