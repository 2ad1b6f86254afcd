/* Internal: the loaded shape of one contact evaluation and its integration.
 * Shared by contact.c (rigid wheel, stresses, quadrature) and pneumatic.c
 * (substitute circle and its fixed point). */
#ifndef TT_CORE_CONTACT_INTERNAL_H
#define TT_CORE_CONTACT_INTERNAL_H

#include "terratyre/contact.h"

/* Everything a point evaluation reads: set up once per contact call. */
typedef struct tt_shape {
    const tt_model *model;
    double k;              /* pressure coefficient, p = k z^n */
    double n, c, tan_phi, K;
    double r, t, b, a, mu;
    int grading;                /* node grading exponent at power-law edges */
    double lug_pressure_factor; /* ((r+t)/r)^n: p_lug / p on the rigid wheel */
    double kappa;          /* speed ratio v / (r omega) */
    int locked;            /* slip -1: shear fully developed, negative */
    int tread;
    double z0;
    double theta_f, theta_r, theta_m;
    double cos_f, sin_f;
    double lo;             /* lower end of the contact: -theta_r, or 0 front only */
    /* loaded profile: rigid circle, or the substitute circle (centre, radius) */
    int deformed;
    double cx, cy, r_star, cc; /* cc = |C|^2 - r*^2, computed without cancellation */
    /* rear unloading line of the return distribution: p = pu (z - zx) / (zu - zx) */
    double ret_zu, ret_zx, ret_pu, ret_zu_lug, ret_zx_lug, ret_pu_lug;
} tt_shape;

/* Integrated resultants of one shape, before multiplying by the width. */
typedef struct tt_resultants {
    double W, DP, M, thrust, compaction, area;
} tt_resultants;

/* Loaded radius of the rim along the ray at theta. */
double tt_shape_radius(const tt_shape *s, double theta);

/* Updates the return distribution's unloading line for the current profile. */
void tt_shape_update_return(tt_shape *s);

/* Integrates the stresses over the contact of the current profile. */
void tt_shape_integrate(const tt_shape *s, tt_resultants *out);

/* Pneumatic stage: iterates the substitute circle from a warm start
 * guess = r* [m] (> r), or from the rigid wheel (guess 0).  Leaves s on the
 * final profile. */
tt_status tt_pneumatic_solve(tt_shape *s, double stiffness, double guess, tt_resultants *out,
                             int *passes, int *converged);

/* Geometry of the final profile for the contact report. */
void tt_shape_profile_metrics(const tt_shape *s, double *soil_sinkage, double *contact_length);

#endif
