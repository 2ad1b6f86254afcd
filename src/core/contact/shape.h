/* Internal: the loaded shape of one contact evaluation (set up once per
 * call) and its geometry: the loaded radius along a ray, the depth of the
 * rim and of the lug tips, the return distribution's unloading line. */
#ifndef TT_CORE_SHAPE_H
#define TT_CORE_SHAPE_H

#include <math.h>

#include "terratyre/contact.h"

/* Everything a point evaluation reads: set up once per contact call. */
struct tt_vm;

typedef struct tt_shape {
    const tt_model *model;
    const struct tt_vm *vm; /* the kernels over the nodes */
    double k;              /* pressure coefficient, p = k z^n */
    double n, c, tan_phi, K;
    double k0, Au;         /* elastic unloading: k_u = k0 + Au z_u [N/m^3, N/m^4] */
    double r, t, b, a, mu;
    int grading;                /* node grading exponent at power-law edges */
    double lug_pressure_factor; /* ((r+t)/r)^n: p_lug / p on the rigid wheel */
    double kappa;          /* speed ratio v / (r omega) */
    int locked;            /* slip -1: shear fully developed, negative */
    int tread;
    double z0;
    double theta_f, theta_r, theta_m;
    int exit_capped;       /* the exit rule asked for more than theta_f */
    int towed;             /* Part II shear kinematics (braking = towed, slip < 0) */
    double sin_m;          /* sin theta_m */
    double towed_rate;     /* Part II front region: (sin theta_f - sin theta_m) / (theta_f - theta_m) */
    double cos_f, sin_f;
    double lo;             /* lower end of the contact: -theta_r, or 0 front only */
    /* loaded profile: rigid circle, or the substitute circle (centre, radius) */
    int deformed;
    double cx, cy, r_star, cc; /* cc = |C|^2 - r*^2, computed without cancellation */
    /* rear unloading line of the return distribution (Wong's, MODEL.md 6.2):
     * p = pu - ku (zu - z), from the BDC depth zu of the rim or the lug tips */
    double ret_zu, ret_pu, ret_ku, ret_zu_lug, ret_pu_lug, ret_ku_lug;
    /* a rutted soil (tt_terrain_state, multipass): depths are below the
     * rut's surface, rut_surface below the original one; down to
     * reload_depth the soil reloads along reload_k z (Wong's line) to the
     * pressure reload_pu it had, beyond it the loading curve of the total
     * depth.  rut_surface = 0 and rutted = 0 on virgin soil. */
    int rutted;
    double rut_surface, reload_depth, reload_k, reload_pu;
    /* combined slip (slip angle beta != 0; docs/steering.md): lateral = 0
     * keeps beta = 0 on the straight-ahead arithmetic, bit for bit */
    int lateral;
    int isotropic;         /* lateral_shear = isotropic */
    double tan_beta;       /* signed */
    int lateral_given;     /* 1: the lateral sliding rate v_y / (r omega) is given, in lateral_rate;
                            * 0: it is kappa tan(beta) */
    double lateral_rate;
    double Ky;             /* lateral Janosi modulus [m] (independent) */
    int side_wall;         /* tt_bulldozing; TT_BULLDOZING_NONE without a slip angle */
    double bd_c, bd_g;     /* Hegedus: R_b(h) = bd_c h + bd_g h^2 [N/m] */
} tt_shape;

/* The pressure law at depth z below the surface (0 above it): p = k z^n,
 * or on a rutted soil the reload line, then k (z + z_s)^n. */
static inline double tt_shape_pressure_at_depth(const tt_shape *s, double z)
{
    if (!(z > 0.0))
        return 0.0;
    if (s->rutted && z <= s->reload_depth)
        return s->reload_k * z;
    const double p = s->k * exp(s->n * log(z + s->rut_surface));
    return s->rutted && p < s->reload_pu ? s->reload_pu : p;
}

/* Loaded radius along the ray (sin, -cos) = (sn, -cs) to the substitute
 * circle; the hub is inside it so there is one root, and the two forms
 * avoid cancellation.  This and the depths below the undisturbed surface
 * of the rim (base) and of the lug tips are inline: they run at every node. */
static inline double tt_shape_ray_radius(const tt_shape *s, double sn, double cs)
{
    if (!s->deformed)
        return s->r;
    const double ec = sn * s->cx - cs * s->cy;
    const double root = sqrt(ec * ec - s->cc);
    const double rho = ec <= 0.0 ? -s->cc / (root - ec) : ec + root;
    return rho < s->r ? rho : s->r;
}

static inline double tt_shape_depth_base(const tt_shape *s, double R, double cs)
{
    return s->deformed ? R * cs - s->r * s->cos_f : s->r * (cs - s->cos_f);
}

static inline double tt_shape_depth_lug(const tt_shape *s, double R, double cs)
{
    return (R + s->t) * cs - (s->r + s->t) * s->cos_f;
}

/* Updates the return distribution's unloading line for the current profile. */
void tt_shape_update_return(tt_shape *s);

/* Geometry of the final profile for the contact report. */
void tt_shape_profile_metrics(const tt_shape *s, double *soil_sinkage, double *contact_length);

#endif
