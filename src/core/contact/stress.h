/* Internal: the integrand over the nodes of the contact: normal stress
 * from the pressure distribution (front, return, Wong-Reece), shear from
 * the Janosi factor, and the lug tips' stresses (MODEL.md sections 5-7).
 * Evaluated as arrays, a quadrature piece at a time, so the
 * transcendentals run through the vector kernels. */
#ifndef TT_CORE_STRESS_H
#define TT_CORE_STRESS_H

#include "contact/shape.h"

/* Most angles at a time: a piece's nodes and its two ends, whose lug
 * indicator the crossing search reads. */
#define TT_STRESS_CAP (TT_MAX_NODES + 2)

/* The stresses at up to TT_STRESS_CAP angles; theta is the input. */
typedef struct tt_nodes {
    double theta[TT_STRESS_CAP], cs[TT_STRESS_CAP], sn[TT_STRESS_CAP];
    double R[TT_STRESS_CAP], z[TT_STRESS_CAP], p[TT_STRESS_CAP], tau[TT_STRESS_CAP];
    double R_lug[TT_STRESS_CAP], z_lug[TT_STRESS_CAP], p_lug[TT_STRESS_CAP], tau_lug[TT_STRESS_CAP];
    double cross[TT_STRESS_CAP]; /* mu p_lug - soil strength of the lug shear */
    /* with a slip angle only: lateral (y) shear on the base and the lug
     * tips, the lateral lug indicator (independent shear), and the side
     * wall's bulldozing force per radian [N/rad], a magnitude */
    double tau_y[TT_STRESS_CAP], tau_lug_y[TT_STRESS_CAP], cross_y[TT_STRESS_CAP], side[TT_STRESS_CAP];
} tt_nodes;

/* The same at one point. */
typedef struct tt_point {
    double theta, cs, sn;
    double R, z, p, tau;
    double R_lug, z_lug, p_lug, tau_lug;
    double cross;
    double tau_y, tau_lug_y, cross_y, side;
} tt_point;

/* Shear displacement per unit radius: (theta_f - theta) - kappa (sin theta_f - sin theta)
 * (MODEL.md 4).  The towed wheel (Wong & Reece 1967 Part II): in front of
 * theta_m the soil wedge moves with the rim, kappa ((theta_f - theta) rate -
 * (sin theta_f - sin theta)) >= 0, zero at both ends; behind it the rim
 * slides back from theta_m, (theta_m - theta) - kappa (sin theta_m - sin theta). */
static inline double tt_slip_arc(const tt_shape *s, double theta, double sn)
{
    if (s->towed)
        return theta >= s->theta_m
                   ? s->kappa * ((s->theta_f - theta) * s->towed_rate - (s->sin_f - sn))
                   : (s->theta_m - theta) - s->kappa * (s->sin_m - sn);
    return (s->theta_f - theta) - s->kappa * (s->sin_f - sn);
}

/* Janosi factors 1 - exp(-|radius a| / modulus) of the slip arcs a at the
 * nodes, at the rim's radius into rim and at the lug tips' into lug (either
 * may be NULL); 1 on a locked wheel (janosi.c). */
void tt_janosi_factors(const tt_shape *s, const double *arc, double modulus, double *rim, double *lug, int n);

/* Shear under combined slip (s->lateral): tau, tau_lug, cross and their
 * lateral parts, from q->p and q->p_lug (stress_combined.c). */
void tt_shear_combined(const tt_shape *s, int n, tt_nodes *q);

/* Hegedus' coefficients of the side wall into s (side_wall.c); refuses a
 * terrain without a unit weight. */
tt_status tt_side_wall_setup(tt_shape *s, const tt_terrain *soil, tt_error *err);

/* The side wall's bulldozing force per radian at the nodes (side_wall.c). */
void tt_side_wall_nodes(const tt_shape *s, int n, tt_nodes *q);

/* The stresses at q->theta[0 .. n-1] [rad], 1 <= n <= TT_STRESS_CAP. */
void tt_stress_nodes(const tt_shape *s, int n, tt_nodes *q);

/* The stresses at angle theta [rad] (the same arithmetic as the arrays). */
void tt_stress_at(const tt_shape *s, double theta, tt_point *pt);

/* The depths the pressure law reads at theta (the Wong-Reece rear region's
 * equivalent angle included), of the rim and of the lug tips [m]. */
void tt_stress_law_depths_at(const tt_shape *s, double theta, double *zb, double *zl);

#endif
