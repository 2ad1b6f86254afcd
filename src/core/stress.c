/* The integrand at one point (MODEL.md sections 5-7). */
#include "stress.h"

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

static double janosi_factor(const tt_shape *s, double j)
{
    return s->locked ? 1.0 : -expm1(-fabs(j) / s->K);
}

void tt_stress_at(const tt_shape *s, double theta, tt_point *pt)
{
    const double cs = cos(theta), sn = sin(theta);
    pt->theta = theta;
    pt->cs = cs;
    pt->sn = sn;
    pt->R = tt_shape_ray_radius(s, sn, cs);
    pt->R_lug = pt->R + s->t;
    pt->z = tt_shape_depth_base(s, pt->R, cs);
    pt->z_lug = tt_shape_depth_lug(s, pt->R, cs);

    /* On the rigid wheel the lug depth is the base depth times (r+t)/r, so
     * every distribution gives p_lug = p ((r+t)/r)^n: one power, not two. */
    const int lug_separate = s->tread && s->deformed;
    pt->p_lug = 0.0;
    switch (s->model->pressure) {
    case TT_PRESSURE_BEKKER_FRONT:
        pt->p = tt_shape_pressure_at_depth(s, pt->z);
        if (lug_separate)
            pt->p_lug = tt_shape_pressure_at_depth(s, pt->z_lug);
        break;
    case TT_PRESSURE_BEKKER_RETURN:
        if (theta >= 0.0) {
            pt->p = tt_shape_pressure_at_depth(s, pt->z);
            if (lug_separate)
                pt->p_lug = tt_shape_pressure_at_depth(s, pt->z_lug);
        } else {
            pt->p = unloading(pt->z, s->ret_zu, s->ret_zx, s->ret_pu);
            if (lug_separate)
                pt->p_lug = unloading(pt->z_lug, s->ret_zu_lug, s->ret_zx_lug, s->ret_pu_lug);
        }
        break;
    case TT_PRESSURE_WONG_REECE:
        if (theta >= s->theta_m) {
            pt->p = tt_shape_pressure_at_depth(s, pt->z);
            if (lug_separate)
                pt->p_lug = tt_shape_pressure_at_depth(s, pt->z_lug);
        } else {
            /* equivalent angle: maps [-theta_r, theta_m] onto [theta_f, theta_m] */
            const double span = s->theta_m + s->theta_r;
            const double te =
                s->theta_f - (theta + s->theta_r) / span * (s->theta_f - s->theta_m);
            const double ce = cos(te);
            const double Re = s->deformed ? tt_shape_ray_radius(s, sin(te), ce) : s->r;
            pt->p = tt_shape_pressure_at_depth(s, tt_shape_depth_base(s, Re, ce));
            if (lug_separate)
                pt->p_lug = tt_shape_pressure_at_depth(s, tt_shape_depth_lug(s, Re, ce));
        }
        break;
    }
    if (s->tread && !s->deformed)
        pt->p_lug = pt->p * s->lug_pressure_factor;

    const double arc = tt_slip_arc(s, theta, sn);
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

