/* The integrand over the nodes (MODEL.md sections 5-7), one array pass per
 * step so that the transcendentals go through the vector kernels. */
#include "contact/stress.h"
#include "contact/janosi.h"
#include "contact/side_wall.h"
#include "contact/stress_combined.h"

#include "numerics/vector_math.h"

/* Wong's unloading line p = pu - ku (zu - z), never below zero. */
static double unloading(double z, double zu, double pu, double ku)
{
    const double p = pu - ku * (zu - z);
    return p > 0.0 ? p : 0.0;
}

/* p = k z^n, 0 above the surface: k exp(n log z) through the kernels (the
 * arrays' form of tt_shape_pressure_at_depth, rutted soil included). */
static void pressure_at_depths(const tt_shape *s, const double *z, double *p, int n)
{
    double arg[2 * TT_STRESS_CAP];
    int i = 0;
    do /* n >= 1: a do-loop lets the compiler see arg written */
        arg[i] = z[i] > 0.0 ? z[i] + s->rut_surface : 1.0;
    while (++i < n);
    s->vm->log(arg, p, n);
    for (i = 0; i < n; ++i)
        arg[i] = s->n * p[i];
    s->vm->exp(arg, p, n);
    for (i = 0; i < n; ++i)
        p[i] = z[i] > 0.0 ? s->k * p[i] : 0.0;
    if (!s->rutted)
        return;
    for (i = 0; i < n; ++i) {
        if (!(z[i] > 0.0))
            continue;
        p[i] = z[i] <= s->reload_depth ? s->reload_k * z[i] : p[i] < s->reload_pu ? s->reload_pu : p[i];
    }
}

/* Wong-Reece's rear region [-theta_r, theta_m] mapped onto [theta_f, theta_m]. */
static inline double equivalent_angle(const tt_shape *s, double theta)
{
    return s->theta_f - (theta + s->theta_r) / (s->theta_m + s->theta_r) * (s->theta_f - s->theta_m);
}

/* Depths the pressure law sees.  Wong-Reece maps the rear region
 * [-theta_r, theta_m] onto [theta_f, theta_m] (the equivalent angle) and
 * takes the depth there; elsewhere it is the point's own depth. */
static void law_depths(const tt_shape *s, int n, const tt_nodes *q, double *zb, double *zl)
{
    int rear = 0;
    for (int i = 0; i < n; ++i) {
        zb[i] = q->z[i];
        zl[i] = q->z_lug[i];
        rear |= s->model->pressure == TT_PRESSURE_WONG_REECE && q->theta[i] < s->theta_m;
    }
    if (!rear)
        return;
    double te[TT_STRESS_CAP], se[TT_STRESS_CAP], ce[TT_STRESS_CAP];
    for (int i = 0; i < n; ++i)
        te[i] = equivalent_angle(s, q->theta[i]);
    s->vm->sincos(te, se, ce, n);
    for (int i = 0; i < n; ++i) {
        if (!(q->theta[i] < s->theta_m))
            continue;
        const double Re = s->deformed ? tt_shape_ray_radius(s, se[i], ce[i]) : s->r;
        zb[i] = tt_shape_depth_base(s, Re, ce[i]);
        zl[i] = tt_shape_depth_lug(s, Re, ce[i]);
    }
}

void tt_stress_law_depths_at(const tt_shape *s, double theta, double *zb, double *zl)
{
    tt_point pt;
    tt_stress_at(s, theta, &pt);
    *zb = pt.z;
    *zl = pt.z_lug;
    if (s->model->pressure != TT_PRESSURE_WONG_REECE || !(theta < s->theta_m))
        return;
    const double te = equivalent_angle(s, theta), se = sin(te), ce = cos(te);
    const double Re = s->deformed ? tt_shape_ray_radius(s, se, ce) : s->r;
    *zb = tt_shape_depth_base(s, Re, ce);
    *zl = tt_shape_depth_lug(s, Re, ce);
}

static void normal_stress(const tt_shape *s, int n, tt_nodes *q)
{
    /* the rim's depths, then the lug tips', so that one kernel call takes both */
    double z[2 * TT_STRESS_CAP], p[2 * TT_STRESS_CAP];
    law_depths(s, n, q, z, z + n);
    /* On the rigid wheel the lug depth is the base depth times (r+t)/r, so
     * every distribution gives p_lug = p ((r+t)/r)^n: one power, not two. */
    const int lug_separate = s->tread && (s->deformed || s->rutted);
    pressure_at_depths(s, z, p, lug_separate ? 2 * n : n);
    for (int i = 0; i < n; ++i)
        q->p[i] = p[i];
    if (lug_separate)
        for (int i = 0; i < n; ++i)
            q->p_lug[i] = p[n + i];
    else
        for (int i = 0; i < n; ++i)
            q->p_lug[i] = s->tread ? q->p[i] * s->lug_pressure_factor : 0.0;
    if (s->model->pressure != TT_PRESSURE_BEKKER_RETURN)
        return;
    for (int i = 0; i < n; ++i) {
        if (!(q->theta[i] < 0.0))
            continue;
        q->p[i] = unloading(q->z[i], s->ret_zu, s->ret_pu, s->ret_ku);
        if (s->tread)
            q->p_lug[i] = unloading(q->z_lug[i], s->ret_zu_lug, s->ret_pu_lug, s->ret_ku_lug);
    }
}

static void shear_stress(const tt_shape *s, int n, tt_nodes *q)
{
    double arc[TT_STRESS_CAP], sign[TT_STRESS_CAP], f[TT_STRESS_CAP], fl[TT_STRESS_CAP];
    if (n < 1)
        return;
    for (int i = 0; i < n; ++i) {
        arc[i] = tt_slip_arc(s, q->theta[i], q->sn[i]);
        /* locked: fully developed, backward (towed: forward in the front wedge) */
        sign[i] = s->locked ? (s->towed && q->theta[i] >= s->theta_m ? 1.0 : -1.0)
                            : (arc[i] < 0.0 ? -1.0 : 1.0);
    }
    const int literal = s->tread && s->model->base_shear == TT_BASE_SHEAR_LITERAL;
    tt_janosi_factors(s, arc, s->K, literal ? NULL : f, s->tread ? fl : NULL, n);
    for (int i = 0; i < n; ++i) {
        const double strength = s->c + q->p[i] * s->tan_phi;
        q->tau[i] = literal ? sign[i] * strength : sign[i] * strength * f[i];
    }
    if (!s->tread) {
        for (int i = 0; i < n; ++i)
            q->tau_lug[i] = q->cross[i] = 0.0;
        return;
    }
    for (int i = 0; i < n; ++i) {
        const double rubber = s->mu * q->p_lug[i];
        const double soil = (s->c + q->p_lug[i] * s->tan_phi) * fl[i];
        q->cross[i] = rubber - soil;
        q->tau_lug[i] = sign[i] * (rubber < soil ? rubber : soil);
    }
}

void tt_stress_nodes(const tt_shape *s, int n, tt_nodes *q)
{
    s->vm->sincos(q->theta, q->sn, q->cs, n);
    for (int i = 0; i < n; ++i) {
        q->R[i] = tt_shape_ray_radius(s, q->sn[i], q->cs[i]);
        q->R_lug[i] = q->R[i] + s->t;
        q->z[i] = tt_shape_depth_base(s, q->R[i], q->cs[i]);
        q->z_lug[i] = tt_shape_depth_lug(s, q->R[i], q->cs[i]);
    }
    normal_stress(s, n, q);
    if (!s->lateral) {
        shear_stress(s, n, q);
        return;
    }
    tt_shear_combined(s, n, q);
    tt_side_wall_nodes(s, n, q);
}

void tt_stress_at(const tt_shape *s, double theta, tt_point *pt)
{
    tt_nodes q;
    q.theta[0] = theta;
    tt_stress_nodes(s, 1, &q);
    const int lateral = s->lateral;
    *pt = (tt_point){q.theta[0], q.cs[0],    q.sn[0],    q.R[0],       q.z[0],    q.p[0],
                     q.tau[0],   q.R_lug[0], q.z_lug[0], q.p_lug[0], q.tau_lug[0], q.cross[0],
                     lateral ? q.tau_y[0] : 0.0, lateral ? q.tau_lug_y[0] : 0.0,
                     lateral ? q.cross_y[0] : 0.0, lateral ? q.side[0] : 0.0};
}
